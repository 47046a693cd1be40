// formsim sweep: every run of an experiment (or of one shard of it) on a pool of threads,
// journaled as each finishes and written as one sweep file (docs/batch.md). A run's row depends
// only on its parameters and seed, never on the thread count, the order or the shard.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "batch/experiment.hpp"
#include "io/sweep_file.hpp"
#include "sim/result.hpp"

namespace formsim {

struct SweepOptions {
  std::string experiment_file;
  std::string output;
  ExperimentOptions experiment;
  std::size_t jobs = 0;              ///< worker threads, 0 = every core
  std::size_t shard_k = 1;           ///< this shard, 1..shard_n
  std::size_t shard_n = 1;           ///< number of shards; runs with index % N == K - 1 are ours
  bool resume = false;               ///< continue from the journal / output of an earlier attempt
  bool force = false;                ///< start over whatever exists
  bool series = false;               ///< keep each run's time series under /series/<index>
  double checkpoint_seconds = 60.0;  ///< rewrite the output this often while running
  bool progress = true;              ///< report progress on stderr
  bool retry_failed = false;         ///< with resume: run the runs recorded `failed` again
  /// Each run in its own child process (docs/batch.md, "One bad run fails that run only"): an
  /// abort (a Box2D assertion), a crash or a limit ends that run alone, recorded `failed`.
  bool isolate = false;
  double time_limit = 0.0;  ///< wall seconds per run, 0 = none; over it the run is `failed`
  std::uint64_t memory_limit_mb = 0;  ///< address space per run (needs isolate), 0 = none
  /// Set (e.g. by SIGINT) to stop: runs in flight are abandoned, done ones are written.
  const std::atomic<bool>* stop = nullptr;
  /// Called in the worker before each run; an exception fails that run (tests use it).
  std::function<void(const RunPoint&)> before_run;
  /// Called once the experiment is loaded and the plan made, before the first file is touched
  /// (the CLI defers SIGINT/SIGTERM from here on, so that a signal stops the sweep cleanly).
  std::function<void()> files_next;
};

struct SweepSummary {
  std::size_t total = 0;    ///< runs of this shard
  std::size_t done = 0;     ///< runs in the output file
  std::size_t resumed = 0;  ///< of which taken over from an earlier attempt
  std::size_t ok = 0, broken = 0, failed = 0;
  double runs_per_second = 0.0;  ///< runs done in this session / its wall time
  bool interrupted = false;
};

/// Runs the sweep. Throws ConfigError for a bad experiment and std::runtime_error when the
/// output may not be written (exists without --resume/--force, another experiment's files).
SweepSummary runSweep(const SweepOptions& options);

/// Status and message of a completed run under the experiment's break criteria: failed for a
/// NaN metric, broken for a criterion hit, else ok.
void classifyRun(const BreakCriteria& criteria, const RunResult& result, bool timed_out,
                 RunRow& row);

/// Parses "K/N" (1 <= K <= N <= 10^6, decimal digits only). Throws ConfigError("--shard", ...).
std::pair<std::size_t, std::size_t> parseShard(const std::string& text);

}  // namespace formsim
