#include "io/sandboxed_read.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>
#include <optional>
#include <stdexcept>

#include "core/config_error.hpp"
#include "io/child_process.hpp"

namespace formsim {

namespace {

// The child reports through its payload pipe, one record per event:
//   'B' u64            begins the file with this index
//   'C' s s s s        the read threw ConfigError(file, line, key, message)
//   'E' s              the read threw another exception with this text
//   'D'                every file was read
// where s is a u32 length followed by that many bytes.
void send(PayloadWriter& out, const std::string& bytes) {
  if (!out.write(bytes)) ::_exit(4);  // the parent went away: nobody listens
}

void putU64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

void putString(std::string& out, const std::string& s) {
  const auto n = static_cast<std::uint32_t>(s.size());
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((n >> (8 * i)) & 0xff));
  out += s;
}

// The child's body: its exit code is 0 when every file was read, 3 after the first failure.
int readEach(PayloadWriter& out, const std::vector<std::string>& paths,
             const std::function<void(const std::string&)>& read) {
  const auto fail = [&](char type, const std::vector<std::string>& fields) {
    std::string rec(1, type);
    for (const std::string& f : fields) putString(rec, f);
    send(out, rec);
    return 3;
  };
  for (std::size_t i = 0; i < paths.size(); ++i) {
    std::string rec = "B";
    putU64(rec, i);
    send(out, rec);
    try {
      read(paths[i]);
    } catch (const ConfigError& e) {
      return fail('C', {e.file(), std::to_string(e.line()), e.key(), e.message()});
    } catch (const std::bad_alloc&) {
      return fail('E', {"out of memory while reading it"});
    } catch (const std::exception& e) {
      return fail('E', {e.what()});
    } catch (...) {
      return fail('E', {"unknown exception"});
    }
  }
  send(out, "D");
  return 0;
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
  ChildOptions options;
  // glibc's heap-corruption reports and libhdf5's own messages would reach the user's terminal.
  options.stdout_to = options.stderr_to = std::getenv("FORMSIM_READ_CHILD_STDERR") == nullptr
                                              ? ChildStream::null
                                              : ChildStream::inherit;
  // Ctrl-C reaches the whole process group; the child just dies with it.
  options.ignore_sigint = false;
  double limit = readTimeLimit(paths.front());
  options.time_limit = limit;
  std::optional<ChildProcess> child;
  try {
    child.emplace(options, [&](PayloadWriter& out) { return readEach(out, paths, read); });
  } catch (const SpawnError& e) {
    throw std::runtime_error(std::string(e.step() == SpawnError::Step::pipe
                                             ? "cannot create a pipe: "
                                             : "cannot fork a reader: ") +
                             std::strerror(e.error()));
  }

  Report report;
  std::size_t pos = 0;
  // Each file has its own time limit, from the moment the child begins it.
  const auto follow = [&] {
    if (parse(child->payload(), pos, report) && report.current < paths.size()) {
      limit = readTimeLimit(paths[report.current]);
      child->restartTimeLimit(limit);
    }
  };
  while (!child->update()) {
    follow();
    ChildProcess::waitForOutput({&*child}, std::chrono::seconds(1));
  }
  follow();  // the records that came with the end
  const ChildExit& end = child->result();

  const std::string& file = paths[std::min(report.current, paths.size() - 1)];
  const auto unreadable = [&](const std::string& why) {
    return ConfigError(file, 0, "", "not a readable formsim " + what + " file (" + why + ")");
  };
  if (end.timed_out)
    throw unreadable("no answer within " + seconds(limit) + " s; the reader was stopped");
  if (report.fields.size() == 4 && report.config_error)
    throw ConfigError(report.fields[0], std::atoi(report.fields[1].c_str()), report.fields[2],
                      report.fields[3]);
  if (report.fields.size() == 1) throw unreadable(report.fields[0]);
  if (end.signal != 0)
    throw unreadable(std::string("the reader crashed: ") + ::strsignal(end.signal));
  if (!report.done || end.exit_code != 0)
    throw unreadable("the reader failed with exit code " + std::to_string(end.exit_code));
}

}  // namespace formsim
