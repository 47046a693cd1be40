#include "localization/amcl.hpp"

#include <cmath>
#include <utility>

namespace formsim {

// Defaults: nav2's documented defaults (docs.nav2.org/configuration/packages/configuring-amcl)
// which match the declare_parameter defaults in nav2_amcl/src/amcl_node.cpp; they are the
// field initialisers of AmclParams.
const Schema<AmclParams>& AmclParams::schema() {
  using A = AmclParams;
  const Range weight = Range::closed(0.0, 1.0), noise = Range::closed(0.0, 100.0);
  const Range count = Range::closed(1, 10000000), range = Range::closed(-1e4, 1e4);
  static const Schema<A> s =
      Schema<A>()
          .number("alpha1", &A::alpha1, "", noise,
                  "rotation noise from rotation (variance coefficient)")
          .number("alpha2", &A::alpha2, "rad^2/m^2", noise, "rotation noise from translation")
          .number("alpha3", &A::alpha3, "", noise, "translation noise from translation")
          .number("alpha4", &A::alpha4, "m^2/rad^2", noise, "translation noise from rotation")
          .number("alpha5", &A::alpha5, "", noise, "omni models only: strafe noise (unused)")
          .number("beam_skip_distance", &A::beam_skip_distance, "m", Range::closed(0.0, 1e4),
                  "beam skipping distance (unsupported)")
          .number("beam_skip_error_threshold", &A::beam_skip_error_threshold, "", weight,
                  "beam skipping (unsupported)")
          .number("beam_skip_threshold", &A::beam_skip_threshold, "", weight,
                  "beam skipping (unsupported)")
          .boolean("do_beamskip", &A::do_beamskip,
                   "beam skipping in the likelihood field (must be false)")
          .number("lambda_short", &A::lambda_short, "1/m", Range::closed(0.0, 1e4),
                  "exponential rate of the z_short part")
          .number("laser_likelihood_max_dist", &A::laser_likelihood_max_dist, "m",
                  Range::closed(1e-6, 1e3), "likelihood field distance cap")
          .number("laser_max_range", &A::laser_max_range, "m", range,
                  "max range used; <= 0: the scan's range_max")
          .number("laser_min_range", &A::laser_min_range, "m", range,
                  "min range used; <= 0: the scan's range_min")
          .choice("laser_model_type", &A::laser_model_type, {"likelihood_field", "beam"},
                  "laser measurement model")
          .choice("laser_beam_combination", &A::laser_beam_combination,
                  {"product", "nav2_cube_sum"},
                  "formsim extension: product of beam likelihoods, or nav2's 1 + sum pz^3")
          .integer("max_beams", &A::max_beams, Range::closed(1, 100000), "beams used per scan")
          .integer("max_particles", &A::max_particles, count, "maximum particle count")
          .integer("min_particles", &A::min_particles, count, "minimum particle count")
          .number("pf_err", &A::pf_err, "", Range::closed(1e-9, 1.0), "KLD error bound")
          .number("pf_z", &A::pf_z, "", Range::closed(0.5, 1.0),
                  "KLD confidence (upper normal quantile of it)")
          .number("recovery_alpha_fast", &A::recovery_alpha_fast, "", weight,
                  "fast weight average rate; 0 = off")
          .number("recovery_alpha_slow", &A::recovery_alpha_slow, "", weight,
                  "slow weight average rate; 0 = off")
          .integer("resample_interval", &A::resample_interval, Range::closed(1, 1000000),
                   "filter updates per resampling")
          .choice("robot_model_type", &A::robot_model_type, {"nav2_amcl::DifferentialMotionModel"},
                  "odometry motion model")
          .number("sigma_hit", &A::sigma_hit, "m", Range::closed(1e-9, 100.0),
                  "std of the hit part")
          .number("update_min_a", &A::update_min_a, "rad", Range::closed(0.0, 1e3),
                  "rotation before a filter update")
          .number("update_min_d", &A::update_min_d, "m", Range::closed(0.0, 1e6),
                  "translation before a filter update")
          .number("z_hit", &A::z_hit, "", weight, "weight of the hit part")
          .number("z_max", &A::z_max, "", weight, "weight of the max-range part (beam model)")
          .number("z_rand", &A::z_rand, "", weight, "weight of the random part")
          .number("z_short", &A::z_short, "", weight, "weight of the short part (beam model)")
          .number("localized_min_weight", &A::localized_min_weight, "", Range::above(0.0, 1.0),
                  "formsim extension: localized needs the best cluster's weight >= this")
          .number("localized_max_position_std", &A::localized_max_position_std, "m",
                  Range::above(0.0, 1e4),
                  "formsim extension: localized needs the position std <= this (>= map cell)")
          .number("localized_max_heading_std", &A::localized_max_heading_std, "rad",
                  Range::above(0.0, 10.0),
                  "formsim extension: localized needs the heading std <= this")
          .number("localized_min_fit", &A::localized_min_fit, "", Range::closed(0.0, 1.0),
                  "formsim extension: localized needs the scan's per-beam likelihood at the "
                  "estimate >= this")
          .integer("localized_updates", &A::localized_updates, Range::closed(1, 1000000),
                   "formsim extension: localized after this many passing updates in a row");
  return s;
}

std::vector<ParamSpec> amclParamSpecs() { return AmclParams::schema().specs(); }

AmclParams readAmclParams(const ParamSet& p) { return AmclParams::schema().from(p); }

void AmclParams::validate(const ParamSet& p) const {
  if (do_beamskip) throw p.error("do_beamskip", "beam skipping is not supported; use false");
  if (min_particles > max_particles) {
    throw p.error("min_particles", "must not exceed max_particles");
  }
  if (!(pf_z > 0.5 && pf_z < 1.0)) throw p.error("pf_z", "must be in (0.5, 1)");
  if (!(pf_err > 0.0 && pf_err < 1.0)) throw p.error("pf_err", "must be in (0, 1)");
  if (!(sigma_hit > 0.0)) throw p.error("sigma_hit", "must be > 0 m");
  if (laser_model_type == "likelihood_field" && !(z_hit + z_rand > 0.0)) {
    throw p.error("z_hit", "z_hit + z_rand must be > 0");
  }
  if (laser_model_type == "beam" && !(z_hit + z_short + z_max + z_rand > 0.0)) {
    throw p.error("z_hit", "z_hit + z_short + z_max + z_rand must be > 0");
  }
  if ((recovery_alpha_slow > 0.0) != (recovery_alpha_fast > 0.0)) {
    throw p.error("recovery_alpha_slow",
                  "recovery needs both recovery_alpha_slow and recovery_alpha_fast > 0");
  }
  if (recovery_alpha_slow > 0.0 && recovery_alpha_slow >= recovery_alpha_fast) {
    throw p.error("recovery_alpha_slow", "must be smaller than recovery_alpha_fast");
  }
  if (laser_min_range > 0.0 && laser_max_range > 0.0 && laser_min_range >= laser_max_range) {
    throw p.error("laser_min_range", "must be below laser_max_range");
  }
}

bool meetsLocalizedBounds(const AmclParams& p, const PoseConfidence& c) {
  return c.best_weight >= p.localized_min_weight &&
         c.positionStd() <= p.localized_max_position_std &&
         c.headingStd() <= p.localized_max_heading_std && c.fit >= p.localized_min_fit;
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
      sensor_(*fields.map(), laserModelParams(params),
              fields.field(params.laser_likelihood_max_dist)
                  ? fields.field(params.laser_likelihood_max_dist)
                  : std::make_shared<const LikelihoodField>(*fields.map(),
                                                            params.laser_likelihood_max_dist),
              fields.caster()),
      free_(*fields.map()),
      filter_(filterParams(params)) {}

void AmclLocalizer::initialize(const Pose2& mean, const Eigen::Matrix3d& cov) {
  filter_.initGaussian(mean, cov, rng_);
  estimate_ = PoseHypothesis{1.0, mean, cov};
  odom_init_ = false;  // the next update() takes its odometry as the reference
  resample_count_ = 0;
  resetConfidence();
}

void AmclLocalizer::initializeGlobal() {
  filter_.initUniform(free_, rng_);
  estimate_ = filter_.computeEstimate();
  odom_init_ = false;
  resample_count_ = 0;
  resetConfidence();
}

// An initial belief is a guess, however narrow: localized needs filter updates that agree.
void AmclLocalizer::resetConfidence() {
  passing_ = 0;
  confidence_.covariance = estimate_.covariance;
  confidence_.best_weight = estimate_.weight;
  confidence_.clusters = static_cast<std::uint32_t>(filter_.hypotheses().size());
  confidence_.recovery = 0.0;
  confidence_.fit = 0.0;
  confidence_.localized = false;
  confidence_.updates = updates_;
}

// The weights of this update's correction, before resampling evens them: the clusters' weights
// are the posterior's, and the recovery signal is the one this update's resampling uses.
void AmclLocalizer::judgeUpdate() {
  confidence_.covariance = estimate_.covariance;
  confidence_.best_weight = estimate_.weight;
  confidence_.clusters = static_cast<std::uint32_t>(filter_.hypotheses().size());
  confidence_.recovery = filter_.recoveryProbability();
  // The scan just set, at the pose the filter now reports: no draw, nothing the filter keeps.
  confidence_.fit = std::exp(sensor_.averageExponent() * sensor_.logLikelihood(estimate_.mean));
  confidence_.updates = updates_;
  passing_ = meetsLocalizedBounds(params_, confidence_) ? passing_ + 1 : 0;
  confidence_.localized = passing_ >= params_.localized_updates;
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
  const std::span<const double> cos_theta = filter_.headingCos(), sin_theta = filter_.headingSin();
  sensor_.logLikelihoods(std::as_const(filter_).particles(), cos_theta, sin_theta,
                         filter_.likelihoodBuffer());
  filter_.applyLogLikelihoods(sensor_.averageExponent());
  estimate_ = filter_.computeEstimate();
  filter_odom_ = odom;
  ++updates_;
  judgeUpdate();
  // Resampling every resample_interval-th update.
  if (++resample_count_ % params_.resample_interval == 0) filter_.resample(free_, rng_);
  return true;
}

Pose2 AmclLocalizer::pose(const Pose2& odom_now) const {
  if (!odom_init_) return estimate_.mean;
  return composePose(estimate_.mean, relativePose(filter_odom_, odom_now));
}

}  // namespace formsim
