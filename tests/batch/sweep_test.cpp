// Sweeps through the library: determinism across thread counts and shards, merge coverage,
// failures, interruption and resume, hash checks, series and the journal's torn-tail handling.
#include "batch/sweep.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "batch/merge.hpp"
#include "core/config_error.hpp"
#include "io/h5.hpp"
#include "io/journal.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;
const std::string kSmoke = std::string(FORMSIM_SOURCE_DIR) + "/experiments/smoke.yaml";

std::string out(const std::string& name) {
  const std::string p = testing::TempDir() + "/formsim_sweep_" + name + ".h5";
  fs::remove(p);
  fs::remove(p + ".journal");
  fs::remove_all(p + ".series.d");
  return p;
}

SweepOptions options(const std::string& output, std::size_t jobs = 2) {
  SweepOptions o;
  o.experiment_file = kSmoke;
  o.output = output;
  o.jobs = jobs;
  o.progress = false;
  return o;
}

void expectSameRuns(const std::string& a, const std::string& b) {
  const SweepTable ta = readSweepFile(a), tb = readSweepFile(b);
  EXPECT_EQ(ta.attrs.experiment_hash, tb.attrs.experiment_hash);
  ASSERT_EQ(ta.rows.size(), tb.rows.size());
  for (std::size_t i = 0; i < ta.rows.size(); ++i)
    EXPECT_TRUE(ta.rows[i].sameResult(tb.rows[i])) << "row " << i;
}

TEST(Sweep, WritesTheLayoutAndStatuses) {
  const std::string f = out("layout");
  const SweepSummary s = runSweep(options(f));
  EXPECT_EQ(s.total, 12u);
  EXPECT_EQ(s.done, 12u);
  EXPECT_FALSE(s.interrupted);
  EXPECT_FALSE(fs::exists(f + ".journal"));  // a complete sweep leaves only its output
  const SweepTable t = readSweepFile(f);
  ASSERT_EQ(t.rows.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(t.rows[i].index, i);
  EXPECT_EQ(t.attrs.run_count, 12u);
  EXPECT_TRUE(t.attrs.shard.empty());
  EXPECT_NE(t.attrs.base_scenario.find("eight_single"), std::string::npos);
  // speed 0.2 m/s for 4 s travels 0.8 m < 0.9: broken by the metric bound; the others are ok.
  EXPECT_EQ(t.rows[0].status, RunStatus::broken);
  EXPECT_NE(t.rows[0].message.find("solo/distance_travelled"), std::string::npos);
  EXPECT_EQ(t.rows[11].status, RunStatus::ok);
  EXPECT_EQ(t.rows[11].message, "");
  h5::Handle h = h5::openFile(f, false);
  EXPECT_TRUE(h5::exists(h, "/runs/params/robots.solo.controller.speed"));
  EXPECT_EQ(h5::readDoubles(h, "/runs/params/robots.solo.controller.speed")[4], 0.25);
  EXPECT_EQ(h5::readStringAttr(h, "kind"), "sweep");
}

TEST(Sweep, ARowEqualsTheSingleRunOfItsScenario) {
  const std::string f = out("single");
  runSweep(options(f));
  const SweepTable t = readSweepFile(f);
  ControllerRegistry registry = builtinControllers();
  const Experiment x = loadExperiment(kSmoke, {}, registry);
  LoadOptions lo;
  lo.overrides = x.overrides(x.point(7).combination);
  lo.seed = x.point(7).seed;
  const RunResult r = runScenario(loadScenario(x.base_file, lo, registry), registry);
  for (const auto& [k, v] : r.robots[0].metrics)
    EXPECT_EQ(t.rows[7].metrics.at("solo/" + k), v) << k;
  // The row knows how long the run was simulated (cost per robot-tick needs it).
  EXPECT_EQ(t.rows[7].ticks, r.ticks);
  EXPECT_GT(r.ticks, 0u);
}

TEST(Sweep, IdenticalWithOneAndTwoThreads) {
  const std::string a = out("j1"), b = out("j2");
  runSweep(options(a, 1));
  runSweep(options(b, 2));
  expectSameRuns(a, b);
}

TEST(Sweep, ShardsMergeIntoTheUnshardedSweep) {
  const std::string whole = out("whole");
  runSweep(options(whole));
  std::vector<std::string> parts;
  for (std::size_t k = 1; k <= 3; ++k) {
    parts.push_back(out("shard" + std::to_string(k)));
    SweepOptions o = options(parts.back(), 1);
    o.shard_k = k;
    o.shard_n = 3;
    const SweepSummary s = runSweep(o);
    EXPECT_EQ(s.total, 4u);
    const SweepTable t = readSweepFile(parts.back());
    EXPECT_EQ(t.attrs.shard, std::to_string(k) + "/3");
    for (const RunRow& r : t.rows) EXPECT_EQ(r.index % 3, k - 1);
  }
  const std::string merged = out("merged");
  // The write is announced once, after every part was read and checked, before the output
  // exists (the CLI defers signals from there).
  int announced = 0;
  mergeSweepFiles({parts[2], parts[0], parts[1]}, merged, false, [&] {
    ++announced;
    EXPECT_FALSE(fs::exists(merged));
  });
  EXPECT_EQ(announced, 1);
  expectSameRuns(whole, merged);
  EXPECT_TRUE(readSweepFile(merged).attrs.shard.empty());

  // Missing and duplicated runs are named.
  try {
    mergeSweepFiles({parts[0], parts[1]}, out("missing"), false, [] { ADD_FAILURE(); });
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("missing runs 2, 5, 8, 11"), std::string::npos)
        << e.what();
  }
  try {
    mergeSweepFiles({parts[0], parts[1], parts[2], parts[0]}, out("dup"), false);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("duplicated runs 0, 3, 6, 9"), std::string::npos)
        << e.what();
  }
}

TEST(Sweep, AFailingRunIsRecordedAndTheSweepGoesOn) {
  const std::string f = out("fail");
  SweepOptions o = options(f);
  o.before_run = [](const RunPoint& p) {
    if (p.index == 5) throw std::runtime_error("injected failure");
  };
  const SweepSummary s = runSweep(o);
  EXPECT_EQ(s.failed, 1u);
  EXPECT_EQ(s.done, 12u);
  const SweepTable t = readSweepFile(f);
  EXPECT_EQ(t.rows[5].status, RunStatus::failed);
  EXPECT_EQ(t.rows[5].message, "injected failure");
  EXPECT_TRUE(std::isnan(t.rows[5].metrics.at("solo/collisions")));
  EXPECT_NE(t.rows[6].status, RunStatus::failed);
}

TEST(Sweep, NanMetricsFailTheRun) {
  RunResult r;
  r.end_reason = EndReason::finished;
  r.robots.push_back({});
  r.robots[0].name = "solo";
  r.robots[0].metrics["tracking_error_rms"] = NAN;
  RunRow row;
  classifyRun({}, r, false, row);
  EXPECT_EQ(row.status, RunStatus::failed);
  EXPECT_EQ(row.message, "NaN metric: solo/tracking_error_rms");
  r.robots[0].metrics["tracking_error_rms"] = 0.1;
  r.robots[0].metrics["collisions"] = 2;
  BreakCriteria c;
  c.collision = true;
  c.never_finished = true;
  classifyRun(c, r, false, row);
  EXPECT_EQ(row.status, RunStatus::broken);
  EXPECT_EQ(row.message, "collision: solo (2)");
}

// Each broken run names its cause: a run the duration ended is "stalled" when its leader
// finished and its follower did not, "never finished" when nobody did; a bound names its own.
TEST(Sweep, BrokenRunsNameTheirCause) {
  RunResult r;
  r.end_reason = EndReason::duration;
  r.robots.resize(2);
  r.robots[0].name = "leader";
  r.robots[1].name = "follower";
  BreakCriteria c;
  c.never_finished = true;
  MetricBound lost;
  lost.robot = "follower";
  lost.metric = "formation_error_mean";
  lost.above = 1.5;
  lost.cause = BreakCause::lost_formation;
  c.bounds.push_back(lost);
  // A follower that never formed has NaN steady metrics by definition: broken, not failed.
  for (const char* k : {"distance_error_rms_steady", "min_separation_steady", "time_to_formation"})
    r.robots[1].metrics[k] = NAN;
  RunRow row;
  row.metrics["follower/formation_error_mean"] = 2.0;
  classifyRun(c, r, false, row);
  EXPECT_EQ(row.status, RunStatus::broken) << row.message;
  EXPECT_EQ(row.cause(), BreakCause::never_finished) << row.message;
  EXPECT_NE(row.message.find("lost_formation: follower/formation_error_mean 2 above 1.5"),
            std::string::npos)
      << row.message;
  r.robots[0].number_attrs["finish_time"] = 61.25;
  classifyRun(c, r, false, row);
  EXPECT_EQ(row.cause(), BreakCause::stalled_at_track_end) << row.message;
  EXPECT_NE(row.message.find("follower did not finish (leader at 61.25 s)"), std::string::npos)
      << row.message;
  // A robot whose AMCL never localized names that, before the stall it explains.
  c.never_localized = true;
  r.robots[1].metrics["time_to_localize"] = std::numeric_limits<double>::infinity();
  r.robots[0].metrics["time_to_localize"] = 0.4;
  classifyRun(c, r, false, row);
  EXPECT_EQ(row.cause(), BreakCause::never_localized) << row.message;
  EXPECT_NE(row.message.find("never_localized: follower"), std::string::npos) << row.message;
  EXPECT_EQ(row.message.find("never_localized: leader"), std::string::npos) << row.message;
  c.never_localized = false;
  r.end_reason = EndReason::finished;
  classifyRun(c, r, false, row);
  EXPECT_EQ(row.cause(), BreakCause::lost_formation) << row.message;
}

TEST(Sweep, StopWritesAValidFileAndResumeCompletesIt) {
  const std::string ref = out("ref"), f = out("stopped");
  runSweep(options(ref));
  std::atomic<bool> stop{false};
  SweepOptions o = options(f, 1);
  o.stop = &stop;
  o.before_run = [&](const RunPoint& p) {
    if (p.index == 4) stop = true;
  };
  const SweepSummary s = runSweep(o);
  EXPECT_TRUE(s.interrupted);
  EXPECT_LT(s.done, 12u);
  EXPECT_EQ(readSweepFile(f).rows.size(), s.done);
  EXPECT_TRUE(fs::exists(f + ".journal"));
  // Without --resume the existing output is refused.
  EXPECT_THROW(runSweep(options(f)), std::runtime_error);
  SweepOptions r = options(f);
  r.resume = true;
  const SweepSummary s2 = runSweep(r);
  EXPECT_EQ(s2.resumed, s.done);
  EXPECT_EQ(s2.done, 12u);
  expectSameRuns(ref, f);
}

TEST(Sweep, AnotherExperimentIsRefusedWithoutForce) {
  const std::string f = out("hash");
  runSweep(options(f));
  SweepOptions o = options(f);
  o.resume = true;
  o.experiment.sets = {"duration=3"};
  try {
    runSweep(o);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("another experiment"), std::string::npos) << e.what();
  }
  o.force = true;
  EXPECT_EQ(runSweep(o).done, 12u);
}

// Two sweeps started on the same new output: the one that claims it second (its journal, or
// the finished output, appeared after its plan) stops at once and leaves the other's files alone.
TEST(Sweep, ASecondSweepOnTheSameNewOutputLeavesTheFirstAlone) {
  const std::string f = out("race_journal");
  SweepOptions o = options(f);
  const std::string other = "FSJOURNAL\t1\tfirst sweep's header\n";
  o.files_next = [&] { std::ofstream(f + ".journal") << other; };
  try {
    runSweep(o);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("another formsim sweep"), std::string::npos) << e.what();
  }
  std::ifstream in(f + ".journal");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), other);
  EXPECT_FALSE(fs::exists(f));

  const std::string g = out("race_output");
  const std::string finished = out("race_finished");
  runSweep(options(finished));
  SweepOptions p = options(g);
  p.files_next = [&] { fs::copy_file(finished, g); };
  try {
    runSweep(p);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("another formsim sweep"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(g + ".journal"));
  expectSameRuns(g, finished);
}

TEST(Sweep, SeriesAreStoredPerRun) {
  const std::string f = out("series");
  SweepOptions o = options(f);
  o.series = true;
  runSweep(o);
  h5::Handle h = h5::openFile(f, false);
  EXPECT_EQ(h5::readDoubles(h, "/series/11/time").size(), 400u);
  EXPECT_TRUE(h5::exists(h, "/series/0/robots/solo/truth"));
  EXPECT_FALSE(fs::exists(f + ".series.d"));
}

TEST(Sweep, StoppedAndResumedWithSeriesHasEverySeries) {
  const std::string ref = out("series_ref"), f = out("series_stopped");
  SweepOptions whole = options(ref);
  whole.series = true;
  runSweep(whole);
  std::atomic<bool> stop{false};
  SweepOptions o = options(f, 1);
  o.series = true;
  o.stop = &stop;
  o.checkpoint_seconds = 1e-9;  // the output is rewritten (series copied from itself) each time
  o.before_run = [&](const RunPoint& p) {
    if (p.index == 6) stop = true;
  };
  const SweepSummary s = runSweep(o);
  ASSERT_TRUE(s.interrupted);
  EXPECT_TRUE(fs::is_directory(f + ".series.d"));  // kept for the resume
  SweepOptions r = o;
  r.resume = true;
  r.stop = nullptr;
  r.before_run = nullptr;
  r.jobs = 2;
  EXPECT_EQ(runSweep(r).done, 12u);
  expectSameRuns(ref, f);
  const SweepTable t = readSweepFile(f);
  EXPECT_EQ(t.series.size(), 12u);
  h5::Handle a = h5::openFile(ref, false), b = h5::openFile(f, false);
  for (const auto& [i, where] : t.series)
    EXPECT_EQ(h5::readDoubles(a, "/series/" + std::to_string(i) + "/robots/solo/truth"),
              h5::readDoubles(b, where.object + "/robots/solo/truth"))
        << i;
  EXPECT_FALSE(fs::exists(f + ".series.d"));
}

// Runs load their combinations when they start, from the base parsed before the first run: a
// base file removed once the sweep has started changes nothing.
TEST(Sweep, RunsLoadFromTheParsedBaseNotTheFile) {
  const std::string dir = testing::TempDir() + "/formsim_sweep_parsed_base";
  fs::create_directories(dir);
  const std::string base = dir + "/base.yaml", experiment = dir + "/x.yaml";
  fs::copy_file(std::string(FORMSIM_SOURCE_DIR) + "/scenarios/eight_single.yaml", base,
                fs::copy_options::overwrite_existing);
  std::ifstream in(kSmoke);
  std::ofstream x(experiment);
  for (std::string line; std::getline(in, line);)
    x << (line.rfind("base:", 0) == 0 ? "base: base.yaml" : line) << "\n";
  x.close();
  const std::string a = out("parsed_base_a"), b = out("parsed_base_b");
  SweepOptions o = options(a);
  o.experiment_file = experiment;
  runSweep(o);
  o.output = b;
  o.files_next = [&] { fs::remove(base); };
  const SweepSummary s = runSweep(o);
  EXPECT_FALSE(fs::exists(base));
  EXPECT_EQ(s.failed, 0u);
  expectSameRuns(a, b);
  fs::remove_all(dir);
}

TEST(Journal, ATornTailIsDroppedAndEverythingBeforeItKept) {
  const std::string path = testing::TempDir() + "/formsim_journal_test";
  {
    Journal j = Journal::create(path, {"0123456789abcdef", "1/1", 3});
    RunRow r;
    r.index = 1;
    r.seed = 2;
    r.status = RunStatus::broken;
    r.message = "tab\there, 100%\nnewline";
    r.metrics["a/b"] = 0.1;
    r.metrics["a/c"] = NAN;
    r.wall_time = 1.5;
    j.append(r);
  }
  std::ofstream(path, std::ios::app) << "run\t2\t3\tok\t0x1p+0\t\t0";  // torn: no checksum, no \n
  const JournalContents c = readJournal(path);
  ASSERT_TRUE(c.has_header);
  EXPECT_EQ(c.header.run_count, 3u);
  ASSERT_EQ(c.rows.size(), 1u);
  EXPECT_EQ(c.rows[0].message, "tab\there, 100%\nnewline");
  EXPECT_EQ(c.rows[0].metrics.at("a/b"), 0.1);
  EXPECT_TRUE(std::isnan(c.rows[0].metrics.at("a/c")));
  EXPECT_EQ(c.dropped_lines, 1u);
  EXPECT_LT(c.valid_bytes, fs::file_size(path));
}

}  // namespace
}  // namespace formsim
