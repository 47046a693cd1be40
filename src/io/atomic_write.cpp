#include "io/atomic_write.hpp"

#include <fcntl.h>
#include <stdio.h>  // renameat2
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/config_error.hpp"

namespace formsim {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& what, const std::string& path) {
  throw std::runtime_error("cannot " + what + " " + path + ": " + std::strerror(errno));
}

void syncPath(const std::string& path, const char* what) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(std::string("open ") + what, path);
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) fail(std::string("sync ") + what, path);
}

// Unique per process and call: two threads writing the same path never share a temporary.
std::string temporaryName(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

// Moves tmp to path unless path exists: in one step where the file system can, else by a
// hard link (which fails on an existing name) and the removal of tmp.
void renameExclusively(const std::string& tmp, const std::string& path) {
  if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, path.c_str(), RENAME_NOREPLACE) == 0) return;
  if (errno == EINVAL || errno == ENOSYS) {
    if (::link(tmp.c_str(), path.c_str()) == 0) {
      ::unlink(tmp.c_str());
      return;
    }
  }
  if (errno == EEXIST)
    throw ConfigError(path, 0, "",
                      "appeared while formsim was writing it (another formsim?); it was left as "
                      "it is and this result was not kept anywhere: run again with another -o, "
                      "or with --force to replace it");
  fail("move the finished file to", path);
}

}  // namespace

void syncFolderOf(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  syncPath(dir.empty() ? "." : dir.string(), "folder");
}

void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write,
                     Replace replace) {
  const std::string tmp = temporaryName(path);
  try {
    write(tmp);
    // The data must be on disk before the rename makes it the file's content, and the rename
    // must be on disk before the caller counts the file as written.
    syncPath(tmp, "file");
    if (replace == Replace::allowed)
      fs::rename(tmp, path);
    else
      renameExclusively(tmp, path);
    syncFolderOf(path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace formsim
