#include "sim/result.hpp"

#include "core/hash.hpp"

namespace formsim {

namespace {
void hashBytes(std::uint64_t& h, const void* data, std::size_t n) { h = fnv1a(data, n, h); }
void hashDoubles(std::uint64_t& h, const std::vector<double>& v) {
  hashBytes(h, v.data(), v.size() * sizeof(double));
}
}  // namespace

std::uint64_t RunResult::hash() const {
  std::uint64_t h = kFnv1aOffset;
  hashDoubles(h, time);
  for (const RobotResult& r : robots) {
    hashBytes(h, r.name.data(), r.name.size());
    for (const Series& s : r.series) {
      hashBytes(h, s.name.data(), s.name.size());
      hashDoubles(h, s.data);
    }
    for (const auto& [k, v] : r.metrics) {
      hashBytes(h, k.data(), k.size());
      hashBytes(h, &v, sizeof v);
    }
  }
  return h;
}

}  // namespace formsim
