// Ticks per second of whole scenario runs on one core (no output file). Report the median of
// repetitions: sim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

namespace {

void runScenarioBench(benchmark::State& state, const char* name) {
  formsim::ControllerRegistry registry = formsim::builtinControllers();
  const formsim::ScenarioSpec spec = formsim::loadScenario(
      std::string(FORMSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml", {}, registry);
  std::uint64_t ticks = 0;
  for (auto _ : state) {
    formsim::Simulation sim(spec, registry);
    sim.run();
    ticks += sim.tick();
    benchmark::DoNotOptimize(sim.truePose(0));
  }
  state.counters["ticks_per_s"] =
      benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(ticks) * spec.dt, benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(runScenarioBench, eight_single, "eight_single")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runScenarioBench, eight_offset, "eight_offset")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runScenarioBench, eight_distance, "eight_distance")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runScenarioBench, eight_offset_amcl, "eight_offset_amcl")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runScenarioBench, eight_distance_amcl, "eight_distance_amcl")
    ->Unit(benchmark::kMillisecond);

}  // namespace
