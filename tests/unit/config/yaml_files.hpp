// What the YAML writer's tests share: yaml-cpp's emitter's own text, the reference every writer
// is held to, and the YAML files of the repository that parse, the widest sample of real trees.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

namespace formsim::yaml_files {

inline std::string emitterText(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return e.c_str();
}

/// Calls `f(path, tree)` for every .yaml/.yml file under scenarios/, experiments/ and
/// tests/data/ that parses (invalid cases that do not are left out); returns how many.
template <class F>
int forEachRepositoryYaml(F&& f) {
  int files = 0;
  for (const char* dir : {"scenarios", "experiments", "tests/data"}) {
    const std::filesystem::path top = std::filesystem::path(FORMSIM_SOURCE_DIR) / dir;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(top)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".yaml" && ext != ".yml")) continue;
      YAML::Node n;
      try {
        n = YAML::LoadFile(entry.path().string());
      } catch (const YAML::Exception&) {
        continue;
      }
      ++files;
      f(entry.path(), n);
    }
  }
  return files;
}

}  // namespace formsim::yaml_files
