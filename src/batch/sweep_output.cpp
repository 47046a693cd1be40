#include "batch/sweep_output.hpp"

#include "io/version.hpp"

namespace formsim {

SweepTable sweepHeader(const Experiment& x, const std::string& shard_attr) {
  SweepTable t;
  t.attrs = {kVersion, kGitRevision, x.resolved_yaml, x.hashHex(),
             x.file,   x.base_yaml,  x.runCount(),    shard_attr};
  t.param_keys = x.sweptKeys();
  t.param_numeric = x.numericKeys();
  return t;
}

SweepOutput::SweepOutput(std::string path, SweepTable header, std::map<std::uint64_t, RunRow> rows,
                         std::map<std::uint64_t, SeriesRef> series)
    : path_(std::move(path)),
      table_(std::move(header)),
      rows_(std::move(rows)),
      series_(std::move(series)) {
  table_.rows.clear();
  table_.series.clear();
}

void SweepOutput::add(RunRow row, std::optional<SeriesRef> series) {
  const std::uint64_t i = row.index;
  if (series) series_[i] = std::move(*series);
  rows_[i] = std::move(row);
}

void SweepOutput::write() {
  table_.rows.clear();
  for (const auto& [i, r] : rows_) table_.rows.push_back(r);
  table_.series = series_;
  writeSweepFile(path_, table_);
  table_.rows.clear();
  for (auto& [i, ref] : series_) ref = {path_, "/series/" + std::to_string(i)};
}

}  // namespace formsim
