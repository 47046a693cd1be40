// The sweep file (docs/hdf5_layout.md, "Sweep file"): one row per finished run as /runs columns,
// the experiment it came from as root attributes, and optionally each run's series under
// /series/<index>. The row types are shared by sweep, merge, info, export and the journal.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "core/enum_names.hpp"
#include "io/atomic_write.hpp"
#include "io/metric_values.hpp"

namespace formsim {

/// One value of a swept key: its YAML text (what goes into the scenario) and, when it is a
/// number, the number (what goes into a double column).
struct SweepValue {
  std::string text;
  bool numeric = false;
  double number = 0.0;

  static SweepValue fromNumber(double v);
  static SweepValue fromText(const std::string& yaml_text);
  bool operator==(const SweepValue& o) const;
};

/// Shortest text that reads back as exactly `v` ("0.35", "1e-05", "nan").
std::string exactText(double v);

/// How a run ended under the experiment's break criteria (docs/batch.md, "Statuses").
enum class RunStatus { ok, broken, failed };

/// The one spelling of each status, indexed by RunStatus; it is what files store.
inline constexpr std::array<std::string_view, 3> kRunStatusNames = {"ok", "broken", "failed"};

constexpr std::string_view toString(RunStatus s) { return enumName(kRunStatusNames, s); }
/// The status spelled `text`, or nullopt when it is none.
constexpr std::optional<RunStatus> parseRunStatus(std::string_view text) {
  return parseEnum<RunStatus>(kRunStatusNames, text);
}
inline std::ostream& operator<<(std::ostream& os, RunStatus s) { return os << toString(s); }

/// Why a broken run broke, most specific first: when several criteria hit, the earliest in
/// this order is the run's cause (a stalled follower also loses the formation; a collision can
/// make it fall back). Messages are `cause: detail` pieces joined by "; "; the cause column is
/// derived from them, so it needs no field of its own in the journal.
enum class BreakCause {
  none,       ///< not broken
  timeout,    ///< the per-run wall-time limit
  collision,  ///< `collision:` or a bound with `cause: collision`
  /// `never_localized:`; a robot with AMCL was never localized (time_to_localize infinite):
  /// before stalling, since a robot that never trusted its estimate cannot finish
  never_localized,
  stalled_at_track_end,  ///< ended by the duration; some robot finished, another did not
  never_finished,        ///< ended by the duration; no robot finished
  lost_formation,        ///< a bound with `cause: lost_formation`
  metric_bound,          ///< any other metric bound
};
inline constexpr std::array<std::string_view, 8> kBreakCauseNames = {"",
                                                                     "timeout",
                                                                     "collision",
                                                                     "never_localized",
                                                                     "stalled_at_track_end",
                                                                     "never_finished",
                                                                     "lost_formation",
                                                                     "metric_bound"};
constexpr std::string_view toString(BreakCause c) { return enumName(kBreakCauseNames, c); }
constexpr std::optional<BreakCause> parseBreakCause(std::string_view text) {
  return parseEnum<BreakCause>(kBreakCauseNames, text);
}
/// The cause of a broken run from its message (BreakCause::none when no piece names one).
BreakCause breakCause(std::string_view message);

/// One finished run.
struct RunRow {
  std::uint64_t index = 0;
  std::uint64_t seed = 0;
  std::vector<SweepValue> params;  ///< in the file's param key order
  MetricValues metrics;            ///< "robot/metric" -> value
  RunStatus status = RunStatus::ok;
  std::string message;     ///< why it broke or failed, empty when ok
  double wall_time = 0.0;  ///< s, not part of determinism
  /// Simulated ticks the run took (to its end or its break); 0 when not known: a failed run,
  /// or a file or journal written before formsim recorded them.
  std::uint64_t ticks = 0;

  /// Why it broke (none unless broken), from the message.
  BreakCause cause() const {
    return status == RunStatus::broken ? breakCause(message) : BreakCause::none;
  }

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

/// Where a run's series are stored: the object `object` (a run group) in file `file`.
struct SeriesRef {
  std::string file;
  std::string object;  ///< "/" for a series part file, "/series/<index>" in a sweep file
  bool operator==(const SeriesRef& o) const { return file == o.file && object == o.object; }
};

struct SweepTable {
  SweepAttrs attrs;
  std::vector<std::string> param_keys;
  std::vector<bool> param_numeric;  ///< column type per key: double when true, else string
  std::vector<RunRow> rows;
  /// Run index -> its series. Read: the file's own /series/<index>; written: copied from there.
  std::map<std::uint64_t, SeriesRef> series;
};

/// Writes a complete sweep file at `path` with writeAtomically: root attributes, /runs with rows
/// in the given order, and /series/<i> copied from each of `table.series` (which may name `path`
/// itself: the old file stays readable until the rename). The metric columns are the union over
/// rows, NaN where a row lacks one.
/// Replace::never: see writeAtomically.
void writeSweepFile(const std::string& path, const SweepTable& table,
                    Replace replace = Replace::allowed);

/// Reads a sweep file's attributes and /runs rows (in stored order) and lists its series.
/// Throws ConfigError when the file is not a formsim sweep file.
SweepTable readSweepFile(const std::string& path);

/// Reads only the root attributes of a sweep file.
SweepAttrs readSweepAttrs(const std::string& path);

/// Reads `path` as readSweepFile does and then every object in it (but /series unless
/// `with_series`): what a child process does with an untrusted sweep file
/// (io/sandboxed_read.hpp) before formsim reads it for real.
void checkSweepFile(const std::string& path, bool with_series = true);

/// checkSweepFile of each of `paths` in one child process (readInChild). `with_series` for a
/// caller that copies the series (merge, resume), not for one that reads /runs only (export).
void checkSweepFilesInChild(const std::vector<std::string>& paths, bool with_series = true);

/// Column names of /runs in export order: index, seed, params/..., metrics/..., status,
/// message, wall_time, ticks.
std::vector<std::string> columnNames(const SweepTable& table);

}  // namespace formsim
