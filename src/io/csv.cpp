#include "io/csv.hpp"

#include <utility>

#include "core/config_error.hpp"

namespace formsim {

std::string csvField(std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos &&
      (s.empty() || (s.front() != ' ' && s.back() != ' ')))
    return std::string(s);
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

CsvRecord& CsvRecord::add(std::string_view field) {
  if (!empty_) text_ += ',';
  empty_ = false;
  text_ += csvField(field);
  return *this;
}

namespace {

// Parses the record that begins with `line`; `more` yields the next line when a quoted field
// goes on past a line end (false at the end of the input).
template <class More>
std::vector<std::string> parseRecord(std::string line, More&& more, const std::string& source,
                                     int line_number) {
  const auto fail = [&](const std::string& what) {
    return ConfigError(source, line_number, "", what);
  };
  std::vector<std::string> fields(1);
  enum class At { kStart, kUnquoted, kQuoted, kAfterQuote } at = At::kStart;
  for (std::size_t i = 0;; ++i) {
    if (i == line.size()) {
      if (at != At::kQuoted) break;
      // A line end inside quotes is part of the field.
      if (!more(line)) throw fail("a quoted field is not closed before the end of the input");
      fields.back() += '\n';
      i = static_cast<std::size_t>(-1);
      continue;
    }
    const char c = line[i];
    // The CR of a CRLF line end is no part of the record.
    const bool line_end_cr = c == '\r' && i + 1 == line.size() && at != At::kQuoted;
    if (line_end_cr) break;
    switch (at) {
      case At::kStart:
        if (c == '"') {
          at = At::kQuoted;
          break;
        }
        at = At::kUnquoted;
        [[fallthrough]];
      case At::kUnquoted:
        if (c == ',') {
          fields.emplace_back();
          at = At::kStart;
        } else if (c == '"') {
          throw fail("a quote inside an unquoted field (quote the whole field)");
        } else {
          fields.back() += c;
        }
        break;
      case At::kQuoted:
        if (c != '"') {
          fields.back() += c;
        } else if (i + 1 < line.size() && line[i + 1] == '"') {
          fields.back() += '"';
          ++i;
        } else {
          at = At::kAfterQuote;
        }
        break;
      case At::kAfterQuote:
        if (c != ',') throw fail("text after the closing quote of a field");
        fields.emplace_back();
        at = At::kStart;
        break;
    }
  }
  return fields;
}

}  // namespace

CsvReader::CsvReader(std::istream& in, std::string source, Options options)
    : in_(in), source_(std::move(source)), options_(std::move(options)) {}

bool CsvReader::next(std::vector<std::string>& fields) {
  std::string line;
  while (std::getline(in_, line)) {
    ++line_;
    if (options_.comment != '\0' && !line.empty() && line[0] == options_.comment) {
      if (options_.on_comment) options_.on_comment(line, line_);
      continue;
    }
    if (options_.skip_blank_lines && (line.empty() || line == "\r")) continue;
    record_line_ = line_;
    const auto more = [this](std::string& next) {
      if (!std::getline(in_, next)) return false;
      ++line_;
      return true;
    };
    fields = parseRecord(std::move(line), more, source_, record_line_);
    return true;
  }
  return false;
}

std::vector<std::string> parseCsvRecord(std::string_view text, const std::string& source) {
  std::size_t pos = 0;
  const auto take = [&](std::string& line) {
    if (pos > text.size()) return false;
    const std::size_t nl = text.find('\n', pos);
    const std::size_t end = nl == std::string_view::npos ? text.size() : nl;
    line.assign(text.substr(pos, end - pos));
    pos = end + 1;
    return true;
  };
  std::string first;
  take(first);
  return parseRecord(std::move(first), take, source, 1);
}

}  // namespace formsim
