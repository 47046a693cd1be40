#include "sensors/beam_mask.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace formsim {
namespace {

// Every way beamMask can take gives the bits of the plain expression, ties included: a
// threshold equal to a beam's projection (rounded as the scalar sum rounds it) keeps that beam.
// A lane that fused the product and the sum, or compared strictly, would lose some of them.
TEST(BeamMask, EveryInstructionSetGivesThePlainExpressionsBits) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), far(-30.0, 30.0);
  const BeamMaskIsa isas[] = {BeamMaskIsa::kScalar, BeamMaskIsa::kSse2, BeamMaskIsa::kAvx2};
  int compared = 0, ties_kept = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int n = 1 + trial % kBeamMaskBits;
    std::vector<double> dx(static_cast<std::size_t>(n + kBeamMaskPadding), 0.0),
        dy(static_cast<std::size_t>(n + kBeamMaskPadding), 0.0);
    for (int i = 0; i < n; ++i) {
      const double a = 3.2 * unit(rng);
      dx[static_cast<std::size_t>(i)] = std::cos(a);
      dy[static_cast<std::size_t>(i)] = std::sin(a);
    }
    const double rx = far(rng), ry = far(rng);
    const int tie = static_cast<int>(rng() % static_cast<std::uint64_t>(n));
    const double threshold =
        trial % 2 ? rx * dx[static_cast<std::size_t>(tie)] + ry * dy[static_cast<std::size_t>(tie)]
                  : std::abs(far(rng)) + 1e-3;
    std::uint64_t want = 0;
    for (int i = 0; i < n; ++i)
      want |= static_cast<std::uint64_t>(rx * dx[static_cast<std::size_t>(i)] +
                                             ry * dy[static_cast<std::size_t>(i)] >=
                                         threshold)
              << i;
    if (trial % 2 && threshold > 0.0) {
      ASSERT_TRUE(want >> tie & 1u);
      ++ties_kept;
    }
    EXPECT_EQ(beamMask(dx.data(), dy.data(), n, rx, ry, threshold), want) << "trial " << trial;
    for (const BeamMaskIsa isa : isas) {
      if (!beamMaskIsaAvailable(isa)) continue;
      ASSERT_EQ(beamMaskWith(isa, dx.data(), dy.data(), n, rx, ry, threshold), want)
          << "isa " << static_cast<int>(isa) << " trial " << trial << " beams " << n;
      ++compared;
    }
  }
  EXPECT_GT(ties_kept, 4000);
  EXPECT_GE(compared, 40000);  // the scalar loop and SSE2 at least, on x86-64
}

}  // namespace
}  // namespace formsim
