// Laser measurement models of AMCL: the likelihood field (Probabilistic Robotics 6.4) and the
// beam model (6.3), with nav2_amcl's parameters and its way of combining beams.
#pragma once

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
  /// Writes log p for each particle into out (out.size() == particles.size()).
  void logLikelihoods(std::span<const Particle> particles, std::span<double> out) const;
  /// log p of one pose (for tests).
  double logLikelihood(const Pose2& pose) const;
  /// The exponent that turns log p into the per-scan likelihood the recovery averages track:
  /// 1 / (beams used) for the product (the geometric mean per beam), 1 for the cube sum (nav2).
  double averageExponent() const;

  const LaserModelParams& params() const { return params_; }
  const LikelihoodField& field() const { return *field_; }
  std::size_t beamsUsed() const { return beams_.size(); }

 private:
  struct Beam {
    double range;   // m, as measured (clipped to range_max)
    double ca, sa;  // beam direction in the laser frame
    double ex, ey;  // end point in the robot frame (likelihood field), m
    bool max;       // reading at range_max (no return)
  };
  double likelihoodField(const Pose2& map_pose) const;
  double beamModel(const Pose2& map_pose) const;

  LaserModelParams params_;
  std::shared_ptr<const LikelihoodField> field_;
  std::shared_ptr<const GridRayCaster> caster_;  // beam model only
  std::vector<float> hit_table_;                 // z_hit exp(-d^2 / (2 sigma^2)) per cell
  float hit_outside_ = 0.0f;                     // the same at max distance, for points off the map
  std::vector<float> log_table_;  // log(hit + z_rand / range_max) per cell, for the product
  float log_outside_ = 0.0f;
  double log_table_range_max_ = -1.0;  // range_max the log table was built for
  double inv_res_ = 1.0;
  double map_yaw_ = 0.0;
  Pose2 mount_;
  double range_max_ = 0.0;
  std::vector<Beam> beams_;
};

}  // namespace formsim
