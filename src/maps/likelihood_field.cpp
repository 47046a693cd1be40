#include "maps/likelihood_field.hpp"

#include <algorithm>
#include <limits>

namespace formsim {

namespace {

// One-dimensional squared distance transform of f over n samples with stride `stride`
// (Felzenszwalb & Huttenlocher, "Distance Transforms of Sampled Functions", algorithm DT(f)):
// d(p) = min_q ((p - q)^2 + f(q)), from the lower envelope of the parabolas rooted at each q.
// Samples without a feature hold kFar, a large finite value, so every intersection is finite.
constexpr double kFar = 1e20;

void transform1d(double* f, int n, std::size_t stride, std::vector<double>& d, std::vector<int>& v,
                 std::vector<double>& z) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int k = 0;  // index of the rightmost parabola of the envelope
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    const double fq = f[q * stride] + double(q) * q;
    double s;
    // Pop parabolas hidden by the new one: s is where parabola q meets parabola v[k].
    while (true) {
      const int r = v[k];
      s = (fq - (f[r * stride] + double(r) * r)) / (2.0 * (q - r));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k] * stride];
  }
  for (int q = 0; q < n; ++q) f[q * stride] = d[q];
}

}  // namespace

std::vector<double> squaredDistanceTransform(const std::vector<bool>& occupied, int width,
                                             int height) {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  std::vector<double> f(n);
  for (std::size_t i = 0; i < n; ++i) f[i] = occupied[i] ? 0.0 : kFar;
  const int m = std::max(width, height);
  std::vector<double> d(m), z(m + 1);
  std::vector<int> v(m);
  // Columns first (stride = width), then rows on the column result: the 2-D transform separates.
  for (int x = 0; x < width; ++x) transform1d(f.data() + x, height, width, d, v, z);
  for (int y = 0; y < height; ++y) {
    transform1d(f.data() + static_cast<std::size_t>(y) * width, width, 1, d, v, z);
  }
  return f;
}

LikelihoodField::LikelihoodField(const OccupancyMap& map, double max_dist)
    : width_(map.width),
      height_(map.height),
      resolution_(map.resolution),
      inv_res_(1.0 / map.resolution),
      max_dist_(max_dist),
      ox_(map.origin.x),
      oy_(map.origin.y),
      cos_(std::cos(map.origin.theta)),
      sin_(std::sin(map.origin.theta)) {
  std::vector<bool> occ(map.cells.size());
  for (std::size_t i = 0; i < occ.size(); ++i) occ[i] = map.cells[i] == OccupancyMap::kOccupied;
  const std::vector<double> sq = squaredDistanceTransform(occ, width_, height_);
  dist_.resize(sq.size());
  for (std::size_t i = 0; i < sq.size(); ++i) {
    dist_[i] = static_cast<float>(std::min(std::sqrt(sq[i]) * resolution_, max_dist_));
  }
}

}  // namespace formsim
