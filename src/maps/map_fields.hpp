// What is computed once per map and shared read-only by every laser and filter that uses it -
// across the robots of a run and the runs of a sweep: the grid itself (when it is rasterised
// from walls), the ray caster's jump grid and the likelihood fields (exact distance
// transforms), one per distance cap in use. Everything is built on first request, so
// `formsim validate` never pays for a grid no run uses.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "maps/likelihood_field.hpp"
#include "maps/occupancy_map.hpp"
#include "maps/ray_cast.hpp"

namespace formsim {

struct MapFields {
  /// No map: map(), caster() and fields are null (a world without lasers).
  MapFields() = default;
  /// A grid that exists already; the caster and fields are built on first request, one field
  /// per distinct cap, so the world's builder need not know which caps the filters will use.
  explicit MapFields(std::shared_ptr<const OccupancyMap> grid);
  /// A grid made by `make` on the first request of map(), caster() or a field.
  explicit MapFields(std::function<OccupancyMap()> make);
  /// As the first constructor, with the fields for `max_dists` (m) built now.
  static MapFields build(std::shared_ptr<const OccupancyMap> grid,
                         const std::vector<double>& max_dists);

  /// The grid (built on first use); null when there is no map.
  std::shared_ptr<const OccupancyMap> map() const;
  /// The ray caster (built on first use); null when there is no map.
  std::shared_ptr<const GridRayCaster> caster() const;
  /// The field with cap `max_dist` (m), built on first use; null when there is no map. Safe to
  /// call from several threads (as map() and caster() are): a field depends only on the map and
  /// the cap, so which thread builds it cannot change a result.
  std::shared_ptr<const LikelihoodField> field(double max_dist) const;
  /// Caps of the fields built so far, in the order they were built.
  std::vector<double> builtCaps() const;
  /// True once the grid exists (tests: validation must not build it).
  bool gridBuilt() const;

 private:
  // Shared by copies of this object (a ScenarioSpec is copied per sweep point), so each part
  // is built once per map however many copies ask for it.
  struct Cache {
    std::mutex mutex;
    std::function<OccupancyMap()> make;
    std::shared_ptr<const OccupancyMap> map;
    std::shared_ptr<const GridRayCaster> caster;
    std::vector<std::shared_ptr<const LikelihoodField>> fields;
    // With `mutex` held.
    const std::shared_ptr<const OccupancyMap>& gridLocked();
  };
  std::shared_ptr<Cache> cache_;
};

}  // namespace formsim
