// What is computed once per map and shared read-only by every laser and filter that uses it -
// across the robots of a run and the runs of a sweep: the ray caster's jump grid and the
// likelihood fields (exact distance transforms), one per distance cap in use.
#pragma once

#include <memory>
#include <vector>

#include "maps/likelihood_field.hpp"
#include "maps/occupancy_map.hpp"
#include "maps/ray_cast.hpp"

namespace formsim {

struct MapFields {
  std::shared_ptr<const OccupancyMap> map;
  std::shared_ptr<const GridRayCaster> caster;
  std::vector<std::shared_ptr<const LikelihoodField>> fields;

  /// The field with cap `max_dist` (m), or null when none was precomputed.
  std::shared_ptr<const LikelihoodField> field(double max_dist) const {
    for (const auto& f : fields)
      if (f->maxDistance() == max_dist) return f;
    return nullptr;
  }
  /// Builds the caster and a field per distinct cap.
  static MapFields build(std::shared_ptr<const OccupancyMap> map,
                         const std::vector<double>& max_dists) {
    MapFields m;
    m.caster = std::make_shared<const GridRayCaster>(*map);
    for (double d : max_dists)
      if (!m.field(d)) m.fields.push_back(std::make_shared<const LikelihoodField>(*map, d));
    m.map = std::move(map);
    return m;
  }
};

}  // namespace formsim
