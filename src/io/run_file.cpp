#include "io/run_file.hpp"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "io/version.hpp"

namespace formsim {

namespace fs = std::filesystem;

void checkWritable(const std::string& path, bool force) {
  if (!force && fs::exists(path))
    throw std::runtime_error(path + " exists; pass --force to overwrite it");
  const fs::path dir = fs::path(path).parent_path();
  if (!dir.empty() && !fs::is_directory(dir))
    throw std::runtime_error("output folder " + dir.string() + " does not exist");
}

void writeRunGroup(hid_t group, const RunResult& result, bool compress) {
  h5::writeMatrix(group, "time", result.time, result.time.size(), 0, compress);
  for (const RobotResult& r : result.robots) {
    h5::Handle g = h5::createGroup(group, "robots/" + r.name);
    for (const auto& [k, v] : r.attrs) h5::writeAttr(g.id(), k, v);
    for (const auto& [k, v] : r.number_attrs) h5::writeAttr(g.id(), k, v);
    for (const Series& s : r.series)
      h5::writeMatrix(g.id(), s.name, s.data, s.rows(), s.cols == 1 ? 0 : s.cols, compress);
    if (!r.path_xy.empty()) h5::writeMatrix(g.id(), "path", r.path_xy, r.path_xy.size() / 2, 2);
    h5::Handle m = h5::createGroup(group, "metrics/" + r.name);
    for (const auto& [k, v] : r.metrics) h5::writeScalar(m.id(), k, v);
  }
}

void writeRunFile(const std::string& path, const ScenarioSpec& spec, const RunResult& result,
                  bool force) {
  checkWritable(path, force);
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  try {
    {
      h5::Handle f = h5::createFile(tmp);
      h5::writeAttr(f.id(), "formsim_version", std::string(kVersion));
      h5::writeAttr(f.id(), "git_revision", std::string(kGitRevision));
      h5::writeAttr(f.id(), "kind", std::string("run"));
      h5::writeAttr(f.id(), "scenario_name", spec.name);
      h5::writeAttr(f.id(), "scenario_file", spec.source_file);
      h5::writeAttr(f.id(), "scenario", spec.resolved_yaml);
      h5::writeAttr(f.id(), "seed", spec.seed);
      h5::writeAttr(f.id(), "dt", spec.dt);
      h5::writeAttr(f.id(), "ticks", result.ticks);
      h5::writeAttr(f.id(), "end_reason", result.end_reason);
      writeRunGroup(f.id(), result, false);
      if (H5Fflush(f.id(), H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error("cannot flush " + tmp);
    }
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace formsim
