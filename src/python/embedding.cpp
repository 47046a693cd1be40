// The interpreter's side of formsim's forks, and the table formsim._core publishes for the
// formsim command (python/embedding.hpp).
#include "python/embedding.hpp"

#include "python/controllers.hpp"  // pybind11, and Python.h in the order it needs

namespace formsim {
namespace {

// ChildProcess forks from one thread at a time, so one saved state is enough.
PyGILState_STATE fork_gil;

// What os.fork does around fork(): the GIL is held across it, so that no other thread of the
// parent holds it in the child's copy, and the child's interpreter forgets the parent's threads.
void beforeFork() {
  if (Py_IsInitialized() == 0) return;
  fork_gil = PyGILState_Ensure();
  PyOS_BeforeFork();
}
void afterForkParent() {
  if (Py_IsInitialized() == 0) return;
  PyOS_AfterFork_Parent();
  PyGILState_Release(fork_gil);
}
// The child keeps the forking thread's state and only lets the GIL go. Deleting that state
// (PyGILState_Release, when the state was made for the fork) leaves Python 3.11 with no thread
// state, and the next one it makes fails ("init_threadstate: thread state already
// initialized"): the interpreter's first state is never reset after a fork.
void afterForkChild() {
  if (Py_IsInitialized() == 0) return;
  PyOS_AfterFork_Child();
  (void)PyEval_SaveThread();
}

}  // namespace

const PythonEmbedding& pythonEmbedding() {
  static const PythonEmbedding table = [] {
    PythonEmbedding t;
    t.load_plugin = &loadPythonPlugin;
    t.fork_hooks = {&beforeFork, &afterForkParent, &afterForkChild};
    return t;
  }();
  return table;
}

}  // namespace formsim
