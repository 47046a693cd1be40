// Path generators: the thesis's Eight, simple shapes, inline points and CSV files.
#pragma once

#include <string>
#include <vector>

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
};

struct LineParams {
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2(5.0, 0.0);
  double spacing = 0.5;  ///< m
};

struct CircleParams {
  Vec2 center = Vec2(0.0, 1.5);
  double radius = 1.5;       ///< m
  double spacing = 0.15;     ///< m
  double start_angle = -90;  ///< degrees, position of the first point around the centre
  bool clockwise = false;
  int laps = 1;
};

struct RectangleParams {
  Vec2 corner = Vec2::Zero();  ///< first corner; the rectangle runs counter-clockwise from it
  double width = 4.0;          ///< along x, m
  double height = 3.0;         ///< along y, m
  double spacing = 0.5;        ///< m
  int laps = 1;
};

Path makeEight(const EightParams& p);
Path makeLine(const LineParams& p);
Path makeCircle(const CircleParams& p);
Path makeRectangle(const RectangleParams& p);

/// Reads "x,y" rows (a header row and '#' comments are allowed). Throws ConfigError naming
/// the file and line of a bad row.
Path loadPathCsv(const std::string& file);

}  // namespace formsim
