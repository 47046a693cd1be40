#include "io/sweep_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "core/config_error.hpp"
#include "io/atomic_write.hpp"
#include "io/file_kind.hpp"
#include "io/h5.hpp"
#include "io/sandboxed_read.hpp"

namespace formsim {

namespace {

std::set<std::string> metricKeys(const std::vector<RunRow>& rows) {
  std::set<std::string> keys;
  for (const RunRow& r : rows)
    for (const auto& [k, v] : r.metrics) keys.insert(k);
  return keys;
}

SweepAttrs attrsOf(const h5::Handle& f) {
  SweepAttrs a;
  const auto text = [&](const char* name) {
    return h5::hasAttr(f, name) ? h5::readStringAttr(f, name) : std::string();
  };
  a.formsim_version = text("formsim_version");
  a.git_revision = text("git_revision");
  a.experiment = text("experiment");
  a.experiment_hash = text("experiment_hash");
  a.experiment_file = text("experiment_file");
  a.base_scenario = text("base_scenario");
  a.shard = text("shard");
  if (h5::hasAttr(f, "run_count")) a.run_count = h5::readU64Attr(f, "run_count");
  return a;
}

void writeAttrs(const h5::Handle& f, const SweepAttrs& a) {
  h5::writeAttr(f, "formsim_version", a.formsim_version);
  h5::writeAttr(f, "git_revision", a.git_revision);
  h5::writeAttr(f, "kind", std::string("sweep"));
  h5::writeAttr(f, "experiment", a.experiment);
  h5::writeAttr(f, "experiment_hash", a.experiment_hash);
  h5::writeAttr(f, "experiment_file", a.experiment_file);
  h5::writeAttr(f, "base_scenario", a.base_scenario);
  h5::writeAttr(f, "run_count", a.run_count);
  if (!a.shard.empty()) h5::writeAttr(f, "shard", a.shard);
}

void writeParamColumns(const h5::Handle& runs, const SweepTable& t) {
  if (t.param_keys.empty()) return;
  h5::Handle params = h5::createGroup(runs, "params");
  for (std::size_t k = 0; k < t.param_keys.size(); ++k) {
    if (t.param_numeric[k]) {
      std::vector<double> col;
      for (const RunRow& r : t.rows) col.push_back(r.params[k].number);
      h5::writeMatrix(params, t.param_keys[k], col, t.rows.size(), 0);
    } else {
      std::vector<std::string> col;
      for (const RunRow& r : t.rows) col.push_back(r.params[k].text);
      h5::writeStrings(params, t.param_keys[k], col);
    }
  }
}

// Metric columns: the union over rows, in name order; keys sharing a robot are contiguous.
void writeMetricColumns(const h5::Handle& runs, const std::vector<RunRow>& rows) {
  h5::Handle metrics = h5::createGroup(runs, "metrics");
  std::string robot;
  h5::Handle group;
  for (const std::string& key : metricKeys(rows)) {
    const std::size_t slash = key.rfind('/');
    const std::string r = key.substr(0, slash);
    if (!group.isOpen() || r != robot) {
      robot = r;
      group = h5::createGroup(metrics, robot);
    }
    std::vector<double> col;
    col.reserve(rows.size());
    for (const RunRow& row : rows) {
      const auto it = row.metrics.find(key);
      col.push_back(it == row.metrics.end() ? NAN : it->second);
    }
    h5::writeMatrix(group, key.substr(slash + 1), col, rows.size(), 0);
  }
}

}  // namespace

BreakCause breakCause(std::string_view message) {
  BreakCause best = BreakCause::none;
  while (!message.empty()) {
    const std::size_t end = message.find("; ");
    const std::string_view piece = message.substr(0, end);
    const std::size_t colon = piece.find(':');
    if (colon != std::string_view::npos)
      if (const std::optional<BreakCause> c = parseBreakCause(piece.substr(0, colon));
          c && *c != BreakCause::none && (best == BreakCause::none || *c < best))
        best = *c;
    if (end == std::string_view::npos) break;
    message.remove_prefix(end + 2);
  }
  return best;
}

namespace {

// /runs: equal-length columns, one row per run, in the order given.
void writeRuns(const h5::Handle& f, const SweepTable& t) {
  const std::size_t n = t.rows.size();
  h5::Handle runs = h5::createGroup(f, "runs");
  std::vector<std::uint64_t> index, seed, ticks;
  std::vector<std::string> status, message, cause;
  std::vector<double> wall;
  for (const RunRow& r : t.rows) {
    index.push_back(r.index);
    seed.push_back(r.seed);
    status.emplace_back(toString(r.status));
    message.push_back(r.message);
    cause.emplace_back(toString(r.cause()));
    wall.push_back(r.wall_time);
    ticks.push_back(r.ticks);
  }
  h5::writeU64(runs, "index", index);
  h5::writeU64(runs, "seed", seed);
  writeParamColumns(runs, t);
  writeMetricColumns(runs, t.rows);
  h5::writeStrings(runs, "status", status);
  h5::writeStrings(runs, "message", message);
  // Derived from message (BreakCause), for readers that select broken runs by cause.
  h5::writeStrings(runs, "cause", cause);
  h5::writeMatrix(runs, "wall_time", wall, n, 0);
  h5::writeU64(runs, "ticks", ticks);
}

void copySeries(const h5::Handle& f, const std::map<std::uint64_t, SeriesRef>& series) {
  if (series.empty()) return;
  h5::Handle dest = h5::createGroup(f, "series");
  std::map<std::string, h5::Handle> sources;  // each source file opened once
  for (const auto& [i, ref] : series) {
    h5::Handle& src = sources[ref.file];
    if (!src.isOpen()) src = h5::openFile(ref.file, false);
    h5::copy(src, ref.object, dest, std::to_string(i));
  }
}

void checkColumn(const std::string& path, std::size_t size, std::size_t n,
                 const std::string& name) {
  if (size != n)
    throw ConfigError(path, 0, "",
                      "/runs/" + name + " has " + std::to_string(size) + " rows, /runs/index " +
                          std::to_string(n));
}

void readBaseColumns(const std::string& path, const h5::Handle& runs, SweepTable& t) {
  const std::vector<std::uint64_t> index = h5::readU64(runs, "index");
  const std::vector<std::uint64_t> seed = h5::readU64(runs, "seed");
  const std::vector<std::string> status = h5::readStrings(runs, "status");
  const std::vector<std::string> message = h5::readStrings(runs, "message");
  const std::vector<double> wall = h5::readDoubles(runs, "wall_time");
  const std::size_t n = index.size();
  const auto checkSize = [&](std::size_t size, const char* name) {
    checkColumn(path, size, n, name);
  };
  checkSize(seed.size(), "seed");
  checkSize(status.size(), "status");
  checkSize(message.size(), "message");
  checkSize(wall.size(), "wall_time");
  // Files from before formsim recorded ticks have none: their rows read 0 (unknown).
  const std::vector<std::uint64_t> ticks =
      h5::exists(runs, "ticks") ? h5::readU64(runs, "ticks") : std::vector<std::uint64_t>(n, 0);
  checkSize(ticks.size(), "ticks");
  t.rows.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::optional<RunStatus> s = parseRunStatus(status[i]);
    if (!s) throw ConfigError(path, 0, "", "/runs/status has unknown status '" + status[i] + "'");
    t.rows[i].index = index[i];
    t.rows[i].seed = seed[i];
    t.rows[i].status = *s;
    t.rows[i].message = message[i];
    t.rows[i].wall_time = wall[i];
    t.rows[i].ticks = ticks[i];
  }
}

void readParamColumns(const std::string& path, const h5::Handle& runs, SweepTable& t) {
  if (!h5::exists(runs, "params")) return;
  const std::size_t n = t.rows.size();
  h5::Handle params = h5::openGroup(runs, "params");
  for (const std::string& key : h5::children(params)) {
    t.param_keys.push_back(key);
    const bool text = h5::isStringDataset(params, key);
    t.param_numeric.push_back(!text);
    if (text) {
      const std::vector<std::string> col = h5::readStrings(params, key);
      checkColumn(path, col.size(), n, "params/" + key);
      for (std::size_t i = 0; i < n; ++i) t.rows[i].params.push_back(SweepValue::fromText(col[i]));
      // The column is a string column: its values are text even when they look numeric.
      for (std::size_t i = 0; i < n; ++i) t.rows[i].params.back().numeric = false;
    } else {
      const std::vector<double> col = h5::readDoubles(params, key);
      checkColumn(path, col.size(), n, "params/" + key);
      for (std::size_t i = 0; i < n; ++i)
        t.rows[i].params.push_back(SweepValue::fromNumber(col[i]));
    }
  }
}

void readMetricColumns(const std::string& path, const h5::Handle& runs, SweepTable& t) {
  if (!h5::exists(runs, "metrics")) return;
  h5::Handle metrics = h5::openGroup(runs, "metrics");
  for (const std::string& robot : h5::children(metrics)) {
    h5::Handle g = h5::openGroup(metrics, robot);
    for (const std::string& m : h5::children(g)) {
      const std::vector<double> col = h5::readDoubles(g, m);
      checkColumn(path, col.size(), t.rows.size(), "metrics/" + robot + "/" + m);
      for (std::size_t i = 0; i < t.rows.size(); ++i) t.rows[i].metrics[robot + "/" + m] = col[i];
    }
  }
}

}  // namespace

SweepValue SweepValue::fromNumber(double v) {
  SweepValue p;
  p.text = exactText(v);
  p.numeric = true;
  p.number = v;
  return p;
}

SweepValue SweepValue::fromText(const std::string& yaml_text) {
  SweepValue p;
  p.text = yaml_text;
  const char* begin = yaml_text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (!yaml_text.empty() && end == begin + yaml_text.size() && std::isfinite(v) &&
      yaml_text.find_first_of("xXpP") == std::string::npos) {
    p.numeric = true;
    p.number = v;
  }
  return p;
}

bool SweepValue::operator==(const SweepValue& o) const {
  if (numeric != o.numeric) return false;
  return numeric ? number == o.number : text == o.text;
}

std::string exactText(double v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

bool RunRow::sameResult(const RunRow& o) const {
  if (index != o.index || seed != o.seed || status != o.status || message != o.message ||
      ticks != o.ticks || !(params == o.params))
    return false;
  // A metric that is absent equals one that is NaN: both are written as NaN.
  const auto covered = [](const RunRow& a, const RunRow& b) {
    for (const auto& [k, v] : a.metrics) {
      const auto it = b.metrics.find(k);
      const double w = it == b.metrics.end() ? NAN : it->second;
      if (std::isnan(v) != std::isnan(w) || (!std::isnan(v) && v != w)) return false;
    }
    return true;
  };
  return covered(*this, o) && covered(o, *this);
}

void writeSweepFile(const std::string& path, const SweepTable& t, Replace replace) {
  writeAtomically(
      path,
      [&](const std::string& tmp) {
        h5::Handle f = h5::createFile(tmp);
        writeAttrs(f, t.attrs);
        writeRuns(f, t);
        copySeries(f, t.series);
        h5::finish(f);
      },
      replace);
}

SweepAttrs readSweepAttrs(const std::string& path) {
  requireFileKind(path, "sweep");
  h5::Handle f = h5::openFile(path, false);
  return attrsOf(f);
}

SweepTable readSweepFile(const std::string& path) {
  SweepTable t;
  t.attrs = readSweepAttrs(path);
  h5::Handle f = h5::openFile(path, false);
  if (!h5::exists(f, "/runs/index"))
    throw ConfigError(path, 0, "", "sweep file without /runs/index");
  h5::Handle runs = h5::openGroup(f, "runs");
  readBaseColumns(path, runs, t);
  readParamColumns(path, runs, t);
  readMetricColumns(path, runs, t);
  if (h5::exists(f, "series")) {
    h5::Handle series = h5::openGroup(f, "series");
    for (const std::string& name : h5::children(series))
      t.series[std::stoull(name)] = {path, "/series/" + name};
  }
  return t;
}

void checkSweepFile(const std::string& path, bool with_series) {
  readSweepFile(path);
  h5::readEveryObject(
      path, with_series ? std::vector<std::string>{} : std::vector<std::string>{"/series"});
}

void checkSweepFilesInChild(const std::vector<std::string>& paths, bool with_series) {
  readInChild(paths, "sweep",
              [with_series](const std::string& p) { checkSweepFile(p, with_series); });
}

std::vector<std::string> columnNames(const SweepTable& t) {
  std::vector<std::string> names = {"index", "seed"};
  for (const std::string& k : t.param_keys) names.push_back("params/" + k);
  for (const std::string& k : metricKeys(t.rows)) names.push_back("metrics/" + k);
  names.insert(names.end(), {"status", "message", "cause", "wall_time", "ticks"});
  return names;
}

}  // namespace formsim
