// The sample-based filter of AMCL: particle storage, weighting, KLD-adaptive systematic
// resampling with Augmented-MCL recovery, and clustering into pose hypotheses.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "core/pose.hpp"
#include "core/random.hpp"
#include "localization/kld.hpp"
#include "localization/motion_model.hpp"
#include "maps/occupancy_map.hpp"

namespace formsim {

/// Systematic (low-variance) resampling, O(N + n): output j takes the particle whose cumulative
/// weight interval contains (u + j) / n, u in [0, 1). `weights` must sum to 1 (within rounding).
/// Particle i is picked floor(n w_i) or ceil(n w_i) times. Writes n indices into `out`.
void systematicResample(std::span<const double> weights, double u, std::span<std::size_t> out);

/// Uniform poses over the FREE cells of a map (a uniform cell, a uniform point inside it, a
/// uniform heading), for global initialisation and recovery particles.
class FreeSpaceSampler {
 public:
  FreeSpaceSampler() = default;
  explicit FreeSpaceSampler(const OccupancyMap& map);
  Pose2 sample(RandomStream& rng) const;
  std::size_t freeCells() const { return free_.size(); }

 private:
  std::vector<std::uint32_t> free_;
  double res_ = 1.0;
  Pose2 origin_;
  int width_ = 0;
};

struct FilterParams {
  std::size_t min_particles = 500;
  std::size_t max_particles = 2000;
  double pf_err = 0.05;
  double pf_z = 0.99;  ///< probability; the KLD z is its upper standard-normal quantile
  double alpha_slow = 0.0;
  double alpha_fast = 0.0;
};

/// A pose hypothesis: a cluster of particles.
struct PoseHypothesis {
  double weight = 0.0;  ///< total particle weight of the cluster
  Pose2 mean;           ///< weighted mean, circular mean of the heading
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< x, y, yaw
};

class ParticleFilter {
 public:
  ParticleFilter() = default;
  explicit ParticleFilter(const FilterParams& params);

  /// max_particles samples from N(mean, cov) (nav2's pf_init), equal weights.
  void initGaussian(const Pose2& mean, const Eigen::Matrix3d& cov, RandomStream& rng);
  /// max_particles samples uniform over the free space (nav2's global localisation).
  void initUniform(const FreeSpaceSampler& free, RandomStream& rng);

  /// Mutable access: forgets the headings and bins cached for the current poses.
  std::span<Particle> particles() {
    headings_valid_ = bins_valid_ = false;
    return {particles_.data(), particles_.size()};
  }
  std::span<const Particle> particles() const { return {particles_.data(), particles_.size()}; }
  std::span<double> likelihoodBuffer() { return {likelihood_.data(), particles_.size()}; }
  /// cos and sin of every particle's heading, computed once per set of poses: the laser model
  /// and computeEstimate() both need them.
  std::span<const double> headingCos() {
    updateHeadings();
    return {cos_.data(), particles_.size()};
  }
  std::span<const double> headingSin() {
    updateHeadings();
    return {sin_.data(), particles_.size()};
  }

  /// w_i <- w_i p_i with log p = likelihoodBuffer(), then normalise (shifted by the largest
  /// log p, so nothing underflows); updates the Augmented-MCL averages w_slow, w_fast from
  /// w_avg = sum_i w_i p_i^e, e = `avg_exponent` (see LaserSensorModel::averageExponent), the
  /// prior-weighted mean of the raw per-beam likelihoods. The averages are bias-corrected
  /// exponential averages (gain alpha / (1 - (1 - alpha)^k) at the k-th update): the running
  /// mean at first, Probabilistic Robotics' w += alpha (w_avg - w) once k >> 1 / alpha.
  void applyLogLikelihoods(double avg_exponent);
  /// KLD-sampling resample: draws n particles systematically, where n is the smallest count
  /// with n >= clamp(kldBound(k(n)), min, max), k(n) the bins the new set occupies; with
  /// probability max(0, 1 - w_fast / w_slow) a slot gets a uniform free-space pose instead.
  void resample(const FreeSpaceSampler& free, RandomStream& rng);
  /// Clusters the weighted particles (connected occupied bins, 26-neighbourhood, heading bins
  /// wrap) and returns the hypothesis of the heaviest cluster.
  const PoseHypothesis& computeEstimate();
  const std::vector<PoseHypothesis>& hypotheses() const { return hypotheses_; }

  double wSlow() const { return w_slow_; }
  double wFast() const { return w_fast_; }
  /// The recovery probability max(0, 1 - w_fast / w_slow) the next resample uses.
  double recoveryProbability() const;
  const FilterParams& params() const { return params_; }
  double zQuantile() const { return z_; }

 private:
  void updateHeadings();
  void updateAverages(double w_avg);
  void resetAverages() {
    w_slow_ = w_fast_ = 0.0;
    decay_slow_ = decay_fast_ = 1.0;
    avg_samples_ = 0;
  }

  FilterParams params_;
  double z_ = 0.0;
  std::vector<Particle> particles_, scratch_;
  std::vector<double> likelihood_, weights_;
  std::vector<std::size_t> picks_;
  BinTable bins_;
  std::vector<int> bin_of_, parent_, cluster_of_root_;
  std::vector<PoseHypothesis> hypotheses_;
  struct Acc {
    double w, x, y, c, s;
  };
  std::vector<Acc> acc_;
  // cos_ / sin_ hold the headings' cos and sin while headings_valid_; bin_of_ and bins_ hold
  // the particles' bins while bins_valid_ (set by computeEstimate(), which resample() follows in
  // an AMCL update: a copied particle keeps its bin). Any mutable access clears both flags.
  std::vector<double> cos_, sin_;
  bool headings_valid_ = false, bins_valid_ = false;
  std::vector<std::uint32_t> bin_seen_;  // per bin id: the stamp of the pass that last saw it
  std::uint32_t bin_stamp_ = 0;
  double w_slow_ = 0.0, w_fast_ = 0.0;
  double decay_slow_ = 1.0, decay_fast_ = 1.0;  // (1 - alpha)^samples
  std::uint64_t avg_samples_ = 0;
};

}  // namespace formsim
