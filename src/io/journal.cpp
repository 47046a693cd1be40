#include "io/journal.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/config_error.hpp"
#include "core/hash.hpp"
#include "io/atomic_write.hpp"
#include "io/run_row_text.hpp"

namespace formsim {

namespace {

constexpr const char* kMagic = "formsim-journal";

bool parseU64(const std::string& s, std::uint64_t& v) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return false;
  v = std::strtoull(s.c_str(), nullptr, 10);
  return true;
}

std::string checksum(const std::string& body) {
  const std::uint64_t h = fnv1a(body);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == '\t') {
      parts.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  return parts;
}

// A line's body when its checksum holds, else nullopt-like false.
bool verified(const std::string& line, std::string& body) {
  const std::size_t tab = line.rfind('\t');
  if (tab == std::string::npos) return false;
  body = line.substr(0, tab);
  return checksum(body) == line.substr(tab + 1);
}

}  // namespace

std::string journalRecord(const RunRow& row) { return runRowRecord(row); }

JournalContents readJournal(const std::string& path) {
  JournalContents c;
  std::ifstream in(path, std::ios::binary);
  if (!in) return c;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::size_t pos = 0;
  bool intact = true;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    // A line without its newline was torn by a crash mid-write.
    if (nl == std::string::npos) {
      ++c.dropped_lines;
      break;
    }
    const std::string line = text.substr(pos, nl - pos);
    std::string body;
    if (intact && verified(line, body)) {
      if (!c.has_header) {
        const std::vector<std::string> f = split(body);
        if (f.size() != 5 || f[0] != kMagic || f[1] != "1" || !parseU64(f[4], c.header.run_count)) {
          intact = false;
        } else {
          c.has_header = true;
          c.header.experiment_hash = f[2];
          c.header.shard = f[3];
        }
      } else {
        if (std::optional<RunRow> row = parseRunRowRecord(body))
          c.rows.push_back(std::move(*row));
        else
          intact = false;
      }
    } else {
      intact = false;
    }
    if (!intact) {
      ++c.dropped_lines;
    } else {
      c.valid_bytes = nl + 1;
    }
    pos = nl + 1;
  }
  return c;
}

Journal Journal::create(const std::string& path, const JournalHeader& header) {
  // Exclusive: the caller removed any journal it meant to replace, so one that exists now was
  // made by another sweep started on the same output meanwhile; truncating it would interleave
  // two sweeps' runs in one file.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0 && errno == EEXIST)
    throw ConfigError(path, 0, "",
                      "appeared while this sweep was starting (another formsim sweep on the same "
                      "output?); it was left as it is: wait for that sweep, or use another -o");
  if (fd < 0)
    throw std::runtime_error("cannot create journal " + path + ": " + std::strerror(errno));
  Journal j(fd, path);
  try {
    j.writeLine(std::string(kMagic) + "\t1\t" + header.experiment_hash + "\t" + header.shard +
                "\t" + std::to_string(header.run_count));
    syncFolderOf(path);
  } catch (...) {
    // A journal without its header holds nothing, but --resume would refuse it as foreign.
    ::unlink(path.c_str());
    throw;
  }
  return j;
}

Journal Journal::reopen(const std::string& path, std::size_t valid_bytes) {
  if (::truncate(path.c_str(), static_cast<off_t>(valid_bytes)) != 0)
    throw std::runtime_error("cannot truncate journal " + path + ": " + std::strerror(errno));
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open journal " + path + ": " + std::strerror(errno));
  return Journal(fd, path);
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append(const RunRow& row) {
  // A journal whose name is gone (its folder removed, or replaced by a file) still takes
  // writes, into a file nobody will find: the runs would be lost at the end. Stop at once.
  struct stat st {};
  if (::fstat(fd_, &st) == 0 && st.st_nlink == 0)
    throw std::runtime_error("journal " + path_ +
                             " was removed while the sweep ran (its folder deleted?); the runs "
                             "cannot be recorded");
  writeLine(journalRecord(row));
}

void Journal::writeLine(const std::string& body) {
  // One write(2) per line: a kill leaves either the whole line or a torn tail, never a gap.
  const std::string line = body + "\t" + checksum(body) + "\n";
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t w = ::write(fd_, line.data() + done, line.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("cannot write journal " + path_ + ": " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(w);
  }
  if (::fdatasync(fd_) != 0)
    throw std::runtime_error("cannot sync journal " + path_ + ": " + std::strerror(errno));
}

}  // namespace formsim
