// What this machine's CPU offers beyond the build's baseline (x86-64: SSE2), for the few loops
// that pick wider instructions at run time. Each such loop gives the same bits on every
// machine (no FMA, the same products and sums), so this changes speed, never results.
#pragma once

namespace formsim {

struct CpuFeatures {
  bool avx2 = false;
  bool avx512f = false;
};

/// Asked of the CPU (and the OS, for the wide registers' state) once, at the first call.
const CpuFeatures& cpuFeatures();

}  // namespace formsim
