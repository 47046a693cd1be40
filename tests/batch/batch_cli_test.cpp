// The formsim binary end to end: killed with SIGKILL mid-sweep and resumed, stopped with
// SIGINT, refusing to clobber, and the info/export/merge front ends.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "io/h5.hpp"
#include "io/sweep_file.hpp"
#include "support/run_cli.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;
const std::string kCli = FORMSIM_CLI;
const std::string kSmoke = std::string(FORMSIM_SOURCE_DIR) + "/experiments/smoke.yaml";
// Long enough (48 runs of 10 simulated seconds, one thread) to be caught in the middle.
const std::vector<std::string> kLong = {"--seeds", "8", "--set", "duration=10", "-j", "1"};

using Result = testing_support::CliResult;
Result run(const std::string& args) { return testing_support::runCli(args); }

std::string out(const std::string& name) {
  const std::string p = testing::TempDir() + "/formsim_bcli_" + name;
  fs::remove(p);
  fs::remove(p + ".journal");
  return p;
}

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args) s += " " + a;
  return s;
}

pid_t spawn(std::vector<std::string> args) {
  args.insert(args.begin(), kCli);
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* null = std::fopen("/dev/null", "w");
    dup2(fileno(null), 1);
    dup2(fileno(null), 2);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(kCli.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

std::size_t journalLines(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// Waits until the journal holds `records` finished runs (plus its header line).
bool waitForRecords(const std::string& journal, std::size_t records) {
  for (int i = 0; i < 20000; ++i) {
    if (journalLines(journal) >= records + 1) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

void expectSameRuns(const std::string& a, const std::string& b) {
  const SweepTable ta = readSweepFile(a), tb = readSweepFile(b);
  ASSERT_EQ(ta.rows.size(), tb.rows.size());
  for (std::size_t i = 0; i < ta.rows.size(); ++i)
    EXPECT_TRUE(ta.rows[i].sameResult(tb.rows[i])) << "row " << i;
}

TEST(BatchCli, SigkillThenResumeEqualsAnUninterruptedSweep) {
  const std::string ref = out("ref.h5"), f = out("killed.h5");
  ASSERT_EQ(run("sweep " + kSmoke + " -o " + ref + " -q" + joined(kLong)).code, 0);
  std::vector<std::string> args = {"sweep", kSmoke, "-o", f, "-q"};
  args.insert(args.end(), kLong.begin(), kLong.end());
  const pid_t pid = spawn(args);
  ASSERT_TRUE(waitForRecords(f + ".journal", 5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  // Killed mid-way: the journal holds some runs but not all.
  ASSERT_LT(journalLines(f + ".journal"), 49u);
  const Result r = run("sweep " + kSmoke + " -o " + f + " -q --resume" + joined(kLong));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("48/48 runs"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("(0 resumed)"), std::string::npos) << r.out;
  expectSameRuns(ref, f);
}

TEST(BatchCli, SigintWritesAValidFileAndExits130) {
  const std::string f = out("int.h5");
  std::vector<std::string> args = {"sweep", kSmoke, "-o", f, "-q"};
  args.insert(args.end(), kLong.begin(), kLong.end());
  const pid_t pid = spawn(args);
  ASSERT_TRUE(waitForRecords(f + ".journal", 3));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const SweepTable t = readSweepFile(f);
  EXPECT_GE(t.rows.size(), 3u);
  EXPECT_LT(t.rows.size(), 48u);
  for (std::size_t i = 1; i < t.rows.size(); ++i) EXPECT_LT(t.rows[i - 1].index, t.rows[i].index);
  const Result info = run("info " + f);
  EXPECT_NE(info.out.find("incomplete"), std::string::npos) << info.out;
}

// SIGTERM while an experiment of 90,000 swept values is still being checked (one load per
// value, about a minute): formsim stops at once with 143 and has written nothing. One axis: a
// grid's values are checked once each, not per combination, so 300 x 300 would start at once.
TEST(BatchCli, SigtermWhileLoadingStopsAtOnceAndWritesNothing) {
  const std::string f = out("loading.h5");
  const std::string x =
      testing::TempDir() + "/formsim_bcli_loading_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(x)
      << "base: " << FORMSIM_SOURCE_DIR << "/scenarios/eight_single.yaml\n"
      << "sweep:\n  grid:\n"
      << "    robots.solo.controller.speed: {start: 0.00001, stop: 0.9, step: 0.00001}\n";
  const pid_t pid = spawn({"sweep", x, "-o", f, "-q"});
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto t0 = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  EXPECT_LT(seconds, 2.0);
  EXPECT_FALSE(fs::exists(f));
  EXPECT_FALSE(fs::exists(f + ".journal"));
  fs::remove(x);
}

// SIGTERM in the middle of the runs: like SIGINT, a valid file of the done runs, but 143.
TEST(BatchCli, SigtermWritesAValidFileAndExits143) {
  const std::string f = out("term.h5");
  std::vector<std::string> args = {"sweep", kSmoke, "-o", f, "-q"};
  args.insert(args.end(), kLong.begin(), kLong.end());
  const pid_t pid = spawn(args);
  ASSERT_TRUE(waitForRecords(f + ".journal", 3));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  EXPECT_GE(readSweepFile(f).rows.size(), 3u);
}

TEST(BatchCli, RefusesToClobberAndReportsBadInput) {
  const std::string f = out("exists.h5");
  ASSERT_EQ(run("sweep " + kSmoke + " -o " + f + " -q").code, 0);
  const Result again = run("sweep " + kSmoke + " -o " + f + " -q");
  EXPECT_EQ(again.code, 2);  // an existing output is a usage error
  EXPECT_NE(again.out.find("--resume"), std::string::npos) << again.out;
  const Result other = run("sweep " + kSmoke + " -o " + f + " -q --resume --seeds 1");
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.out.find("another experiment"), std::string::npos) << other.out;
  EXPECT_EQ(run("sweep " + kSmoke + " -o " + f + " -q --shard 4/3").code, 2);
  EXPECT_EQ(
      run("sweep " + kSmoke + " -o " + f + " -q --resume --set robots.solo.controller.spede=1")
          .code,
      2);
}

TEST(BatchCli, MergeExitsTwoOnMissingRuns) {
  const std::string a = out("m1.h5"), b = out("m2.h5");
  ASSERT_EQ(run("sweep " + kSmoke + " -o " + a + " -q --shard 1/2").code, 0);
  const Result r = run("merge " + a + " -o " + b);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("missing runs 1, 3, 5, 7, 9, 11"), std::string::npos) << r.out;
}

TEST(BatchCli, InfoAndExport) {
  const std::string f = out("ie.h5"), csv = out("ie.csv");
  ASSERT_EQ(run("sweep " + kSmoke + " -o " + f + " -q").code, 0);
  const Result info = run("info " + f);
  ASSERT_EQ(info.code, 0) << info.out;
  EXPECT_NE(info.out.find("12 of 12"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("robots.solo.controller.h: [2.0, 3.0]"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("8 ok, 4 broken, 0 failed"), std::string::npos) << info.out;
  ASSERT_EQ(run("export " + f + " --csv -o " + csv + " --omit wall_time").code, 0);
  std::ifstream in(csv);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header.rfind("index,seed,params/", 0), 0u) << header;
  EXPECT_EQ(header.find("wall_time"), std::string::npos);
  EXPECT_NE(header.find("metrics/solo/tracking_error_rms"), std::string::npos);
  // Doubles round-trip exactly through %.17g.
  const SweepTable t = readSweepFile(f);
  std::vector<std::string> cols, vals;
  std::stringstream hs(header), vs(first);
  for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  for (std::string v; std::getline(vs, v, ',');) vals.push_back(v);
  const auto at =
      std::find(cols.begin(), cols.end(), "metrics/solo/tracking_error_rms") - cols.begin();
  EXPECT_EQ(std::strtod(vals[static_cast<std::size_t>(at)].c_str(), nullptr),
            t.rows[0].metrics.at("solo/tracking_error_rms"));
  const std::string run_file = out("run.h5");
  ASSERT_EQ(run("run " + std::string(FORMSIM_SOURCE_DIR) + "/scenarios/eight_single.yaml -o " +
                run_file + " --set duration=2")
                .code,
            0);
  const Result ri = run("info " + run_file);
  EXPECT_NE(ri.out.find("tracking_error_rms"), std::string::npos) << ri.out;
  EXPECT_NE(ri.out.find("giovanni"), std::string::npos) << ri.out;
  EXPECT_EQ(run("export " + run_file + " --csv").code, 2);
}

// `formsim info` names the opt-in series a run file holds (what a replay viewer can show), and
// none for a run without them.
TEST(BatchCli, InfoNamesTheParticleCloudsAndEventsOfARunFile) {
  const std::string scenario =
      std::string(FORMSIM_SOURCE_DIR) + "/scenarios/eight_offset_amcl.yaml";
  const std::string with = out("clouds.h5"), plain = out("plain.h5");
  ASSERT_EQ(run("run " + scenario + " -o " + with +
                " --set duration=2 --set robots.leader.amcl.record_particles=25"
                " --set robots.follower.amcl.record_particles=25 --set record.events=true")
                .code,
            0);
  ASSERT_EQ(run("run " + scenario + " -o " + plain + " --set duration=2").code, 0);
  const Result wi = run("info " + with);
  ASSERT_EQ(wi.code, 0) << wi.out;
  // 2 s at 25 Hz: 50 clouds of at least min_particles = 300.
  EXPECT_NE(wi.out.find("recorded      leader: 50 particle clouds, "), std::string::npos) << wi.out;
  EXPECT_NE(wi.out.find("particles in them, 0 contact begins, 200 waiting flags"),
            std::string::npos)
      << wi.out;
  EXPECT_NE(wi.out.find("recorded      follower: 50 particle clouds"), std::string::npos);
  const Result pi = run("info " + plain);
  ASSERT_EQ(pi.code, 0) << pi.out;
  EXPECT_EQ(pi.out.find("recorded"), std::string::npos) << pi.out;
}

// `formsim info` shows the seed, the controllers and the world from the file's attributes and
// /scene, not from the recorded YAML: with that text replaced by other values, it shows the run's.
TEST(BatchCli, InfoShowsTheSceneNotTheScenarioText) {
  const std::string f = out("info_scene.h5");
  ASSERT_EQ(run("run " + std::string(FORMSIM_SOURCE_DIR) + "/scenarios/eight_offset_amcl.yaml -o " +
                f + " --set duration=1 --seed 7 --set robots.follower.controller.head_margin=0.35")
                .code,
            0);
  {
    const formsim::h5::Handle h = formsim::h5::openFile(f, true);
    formsim::h5::removeAttr(h, "scenario");
    formsim::h5::writeAttr(h, "scenario",
                           std::string("seed: 999\nrobots: {x: {controller: {speed: 5}}}\n"));
  }
  const Result info = run("info " + f);
  ASSERT_EQ(info.code, 0) << info.out;
  EXPECT_NE(info.out.find("seed          7\n"), std::string::npos) << info.out;
  EXPECT_EQ(info.out.find("seed          999"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("follower      offset_follower: "), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("head_margin=0.35"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("offset=[1, 1]"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("world         0 boxes, 0 walls, map 280 x 160 cells of 0.05 m"),
            std::string::npos)
      << info.out;
  EXPECT_EQ(info.out.find("speed=5"), std::string::npos) << info.out;
}

// A user selects the rows of a swept value by the number written in the experiment file: the
// range 0.40 by -0.05 stores 0.35, not 0.35000000000000003.
TEST(BatchCli, ARangeValueIsSelectableAsWritten) {
  const std::string f = out("decimal.h5");
  const std::string experiment =
      std::string(FORMSIM_SOURCE_DIR) + "/tests/data/experiments/decimal_range.yaml";
  ASSERT_EQ(run("sweep " + experiment + " -o " + f + " -q").code, 0);
  const SweepTable t = readSweepFile(f);
  const std::string key = "robots.follower.controller.head_margin";
  const auto column = std::find(t.param_keys.begin(), t.param_keys.end(), key);
  ASSERT_NE(column, t.param_keys.end());
  const auto k = static_cast<std::size_t>(column - t.param_keys.begin());
  ASSERT_TRUE(t.param_numeric[k]);
  std::vector<std::uint64_t> seeds;
  for (const RunRow& r : t.rows)
    if (r.params[k].number == 0.35) seeds.push_back(r.seed);
  EXPECT_EQ(seeds, (std::vector<std::uint64_t>{1, 2}));
  const Result info = run("info " + f);
  EXPECT_NE(info.out.find(key + ": [0.4, 0.35, 0.3]"), std::string::npos) << info.out;
  EXPECT_EQ(info.out.find("0.35000000000000003"), std::string::npos) << info.out;
}

}  // namespace
}  // namespace formsim
