#include "batch/sweep.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "batch/process_pool.hpp"
#include "batch/resume_plan.hpp"
#include "batch/sweep_output.hpp"
#include "batch/worker_pool.hpp"
#include "control/plugin.hpp"
#include "core/config_error.hpp"
#include "io/journal.hpp"
#include "io/output_path.hpp"
#include "io/run_file.hpp"
#include "io/run_row_text.hpp"
#include "metrics/formation_metrics.hpp"
#include "sim/simulation.hpp"

namespace formsim {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// What a worker hands to the main thread.
struct Outcome {
  RunRow row;
  std::optional<RunResult> series;
  std::optional<Scene> scene;   // with `series`: the run's /scene for its series part
  bool series_written = false;  // an isolated run wrote its series part itself
  bool abandoned = false;       // stopped mid-run: not recorded, rerun on --resume
};

// A run's combination, loaded when the run starts from the experiment's parsed base: before
// the first run only checkSweptValues loads anything. One load at a time, since every load
// copies the one parsed tree and yaml-cpp does not promise that reading a node from two threads
// is safe; each load gets its own copy of the registry, which a scenario's plugins are loaded
// into, so that a load changes nothing a running worker reads. The last few combinations are
// kept: a combination's seeds are consecutive runs, so each is loaded about once.
class Combinations {
 public:
  struct Loaded {
    ScenarioSpec spec;
    ControllerRegistry registry;
  };
  Combinations(const Experiment& x, const ControllerRegistry& registry, std::size_t keep)
      : x_(x), registry_(registry), keep_(std::max<std::size_t>(keep, 1)) {}
  std::shared_ptr<const Loaded> load(std::size_t combination) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [c, loaded] : kept_)
      if (c == combination) return loaded;
    auto loaded = std::make_shared<Loaded>(Loaded{ScenarioSpec{}, registry_});
    loaded->spec = loadCombination(x_, combination, loaded->registry);
    if (kept_.size() == keep_) kept_.pop_front();
    kept_.emplace_back(combination, loaded);
    return loaded;
  }

 private:
  const Experiment& x_;
  const ControllerRegistry& registry_;
  const std::size_t keep_;
  mutable std::mutex mutex_;
  mutable std::deque<std::pair<std::size_t, std::shared_ptr<const Loaded>>> kept_;
};

Outcome executeRun(const Experiment& x, const Combinations& combinations, const RunPoint& p,
                   const std::function<bool()>& stopping, const SweepOptions& options) {
  const Clock::time_point t0 = Clock::now();
  Outcome out;
  RunRow& row = out.row;
  row.index = p.index;
  row.seed = p.seed;
  row.params = x.values(p.combination);
  try {
    if (options.before_run) options.before_run(p);
    // A run differs from its combination only in the seed, which the loader stores and nothing
    // else reads at load time. A combination whose values each passed checkSweptValues but do
    // not go together fails its runs here, as a run would.
    const std::shared_ptr<const Combinations::Loaded> combination =
        combinations.load(p.combination);
    ScenarioSpec spec = combination->spec;
    spec.seed = p.seed;
    Simulation sim(spec, combination->registry);
    bool timed_out = false;
    for (std::uint64_t steps = 1; !sim.done(); ++steps) {
      sim.step();
      if (steps % 256 != 0) continue;
      if (stopping()) {
        out.abandoned = true;
        return out;
      }
      // The sweep's own limit (not the experiment's break criterion): the run is failed.
      if (options.time_limit > 0.0 && secondsSince(t0) > options.time_limit)
        throw std::runtime_error("time limit: over " + exactText(options.time_limit) +
                                 " s of wall time at t = " +
                                 fmt("%.2f", static_cast<double>(sim.tick()) * spec.dt) + " s");
      if (x.criteria.timeout > 0.0 && secondsSince(t0) > x.criteria.timeout) {
        timed_out = true;
        break;
      }
    }
    RunResult result = sim.takeResult();
    row.ticks = result.ticks;
    for (const RobotResult& r : result.robots)
      for (const auto& [k, v] : r.metrics) row.metrics[r.name + "/" + k] = v;
    classifyRun(x.criteria, result, timed_out, row);
    if (timed_out)
      row.message = "timeout: over " + exactText(x.criteria.timeout) + " s of wall time at t = " +
                    fmt("%.2f", static_cast<double>(result.ticks) * spec.dt) + " s" +
                    (row.message.empty() ? "" : "; " + row.message);
    if (options.series) {
      out.scene = sceneOf(spec);
      out.series = std::move(result);
    }
  } catch (const std::bad_alloc&) {
    // This run does not fit; the next one (a smaller combination) may: the sweep goes on.
    row.metrics.clear();
    row.status = RunStatus::failed;
    row.message = "out of memory";
  } catch (const std::exception& e) {
    row.metrics.clear();
    row.status = RunStatus::failed;
    row.message = e.what();
  }
  row.wall_time = secondsSince(t0);
  return out;
}

class Progress {
 public:
  Progress(bool enabled, std::size_t total, std::size_t already)
      : enabled_(enabled), tty_(::isatty(2) == 1), total_(total), already_(already) {}

  void update(std::size_t done, std::size_t failed, std::size_t broken, bool final) {
    if (!enabled_) return;
    const double elapsed = secondsSince(start_);
    // A terminal gets one line redrawn a few times a second; a log gets a line every 10 s.
    if (!final && secondsSince(last_) < (tty_ ? 0.25 : 10.0)) return;
    last_ = Clock::now();
    const double rate = elapsed > 0.0 ? static_cast<double>(done - already_) / elapsed : 0.0;
    const double eta = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
    char line[200];
    std::snprintf(line, sizeof line, "sweep: %zu/%zu runs, %zu failed, %zu broken, %.2f runs/s%s",
                  done, total_, failed, broken, rate,
                  done < total_ && rate > 0.0 ? (", ETA " + clock(eta)).c_str() : "");
    if (tty_)
      std::fprintf(stderr, "\r%s\033[K%s", line, final ? "\n" : "");
    else
      std::fprintf(stderr, "%s\n", line);
    std::fflush(stderr);
  }

 private:
  static std::string clock(double s) {
    const long t = std::lround(s);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
    return buf;
  }
  bool enabled_, tty_;
  std::size_t total_, already_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = Clock::time_point();
};

void count(const RunRow& r, SweepSummary& summary) {
  if (r.status == RunStatus::ok) ++summary.ok;
  if (r.status == RunStatus::broken) ++summary.broken;
  if (r.status == RunStatus::failed) ++summary.failed;
}

// Takes the workers' results as they come until none is left: each run's series part, then its
// journal line (once journaled, a run is done for good), then its row. Rewrites the output
// every checkpoint. Returns the number of runs recorded.
template <typename Pool>
std::size_t collectRuns(Pool& pool, const SweepPaths& paths, Journal& journal, SweepOutput& output,
                        SweepSummary& summary, const SweepOptions& options) {
  Progress progress(options.progress, summary.total, output.size());
  Clock::time_point last_checkpoint = Clock::now();
  std::size_t ran = 0;
  bool finished = false;
  while (!finished) {
    for (Outcome& o : pool.collect(std::chrono::milliseconds(200), finished)) {
      if (o.abandoned) continue;
      std::optional<SeriesRef> series;
      if (o.series) {
        writeSeriesPart(paths.part(o.row.index), *o.scene, *o.series);
        series = SeriesRef{paths.part(o.row.index), "/"};
      } else if (o.series_written) {
        series = SeriesRef{paths.part(o.row.index), "/"};
      }
      journal.append(o.row);
      count(o.row, summary);
      ++ran;
      output.add(std::move(o.row), std::move(series));
    }
    progress.update(output.size(), summary.failed, summary.broken, false);
    if (finished) break;
    if (options.checkpoint_seconds > 0.0 &&
        secondsSince(last_checkpoint) > options.checkpoint_seconds) {
      output.write();
      last_checkpoint = Clock::now();
    }
  }
  if constexpr (requires { pool.join(); }) pool.join();
  progress.update(output.size(), summary.failed, summary.broken, true);
  return ran;
}

// An isolated run's row travels from the child as text: its run row record (the journal's line,
// exact), then what became of its series ("series", "abandoned" or "-"), each line ending in LF.
std::string encodeOutcome(const Outcome& o) {
  return runRowRecord(o.row) + "\n" +
         (o.abandoned        ? "abandoned"
          : o.series_written ? "series"
                             : "-") +
         "\n";
}

// The outcome of run p from the end of its child: the row it sent, or `failed` with how the
// child ended (signal, time limit, exit code) and the last line it wrote to stderr.
Outcome decodeOutcome(const Experiment& x, const RunPoint& p, const ChildEnd& end,
                      const SweepOptions& options) {
  Outcome o;
  RunRow& row = o.row;
  row.index = p.index;
  row.seed = p.seed;
  row.params = x.values(p.combination);
  row.wall_time = end.seconds;
  const std::size_t nl = end.payload.find('\n');
  const std::string flag = nl == std::string::npos ? "" : end.payload.substr(nl + 1);
  std::optional<RunRow> sent;
  if (flag == "abandoned\n" || flag == "series\n" || flag == "-\n")
    sent = parseRunRowRecord(std::string_view(end.payload).substr(0, nl));
  if (end.exit_code == 0 && sent) {
    row.status = sent->status;
    row.message = std::move(sent->message);
    row.wall_time = sent->wall_time;
    row.ticks = sent->ticks;
    row.metrics = std::move(sent->metrics);
    o.abandoned = flag == "abandoned\n";
    o.series_written = flag == "series\n";
    return o;
  }
  row.status = RunStatus::failed;
  if (end.timed_out)
    row.message = "time limit: over " + exactText(options.time_limit) +
                  " s of wall time (child process killed)";
  else if (end.signal != 0)
    row.message = "run process killed by signal " + std::to_string(end.signal) + " (" +
                  strsignal(end.signal) + ")";
  else
    row.message = "run process exited with " + std::to_string(end.exit_code);
  if (options.memory_limit_mb > 0 && end.signal == SIGKILL && !end.timed_out)
    row.message += "; over the memory limit of " + std::to_string(options.memory_limit_mb) + " MB?";
  if (!end.stderr_tail.empty()) row.message += ": " + end.stderr_tail;
  return o;
}

// The exit code of an isolated run whose series part could not be written (EX_TEMPFAIL).
constexpr int kSeriesUnwritten = 75;

// Adapts the process pool to the collector: each end becomes an Outcome; a series part the
// child could not write stops the sweep.
class IsolatedRuns {
 public:
  IsolatedRuns(ProcessPool& pool, const Experiment& x, const std::vector<std::uint64_t>& todo,
               const SweepOptions& options)
      : pool_(pool), x_(x), todo_(todo), options_(options) {}
  std::vector<Outcome> collect(std::chrono::milliseconds timeout, bool& finished) {
    std::vector<Outcome> out;
    for (auto& [k, end] : pool_.collect(timeout, finished)) {
      if (end.exit_code == kSeriesUnwritten) throw std::runtime_error(end.stderr_tail);
      out.push_back(decodeOutcome(x_, x_.point(todo_[k]), end, options_));
    }
    return out;
  }

 private:
  ProcessPool& pool_;
  const Experiment& x_;
  const std::vector<std::uint64_t>& todo_;
  const SweepOptions& options_;
};

}  // namespace

std::pair<std::size_t, std::size_t> parseShard(const std::string& text) {
  // Digits only: sscanf's %zu would read "-1" as 2^64 - 1 and skip leading spaces.
  const auto number = [](std::string_view t) -> std::optional<std::size_t> {
    std::size_t v = 0;
    if (t.empty() || t.size() > 7) return std::nullopt;
    for (char c : t) {
      if (c < '0' || c > '9') return std::nullopt;
      v = v * 10 + static_cast<std::size_t>(c - '0');
    }
    return v;
  };
  const std::size_t slash = text.find('/');
  const std::optional<std::size_t> k =
      slash == std::string::npos ? std::nullopt : number(std::string_view(text).substr(0, slash));
  const std::optional<std::size_t> n =
      slash == std::string::npos ? std::nullopt : number(std::string_view(text).substr(slash + 1));
  if (!k || !n || *n < 1 || *n > 1'000'000 || *k < 1 || *k > *n)
    throw ConfigError("--shard", 0, "",
                      "expected K/N with 1 <= K <= N <= 10^6, got '" + text + "'");
  return {*k, *n};
}

namespace {

// A run the duration ended: stalled when some robot finished and another did not (a follower
// left standing short of its track's end, or circling its last point), else never finished.
std::string unfinishedReason(const RunResult& result) {
  std::string done, stuck;
  for (const RobotResult& r : result.robots) {
    const auto t = r.number_attrs.find("finish_time");
    if (t != r.number_attrs.end())
      done += (done.empty() ? "" : ", ") + r.name + " at " + fmt("%.2f", t->second) + " s";
    else
      stuck += (stuck.empty() ? "" : ", ") + r.name;
  }
  if (done.empty())
    return std::string(toString(BreakCause::never_finished)) + ": ended by the duration";
  return std::string(toString(BreakCause::stalled_at_track_end)) + ": " + stuck +
         " did not finish (" + done + ")";
}

}  // namespace

void classifyRun(const BreakCriteria& criteria, const RunResult& result, bool timed_out,
                 RunRow& row) {
  row.status = RunStatus::ok;
  row.message.clear();
  std::vector<std::string> reasons;
  // A NaN metric means the run computed garbage: failed, whatever the criteria say.
  if (!timed_out) {
    std::string nan;
    for (const RobotResult& r : result.robots)
      for (const auto& [k, v] : r.metrics)
        if (std::isnan(v) && !undefinedUntilFormed(k))
          nan += (nan.empty() ? "" : ", ") + r.name + "/" + k;
    if (!nan.empty()) {
      row.status = RunStatus::failed;
      row.message = "NaN metric: " + nan;
      return;
    }
  }
  if (timed_out) reasons.push_back("");  // the caller writes the timeout message first
  if (criteria.collision) {
    for (const RobotResult& r : result.robots) {
      const auto it = r.metrics.find("collisions");
      if (it != r.metrics.end() && it->second > 0.0)
        reasons.push_back("collision: " + r.name + " (" + exactText(it->second) + ")");
    }
  }
  if (criteria.never_localized)
    for (const RobotResult& r : result.robots) {
      const auto it = r.metrics.find("time_to_localize");
      if (it != r.metrics.end() && std::isinf(it->second))
        reasons.push_back(std::string(toString(BreakCause::never_localized)) + ": " + r.name);
    }
  if (criteria.never_finished && result.end_reason != EndReason::finished && !timed_out)
    reasons.push_back(unfinishedReason(result));
  for (const MetricBound& b : criteria.bounds) {
    const auto m = row.metrics.find(b.name());
    if (m == row.metrics.end()) {
      row.status = RunStatus::failed;
      row.message = "break metric " + b.name() + " is not produced by this run";
      return;
    }
    const std::string cause(toString(b.cause));
    if (b.below && m->second < *b.below)
      reasons.push_back(cause + ": " + b.name() + " " + fmt("%.6g", m->second) + " below " +
                        exactText(*b.below));
    if (b.above && m->second > *b.above)
      reasons.push_back(cause + ": " + b.name() + " " + fmt("%.6g", m->second) + " above " +
                        exactText(*b.above));
  }
  if (reasons.empty()) return;
  row.status = RunStatus::broken;
  for (const std::string& r : reasons)
    if (!r.empty()) row.message += (row.message.empty() ? "" : "; ") + r;
}

// Python controllers take the GIL at every call, so that in worker threads a sweep of them
// would run one run at a time; in child processes every run has an interpreter of its own.
bool usesPython(const Experiment& x) {
  return std::any_of(x.plugins.begin(), x.plugins.end(), isScriptPlugin);
}

SweepSummary runSweep(const SweepOptions& options) {
  // Load and validate everything before touching any file.
  ControllerRegistry registry = builtinControllers();
  const Experiment x = loadExperiment(options.experiment_file, options.experiment, registry);
  checkSweptValues(x, registry);
  // Two per worker: one a worker runs, one it may start next.
  const Combinations combinations(
      x, registry, 2 * (options.jobs > 0 ? options.jobs : std::thread::hardware_concurrency()));
  // A bad output path is bad input, found before any run; an existing output is planResume's.
  checkOutputPath(options.output, true);

  // What exists decides: refuse, start over, or take over the runs already done.
  const SweepPaths paths(options.output);
  const ShardOf shard{options.shard_k, options.shard_n};
  // Sweeps of Python controllers run every run in a child already (usesPython).
  if (options.memory_limit_mb > 0 && !options.isolate && !usesPython(x))
    throw ConfigError("--memory-limit", 0, "", "needs --isolate (the limit is a child's)");
  const ResumeMode mode{options.resume, options.force, options.series, options.retry_failed};
  const bool output_existed = fs::exists(paths.output);
  ResumePlan plan = planResume(x, shard, mode, paths);
  if (options.files_next) options.files_next();
  prepareSideFiles(plan, mode, paths);
  Journal journal = plan.journal
                        ? Journal::reopen(paths.journal, plan.journal->valid_bytes)
                        : Journal::create(paths.journal, {x.hashHex(), shard.id(), x.runCount()});
  // The journal is this sweep's claim on the output from here on. A sweep on the same output
  // that ended between the plan and the claim left an output the plan did not see: keep it.
  if (!output_existed && fs::exists(paths.output)) {
    std::error_code ec;
    fs::remove(paths.journal, ec);
    throw ConfigError(paths.output, 0, "",
                      "appeared while this sweep was starting (another formsim sweep on the same "
                      "output?); it was left as it is: use another -o, or --force to replace it");
  }
  SweepSummary summary;
  summary.total = plan.total;
  summary.resumed = plan.done.size();
  for (const auto& [i, r] : plan.done) count(r, summary);
  SweepOutput output(paths.output, sweepHeader(x, shard.attr()), std::move(plan.done),
                     std::move(plan.series));

  // Workers run the remaining runs; this thread alone writes files.
  const Clock::time_point t0 = Clock::now();
  std::size_t ran = 0;
  if (options.isolate || usesPython(x)) {
    // One child process per run, started from this thread (no worker thread exists).
    ProcessPool processes(options.jobs, plan.todo.size(),
                          {options.time_limit, options.memory_limit_mb}, options.stop);
    processes.start([&](std::size_t k) {
      const RunPoint p = x.point(plan.todo[k]);
      Outcome o = executeRun(
          x, combinations, p, [] { return false; }, options);
      if (o.series) {
        try {
          writeSeriesPart(paths.part(p.index), *o.scene, *o.series);
        } catch (const std::exception& e) {
          // A full disk is the sweep's failure, not the run's (--resume would keep a failed
          // run): the parent stops on this exit code (IsolatedRuns).
          std::fprintf(stderr, "%s\n", e.what());
          std::fflush(stderr);
          ::_exit(kSeriesUnwritten);
        }
        o.series.reset();
        o.scene.reset();
        o.series_written = true;
      }
      if (options.memory_limit_mb > 0 && o.row.message == "out of memory")
        o.row.message = "over the memory limit of " + std::to_string(options.memory_limit_mb) +
                        " MB (" + o.row.message + ")";
      return encodeOutcome(o);
    });
    IsolatedRuns runs(processes, x, plan.todo, options);
    ran = collectRuns(runs, paths, journal, output, summary, options);
  } else {
    WorkerPool<Outcome> pool(options.jobs, plan.todo.size(), options.stop);
    pool.start([&](std::size_t k) {
      const RunPoint p = x.point(plan.todo[k]);
      return executeRun(
          x, combinations, p, [&pool] { return pool.stopping(); }, options);
    });
    ran = collectRuns(pool, paths, journal, output, summary, options);
  }
  output.write();
  summary.done = output.size();
  summary.interrupted = output.size() < plan.total;
  const double elapsed = secondsSince(t0);
  summary.runs_per_second = elapsed > 0.0 ? static_cast<double>(ran) / elapsed : 0.0;
  if (!summary.interrupted) {
    // The output holds everything; the journal and the parts are no longer needed.
    std::error_code ec;
    fs::remove(paths.journal, ec);
    fs::remove_all(paths.parts, ec);
  }
  return summary;
}

}  // namespace formsim
