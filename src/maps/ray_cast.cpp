#include "maps/ray_cast.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <mutex>

#include "core/union_find.hpp"
#include "maps/likelihood_field.hpp"

namespace formsim {

namespace {
// Clearances beyond this many cells do not speed up a cast noticeably; capping keeps floats
// small and is conservative.
constexpr double kMaxClearanceCells = 4096.0;
// Jumps stop short of the guaranteed clearance by this much (cells), so a jump never lands
// on an occupied square's boundary through rounding; the exact walk finds the entry point.
constexpr double kJumpMargin = 1e-3;
// Below this jump (cells) the traversal walks cell by cell instead of jumping.
constexpr float kMinJumpCells = 1.0f;
// Cells walked exactly before the clearance is consulted again.
constexpr int kWalkCells = 12;
// Cell markers (jumps are >= 0).
constexpr float kOccupied = -1.0f;
constexpr float kOutside = -2.0f;

// Slab clipping of p + t d to [0, W] x [0, H]: narrows [t, t_exit]; false if the ray runs
// parallel outside the box.
bool clip(double px, double py, double dx, double dy, double W, double H, double& t,
          double& t_exit) {
  for (int axis = 0; axis < 2; ++axis) {
    const double p = axis == 0 ? px : py, d = axis == 0 ? dx : dy, hi = axis == 0 ? W : H;
    if (d == 0.0) {
      if (p < 0.0 || p >= hi) return false;
      continue;
    }
    double t0 = (0.0 - p) / d, t1 = (hi - p) / d;
    if (t0 > t1) std::swap(t0, t1);
    t = std::max(t, t0);
    t_exit = std::min(t_exit, t1);
  }
  return true;
}

// hitBound of every cell: the regions of non-occupied cells, 8-connected (a cell traversal
// steps between 4-neighbours, and a jump stays within a disc of free cells, so a ray's cells
// before its hit are one such region), each with its bounding box and whether it touches the
// grid's edge. Two passes: label the cells row by row, joining a cell's label with those of
// its free neighbours in the row above and to its left (union-find); then gather each
// region's box at its root.
template <typename Occupied>
std::vector<float> regionHitBounds(int w, int h, double resolution, Occupied&& occupied) {
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  constexpr int kNone = -1;
  std::vector<int> label(n, kNone), parent;
  struct Box {
    int x0, y0, x1, y1;
  };
  std::vector<Box> box;  // per label: the box of its cells (then per root: of its region's)
  for (int y = 0; y < h; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      if (occupied(x, y)) continue;
      int l = kNone;
      const auto meet = [&](std::size_t j) {
        const int k = label[j];
        if (k == kNone || k == l) return;  // neighbours mostly share one label
        l = l == kNone ? k : unite(parent, l, k);
      };
      if (x > 0) meet(row + x - 1);
      if (y > 0) {
        const std::size_t up = row - w + x;
        if (x > 0) meet(up - 1);
        meet(up);
        if (x + 1 < w) meet(up + 1);
      }
      if (l == kNone) {
        l = static_cast<int>(parent.size());
        parent.push_back(l);
        box.push_back({x, y, x, y});
      }
      label[row + x] = l;
      Box& b = box[static_cast<std::size_t>(l)];
      b.x0 = std::min(b.x0, x);
      b.x1 = std::max(b.x1, x);
      b.y1 = y;  // rows come in order
    }
  }
  for (std::size_t l = 0; l < parent.size(); ++l) {
    const auto r = static_cast<std::size_t>(parent[l] = findRoot(parent, static_cast<int>(l)));
    if (r == l) continue;
    box[r] = {std::min(box[r].x0, box[l].x0), std::min(box[r].y0, box[l].y0),
              std::max(box[r].x1, box[l].x1), std::max(box[r].y1, box[l].y1)};
  }
  std::vector<float> bound_of(parent.size());
  for (std::size_t r = 0; r < parent.size(); ++r) {
    if (parent[r] != static_cast<int>(r)) continue;
    const Box& b = box[r];
    const bool edge = b.x0 == 0 || b.y0 == 0 || b.x1 == w - 1 || b.y1 == h - 1;
    // The origin lies in the box and the hit on an occupied cell next to the region: both in
    // the box grown by a cell each side. One cell more covers rounding.
    const double diagonal = std::hypot(b.x1 - b.x0 + 3.0, b.y1 - b.y0 + 3.0) + 1.0;
    bound_of[r] =
        edge ? std::numeric_limits<float>::infinity() : static_cast<float>(diagonal * resolution);
  }
  std::vector<float> bound(n);
  for (std::size_t i = 0; i < n; ++i) {
    // A ray from inside an occupied cell hits at 0.
    bound[i] = label[i] == kNone ? static_cast<float>(resolution)
                                 : bound_of[static_cast<std::size_t>(parent[label[i]])];
  }
  return bound;
}

}  // namespace

GridRayCaster::GridRayCaster(const OccupancyMap& map)
    : width_(map.width),
      height_(map.height),
      stride_(map.width + 2),
      res_(map.resolution),
      inv_res_(1.0 / map.resolution),
      ox_(map.origin.x),
      oy_(map.origin.y),
      yaw_(map.origin.theta),
      cos_(std::cos(map.origin.theta)),
      sin_(std::sin(map.origin.theta)) {
  const std::size_t n = map.cells.size();
  // The square-to-square distance from cell c to occupied cell o is |(max(|dx| - 1, 0),
  // max(|dy| - 1, 0))|: the centre distance from c to the nearest cell of o's 3 x 3
  // neighbourhood. So the clearance is the distance transform of the dilated occupied set.
  std::vector<bool> dilated(n);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      if (map.cells[static_cast<std::size_t>(y) * width_ + x] != OccupancyMap::kOccupied) {
        continue;
      }
      for (int v = std::max(y - 1, 0); v <= std::min(y + 1, height_ - 1); ++v) {
        for (int u = std::max(x - 1, 0); u <= std::min(x + 1, width_ - 1); ++u) {
          dilated[static_cast<std::size_t>(v) * width_ + u] = true;
        }
      }
    }
  }
  const std::vector<double> sq = squaredDistanceTransform(dilated, width_, height_);
  cells_.assign(static_cast<std::size_t>(stride_) * (height_ + 2), kOutside);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
      const double jump = std::min(std::sqrt(sq[i]), kMaxClearanceCells) - kJumpMargin;
      cells_[index(x, y)] = map.cells[i] == OccupancyMap::kOccupied
                                ? kOccupied
                                : static_cast<float>(std::max(jump, 0.0));
    }
  }
}

void GridRayCaster::prepareHitBounds() const {
  // Only a scan with unread beams asks: a start-up cost of a few ms per 10^6 cells that no
  // other run pays.
  std::call_once(hit_bound_once_, [this] {
    hit_bound_ = regionHitBounds(width_, height_, res_, [this](int cx, int cy) {
      return cells_[index(cx, cy)] == kOccupied;
    });
  });
}

double GridRayCaster::hitBound(double ox, double oy) const {
  const double x = std::floor(ox * inv_res_), y = std::floor(oy * inv_res_);
  if (!(x >= 0.0 && x < width_ && y >= 0.0 && y < height_))
    return std::numeric_limits<double>::infinity();
  prepareHitBounds();
  return hit_bound_[static_cast<std::size_t>(y) * width_ + static_cast<std::size_t>(x)];
}

double GridRayCaster::cast(const Vec2& origin, double angle, double max_range) const {
  const Vec2 o = toMap(origin);
  const double a = angle - yaw_;
  return castMap(o.x(), o.y(), std::cos(a), std::sin(a), max_range);
}

double GridRayCaster::castMap(double ox, double oy, double dx, double dy, double max_range) const {
  if (width_ == 0 || !(max_range > 0.0)) return max_range;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Work in cell units: p(t) = (px, py) + t (dx, dy), t in cells.
  const double px = ox * inv_res_, py = oy * inv_res_;
  const double tmax = max_range * inv_res_;
  const double W = width_, H = height_;

  // Clip the ray to the grid's box [0, W] x [0, H] (slab method); from inside the box (the
  // common case) only the exit distances are needed.
  double t = 0.0, t_exit = tmax;
  if (px >= 0.0 && px < W && py >= 0.0 && py < H) {
    // From a cell whose free distance reaches max_range the first jump ends the ray, as the
    // loop below would find: the exit distances are not needed (a crowd's scans in the open).
    const float c0 = cells_[index(static_cast<int>(px), static_cast<int>(py))];
    if (c0 >= kMinJumpCells && c0 >= tmax) return max_range;
    if (dx != 0.0) t_exit = std::min(t_exit, ((dx > 0.0 ? W : 0.0) - px) / dx);
    if (dy != 0.0) t_exit = std::min(t_exit, ((dy > 0.0 ? H : 0.0) - py) / dy);
  } else {
    if (!clip(px, py, dx, dy, W, H, t, t_exit)) return max_range;
  }
  if (t > t_exit) return max_range;

  const int sx = dx > 0.0 ? 1 : -1, sy = dy > 0.0 ? 1 : -1;
  const std::ptrdiff_t step_x = sx, step_y = sy * static_cast<std::ptrdiff_t>(stride_);
  const double tdx = dx != 0.0 ? std::abs(1.0 / dx) : kInf;
  const double tdy = dy != 0.0 ? std::abs(1.0 / dy) : kInf;
  const float* cells = cells_.data();
  while (t < t_exit) {
    const double x = px + t * dx, y = py + t * dy;
    // The point is inside the box up to rounding, so truncation is floor (and gives cell 0 for
    // x in (-1, 0), as a clamp would); x = W through rounding reads the border.
    int cx = static_cast<int>(x), cy = static_cast<int>(y);
    std::size_t idx = index(cx, cy);
    float c = cells[idx];
    if (c < 0.0f) {
      if (c == kOccupied) return t * res_;
      // On the far boundary by rounding (a jump never lands there: it stops short of every
      // occupied square, and beyond the grid the ray ends): continue from the edge cell.
      cx = std::min(cx, width_ - 1);
      cy = std::min(cy, height_ - 1);
      idx = index(cx, cy);
      c = cells[idx];
      if (c == kOccupied) return t * res_;
    }
    // Open space: jump by the guaranteed free distance.
    if (c >= kMinJumpCells) {
      t += c;
      continue;
    }
    // Near an obstacle: exact cell traversal from the current point. tx/ty are the ray
    // parameters at which the ray crosses the next vertical/horizontal cell boundary.
    double tx = dx != 0.0 ? t + (sx > 0 ? cx + 1 - x : x - cx) * tdx : kInf;
    double ty = dy != 0.0 ? t + (sy > 0 ? cy + 1 - y : y - cy) * tdy : kInf;
    for (int i = 0; i < kWalkCells; ++i) {
      // Branch-free step to the nearer boundary (ties step in y); the padded border makes
      // leaving the grid one more cell value.
      const bool step_in_x = tx < ty;
      t = step_in_x ? tx : ty;
      tx += step_in_x ? tdx : 0.0;
      ty += step_in_x ? 0.0 : tdy;
      idx += static_cast<std::size_t>(step_in_x ? step_x : step_y);
      if (t >= t_exit) return max_range;
      const float v = cells[idx];
      if (v < 0.0f) return v == kOccupied ? t * res_ : max_range;
    }
    // Resume from the cell the walk reached (t is on its boundary; its floor is that cell or
    // the previous one, both already known free).
  }
  return max_range;
}

}  // namespace formsim
