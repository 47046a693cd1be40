#include "sensors/beam_mask.hpp"

#include "core/cpu_features.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace formsim {
namespace {

// The lanes past the last beam hold zero directions, whose 0 a threshold of 0 or below keeps.
std::uint64_t firstBits(int n) { return n >= 64 ? ~0ull : (1ull << n) - 1; }

std::uint64_t scalarMask(const double* dx, const double* dy, int n, double rx, double ry,
                         double t) {
  std::uint64_t near = 0;
  for (int i = 0; i < n; ++i) near |= static_cast<std::uint64_t>(rx * dx[i] + ry * dy[i] >= t) << i;
  return near;
}

#if defined(__x86_64__)
// x86-64 always has SSE2: two beams per instruction.
std::uint64_t sse2Mask(const double* dx, const double* dy, int n, double rx, double ry, double t) {
  const __m128d x = _mm_set1_pd(rx), y = _mm_set1_pd(ry), th = _mm_set1_pd(t);
  std::uint64_t near = 0;
  for (int i = 0; i < n; i += 2) {
    const __m128d along =
        _mm_add_pd(_mm_mul_pd(x, _mm_loadu_pd(dx + i)), _mm_mul_pd(y, _mm_loadu_pd(dy + i)));
    near |= static_cast<std::uint64_t>(_mm_movemask_pd(_mm_cmpge_pd(along, th))) << i;
  }
  return near & firstBits(n);
}

// Four beams per instruction. The build keeps products and sums apart (-ffp-contract=off, and
// no FMA is enabled here), so each lane rounds as the scalar expression does.
[[gnu::target("avx2")]] std::uint64_t avx2Mask(const double* dx, const double* dy, int n, double rx,
                                               double ry, double t) {
  const __m256d x = _mm256_set1_pd(rx), y = _mm256_set1_pd(ry), th = _mm256_set1_pd(t);
  std::uint64_t near = 0;
  for (int i = 0; i < n; i += 4) {
    const __m256d along = _mm256_add_pd(_mm256_mul_pd(x, _mm256_loadu_pd(dx + i)),
                                        _mm256_mul_pd(y, _mm256_loadu_pd(dy + i)));
    near |= static_cast<std::uint64_t>(_mm256_movemask_pd(_mm256_cmp_pd(along, th, _CMP_GE_OQ)))
            << i;
  }
  return near & firstBits(n);
}

// Read once: beamMask runs for every body a scan sees.
const bool kAvx2 = cpuFeatures().avx2;
#endif

}  // namespace

bool beamMaskIsaAvailable(BeamMaskIsa isa) {
  switch (isa) {
    case BeamMaskIsa::kScalar:
      return true;
#if defined(__x86_64__)
    case BeamMaskIsa::kSse2:
      return true;
    case BeamMaskIsa::kAvx2:
      return cpuFeatures().avx2;
#else
    default:
      return false;
#endif
  }
  return false;
}

std::uint64_t beamMaskWith(BeamMaskIsa isa, const double* dx, const double* dy, int n, double rx,
                           double ry, double t) {
#if defined(__x86_64__)
  if (isa == BeamMaskIsa::kAvx2) return avx2Mask(dx, dy, n, rx, ry, t);
  if (isa == BeamMaskIsa::kSse2) return sse2Mask(dx, dy, n, rx, ry, t);
#endif
  return scalarMask(dx, dy, n, rx, ry, t);
}

std::uint64_t beamMask(const double* dx, const double* dy, int n, double rx, double ry, double t) {
#if defined(__x86_64__)
  return kAvx2 ? avx2Mask(dx, dy, n, rx, ry, t) : sse2Mask(dx, dy, n, rx, ry, t);
#else
  return scalarMask(dx, dy, n, rx, ry, t);
#endif
}

}  // namespace formsim
