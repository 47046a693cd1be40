#include "cli/regress_command.hpp"

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "batch/regress.hpp"
#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/numeric_option.hpp"
#include "core/config_error.hpp"
#include "io/atomic_write.hpp"

namespace formsim::cli {

namespace {

struct RegressArgs {
  std::string cases;
  std::vector<std::string> only;
  std::vector<std::string> sets;
  std::string junit;
  std::size_t jobs = 0;
  bool update = false;
};

int runRegress(const RegressArgs& a) {
  const RegressSuite suite = loadRegressSuite(a.cases);
  std::vector<const RegressCase*> selected;
  for (const std::string& id : a.only) {
    const RegressCase* found = nullptr;
    for (const RegressCase& c : suite.cases)
      if (c.id == id) found = &c;
    if (!found) throw ConfigError("--case", 0, "", "no case '" + id + "' in " + a.cases);
    selected.push_back(found);
  }
  if (a.only.empty())
    for (const RegressCase& c : suite.cases) selected.push_back(&c);
  if (a.update && !a.sets.empty())
    throw ConfigError("--set", 0, "",
                      "--update with --set would bake the overrides into baselines");

  // Every baseline is read before anything runs: a missing or stale one is bad input (2).
  std::vector<Baseline> baselines;
  if (!a.update) {
    for (const RegressCase* c : selected) {
      const std::string path = baselinePath(suite, *c);
      Baseline b = readBaseline(path);
      if (b.signature != caseSignature(*c))
        throw ConfigError(path, 0, "",
                          "written for another definition of case '" + c->id + "' (" + b.signature +
                              "; now " + caseSignature(*c) + "); rewrite it with --update");
      baselines.push_back(std::move(b));
    }
  }

  std::vector<CaseOutcome> outcomes;
  std::size_t failed = 0;
  for (std::size_t i = 0; i < selected.size(); ++i) {
    const RegressCase& c = *selected[i];
    const auto t0 = std::chrono::steady_clock::now();
    const RegressSamples samples = runRegressCase(c, a.sets, a.jobs);
    const std::vector<BaselineRow> rows = baselineRows(suite, c, samples);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const char* mode = c.mode == RegressMode::kEnsemble ? "ensemble" : "deterministic";
    if (a.update) {
      const std::string path = baselinePath(suite, c);
      {
        const DeferInterrupts writing;  // a signal lets the baseline be written whole first
        writeBaseline(path, suite, c, rows);
      }
      std::printf("%s (%s): wrote %s (%zu values)\n", c.id.c_str(), mode, path.c_str(),
                  rows.size());
      // A signal received while writing: stop after that baseline, not at the end.
      if (interruptSignal() != 0) return exitCodeAfterInterrupt(0);
      continue;
    }
    CaseOutcome o = compareWithBaseline(c.id, baselines[i], rows);
    o.seconds = seconds;
    for (const std::string& note : o.notes)
      std::printf("%s: note: %s\n", c.id.c_str(), note.c_str());
    if (o.moved.empty()) {
      std::printf("PASS %s (%s): %zu values within tolerance\n", c.id.c_str(), mode, o.compared);
    } else {
      ++failed;
      std::printf("FAIL %s (%s): %zu of %zu values outside tolerance:\n%s", c.id.c_str(), mode,
                  o.moved.size(), o.compared, formatMoved(o).c_str());
    }
    std::fflush(stdout);
    outcomes.push_back(std::move(o));
  }
  if (!a.junit.empty() && !a.update) {
    const std::string xml = junitXml(a.cases, outcomes);
    const DeferInterrupts writing;
    writeAtomically(a.junit, [&](const std::string& tmp) { writeFileBytes(tmp, xml); });
  }
  if (interruptSignal() != 0) return exitCodeAfterInterrupt(0);
  if (failed)
    std::printf(
        "regress: %zu of %zu case(s) failed; after a deliberate change rewrite the "
        "baselines with `formsim regress %s --update` and review the diff\n",
        failed, outcomes.size(), a.cases.c_str());
  return failed ? 1 : 0;
}

}  // namespace

void addRegressCommand(CLI::App& app) {
  auto args = std::make_shared<RegressArgs>();
  CLI::App* cmd = app.add_subcommand(
      "regress", "Run regression cases (deterministic or ensemble) against their baselines");
  cmd->add_option("cases", args->cases, "CASES.yaml (paths in it are relative to it)")->required();
  cmd->add_flag("--update", args->update, "rewrite the baselines instead of comparing");
  cmd->add_option("--case", args->only, "only this case id (repeatable)");
  cmd->add_option("--set", args->sets, "extra override for every case: dotted.key=value");
  cmd->add_option("--junit", args->junit, "write a JUnit XML report to FILE");
  addIntegerOption(*cmd, "-j,--jobs", args->jobs, kJobs,
                   "worker threads (results do not depend on it)");
  cmd->callback([args] {
    // A run that cannot be made (not a regression verdict) is reported as 2 like bad input, so
    // that 1 always means "a value moved".
    setExitCode(guarded([&] {
      try {
        return runRegress(*args);
      } catch (const ConfigError&) {
        throw;
      } catch (const std::exception& e) {
        throw ConfigError("", 0, "", e.what());
      }
    }));
  });
}

}  // namespace formsim::cli
