// libFuzzer harness: an experiment file, loaded as `formsim sweep` does before its first run
// (expansion, base scenario, every parameter combination's scenario), and a few of its runs
// looked up by index.
#include <cstdint>

#include "batch/experiment.hpp"
#include "fuzz_support.hpp"

using namespace formsim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::asText(data, size);
  if (fuzz::namesPlugin(text)) return -1;
  // experiments/<input> beside a link to the shipped scenarios: `base: ../scenarios/x.yaml`
  // resolves as it does for the shipped experiments.
  static const fuzz::fs::path dir = [] {
    const fuzz::fs::path d = fuzz::workDir() / "experiments";
    fuzz::fs::create_directories(d);
    fuzz::linkOnce(fuzz::sourceDir() / "scenarios", fuzz::workDir() / "scenarios");
    return d;
  }();
  const fuzz::fs::path file = dir / "input.yaml";
  fuzz::writeFile(file, text);
  fuzz::expectConfigErrors("experiment", [&] {
    ControllerRegistry registry = builtinControllers();
    const Experiment e = loadExperiment(file.string(), {}, registry);
    const std::size_t runs = e.runCount();
    if (runs > 0) {
      for (const std::size_t i : {std::size_t{0}, runs / 2, runs - 1}) {
        const RunPoint p = e.point(i);
        (void)e.overrides(p.combination);
      }
    }
    // Loading every combination's scenario is what sweep does next; a large grid is bounded
    // here only to keep executions fast (its expansion itself is checked above).
    if (e.combinationCount() <= 16) (void)loadCombinations(e, registry);
  });
  return 0;
}
