// Laser measurement models of AMCL: the likelihood field (Probabilistic Robotics 6.4) and the
// beam model (6.3), with nav2_amcl's parameters and its way of combining beams.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "localization/likelihood_field.hpp"
#include "localization/motion_model.hpp"
#include "localization/occupancy_map.hpp"
#include "localization/ray_cast.hpp"
#include "sensors/laser_scan.hpp"

namespace formsim {

enum class LaserModelType { kLikelihoodField, kBeam };

struct LaserModelParams {
  LaserModelType type = LaserModelType::kLikelihoodField;
  double z_hit = 0.5;
  double z_short = 0.05;  ///< beam model only
  double z_max = 0.05;    ///< beam model only
  double z_rand = 0.5;
  double sigma_hit = 0.2;     ///< m
  double lambda_short = 0.1;  ///< 1/m, beam model only
  double likelihood_max_dist = 2.0;  ///< m, likelihood field only
  int max_beams = 60;
  double laser_min_range = -1.0;  ///< m; <= 0: the scan's range_min
  double laser_max_range = 100.0; ///< m; <= 0: the scan's range_max; else min(scan's, this)
};

/// Per-particle likelihoods p of one scan. Beams are combined as nav2 does:
/// p = 1 + sum over beams of pz^3, a deliberately softened product. The exact product of
/// independent beams (sum of logs) makes the weights so peaked that a handful of particles take
/// all the weight, because real beams are strongly correlated; the cube sum keeps a
/// multi-modal cloud alive while ranking particles in the same order for consistent beams.
class LaserSensorModel {
 public:
  LaserSensorModel(const OccupancyMap& map, const LaserModelParams& params);

  /// Selects max_beams beams spread evenly over the scan (first and last included) and
  /// precomputes their end points in the robot frame; `mount` is the laser pose on the robot.
  /// Readings <= range_min count as max range (nav2). Reuses buffers.
  void setScan(const LaserScan& scan, const Pose2& mount);
  /// Writes p for each particle into out (out.size() == particles.size()).
  void likelihoods(std::span<const Particle> particles, std::span<double> out) const;
  /// p of one pose (for tests).
  double likelihood(const Pose2& pose) const;

  const LaserModelParams& params() const { return params_; }
  const LikelihoodField& field() const { return field_; }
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
  LikelihoodField field_;
  GridRayCaster caster_;
  std::vector<float> hit_table_;  // z_hit exp(-d^2 / (2 sigma^2)) per cell
  float hit_outside_ = 0.0f;      // the same at max distance, for points off the map
  double inv_res_ = 1.0;
  double map_yaw_ = 0.0;
  Pose2 mount_;
  double range_max_ = 0.0;
  std::vector<Beam> beams_;
};

}  // namespace formsim
