// formsim's one JSON writer: everything formsim prints or embeds as JSON (`run --json`,
// `list --json`, the `formsim view` page's data block) is built with it, so that every text is
// RFC 8259 JSON whatever a string holds. Strings are escaped by nlohmann::json's serializer
// (control characters, quotes, backslashes; bytes that are not UTF-8 become U+FFFD); numbers are
// exact (%.17g), and NaN and the infinities, which JSON cannot spell, become null.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace formsim {

/// `s` as a JSON string literal, quoted. With `script_safe`, `<` is written \u003c as well, so
/// that the text can sit inside an HTML <script> element (no "</script>" can end it early).
std::string jsonString(std::string_view s, bool script_safe = false);

/// `v` as a JSON number with 17 significant digits (it reads back to the same double); "null"
/// for NaN and the infinities.
std::string jsonNumber(double v);

/// Builds one JSON text. Values are appended in order; the writer puts in the commas itself, from
/// key() and the begin/end calls, which track whether a separator is due.
class JsonWriter {
 public:
  struct Options {
    bool script_safe = false;  ///< every string as jsonString(s, true)
  };
  JsonWriter() = default;
  explicit JsonWriter(Options options) : options_(options) {}

  void beginObject();
  void endObject();
  void beginArray();
  void endArray();
  /// The next member's name (inside an object).
  JsonWriter& key(std::string_view k);
  void string(std::string_view s);
  /// jsonNumber(v).
  void number(double v);
  /// A short array of numbers (a point, a pose).
  void numbers(std::initializer_list<double> values);
  void integer(std::uint64_t v);
  void boolean(bool b);
  void null();

  const std::string& text() const { return out_; }
  std::string take() { return std::move(out_); }

 protected:
  /// Appends `json`, one complete value the caller has made valid JSON itself (for text that
  /// needs no escaping and is too large to look at byte by byte, such as base64).
  void rawValue(std::string_view json);

 private:
  void separate();

  Options options_;
  std::string out_;
  std::vector<bool> first_;  ///< per open container: no member written yet
  bool after_key_ = false;
};

}  // namespace formsim
