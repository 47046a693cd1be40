// The first part of a sweep: what an earlier attempt left behind (output, journal, series parts)
// and which runs of this shard remain. Decided before any run starts or any file is touched.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "batch/experiment.hpp"
#include "io/journal.hpp"
#include "io/sweep_file.hpp"

namespace formsim {

/// Where a sweep writing `output` keeps its side files (docs/batch.md, "Crash safety").
struct SweepPaths {
  explicit SweepPaths(const std::string& output_path)
      : output(output_path), journal(output_path + ".journal"), parts(output_path + ".series.d") {}
  std::string output;
  std::string journal;  ///< one line per finished run
  std::string parts;    ///< folder of series parts, <index>.h5 each
  std::string part(std::uint64_t index) const;
};

/// Which runs of a shard `k` of `n` (1-based) exist.
struct ShardOf {
  std::size_t k = 1, n = 1;
  bool contains(std::uint64_t index) const { return index % n == k - 1; }
  std::string id() const { return std::to_string(k) + "/" + std::to_string(n); }
  /// The sweep file's `shard` attribute: empty when not sharded.
  std::string attr() const { return n > 1 ? id() : std::string(); }
};

/// How to go on from what exists.
struct ResumeMode {
  bool resume = false;  ///< take over the runs an earlier attempt finished
  bool force = false;   ///< start over whatever exists (with resume: over files that mismatch)
  bool series = false;  ///< runs must have their series; a done run without them is run again
  bool retry_failed = false;  ///< a run recorded `failed` is run again instead of kept
};

struct ResumePlan {
  std::size_t total = 0;                      ///< runs of this shard
  std::map<std::uint64_t, RunRow> done;       ///< taken over; params and seed from the index
  std::map<std::uint64_t, SeriesRef> series;  ///< where the series of done runs are
  std::vector<std::uint64_t> todo;            ///< this shard's runs still to run, ascending
  std::optional<JournalContents> journal;     ///< continue it; nullopt: create a new one
  bool discard_parts = false;                 ///< the series parts belong to no kept state
  bool discard_journal = false;               ///< a journal existed that is not continued
};

/// Reads what exists at `paths` and plans the sweep of `shard` of `experiment`. Throws
/// std::runtime_error when an output or journal exists without resume or force, or (without
/// force) belongs to another experiment or shard, or the journal is not a formsim journal.
ResumePlan planResume(const Experiment& experiment, const ShardOf& shard, const ResumeMode& mode,
                      const SweepPaths& paths);

/// Removes the journal and series parts the plan does not keep, and makes the parts folder
/// when runs with series remain.
void prepareSideFiles(const ResumePlan& plan, const ResumeMode& mode, const SweepPaths& paths);

}  // namespace formsim
