#include "core/random.hpp"

#include <cmath>

namespace formsim {

namespace {
constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

void RandomStream::reseed(std::uint64_t seed) {
  // SplitMix64 fills the state, as the xoshiro authors recommend; it is never all zero.
  std::uint64_t z = seed;
  for (auto& s : s_) {
    s = mix64(z);
    z += 0x9e3779b97f4a7c15ULL;
  }
}

std::uint64_t RandomStream::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double RandomStream::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

std::uint64_t RandomStream::below(std::uint64_t n) {
  // Lemire-free rejection: discard the top partial range so every value is equally likely.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t r = next();
  while (r >= limit) r = next();
  return r % n;
}

namespace {

// Marsaglia & Tsang's ziggurat (J. Stat. Softw. 5(8), 2000) with 128 layers: a draw is one
// 32-bit value, a table lookup and a multiply 98.8 % of the time; only the rest needs exp/log.
// The polar method it replaces spent a log and a sqrt on every pair, and the laser draws one
// normal per beam.
struct Ziggurat {
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;          // start of the tail
  static constexpr double kArea = 9.91256303526217e-3;  // area of each layer
  std::uint32_t k[kLayers];
  double w[kLayers], f[kLayers];

  Ziggurat() {
    const double m = 2147483648.0;  // 2^31
    double d = kR, t = kR;
    const double q = kArea / std::exp(-0.5 * d * d);
    k[0] = static_cast<std::uint32_t>((d / q) * m);
    k[1] = 0;
    w[0] = q / m;
    w[kLayers - 1] = d / m;
    f[0] = 1.0;
    f[kLayers - 1] = std::exp(-0.5 * d * d);
    for (int i = kLayers - 2; i >= 1; --i) {
      d = std::sqrt(-2.0 * std::log(kArea / d + std::exp(-0.5 * d * d)));
      k[i + 1] = static_cast<std::uint32_t>((d / t) * m);
      t = d;
      f[i] = std::exp(-0.5 * d * d);
      w[i] = d / m;
    }
  }
};

const Ziggurat& ziggurat() {
  static const Ziggurat z;
  return z;
}

}  // namespace

double RandomStream::normal() {
  const Ziggurat& z = ziggurat();
  // A uniform in (0, 1), never 0, for the logs of the tail.
  auto open_uniform = [this] { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; };
  for (;;) {
    const auto hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(next() >> 32));
    const int iz = static_cast<int>(static_cast<std::uint32_t>(hz) & (Ziggurat::kLayers - 1));
    const double x = hz * z.w[iz];
    const std::int64_t mag = hz < 0 ? -static_cast<std::int64_t>(hz) : hz;
    if (mag < static_cast<std::int64_t>(z.k[iz])) return x;  // inside the layer's rectangle
    if (iz == 0) {
      // The tail beyond kR (Marsaglia 1964).
      double tx, ty;
      do {
        tx = -std::log(open_uniform()) / Ziggurat::kR;
        ty = -std::log(open_uniform());
      } while (ty + ty < tx * tx);
      return hz > 0 ? Ziggurat::kR + tx : -Ziggurat::kR - tx;
    }
    // The wedge between the layer's rectangle and the curve.
    if (z.f[iz] + open_uniform() * (z.f[iz - 1] - z.f[iz]) < std::exp(-0.5 * x * x)) return x;
  }
}

}  // namespace formsim
