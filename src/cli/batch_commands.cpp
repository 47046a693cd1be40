#include "cli/batch_commands.hpp"

#include <signal.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "batch/merge.hpp"
#include "batch/sweep.hpp"
#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/numeric_option.hpp"
#include "core/config_error.hpp"
#include "io/file_kind.hpp"
#include "io/h5.hpp"
#include "io/output_path.hpp"
#include "io/run_file.hpp"
#include "io/run_row_text.hpp"
#include "io/sandboxed_read.hpp"
#include "io/sweep_csv.hpp"
#include "io/sweep_file.hpp"

namespace formsim::cli {

namespace {

std::string shortNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A resolved parameter as `formsim info` prints it: 0.8, true, [0.2, 0, 0].
std::string paramText(const ParamValue& v) {
  switch (v.type) {
    case ParamType::kBool:
      return v.flag ? "true" : "false";
    case ParamType::kString:
      return v.text;
    case ParamType::kVector:
    case ParamType::kPoints: {
      std::string s;
      for (const double x : v.vec) s += (s.empty() ? "" : ", ") + shortNumber(x);
      return "[" + s + "]";
    }
    case ParamType::kNumber:
    case ParamType::kInteger:
      break;
  }
  return shortNumber(v.number);
}

void printRunInfo(const std::string& path) {
  const RunFileInfo run = readRunFile(path);
  const auto shown = [](const std::string& s) { return s.empty() ? std::string("?") : s; };
  std::printf("%s: formsim run file\n", path.c_str());
  std::printf("  scenario      %s (%s)\n", shown(run.scenario_name).c_str(),
              shown(run.scenario_file).c_str());
  std::printf("  written by    formsim %s, git %s\n", shown(run.formsim_version).c_str(),
              shown(run.git_revision).c_str());
  std::printf("  end           %s\n",
              run.end_reason ? std::string(toString(*run.end_reason)).c_str() : "?");
  if (run.seed) std::printf("  seed          %llu\n", static_cast<unsigned long long>(*run.seed));
  // The scene as the file records it (/scene): each robot's controller and resolved
  // parameters, and the world.
  if (!run.scene) {
    std::printf("  scene         none recorded (a file of a formsim before /scene)\n");
  } else {
    for (const RobotSpec& r : run.scene->robots) {
      std::string line = r.controller_type + ":";
      for (const auto& [k, v] : r.controller_params.values()) line += " " + k + "=" + paramText(v);
      std::printf("  %-13s %s\n", r.name.c_str(), line.c_str());
    }
    const WorldSpec& w = run.scene->world;
    std::string world =
        std::to_string(w.boxes.size()) + " boxes, " + std::to_string(w.walls.size()) + " walls";
    if (w.map)
      world += ", map " + std::to_string(w.map->width) + " x " + std::to_string(w.map->height) +
               " cells of " + shortNumber(w.map->resolution) + " m" +
               (w.map_file.empty() ? "" : " (from " + w.map_file + ")");
    std::printf("  world         %s\n", world.c_str());
  }
  // The optional series, so that a reader (a viewer) knows what it can show.
  for (const auto& [robot, rec] : run.recorded) {
    std::string line;
    const auto add = [&](const std::optional<std::uint64_t>& n, const char* what) {
      if (n) line += (line.empty() ? "" : ", ") + std::to_string(*n) + " " + what;
    };
    add(rec.scans, "scans");
    add(rec.particle_samples, "particle clouds");
    add(rec.particles, "particles in them");
    add(rec.contact_begins, "contact begins");
    add(rec.waiting, "waiting flags");
    if (!line.empty()) std::printf("  recorded      %s: %s\n", robot.c_str(), line.c_str());
  }
  std::vector<MetricLine> lines;
  for (const auto& [robot, metrics] : run.metrics)
    for (const auto& [m, v] : metrics) lines.push_back({robot, m, v});
  std::printf("\n%s", metricTable(lines, "  ").c_str());
}

void printSweepInfo(const std::string& path) {
  const SweepTable t = readSweepFile(path);
  const SweepAttrs& a = t.attrs;
  std::size_t expected = a.run_count;
  if (!a.shard.empty()) {
    const auto [k, n] = parseShard(a.shard);
    expected = a.run_count / n + (k - 1 < a.run_count % n ? 1 : 0);
  }
  std::printf("%s: formsim sweep file%s\n", path.c_str(),
              a.shard.empty() ? "" : (" (shard " + a.shard + ")").c_str());
  std::printf("  experiment    %s, hash %s\n", a.experiment_file.c_str(),
              a.experiment_hash.c_str());
  std::printf("  written by    formsim %s, git %s\n", a.formsim_version.c_str(),
              a.git_revision.c_str());
  std::printf("  runs          %zu of %zu%s (experiment: %llu)\n", t.rows.size(), expected,
              t.rows.size() < expected ? " - incomplete, resume with formsim sweep --resume" : "",
              static_cast<unsigned long long>(a.run_count));
  // Swept keys and their values, from the resolved experiment.
  const YAML::Node expr = YAML::Load(a.experiment);
  for (const char* kind : {"grid", "zip"}) {
    const YAML::Node axes = expr["sweep"][kind];
    if (!axes || !axes.IsMap()) continue;
    for (const auto& kv : axes) {
      YAML::Emitter e;
      e << YAML::Flow << kv.second;
      std::printf("  %-4s %s: %s\n", kind, kv.first.Scalar().c_str(), e.c_str());
    }
  }
  // Seeds 1..N are stored as the count N, a list as the list.
  if (expr["seeds"])
    std::printf("  seeds         %s\n", expr["seeds"].IsScalar()
                                            ? expr["seeds"].Scalar().c_str()
                                            : std::to_string(expr["seeds"].size()).c_str());
  std::map<RunStatus, std::size_t> counts;
  for (const RunRow& r : t.rows) ++counts[r.status];
  std::printf("  status        %zu ok, %zu broken, %zu failed\n", counts[RunStatus::ok],
              counts[RunStatus::broken], counts[RunStatus::failed]);
  // Where it breaks: status counts per parameter combination, in expansion order.
  if (!t.param_keys.empty()) {
    struct Tally {
      std::size_t first = 0, ok = 0, broken = 0, failed = 0;
    };
    std::map<std::string, Tally> per;
    for (const RunRow& r : t.rows) {
      Tally& c = per[runRowParams(t, r)];
      if (c.ok + c.broken + c.failed == 0) c.first = r.index;
      if (r.status == RunStatus::ok) ++c.ok;
      if (r.status == RunStatus::broken) ++c.broken;
      if (r.status == RunStatus::failed) ++c.failed;
    }
    std::vector<std::pair<std::string, Tally>> ordered(per.begin(), per.end());
    std::sort(ordered.begin(), ordered.end(),
              [](const auto& x, const auto& y) { return x.second.first < y.second.first; });
    std::printf("\n  %-48s %6s %6s %6s\n", "combination", "ok", "broken", "failed");
    for (const auto& [name, c] : ordered)
      std::printf("  %-48s %6zu %6zu %6zu\n", name.c_str(), c.ok, c.broken, c.failed);
  }
  std::size_t shown = 0;
  for (const RunRow& r : t.rows) {
    if (r.status == RunStatus::ok) continue;
    if (shown == 0) std::printf("\n  not ok (%s)\n", kRunRowSummaryColumns);
    if (++shown > 20) {
      std::printf("  ...\n");
      break;
    }
    std::printf("  %s\n", runRowSummary(t, r).c_str());
  }
}

// info's whole work: the kind, then what it shows of a run or a sweep file.
void printInfo(const std::string& path) {
  const std::string kind = fileKind(path);
  if (kind == "run")
    printRunInfo(path);
  else if (kind == "sweep")
    printSweepInfo(path);
  else
    throw ConfigError(path, 0, "", "unknown formsim file kind '" + kind + "'");
}

// The child does all that info does, printing to /dev/null, and then reads every object but a
// sweep's series (which info never opens): if the file crashes or hangs libhdf5 or yaml-cpp,
// it does so there (io/sandboxed_read.hpp).
void checkInfoFile(const std::string& path) {
  printInfo(path);
  h5::readEveryObject(path, {"/series"});
}

struct SweepArgs {
  SweepOptions options;
  std::string shard;
  std::optional<std::uint64_t> seeds;
  bool quiet = false;
};

void addSweepCommand(CLI::App& app) {
  auto sa = std::make_shared<SweepArgs>();
  CLI::App* sweep =
      app.add_subcommand("sweep", "Run every run of an experiment into one HDF5 file");
  sweep->add_option("experiment", sa->options.experiment_file, "experiment YAML file")->required();
  sweep->add_option("-o,--output", sa->options.output, "output HDF5 sweep file")->required();
  addIntegerOption(*sweep, "-j,--jobs", sa->options.jobs, kJobs, "worker threads");
  sweep->add_option("--shard", sa->shard, "run only shard K of N: runs with index % N == K-1");
  sweep->add_flag("--resume", sa->options.resume,
                  "continue an interrupted sweep of the same experiment");
  sweep->add_flag("--force", sa->options.force, "start over, whatever exists");
  sweep->add_flag("--series", sa->options.series,
                  "store each run's time series under /series/<index>");
  addIntegerOption(*sweep, "--seeds", sa->seeds, {1, 10'000'000, "1 to 10^7"},
                   "replace the experiment's seeds by 1..N");
  sweep->add_option("--set", sa->options.experiment.sets,
                    "add a fixed override dotted.key=value to the experiment (repeatable)");
  sweep->add_flag("--strict", sa->options.experiment.strict,
                  "unknown keys in a ROS map YAML are errors, not warnings");
  addSecondsOption(*sweep, "--checkpoint", sa->options.checkpoint_seconds,
                   {0.0, 1e9, "0 (only at the end) to 1e9"},
                   "seconds between rewrites of the output while running");
  sweep->add_flag("--retry-failed", sa->options.retry_failed,
                  "with --resume: run the runs recorded failed again");
  sweep->add_flag("--isolate", sa->options.isolate,
                  "run each run in its own process: an abort or crash fails that run only");
  addSecondsOption(*sweep, "--time-limit", sa->options.time_limit, {0.0, 1e9, "0 (none) to 1e9"},
                   "wall seconds per run; a run over it is recorded failed");
  addIntegerOption(*sweep, "--memory-limit", sa->options.memory_limit_mb,
                   {0, 1'000'000, "0 (none) to 10^6"},
                   "MB of address space per run, with --isolate; over it the run is failed");
  sweep->add_flag("-q,--quiet", sa->quiet, "no progress output");
  sweep->callback([sa] {
    const int code = guarded([&] {
      SweepOptions o = sa->options;
      if (!sa->shard.empty()) std::tie(o.shard_k, o.shard_n) = parseShard(sa->shard);
      if (sa->seeds) o.experiment.seeds = static_cast<std::size_t>(*sa->seeds);
      o.progress = !sa->quiet;
      // Loading and planning write nothing and end at once on a signal; once files are
      // touched the sweep stops cooperatively and writes what is done.
      o.stop = &interruptFlag();
      std::optional<DeferInterrupts> writing;
      o.files_next = [&writing] { writing.emplace(); };
      const SweepSummary s = runSweep(o);
      std::printf(
          "%s: %zu/%zu runs (%zu resumed), %zu ok, %zu broken, %zu failed, %.3g runs/s -> %s\n",
          o.experiment_file.c_str(), s.done, s.total, s.resumed, s.ok, s.broken, s.failed,
          s.runs_per_second, o.output.c_str());
      if (interruptSignal() != 0 && s.interrupted) {
        std::fprintf(stderr, "formsim: interrupted; continue with --resume\n");
        return exitCodeAfterInterrupt(0);
      }
      return exitCodeAfterInterrupt(0);
    });
    setExitCode(code);
  });
}

void addMergeCommand(CLI::App& app) {
  auto parts = std::make_shared<std::vector<std::string>>();
  auto merge_out = std::make_shared<std::string>();
  auto merge_force = std::make_shared<bool>(false);
  CLI::App* merge = app.add_subcommand("merge", "Merge the shard files of one experiment");
  merge->add_option("parts", *parts, "sweep (shard) files")->required();
  merge->add_option("-o,--output", *merge_out, "merged HDF5 sweep file")->required();
  merge->add_flag("--force", *merge_force, "overwrite an existing output file");
  merge->callback([parts, merge_out, merge_force] {
    setExitCode(guarded([&] {
      std::optional<DeferInterrupts> writing;  // from the write on, a signal waits for it
      const MergeSummary s =
          mergeSweepFiles(*parts, *merge_out, *merge_force, [&writing] { writing.emplace(); });
      std::printf("merged %zu parts, %zu runs -> %s\n", s.parts, s.rows, merge_out->c_str());
      return exitCodeAfterInterrupt(0);
    }));
  });
}

void addInfoCommand(CLI::App& app) {
  auto info_file = std::make_shared<std::string>();
  CLI::App* info = app.add_subcommand("info", "Summarise a run or sweep file");
  info->add_option("file", *info_file, "formsim HDF5 file")->required();
  info->callback([info_file] {
    setExitCode(guarded([&] {
      readInChild({*info_file}, "run or sweep", checkInfoFile);
      printInfo(*info_file);
      return 0;
    }));
  });
}

void addExportCommand(CLI::App& app) {
  auto ex_file = std::make_shared<std::string>();
  auto ex_out = std::make_shared<std::string>();
  auto ex_omit = std::make_shared<std::vector<std::string>>();
  auto ex_csv = std::make_shared<bool>(false);
  auto ex_force = std::make_shared<bool>(false);
  CLI::App* exp = app.add_subcommand("export", "Write a sweep file's /runs as CSV");
  exp->add_option("file", *ex_file, "formsim sweep file")->required();
  exp->add_flag("--csv", *ex_csv, "CSV output (the only format)")->required();
  // The option itself tells `-o ''` (a bad path) from no -o at all (stdout).
  CLI::Option* out_option =
      exp->add_option("-o,--output", *ex_out, "output CSV file (default: stdout)");
  exp->add_option("--omit", *ex_omit, "leave out a column, e.g. wall_time (repeatable)");
  exp->add_flag("--force", *ex_force, "overwrite an existing output file");
  // Every option target is captured: CLI11 writes through the reference after this returns.
  exp->callback([ex_file, ex_out, ex_omit, ex_csv, ex_force, out_option] {
    setExitCode(guarded([&] {
      const bool to_file = out_option->count() > 0;
      if (to_file) checkOutputPath(*ex_out, *ex_force);
      checkSweepFilesInChild({*ex_file}, false);
      const SweepTable t = readSweepFile(*ex_file);
      const std::set<std::string> omit(ex_omit->begin(), ex_omit->end());
      checkOmitted(t, omit);
      const DeferInterrupts writing;  // the CSV is written whole, or (before this) not at all
      if (!to_file) {
        writeSweepCsv(std::cout, t, omit);
        std::cout.flush();
      } else {
        writeSweepCsvFile(*ex_out, t, omit, *ex_force);
      }
      return exitCodeAfterInterrupt(0);
    }));
  });
}

}  // namespace

void addBatchCommands(CLI::App& app) {
  addSweepCommand(app);
  addMergeCommand(app);
  addInfoCommand(app);
  addExportCommand(app);
}

}  // namespace formsim::cli
