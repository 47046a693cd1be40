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
#include "io/held_signals.hpp"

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

void writeFileBytes(const std::string& path, std::string_view bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("create", path);
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      errno = error;
      fail("write", path);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) fail("write", path);
}

void syncFolderOf(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  syncPath(dir.empty() ? "." : dir.string(), "folder");
}

void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write,
                     Replace replace) {
  const std::string tmp = temporaryName(path);
  const HeldSignals held;  // the temporary is renamed or removed before a signal is taken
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
  } catch (const ConfigError&) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  } catch (const std::runtime_error& e) {
    // A write, sync or rename failed (a full disk, EIO, a folder gone): name the output, which
    // the reason alone (an HDF5 dataset, a temporary's name) does not.
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace formsim
