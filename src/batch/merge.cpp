#include "batch/merge.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "core/config_error.hpp"
#include "io/output_path.hpp"
#include "io/sweep_file.hpp"

namespace formsim {

std::string indexList(const std::vector<std::uint64_t>& indices, std::size_t max_items) {
  std::string out;
  std::size_t items = 0;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (items == max_items) {
      out += ", ...";
      break;
    }
    if (!out.empty()) out += ", ";
    out += std::to_string(indices[i]);
    if (j > i) {
      out += '-';
      out += std::to_string(indices[j]);
    }
    ++items;
    i = j + 1;
  }
  return out;
}

namespace {

// Every run of the experiment exactly once, else a ConfigError naming the missing, duplicated
// and foreign runs.
void checkCoverage(std::uint64_t run_count,
                   std::map<std::uint64_t, std::vector<std::string>>& where) {
  std::vector<std::uint64_t> missing, duplicated;
  for (std::uint64_t i = 0; i < run_count; ++i) {
    const auto it = where.find(i);
    if (it == where.end())
      missing.push_back(i);
    else if (it->second.size() > 1)
      duplicated.push_back(i);
  }
  std::vector<std::uint64_t> foreign;
  for (const auto& [i, files] : where)
    if (i >= run_count) foreign.push_back(i);
  if (!missing.empty() || !duplicated.empty() || !foreign.empty()) {
    std::string message =
        "the parts do not cover the " + std::to_string(run_count) + " runs exactly once:";
    if (!missing.empty())
      message += " missing run" + std::string(missing.size() > 1 ? "s " : " ") +
                 indexList(missing) + " (" + std::to_string(missing.size()) + ");";
    if (!duplicated.empty()) {
      message += " duplicated run" + std::string(duplicated.size() > 1 ? "s " : " ") +
                 indexList(duplicated) + " (run " + std::to_string(duplicated.front()) + " in";
      for (const std::string& f : where[duplicated.front()]) message += " " + f;
      message += ");";
    }
    if (!foreign.empty()) message += " runs beyond run_count: " + indexList(foreign) + ";";
    message.pop_back();
    throw ConfigError("", 0, "", message);
  }
}

}  // namespace

MergeSummary mergeSweepFiles(const std::vector<std::string>& parts, const std::string& output,
                             bool force, const std::function<void()>& writing_next) {
  if (parts.empty()) throw ConfigError("", 0, "", "merge needs at least one part");
  checkOutputPath(output, force);

  // Parts come from other machines and crashed jobs: a damaged one must not crash formsim.
  checkSweepFilesInChild(parts);
  SweepTable merged;
  std::map<std::uint64_t, std::vector<std::string>> where;  // run index -> parts holding it
  for (const std::string& part : parts) {
    SweepTable t = readSweepFile(part);
    if (merged.attrs.experiment_hash.empty()) {
      merged.attrs = t.attrs;
      merged.attrs.shard.clear();
      merged.param_keys = t.param_keys;
      merged.param_numeric = t.param_numeric;
    } else if (t.attrs.experiment_hash != merged.attrs.experiment_hash) {
      throw ConfigError(part, 0, "",
                        "experiment hash " + t.attrs.experiment_hash + " differs from " +
                            merged.attrs.experiment_hash + " of " + parts.front() +
                            ": the parts come from different experiments");
    } else if (t.param_keys != merged.param_keys) {
      throw ConfigError(part, 0, "", "its swept keys differ from those of " + parts.front());
    }
    for (std::size_t k = 0; k < t.param_numeric.size(); ++k)
      if (!t.param_numeric[k]) merged.param_numeric[k] = false;
    for (RunRow& r : t.rows) {
      where[r.index].push_back(part);
      merged.rows.push_back(std::move(r));
    }
    merged.series.merge(t.series);  // a run's series from the first part that has it
  }

  checkCoverage(merged.attrs.run_count, where);

  std::sort(merged.rows.begin(), merged.rows.end(),
            [](const RunRow& a, const RunRow& b) { return a.index < b.index; });
  if (writing_next) writing_next();
  writeSweepFile(output, merged, force ? Replace::allowed : Replace::never);
  return {parts.size(), merged.rows.size()};
}

}  // namespace formsim
