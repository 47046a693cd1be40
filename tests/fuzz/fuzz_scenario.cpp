// libFuzzer harness: a scenario file, loaded and validated as `formsim validate` does, then (when
// it loads) simulated for a few ticks, as the first ticks of `formsim run`: bad values that pass
// validation crash there (Box2D assertions, ray casting), not in the loader.
#include <cstdint>

#include "fuzz_support.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

using namespace formsim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::asText(data, size);
  if (fuzz::namesPlugin(text)) return -1;
  // scenarios/<input> beside a link to the shipped maps, as a scenario of scenarios/ sees them.
  static const fuzz::fs::path dir = [] {
    const fuzz::fs::path d = fuzz::workDir() / "scenarios";
    fuzz::fs::create_directories(d);
    fuzz::linkOnce(fuzz::sourceDir() / "scenarios" / "maps", d / "maps");
    return d;
  }();
  const fuzz::fs::path file = dir / "input.yaml";
  fuzz::writeFile(file, text);
  fuzz::expectConfigErrors("scenario", [&] {
    ControllerRegistry registry = builtinControllers();
    const ScenarioSpec spec = loadScenario(file.string(), {}, registry);
    Simulation sim(spec, registry);
    for (int i = 0; i < 3 && !sim.done(); ++i) sim.step();
  });
  return 0;
}
