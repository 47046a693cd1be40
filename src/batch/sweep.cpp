#include "batch/sweep.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "core/config_error.hpp"
#include "io/journal.hpp"
#include "io/run_file.hpp"
#include "io/version.hpp"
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
  const std::string shard_attr =
      options.shard_n > 1 ? std::to_string(options.shard_k) + "/" + std::to_string(options.shard_n)
                          : "";
  const std::string shard_id =
      std::to_string(options.shard_k) + "/" + std::to_string(options.shard_n);
  const std::string& output = options.output;
  const std::string journal_path = output + ".journal";
  const std::string parts_dir = output + ".series.d";
  const fs::path out_dir = fs::path(output).parent_path();
  if (!out_dir.empty() && !fs::is_directory(out_dir))
    throw std::runtime_error("output folder " + out_dir.string() + " does not exist");

  // What exists decides: refuse, start over, or take over the runs already done.
  const bool have_output = fs::exists(output), have_journal = fs::exists(journal_path);
  if (!options.resume && !options.force && (have_output || have_journal))
    throw std::runtime_error((have_output ? output : journal_path) +
                             " exists; pass --resume to continue that sweep or --force to start "
                             "over");
  std::map<std::uint64_t, RunRow> done;
  std::optional<JournalContents> journal_contents;
  std::map<std::uint64_t, SeriesRef> output_series;  // the previous output's series
  bool use_output = false;
  if (options.resume) {
    const auto mismatch = [&](const std::string& file, const std::string& hash,
                              const std::string& shard, const std::string& want_shard) {
      if (hash == x.hashHex() && shard == want_shard) return false;
      if (options.force) return true;
      throw std::runtime_error(
          file + " belongs to " +
          (hash != x.hashHex()
               ? "another experiment (hash " + hash + ", this one " + x.hashHex() + ")"
               : "shard '" + shard + "', not '" + want_shard + "'") +
          "; pass --force to start over");
    };
    if (have_output) {
      const SweepAttrs a = readSweepAttrs(output);
      use_output = !mismatch(output, a.experiment_hash, a.shard, shard_attr);
    }
    if (have_journal) {
      JournalContents c = readJournal(journal_path);
      if (!c.has_header && !options.force)
        throw std::runtime_error(journal_path +
                                 " is not a formsim journal; pass --force to "
                                 "start over");
      if (c.has_header &&
          !mismatch(journal_path, c.header.experiment_hash, c.header.shard, shard_id))
        journal_contents = std::move(c);
    }
    if (use_output) {
      SweepTable previous = readSweepFile(output);
      for (RunRow& r : previous.rows) done[r.index] = std::move(r);
      output_series = std::move(previous.series);
    }
    if (journal_contents)
      for (const RunRow& r : journal_contents->rows) done[r.index] = r;
  }
  if (!journal_contents) {
    // Starting over (or resuming from the output alone): old partial state is discarded.
    std::error_code ec;
    fs::remove(journal_path, ec);
    if (!use_output) fs::remove_all(parts_dir, ec);
  }

  // Only rows of this shard count; their params follow from the index.
  const std::uint64_t run_count = x.runCount();
  std::vector<std::size_t> todo;
  std::size_t total = 0;
  for (std::size_t i = options.shard_k - 1; i < run_count; i += options.shard_n) ++total;
  for (auto it = done.begin(); it != done.end();) {
    if (it->first >= run_count || it->first % options.shard_n != options.shard_k - 1) {
      it = done.erase(it);
      continue;
    }
    it->second.params = x.values(x.point(it->first).combination);
    it->second.seed = x.point(it->first).seed;
    ++it;
  }
  // Series come from a part file or the previous output; a run asked for with --series whose
  // series is nowhere is run again (its row comes out the same).
  const auto partOf = [&](std::uint64_t i) {
    return (fs::path(parts_dir) / (std::to_string(i) + ".h5")).string();
  };
  std::map<std::uint64_t, SeriesRef> series_source;
  for (auto it = done.begin(); it != done.end();) {
    const std::uint64_t i = it->first;
    if (fs::exists(partOf(i)))
      series_source[i] = {partOf(i), "/"};
    else if (output_series.count(i))
      series_source[i] = output_series.at(i);
    if (options.series && !series_source.count(i)) {
      it = done.erase(it);
      continue;
    }
    ++it;
  }
  for (std::size_t i = options.shard_k - 1; i < run_count; i += options.shard_n)
    if (!done.count(i)) todo.push_back(i);
  if (options.series && !todo.empty()) fs::create_directories(parts_dir);

  Journal journal = journal_contents
                        ? Journal::reopen(journal_path, journal_contents->valid_bytes)
                        : Journal::create(journal_path, {x.hashHex(), shard_id, run_count});
  SweepSummary summary;
  summary.total = total;
  summary.resumed = done.size();

  SweepTable table;
  table.attrs = {kVersion, kGitRevision, x.resolved_yaml, x.hashHex(),
                 x.file,   x.base_yaml,  run_count,       shard_attr};
  table.param_keys = x.sweptKeys();
  table.param_numeric = x.numericKeys();
  // The output is replaced atomically, so the previous one stays readable as a series source
  // until the rename.
  const auto writeOutput = [&] {
    table.rows.clear();
    for (const auto& [i, r] : done) table.rows.push_back(r);
    table.series = series_source;
    writeSweepFile(output, table);
    // Everything now lives in the output.
    for (auto& [i, src] : series_source) src = {output, "/series/" + std::to_string(i)};
  };

  // Workers take the next index to run; the main thread alone writes files.
  std::atomic<bool> halt{false};
  const auto stopping = [&] { return halt.load() || (options.stop && options.stop->load()); };
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<Outcome> queue;
  std::atomic<std::size_t> next{0};
  std::size_t jobs =
      options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = std::min(jobs, std::max<std::size_t>(todo.size(), 1));
  std::size_t running = jobs;
  std::vector<std::thread> workers;
  for (std::size_t w = 0; w < jobs && !todo.empty(); ++w)
    workers.emplace_back([&] {
      while (!stopping()) {
        const std::size_t k = next.fetch_add(1);
        if (k >= todo.size()) break;
        const RunPoint p = x.point(todo[k]);
        Outcome o = executeRun(x, combinations[p.combination], p, registry, stopping, options);
        const std::lock_guard<std::mutex> lock(mutex);
        queue.push_back(std::move(o));
        ready.notify_one();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      --running;
      ready.notify_one();
    });
  if (workers.empty()) running = 0;

  const auto count = [&](const RunRow& r) {
    if (r.status == RunStatus::ok) ++summary.ok;
    if (r.status == RunStatus::broken) ++summary.broken;
    if (r.status == RunStatus::failed) ++summary.failed;
  };
  for (const auto& [i, r] : done) count(r);
  Progress progress(options.progress, total, done.size());
  const Clock::time_point t0 = Clock::now();
  Clock::time_point last_checkpoint = t0;
  std::size_t ran = 0;
  try {
    while (true) {
      std::deque<Outcome> batch;
      bool finished = false;
      {
        std::unique_lock<std::mutex> lock(mutex);
        ready.wait_for(lock, std::chrono::milliseconds(200),
                       [&] { return !queue.empty() || running == 0; });
        batch.swap(queue);
        finished = running == 0 && queue.empty();
      }
      // Series part, then the journal line: once journaled, a run is done for good.
      for (Outcome& o : batch) {
        if (o.abandoned) continue;
        if (o.series) {
          writeSeriesPart(partOf(o.row.index), *o.series);
          series_source[o.row.index] = {partOf(o.row.index), "/"};
        }
        journal.append(o.row);
        count(o.row);
        ++ran;
        done[o.row.index] = std::move(o.row);
      }
      progress.update(done.size(), summary.failed, summary.broken, false);
      if (finished) break;
      if (options.checkpoint_seconds > 0.0 &&
          secondsSince(last_checkpoint) > options.checkpoint_seconds) {
        writeOutput();
        last_checkpoint = Clock::now();
      }
    }
  } catch (...) {
    halt = true;
    for (std::thread& t : workers) t.join();
    throw;
  }
  for (std::thread& t : workers) t.join();
  progress.update(done.size(), summary.failed, summary.broken, true);

  writeOutput();
  summary.done = done.size();
  summary.interrupted = done.size() < total;
  const double elapsed = secondsSince(t0);
  summary.runs_per_second = elapsed > 0.0 ? static_cast<double>(ran) / elapsed : 0.0;
  if (!summary.interrupted) {
    // The output holds everything; the journal and the parts are no longer needed.
    std::error_code ec;
    fs::remove(journal_path, ec);
    fs::remove_all(parts_dir, ec);
  }
  return summary;
}

}  // namespace formsim
