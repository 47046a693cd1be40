#include "metrics/run_metrics.hpp"

namespace formsim {

RunMetrics::RunMetrics(const std::vector<RobotMetricsSetup>& robots, double steady_after) {
  robots_.reserve(robots.size());
  for (const RobotMetricsSetup& s : robots) {
    Robot r{s.leader,     TrackingMetrics(s.path),         std::nullopt, std::nullopt, std::nullopt,
            std::nullopt, SeparationMetrics(robots.size())};
    if (s.formation) r.formation.emplace(*s.formation, s.formation_reference, steady_after);
    if (s.localized) r.localization.emplace();
    if (s.confidence) r.localized.emplace();
    if (s.gated) r.gate.emplace();
    robots_.push_back(std::move(r));
  }
  positions_.resize(robots.size());
  grid_.reserve(robots.size());
}

void RunMetrics::reserve(std::size_t ticks) {
  for (Robot& r : robots_) {
    r.tracking.reserve(ticks);
    if (r.localization) r.localization->reserve(ticks);
  }
}

void RunMetrics::add(const TickView& tick) {
  for (std::size_t i = 0; i < robots_.size(); ++i) positions_[i] = tick.robots[i].truth.position();
  grid_.build(positions_);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    const RobotTick& t = tick.robots[i];
    r.separation.add(i, grid_);
    if (r.formation) {
      const RobotTick& leader = tick.robots[static_cast<std::size_t>(r.leader)];
      r.formation->add(tick.time, t.truth, leader.truth, t.waiting, tick.dt, leader.finished);
    }
    r.distance_travelled += (t.truth.position() - t.truth_before.position()).norm();
    r.tracking.add(t.estimate, t.truth, t.odom);
    // Against the truth the estimate was formed from, not the truth after the step.
    const bool localized = t.confidence != nullptr && t.confidence->localized;
    const double tick_start = static_cast<double>(tick.tick) * tick.dt;
    if (r.localization)
      r.localization->add(t.estimate, t.truth_before, t.estimate_now, t.truth, localized);
    if (r.localized) r.localized->add(localized, tick_start);
    if (r.gate) r.gate->add(t.gate, tick_start, t.contacts_begun);
    r.tracking.addContacts(t.contacts_begun, t.robot_contacts_begun, t.touching, tick.dt);
    r.tracking.addCommand(t.cmd);
  }
}

const FormationMetrics* RunMetrics::formation(std::size_t robot) const {
  const Robot& r = robots_[robot];
  return r.formation ? &*r.formation : nullptr;
}

void RunMetrics::write(std::size_t robot, MetricMap& out) const {
  const Robot& r = robots_[robot];
  r.separation.write(out);
  if (r.localization) r.localization->write(out, r.localized.has_value());
  if (r.localized) r.localized->write(out);
  if (r.gate) r.gate->write(out);
  if (r.formation) {
    r.formation->write(out);
    const Robot& l = robots_[static_cast<std::size_t>(r.leader)];
    if (l.formation) out["error_amplification"] = errorAmplification(*r.formation, *l.formation);
    if (l.formation)
      out["error_peak_amplification"] = errorPeakAmplification(*r.formation, *l.formation);
  }
  r.tracking.write(out, r.distance_travelled);
}

}  // namespace formsim
