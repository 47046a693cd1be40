// A sweep's run row as text, in the two forms formsim has of it, each written in one place:
// - the record, exact and machine-read: one line the sweep journal stores and an isolated run's
//   child process sends to its parent (docs/batch.md, "Journal");
// - the summary, for people: the line `formsim info` prints for a run of a sweep.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "io/sweep_file.hpp"

namespace formsim {

/// `row` as one line without its newline: "run", index, seed, status, wall time, message, the
/// metric count, then each metric's name and value, separated by tabs. Doubles are hex-exact
/// (%a); a field's %, tab, CR and LF are percent-escaped (%25, %09, %0D, %0A). The params are
/// left out: they follow from the index.
std::string runRowRecord(const RunRow& row);

/// The row of a runRowRecord line (params empty), or nullopt when `text` is not one.
std::optional<RunRow> parseRunRowRecord(std::string_view text);

/// The swept values of `row` as "key=value ..." in `table`'s key order, numbers to 6 digits.
std::string runRowParams(const SweepTable& table, const RunRow& row);

/// `row` for a person, one line without its newline: index and seed right-aligned in 5
/// characters, the status left-aligned in 7, then the swept values and the message
/// ("   12     3 broken  gain=0.5: collision of a and b at t = 3.2 s").
std::string runRowSummary(const SweepTable& table, const RunRow& row);

/// What a summary line's columns are, for the line above a list of them.
inline constexpr const char* kRunRowSummaryColumns = "index, seed, status: message";

}  // namespace formsim
