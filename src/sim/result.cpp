#include "sim/result.hpp"

#include "core/hash.hpp"

namespace formsim {

namespace {
void hashBytes(std::uint64_t& h, const void* data, std::size_t n) { h = fnv1a(data, n, h); }
void hashDoubles(std::uint64_t& h, const std::vector<double>& v) {
  hashBytes(h, v.data(), v.size() * sizeof(double));
}
template <class T>
void hashNamed(std::uint64_t& h, std::string_view name, const std::vector<T>& v) {
  hashBytes(h, name.data(), name.size());
  hashBytes(h, v.data(), v.size() * sizeof(T));
}
}  // namespace

std::uint64_t RunResult::hash() const {
  std::uint64_t h = kFnv1aOffset;
  hashDoubles(h, time);
  for (const RobotResult& r : robots) {
    hashBytes(h, r.name.data(), r.name.size());
    for (const Series& s : r.series) {
      if (s.derived) continue;  // a function of the series hashed here
      hashBytes(h, s.name.data(), s.name.size());
      hashDoubles(h, s.data);
    }
    for (const auto& [k, v] : r.metrics) {
      hashBytes(h, k.data(), k.size());
      hashBytes(h, &v, sizeof v);
    }
    // The opt-in series after everything else, and only when present.
    if (r.contact_time) hashNamed(h, "contact_time", *r.contact_time);
    if (r.waiting) hashNamed(h, "waiting", *r.waiting);
    if (const ParticleClouds* c = r.particle_clouds ? &*r.particle_clouds : nullptr) {
      hashNamed(h, "particle_time", c->time);
      hashNamed(h, "particle_offset", c->offset);
      hashNamed(h, "particle_pose", c->pose);
      hashNamed(h, "particle_weight", c->weight);
    }
  }
  return h;
}

}  // namespace formsim
