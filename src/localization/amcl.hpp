// AMCL for one robot: nav2_amcl's algorithm and parameters on formsim's deterministic streams.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/pose.hpp"
#include "core/pose_confidence.hpp"
#include "core/random.hpp"
#include "core/schema.hpp"
#include "localization/motion_model.hpp"
#include "localization/particle_filter.hpp"
#include "localization/sensor_model.hpp"
#include "maps/map_fields.hpp"
#include "maps/occupancy_map.hpp"
#include "sensors/laser_scan.hpp"

namespace formsim {

/// nav2_amcl's parameters, same names, nav2 defaults (docs.nav2.org "Configuring AMCL" and
/// nav2_amcl/src/amcl_node.cpp). Frame, topic and TF parameters have no meaning here.
struct AmclParams {
  double alpha1 = 0.2;                     ///< rotation noise from rotation (variance coefficient)
  double alpha2 = 0.2;                     ///< rotation noise from translation
  double alpha3 = 0.2;                     ///< translation noise from translation
  double alpha4 = 0.2;                     ///< translation noise from rotation
  double alpha5 = 0.2;                     ///< omni models only (unused by the differential model)
  double beam_skip_distance = 0.5;         ///< m (beam skipping: not supported, see docs)
  double beam_skip_error_threshold = 0.9;  ///< fraction
  double beam_skip_threshold = 0.3;        ///< fraction
  bool do_beamskip = false;                ///< must stay false
  double lambda_short = 0.1;               ///< 1/m, beam model
  double laser_likelihood_max_dist = 2.0;  ///< m, likelihood field cap
  double laser_max_range = 100.0;          ///< m; <= 0: the scan's range_max
  double laser_min_range = -1.0;           ///< m; <= 0: the scan's range_min
  std::string laser_model_type = "likelihood_field";  ///< likelihood_field | beam
  /// formsim extension (not in nav2): "product" (default) or "nav2_cube_sum", see
  /// LaserSensorModel.
  std::string laser_beam_combination = "product";
  int max_beams = 60;
  int max_particles = 2000;
  int min_particles = 500;
  double pf_err = 0.05;              ///< KLD error bound
  double pf_z = 0.99;                ///< KLD confidence: z = upper standard-normal quantile of pf_z
  double recovery_alpha_fast = 0.0;  ///< 0 disables recovery; a good value is 0.1
  double recovery_alpha_slow = 0.0;  ///< 0 disables recovery; a good value is 0.001
  int resample_interval = 1;         ///< filter updates per resampling
  std::string robot_model_type = "nav2_amcl::DifferentialMotionModel";
  double sigma_hit = 0.2;      ///< m
  double update_min_a = 0.2;   ///< rad of rotation before a filter update
  double update_min_d = 0.25;  ///< m of translation (per odometry axis, as nav2) before an update
  double z_hit = 0.5;
  double z_max = 0.05;
  double z_rand = 0.5;
  double z_short = 0.05;

  // formsim extension (not in nav2): when the filter counts as localized (docs/localization.md,
  // "When is a robot localized"). Each filter update is judged on its heaviest cluster; the
  // robot is localized once localized_updates updates in a row pass. They decide only what is
  // recorded and reported, never the filter.
  double localized_min_weight = 0.9;        ///< the heaviest cluster's weight at least this
  double localized_max_position_std = 0.2;  ///< m, worst-direction position std at most this
  double localized_max_heading_std = 0.1;   ///< rad, heading std at most this
  double localized_min_fit = 0.0;           ///< per-beam scan likelihood at the estimate
  int localized_updates = 3;                ///< consecutive passing updates; typical 3

  /// Checks the combinations (min_particles <= max_particles, the z_* weights, do_beamskip
  /// false ...); throws at.error(key, ...).
  void validate(const ParamSet& at) const;
  static const Schema<AmclParams>& schema();
};

/// Whether one filter update's confidence passes the localized bounds (weight, position and
/// heading std); the localizer counts the passing updates in a row.
bool meetsLocalizedBounds(const AmclParams& params, const PoseConfidence& c);

/// AmclParams::schema().specs().
std::vector<ParamSpec> amclParamSpecs();
/// AmclParams::schema().from(params): the values, validated.
AmclParams readAmclParams(const ParamSet& params);

/// One robot's AMCL. Owns its random stream; a given seed, map, parameter set and call
/// sequence always gives the same particles. No heap allocation per update in steady state.
class AmclLocalizer {
 public:
  AmclLocalizer(const AmclParams& params, const OccupancyMap& map, std::uint64_t seed);
  /// Uses the map's precomputed fields (the likelihood field with this filter's cap, and the
  /// ray caster for the beam model) instead of computing its own.
  AmclLocalizer(const AmclParams& params, const MapFields& fields, std::uint64_t seed);

  /// Gaussian initial belief (nav2's initial pose): max_particles samples; cov is x, y, yaw.
  void initialize(const Pose2& mean, const Eigen::Matrix3d& cov);
  /// Uniform belief over the free cells (nav2's global localisation service).
  void initializeGlobal();

  /// Feeds the odometry pose (odom frame) and, when there is one, a scan. The first call after
  /// an initialisation records the odometry reference and runs a sensor update. Later calls run
  /// the motion update, the sensor update and (every resample_interval-th time) the resampling
  /// only when the odometry moved more than update_min_d along x or y or turned more than
  /// update_min_a since the last filter update (nav2's test) and a scan is given; otherwise the
  /// odometry keeps accumulating. Returns true when the filter was updated.
  bool update(const Pose2& odom_pose, const LaserScan* scan, const Pose2& laser_mount);
  /// True when a scan arriving with this odometry would run a filter update (moved at least
  /// update_min_d / update_min_a since the last one, or the first scan after initialisation):
  /// the simulation skips casting scans the filter would ignore.
  bool wantsScan(const Pose2& odom_pose) const;
  /// The beams of a `beams`-beam scan the filter reads (LaserSensorModel::beamsRead).
  std::vector<std::uint8_t> beamsRead(std::size_t beams) const { return sensor_.beamsRead(beams); }
  /// Forces the next update() with a scan to run the filter (nav2's force_update).
  void forceUpdate() { force_update_ = true; }

  /// Best estimate now: the last filter estimate composed with the odometry motion since that
  /// filter update (what nav2 publishes as map->odom combined with odom->base).
  Pose2 pose(const Pose2& odom_now) const;
  /// The estimate at the last filter update.
  const Pose2& filterPose() const { return estimate_.mean; }
  /// Covariance (x, y, yaw) of the heaviest cluster at the last filter update.
  Eigen::Matrix3d covariance() const { return estimate_.covariance; }
  /// How sure the filter was at its last update (before the first: the initial belief's
  /// covariance, not localized).
  const PoseConfidence& confidence() const { return confidence_; }
  std::size_t particleCount() const { return filter_.particles().size(); }
  const ParticleFilter& filter() const { return filter_; }
  const AmclParams& params() const { return params_; }
  /// Filter updates run so far.
  std::uint64_t updates() const { return updates_; }

 private:
  AmclParams params_;
  RandomStream rng_;
  DifferentialMotionModel motion_;
  LaserSensorModel sensor_;
  FreeSpaceSampler free_;
  ParticleFilter filter_;
  PoseHypothesis estimate_;
  PoseConfidence confidence_;
  int passing_ = 0;    // filter updates in a row that met the localized bounds
  Pose2 filter_odom_;  // odometry at the last filter update
  bool odom_init_ = false;
  bool force_update_ = false;
  int resample_count_ = 0;
  std::uint64_t updates_ = 0;

  void resetConfidence();
  void judgeUpdate();
};

/// Pose composition a (+) b and the relative pose a^-1 (+) b.
Pose2 composePose(const Pose2& a, const Pose2& b);
Pose2 relativePose(const Pose2& a, const Pose2& b);

}  // namespace formsim
