#include "io/sweep_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/config_error.hpp"
#include "io/atomic_write.hpp"
#include "io/csv.hpp"

namespace formsim {

namespace {

std::string exactNumber(double v) {
  if (std::isnan(v)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

void checkOmitted(const SweepTable& t, const std::set<std::string>& omit) {
  const std::vector<std::string> names = columnNames(t);
  for (const std::string& o : omit)
    if (std::find(names.begin(), names.end(), o) == names.end())
      throw ConfigError("--omit", 0, "", "no column '" + o + "'");
}

void writeSweepCsv(std::ostream& out, const SweepTable& t, const std::set<std::string>& omit) {
  checkOmitted(t, omit);
  const std::vector<std::string> names = columnNames(t);
  CsvRecord header;
  for (const std::string& n : names)
    if (!omit.count(n)) header.add(n);
  out << header.text() << "\n";
  for (const RunRow& r : t.rows) {
    CsvRecord line;
    const auto add = [&](const std::string& name, const std::string& value) {
      if (!omit.count(name)) line.add(value);
    };
    add("index", std::to_string(r.index));
    add("seed", std::to_string(r.seed));
    for (std::size_t k = 0; k < t.param_keys.size(); ++k)
      add("params/" + t.param_keys[k],
          t.param_numeric[k] ? exactNumber(r.params[k].number) : r.params[k].text);
    for (const std::string& n : names) {
      if (n.rfind("metrics/", 0) != 0) continue;
      const auto it = r.metrics.find(n.substr(8));
      add(n, exactNumber(it == r.metrics.end() ? NAN : it->second));
    }
    add("status", std::string(toString(r.status)));
    add("message", r.message);
    add("cause", std::string(toString(r.cause())));
    add("wall_time", exactNumber(r.wall_time));
    add("ticks", std::to_string(r.ticks));
    out << line.text() << "\n";
  }
}

void writeSweepCsvFile(const std::string& path, const SweepTable& table,
                       const std::set<std::string>& omit, bool force) {
  checkOmitted(table, omit);
  writeAtomically(
      path,
      [&](const std::string& tmp) {
        // Built in memory and written in one go, so that a failed write names its reason.
        std::ostringstream out;
        writeSweepCsv(out, table, omit);
        writeFileBytes(tmp, out.str());
      },
      force ? Replace::allowed : Replace::never);
}

}  // namespace formsim
