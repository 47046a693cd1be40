#include "localization/motion_model.hpp"

#include <algorithm>
#include <cmath>

namespace formsim {

OdometryStep OdometryStep::between(const Pose2& a, const Pose2& b) {
  OdometryStep s;
  const double dx = b.x - a.x, dy = b.y - a.y;
  s.trans = std::sqrt(dx * dx + dy * dy);
  s.rot1 = s.trans < 0.01 ? 0.0 : wrapAngle(std::atan2(dy, dx) - a.theta);
  s.rot2 = wrapAngle(wrapAngle(b.theta - a.theta) - s.rot1);
  const auto fold = [](double r) {
    return std::min(std::abs(wrapAngle(r)), std::abs(wrapAngle(r - std::numbers::pi)));
  };
  s.rot1_noise = fold(s.rot1);
  s.rot2_noise = fold(s.rot2);
  return s;
}

namespace {
struct Sigmas {
  double rot1, trans, rot2;
};
Sigmas sigmas(const DifferentialMotionModel& m, const OdometryStep& s) {
  const double t2 = s.trans * s.trans, r1 = s.rot1_noise * s.rot1_noise,
               r2 = s.rot2_noise * s.rot2_noise;
  return {std::sqrt(m.alpha1 * r1 + m.alpha2 * t2),
          std::sqrt(m.alpha3 * t2 + m.alpha4 * r1 + m.alpha4 * r2),
          std::sqrt(m.alpha1 * r2 + m.alpha2 * t2)};
}
Pose2 move(const Pose2& p, const OdometryStep& s, const Sigmas& sg, RandomStream& rng) {
  const double rot1 = s.rot1 - sg.rot1 * rng.normal();
  const double trans = s.trans - sg.trans * rng.normal();
  const double rot2 = s.rot2 - sg.rot2 * rng.normal();
  const double h = p.theta + rot1;
  return {p.x + trans * std::cos(h), p.y + trans * std::sin(h), wrapAngle(h + rot2)};
}
}  // namespace

void DifferentialMotionModel::apply(std::span<Particle> particles, const OdometryStep& step,
                                    RandomStream& rng) const {
  const Sigmas sg = sigmas(*this, step);
  for (Particle& p : particles) p.pose = move(p.pose, step, sg, rng);
}

Pose2 DifferentialMotionModel::sample(const Pose2& pose, const OdometryStep& step,
                                      RandomStream& rng) const {
  return move(pose, step, sigmas(*this, step), rng);
}

}  // namespace formsim
