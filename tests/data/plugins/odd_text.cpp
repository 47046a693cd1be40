// A plugin whose descriptions, units and choices hold every kind of text a JSON string must
// escape (quotes, backslashes, control characters, "</script>", bytes that are not UTF-8):
// `formsim list controllers --plugin ... --json` must still print JSON that parses.
#include "control/giovanni_controller.hpp"
#include "control/plugin.hpp"

namespace {

// Each byte 0x01..0x1f once, and the rest of what breaks hand-written JSON.
std::string oddText(const std::string& tag) {
  std::string s = tag + " q\"x back\\slash </script> tab\tnewline\nreturn\r del\x7f";
  for (char c = 1; c < 0x20; ++c) s += c;
  s += " utf-8 \xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80 not utf-8 \xff\xfe\xc3 overlong \xc0\xaf";
  return s;
}

}  // namespace

extern "C" int formsim_plugin_api_version() { return FORMSIM_PLUGIN_API_VERSION; }
extern "C" void formsim_register_controllers(formsim::ControllerRegistry* registry) {
  formsim::ControllerInfo info = formsim::GiovanniController::info();
  info.type = "odd_text";
  info.description = oddText("description");
  info.params = {
      formsim::ParamSpec::number("gain", 1.0, oddText("unit"), oddText("meaning"), 0.0, 2.0),
      formsim::ParamSpec::choice("mode", "a\"b", {"a\"b", "c\\d", "e\nf"}, oddText("choice")),
  };
  registry->add(std::move(info));
}
