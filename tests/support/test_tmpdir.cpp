// Every formsim test binary links this. Each test gets a folder of its own: for the test's
// duration TEST_TMPDIR names a fresh, empty <base>/<Suite>.<Test>.<pid>/, and gtest's TempDir(),
// which every test writes under, reads TEST_TMPDIR on each call. So two test runs at once (two
// checkouts, ctest -j, a binary run by hand beside ctest) never share a file even where tests use
// fixed names, and a passing test leaves nothing behind. A failed test's folder is kept and its
// path printed: its files are what one wants to look at.
//
// <base> is TEST_TMPDIR as the binary was started with (ctest sets the build tree's test_tmp/),
// or this build tree's test_tmp/ for a binary run by hand, never the shared /tmp.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace {
namespace fs = std::filesystem;

class PerTestTmpdir : public testing::EmptyTestEventListener {
 public:
  PerTestTmpdir() {
    const char* given = std::getenv("TEST_TMPDIR");
    base_ = (given != nullptr && *given != '\0') ? fs::path(given)
                                                 : fs::path(FORMSIM_BINARY_DIR) / "test_tmp";
    std::error_code ec;
    fs::create_directories(base_, ec);
    setTmpdir(base_);
  }

  void OnTestStart(const testing::TestInfo& info) override {
    std::string leaf =
        std::string(info.test_suite_name()) + "." + info.name() + "." + std::to_string(::getpid());
    // Parameterised names hold '/', which must not make sub-folders.
    for (char& c : leaf) {
      if (c == '/') c = '_';
    }
    current_ = base_ / leaf;
    std::error_code ec;
    fs::remove_all(current_, ec);  // a leftover of a crashed run with a recycled pid
    fs::create_directories(current_, ec);
    if (ec) {
      std::fprintf(stderr, "test_tmpdir: cannot make %s: %s\n", current_.c_str(),
                   ec.message().c_str());
      std::abort();
    }
    setTmpdir(current_);
  }

  void OnTestEnd(const testing::TestInfo& info) override {
    setTmpdir(base_);
    if (current_.empty()) return;
    if (info.result() != nullptr && info.result()->Failed()) {
      std::fprintf(stderr, "test_tmpdir: kept %s (the test failed)\n", current_.c_str());
    } else {
      std::error_code ec;
      fs::remove_all(current_, ec);
    }
    current_.clear();
  }

 private:
  static void setTmpdir(const fs::path& dir) {
    ::setenv("TEST_TMPDIR", (dir.string() + "/").c_str(), /*overwrite=*/1);
  }

  fs::path base_;
  fs::path current_;
};

// Registered before main (gtest_main's InitGoogleTest keeps appended listeners).
const bool kRegistered = [] {
  testing::UnitTest::GetInstance()->listeners().Append(new PerTestTmpdir);
  return true;
}();
}  // namespace
