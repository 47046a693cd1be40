// Path generators: the thesis's Eight, simple shapes, inline points and CSV files.
#pragma once

#include <string>
#include <vector>

#include "core/schema.hpp"
#include "path/path.hpp"

namespace formsim {

/// The "Eight" of the thesis (Figure 3.1): starts at P(0,0) heading to the top-right (45 deg),
/// turns right through the big curve around the right lobe, then a small left curve back to the
/// centre; the left lobe is the mirror image (a big left and a small right curve). The small
/// curve's angle is big_curve_angle - 270 deg so that each lobe turns by -270 deg in total, and
/// the straight's length follows from closing the figure.
struct EightParams {
  double radius = 1.5;             ///< radius of the big and small curves, m (typ. 1-2)
  double big_curve_angle = 300.0;  ///< degrees, in (270, 330]; the thesis's "300 deg curve"
  double spacing_straight = 0.5;   ///< point spacing on straights, m (coarse, as in Figure 3.1)
  double spacing_curve = 0.15;     ///< point spacing in curves, m (denser than on straights)
  int laps = 1;                    ///< times around the figure, >= 1

  static const Schema<EightParams>& schema() {
    using P = EightParams;
    static const Schema<P> s =
        Schema<P>()
            .number("radius", &P::radius, "m", Range::closed(0.1, 100.0),
                    "radius of the big and small curves")
            .number("big_curve_angle", &P::big_curve_angle, "deg", Range::closed(270.000001, 330.0),
                    "the big curve's angle (the thesis's 300 deg curve)")
            .number("spacing_straight", &P::spacing_straight, "m", Range::closed(0.01, 100.0),
                    "point spacing on straights")
            .number("spacing_curve", &P::spacing_curve, "m", Range::closed(0.01, 100.0),
                    "point spacing in curves")
            .integer("laps", &P::laps, Range::closed(1, 1000), "times around the figure");
    return s;
  }
};

struct LineParams {
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2(5.0, 0.0);
  double spacing = 0.5;  ///< m

  static const Schema<LineParams>& schema() {
    using P = LineParams;
    static const Schema<P> s =
        Schema<P>()
            .vec2("from", &P::from, "m", kWorldCoordinate, "first point [x, y]")
            .vec2("to", &P::to, "m", kWorldCoordinate, "last point [x, y]")
            .number("spacing", &P::spacing, "m", Range::closed(0.01, 100.0), "point spacing");
    return s;
  }
};

struct CircleParams {
  Vec2 center = Vec2(0.0, 1.5);
  double radius = 1.5;       ///< m
  double spacing = 0.15;     ///< m
  double start_angle = -90;  ///< degrees, position of the first point around the centre
  bool clockwise = false;
  int laps = 1;

  static const Schema<CircleParams>& schema() {
    using P = CircleParams;
    static const Schema<P> s =
        Schema<P>()
            .vec2("center", &P::center, "m", kWorldCoordinate, "centre [x, y]")
            .number("radius", &P::radius, "m", Range::closed(0.1, 100.0), "radius")
            .number("spacing", &P::spacing, "m", Range::closed(0.01, 100.0), "point spacing")
            .number("start_angle", &P::start_angle, "deg", Range::closed(-36000.0, 36000.0),
                    "position of the first point around the centre")
            .boolean("clockwise", &P::clockwise, "run clockwise")
            .integer("laps", &P::laps, Range::closed(1, 1000), "times around the circle");
    return s;
  }
};

/// The lemniscate of Bernoulli, the figure-eight benchmarks call a lemniscate: x = a cos t /
/// (1 + sin² t), y = a sin t cos t / (1 + sin² t), turned by `rotation` about `center`, from its
/// crossing point (t = pi/2) through the right loop first, points `spacing` apart along it.
struct LemniscateParams {
  Vec2 center = Vec2::Zero();
  double a = 4.0;         ///< m, half its width (the loops' far ends are at +-a)
  double rotation = 0.0;  ///< degrees, of the long axis from x
  double spacing = 0.2;   ///< m
  int laps = 1;

  static const Schema<LemniscateParams>& schema() {
    using P = LemniscateParams;
    static const Schema<P> s =
        Schema<P>()
            .vec2("center", &P::center, "m", kWorldCoordinate, "crossing point [x, y]")
            .number("a", &P::a, "m", Range::closed(0.5, 1000.0),
                    "half the width: the loops' far ends are a from the centre")
            .number("rotation", &P::rotation, "deg", Range::closed(-360.0, 360.0),
                    "angle of the long axis from x")
            .number("spacing", &P::spacing, "m", Range::closed(0.01, 100.0), "point spacing")
            .integer("laps", &P::laps, Range::closed(1, 1000), "times around the figure");
    return s;
  }
};

struct RectangleParams {
  Vec2 corner = Vec2::Zero();  ///< first corner; the rectangle runs counter-clockwise from it
  double width = 4.0;          ///< along x, m
  double height = 3.0;         ///< along y, m
  double spacing = 0.5;        ///< m
  int laps = 1;

  static const Schema<RectangleParams>& schema() {
    using P = RectangleParams;
    static const Schema<P> s =
        Schema<P>()
            .vec2("corner", &P::corner, "m", kWorldCoordinate,
                  "first corner; the rectangle runs counter-clockwise from it")
            .number("width", &P::width, "m", Range::closed(0.01, 1000.0), "extent along x")
            .number("height", &P::height, "m", Range::closed(0.01, 1000.0), "extent along y")
            .number("spacing", &P::spacing, "m", Range::closed(0.01, 100.0), "point spacing")
            .integer("laps", &P::laps, Range::closed(1, 1000), "times around the rectangle");
    return s;
  }
};

/// Inline points: a polyline of at least two [x, y] points.
struct PointsParams {
  std::vector<Vec2> points;
  static const Schema<PointsParams>& schema() {
    static const Schema<PointsParams> s =
        Schema<PointsParams>()
            .points("points", &PointsParams::points, 2, "m", kWorldCoordinate,
                    "the path's points [[x, y], ...]")
            .required();
    return s;
  }
};

/// A CSV file of "x,y" rows (relative to the scenario file).
struct CsvPathParams {
  std::string file;
  static const Schema<CsvPathParams>& schema() {
    static const Schema<CsvPathParams> s = Schema<CsvPathParams>().choice(
        "file", &CsvPathParams::file, {}, "CSV file of x,y rows, relative to the scenario");
    return s;
  }
};

/// What every path may add: resampling to a maximum segment length.
struct PathResampling {
  double max_segment = 0.0;  ///< m; 0 = keep the generator's points
  static const Schema<PathResampling>& schema() {
    static const Schema<PathResampling> s = Schema<PathResampling>().number(
        "max_segment", &PathResampling::max_segment, "m", Range::closed(0.0, 1000.0),
        "split segments longer than this; 0 = off");
    return s;
  }
};

Path makeEight(const EightParams& p);
Path makeLine(const LineParams& p);
Path makeCircle(const CircleParams& p);
Path makeRectangle(const RectangleParams& p);
Path makeLemniscate(const LemniscateParams& p);

/// Reads "x,y" rows (a header row and '#' comments are allowed). Throws ConfigError naming
/// the file and line of a bad row.
Path loadPathCsv(const std::string& file);

}  // namespace formsim
