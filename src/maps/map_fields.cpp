#include "maps/map_fields.hpp"

namespace formsim {

MapFields::MapFields(std::shared_ptr<const OccupancyMap> grid) : cache_(std::make_shared<Cache>()) {
  cache_->map = std::move(grid);
}

MapFields::MapFields(std::function<OccupancyMap()> make) : cache_(std::make_shared<Cache>()) {
  cache_->make = std::move(make);
}

MapFields MapFields::build(std::shared_ptr<const OccupancyMap> grid,
                           const std::vector<double>& max_dists) {
  MapFields m(std::move(grid));
  for (double d : max_dists) m.field(d);
  return m;
}

const std::shared_ptr<const OccupancyMap>& MapFields::Cache::gridLocked() {
  if (!map && make) {
    map = std::make_shared<const OccupancyMap>(make());
    make = nullptr;  // whatever it captured is no longer needed
  }
  return map;
}

std::shared_ptr<const OccupancyMap> MapFields::map() const {
  if (!cache_) return nullptr;
  const std::lock_guard<std::mutex> lock(cache_->mutex);
  return cache_->gridLocked();
}

std::shared_ptr<const GridRayCaster> MapFields::caster() const {
  if (!cache_) return nullptr;
  const std::lock_guard<std::mutex> lock(cache_->mutex);
  if (!cache_->caster && cache_->gridLocked())
    cache_->caster = std::make_shared<const GridRayCaster>(*cache_->map);
  return cache_->caster;
}

std::shared_ptr<const LikelihoodField> MapFields::field(double max_dist) const {
  if (!cache_) return nullptr;
  // Held while building: a second thread wanting the same cap waits instead of building it
  // twice.
  const std::lock_guard<std::mutex> lock(cache_->mutex);
  for (const auto& f : cache_->fields)
    if (f->maxDistance() == max_dist) return f;
  if (!cache_->gridLocked()) return nullptr;
  cache_->fields.push_back(std::make_shared<const LikelihoodField>(*cache_->map, max_dist));
  return cache_->fields.back();
}

std::vector<double> MapFields::builtCaps() const {
  std::vector<double> caps;
  if (!cache_) return caps;
  const std::lock_guard<std::mutex> lock(cache_->mutex);
  for (const auto& f : cache_->fields) caps.push_back(f->maxDistance());
  return caps;
}

bool MapFields::gridBuilt() const {
  if (!cache_) return false;
  const std::lock_guard<std::mutex> lock(cache_->mutex);
  return cache_->map != nullptr;
}

}  // namespace formsim
