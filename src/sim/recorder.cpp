#include "sim/recorder.hpp"

#include <algorithm>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>

#include "localization/amcl.hpp"
#include "metrics/localization_metrics.hpp"

namespace formsim {

namespace {
void push(Series& s, const Pose2& p) { s.data.insert(s.data.end(), {p.x, p.y, p.theta}); }
void push(Series& s, const Twist& t) { s.data.insert(s.data.end(), {t.v, t.omega}); }
}  // namespace

Recorder::Recorder(const std::vector<RobotRecordSetup>& robots, int record_every)
    : record_every_(static_cast<std::uint64_t>(record_every)) {
  for (const RobotRecordSetup& s : robots) {
    Robot& r = robots_.emplace_back();
    r.setup = s;
    for (const char* name : s.readings) {
      r.readings.push_back({name, 1, {}});
      r.readings.push_back({std::string(name) + "_time", 1, {}});
    }
    if (s.particle_every) r.clouds.offset.push_back(0);
  }
}

// Contact begins cannot be bounded before the run: room for this many a robot, after which a
// (rare) crowded run grows the series in the tick loop.
constexpr std::size_t kReservedContacts = 4096;

void Recorder::reserve(std::uint64_t ticks, const std::vector<std::size_t>& values) {
  const std::size_t samples = static_cast<std::size_t>(ticks / record_every_ + 1);
  time_.reserve(samples);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    for (Series* s : {&r.truth, &r.odom, &r.estimate, &r.cmd}) s->data.reserve(samples * s->cols);
    if (r.setup.localized) {
      r.localization_error.data.reserve(samples);
      r.heading_error.data.reserve(samples);
    }
    if (r.setup.particles) r.particles.data.reserve(samples);
    if (r.setup.formation)
      for (Series* s :
           {&r.formation_distance, &r.formation_target, &r.target_distance, &r.distance_error})
        s->data.reserve(samples * s->cols);
    if (r.setup.particle_every) {
      const std::size_t clouds = static_cast<std::size_t>(ticks / r.setup.particle_every + 1);
      r.clouds.time.reserve(clouds);
      r.clouds.offset.reserve(clouds + 1);
      r.clouds.pose.reserve(3 * clouds * r.setup.max_particles);
      r.clouds.weight.reserve(clouds * r.setup.max_particles);
    }
    if (r.setup.events) {
      r.contact_time.reserve(kReservedContacts);
      r.waiting.reserve(samples);
    }
    for (std::size_t k = 0; k < r.setup.readings.size(); ++k) {
      const std::uint64_t every = k < r.setup.reading_every.size()
                                      ? std::max<std::uint64_t>(1, r.setup.reading_every[k])
                                      : 1;
      const std::size_t n = static_cast<std::size_t>(ticks / every + 1);
      const std::size_t width = k < r.setup.reading_values.size() ? r.setup.reading_values[k]
                                : i < values.size()               ? values[i]
                                                                  : 1;
      r.readings[2 * k].data.reserve(n * width);
      r.readings[2 * k + 1].data.reserve(n);
    }
  }
}

void Recorder::add(const TickView& tick, const RunMetrics& metrics,
                   std::span<const ParticleCloud> clouds) {
  const bool sample = (tick.tick + 1) % record_every_ == 0;
  const double time = static_cast<double>(tick.tick + 1) * tick.dt;
  if (sample) time_.push_back(time);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    addRobot(r, tick.robots[i], tick, sample, metrics.formation(i));
    // Clouds at the same instant as the records, on their own (integer-tick) period.
    if (r.setup.particle_every && (tick.tick + 1) % r.setup.particle_every == 0 &&
        i < clouds.size())
      addCloud(r, clouds[i], time);
  }
}

void Recorder::addCloud(Robot& r, const ParticleCloud& cloud, double time) {
  ParticleClouds& c = r.clouds;
  c.time.push_back(time);
  for (const Particle& p : cloud.particles) {
    const Pose2 now = composePose(p.pose, cloud.motion);
    c.pose.insert(c.pose.end(), {static_cast<float>(now.x), static_cast<float>(now.y),
                                 static_cast<float>(now.theta)});
    c.weight.push_back(static_cast<float>(p.weight));
  }
  c.offset.push_back(c.weight.size());
}

void Recorder::addRobot(Robot& r, const RobotTick& t, const TickView& tick, bool sample,
                        const FormationMetrics* formation) {
  if (formation && sample) {
    r.formation_distance.data.push_back(formation->distance());
    r.formation_target.data.insert(r.formation_target.data.end(),
                                   {formation->target().x(), formation->target().y()});
    // The values the formation metrics accumulated this tick, not a second computation.
    r.target_distance.data.push_back(formation->targetDistance());
    r.distance_error.data.push_back(formation->distanceError());
  }
  if (r.setup.particles && sample) r.particles.data.push_back(static_cast<double>(t.particles));
  if (r.setup.events) {
    // A contact begun in this tick's physics step began by its end, the record's instant.
    for (int k = 0; k < t.contacts_begun; ++k) r.contact_time.push_back(tick.time);
    if (sample) r.waiting.push_back(t.waiting ? 1 : 0);
  }
  // Every reading, not every record_every-th: a reading's time is its own series.
  for (const Reading& reading : t.readings)
    for (std::size_t k = 0; k < r.setup.readings.size(); ++k)
      if (std::strcmp(r.setup.readings[k], reading.name) == 0) {
        Series& rows = r.readings[2 * k];
        rows.cols = reading.values.size();
        rows.data.insert(rows.data.end(), reading.values.begin(), reading.values.end());
        r.readings[2 * k + 1].data.push_back(static_cast<double>(tick.tick) * tick.dt);
      }
  if (sample) {
    push(r.truth, t.truth);
    push(r.odom, t.odom);
    push(r.estimate, t.estimate_now);
    push(r.cmd, t.cmd);
  }
  if (r.setup.localized && sample) {
    // Of the rows just pushed: the estimate and the truth at the record's instant.
    r.localization_error.data.push_back(positionError(t.estimate_now, t.truth));
    r.heading_error.data.push_back(headingError(t.estimate_now, t.truth));
  }
}

template <class R>
void Recorder::fill(R&& r, RobotResult& out) {
  // std::forward<R>(r).member is a copy source for a const Robot& and a move source for Robot&&.
  auto&& f = std::forward<R>(r);
  using Source = decltype(f);
  const auto from = [](auto& member) -> decltype(auto) {
    if constexpr (std::is_rvalue_reference_v<Source>)
      return std::move(member);
    else
      return std::as_const(member);
  };
  out.series.push_back(from(f.truth));
  out.series.push_back(from(f.odom));
  out.series.push_back(from(f.estimate));
  out.series.push_back(from(f.cmd));
  if (f.setup.particles) out.series.push_back(from(f.particles));
  for (auto& reading : f.readings) out.series.push_back(from(reading));
  if (f.setup.formation) {
    out.series.push_back(from(f.formation_distance));
    out.series.push_back(from(f.formation_target));
  }
  if (f.setup.localized) {
    out.series.push_back(from(f.localization_error));
    out.series.push_back(from(f.heading_error));
  }
  if (f.setup.formation) {
    out.series.push_back(from(f.target_distance));
    out.series.push_back(from(f.distance_error));
  }
  if (f.setup.events) {
    out.contact_time = from(f.contact_time);
    out.waiting = from(f.waiting);
  }
  if (f.setup.particle_every) out.particle_clouds = from(f.clouds);
}

void Recorder::write(std::size_t robot, RobotResult& out) const { fill(robots_[robot], out); }

void Recorder::take(std::size_t robot, RobotResult& out) { fill(std::move(robots_[robot]), out); }

}  // namespace formsim
