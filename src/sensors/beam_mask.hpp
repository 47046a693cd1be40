// Which of a scanner's beams pass near a point: the laser's test for the beams that can hit
// another robot, on all of a scanner's beams at once. Every way of computing it takes the same
// products and sum per beam and compares the same way, so each gives the same bits: which one
// a machine runs changes how fast a scan is, never what it reads.
#pragma once

#include <cstdint>

namespace formsim {

/// The widest beam count a mask holds.
inline constexpr int kBeamMaskBits = 64;
/// Beam arrays hand beamMask this many readable entries past the last beam: the vector loops
/// read whole lanes (and drop the bits past the last beam).
inline constexpr int kBeamMaskPadding = 3;

/// Bit i: rx * dir_x[i] + ry * dir_y[i] >= threshold, for i < n <= kBeamMaskBits; the widest
/// instructions this machine has (AVX2, else SSE2, else one beam at a time).
std::uint64_t beamMask(const double* dir_x, const double* dir_y, int n, double rx, double ry,
                       double threshold);

/// The ways beamMask may take, for the tests that hold them to the same bits.
enum class BeamMaskIsa { kScalar, kSse2, kAvx2 };
/// Whether this build and this machine can run `isa`.
bool beamMaskIsaAvailable(BeamMaskIsa isa);
/// beamMask the way `isa` takes it (available, per beamMaskIsaAvailable).
std::uint64_t beamMaskWith(BeamMaskIsa isa, const double* dir_x, const double* dir_y, int n,
                           double rx, double ry, double threshold);

}  // namespace formsim
