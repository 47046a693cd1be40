// One bad run fails that run only: a run that throws, aborts (as Box2D's b2Assert does), runs
// over its time limit or its memory limit is recorded `failed` with its message while the
// other runs come out exactly as in a clean sweep; --resume keeps failed runs unless
// --retry-failed. The bad run is chosen with SweepOptions::before_run, which runs in the run's
// own process under --isolate.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "batch/sweep.hpp"
#include "io/sweep_file.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;
const std::string kSmoke = std::string(FORMSIM_SOURCE_DIR) + "/experiments/smoke.yaml";

// A fresh folder per test and process, removed afterwards.
class Isolation : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) /
           ("formsim_isolation_" + std::to_string(::getpid()) + "_" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string out(const std::string& name) const { return (dir_ / (name + ".h5")).string(); }
  SweepOptions options(const std::string& output) const {
    SweepOptions o;
    o.experiment_file = kSmoke;
    o.output = output;
    o.jobs = 2;
    o.progress = false;
    return o;
  }
  // Every row but `bad` equals the clean sweep's.
  void expectOthersClean(const SweepTable& t, std::size_t bad) {
    if (clean_.rows.empty()) {
      const std::string f = out("clean");
      runSweep(options(f));
      clean_ = readSweepFile(f);
    }
    ASSERT_EQ(t.rows.size(), clean_.rows.size());
    for (std::size_t i = 0; i < t.rows.size(); ++i)
      if (i != bad) {
        EXPECT_TRUE(t.rows[i].sameResult(clean_.rows[i])) << "row " << i;
      }
  }

  fs::path dir_;
  SweepTable clean_;
};

TEST_F(Isolation, AnAbortFailsThatRunOnly) {
  const std::string f = out("abort");
  SweepOptions o = options(f);
  o.isolate = true;
  o.before_run = [](const RunPoint& p) {
    if (p.index == 5) {
      std::fputs("b2_world.cpp:123: injected assertion failed\n", stderr);
      std::abort();
    }
  };
  const SweepSummary s = runSweep(o);
  EXPECT_EQ(s.done, 12u);
  EXPECT_EQ(s.failed, 1u);
  const SweepTable t = readSweepFile(f);
  EXPECT_EQ(t.rows[5].status, RunStatus::failed);
  EXPECT_NE(t.rows[5].message.find("signal 6"), std::string::npos) << t.rows[5].message;
  EXPECT_NE(t.rows[5].message.find("injected assertion failed"), std::string::npos)
      << t.rows[5].message;
  EXPECT_TRUE(std::isnan(t.rows[5].metrics.at("solo/collisions")));
  expectOthersClean(t, 5);
}

TEST_F(Isolation, AThrowInAChildIsRecordedWithItsMessage) {
  const std::string f = out("throw");
  SweepOptions o = options(f);
  o.isolate = true;
  o.before_run = [](const RunPoint& p) {
    if (p.index == 2) throw std::runtime_error("injected failure\nsecond line");
  };
  runSweep(o);
  const SweepTable t = readSweepFile(f);
  EXPECT_EQ(t.rows[2].status, RunStatus::failed);
  EXPECT_EQ(t.rows[2].message, "injected failure\nsecond line");
  expectOthersClean(t, 2);
}

TEST_F(Isolation, ATimeLimitFailsThatRunOnly) {
  for (const bool isolate : {false, true}) {
    const std::string f = out(isolate ? "time_isolated" : "time_threads");
    SweepOptions o = options(f);
    o.isolate = isolate;
    o.time_limit = 0.5;
    o.before_run = [isolate](const RunPoint& p) {
      if (p.index == 3) std::this_thread::sleep_for(std::chrono::seconds(isolate ? 30 : 1));
    };
    const auto t0 = std::chrono::steady_clock::now();
    const SweepSummary s = runSweep(o);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
    EXPECT_EQ(s.failed, 1u) << "isolate " << isolate;
    const SweepTable t = readSweepFile(f);
    EXPECT_EQ(t.rows[3].status, RunStatus::failed);
    EXPECT_NE(t.rows[3].message.find("time limit: over 0.5 s"), std::string::npos)
        << t.rows[3].message;
    expectOthersClean(t, 3);
  }
}

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
// (An address limit cannot be tested under the sanitizers: they reserve terabytes of shadow.)
TEST_F(Isolation, AMemoryLimitFailsThatRunOnly) {
  const std::string f = out("memory");
  SweepOptions o = options(f);
  o.isolate = true;
  o.memory_limit_mb = 1024;
  o.before_run = [](const RunPoint& p) {
    if (p.index == 7) {
      std::vector<char> big(std::size_t{4} << 30, 1);
      if (big[12345] != 1) std::abort();
    }
  };
  runSweep(o);
  const SweepTable t = readSweepFile(f);
  EXPECT_EQ(t.rows[7].status, RunStatus::failed);
  EXPECT_NE(t.rows[7].message.find("memory limit of 1024 MB"), std::string::npos)
      << t.rows[7].message;
  expectOthersClean(t, 7);
}
#endif

TEST_F(Isolation, ResumeKeepsFailedRunsUnlessRetryFailed) {
  const std::string f = out("retry");
  SweepOptions o = options(f);
  o.before_run = [](const RunPoint& p) {
    if (p.index == 4) throw std::runtime_error("injected failure");
  };
  runSweep(o);
  SweepOptions again = options(f);
  again.resume = true;
  SweepSummary s = runSweep(again);
  EXPECT_EQ(s.resumed, 12u);
  EXPECT_EQ(s.failed, 1u);
  EXPECT_EQ(readSweepFile(f).rows[4].status, RunStatus::failed);
  again.retry_failed = true;
  s = runSweep(again);
  EXPECT_EQ(s.resumed, 11u);
  EXPECT_EQ(s.failed, 0u);
  const SweepTable t = readSweepFile(f);
  EXPECT_NE(t.rows[4].status, RunStatus::failed);
  expectOthersClean(t, 12);
}

}  // namespace
}  // namespace formsim
