#include "cli/commands.hpp"

#include <cstdio>
#include <iostream>
#include <new>

#include "cli/batch_commands.hpp"
#include "cli/generate_command.hpp"
#include "cli/interrupt.hpp"
#include "cli/list_command.hpp"
#include "cli/numeric_option.hpp"
#include "cli/regress_command.hpp"
#include "cli/view_command.hpp"
#include "control/controller.hpp"
#include "control/plugin.hpp"
#include "core/config_error.hpp"
#include "io/json_writer.hpp"
#include "io/run_file.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

namespace formsim::cli {

namespace {

int g_exit = 0;

void printMetrics(const RunResult& result, bool json) {
  if (json) {
    JsonWriter w;
    w.beginObject();
    for (const RobotResult& r : result.robots) {
      w.key(r.name).beginObject();
      for (const auto& [k, v] : r.metrics) w.key(k).number(v);
      w.endObject();
    }
    w.endObject();
    std::cout << w.text() << "\n";
    return;
  }
  std::vector<MetricLine> lines;
  for (const RobotResult& r : result.robots)
    for (const auto& [k, v] : r.metrics) lines.push_back({r.name, k, v});
  std::fputs(metricTable(lines).c_str(), stdout);
}

struct RunArgs {
  std::string scenario;
  std::string output;
  std::vector<std::string> sets;
  std::optional<std::uint64_t> seed;
  bool force = false;
  bool json = false;
  bool strict = false;
};

LoadOptions loadOptions(const std::vector<std::string>& sets, std::optional<std::uint64_t> seed,
                        bool strict = false) {
  LoadOptions o;
  o.overrides = sets;
  o.seed = seed;
  o.strict = strict;
  return o;
}

void printWarnings(const ScenarioSpec& spec) {
  for (const std::string& w : spec.warnings) std::cerr << "formsim: " << w << "\n";
}

constexpr const char* kStrictHelp = "unknown keys in a ROS map YAML are errors, not warnings";

}  // namespace

std::string metricTable(const std::vector<MetricLine>& lines, const std::string& indent) {
  // Columns widen for a long name rather than cut it: each line is sized before it is printed.
  const auto line = [&indent](const char* format, const auto&... values) {
    std::string text(static_cast<std::size_t>(std::snprintf(nullptr, 0, format, values...)), ' ');
    std::snprintf(text.data(), text.size() + 1, format, values...);
    return indent + text;
  };
  std::string out = line("%-12s %-28s %14s\n", "robot", "metric", "value");
  for (const MetricLine& m : lines)
    out += line("%-12s %-28s %14.6g\n", m.robot.c_str(), m.metric.c_str(), m.value);
  return out;
}

int exitCode() { return g_exit; }
void setExitCode(int code) { g_exit = code; }

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    std::cerr << "formsim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // A run too large for the address space (ulimit -v) is a runtime failure like any other.
    std::cerr << "formsim: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "formsim: error: " << e.what() << "\n";
    return 1;
  }
}

void addCommands(CLI::App& app) {
  auto run_args = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "Run one scenario and write an HDF5 run file");
  run->add_option("scenario", run_args->scenario, "scenario YAML file")->required();
  run->add_option("-o,--output", run_args->output, "output HDF5 file")->required();
  run->add_option("--set", run_args->sets, "override a value: dotted.key=value (repeatable)");
  addIntegerOption(*run, "--seed", run_args->seed,
                   {0, kMaxSeed, "0 to 2^53 - 1 = 9007199254740991"},
                   "override the scenario's seed");
  run->add_flag("--force", run_args->force, "overwrite an existing output file");
  run->add_flag("--json", run_args->json, "print metrics as JSON");
  run->add_flag("--strict", run_args->strict, kStrictHelp);
  run->callback([run_args] {
    g_exit = guarded([&] {
      ControllerRegistry registry = builtinControllers();
      const ScenarioSpec spec =
          loadScenario(run_args->scenario,
                       loadOptions(run_args->sets, run_args->seed, run_args->strict), registry);
      printWarnings(spec);
      checkWritable(run_args->output, run_args->force);
      const RunResult result = runScenario(spec, registry);
      {
        // A signal from here on lets the file be written whole first.
        const DeferInterrupts writing;
        writeRunFile(run_args->output, spec, result, run_args->force);
      }
      if (interruptSignal() != 0) return exitCodeAfterInterrupt(0);
      if (!run_args->json)
        std::printf("%s: seed %llu, %llu ticks (%.2f s simulated, end: %s) -> %s\n",
                    spec.name.c_str(), static_cast<unsigned long long>(spec.seed),
                    static_cast<unsigned long long>(result.ticks),
                    static_cast<double>(result.ticks) * spec.dt,
                    std::string(toString(result.end_reason)).c_str(), run_args->output.c_str());
      printMetrics(result, run_args->json);
      return 0;
    });
  });

  auto validate_args = std::make_shared<RunArgs>();
  CLI::App* validate = app.add_subcommand("validate", "Check a scenario file without running it");
  validate->add_option("scenario", validate_args->scenario, "scenario YAML file")->required();
  validate->add_option("--set", validate_args->sets, "override a value: dotted.key=value");
  validate->add_flag("--strict", validate_args->strict, kStrictHelp);
  validate->callback([validate_args] {
    g_exit = guarded([&] {
      ControllerRegistry registry = builtinControllers();
      const ScenarioSpec spec = loadScenario(
          validate_args->scenario,
          loadOptions(validate_args->sets, std::nullopt, validate_args->strict), registry);
      printWarnings(spec);
      std::printf("%s: ok (%zu robot(s), %.1f s at %.0f Hz)\n", validate_args->scenario.c_str(),
                  spec.robots.size(), static_cast<double>(spec.max_ticks) * spec.dt, 1.0 / spec.dt);
      return 0;
    });
  });

  addListCommand(app);
  addBatchCommands(app);
  addGenerateCommand(app);
  addRegressCommand(app);
  addViewCommand(app);
}

}  // namespace formsim::cli
