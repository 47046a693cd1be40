// KLD-sampling (Fox 2003): how many particles a histogram with k occupied bins needs.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/pose.hpp"
#include "core/random.hpp"

namespace formsim {

/// Inverse of the standard normal CDF, Phi^-1(p) for p in (0, 1): Acklam's rational
/// approximation (relative error 1.15e-9) refined by one Halley step on erfc, which brings it to
/// about double precision. inverseNormalCdf(0.99) = 2.3263478740408408.
double inverseNormalCdf(double p);

/// The KLD bound n = (k-1)/(2 err) (1 - 2/(9(k-1)) + sqrt(2/(9(k-1))) z)^3 (Fox 2003, eq. 12),
/// z the upper quantile Phi^-1(pf_z). Unclamped; 0 for k <= 1.
double kldBound(std::size_t k, double pf_err, double z);

/// Histogram bin of a pose for KLD-sampling and clustering: 0.5 m x 0.5 m x 10 degrees, as
/// nav2_amcl's pf kd-tree.
struct PoseBin {
  static constexpr double kXY = 0.5;                                       ///< m
  static constexpr double kTheta = 10.0 * 3.14159265358979323846 / 180.0;  ///< rad
  static constexpr int kThetaBins = 36;
  int x = 0, y = 0, theta = 0;  ///< theta in [0, 36), wraps around

  // Inline: computeEstimate() and resample() bin every particle of every update.
  static PoseBin of(const Pose2& p) {
    PoseBin b;
    b.x = static_cast<int>(std::floor(p.x / kXY));
    b.y = static_cast<int>(std::floor(p.y / kXY));
    const int t = static_cast<int>(std::floor((wrapAngle(p.theta) + std::numbers::pi) / kTheta));
    // t is in [0, 36] for every finite heading; the modulo is for 36 (rounding at +pi).
    b.theta = t >= 0 && t < kThetaBins ? t : ((t % kThetaBins) + kThetaBins) % kThetaBins;
    return b;
  }
  /// 28 bits each for x and y (offset to be non-negative), 8 for theta.
  std::uint64_t key() const {
    constexpr std::int64_t kOff = 1 << 27;
    const auto ux = static_cast<std::uint64_t>((x + kOff) & 0xFFFFFFF);
    const auto uy = static_cast<std::uint64_t>((y + kOff) & 0xFFFFFFF);
    return ux << 36 | uy << 8 | static_cast<std::uint64_t>(theta);
  }
  static PoseBin fromKey(std::uint64_t key);
};

/// An open-addressing hash set of bins with dense ids; sized once, cleared without allocating.
class BinTable {
 public:
  explicit BinTable(std::size_t max_entries = 0) { reserve(max_entries); }
  void reserve(std::size_t max_entries);
  void clear();
  /// Dense id (0, 1, ...) of the bin, inserting it if new.
  int insert(std::uint64_t key) {
    if (2 * (keys_by_id_.size() + 1) > slots_.size()) overflow();
    std::size_t i = mix64(key) & mask_;
    while (slots_[i] != 0) {
      if (slots_[i] == key + 1) return ids_[i];
      i = (i + 1) & mask_;
    }
    slots_[i] = key + 1;
    ids_[i] = static_cast<int>(keys_by_id_.size());
    keys_by_id_.push_back(key);
    return ids_[i];
  }
  /// Dense id or -1 if absent.
  int find(std::uint64_t key) const;
  std::size_t size() const { return keys_by_id_.size(); }
  std::uint64_t keyOf(int id) const { return keys_by_id_[static_cast<std::size_t>(id)]; }

 private:
  [[noreturn]] static void overflow();
  std::vector<std::uint64_t> slots_;  // key + 1, 0 = empty
  std::vector<int> ids_;
  std::vector<std::uint64_t> keys_by_id_;
  std::size_t mask_ = 0;
};

}  // namespace formsim
