// How formsim's cost grows with the robot count and the path length (issue 12), one thread:
//   N robots each on its own circle (giovanni, truth localization, no sensing), and N wandering
//   robots each reading a 24-beam laser every tick (the ARGoS foot-bot random-walk workload),
//   N = 2 ... 10,000; N robots wandering without sensing among walls and boxes, touching
//   (issue 25's bare tick), Volksbot- or foot-bot-sized; two robots on paths of 10^2 ... 10^5
//   points (laps of the Eight, which coincide, and one long line, which does not); start-up (load,
//   validate, build) of N robots.
// Counters: us_per_robot_tick, realtime_factor (simulated s / wall s), ticks_per_s. Report
// medians: scale_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// (scripts/bench_scale.sh runs this and writes the table in docs/performance.md's layout).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>

#include "cli/generate_command.hpp"
#include "io/run_file.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

namespace {

namespace fs = std::filesystem;
using formsim::ControllerRegistry;
using formsim::ScenarioSpec;

// The scenario files the benchmarks load, in a folder of this process that is removed when it
// exits (a benchmark run leaves nothing in the temporary folder).
class ScratchDir {
 public:
  ScratchDir()
      : dir_(fs::temp_directory_path() /
             ("formsim_scale_bench_" + std::to_string(static_cast<long>(::getpid())))) {
    fs::create_directories(dir_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return dir_; }

 private:
  fs::path dir_;
};

std::string scratch(const std::string& name, const std::string& text) {
  static const ScratchDir dir;
  const fs::path p = dir.path() / name;
  std::ofstream(p) << text;
  return p.string();
}

// Every robot count is timed on the same window of a one-minute run: ticks 100 to 6,000 (the
// paths last its whole length), the simulation built afresh, untimed, whenever it reaches the
// window's end. Run on instead, N = 10 would be timed over hours of simulated time and
// N = 1,000 over its first seconds, and the paths made for hours (145 laps per circle) would
// weigh on the larger swarms' caches alone.
constexpr double kSwarmSeconds = 70.0;
constexpr std::uint64_t kWindowStart = 100, kWindowEnd = 6000;

std::string swarmText(std::size_t robots, bool laser) {
  formsim::cli::GenerateOptions o;
  o.kind = "swarm";
  o.robots = robots;
  o.controller = laser ? "wander" : "giovanni";
  o.laser_beams = laser ? 24 : 0;
  o.laser_every = 1;
  o.duration = kSwarmSeconds;
  return formsim::cli::generateScenario(o);
}

// Replaces the one line that starts with `from` (up to its end) by `to`, everywhere.
std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// Issue 25's bare tick, shaped as the ARGoS kit's (../shared/argos-bench/gen_fs_swarm.py) runs
// it in both simulators: `generate swarm --controller wander` without a laser, so the walk is
// open loop (avoid_distance 0) and the robots bump into each other, the walls of a square of
// side max(4, ceil(sqrt N)) m and max(2, N / 10) boxes of 0.4 m on interior lattice points
// (corners of the 1 m start grid, so none covers a start). The kit draws the boxes' points
// with Python's random.Random(1); here every k-th point is taken, the same count and density.
// `contacts` false: robots pass through each other (physics.robot_collisions: false), walls
// and boxes still stop them. `footbot`: a body of 0.17 x 0.17 m (wheel separation 0.14 m)
// instead of the Volksbot's 0.58 x 0.52 m.
std::string wanderText(std::size_t robots, bool contacts, bool footbot) {
  formsim::cli::GenerateOptions o;
  o.kind = "swarm";
  o.robots = robots;
  o.controller = "wander";
  o.spacing = 1.0;
  o.duration = kSwarmSeconds;
  std::string text = formsim::cli::generateScenario(o);
  const std::size_t walls = text.find("    - points: ");
  const double side = std::max(4.0, std::ceil(std::sqrt(static_cast<double>(robots))));
  const double h = side / 2.0;
  const std::string hs = std::to_string(h);
  text.replace(walls, text.find('\n', walls) - walls,
               "    - points: [[-" + hs + ", -" + hs + "], [" + hs + ", -" + hs + "], [" + hs +
                   ", " + hs + "], [-" + hs + ", " + hs + "]]");
  const auto lo = static_cast<long>(std::ceil(-h + 0.5)),
             hi = static_cast<long>(std::floor(h - 0.5));
  std::vector<std::pair<long, long>> points;
  for (long x = lo; x <= hi; ++x)
    for (long y = lo; y <= hi; ++y) points.emplace_back(x, y);
  const std::size_t boxes = std::max<std::size_t>(2, robots / 10);
  std::string list = "  boxes:\n";
  for (std::size_t k = 0; k < boxes; ++k) {
    const auto& [x, y] = points[k * points.size() / boxes];
    list += "    - {center: [" + std::to_string(x) + ", " + std::to_string(y) +
            "], size: [0.4, 0.4]}\n";
  }
  text.replace(text.find("robots:\n"), 0, list);
  if (!contacts) text.replace(text.find("world:\n"), 0, "physics:\n  robot_collisions: false\n");
  text = replaceAll(text, "    controller: {type: wander, speed: 0.3}",
                    "    controller: {type: wander, speed: 0.3, avoid_distance: 0, "
                    "stop_distance: 0}");
  if (footbot)
    text = replaceAll(text, "    localization: truth\n",
                      "    localization: truth\n"
                      "    body: {length: 0.17, width: 0.17, wheel_separation: 0.14}\n");
  return text;
}

ScenarioSpec load(const std::string& file, ControllerRegistry& registry,
                  std::vector<std::string> sets = {}) {
  formsim::LoadOptions o;
  o.overrides = std::move(sets);
  return formsim::loadScenario(file, o, registry);
}

// Steps the simulation within [kWindowStart, kWindowEnd): the tick loop alone, start-up
// excluded.
void stepTicks(benchmark::State& state, const ScenarioSpec& spec, ControllerRegistry& registry,
               std::size_t ticks_per_iteration) {
  std::unique_ptr<formsim::Simulation> sim;
  const auto fresh = [&] {
    sim = std::make_unique<formsim::Simulation>(spec, registry);
    while (sim->tick() < kWindowStart) sim->step();  // past the start transient
  };
  fresh();
  std::uint64_t ticks = 0;
  for (auto _ : state) {
    if (sim->tick() + ticks_per_iteration > kWindowEnd) {
      state.PauseTiming();
      fresh();
      state.ResumeTiming();
    }
    for (std::size_t k = 0; k < ticks_per_iteration; ++k) sim->step();
    ticks += ticks_per_iteration;
  }
  const double robots = static_cast<double>(spec.robots.size());
  state.counters["ticks_per_s"] =
      benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(ticks) * spec.dt, benchmark::Counter::kIsRate);
  state.counters["us_per_robot_tick"] =
      benchmark::Counter(static_cast<double>(ticks) * robots / 1e6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Swarm(benchmark::State& state) {
  const auto robots = static_cast<std::size_t>(state.range(0));
  const bool laser = state.range(1) != 0;
  ControllerRegistry registry = formsim::builtinControllers();
  const std::string file = scratch("swarm.yaml", swarmText(robots, laser));
  const ScenarioSpec spec = load(file, registry);
  stepTicks(state, spec, registry, std::max<std::size_t>(1, 20000 / robots));
}
BENCHMARK(BM_Swarm)
    ->ArgNames({"robots", "laser"})
    ->ArgsProduct({{2, 10, 100, 1000, 10000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// `solver` 1: ARGoS's benchmark setting in Box2D's terms, one velocity and one position
// iteration and no time of impact (physics.velocity_iterations, position_iterations,
// continuous; docs/scenario.md): results differ from the default's.
void BM_Wander(benchmark::State& state) {
  const auto robots = static_cast<std::size_t>(state.range(0));
  ControllerRegistry registry = formsim::builtinControllers();
  const std::string file =
      scratch("wander.yaml", wanderText(robots, state.range(1) != 0, state.range(2) != 0));
  std::vector<std::string> sets;
  if (state.range(3) != 0)
    sets = {"physics.velocity_iterations=1", "physics.position_iterations=1",
            "physics.continuous=false"};
  const ScenarioSpec spec = load(file, registry, sets);
  stepTicks(state, spec, registry, std::max<std::size_t>(1, 20000 / robots));
}
BENCHMARK(BM_Wander)
    ->ArgNames({"robots", "contacts", "footbot", "solver"})
    ->ArgsProduct({{2, 100, 1000}, {1, 0}, {0, 1}, {0}})
    ->ArgsProduct({{100, 1000}, {1}, {0, 1}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// Two robots, the leader on the Eight with `laps` laps (about 130 points a lap) or a line of
// that many points, the follower holding the offset formation: the tracking metrics project
// both onto the whole path every tick.
//
// Every path length times the same ticks: 1,000 ticks (10 s) after the 100-tick start, on a
// simulation built afresh (untimed) for each iteration. Run on, the short paths would end within
// the first iterations (a line of 100 points is 5 m, 17 s at 0.3 m/s) and the rest would time
// robots standing at their goals, which cost less than robots following a path: the ratio would
// then mix path length with what the robots are doing.
void BM_PathLength(benchmark::State& state) {
  const auto points = static_cast<std::size_t>(state.range(0));
  const bool line = state.range(1) != 0;
  ControllerRegistry registry = formsim::builtinControllers();
  std::vector<std::string> sets;
  if (line) {
    sets = {"robots.leader.path={type: line, from: [0, 0], to: [" +
                std::to_string(0.05 * static_cast<double>(points)) + ", 0], spacing: 0.05}",
            "robots.leader.start=[0, 0, 0]", "robots.follower.start=[-1, 0.5, 0]",
            "world.walls=[]"};
  } else {
    sets = {"robots.leader.path.laps=" + std::to_string(std::max<std::size_t>(1, points / 130))};
  }
  const ScenarioSpec spec =
      load(std::string(FORMSIM_SOURCE_DIR) + "/scenarios/eight_offset.yaml", registry, sets);
  state.counters["path_points"] = static_cast<double>(spec.robots[0].path->size());
  constexpr int kStart = 100, kTicks = 1000;
  std::uint64_t ticks = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto sim = std::make_unique<formsim::Simulation>(spec, registry);
    for (int i = 0; i < kStart; ++i) sim->step();
    state.ResumeTiming();
    for (int k = 0; k < kTicks; ++k) sim->step();
    ticks += kTicks;
    state.PauseTiming();
    if (!(sim->command(0).v > 0.0))
      state.SkipWithError("the leader stopped inside the timed ticks");
    sim.reset();
    state.ResumeTiming();
  }
  state.counters["ticks_per_s"] =
      benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PathLength)
    ->ArgNames({"points", "line"})
    ->ArgsProduct({{100, 1000, 10000, 100000}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

// Start-up as `formsim run` does it before the first tick: load and validate the file, build
// the world and the robots.
void BM_Startup(benchmark::State& state) {
  const auto robots = static_cast<std::size_t>(state.range(0));
  const std::string file = scratch("startup.yaml", swarmText(robots, true));
  for (auto _ : state) {
    ControllerRegistry registry = formsim::builtinControllers();
    const ScenarioSpec spec = load(file, registry);
    formsim::Simulation sim(spec, registry);
    benchmark::DoNotOptimize(sim.tick());
  }
}
BENCHMARK(BM_Startup)->Arg(1000)->Arg(8000)->Unit(benchmark::kMillisecond);

// The workload of issue 25's start-up target, `formsim generate swarm --robots N --controller
// wander --duration 0.01` (no laser, one tick), as `formsim run` does it in-process: `part` 0
// the whole of it (load, build, the tick, the run file), 1 only writing the run file of that
// tick (a group of four series and seven metrics a robot: ~11 datasets, 2 groups, 14
// attributes), 2 only the load. The run file goes to the scratch folder; the process start,
// dynamic linking and exit are outside (`perf stat formsim run` has them).
void BM_StartupOneTick(benchmark::State& state) {
  const auto robots = static_cast<std::size_t>(state.range(0));
  const auto part = state.range(1);
  formsim::cli::GenerateOptions o;
  o.kind = "swarm";
  o.robots = robots;
  o.controller = "wander";
  o.duration = 0.01;
  const std::string file = scratch("one_tick.yaml", formsim::cli::generateScenario(o));
  const std::string out = scratch("one_tick.h5", "");
  ControllerRegistry registry = formsim::builtinControllers();
  const ScenarioSpec loaded = load(file, registry);
  const formsim::RunResult ran = formsim::runScenario(loaded, registry);
  for (auto _ : state) {
    if (part == 1) {
      formsim::writeRunFile(out, loaded, ran, true);
      continue;
    }
    ControllerRegistry r = formsim::builtinControllers();
    const ScenarioSpec spec = load(file, r);
    if (part == 2) {
      benchmark::DoNotOptimize(spec.robots.data());
      continue;
    }
    formsim::writeRunFile(out, spec, formsim::runScenario(spec, r), true);
  }
}
BENCHMARK(BM_StartupOneTick)
    ->ArgNames({"robots", "part"})
    ->ArgsProduct({{1000}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
