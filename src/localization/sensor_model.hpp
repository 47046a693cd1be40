// Laser measurement models of AMCL: the likelihood field (Probabilistic Robotics 6.4) and the
// beam model (6.3), with nav2_amcl's parameters and its way of combining beams.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "localization/motion_model.hpp"
#include "maps/likelihood_field.hpp"
#include "maps/occupancy_map.hpp"
#include "maps/ray_cast.hpp"
#include "sensors/laser_scan.hpp"

namespace formsim {

enum class LaserModelType { kLikelihoodField, kBeam };

struct LaserModelParams {
  LaserModelType type = LaserModelType::kLikelihoodField;
  double z_hit = 0.5;
  double z_short = 0.05;  ///< beam model only
  double z_max = 0.05;    ///< beam model only
  double z_rand = 0.5;
  double sigma_hit = 0.2;            ///< m
  double lambda_short = 0.1;         ///< 1/m, beam model only
  double likelihood_max_dist = 2.0;  ///< m, likelihood field only
  int max_beams = 60;
  double laser_min_range = -1.0;   ///< m; <= 0: the scan's range_min
  double laser_max_range = 100.0;  ///< m; <= 0: the scan's range_max; else min(scan's, this)
  /// true: p = prod pz (summed in log space); false: nav2's p = 1 + sum pz^3.
  bool product = true;
};

/// Per-particle likelihoods of one scan, returned as log p. Two ways to combine the beams:
///  - product (default): p = prod over beams of pz, the textbook likelihood of independent
///    beams (Probabilistic Robotics table 6.3), summed as logs so it cannot underflow;
///  - nav2's cube sum: p = 1 + sum of pz^3, a softened product. Its likelihood is so flat
///    (with nav2's defaults a 10 cm offset lowers p by 1 %) that the steady-state spread of the
///    filter is ~ sqrt(motion std x likelihood width) = 6-10 cm in the lab room; the product
///    tracks to 2-3 cm. The product's overconfidence is held in check by using at most
///    max_beams beams spread over the scan.
class LaserSensorModel {
 public:
  LaserSensorModel(const OccupancyMap& map, const LaserModelParams& params);
  /// Shares the distance field (and, for the beam model, the ray caster) of the map; `field`
  /// must have params.likelihood_max_dist as its cap.
  LaserSensorModel(const OccupancyMap& map, const LaserModelParams& params,
                   std::shared_ptr<const LikelihoodField> field,
                   std::shared_ptr<const GridRayCaster> caster);

  /// Selects max_beams beams spread evenly over the scan (first and last included) and
  /// precomputes their end points in the robot frame; `mount` is the laser pose on the robot.
  /// Readings <= range_min count as max range (nav2). Reuses buffers.
  void setScan(const LaserScan& scan, const Pose2& mount);
  /// The beams setScan reads of a scan of `beams` beams: 1 for each of them, 0 elsewhere.
  std::vector<std::uint8_t> beamsRead(std::size_t beams) const;
  /// Writes log p for each particle into out (out.size() == particles.size()).
  void logLikelihoods(std::span<const Particle> particles, std::span<double> out) const;
  /// The same with cos and sin of every particle's heading given (ParticleFilter::headingCos,
  /// headingSin): the likelihood field uses them when the map is not turned.
  void logLikelihoods(std::span<const Particle> particles, std::span<const double> cos_theta,
                      std::span<const double> sin_theta, std::span<double> out) const;
  /// log p of one pose (for tests).
  double logLikelihood(const Pose2& pose) const;
  /// The exponent that turns log p into the per-scan likelihood the recovery averages track:
  /// 1 / (beams used) for the product (the geometric mean per beam), 1 for the cube sum (nav2).
  double averageExponent() const;

  const LaserModelParams& params() const { return params_; }
  const LikelihoodField& field() const { return *field_; }
  std::size_t beamsUsed() const { return beams_.size(); }

  /// A particle pose in the map frame (m) with the cos and sin of its heading: the input of
  /// the likelihood-field kernels.
  struct MapPose {
    double x, y, c, s;
  };

 private:
  struct Beam {
    double range;   // m, as measured (clipped to range_max)
    double ca, sa;  // beam direction in the laser frame
    double ex, ey;  // end point in the robot frame (likelihood field), m
    bool max;       // reading at range_max (no return)
  };
  double beamModel(const Pose2& map_pose) const;
  MapPose mapPose(const Pose2& world) const;
  // Log likelihood of one pose in the likelihood field.
  double likelihoodField(const MapPose& pose) const;
  // The same for kBlock poses at once in SIMD registers: every lane runs the very operations
  // of likelihoodField in the same order, so the results are the same bits.
  static constexpr int kBlock = 16;
  void likelihoodFieldBlock(const MapPose* poses, double* out) const;

  LaserModelParams params_;
  std::shared_ptr<const LikelihoodField> field_;
  std::shared_ptr<const GridRayCaster> caster_;  // beam model only
  // Per cell, then one more entry at index width * height for points off the grid (see
  // cellIndex): z_hit exp(-d^2 / (2 sigma^2)) of the cell's distance, and the same at max
  // distance for the extra entry.
  std::vector<float> hit_table_;
  // log(hit + z_rand / range_max) per cell and off the grid, for the product.
  std::vector<float> log_table_;
  double log_table_range_max_ = -1.0;  // range_max the log table was built for
  double inv_res_ = 1.0;
  double map_yaw_ = 0.0;
  Pose2 mount_;
  double range_max_ = 0.0;
  std::vector<Beam> beams_;
  // cos and sin of the directions of the beams read, for the scan geometry they were taken for.
  struct BeamDirections {
    std::size_t scan_beams = 0;
    double angle_min = 0.0, angle_increment = 0.0;
    std::vector<double> ca, sa;
  } beam_dirs_;
  // End points (robot frame, m) of the beams with a return, in scan order: the likelihood
  // field's input, without the max-range beams it skips.
  std::vector<double> end_x_, end_y_;
};

}  // namespace formsim
