#include "localization/kld.hpp"

#include <cmath>
#include <stdexcept>

#include "core/random.hpp"

namespace formsim {

double inverseNormalCdf(double p) {
  if (!(p > 0.0 && p < 1.0)) throw std::domain_error("inverseNormalCdf: p must be in (0, 1)");
  // Acklam's coefficients for the central region and the two tails.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double kLow = 0.02425, kHigh = 1.0 - kLow;
  double x;
  if (p < kLow) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p <= kHigh) {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log(1.0 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  // One Halley step on f(x) = Phi(x) - p, Phi(x) = erfc(-x/sqrt2)/2.
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

double kldBound(std::size_t k, double pf_err, double z) {
  if (k <= 1) return 0.0;
  const double km1 = static_cast<double>(k - 1);
  const double a = 2.0 / (9.0 * km1);
  const double b = 1.0 - a + std::sqrt(a) * z;
  return km1 / (2.0 * pf_err) * b * b * b;
}

PoseBin PoseBin::fromKey(std::uint64_t key) {
  constexpr std::int64_t kOff = 1 << 27;
  PoseBin b;
  b.x = static_cast<int>(static_cast<std::int64_t>((key >> 36) & 0xFFFFFFF) - kOff);
  b.y = static_cast<int>(static_cast<std::int64_t>((key >> 8) & 0xFFFFFFF) - kOff);
  b.theta = static_cast<int>(key & 0xFF);
  return b;
}

void BinTable::reserve(std::size_t max_entries) {
  std::size_t cap = 16;
  while (cap < 2 * max_entries) cap <<= 1;  // load factor <= 1/2
  slots_.assign(cap, 0);
  ids_.assign(cap, -1);
  keys_by_id_.clear();
  keys_by_id_.reserve(max_entries);
  mask_ = cap - 1;
}

void BinTable::clear() {
  // Clearing only the used slots keeps clear() O(size) instead of O(capacity).
  for (const std::uint64_t k : keys_by_id_) {
    std::size_t i = mix64(k) & mask_;
    while (slots_[i] != k + 1) i = (i + 1) & mask_;
    slots_[i] = 0;
    ids_[i] = -1;
  }
  keys_by_id_.clear();
}

void BinTable::overflow() { throw std::length_error("BinTable: more bins than reserved"); }

int BinTable::find(std::uint64_t key) const {
  std::size_t i = mix64(key) & mask_;
  while (slots_[i] != 0) {
    if (slots_[i] == key + 1) return ids_[i];
    i = (i + 1) & mask_;
  }
  return -1;
}

}  // namespace formsim
