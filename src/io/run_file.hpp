// The run file: one scenario run as HDF5 (layout in docs/hdf5_layout.md).
#pragma once

#include <string>

#include "io/h5.hpp"
#include "sim/result.hpp"
#include "sim/spec.hpp"

namespace formsim {

/// Writes the run's datasets and metrics under `group` (the root of a run file, or a sweep's
/// /series/<index>).
void writeRunGroup(hid_t group, const RunResult& result, bool compress);

/// Writes `path` atomically: the data goes to a temporary name in the same folder, which is
/// renamed over `path` only when complete. Throws std::runtime_error if `path` exists and
/// `force` is false.
void writeRunFile(const std::string& path, const ScenarioSpec& spec, const RunResult& result,
                  bool force);

/// Refuses early (before simulating) when `path` exists and `force` is false.
void checkWritable(const std::string& path, bool force);

}  // namespace formsim
