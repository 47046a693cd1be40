#include "view/json_writer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace formsim::view {

static_assert(std::endian::native == std::endian::little,
              "typed arrays are written in memory order, which must be little-endian");

std::string base64(std::span<const std::uint8_t> bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t w = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += kAlphabet[(w >> 18) & 63];
    out += kAlphabet[(w >> 12) & 63];
    out += kAlphabet[(w >> 6) & 63];
    out += kAlphabet[w & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    const std::uint32_t w = (bytes[i] << 16) | (rest == 2 ? bytes[i + 1] << 8 : 0);
    out += kAlphabet[(w >> 18) & 63];
    out += kAlphabet[(w >> 12) & 63];
    out += rest == 2 ? kAlphabet[(w >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

Quantization quantizationOf(const std::vector<double>& values, std::size_t cols) {
  cols = std::max<std::size_t>(cols, 1);
  Quantization q;
  for (std::size_t c = 0; c < cols; ++c) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = c; i < values.size(); i += cols)
      if (std::isfinite(values[i])) {
        lo = std::min(lo, values[i]);
        hi = std::max(hi, values[i]);
      }
    if (!(lo <= hi)) lo = hi = 0.0;
    // A constant column still needs a nonzero scale; 1e-9 keeps it exact enough.
    q.offset.push_back(0.5 * (lo + hi));
    q.scale.push_back(std::max((hi - lo) / 65534.0, 1e-9));
  }
  return q;
}

std::vector<std::int16_t> quantize(const std::vector<double>& values, const Quantization& q) {
  const std::size_t cols = q.scale.size();
  std::vector<std::int16_t> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (!std::isfinite(v)) {
      out[i] = std::numeric_limits<std::int16_t>::min();
      continue;
    }
    const double r = std::round((v - q.offset[i % cols]) / q.scale[i % cols]);
    out[i] = static_cast<std::int16_t>(std::clamp(r, -32767.0, 32767.0));
  }
  return out;
}

std::string jsonString(std::string_view s) { return formsim::jsonString(s, true); }

void JsonWriter::typed(std::string_view dtype, std::span<const std::uint8_t> bytes,
                       const std::vector<std::size_t>& shape, const Quantization* q) {
  beginObject();
  key("dtype").string(dtype);
  key("shape").beginArray();
  for (const std::size_t d : shape) integer(d);
  endArray();
  if (q) {
    key("scale").beginArray();
    for (const double s : q->scale) number(s);
    endArray();
    key("offset").beginArray();
    for (const double o : q->offset) number(o);
    endArray();
  }
  // Base64 needs no escaping: the text goes in as it is (jsonString would look at each byte).
  key("b64");
  rawValue('"' + base64(bytes) + '"');
  endObject();
}

namespace {
template <class T>
std::span<const std::uint8_t> asBytes(const std::vector<T>& v) {
  return {reinterpret_cast<const std::uint8_t*>(v.data()), v.size() * sizeof(T)};
}
}  // namespace

void JsonWriter::f64(const std::vector<double>& v, const std::vector<std::size_t>& shape) {
  typed("f64", asBytes(v), shape, nullptr);
}
void JsonWriter::f32(const std::vector<double>& v, const std::vector<std::size_t>& shape) {
  const std::vector<float> f(v.begin(), v.end());
  typed("f32", asBytes(f), shape, nullptr);
}
void JsonWriter::u8(const std::vector<std::uint8_t>& v, const std::vector<std::size_t>& shape) {
  typed("u8", asBytes(v), shape, nullptr);
}
void JsonWriter::u32(const std::vector<std::uint32_t>& v, const std::vector<std::size_t>& shape) {
  typed("u32", asBytes(v), shape, nullptr);
}
void JsonWriter::i16(const std::vector<double>& v, const std::vector<std::size_t>& shape) {
  const Quantization q = quantizationOf(v, shape.size() > 1 ? shape.back() : 1);
  typed("i16", asBytes(quantize(v, q)), shape, &q);
}

}  // namespace formsim::view
