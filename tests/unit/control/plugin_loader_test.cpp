// A `.py` plugin goes to the script-plugin handler (the formsim Python package installs one);
// without a handler it is an error naming the file, never a dlopen of a text file.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "control/plugin.hpp"

namespace formsim {
namespace {

std::string handled;

void addScripted(const std::string& file, ControllerRegistry& registry) {
  handled = file;
  ControllerInfo info;
  info.type = "scripted";
  registry.add(info);
}

void addThenFail(const std::string& file, ControllerRegistry& registry) {
  ControllerInfo info;
  info.type = "half_done";
  registry.add(info);
  throw std::runtime_error("Python plugin " + file + " failed to import");
}

struct HandlerReset {
  ~HandlerReset() { setScriptPluginHandler(nullptr); }
};

TEST(ScriptPlugin, WithoutAHandlerAPythonFileIsAnErrorNamingIt) {
  ControllerRegistry registry = builtinControllers();
  try {
    loadControllerPlugin("/some/dir/my_controllers.py", registry);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/some/dir/my_controllers.py is a Python file"), std::string::npos) << what;
  }
  EXPECT_EQ(registry.entries().size(), builtinControllers().entries().size());
}

TEST(ScriptPlugin, TheHandlerRegistersIntoTheRegistry) {
  const HandlerReset reset;
  setScriptPluginHandler(&addScripted);
  ControllerRegistry registry = builtinControllers();
  loadControllerPlugin("ctl.py", registry);
  EXPECT_EQ(handled, "ctl.py");
  EXPECT_NE(registry.find("scripted"), nullptr);
}

TEST(ScriptPlugin, AFailingHandlerLeavesTheRegistryUnchanged) {
  const HandlerReset reset;
  setScriptPluginHandler(&addThenFail);
  ControllerRegistry registry = builtinControllers();
  EXPECT_THROW(loadControllerPlugin("bad.py", registry), std::runtime_error);
  EXPECT_EQ(registry.find("half_done"), nullptr);
}

TEST(ScriptPlugin, OnlyTheSuffixPyIsAScript) {
  const HandlerReset reset;
  setScriptPluginHandler(&addScripted);
  handled.clear();
  ControllerRegistry registry;
  // A shared library whose name merely contains ".py" is still dlopen'ed (and here not found).
  EXPECT_THROW(loadControllerPlugin("/no/such/lib.pyplugin.so", registry), std::runtime_error);
  EXPECT_THROW(loadControllerPlugin(".py", registry), std::runtime_error);
  EXPECT_TRUE(handled.empty());
}

}  // namespace
}  // namespace formsim
