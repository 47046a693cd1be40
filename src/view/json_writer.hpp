// The page's data block is written with formsim's JSON writer (io/json_writer.hpp), extended here
// by typed arrays packed as {"dtype", "shape", "b64"} (little-endian, base64): the page decodes
// them into JS typed arrays without parsing millions of numbers as text (docs/viewer.md, "Data
// format").
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/json_writer.hpp"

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

/// The page's JSON writer: formsim::JsonWriter (io/json_writer.hpp) with every string made safe
/// for a <script> element, and typed arrays.
class JsonWriter : public formsim::JsonWriter {
 public:
  JsonWriter() : formsim::JsonWriter(Options{.script_safe = true}) {}

  /// As formsim::JsonWriter::key, returning this writer so that a typed array can follow.
  JsonWriter& key(std::string_view k) {
    formsim::JsonWriter::key(k);
    return *this;
  }

  /// Typed arrays. `shape` is the logical shape, its product the element count.
  void f64(const std::vector<double>& v, const std::vector<std::size_t>& shape);
  void f32(const std::vector<double>& v, const std::vector<std::size_t>& shape);
  void u8(const std::vector<std::uint8_t>& v, const std::vector<std::size_t>& shape);
  void u32(const std::vector<std::uint32_t>& v, const std::vector<std::size_t>& shape);
  /// i16 with the quantization of quantizationOf(v, shape.back()).
  void i16(const std::vector<double>& v, const std::vector<std::size_t>& shape);

 private:
  void typed(std::string_view dtype, std::span<const std::uint8_t> bytes,
             const std::vector<std::size_t>& shape, const Quantization* q);
};

/// `s` as a JSON string literal that can sit inside a <script> element: formsim::jsonString(s,
/// true).
std::string jsonString(std::string_view s);

}  // namespace formsim::view
