// The rows of a sweep: one per finished run, and the sweep file that holds them as /runs
// columns (docs/hdf5_layout.md, "Sweep file"). Shared by sweep, merge, info and export.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "batch/experiment.hpp"
#include "batch/metric_values.hpp"

namespace formsim {

/// One finished run.
struct RunRow {
  std::uint64_t index = 0;
  std::uint64_t seed = 0;
  std::vector<SweepValue> params;  ///< in the file's param key order
  MetricValues metrics;            ///< "robot/metric" -> value
  std::string status;              ///< ok | broken | failed
  std::string message;             ///< why it broke or failed, empty when ok
  double wall_time = 0.0;          ///< s, not part of determinism

  /// Equal in everything but wall_time (NaN equals NaN).
  bool sameResult(const RunRow& o) const;
};

/// The root attributes of a sweep file.
struct SweepAttrs {
  std::string formsim_version;
  std::string git_revision;
  std::string experiment;       ///< resolved experiment YAML
  std::string experiment_hash;  ///< 16 hex digits
  std::string experiment_file;
  std::string base_scenario;    ///< resolved base scenario YAML
  std::uint64_t run_count = 0;  ///< runs of the whole experiment
  std::string shard;            ///< "K/N", empty when not a shard
};

struct SweepTable {
  SweepAttrs attrs;
  std::vector<std::string> param_keys;
  std::vector<bool> param_numeric;  ///< column type per key: double when true, else string
  std::vector<RunRow> rows;
  std::vector<std::uint64_t> series;  ///< run indices that have /series/<index>
};

/// Copies run `index`'s series into `dest` (a fresh group /series/<index>).
using SeriesCopier = std::function<void(std::uint64_t index, hid_t dest)>;

/// Writes a complete sweep file at `path` (truncating): root attributes, /runs with rows in the
/// given order, and /series/<i> for each index in `table.series` via `copier`. The metric columns
/// are the union over rows, NaN where a row lacks one.
void writeSweepFile(const std::string& path, const SweepTable& table,
                    const SeriesCopier& copier = {});

/// Writes `table` to `path` atomically: a temporary file in the same folder, flushed, fsync'd and
/// renamed over `path`.
void writeSweepFileAtomic(const std::string& path, const SweepTable& table,
                          const SeriesCopier& copier = {});

/// Reads a sweep file's attributes and /runs rows (in stored order). Throws ConfigError when
/// the file is not a formsim sweep file.
SweepTable readSweepFile(const std::string& path);

/// Reads only the root attributes of a sweep file.
SweepAttrs readSweepAttrs(const std::string& path);

/// Copies the object at `src_path` in file `src_file` to `dest_name` under `dest_parent`.
void copyObject(const std::string& src_file, const std::string& src_path, hid_t dest_parent,
                const std::string& dest_name);

/// The kind root attribute of a formsim file ("run", "sweep"), or throws ConfigError.
std::string fileKind(const std::string& path);

/// Column names of /runs in export order: index, seed, params/..., metrics/..., status,
/// message, wall_time.
std::vector<std::string> columnNames(const SweepTable& table);

/// "0, 3-7, 9": compact list of indices for messages.
std::string indexList(const std::vector<std::uint64_t>& indices, std::size_t max_items = 20);

}  // namespace formsim
