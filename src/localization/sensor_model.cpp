#include "localization/sensor_model.hpp"

#include <algorithm>
#include <cmath>

namespace formsim {

LaserSensorModel::LaserSensorModel(const OccupancyMap& map, const LaserModelParams& params)
    : LaserSensorModel(
          map, params, std::make_shared<const LikelihoodField>(map, params.likelihood_max_dist),
          params.type == LaserModelType::kBeam ? std::make_shared<const GridRayCaster>(map)
                                               : nullptr) {}

LaserSensorModel::LaserSensorModel(const OccupancyMap& map, const LaserModelParams& params,
                                   std::shared_ptr<const LikelihoodField> field,
                                   std::shared_ptr<const GridRayCaster> caster)
    : params_(params),
      field_(std::move(field)),
      caster_(std::move(caster)),
      inv_res_(1.0 / map.resolution),
      map_yaw_(map.origin.theta) {
  if (params_.type == LaserModelType::kBeam && !caster_)
    caster_ = std::make_shared<const GridRayCaster>(map);
  // Gaussian of the distance to the nearest obstacle, tabulated once per map: the per-beam
  // cost is then one lookup instead of an exp.
  const double k = 1.0 / (2.0 * params_.sigma_hit * params_.sigma_hit);
  const std::vector<float>& d = field_->distances();
  hit_table_.resize(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    hit_table_[i] = static_cast<float>(params_.z_hit * std::exp(-double(d[i]) * d[i] * k));
  }
  const double dm = field_->maxDistance();
  hit_outside_ = static_cast<float>(params_.z_hit * std::exp(-dm * dm * k));
}

void LaserSensorModel::setScan(const LaserScan& scan, const Pose2& mount) {
  mount_ = mount;
  // nav2: laser_max_range > 0 caps the scan's range_max; laser_min_range > 0 raises range_min.
  range_max_ = params_.laser_max_range > 0.0 ? std::min(scan.range_max, params_.laser_max_range)
                                             : scan.range_max;
  const double range_min = params_.laser_min_range > 0.0
                               ? std::max(scan.range_min, params_.laser_min_range)
                               : scan.range_min;
  // The product needs log(pz) per cell; it depends on range_max, so rebuild on a change only.
  if (params_.product && params_.type == LaserModelType::kLikelihoodField &&
      range_max_ != log_table_range_max_) {
    const double zr = params_.z_rand / range_max_;
    log_table_.resize(hit_table_.size());
    for (std::size_t i = 0; i < hit_table_.size(); ++i) {
      log_table_[i] = static_cast<float>(std::log(hit_table_[i] + zr));
    }
    log_outside_ = static_cast<float>(std::log(hit_outside_ + zr));
    log_table_range_max_ = range_max_;
  }
  beams_.clear();
  const std::size_t n = scan.ranges.size();
  if (n == 0) return;
  const std::size_t m = std::min<std::size_t>(n, static_cast<std::size_t>(params_.max_beams));
  beams_.reserve(m);
  for (std::size_t j = 0; j < m; ++j) {
    // Evenly spread indices, first and last beam included.
    const std::size_t i = m == 1 ? 0 : (j * (n - 1) + (m - 1) / 2) / (m - 1);
    double r = scan.ranges[i];
    if (!std::isfinite(r) || r <= range_min || r >= range_max_) r = range_max_;
    const double a = scan.angle(i);
    Beam b;
    b.range = r;
    b.ca = std::cos(a);
    b.sa = std::sin(a);
    b.max = r >= range_max_;
    // End point: mount pose composed with (r cos a, r sin a).
    const Vec2 e = mount.position() + rotate(Vec2{r * b.ca, r * b.sa}, mount.theta);
    b.ex = e.x();
    b.ey = e.y();
    beams_.push_back(b);
  }
}

double LaserSensorModel::likelihoodField(const Pose2& mp) const {
  // mp is the robot pose in the map frame (m); cells are floor(point / resolution).
  const double c = std::cos(mp.theta), s = std::sin(mp.theta);
  const double z_rand_term = params_.z_rand / range_max_;
  const int w = field_->width(), h = field_->height();
  if (params_.product) {
    // Sum of tabulated log pz: one lookup per beam.
    double l = 0.0;
    for (const Beam& b : beams_) {
      if (b.max) continue;  // nav2: a beam without return says nothing in this model
      const double x = (mp.x + c * b.ex - s * b.ey) * inv_res_;
      const double y = (mp.y + s * b.ex + c * b.ey) * inv_res_;
      l += (x >= 0.0 && y >= 0.0 && x < w && y < h)
               ? log_table_[static_cast<std::size_t>(static_cast<int>(y)) * w + static_cast<int>(x)]
               : log_outside_;
    }
    return l;
  }
  double p = 1.0;
  for (const Beam& b : beams_) {
    if (b.max) continue;
    const double x = (mp.x + c * b.ex - s * b.ey) * inv_res_;
    const double y = (mp.y + s * b.ex + c * b.ey) * inv_res_;
    double pz = hit_outside_;
    if (x >= 0.0 && y >= 0.0 && x < w && y < h) {
      pz = hit_table_[static_cast<std::size_t>(static_cast<int>(y)) * w + static_cast<int>(x)];
    }
    pz += z_rand_term;
    p += pz * pz * pz;
  }
  return std::log(p);
}

double LaserSensorModel::beamModel(const Pose2& mp) const {
  const Vec2 lp = mp.position() + rotate(mount_.position(), mp.theta);
  const double lt = mp.theta + mount_.theta;
  const double c = std::cos(lt), s = std::sin(lt);
  const double k = 1.0 / (2.0 * params_.sigma_hit * params_.sigma_hit);
  double p = params_.product ? 0.0 : 1.0;
  for (const Beam& b : beams_) {
    const double dx = c * b.ca - s * b.sa, dy = s * b.ca + c * b.sa;
    const double expected = caster_->castMap(lp.x(), lp.y(), dx, dy, range_max_);
    const double z = b.range - expected;
    // Probabilistic Robotics (6.12): hit, short, max and random parts, weighted.
    double pz = params_.z_hit * std::exp(-z * z * k);
    if (z < 0.0) {
      pz += params_.z_short * params_.lambda_short * std::exp(-params_.lambda_short * b.range);
    }
    if (b.max) {
      pz += params_.z_max;
    } else {
      pz += params_.z_rand / range_max_;
    }
    p += params_.product ? std::log(std::max(pz, 1e-300)) : pz * pz * pz;
  }
  return params_.product ? p : std::log(p);
}

double LaserSensorModel::logLikelihood(const Pose2& pose) const {
  // World pose -> map frame pose.
  const Vec2 m = field_->toMap(pose.position());
  const Pose2 mp{m.x(), m.y(), pose.theta - map_yaw_};
  return params_.type == LaserModelType::kBeam ? beamModel(mp) : likelihoodField(mp);
}

void LaserSensorModel::logLikelihoods(std::span<const Particle> particles,
                                      std::span<double> out) const {
  for (std::size_t i = 0; i < particles.size(); ++i) out[i] = logLikelihood(particles[i].pose);
}

double LaserSensorModel::averageExponent() const {
  if (!params_.product) return 1.0;
  std::size_t n = 0;
  for (const Beam& b : beams_) n += (params_.type == LaserModelType::kBeam || !b.max) ? 1 : 0;
  return n > 0 ? 1.0 / static_cast<double>(n) : 1.0;
}

}  // namespace formsim
