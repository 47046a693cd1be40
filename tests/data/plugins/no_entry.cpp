// A shared library that is not a formsim plugin: it lacks the entry points.
extern "C" int not_a_plugin() { return 0; }
