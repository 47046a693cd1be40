// ROS map loading (real nav2 maps and synthetic fixtures), bad input, rectangle merging.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "core/config_error.hpp"
#include "maps/occupancy_map.hpp"
#include "maps/ros_map.hpp"

namespace formsim {
namespace {

const std::string kMaps = std::string(FORMSIM_SOURCE_DIR) + "/tests/data/maps/";

// Raw pixels of a P5 file with an 8-bit raster, read here independently of readPgm: the raster
// is the last width*height bytes of the file.
std::vector<unsigned char> rawTail(const std::string& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> all{std::istreambuf_iterator<char>(in), {}};
  return {all.end() - static_cast<long>(n), all.end()};
}

std::int8_t trinary(unsigned char v, double occ_th, double free_th) {
  const double occ = 1.0 - v / 255.0;
  return occ > occ_th ? 100 : occ < free_th ? 0 : -1;
}

void checkAgainstRaw(const OccupancyMap& m, const std::string& pgm, double occ_th, double free_th,
                     bool has_unknown) {
  const auto raw = rawTail(pgm, static_cast<std::size_t>(m.width) * m.height);
  std::size_t counts[3] = {0, 0, 0};
  for (int row = 0; row < m.height; ++row) {
    for (int x = 0; x < m.width; ++x) {
      const unsigned char v = raw[static_cast<std::size_t>(row) * m.width + x];
      const int y = m.height - 1 - row;  // ROS flips: the file's top row is the grid's top
      ASSERT_EQ(m.at(x, y), trinary(v, occ_th, free_th)) << x << "," << y;
      counts[m.at(x, y) == 100 ? 0 : m.at(x, y) == 0 ? 1 : 2]++;
    }
  }
  // A real map has occupied and free cells in quantity; unknown ones depend on free_thresh.
  EXPECT_GT(counts[0], 1000u);
  EXPECT_GT(counts[1], 10000u);
  if (has_unknown) {
    EXPECT_GT(counts[2], 1000u);
  } else {
    EXPECT_EQ(counts[2], 0u);
  }
}

TEST(RosMap, LoadsDepot) {
  const OccupancyMap m = loadRosMap(kMaps + "depot.yaml");
  EXPECT_EQ(m.width, 604);
  EXPECT_EQ(m.height, 307);
  EXPECT_DOUBLE_EQ(m.resolution, 0.05);
  EXPECT_EQ(m.origin, (Pose2{0.0, 0.0, 0.0}));
  // depot's free_thresh is 0.25, so map_saver's unknown grey 205 (occ = 0.196) counts as FREE:
  // the depot map has no unknown cells, exactly as nav2's map_server loads it.
  checkAgainstRaw(m, kMaps + "depot.pgm", 0.65, 0.25, false);
}

TEST(RosMap, LoadsWarehouseWithGimpComment) {
  const OccupancyMap m = loadRosMap(kMaps + "warehouse.yaml");
  EXPECT_EQ(m.width, 1006);
  EXPECT_EQ(m.height, 1674);
  EXPECT_DOUBLE_EQ(m.resolution, 0.03);
  EXPECT_DOUBLE_EQ(m.origin.x, -15.1);
  EXPECT_DOUBLE_EQ(m.origin.y, -25.0);
  checkAgainstRaw(m, kMaps + "warehouse.pgm", 0.65, 0.1, true);
  // World (0, 0) lies in cell (503.33, 833.33) -> (503, 833).
  EXPECT_EQ(m.worldToCell({0.0, 0.0}), (std::pair<int, int>{503, 833}));
}

TEST(RosMap, LoadsLabMap) {
  const OccupancyMap m = loadRosMap(std::string(FORMSIM_SOURCE_DIR) + "/scenarios/maps/lab.yaml");
  EXPECT_EQ(m.width, 280);
  EXPECT_EQ(m.height, 160);
  // Room centre free, the walls' cells occupied, outside unknown.
  auto cell = [&](double x, double y) {
    const auto [cx, cy] = m.worldToCell({x, y});
    return m.at(cx, cy);
  };
  EXPECT_EQ(cell(0.0, 0.0), 0);
  EXPECT_EQ(cell(6.55, 0.0), 100);
  EXPECT_EQ(cell(0.0, -3.6), 100);
  EXPECT_EQ(cell(6.9, 3.9), -1);
  EXPECT_EQ(cell(-1.5, 3.0), 100);  // a table leg
  EXPECT_EQ(cell(-6.2, 2.0), 100);  // the cabinet
  EXPECT_EQ(cell(-6.2, -2.0), 0);   // ... which has no mirror image
}

// A temporary folder with fixtures for one test.
class MapFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) / "maps";
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  std::string yaml(const std::string& image, const std::string& extra = "",
                   const std::string& mode = "trinary", int negate = 0) {
    return "image: " + image +
           "\nresolution: 0.1\norigin: [1.0, 2.0, 0.0]\nnegate: " + std::to_string(negate) +
           "\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: " + mode + "\n" + extra;
  }
  std::filesystem::path dir_;
};

std::string p5(int w, int h, const std::vector<unsigned char>& px) {
  std::string s = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  s.append(px.begin(), px.end());
  return s;
}

TEST_F(MapFixture, TrinaryThresholdsAndRowFlip) {
  // occ = 1 - v/255: v=89 -> 0.651 > 0.65 occupied; v=90 -> 0.647 unknown; v=205 -> 0.19608
  // unknown (not < 0.196); v=206 -> 0.192 free.
  write("t.pgm", p5(4, 2, {89, 90, 205, 206, 0, 255, 254, 100}));
  const OccupancyMap m = loadRosMap(write("t.yaml", yaml("t.pgm")));
  ASSERT_EQ(m.width, 4);
  ASSERT_EQ(m.height, 2);
  // File row 0 (top) is grid row 1.
  EXPECT_EQ(m.at(0, 1), 100);
  EXPECT_EQ(m.at(1, 1), -1);
  EXPECT_EQ(m.at(2, 1), -1);
  EXPECT_EQ(m.at(3, 1), 0);
  EXPECT_EQ(m.at(0, 0), 100);
  EXPECT_EQ(m.at(1, 0), 0);
  EXPECT_EQ(m.at(2, 0), 0);
  EXPECT_EQ(m.at(3, 0), -1);
  EXPECT_EQ(m.origin, (Pose2{1.0, 2.0, 0.0}));
}

TEST_F(MapFixture, NegateScaleRawAndAsciiPgm) {
  write("n.pgm", p5(3, 1, {250, 10, 128}));
  // negate: occ = v/255: 250 -> 0.98 occupied, 10 -> 0.039 free, 128 -> 0.502 unknown.
  const OccupancyMap n = loadRosMap(write("n.yaml", yaml("n.pgm", "", "trinary", 1)));
  EXPECT_EQ(n.at(0, 0), 100);
  EXPECT_EQ(n.at(1, 0), 0);
  EXPECT_EQ(n.at(2, 0), -1);
  // scale: 128 -> occ 0.498 -> round(100 (0.498 - 0.196) / (0.65 - 0.196)) = 67.
  const OccupancyMap s = loadRosMap(write("s.yaml", yaml("n.pgm", "", "scale")));
  EXPECT_EQ(s.at(0, 0), 0);
  EXPECT_EQ(s.at(1, 0), 100);
  EXPECT_EQ(s.at(2, 0), 67);
  // raw: values <= 100 are kept, others unknown.
  write("r.pgm", p5(3, 1, {0, 100, 101}));
  const OccupancyMap r = loadRosMap(write("r.yaml", yaml("r.pgm", "", "raw")));
  EXPECT_EQ(r.at(0, 0), 0);
  EXPECT_EQ(r.at(1, 0), 100);
  EXPECT_EQ(r.at(2, 0), -1);
  // P2 with comments between every header token.
  write("a.pgm", "P2\n# c1\n3 # c2\n1\n# c3\n255\n0 254\n205\n");
  const OccupancyMap a = loadRosMap(write("a.yaml", yaml("a.pgm")));
  EXPECT_EQ(a.at(0, 0), 100);
  EXPECT_EQ(a.at(1, 0), 0);
  EXPECT_EQ(a.at(2, 0), -1);
  // 16-bit P5, big-endian samples.
  std::string w16 = "P5 2 1 65535\n";
  w16 += std::string{'\0', '\0', '\xff', '\xfe'};
  write("w.pgm", w16);
  const OccupancyMap w = loadRosMap(write("w.yaml", yaml("w.pgm")));
  EXPECT_EQ(w.at(0, 0), 100);
  EXPECT_EQ(w.at(1, 0), 0);
}

// Runs f and returns the ConfigError it throws (fails the test if it does not).
template <typename F>
ConfigError errorOf(F f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError";
  return ConfigError("", 0, "", "");
}

TEST_F(MapFixture, BadInputNamesFileLineAndKey) {
  write("ok.pgm", p5(2, 2, {0, 0, 0, 0}));
  {  // missing image file: the yaml's line 1 and key image
    const auto y = write("m.yaml", yaml("nothere.pgm"));
    const ConfigError e = errorOf([&] { loadRosMap(y); });
    EXPECT_EQ(e.file(), y);
    EXPECT_EQ(e.key(), "image");
    EXPECT_EQ(e.line(), 1);
  }
  {  // wrong magic
    write("bad.pgm", "P6\n2 2\n255\n0000");
    const ConfigError e = errorOf([&] { loadRosMap(write("b.yaml", yaml("bad.pgm"))); });
    EXPECT_EQ(e.key(), "image");
    EXPECT_NE(e.file().find("bad.pgm"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("magic"), std::string::npos);
  }
  {  // resolution <= 0, on line 2
    const auto y = write("r.yaml",
                         "image: ok.pgm\nresolution: 0\norigin: [0, 0, 0]\nnegate: 0\n"
                         "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    const ConfigError e = errorOf([&] { loadRosMap(y); });
    EXPECT_EQ(e.file(), y);
    EXPECT_EQ(e.key(), "resolution");
    EXPECT_EQ(e.line(), 2);
  }
  {  // missing key
    const auto y = write("k.yaml",
                         "image: ok.pgm\nresolution: 0.05\nnegate: 0\n"
                         "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    const ConfigError e = errorOf([&] { loadRosMap(y); });
    EXPECT_EQ(e.key(), "origin");
    EXPECT_EQ(e.file(), y);
  }
  {  // truncated raster
    write("t.pgm", "P5\n4 4\n255\n0123456");
    const ConfigError e = errorOf([&] { loadRosMap(write("t.yaml", yaml("t.pgm"))); });
    EXPECT_EQ(e.key(), "image");
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos);
  }
  {  // bad header, line counted
    write("h.pgm", "P5\n# comment\n4 x\n255\n");
    const ConfigError e = errorOf([&] { loadRosMap(write("h.yaml", yaml("h.pgm"))); });
    EXPECT_EQ(e.line(), 3);
  }
  {  // bad mode value, line 7
    const ConfigError e =
        errorOf([&] { loadRosMap(write("md.yaml", yaml("ok.pgm", "", "fancy"))); });
    EXPECT_EQ(e.key(), "mode");
    EXPECT_EQ(e.line(), 7);
  }
}

// Rasterises rectangles back to cells (a cell is covered when its centre is inside) and checks
// that they cover exactly the occupied cells, each once.
void checkCover(const OccupancyMap& m, const std::vector<MapRectangle>& rects) {
  std::vector<int> cover(m.cells.size(), 0);
  for (const MapRectangle& r : rects) {
    const Vec2 lo = m.worldToMap(r.center - 0.5 * r.size) / m.resolution;
    const Vec2 hi = m.worldToMap(r.center + 0.5 * r.size) / m.resolution;
    for (int y = static_cast<int>(std::lround(lo.y())); y < std::lround(hi.y()); ++y) {
      for (int x = static_cast<int>(std::lround(lo.x())); x < std::lround(hi.x()); ++x) {
        ASSERT_TRUE(m.inside(x, y));
        cover[m.index(x, y)]++;
      }
    }
  }
  for (std::size_t i = 0; i < cover.size(); ++i) {
    ASSERT_EQ(cover[i], m.cells[i] == 100 ? 1 : 0) << "cell " << i;
  }
}

TEST(MergeRectangles, CoverExactlyTheOccupiedCellsOfRealMaps) {
  for (const char* name : {"depot.yaml", "warehouse.yaml"}) {
    const OccupancyMap m = loadRosMap(kMaps + name);
    const auto rects = mergeOccupiedRectangles(m);
    const auto occupied = std::count(m.cells.begin(), m.cells.end(), 100);
    checkCover(m, rects);
    std::printf("%s: %lld occupied cells -> %zu rectangles\n", name,
                static_cast<long long>(occupied), rects.size());
    EXPECT_LT(rects.size() * 3, static_cast<std::size_t>(occupied));
  }
}

TEST(MergeRectangles, SolidBlockIsOneRectangle) {
  OccupancyMap m;
  m.resolution = 0.1;
  m.origin = {-1.0, 2.0, 0.0};
  m.width = 10;
  m.height = 8;
  m.cells.assign(80, 0);
  for (int y = 2; y < 6; ++y)
    for (int x = 3; x < 7; ++x) m.cells[m.index(x, y)] = 100;
  const auto rects = mergeOccupiedRectangles(m);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_NEAR(rects[0].center.x(), -1.0 + 0.5, 1e-12);
  EXPECT_NEAR(rects[0].center.y(), 2.0 + 0.4, 1e-12);
  EXPECT_NEAR(rects[0].size.x(), 0.4, 1e-12);
  EXPECT_NEAR(rects[0].size.y(), 0.4, 1e-12);
  checkCover(m, rects);
}

TEST(MapFromSegments, WallsOccupiedInteriorFree) {
  const std::vector<std::pair<Vec2, Vec2>> walls = {{{-2, -1}, {2, -1}},
                                                    {{2, -1}, {2, 1}},
                                                    {{2, 1}, {-2, 1}},
                                                    {{-2, 1}, {-2, -1}},
                                                    {{0.0, -1.0}, {0.7, 0.3}}};
  const OccupancyMap m = makeMapFromSegments(walls, 0.05, 0.5);
  auto at = [&](double x, double y) {
    const auto [cx, cy] = m.worldToCell({x, y});
    return m.at(cx, cy);
  };
  EXPECT_EQ(at(-2.0, 0.3), 100);
  EXPECT_EQ(at(2.01, 0.3), 100);
  EXPECT_EQ(at(0.35, -0.35), 100);  // on the diagonal wall
  EXPECT_EQ(at(-1.0, 0.0), 0);
  EXPECT_EQ(at(1.5, 0.8), 0);
  // Every cell a segment point falls in is occupied (dense sampling of each segment).
  for (const auto& [a, b] : walls) {
    for (int i = 0; i <= 1000; ++i) {
      EXPECT_EQ(at(a.x() + (b.x() - a.x()) * i / 1000.0, a.y() + (b.y() - a.y()) * i / 1000.0),
                100);
    }
  }
  EXPECT_THROW(makeMapFromSegments(walls, 0.0, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace formsim
