#include "localization/sensor_model.hpp"

#include <algorithm>
#include <cmath>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "core/cpu_features.hpp"

namespace formsim {

LaserSensorModel::LaserSensorModel(const OccupancyMap& map, const LaserModelParams& params)
    : LaserSensorModel(
          map, params, std::make_shared<const LikelihoodField>(map, params.likelihood_max_dist),
          params.type == LaserModelType::kBeam ? std::make_shared<const GridRayCaster>(map)
                                               : nullptr) {}

LaserSensorModel::LaserSensorModel(const OccupancyMap& map, const LaserModelParams& params,
                                   std::shared_ptr<const LikelihoodField> field,
                                   std::shared_ptr<const GridRayCaster> caster)
    : params_(params),
      field_(std::move(field)),
      caster_(std::move(caster)),
      inv_res_(1.0 / map.resolution),
      map_yaw_(map.origin.theta) {
  if (params_.type == LaserModelType::kBeam && !caster_)
    caster_ = std::make_shared<const GridRayCaster>(map);
  // Gaussian of the distance to the nearest obstacle, tabulated once per map: the per-beam
  // cost is then one lookup instead of an exp.
  const double k = 1.0 / (2.0 * params_.sigma_hit * params_.sigma_hit);
  const std::vector<float>& d = field_->distances();
  hit_table_.resize(d.size() + 1);
  for (std::size_t i = 0; i < d.size(); ++i) {
    hit_table_[i] = static_cast<float>(params_.z_hit * std::exp(-double(d[i]) * d[i] * k));
  }
  const double dm = field_->maxDistance();
  hit_table_[d.size()] = static_cast<float>(params_.z_hit * std::exp(-dm * dm * k));
}

namespace {
// Beam j of the m read from a scan of n: evenly spread indices, first and last beam included.
std::size_t beamIndex(std::size_t j, std::size_t m, std::size_t n) {
  return m == 1 ? 0 : (j * (n - 1) + (m - 1) / 2) / (m - 1);
}
}  // namespace

std::vector<std::uint8_t> LaserSensorModel::beamsRead(std::size_t n) const {
  std::vector<std::uint8_t> read(n, 0);
  const std::size_t m = std::min<std::size_t>(n, static_cast<std::size_t>(params_.max_beams));
  for (std::size_t j = 0; j < m; ++j) read[beamIndex(j, m, n)] = 1;
  return read;
}

void LaserSensorModel::setScan(const LaserScan& scan, const Pose2& mount) {
  mount_ = mount;
  // nav2: laser_max_range > 0 caps the scan's range_max; laser_min_range > 0 raises range_min.
  range_max_ = params_.laser_max_range > 0.0 ? std::min(scan.range_max, params_.laser_max_range)
                                             : scan.range_max;
  const double range_min = params_.laser_min_range > 0.0
                               ? std::max(scan.range_min, params_.laser_min_range)
                               : scan.range_min;
  // The product needs log(pz) per cell; it depends on range_max, so rebuild on a change only.
  if (params_.product && params_.type == LaserModelType::kLikelihoodField &&
      range_max_ != log_table_range_max_) {
    const double zr = params_.z_rand / range_max_;
    log_table_.resize(hit_table_.size());
    for (std::size_t i = 0; i < hit_table_.size(); ++i) {
      log_table_[i] = static_cast<float>(std::log(hit_table_[i] + zr));
    }
    log_table_range_max_ = range_max_;
  }
  beams_.clear();
  end_x_.clear();
  end_y_.clear();
  const std::size_t n = scan.ranges.size();
  if (n == 0) return;
  const std::size_t m = std::min<std::size_t>(n, static_cast<std::size_t>(params_.max_beams));
  beams_.reserve(m);
  end_x_.reserve(m);
  end_y_.reserve(m);
  // The beams' directions depend only on the scan's geometry, the same scan after scan: their
  // cos and sin are computed when it changes.
  if (n != beam_dirs_.scan_beams || m != beam_dirs_.ca.size() ||
      scan.angle_min != beam_dirs_.angle_min ||
      scan.angle_increment != beam_dirs_.angle_increment) {
    beam_dirs_.scan_beams = n;
    beam_dirs_.angle_min = scan.angle_min;
    beam_dirs_.angle_increment = scan.angle_increment;
    beam_dirs_.ca.resize(m);
    beam_dirs_.sa.resize(m);
    for (std::size_t j = 0; j < m; ++j) {
      const double a = scan.angle(beamIndex(j, m, n));
      beam_dirs_.ca[j] = std::cos(a);
      beam_dirs_.sa[j] = std::sin(a);
    }
  }
  // rotate(v, mount.theta), with its cos and sin taken once.
  const double mc = std::cos(mount.theta), ms = std::sin(mount.theta);
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t i = beamIndex(j, m, n);
    double r = scan.ranges[i];
    if (!std::isfinite(r) || r <= range_min || r >= range_max_) r = range_max_;
    Beam b;
    b.range = r;
    b.ca = beam_dirs_.ca[j];
    b.sa = beam_dirs_.sa[j];
    b.max = r >= range_max_;
    // End point: mount pose composed with (r cos a, r sin a).
    const double lx = r * b.ca, ly = r * b.sa;
    const Vec2 e = mount.position() + Vec2{mc * lx - ms * ly, ms * lx + mc * ly};
    b.ex = e.x();
    b.ey = e.y();
    beams_.push_back(b);
    if (!b.max) {
      end_x_.push_back(b.ex);
      end_y_.push_back(b.ey);
    }
  }
}

LaserSensorModel::MapPose LaserSensorModel::mapPose(const Pose2& pose) const {
  // World pose -> map frame pose.
  const Vec2 m = field_->toMap(pose.position());
  const double theta = pose.theta - map_yaw_;
  return {m.x(), m.y(), std::cos(theta), std::sin(theta)};
}

// A beam end point in the map frame (m) is pose (+) end; its cell is floor(point / resolution).
// A point off the grid takes the table's last entry, index width * height = cell (0, height):
// selecting the coordinates instead of branching keeps the loops free of jumps; the in-grid
// test is the same four comparisons as ever.
double LaserSensorModel::likelihoodField(const MapPose& p) const {
  const int w = field_->width(), h = field_->height();
  const double wd = w, hd = h;
  const std::size_t nb = end_x_.size();
  const float* table = params_.product ? log_table_.data() : hit_table_.data();
  const double z_rand_term = params_.z_rand / range_max_;
  // product: the sum of tabulated log pz; nav2: p = 1 + the sum of pz^3.
  double acc = params_.product ? 0.0 : 1.0;
  for (std::size_t j = 0; j < nb; ++j) {
    double x = (p.x + p.c * end_x_[j] - p.s * end_y_[j]) * inv_res_;
    double y = (p.y + p.s * end_x_[j] + p.c * end_y_[j]) * inv_res_;
    const bool inside = x >= 0.0 && y >= 0.0 && x < wd && y < hd;
    x = inside ? x : 0.0;
    y = inside ? y : hd;
    const double v = table[static_cast<std::size_t>(static_cast<int>(y)) * w +
                           static_cast<std::size_t>(static_cast<int>(x))];
    if (params_.product) {
      acc += v;
    } else {
      const double pz = v + z_rand_term;
      acc += pz * pz * pz;
    }
  }
  return params_.product ? acc : std::log(acc);
}

namespace {

// What the likelihood-field kernels read: the table (log pz for the product, pz for nav2's
// cube sum, one extra entry for off-grid points), the grid and the beam end points.
struct FieldKernel {
  const float* table;
  int w, h;
  double inv_res, z_rand_term;
  const double* ex;
  const double* ey;
  std::size_t beams;
  bool product;
};

#if defined(__SSE2__)
// Two poses per register; `n` (even) poses from mp. Lane for lane the operations of
// likelihoodField, in its order.
void fieldSse2(const FieldKernel& k, const LaserSensorModel::MapPose* mp, int n, double* out) {
  const __m128d zero = _mm_setzero_pd(), wd = _mm_set1_pd(k.w), hd = _mm_set1_pd(k.h);
  const __m128d inv_res = _mm_set1_pd(k.inv_res), z_rand_term = _mm_set1_pd(k.z_rand_term);
  const __m128i wi = _mm_set1_epi32(k.w), zi = _mm_setzero_si128();
  for (int b = 0; b < n; b += 4) {
    __m128d px[2], py[2], c[2], s[2], acc[2];
    for (int v = 0; v < 2; ++v) {
      const LaserSensorModel::MapPose &p0 = mp[b + 2 * v], &p1 = mp[b + 2 * v + 1];
      px[v] = _mm_setr_pd(p0.x, p1.x);
      py[v] = _mm_setr_pd(p0.y, p1.y);
      c[v] = _mm_setr_pd(p0.c, p1.c);
      s[v] = _mm_setr_pd(p0.s, p1.s);
      acc[v] = k.product ? zero : _mm_set1_pd(1.0);
    }
    for (std::size_t j = 0; j < k.beams; ++j) {
      const __m128d bx = _mm_set1_pd(k.ex[j]), by = _mm_set1_pd(k.ey[j]);
      for (int v = 0; v < 2; ++v) {
        const __m128d x = _mm_mul_pd(
            _mm_sub_pd(_mm_add_pd(px[v], _mm_mul_pd(c[v], bx)), _mm_mul_pd(s[v], by)), inv_res);
        const __m128d y = _mm_mul_pd(
            _mm_add_pd(_mm_add_pd(py[v], _mm_mul_pd(s[v], bx)), _mm_mul_pd(c[v], by)), inv_res);
        const __m128d inside = _mm_and_pd(_mm_and_pd(_mm_cmpge_pd(x, zero), _mm_cmpge_pd(y, zero)),
                                          _mm_and_pd(_mm_cmplt_pd(x, wd), _mm_cmplt_pd(y, hd)));
        const __m128d xs = _mm_and_pd(inside, x);
        const __m128d ys = _mm_or_pd(_mm_and_pd(inside, y), _mm_andnot_pd(inside, hd));
        // Truncate to int32 (both lanes in range now), widen to 64 bits, index = y w + x.
        const __m128i xi = _mm_unpacklo_epi32(_mm_cvttpd_epi32(xs), zi);
        const __m128i yi = _mm_unpacklo_epi32(_mm_cvttpd_epi32(ys), zi);
        const __m128i idx = _mm_add_epi64(_mm_mul_epu32(yi, wi), xi);
        const auto i0 = static_cast<std::size_t>(_mm_cvtsi128_si64(idx));
        const auto i1 = static_cast<std::size_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(idx, idx)));
        const __m128d val = _mm_cvtps_pd(_mm_setr_ps(k.table[i0], k.table[i1], 0.0f, 0.0f));
        if (k.product) {
          acc[v] = _mm_add_pd(acc[v], val);
        } else {
          const __m128d pz = _mm_add_pd(val, z_rand_term);
          acc[v] = _mm_add_pd(acc[v], _mm_mul_pd(_mm_mul_pd(pz, pz), pz));
        }
      }
    }
    for (int v = 0; v < 2; ++v) _mm_storeu_pd(out + b + 2 * v, acc[v]);
  }
}
#endif

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define FORMSIM_FIELD_AVX2 1
// Four poses per register, eight at a time, for CPUs with AVX2 (chosen at run time: the build
// targets baseline x86-64). No FMA: the target is avx2 alone, so every product is rounded
// before its sum, as in likelihoodField.
template <bool kProduct>
__attribute__((target("avx2"))) void fieldAvx2(const FieldKernel& k,
                                               const LaserSensorModel::MapPose* mp, int n,
                                               double* out) {
  const __m256d zero = _mm256_setzero_pd(), wd = _mm256_set1_pd(k.w), hd = _mm256_set1_pd(k.h);
  const __m256d inv_res = _mm256_set1_pd(k.inv_res);
  const __m256d z_rand_term = _mm256_set1_pd(k.z_rand_term);
  const __m128i wi = _mm_set1_epi32(k.w);
  for (int b = 0; b < n; b += 8) {
    __m256d px[2], py[2], c[2], s[2], acc[2];
    for (int v = 0; v < 2; ++v) {
      const LaserSensorModel::MapPose* p = mp + b + 4 * v;
      px[v] = _mm256_setr_pd(p[0].x, p[1].x, p[2].x, p[3].x);
      py[v] = _mm256_setr_pd(p[0].y, p[1].y, p[2].y, p[3].y);
      c[v] = _mm256_setr_pd(p[0].c, p[1].c, p[2].c, p[3].c);
      s[v] = _mm256_setr_pd(p[0].s, p[1].s, p[2].s, p[3].s);
      acc[v] = kProduct ? zero : _mm256_set1_pd(1.0);
    }
    for (std::size_t j = 0; j < k.beams; ++j) {
      const __m256d bx = _mm256_set1_pd(k.ex[j]), by = _mm256_set1_pd(k.ey[j]);
      for (int v = 0; v < 2; ++v) {
        const __m256d x = _mm256_mul_pd(
            _mm256_sub_pd(_mm256_add_pd(px[v], _mm256_mul_pd(c[v], bx)), _mm256_mul_pd(s[v], by)),
            inv_res);
        const __m256d y = _mm256_mul_pd(
            _mm256_add_pd(_mm256_add_pd(py[v], _mm256_mul_pd(s[v], bx)), _mm256_mul_pd(c[v], by)),
            inv_res);
        const __m256d inside = _mm256_and_pd(
            _mm256_and_pd(_mm256_cmp_pd(x, zero, _CMP_GE_OQ), _mm256_cmp_pd(y, zero, _CMP_GE_OQ)),
            _mm256_and_pd(_mm256_cmp_pd(x, wd, _CMP_LT_OQ), _mm256_cmp_pd(y, hd, _CMP_LT_OQ)));
        const __m256d xs = _mm256_and_pd(inside, x);
        const __m256d ys = _mm256_blendv_pd(hd, y, inside);
        const __m128i idx =
            _mm_add_epi32(_mm_mullo_epi32(_mm256_cvttpd_epi32(ys), wi), _mm256_cvttpd_epi32(xs));
        const __m256d val = _mm256_cvtps_pd(_mm_i32gather_ps(k.table, idx, 4));
        if constexpr (kProduct) {
          acc[v] = _mm256_add_pd(acc[v], val);
        } else {
          const __m256d pz = _mm256_add_pd(val, z_rand_term);
          acc[v] = _mm256_add_pd(acc[v], _mm256_mul_pd(_mm256_mul_pd(pz, pz), pz));
        }
      }
    }
    for (int v = 0; v < 2; ++v) _mm256_storeu_pd(out + b + 4 * v, acc[v]);
  }
}

// GCC 12's AVX-512 headers trip -Wmaybe-uninitialized on their own undefined-vector idiom
// (GCC bug 105593), not on anything here.
#if !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// Eight poses per register, sixteen at a time, for CPUs with AVX-512F (run-time choice as
// above). The target implies FMA instructions, but with -ffp-contract=off none is formed.
template <bool kProduct>
__attribute__((target("avx512f"))) void fieldAvx512(const FieldKernel& k,
                                                    const LaserSensorModel::MapPose* mp, int n,
                                                    double* out) {
  const __m512d zero = _mm512_setzero_pd(), wd = _mm512_set1_pd(k.w), hd = _mm512_set1_pd(k.h);
  const __m512d inv_res = _mm512_set1_pd(k.inv_res);
  const __m512d z_rand_term = _mm512_set1_pd(k.z_rand_term);
  const __m256i wi = _mm256_set1_epi32(k.w);
  for (int b = 0; b < n; b += 16) {
    __m512d px[2], py[2], c[2], s[2], acc[2];
    for (int v = 0; v < 2; ++v) {
      alignas(64) double t[4][8];
      for (int l = 0; l < 8; ++l) {
        const LaserSensorModel::MapPose& p = mp[b + 8 * v + l];
        t[0][l] = p.x;
        t[1][l] = p.y;
        t[2][l] = p.c;
        t[3][l] = p.s;
      }
      px[v] = _mm512_load_pd(t[0]);
      py[v] = _mm512_load_pd(t[1]);
      c[v] = _mm512_load_pd(t[2]);
      s[v] = _mm512_load_pd(t[3]);
      acc[v] = kProduct ? zero : _mm512_set1_pd(1.0);
    }
    for (std::size_t j = 0; j < k.beams; ++j) {
      const __m512d bx = _mm512_set1_pd(k.ex[j]), by = _mm512_set1_pd(k.ey[j]);
      for (int v = 0; v < 2; ++v) {
        const __m512d x = _mm512_mul_pd(
            _mm512_sub_pd(_mm512_add_pd(px[v], _mm512_mul_pd(c[v], bx)), _mm512_mul_pd(s[v], by)),
            inv_res);
        const __m512d y = _mm512_mul_pd(
            _mm512_add_pd(_mm512_add_pd(py[v], _mm512_mul_pd(s[v], bx)), _mm512_mul_pd(c[v], by)),
            inv_res);
        const __mmask8 inside =
            _mm512_cmp_pd_mask(x, zero, _CMP_GE_OQ) & _mm512_cmp_pd_mask(y, zero, _CMP_GE_OQ) &
            _mm512_cmp_pd_mask(x, wd, _CMP_LT_OQ) & _mm512_cmp_pd_mask(y, hd, _CMP_LT_OQ);
        const __m512d xs = _mm512_maskz_mov_pd(inside, x);
        const __m512d ys = _mm512_mask_blend_pd(inside, hd, y);
        const __m256i idx = _mm256_add_epi32(_mm256_mullo_epi32(_mm512_cvttpd_epi32(ys), wi),
                                             _mm512_cvttpd_epi32(xs));
        const __m512d val = _mm512_cvtps_pd(_mm256_i32gather_ps(k.table, idx, 4));
        if constexpr (kProduct) {
          acc[v] = _mm512_add_pd(acc[v], val);
        } else {
          const __m512d pz = _mm512_add_pd(val, z_rand_term);
          acc[v] = _mm512_add_pd(acc[v], _mm512_mul_pd(_mm512_mul_pd(pz, pz), pz));
        }
      }
    }
    for (int v = 0; v < 2; ++v) _mm512_storeu_pd(out + b + 8 * v, acc[v]);
  }
}
#if !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif

}  // namespace

void LaserSensorModel::likelihoodFieldBlock(const MapPose* mp, double* out) const {
  const FieldKernel k{params_.product ? log_table_.data() : hit_table_.data(),
                      field_->width(),
                      field_->height(),
                      inv_res_,
                      params_.z_rand / range_max_,
                      end_x_.data(),
                      end_y_.data(),
                      end_x_.size(),
                      params_.product};
#if defined(FORMSIM_FIELD_AVX2)
  const bool avx512 = cpuFeatures().avx512f, avx2 = cpuFeatures().avx2;
  if (avx512) {
    if (k.product) {
      fieldAvx512<true>(k, mp, kBlock, out);
    } else {
      fieldAvx512<false>(k, mp, kBlock, out);
    }
  } else if (avx2) {
    if (k.product) {
      fieldAvx2<true>(k, mp, kBlock, out);
    } else {
      fieldAvx2<false>(k, mp, kBlock, out);
    }
  } else {
    fieldSse2(k, mp, kBlock, out);
  }
#elif defined(__SSE2__)
  fieldSse2(k, mp, kBlock, out);
#else
  for (int i = 0; i < kBlock; ++i) out[i] = likelihoodField(mp[i]);
  return;
#endif
  if (!k.product) {
    for (int i = 0; i < kBlock; ++i) out[i] = std::log(out[i]);
  }
}

double LaserSensorModel::beamModel(const Pose2& mp) const {
  const Vec2 lp = mp.position() + rotate(mount_.position(), mp.theta);
  const double lt = mp.theta + mount_.theta;
  const double c = std::cos(lt), s = std::sin(lt);
  const double k = 1.0 / (2.0 * params_.sigma_hit * params_.sigma_hit);
  double p = params_.product ? 0.0 : 1.0;
  for (const Beam& b : beams_) {
    const double dx = c * b.ca - s * b.sa, dy = s * b.ca + c * b.sa;
    const double expected = caster_->castMap(lp.x(), lp.y(), dx, dy, range_max_);
    const double z = b.range - expected;
    // Probabilistic Robotics (6.12): hit, short, max and random parts, weighted.
    double pz = params_.z_hit * std::exp(-z * z * k);
    if (z < 0.0) {
      pz += params_.z_short * params_.lambda_short * std::exp(-params_.lambda_short * b.range);
    }
    if (b.max) {
      pz += params_.z_max;
    } else {
      pz += params_.z_rand / range_max_;
    }
    p += params_.product ? std::log(std::max(pz, 1e-300)) : pz * pz * pz;
  }
  return params_.product ? p : std::log(p);
}

double LaserSensorModel::logLikelihood(const Pose2& pose) const {
  if (params_.type == LaserModelType::kBeam) {
    const Vec2 m = field_->toMap(pose.position());
    return beamModel({m.x(), m.y(), pose.theta - map_yaw_});
  }
  return likelihoodField(mapPose(pose));
}

void LaserSensorModel::logLikelihoods(std::span<const Particle> particles,
                                      std::span<double> out) const {
  logLikelihoods(particles, {}, {}, out);
}

void LaserSensorModel::logLikelihoods(std::span<const Particle> particles,
                                      std::span<const double> cos_theta,
                                      std::span<const double> sin_theta,
                                      std::span<double> out) const {
  const std::size_t n = particles.size();
  if (params_.type == LaserModelType::kBeam) {
    for (std::size_t i = 0; i < n; ++i) out[i] = logLikelihood(particles[i].pose);
    return;
  }
  // With an unturned map the map-frame heading is theta - 0 = theta, bit for bit, so the
  // given cos and sin are those mapPose would compute.
  const bool given = map_yaw_ == 0.0 && cos_theta.size() == n && sin_theta.size() == n;
  const auto pose = [&](std::size_t i) {
    if (!given) return mapPose(particles[i].pose);
    const Vec2 m = field_->toMap(particles[i].pose.position());
    return MapPose{m.x(), m.y(), cos_theta[i], sin_theta[i]};
  };
  // Blocks of kBlock particles share each beam's end point; the tail goes one by one.
  MapPose mp[kBlock];
  std::size_t i = 0;
  for (; i + kBlock <= n; i += kBlock) {
    for (int k = 0; k < kBlock; ++k) mp[k] = pose(i + k);
    likelihoodFieldBlock(mp, &out[i]);
  }
  // The tail: one more block, filled up with copies of the last pose whose results are dropped
  // (lanes do not interact).
  if (i < n) {
    double tail[kBlock];
    for (int k = 0; k < kBlock; ++k) mp[k] = pose(std::min(i + k, n - 1));
    likelihoodFieldBlock(mp, tail);
    std::copy(tail, tail + (n - i), &out[i]);
  }
}

double LaserSensorModel::averageExponent() const {
  if (!params_.product) return 1.0;
  std::size_t n = 0;
  for (const Beam& b : beams_) n += (params_.type == LaserModelType::kBeam || !b.max) ? 1 : 0;
  return n > 0 ? 1.0 / static_cast<double>(n) : 1.0;
}

}  // namespace formsim
