// The per-test temporary folder (test_tmpdir.cpp): each test writes into a folder of its own,
// removed when the test passes and kept when it fails. The parent tests run the child tests in a
// separate process of this binary, so that they can look at the folder after the child's end.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {
namespace fs = std::filesystem;

// Runs one test of this binary in a child whose TEST_TMPDIR is `base`; returns its exit status.
int runChild(const std::string& filter, const fs::path& base, bool fail) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("TEST_TMPDIR", (base.string() + "/").c_str(), 1);
    if (fail) ::setenv("FORMSIM_TMPDIR_CHILD_FAILS", "1", 1);
    const std::string arg = "--gtest_filter=" + filter;
    ::execl("/proc/self/exe", "tmpdir_child", arg.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(TmpdirChild, WritesAFile) {
  const fs::path dir = testing::TempDir();
  // The folder is this test's own and starts empty.
  EXPECT_NE(dir.string().find("TmpdirChild.WritesAFile." + std::to_string(::getpid())),
            std::string::npos)
      << dir;
  ASSERT_TRUE(fs::is_directory(dir));
  EXPECT_EQ(entries(dir), 0);
  std::ofstream(dir / "result.h5") << "x";
  ASSERT_TRUE(fs::exists(dir / "result.h5"));
  if (std::getenv("FORMSIM_TMPDIR_CHILD_FAILS") != nullptr) ADD_FAILURE() << "as asked";
}

TEST(TmpdirSupport, OwnFolderPerTest) {
  const fs::path dir = testing::TempDir();
  EXPECT_NE(dir.string().find("TmpdirSupport.OwnFolderPerTest."), std::string::npos) << dir;
  // A folder of its own below the base (the build tree's test_tmp/ unless TEST_TMPDIR says
  // otherwise; the build tree may itself lie under /tmp), never the shared /tmp itself.
  EXPECT_NE(fs::weakly_canonical(dir), fs::path("/tmp")) << dir;
  EXPECT_EQ(entries(dir), 0);
}

TEST(TmpdirSupport, PassingTestLeavesNothing) {
  const fs::path base = testing::TempDir();
  ASSERT_EQ(runChild("TmpdirChild.WritesAFile", base, /*fail=*/false), 0);
  EXPECT_EQ(entries(base), 0) << "the child's folder was not removed";
}

TEST(TmpdirSupport, FailingTestKeepsItsFiles) {
  const fs::path base = testing::TempDir();
  ASSERT_NE(runChild("TmpdirChild.WritesAFile", base, /*fail=*/true), 0);
  ASSERT_EQ(entries(base), 1);
  const fs::path kept = fs::directory_iterator(base)->path();
  EXPECT_TRUE(fs::exists(kept / "result.h5"));
}
}  // namespace
