#include "io/output_path.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/config_error.hpp"
#include "io/held_signals.hpp"

namespace formsim {

namespace {

namespace fs = std::filesystem;

// Creating (and removing) a file of our own is the one honest test: permission bits, ACLs,
// read-only mounts and a full inode table all show up, and root's exemptions too.
void probeFolder(const std::string& path, const fs::path& dir) {
  static std::atomic<unsigned long> counter{0};
  const fs::path probe =
      (dir.empty() ? fs::path(".") : dir) /
      (".formsim-probe." + std::to_string(::getpid()) + "." + std::to_string(counter++));
  const HeldSignals held;  // the probe is gone before a signal is taken
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0)
    throw ConfigError(path, 0, "",
                      "cannot write output: cannot create a file in the folder " +
                          (dir.empty() ? std::string(".") : dir.string()) + " (" +
                          std::strerror(errno) + ")");
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

void checkOutputPath(const std::string& path, bool force) {
  if (path.empty()) throw ConfigError("-o", 0, "", "the output path is empty");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st))
    throw ConfigError(path, 0, "", "cannot write output: it is a directory");
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw ConfigError(path, 0, "", "cannot write output: it exists and is not a regular file");
  if (fs::exists(st) && !force)
    throw ConfigError(path, 0, "", "exists; pass --force to overwrite it");
  const fs::path dir = fs::path(path).parent_path();
  if (!dir.empty()) {
    const fs::file_status d = fs::status(dir, ec);
    if (!fs::exists(d))
      throw ConfigError(path, 0, "",
                        "cannot write output: the folder " + dir.string() + " does not exist");
    if (!fs::is_directory(d))
      throw ConfigError(path, 0, "", "cannot write output: " + dir.string() + " is not a folder");
  }
  probeFolder(path, dir);
}

}  // namespace formsim
