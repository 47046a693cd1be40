#include "batch/run_table.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "core/config_error.hpp"
#include "io/h5.hpp"

namespace formsim {

namespace {

namespace fs = std::filesystem;

// h5.hpp reads string attributes only; run_count is a uint64.
std::uint64_t readU64Attr(hid_t obj, const std::string& name) {
  h5::Handle attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "attribute " + name);
  std::uint64_t v = 0;
  if (H5Aread(attr.id(), H5T_NATIVE_UINT64, &v) < 0)
    throw std::runtime_error("HDF5: cannot read attribute " + name);
  return v;
}

bool isStringDataset(hid_t parent, const std::string& name) {
  h5::Handle ds(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, "dataset " + name);
  h5::Handle type(H5Dget_type(ds.id()), H5Tclose, "type of " + name);
  return H5Tget_class(type.id()) == H5T_STRING;
}

std::set<std::string> metricKeys(const std::vector<RunRow>& rows) {
  std::set<std::string> keys;
  for (const RunRow& r : rows)
    for (const auto& [k, v] : r.metrics) keys.insert(k);
  return keys;
}

void fsyncPath(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

SweepAttrs attrsOf(hid_t f) {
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
  if (h5::hasAttr(f, "run_count")) a.run_count = readU64Attr(f, "run_count");
  return a;
}

}  // namespace

bool RunRow::sameResult(const RunRow& o) const {
  if (index != o.index || seed != o.seed || status != o.status || message != o.message ||
      !(params == o.params))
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

std::string fileKind(const std::string& path) {
  if (!fs::exists(path)) throw ConfigError(path, 0, "", "no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw ConfigError(path, 0, "", "not an HDF5 file");
  h5::Handle f = h5::openFile(path, false);
  if (!h5::hasAttr(f.id(), "kind"))
    throw ConfigError(path, 0, "", "not a formsim file (no root attribute 'kind')");
  return h5::readStringAttr(f.id(), "kind");
}

void copyObject(const std::string& src_file, const std::string& src_path, hid_t dest_parent,
                const std::string& dest_name) {
  h5::Handle src = h5::openFile(src_file, false);
  if (H5Ocopy(src.id(), src_path.c_str(), dest_parent, dest_name.c_str(), H5P_DEFAULT,
              H5P_DEFAULT) < 0)
    throw std::runtime_error("HDF5: cannot copy " + src_file + ":" + src_path);
}

void writeSweepFile(const std::string& path, const SweepTable& t, const SeriesCopier& copier) {
  h5::Handle f = h5::createFile(path);
  const SweepAttrs& a = t.attrs;
  h5::writeAttr(f.id(), "formsim_version", a.formsim_version);
  h5::writeAttr(f.id(), "git_revision", a.git_revision);
  h5::writeAttr(f.id(), "kind", std::string("sweep"));
  h5::writeAttr(f.id(), "experiment", a.experiment);
  h5::writeAttr(f.id(), "experiment_hash", a.experiment_hash);
  h5::writeAttr(f.id(), "experiment_file", a.experiment_file);
  h5::writeAttr(f.id(), "base_scenario", a.base_scenario);
  h5::writeAttr(f.id(), "run_count", a.run_count);
  if (!a.shard.empty()) h5::writeAttr(f.id(), "shard", a.shard);

  // /runs: equal-length columns, one row per run, in the order given.
  const std::size_t n = t.rows.size();
  h5::Handle runs = h5::createGroup(f.id(), "runs");
  std::vector<std::uint64_t> index, seed;
  std::vector<std::string> status, message;
  std::vector<double> wall;
  for (const RunRow& r : t.rows) {
    index.push_back(r.index);
    seed.push_back(r.seed);
    status.push_back(r.status);
    message.push_back(r.message);
    wall.push_back(r.wall_time);
  }
  h5::writeU64(runs.id(), "index", index);
  h5::writeU64(runs.id(), "seed", seed);
  if (!t.param_keys.empty()) {
    h5::Handle params = h5::createGroup(runs.id(), "params");
    for (std::size_t k = 0; k < t.param_keys.size(); ++k) {
      if (t.param_numeric[k]) {
        std::vector<double> col;
        for (const RunRow& r : t.rows) col.push_back(r.params[k].number);
        h5::writeMatrix(params.id(), t.param_keys[k], col, n, 0);
      } else {
        std::vector<std::string> col;
        for (const RunRow& r : t.rows) col.push_back(r.params[k].text);
        h5::writeStrings(params.id(), t.param_keys[k], col);
      }
    }
  }
  // Metric columns: the union over rows, in name order; keys sharing a robot are contiguous.
  const std::set<std::string> keys = metricKeys(t.rows);
  h5::Handle metrics = h5::createGroup(runs.id(), "metrics");
  std::string robot;
  h5::Handle group;
  for (const std::string& key : keys) {
    const std::size_t slash = key.rfind('/');
    const std::string r = key.substr(0, slash);
    if (!group.id() || r != robot) {
      robot = r;
      group = h5::createGroup(metrics.id(), robot);
    }
    std::vector<double> col;
    col.reserve(n);
    for (const RunRow& row : t.rows) {
      const auto it = row.metrics.find(key);
      col.push_back(it == row.metrics.end() ? NAN : it->second);
    }
    h5::writeMatrix(group.id(), key.substr(slash + 1), col, n, 0);
  }
  group.reset();
  h5::writeStrings(runs.id(), "status", status);
  h5::writeStrings(runs.id(), "message", message);
  h5::writeMatrix(runs.id(), "wall_time", wall, n, 0);

  if (!t.series.empty()) {
    h5::Handle series = h5::createGroup(f.id(), "series");
    for (std::uint64_t i : t.series) copier(i, series.id());
  }
  if (H5Fflush(f.id(), H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error("cannot flush " + path);
}

void writeSweepFileAtomic(const std::string& path, const SweepTable& table,
                          const SeriesCopier& copier) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  try {
    writeSweepFile(tmp, table, copier);
    // The data must be on disk before the rename makes it the file's content.
    fsyncPath(tmp);
    fs::rename(tmp, path);
    const fs::path dir = fs::path(path).parent_path();
    fsyncPath(dir.empty() ? "." : dir.string());
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

SweepAttrs readSweepAttrs(const std::string& path) {
  const std::string kind = fileKind(path);
  if (kind != "sweep")
    throw ConfigError(path, 0, "", "formsim file of kind '" + kind + "', expected 'sweep'");
  h5::Handle f = h5::openFile(path, false);
  return attrsOf(f.id());
}

SweepTable readSweepFile(const std::string& path) {
  SweepTable t;
  t.attrs = readSweepAttrs(path);
  h5::Handle f = h5::openFile(path, false);
  if (!h5::exists(f.id(), "/runs/index"))
    throw ConfigError(path, 0, "", "sweep file without /runs/index");
  h5::Handle runs = h5::openGroup(f.id(), "runs");
  const std::vector<std::uint64_t> index = h5::readU64(runs.id(), "index");
  const std::vector<std::uint64_t> seed = h5::readU64(runs.id(), "seed");
  const std::vector<std::string> status = h5::readStrings(runs.id(), "status");
  const std::vector<std::string> message = h5::readStrings(runs.id(), "message");
  const std::vector<double> wall = h5::readDoubles(runs.id(), "wall_time");
  const std::size_t n = index.size();
  const auto checkSize = [&](std::size_t size, const std::string& name) {
    if (size != n)
      throw ConfigError(path, 0, "",
                        "/runs/" + name + " has " + std::to_string(size) + " rows, /runs/index " +
                            std::to_string(n));
  };
  checkSize(seed.size(), "seed");
  checkSize(status.size(), "status");
  checkSize(message.size(), "message");
  checkSize(wall.size(), "wall_time");
  t.rows.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    t.rows[i].index = index[i];
    t.rows[i].seed = seed[i];
    t.rows[i].status = status[i];
    t.rows[i].message = message[i];
    t.rows[i].wall_time = wall[i];
  }
  if (h5::exists(runs.id(), "params")) {
    h5::Handle params = h5::openGroup(runs.id(), "params");
    for (const std::string& key : h5::children(params.id())) {
      t.param_keys.push_back(key);
      const bool text = isStringDataset(params.id(), key);
      t.param_numeric.push_back(!text);
      if (text) {
        const std::vector<std::string> col = h5::readStrings(params.id(), key);
        checkSize(col.size(), "params/" + key);
        for (std::size_t i = 0; i < n; ++i)
          t.rows[i].params.push_back(SweepValue::fromText(col[i]));
        // The column is a string column: its values are text even when they look numeric.
        for (std::size_t i = 0; i < n; ++i) t.rows[i].params.back().numeric = false;
      } else {
        const std::vector<double> col = h5::readDoubles(params.id(), key);
        checkSize(col.size(), "params/" + key);
        for (std::size_t i = 0; i < n; ++i)
          t.rows[i].params.push_back(SweepValue::fromNumber(col[i]));
      }
    }
  }
  if (h5::exists(runs.id(), "metrics")) {
    h5::Handle metrics = h5::openGroup(runs.id(), "metrics");
    for (const std::string& robot : h5::children(metrics.id())) {
      h5::Handle g = h5::openGroup(metrics.id(), robot);
      for (const std::string& m : h5::children(g.id())) {
        const std::vector<double> col = h5::readDoubles(g.id(), m);
        checkSize(col.size(), "metrics/" + robot + "/" + m);
        for (std::size_t i = 0; i < n; ++i) t.rows[i].metrics[robot + "/" + m] = col[i];
      }
    }
  }
  if (h5::exists(f.id(), "series")) {
    h5::Handle series = h5::openGroup(f.id(), "series");
    for (const std::string& name : h5::children(series.id())) t.series.push_back(std::stoull(name));
    std::sort(t.series.begin(), t.series.end());
  }
  return t;
}

std::vector<std::string> columnNames(const SweepTable& t) {
  std::vector<std::string> names = {"index", "seed"};
  for (const std::string& k : t.param_keys) names.push_back("params/" + k);
  for (const std::string& k : metricKeys(t.rows)) names.push_back("metrics/" + k);
  names.insert(names.end(), {"status", "message", "wall_time"});
  return names;
}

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

}  // namespace formsim
