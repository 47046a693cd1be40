#include "batch/sweep.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "batch/resume_plan.hpp"
#include "batch/sweep_output.hpp"
#include "batch/worker_pool.hpp"
#include "core/config_error.hpp"
#include "io/journal.hpp"
#include "io/output_path.hpp"
#include "io/run_file.hpp"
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
  bool abandoned = false;  // stopped mid-run: not recorded, rerun on --resume
};

Outcome executeRun(const Experiment& x, const ScenarioSpec& combination, const RunPoint& p,
                   const ControllerRegistry& registry, const std::function<bool()>& stopping,
                   const SweepOptions& options) {
  const Clock::time_point t0 = Clock::now();
  Outcome out;
  RunRow& row = out.row;
  row.index = p.index;
  row.seed = p.seed;
  row.params = x.values(p.combination);
  try {
    if (options.before_run) options.before_run(p);
    // The combination was loaded once; a run differs from it only in the seed, which the
    // loader stores and nothing else reads at load time.
    ScenarioSpec spec = combination;
    spec.seed = p.seed;
    Simulation sim(spec, registry);
    bool timed_out = false;
    for (std::uint64_t steps = 1; !sim.done(); ++steps) {
      sim.step();
      if (steps % 256 != 0) continue;
      if (stopping()) {
        out.abandoned = true;
        return out;
      }
      if (x.criteria.timeout > 0.0 && secondsSince(t0) > x.criteria.timeout) {
        timed_out = true;
        break;
      }
    }
    RunResult result = sim.result();
    for (const RobotResult& r : result.robots)
      for (const auto& [k, v] : r.metrics) row.metrics[r.name + "/" + k] = v;
    classifyRun(x.criteria, result, timed_out, row);
    if (timed_out)
      row.message = "timeout: over " + exactText(x.criteria.timeout) + " s of wall time at t = " +
                    fmt("%.2f", static_cast<double>(result.ticks) * spec.dt) + " s" +
                    (row.message.empty() ? "" : "; " + row.message);
    if (options.series) out.series = std::move(result);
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
std::size_t collectRuns(WorkerPool<Outcome>& pool, const SweepPaths& paths, Journal& journal,
                        SweepOutput& output, SweepSummary& summary, const SweepOptions& options) {
  Progress progress(options.progress, summary.total, output.size());
  Clock::time_point last_checkpoint = Clock::now();
  std::size_t ran = 0;
  bool finished = false;
  while (!finished) {
    for (Outcome& o : pool.collect(std::chrono::milliseconds(200), finished)) {
      if (o.abandoned) continue;
      std::optional<SeriesRef> series;
      if (o.series) {
        writeSeriesPart(paths.part(o.row.index), *o.series);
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
  pool.join();
  progress.update(output.size(), summary.failed, summary.broken, true);
  return ran;
}

}  // namespace

std::pair<std::size_t, std::size_t> parseShard(const std::string& text) {
  std::size_t k = 0, n = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%zu/%zu%c", &k, &n, &extra) != 2 || n < 1 || k < 1 || k > n)
    throw ConfigError("--shard", 0, "", "expected K/N with 1 <= K <= N, got '" + text + "'");
  return {k, n};
}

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
        if (std::isnan(v)) nan += (nan.empty() ? "" : ", ") + r.name + "/" + k;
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
  if (criteria.never_finished && result.end_reason != EndReason::finished && !timed_out)
    reasons.push_back("never finished: ended by the duration");
  for (const MetricBound& b : criteria.bounds) {
    const auto m = row.metrics.find(b.name());
    if (m == row.metrics.end()) {
      row.status = RunStatus::failed;
      row.message = "break metric " + b.name() + " is not produced by this run";
      return;
    }
    if (b.below && m->second < *b.below)
      reasons.push_back(b.name() + " " + fmt("%.6g", m->second) + " below " + exactText(*b.below));
    if (b.above && m->second > *b.above)
      reasons.push_back(b.name() + " " + fmt("%.6g", m->second) + " above " + exactText(*b.above));
  }
  if (reasons.empty()) return;
  row.status = RunStatus::broken;
  for (const std::string& r : reasons)
    if (!r.empty()) row.message += (row.message.empty() ? "" : "; ") + r;
}

SweepSummary runSweep(const SweepOptions& options) {
  // Load and validate everything before touching any file.
  ControllerRegistry registry = builtinControllers();
  const Experiment x = loadExperiment(options.experiment_file, options.experiment, registry);
  const std::vector<ScenarioSpec> combinations = loadCombinations(x, registry);
  // A bad output path is bad input, found before any run; an existing output is planResume's.
  checkOutputPath(options.output, true);

  // What exists decides: refuse, start over, or take over the runs already done.
  const SweepPaths paths(options.output);
  const ShardOf shard{options.shard_k, options.shard_n};
  const ResumeMode mode{options.resume, options.force, options.series};
  ResumePlan plan = planResume(x, shard, mode, paths);
  prepareSideFiles(plan, mode, paths);
  Journal journal = plan.journal
                        ? Journal::reopen(paths.journal, plan.journal->valid_bytes)
                        : Journal::create(paths.journal, {x.hashHex(), shard.id(), x.runCount()});
  SweepSummary summary;
  summary.total = plan.total;
  summary.resumed = plan.done.size();
  for (const auto& [i, r] : plan.done) count(r, summary);
  SweepOutput output(paths.output, sweepHeader(x, shard.attr()), std::move(plan.done),
                     std::move(plan.series));

  // Workers run the remaining runs; this thread alone writes files.
  WorkerPool<Outcome> pool(options.jobs, plan.todo.size(), options.stop);
  pool.start([&](std::size_t k) {
    const RunPoint p = x.point(plan.todo[k]);
    return executeRun(
        x, combinations[p.combination], p, registry, [&pool] { return pool.stopping(); }, options);
  });
  const Clock::time_point t0 = Clock::now();
  const std::size_t ran = collectRuns(pool, paths, journal, output, summary, options);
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
