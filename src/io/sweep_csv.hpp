// A sweep file's /runs as CSV (`formsim export --csv`): one header line of column names
// (columnNames order), one line per row, doubles exact (%.17g), "nan" where a metric is absent.
#pragma once

#include <ostream>
#include <set>
#include <string>

#include "io/sweep_file.hpp"

namespace formsim {

/// Writes `table` as CSV to `out`, leaving out the columns named in `omit`. Throws ConfigError
/// ("--omit") for a name that is no column.
void writeSweepCsv(std::ostream& out, const SweepTable& table, const std::set<std::string>& omit);

/// Throws ConfigError ("--omit") for a name in `omit` that is no column of `table`.
void checkOmitted(const SweepTable& table, const std::set<std::string>& omit);

/// The same into the file `path`, with writeAtomically (Replace::never unless `force`).
void writeSweepCsvFile(const std::string& path, const SweepTable& table,
                       const std::set<std::string>& omit, bool force);

}  // namespace formsim
