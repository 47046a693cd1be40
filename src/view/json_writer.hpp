// A small JSON writer for the page's data block, with typed arrays packed as
// {"dtype", "shape", "b64"} (little-endian, base64): the page decodes them into JS typed arrays
// without parsing millions of numbers as text (docs/viewer.md, "Data format").
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace formsim::view {

/// Standard base64 (RFC 4648, with padding) of `bytes`.
std::string base64(std::span<const std::uint8_t> bytes);

/// How an i16 array maps back to values: value = raw * scale + offset, per column.
struct Quantization {
  std::vector<double> scale;   ///< one per column (the last axis)
  std::vector<double> offset;  ///< one per column
};

/// The i16 quantization of a (rows x cols) row-major array that keeps every finite value within
/// scale / 2 of the original: each column's range [min, max] is mapped onto [-32767, 32767].
/// NaN values are stored as -32768 (the page reads them back as NaN).
Quantization quantizationOf(const std::vector<double>& values, std::size_t cols);
std::vector<std::int16_t> quantize(const std::vector<double>& values, const Quantization& q);

/// Builds one JSON text. Values are appended in order; the caller writes commas through key()
/// and the begin/end calls, which track whether a separator is due.
class JsonWriter {
 public:
  void beginObject();
  void endObject();
  void beginArray();
  void endArray();
  /// The next member's name (inside an object).
  JsonWriter& key(std::string_view k);
  void string(std::string_view s);
  /// A number with 17 significant digits; NaN and infinities become null.
  void number(double v);
  /// A short array of numbers (a point, a pose).
  void numbers(std::initializer_list<double> values);
  void integer(std::uint64_t v);
  void boolean(bool b);
  void null();

  /// Typed arrays. `shape` is the logical shape, its product the element count.
  void f64(const std::vector<double>& v, const std::vector<std::size_t>& shape);
  void f32(const std::vector<double>& v, const std::vector<std::size_t>& shape);
  void u8(const std::vector<std::uint8_t>& v, const std::vector<std::size_t>& shape);
  void u32(const std::vector<std::uint32_t>& v, const std::vector<std::size_t>& shape);
  /// i16 with the quantization of quantizationOf(v, shape.back()).
  void i16(const std::vector<double>& v, const std::vector<std::size_t>& shape);

  const std::string& text() const { return out_; }
  std::string take() { return std::move(out_); }

 private:
  void separate();
  void typed(std::string_view dtype, std::span<const std::uint8_t> bytes,
             const std::vector<std::size_t>& shape, const Quantization* q);

  std::string out_;
  std::vector<bool> first_;  ///< per open container: no member written yet
  bool after_key_ = false;
};

/// `s` as a JSON string literal, quoted, with `<` escaped so that the text can sit inside a
/// <script> element (no "</script>" can end it early).
std::string jsonString(std::string_view s);

}  // namespace formsim::view
