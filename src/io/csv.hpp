// formsim's one CSV format (RFC 4180, with LF line ends): the writer every CSV formsim writes goes
// through (`formsim export --csv`, the regression baselines), and the reader of the CSV it reads
// back (the baselines). A field is quoted when it holds a comma, a quote, CR or LF, or begins or
// ends with a space (which spreadsheets would trim); quotes inside are doubled.
#pragma once

#include <functional>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace formsim {

/// `s` as one CSV field, quoted where it must be.
std::string csvField(std::string_view s);

/// One CSV record being built, a field at a time (each through csvField).
class CsvRecord {
 public:
  CsvRecord& add(std::string_view field);
  /// The record without its line end.
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  bool empty_ = true;
};

/// What a CsvReader takes for no record.
struct CsvReaderOptions {
  /// A line that begins a record with this character is no record but a comment, handed to
  /// on_comment with its line number ('\0': no comments).
  char comment = '\0';
  std::function<void(const std::string& line, int line_number)> on_comment;
  bool skip_blank_lines = false;  ///< else an empty line is a record of one empty field
};

/// Reads CSV records, of which a quoted field may span lines. A CR before a line end is dropped
/// (files edited on Windows read the same). Malformed text (an unterminated quote, text after a
/// closing quote) is a ConfigError naming the source and the record's line.
class CsvReader {
 public:
  using Options = CsvReaderOptions;

  /// `source` names the input in errors (a file's path).
  CsvReader(std::istream& in, std::string source, Options options = {});

  /// The next record's fields; false at the end of the input.
  bool next(std::vector<std::string>& fields);
  /// The line (from 1) on which the record last returned by next() begins.
  int line() const { return record_line_; }

 private:
  std::istream& in_;
  std::string source_;
  Options options_;
  int line_ = 0;
  int record_line_ = 0;
};

/// The fields of `text`, one whole record (ConfigError naming `source` if it is malformed).
std::vector<std::string> parseCsvRecord(std::string_view text, const std::string& source = "csv");

}  // namespace formsim
