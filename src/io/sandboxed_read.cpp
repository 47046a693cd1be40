#include "io/sandboxed_read.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>
#include <stdexcept>

#include "core/config_error.hpp"

namespace formsim {

namespace {

using Clock = std::chrono::steady_clock;

// The child reports through a pipe, one record per event:
//   'B' u64            begins the file with this index
//   'C' s s s s        the read threw ConfigError(file, line, key, message)
//   'E' s              the read threw another exception with this text
//   'D'                every file was read
// where s is a u32 length followed by that many bytes.
void writeAll(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) ::_exit(4);  // the parent went away: nobody listens
    done += static_cast<std::size_t>(w);
  }
}

void putU64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

void putString(std::string& out, const std::string& s) {
  const auto n = static_cast<std::uint32_t>(s.size());
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((n >> (8 * i)) & 0xff));
  out += s;
}

// The child: never returns. _exit skips atexit handlers and stdio buffers that belong to the
// parent (HDF5's own shutdown among them).
[[noreturn]] void runChild(int fd, const std::vector<std::string>& paths,
                           const std::function<void(const std::string&)>& read) {
  // Ctrl-C reaches the whole process group; the child just dies with it.
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  // glibc's heap-corruption reports and libhdf5's own messages would reach the user's terminal.
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null >= 0 && std::getenv("FORMSIM_READ_CHILD_STDERR") == nullptr) {
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    std::string rec = "B";
    putU64(rec, i);
    writeAll(fd, rec);
    try {
      read(paths[i]);
    } catch (const ConfigError& e) {
      std::string out = "C";
      putString(out, e.file());
      putString(out, std::to_string(e.line()));
      putString(out, e.key());
      putString(out, e.message());
      writeAll(fd, out);
      ::_exit(3);
    } catch (const std::bad_alloc&) {
      std::string out = "E";
      putString(out, "out of memory while reading it");
      writeAll(fd, out);
      ::_exit(3);
    } catch (const std::exception& e) {
      std::string out = "E";
      putString(out, e.what());
      writeAll(fd, out);
      ::_exit(3);
    } catch (...) {
      std::string out = "E";
      putString(out, "unknown exception");
      writeAll(fd, out);
      ::_exit(3);
    }
  }
  writeAll(fd, "D");
  ::_exit(0);
}

// What the parent has parsed of the child's records so far.
struct Report {
  std::size_t current = 0;  // index of the file being read
  bool begun = false;
  bool done = false;
  bool config_error = false;
  std::vector<std::string> fields;  // of 'C' (4) or 'E' (1)
};

// Parses complete records from buf[pos...]; stops at an incomplete one. Returns true when a
// 'B' moved the current file (the time limit restarts).
bool parse(const std::string& buf, std::size_t& pos, Report& r) {
  bool moved = false;
  const auto have = [&](std::size_t n) { return pos + n <= buf.size(); };
  const auto u = [&](std::size_t at, int bytes) {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i)
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(buf[at + i])) << (8 * i);
    return v;
  };
  while (have(1)) {
    const char type = buf[pos];
    if (type == 'B') {
      if (!have(9)) break;
      r.current = static_cast<std::size_t>(u(pos + 1, 8));
      r.begun = true;
      pos += 9;
      moved = true;
    } else if (type == 'D') {
      r.done = true;
      pos += 1;
    } else if (type == 'C' || type == 'E') {
      const int count = type == 'C' ? 4 : 1;
      std::size_t at = pos + 1;
      std::vector<std::string> fields;
      bool complete = true;
      for (int k = 0; k < count && complete; ++k) {
        if (at + 4 > buf.size()) {
          complete = false;
          break;
        }
        const std::size_t n = static_cast<std::size_t>(u(at, 4));
        if (at + 4 + n > buf.size()) {
          complete = false;
          break;
        }
        fields.push_back(buf.substr(at + 4, n));
        at += 4 + n;
      }
      if (!complete) break;
      r.config_error = type == 'C';
      r.fields = std::move(fields);
      pos = at;
    } else {
      pos = buf.size();  // cannot happen: the child writes only the records above
    }
  }
  return moved;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

}  // namespace

double readTimeLimit(const std::string& path) {
  if (const char* env = std::getenv("FORMSIM_READ_TIMEOUT")) {
    char* end = nullptr;
    const double v = std::strtod(env, &end);
    if (end != env && *end == '\0' && std::isfinite(v) && v > 0.0) return v;
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  return 10.0 + (ec ? 0.0 : static_cast<double>(size) / 20e6);
}

void readInChild(const std::vector<std::string>& paths, const std::string& what,
                 const std::function<void(const std::string&)>& read) {
  if (paths.empty()) return;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("cannot fork a reader: ") + std::strerror(err));
  }
  if (pid == 0) {
    ::close(fds[0]);
    runChild(fds[1], paths, read);
  }
  ::close(fds[1]);

  Report report;
  std::string buf;
  std::size_t pos = 0;
  double limit = readTimeLimit(paths.front());
  Clock::time_point deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                  std::chrono::duration<double>(limit));
  bool timed_out = false;
  while (true) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int rc = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (rc < 0 && errno == EINTR) continue;
    if (rc <= 0) continue;
    char chunk[4096];
    const ssize_t n = ::read(fds[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child closed its end: it exited or died
    buf.append(chunk, static_cast<std::size_t>(n));
    if (parse(buf, pos, report) && report.current < paths.size()) {
      limit = readTimeLimit(paths[report.current]);
      deadline = Clock::now() +
                 std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit));
    }
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }

  const std::string& file = paths[std::min(report.current, paths.size() - 1)];
  const auto unreadable = [&](const std::string& why) {
    return ConfigError(file, 0, "", "not a readable formsim " + what + " file (" + why + ")");
  };
  if (timed_out)
    throw unreadable("no answer within " + seconds(limit) + " s; the reader was stopped");
  if (report.fields.size() == 4 && report.config_error)
    throw ConfigError(report.fields[0], std::atoi(report.fields[1].c_str()), report.fields[2],
                      report.fields[3]);
  if (report.fields.size() == 1) throw unreadable(report.fields[0]);
  if (WIFSIGNALED(status))
    throw unreadable(std::string("the reader crashed: ") + ::strsignal(WTERMSIG(status)));
  if (!report.done || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw unreadable("the reader failed with exit code " +
                     std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1));
}

}  // namespace formsim
