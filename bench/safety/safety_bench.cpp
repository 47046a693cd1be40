// The barrier filter's cost per robot-tick (issue 24's target: at most 2 us with 10 neighbours
// in range), and the whole antipodal swap with and without it.
//   build/release/bench/safety/safety_bench
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <string>

#include "safety/barrier_filter.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

namespace formsim {
namespace {

// One robot among `neighbours` others on a ring 1.2-1.6 m away, all announced; the robot drives
// at them, so (with `closing`) the QP is solved every tick, else the nominal passes.
void filterTick(benchmark::State& state, bool closing) {
  const int neighbours = static_cast<int>(state.range(0));
  BarrierFilterParams p;
  BarrierFilter f(p, {}, static_cast<std::size_t>(neighbours) + 1, 0.01);
  for (int k = 0; k < neighbours; ++k) {
    const double a = 2.0 * M_PI * k / neighbours;
    const double r = 1.2 + 0.4 * k / std::max(1, neighbours);
    f.hear(static_cast<std::size_t>(k) + 1,
           f.announcement({r * std::cos(a), r * std::sin(a), a + M_PI}, {0.3, 0.1}), 0);
  }
  const Twist nominal{closing ? 0.6 : 0.0, 0.2};
  std::uint64_t tick = 1;
  std::int64_t modified = 0;
  for (auto _ : state) {
    Pose2 self{1e-4 * static_cast<double>(tick % 7), 0.0, 0.3};
    const FilterOutcome o = f.filter(self, nominal, tick % 3 + 1);
    modified += o.state != FilterOutcome::State::kPassed;
    benchmark::DoNotOptimize(o);
    ++tick;
  }
  state.counters["modified"] =
      benchmark::Counter(static_cast<double>(modified), benchmark::Counter::kAvgIterations);
}
void BM_FilterTickSolving(benchmark::State& s) { filterTick(s, true); }
void BM_FilterTickPassing(benchmark::State& s) { filterTick(s, false); }
BENCHMARK(BM_FilterTickSolving)->Arg(1)->Arg(4)->Arg(10)->Arg(30);
BENCHMARK(BM_FilterTickPassing)->Arg(10);

// The shipped swap with and without filters: µs per robot-tick of the whole simulation.
void swap(benchmark::State& state, bool filters) {
  ControllerRegistry registry = builtinControllers();
  ScenarioSpec spec = loadScenario(
      std::string(FORMSIM_SOURCE_DIR) + "/scenarios/swap8_barrier.yaml", LoadOptions{}, registry);
  if (!filters)
    for (RobotSpec& r : spec.robots) r.safety_filter.reset();
  std::uint64_t ticks = 0;
  double seconds = 0.0;
  for (auto _ : state) {
    const auto begin = std::chrono::steady_clock::now();
    Simulation sim(spec, registry);
    sim.run();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    ticks += sim.tick();
  }
  state.counters["us_per_robot_tick"] =
      1e6 * seconds / static_cast<double>(ticks * spec.robots.size());
}
void BM_Swap8WithFilters(benchmark::State& s) { swap(s, true); }
void BM_Swap8WithoutFilters(benchmark::State& s) { swap(s, false); }
BENCHMARK(BM_Swap8WithFilters)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Swap8WithoutFilters)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace formsim
