// Seeded random streams. Every random draw in formsim comes from a RandomStream owned by exactly
// one component; its seed is derived from (run seed, robot, component) so that one component
// drawing more numbers never shifts another's stream. The distributions are written here rather
// than taken from <random>, whose distributions differ between standard libraries.
#pragma once

#include <cstdint>
#include <string_view>

#include "core/hash.hpp"

namespace formsim {

/// A stable hash of a name, used to derive stream seeds.
constexpr std::uint64_t hashName(std::string_view s) { return fnv1a(s); }

/// SplitMix64 finaliser: mixes a 64-bit value into a well-distributed one.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// Seed of the stream of `component` on `owner` (a robot name, or "world") in run `run_seed`.
constexpr std::uint64_t streamSeed(std::uint64_t run_seed, std::string_view owner,
                                   std::string_view component) {
  return mix64(mix64(run_seed ^ hashName(owner)) ^ hashName(component));
}

/// xoshiro256** generator with its own uniform and normal transforms.
class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed = 0) { reseed(seed); }

  void reseed(std::uint64_t seed);

  /// Next raw 64-bit value.
  std::uint64_t next();
  /// Uniform in [0, 1), 53 bits of resolution.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n), unbiased; n > 0.
  std::uint64_t below(std::uint64_t n);
  /// Standard normal by the ziggurat method (Marsaglia & Tsang 2000).
  double normal();
  /// Normal with mean and standard deviation.
  double normal(double mean, double stddev) { return mean + stddev * normal(); }
  /// True with probability p.
  bool bernoulli(double p) { return uniform() < p; }

 private:
  std::uint64_t s_[4] = {};
};

}  // namespace formsim
