#include "maps/map_fields.hpp"

namespace formsim {

MapFields::MapFields(std::shared_ptr<const OccupancyMap> grid)
    : map(std::move(grid)),
      caster(std::make_shared<const GridRayCaster>(*map)),
      cache_(std::make_shared<Cache>()) {}

MapFields MapFields::build(std::shared_ptr<const OccupancyMap> grid,
                           const std::vector<double>& max_dists) {
  MapFields m(std::move(grid));
  for (double d : max_dists) m.field(d);
  return m;
}

std::shared_ptr<const LikelihoodField> MapFields::field(double max_dist) const {
  if (!cache_) return nullptr;
  // Held while building: a second thread wanting the same cap waits instead of building it
  // twice.
  const std::lock_guard<std::mutex> lock(cache_->mutex);
  for (const auto& f : cache_->fields)
    if (f->maxDistance() == max_dist) return f;
  cache_->fields.push_back(std::make_shared<const LikelihoodField>(*map, max_dist));
  return cache_->fields.back();
}

std::vector<double> MapFields::builtCaps() const {
  std::vector<double> caps;
  if (!cache_) return caps;
  const std::lock_guard<std::mutex> lock(cache_->mutex);
  for (const auto& f : cache_->fields) caps.push_back(f->maxDistance());
  return caps;
}

}  // namespace formsim
