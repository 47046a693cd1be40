#include "localization/amcl.hpp"

#include <cmath>

namespace formsim {

// Defaults: nav2's documented defaults (docs.nav2.org/configuration/packages/configuring-amcl)
// which match the declare_parameter defaults in nav2_amcl/src/amcl_node.cpp.
std::vector<ParamSpec> amclParamSpecs() {
  using P = ParamSpec;
  return {
      P::number("alpha1", 0.2, "", "rotation noise from rotation (variance coefficient)", 0.0),
      P::number("alpha2", 0.2, "rad^2/m^2", "rotation noise from translation", 0.0),
      P::number("alpha3", 0.2, "", "translation noise from translation", 0.0),
      P::number("alpha4", 0.2, "m^2/rad^2", "translation noise from rotation", 0.0),
      P::number("alpha5", 0.2, "", "omni models only: strafe noise (unused)", 0.0),
      P::number("beam_skip_distance", 0.5, "m", "beam skipping distance (unsupported)", 0.0),
      P::number("beam_skip_error_threshold", 0.9, "", "beam skipping (unsupported)", 0.0, 1.0),
      P::number("beam_skip_threshold", 0.3, "", "beam skipping (unsupported)", 0.0, 1.0),
      P::boolean("do_beamskip", false, "beam skipping in the likelihood field (must be false)"),
      P::number("lambda_short", 0.1, "1/m", "exponential rate of the z_short part", 0.0),
      P::number("laser_likelihood_max_dist", 2.0, "m", "likelihood field distance cap", 1e-6),
      P::number("laser_max_range", 100.0, "m", "max range used; <= 0: the scan's range_max"),
      P::number("laser_min_range", -1.0, "m", "min range used; <= 0: the scan's range_min"),
      P::choice("laser_model_type", "likelihood_field", {"likelihood_field", "beam"},
                "laser measurement model"),
      P::choice("laser_beam_combination", "product", {"product", "nav2_cube_sum"},
                "formsim extension: product of beam likelihoods, or nav2's 1 + sum pz^3"),
      P::integer("max_beams", 60, "beams used per scan", 1, 100000),
      P::integer("max_particles", 2000, "maximum particle count", 1, 10000000),
      P::integer("min_particles", 500, "minimum particle count", 1, 10000000),
      P::number("pf_err", 0.05, "", "KLD error bound", 1e-9, 1.0),
      P::number("pf_z", 0.99, "", "KLD confidence (upper normal quantile of it)", 0.5, 1.0),
      P::number("recovery_alpha_fast", 0.0, "", "fast weight average rate; 0 = off", 0.0, 1.0),
      P::number("recovery_alpha_slow", 0.0, "", "slow weight average rate; 0 = off", 0.0, 1.0),
      P::integer("resample_interval", 1, "filter updates per resampling", 1, 1000000),
      P::choice("robot_model_type", "nav2_amcl::DifferentialMotionModel",
                {"nav2_amcl::DifferentialMotionModel"}, "odometry motion model"),
      P::number("sigma_hit", 0.2, "m", "std of the hit part", 1e-9),
      P::number("update_min_a", 0.2, "rad", "rotation before a filter update", 0.0),
      P::number("update_min_d", 0.25, "m", "translation before a filter update", 0.0),
      P::number("z_hit", 0.5, "", "weight of the hit part", 0.0, 1.0),
      P::number("z_max", 0.05, "", "weight of the max-range part (beam model)", 0.0, 1.0),
      P::number("z_rand", 0.5, "", "weight of the random part", 0.0, 1.0),
      P::number("z_short", 0.05, "", "weight of the short part (beam model)", 0.0, 1.0),
  };
}

AmclParams readAmclParams(const ParamSet& p) {
  AmclParams a;
  a.alpha1 = p.number("alpha1");
  a.alpha2 = p.number("alpha2");
  a.alpha3 = p.number("alpha3");
  a.alpha4 = p.number("alpha4");
  a.alpha5 = p.number("alpha5");
  a.beam_skip_distance = p.number("beam_skip_distance");
  a.beam_skip_error_threshold = p.number("beam_skip_error_threshold");
  a.beam_skip_threshold = p.number("beam_skip_threshold");
  a.do_beamskip = p.flag("do_beamskip");
  a.lambda_short = p.number("lambda_short");
  a.laser_likelihood_max_dist = p.number("laser_likelihood_max_dist");
  a.laser_max_range = p.number("laser_max_range");
  a.laser_min_range = p.number("laser_min_range");
  a.laser_model_type = p.text("laser_model_type");
  a.laser_beam_combination = p.text("laser_beam_combination");
  a.max_beams = static_cast<int>(p.integer("max_beams"));
  a.max_particles = static_cast<int>(p.integer("max_particles"));
  a.min_particles = static_cast<int>(p.integer("min_particles"));
  a.pf_err = p.number("pf_err");
  a.pf_z = p.number("pf_z");
  a.recovery_alpha_fast = p.number("recovery_alpha_fast");
  a.recovery_alpha_slow = p.number("recovery_alpha_slow");
  a.resample_interval = static_cast<int>(p.integer("resample_interval"));
  a.robot_model_type = p.text("robot_model_type");
  a.sigma_hit = p.number("sigma_hit");
  a.update_min_a = p.number("update_min_a");
  a.update_min_d = p.number("update_min_d");
  a.z_hit = p.number("z_hit");
  a.z_max = p.number("z_max");
  a.z_rand = p.number("z_rand");
  a.z_short = p.number("z_short");

  if (a.do_beamskip) throw p.error("do_beamskip", "beam skipping is not supported; use false");
  if (a.min_particles > a.max_particles) {
    throw p.error("min_particles", "must not exceed max_particles");
  }
  if (!(a.pf_z > 0.5 && a.pf_z < 1.0)) throw p.error("pf_z", "must be in (0.5, 1)");
  if (!(a.pf_err > 0.0 && a.pf_err < 1.0)) throw p.error("pf_err", "must be in (0, 1)");
  if (!(a.sigma_hit > 0.0)) throw p.error("sigma_hit", "must be > 0 m");
  if (a.laser_model_type == "likelihood_field" && !(a.z_hit + a.z_rand > 0.0)) {
    throw p.error("z_hit", "z_hit + z_rand must be > 0");
  }
  if (a.laser_model_type == "beam" && !(a.z_hit + a.z_short + a.z_max + a.z_rand > 0.0)) {
    throw p.error("z_hit", "z_hit + z_short + z_max + z_rand must be > 0");
  }
  if ((a.recovery_alpha_slow > 0.0) != (a.recovery_alpha_fast > 0.0)) {
    throw p.error("recovery_alpha_slow",
                  "recovery needs both recovery_alpha_slow and recovery_alpha_fast > 0");
  }
  if (a.recovery_alpha_slow > 0.0 && a.recovery_alpha_slow >= a.recovery_alpha_fast) {
    throw p.error("recovery_alpha_slow", "must be smaller than recovery_alpha_fast");
  }
  if (a.laser_min_range > 0.0 && a.laser_max_range > 0.0 &&
      a.laser_min_range >= a.laser_max_range) {
    throw p.error("laser_min_range", "must be below laser_max_range");
  }
  return a;
}

Pose2 composePose(const Pose2& a, const Pose2& b) {
  const Vec2 p = a.position() + rotate(b.position(), a.theta);
  return {p.x(), p.y(), wrapAngle(a.theta + b.theta)};
}

Pose2 relativePose(const Pose2& a, const Pose2& b) {
  const Vec2 p = rotate(b.position() - a.position(), -a.theta);
  return {p.x(), p.y(), wrapAngle(b.theta - a.theta)};
}

namespace {
LaserModelParams laserModelParams(const AmclParams& a) {
  LaserModelParams m;
  m.type = a.laser_model_type == "beam" ? LaserModelType::kBeam : LaserModelType::kLikelihoodField;
  m.z_hit = a.z_hit;
  m.z_short = a.z_short;
  m.z_max = a.z_max;
  m.z_rand = a.z_rand;
  m.sigma_hit = a.sigma_hit;
  m.lambda_short = a.lambda_short;
  m.likelihood_max_dist = a.laser_likelihood_max_dist;
  m.max_beams = a.max_beams;
  m.laser_min_range = a.laser_min_range;
  m.laser_max_range = a.laser_max_range;
  m.product = a.laser_beam_combination == "product";
  return m;
}
FilterParams filterParams(const AmclParams& a) {
  FilterParams f;
  f.min_particles = static_cast<std::size_t>(a.min_particles);
  f.max_particles = static_cast<std::size_t>(a.max_particles);
  f.pf_err = a.pf_err;
  f.pf_z = a.pf_z;
  f.alpha_slow = a.recovery_alpha_slow;
  f.alpha_fast = a.recovery_alpha_fast;
  return f;
}
}  // namespace

AmclLocalizer::AmclLocalizer(const AmclParams& params, const OccupancyMap& map, std::uint64_t seed)
    : params_(params),
      rng_(seed),
      motion_{params.alpha1, params.alpha2, params.alpha3, params.alpha4},
      sensor_(map, laserModelParams(params)),
      free_(map),
      filter_(filterParams(params)) {}

AmclLocalizer::AmclLocalizer(const AmclParams& params, const MapFields& fields, std::uint64_t seed)
    : params_(params),
      rng_(seed),
      motion_{params.alpha1, params.alpha2, params.alpha3, params.alpha4},
      sensor_(*fields.map, laserModelParams(params),
              fields.field(params.laser_likelihood_max_dist)
                  ? fields.field(params.laser_likelihood_max_dist)
                  : std::make_shared<const LikelihoodField>(*fields.map,
                                                            params.laser_likelihood_max_dist),
              fields.caster),
      free_(*fields.map),
      filter_(filterParams(params)) {}

void AmclLocalizer::initialize(const Pose2& mean, const Eigen::Matrix3d& cov) {
  filter_.initGaussian(mean, cov, rng_);
  estimate_ = PoseHypothesis{1.0, mean, cov};
  odom_init_ = false;  // the next update() takes its odometry as the reference
  resample_count_ = 0;
}

void AmclLocalizer::initializeGlobal() {
  filter_.initUniform(free_, rng_);
  estimate_ = filter_.computeEstimate();
  odom_init_ = false;
  resample_count_ = 0;
}

bool AmclLocalizer::wantsScan(const Pose2& odom) const {
  if (!odom_init_ || force_update_) return true;
  const Pose2 delta = relativePose(filter_odom_, odom);
  const double dx = odom.x - filter_odom_.x, dy = odom.y - filter_odom_.y;
  return std::abs(dx) > params_.update_min_d || std::abs(dy) > params_.update_min_d ||
         std::abs(delta.theta) > params_.update_min_a;
}

bool AmclLocalizer::update(const Pose2& odom, const LaserScan* scan, const Pose2& mount) {
  if (scan == nullptr) return false;  // nav2 runs the filter only on scans
  const bool due = wantsScan(odom);
  if (!odom_init_) {
    // First scan after an initialisation: no motion to apply, but weigh the belief.
    filter_odom_ = odom;
    odom_init_ = true;
  }
  if (!due) return false;
  force_update_ = false;

  // Prediction: the odometry step since the last filter update, applied to every particle.
  if (odom != filter_odom_) {
    motion_.apply(filter_.particles(), OdometryStep::between(filter_odom_, odom), rng_);
  }
  // Correction.
  sensor_.setScan(*scan, mount);
  sensor_.logLikelihoods(filter_.particles(), filter_.likelihoodBuffer());
  filter_.applyLogLikelihoods(sensor_.averageExponent());
  estimate_ = filter_.computeEstimate();
  filter_odom_ = odom;
  ++updates_;
  // Resampling every resample_interval-th update.
  if (++resample_count_ % params_.resample_interval == 0) filter_.resample(free_, rng_);
  return true;
}

Pose2 AmclLocalizer::pose(const Pose2& odom_now) const {
  if (!odom_init_) return estimate_.mean;
  return composePose(estimate_.mean, relativePose(filter_odom_, odom_now));
}

}  // namespace formsim
