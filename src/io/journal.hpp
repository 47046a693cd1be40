// The sweep journal: an append-only text file next to the output, one line per finished run,
// each written with one write(2) and fdatasync'd before the run counts as done. Doubles are
// hex-exact (%a) and every line ends in its own FNV-1a checksum, so a line torn by a crash is
// recognised and dropped; everything before it survives any kill. Format in docs/batch.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/sweep_file.hpp"

namespace formsim {

struct JournalHeader {
  std::string experiment_hash;
  std::string shard;  ///< "K/N", "1/1" when not sharded
  std::uint64_t run_count = 0;
};

struct JournalContents {
  bool has_header = false;
  JournalHeader header;
  std::vector<RunRow> rows;       ///< params empty: they follow from the index
  std::size_t valid_bytes = 0;    ///< length of the intact prefix (header and whole lines)
  std::size_t dropped_lines = 0;  ///< torn or corrupt lines after the intact prefix
};

/// Reads a journal, stopping at the first torn or corrupt line.
JournalContents readJournal(const std::string& path);

class Journal {
 public:
  /// Creates a journal with its header, fsync'd together with its folder. The file must not exist
  /// (ConfigError if it does: another sweep made it).
  static Journal create(const std::string& path, const JournalHeader& header);
  /// Opens an existing journal for appending after cutting it to `valid_bytes` (dropping a torn
  /// tail so that new lines start on a line boundary).
  static Journal reopen(const std::string& path, std::size_t valid_bytes);

  Journal(Journal&& o) noexcept : fd_(o.fd_), path_(std::move(o.path_)) { o.fd_ = -1; }
  Journal& operator=(Journal&&) = delete;
  Journal(const Journal&) = delete;
  ~Journal();

  /// Appends one run and returns once it is on disk.
  void append(const RunRow& row);

 private:
  Journal(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  void writeLine(const std::string& body);
  int fd_ = -1;
  std::string path_;
};

/// One journal line's body (without checksum and newline); exposed for tests.
std::string journalRecord(const RunRow& row);

}  // namespace formsim
