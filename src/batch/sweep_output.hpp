// The third part of a sweep: the rows collected so far, by run index, and the sweep file they
// are written to. Rows arrive in whatever order the workers finish; the file always lists them
// by index, so it does not depend on the thread count.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "batch/experiment.hpp"
#include "io/sweep_file.hpp"

namespace formsim {

/// The root attributes and parameter columns of the sweep file of `shard_attr` ("K/N", or empty)
/// of `experiment`.
SweepTable sweepHeader(const Experiment& experiment, const std::string& shard_attr);

class SweepOutput {
 public:
  /// `header` gives the attributes and parameter columns; `rows` and `series` the runs already
  /// done (e.g. by an earlier attempt).
  SweepOutput(std::string path, SweepTable header, std::map<std::uint64_t, RunRow> rows = {},
              std::map<std::uint64_t, SeriesRef> series = {});

  /// Adds (or replaces) run `row.index`, with the place of its series if it has some.
  void add(RunRow row, std::optional<SeriesRef> series = std::nullopt);

  /// Writes every row so far, by index, and their series to the file with writeAtomically. The
  /// series then live in the file: they are copied from there on the next write.
  void write();

  const std::map<std::uint64_t, RunRow>& rows() const { return rows_; }
  std::size_t size() const { return rows_.size(); }

 private:
  std::string path_;
  SweepTable table_;
  std::map<std::uint64_t, RunRow> rows_;
  std::map<std::uint64_t, SeriesRef> series_;
};

}  // namespace formsim
