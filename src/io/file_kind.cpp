#include "io/file_kind.hpp"

#include <filesystem>

#include "core/config_error.hpp"
#include "io/h5.hpp"

namespace formsim {

std::string fileKind(const std::string& path) {
  if (!std::filesystem::exists(path)) throw ConfigError(path, 0, "", "no such file");
  if (std::filesystem::is_directory(path))
    throw ConfigError(path, 0, "", "is a directory, not a formsim file");
  if (!h5::isHdf5File(path)) throw ConfigError(path, 0, "", "not an HDF5 file");
  h5::Handle f = h5::openFile(path, false);
  if (!h5::hasAttr(f, "kind"))
    throw ConfigError(path, 0, "", "not a formsim file (no root attribute 'kind')");
  return h5::readStringAttr(f, "kind");
}

void requireFileKind(const std::string& path, const std::string& expected) {
  const std::string kind = fileKind(path);
  if (kind != expected)
    throw ConfigError(path, 0, "",
                      "formsim file of kind '" + kind + "', expected '" + expected + "'");
}

}  // namespace formsim
