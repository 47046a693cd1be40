// buildWorld: the static geometry in creation order and the sensing grid; lazily built
// likelihood fields equal eagerly built ones.
#include "maps/world.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <thread>
#include <vector>

#include "maps/likelihood_field.hpp"

namespace formsim {
namespace {

// A 2 m x 1 m grid at 10 cm with two separate occupied blocks.
std::shared_ptr<const OccupancyMap> twoBlocks() {
  auto m = std::make_shared<OccupancyMap>();
  m->resolution = 0.1;
  m->origin = {-1.0, 0.5, 0.0};
  m->width = 20;
  m->height = 10;
  m->cells.assign(200, OccupancyMap::kFree);
  for (int y = 1; y < 3; ++y)
    for (int x = 2; x < 5; ++x) m->cells[m->index(x, y)] = OccupancyMap::kOccupied;
  for (int y = 6; y < 9; ++y) m->cells[m->index(15, y)] = OccupancyMap::kOccupied;
  return m;
}

WorldSpec boxAndWall() {
  WorldSpec w;
  w.boxes.push_back({Vec2(3.0, 0.0), Vec2(0.4, 0.2), 0.5});
  w.walls.push_back({{Vec2(-2.0, -2.0), Vec2(2.0, -2.0), Vec2(2.0, 2.0)}, true});
  return w;
}

TEST(BuildWorld, GeometryIsBoxesWallsThenMergedMapCells) {
  WorldSpec w = boxAndWall();
  w.map = twoBlocks();
  const World world = buildWorld(w, false);
  const StaticGeometry& g = world.geometry;
  ASSERT_EQ(g.boxes.size(), 1u);
  EXPECT_EQ(g.boxes[0].center, Vec2(3.0, 0.0));
  EXPECT_EQ(g.boxes[0].size, Vec2(0.4, 0.2));
  EXPECT_EQ(g.boxes[0].angle, 0.5);
  ASSERT_EQ(g.walls.size(), 1u);
  EXPECT_EQ(g.walls[0].points.size(), 3u);
  EXPECT_TRUE(g.walls[0].closed);
  // Two blocks, two rectangles: 3 x 2 cells at cells (2..4, 1..2), 1 x 3 cells at (15, 6..8).
  ASSERT_EQ(g.map_rectangles.size(), 2u);
  EXPECT_NEAR(g.map_rectangles[0].center.x(), -1.0 + 0.35, 1e-12);
  EXPECT_NEAR(g.map_rectangles[0].center.y(), 0.5 + 0.2, 1e-12);
  EXPECT_NEAR(g.map_rectangles[0].size.x(), 0.3, 1e-12);
  EXPECT_NEAR(g.map_rectangles[0].size.y(), 0.2, 1e-12);
  EXPECT_NEAR(g.map_rectangles[1].center.x(), -1.0 + 1.55, 1e-12);
  EXPECT_NEAR(g.map_rectangles[1].center.y(), 0.5 + 0.75, 1e-12);
  EXPECT_NEAR(g.map_rectangles[1].size.x(), 0.1, 1e-12);
  EXPECT_NEAR(g.map_rectangles[1].size.y(), 0.3, 1e-12);
  // Without sensing nothing else is built.
  EXPECT_EQ(world.sensing.map(), nullptr);
  EXPECT_EQ(world.sensing.caster(), nullptr);
  EXPECT_EQ(world.sensing.field(2.0), nullptr);
}

TEST(BuildWorld, WithoutAMapThereAreNoMapRectangles) {
  const World world = buildWorld(boxAndWall(), false);
  EXPECT_TRUE(world.geometry.map_rectangles.empty());
  EXPECT_EQ(world.geometry.boxes.size(), 1u);
}

TEST(BuildWorld, SensesTheRosMapItself) {
  WorldSpec w = boxAndWall();
  w.map = twoBlocks();
  const World world = buildWorld(w, true);
  EXPECT_EQ(world.sensing.map(), w.map);  // the same grid, not a copy or a raster of the boxes
  ASSERT_NE(world.sensing.caster(), nullptr);
  // A ray from the map's free corner along +x hits the first block's left face at x = -0.8.
  EXPECT_NEAR(world.sensing.caster()->cast({-0.95, 0.65}, 0.0, 5.0), 0.15, 1e-9);
}

TEST(BuildWorld, RasterisesWallsAndBoxOutlinesAtFiveCentimetres) {
  const World world = buildWorld(boxAndWall(), true);
  const OccupancyMap& m = *world.sensing.map();
  EXPECT_EQ(m.resolution, 0.05);
  auto at = [&](const Vec2& p) {
    const auto [cx, cy] = m.worldToCell(p);
    return m.at(cx, cy);
  };
  EXPECT_EQ(at({0.0, -2.0}), OccupancyMap::kOccupied);  // on the wall
  EXPECT_EQ(at({1.0, -0.5}), OccupancyMap::kFree);      // inside the triangle
  EXPECT_EQ(at({3.0, 0.0}), OccupancyMap::kFree);       // a box's inside: only its outline is drawn
  const Vec2 corner = Vec2(3.0, 0.0) + rotate(Vec2(0.2, 0.1), 0.5);
  EXPECT_EQ(at(corner), OccupancyMap::kOccupied);
  // The 1 m margin: the grid reaches beyond the box's far corner.
  const Vec2 far = m.mapToWorld(Vec2(m.width * m.resolution, m.height * m.resolution));
  EXPECT_GT(far.x(), 3.0 + 0.2 + 0.9);
}

TEST(BuildWorld, TheRasterIsMadeOnFirstRequest) {
  WorldSpec w;
  w.walls.push_back({{Vec2(-2.0, -1.0), Vec2(2.0, -1.0), Vec2(2.0, 1.0)}, true});
  const World world = buildWorld(w, true);
  const MapFields copy = world.sensing;  // copies share what is built
  EXPECT_FALSE(world.sensing.gridBuilt());
  ASSERT_NE(copy.caster(), nullptr);
  EXPECT_TRUE(world.sensing.gridBuilt());
  EXPECT_EQ(world.sensing.map(), copy.map());
  EXPECT_DOUBLE_EQ(rasterCells(w), static_cast<double>(world.sensing.map()->cells.size()));
}

TEST(BuildWorld, AnEmptyWorldStillGetsASensingGrid) {
  const World world = buildWorld(WorldSpec{}, true);
  ASSERT_NE(world.sensing.map(), nullptr);
  EXPECT_GT(world.sensing.map()->width, 0);
}

TEST(MapFields, LazyFieldsEqualEagerOnes) {
  const auto map = twoBlocks();
  const MapFields lazy(map);
  EXPECT_TRUE(lazy.builtCaps().empty());  // nothing built until asked
  const MapFields eager = MapFields::build(map, {2.0, 0.5, 2.0});
  EXPECT_EQ(eager.builtCaps(), (std::vector<double>{2.0, 0.5}));  // one per distinct cap
  for (double cap : {0.5, 2.0}) {
    const auto f = lazy.field(cap);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->maxDistance(), cap);
    EXPECT_EQ(f->distances(), eager.field(cap)->distances());
    EXPECT_EQ(f->distances(), LikelihoodField(*map, cap).distances());
    EXPECT_EQ(lazy.field(cap), f);  // built once
  }
  EXPECT_EQ(lazy.builtCaps(), (std::vector<double>{0.5, 2.0}));
}

TEST(MapFields, CopiesShareTheirFields) {
  const MapFields a(twoBlocks());
  const MapFields b = a;  // a spec copied per sweep point
  EXPECT_EQ(a.field(1.0), b.field(1.0));
  EXPECT_EQ(b.builtCaps().size(), 1u);
}

TEST(MapFields, ConcurrentFirstRequestsBuildOneField) {
  const MapFields fields(twoBlocks());
  std::vector<std::shared_ptr<const LikelihoodField>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&, t] { got[t] = fields.field(1.5); });
  for (std::thread& t : threads) t.join();
  for (const auto& f : got) EXPECT_EQ(f, got[0]);
  EXPECT_EQ(fields.builtCaps().size(), 1u);
}

}  // namespace
}  // namespace formsim
