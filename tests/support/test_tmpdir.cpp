// Every formsim test binary links this: gtest's TempDir() reads TEST_TMPDIR and falls back to
// /tmp, so a test binary run by hand (not through ctest, which sets it) would leave fixed names
// such as formsim_sweep_*.h5 in /tmp, shared with every other checkout. Default it to this build
// tree's test_tmp/ before any test runs; an explicit TEST_TMPDIR still wins.
#include <cstdlib>
#include <filesystem>

namespace {
const bool kTestTmpdirSet = [] {
  const char* dir = FORMSIM_BINARY_DIR "/test_tmp/";
  std::filesystem::create_directories(dir);
  return ::setenv("TEST_TMPDIR", dir, /*overwrite=*/0) == 0;
}();
}  // namespace
