#include "io/json_writer.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace formsim {

namespace {

// Printable ASCII but '"' and '\\' is written as it is by any JSON serializer; only other text
// needs the library's escaping and UTF-8 check (and the page's many short keys skip it).
bool plain(std::string_view s, bool script_safe) {
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c > 0x7e || c == '"' || c == '\\' || (script_safe && c == '<')) return false;
  }
  return true;
}

}  // namespace

std::string jsonString(std::string_view s, bool script_safe) {
  if (plain(s, script_safe)) {
    std::string out;
    out.reserve(s.size() + 2);
    out += '"';
    out += s;
    out += '"';
    return out;
  }
  // Not ensure_ascii: UTF-8 text stays readable; a byte that is not UTF-8 becomes U+FFFD, since
  // JSON text must be Unicode (a file name in another encoding is shown, not kept exactly).
  std::string out =
      nlohmann::json(std::string(s)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (!script_safe) return out;
  // '<' is never part of an escape the serializer wrote, so each one came from `s`.
  std::string safe;
  safe.reserve(out.size());
  for (const char c : out) {
    if (c == '<')
      safe += "\\u003c";
    else
      safe += c;
  }
  return safe;
}

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void JsonWriter::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
  }
}

void JsonWriter::beginObject() {
  separate();
  out_ += '{';
  first_.push_back(true);
}
void JsonWriter::endObject() {
  out_ += '}';
  first_.pop_back();
}
void JsonWriter::beginArray() {
  separate();
  out_ += '[';
  first_.push_back(true);
}
void JsonWriter::endArray() {
  out_ += ']';
  first_.pop_back();
}
JsonWriter& JsonWriter::key(std::string_view k) {
  separate();
  out_ += jsonString(k, options_.script_safe);
  out_ += ':';
  after_key_ = true;
  return *this;
}
void JsonWriter::string(std::string_view s) {
  separate();
  out_ += jsonString(s, options_.script_safe);
}
void JsonWriter::number(double v) {
  separate();
  out_ += jsonNumber(v);
}
void JsonWriter::numbers(std::initializer_list<double> values) {
  beginArray();
  for (const double v : values) number(v);
  endArray();
}
void JsonWriter::integer(std::uint64_t v) {
  separate();
  out_ += std::to_string(v);
}
void JsonWriter::boolean(bool b) {
  separate();
  out_ += b ? "true" : "false";
}
void JsonWriter::null() {
  separate();
  out_ += "null";
}
void JsonWriter::rawValue(std::string_view json) {
  separate();
  out_ += json;
}

}  // namespace formsim
