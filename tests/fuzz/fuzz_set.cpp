// libFuzzer harness: `--set dotted.key=value` overrides, one per input line, applied to a shipped
// scenario by the loader (and to a bare YAML tree by applyOverrides), then a few ticks simulated.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <set>
#include <vector>

#include "fuzz_support.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

using namespace formsim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::asText(data, size);
  if (fuzz::namesPlugin(text)) return -1;
  std::vector<std::string> sets;
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    if (end > at) sets.emplace_back(text.substr(at, end - at));
    at = end + 1;
  }
  if (sets.size() > 64) return -1;  // more lines add nothing but time
  fuzz::expectConfigErrors("applyOverrides", [&] {
    YAML::Node root = YAML::Load("name: x\nrobots: {a: {start: [0, 0, 0]}}\n");
    std::set<std::string> overridden;
    applyOverrides(root, sets, overridden);
  });
  static const std::string scenario =
      (fuzz::sourceDir() / "scenarios" / "eight_distance.yaml").string();
  fuzz::expectConfigErrors("--set", [&] {
    ControllerRegistry registry = builtinControllers();
    LoadOptions options;
    options.overrides = sets;
    const ScenarioSpec spec = loadScenario(scenario, options, registry);
    Simulation sim(spec, registry);
    for (int i = 0; i < 3 && !sim.done(); ++i) sim.step();
  });
  return 0;
}
