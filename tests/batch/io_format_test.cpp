// The file-format building blocks in src/io/: writeAtomically, the status and end-reason string
// tables, and the one FNV-1a whose values the files and the golden hash depend on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/config_error.hpp"
#include "core/hash.hpp"
#include "core/random.hpp"
#include "io/atomic_write.hpp"
#include "io/h5.hpp"
#include "io/journal.hpp"
#include "io/output_path.hpp"
#include "io/run_file.hpp"
#include "io/sandboxed_read.hpp"
#include "io/scene_file.hpp"
#include "io/sweep_csv.hpp"
#include "io/sweep_file.hpp"
#include "scenario/loader.hpp"
#include "sim/result.hpp"
#include "sim/simulation.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;

// A fresh, empty folder: the temporaries writeAtomically leaves (or not) are all that is in it.
std::string folder(const std::string& name) {
  const std::string d = testing::TempDir() + "/formsim_io_" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t entries(const std::string& dir) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(WriteAtomically, ReplacesTheFileAndLeavesNoTemporary) {
  const std::string dir = folder("ok");
  const std::string path = dir + "/out.txt";
  std::ofstream(path) << "old";
  std::string tmp_seen;
  writeAtomically(path, [&](const std::string& tmp) {
    tmp_seen = tmp;
    std::ofstream(tmp) << "new";
    // The content is written beside its destination, under another name.
    EXPECT_EQ(fs::path(tmp).parent_path(), fs::path(path).parent_path());
    EXPECT_NE(tmp, path);
    EXPECT_EQ(slurp(path), "old");  // readers still see the old file
  });
  EXPECT_EQ(slurp(path), "new");
  EXPECT_FALSE(fs::exists(tmp_seen));
  EXPECT_EQ(entries(dir), 1u);
}

TEST(WriteAtomically, OnFailureTheOldFileIsIntactAndTheTemporaryGone) {
  const std::string dir = folder("fail");
  const std::string path = dir + "/out.txt";
  std::ofstream(path) << "old";
  EXPECT_THROW(writeAtomically(path,
                               [&](const std::string& tmp) {
                                 std::ofstream(tmp) << "half of the new";
                                 throw std::runtime_error("disk full");
                               }),
               std::runtime_error);
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(entries(dir), 1u);
  // A writer that writes nothing cannot be synced: that fails too, and the old file stays.
  EXPECT_THROW(writeAtomically(path, [](const std::string&) {}), std::runtime_error);
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(entries(dir), 1u);
}

TEST(WriteAtomically, CreatesAFileThatDidNotExist) {
  const std::string dir = folder("create");
  writeAtomically(dir + "/a.csv", [](const std::string& tmp) { std::ofstream(tmp) << "x\n"; });
  EXPECT_EQ(slurp(dir + "/a.csv"), "x\n");
  EXPECT_EQ(entries(dir), 1u);
  EXPECT_THROW(syncFolderOf(dir + "/no/such/folder/file"), std::runtime_error);
}

TEST(StringTables, RunStatusRoundTripsAndKeepsItsFileSpelling) {
  EXPECT_EQ(toString(RunStatus::ok), "ok");
  EXPECT_EQ(toString(RunStatus::broken), "broken");
  EXPECT_EQ(toString(RunStatus::failed), "failed");
  for (RunStatus s : {RunStatus::ok, RunStatus::broken, RunStatus::failed})
    EXPECT_EQ(parseRunStatus(toString(s)), s);
  EXPECT_FALSE(parseRunStatus("OK"));
  EXPECT_FALSE(parseRunStatus(""));
}

TEST(StringTables, EndReasonRoundTripsAndKeepsItsFileSpelling) {
  EXPECT_EQ(toString(EndReason::duration), "duration");
  EXPECT_EQ(toString(EndReason::finished), "finished");
  for (EndReason r : {EndReason::duration, EndReason::finished})
    EXPECT_EQ(parseEndReason(toString(r)), r);
  EXPECT_FALSE(parseEndReason("done"));
}

TEST(StringTables, StatusesSurviveTheJournalAndTheSweepFile) {
  const std::string dir = folder("statuses");
  SweepTable t;
  t.attrs.experiment_hash = "0123456789abcdef";
  t.attrs.run_count = 3;
  Journal j = Journal::create(dir + "/j", {"0123456789abcdef", "1/1", 3});
  for (RunStatus s : {RunStatus::ok, RunStatus::broken, RunStatus::failed}) {
    RunRow r;
    r.index = t.rows.size();
    r.status = s;
    // The cause is the most specific one named, not the first (io/sweep_file.hpp).
    if (s == RunStatus::broken) r.message = "lost_formation: f/x 2 above 1; collision: f (1)";
    if (s == RunStatus::failed) r.message = "collision: not a cause, the run failed";
    j.append(r);
    t.rows.push_back(r);
  }
  const JournalContents c = readJournal(dir + "/j");
  ASSERT_EQ(c.rows.size(), 3u);
  writeSweepFile(dir + "/s.h5", t);
  const SweepTable back = readSweepFile(dir + "/s.h5");
  ASSERT_EQ(back.rows.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(c.rows[i].status, t.rows[i].status);
    EXPECT_EQ(back.rows[i].status, t.rows[i].status);
  }
  h5::Handle f = h5::openFile(dir + "/s.h5", false);
  EXPECT_EQ(h5::readStrings(f, "/runs/status"),
            (std::vector<std::string>{"ok", "broken", "failed"}));
  EXPECT_EQ(h5::readStrings(f, "/runs/cause"), (std::vector<std::string>{"", "collision", ""}));
  EXPECT_EQ(c.rows[1].cause(), BreakCause::collision);  // the journal keeps it, via the message
  // The CSV export spells them the same way, and is written atomically.
  writeSweepCsvFile(dir + "/s.csv", back, {"wall_time", "message", "ticks"}, false);
  EXPECT_EQ(slurp(dir + "/s.csv"),
            "index,seed,status,cause\n0,0,ok,\n1,0,broken,collision\n2,0,failed,\n");
}

TEST(BreakCauses, TheMostSpecificNamedCauseWins) {
  EXPECT_EQ(breakCause(""), BreakCause::none);
  EXPECT_EQ(breakCause("something: unnamed"), BreakCause::none);
  EXPECT_EQ(breakCause("metric_bound: a/b 1 above 0"), BreakCause::metric_bound);
  EXPECT_EQ(breakCause("lost_formation: f/e 2 above 1.5; stalled_at_track_end: f did not finish"),
            BreakCause::stalled_at_track_end);
  EXPECT_EQ(breakCause("never_finished: ended by the duration; timeout: over 600 s"),
            BreakCause::timeout);
  // Only a piece's leading word counts, not a cause's name inside a detail.
  EXPECT_EQ(breakCause("metric_bound: collision: odd"), BreakCause::metric_bound);
}

TEST(StringTables, AnUnknownStatusInASweepFileIsAnError) {
  const std::string dir = folder("bad_status");
  SweepTable t;
  t.rows.resize(1);
  writeSweepFile(dir + "/s.h5", t);
  {
    // Rewrite the column with a status no formsim writes.
    h5::Handle f = h5::createFile(dir + "/bad.h5");
    h5::writeAttr(f, "kind", std::string("sweep"));
    h5::Handle runs = h5::createGroup(f, "runs");
    h5::writeU64(runs, "index", {0});
    h5::writeU64(runs, "seed", {1});
    h5::writeStrings(runs, "status", {"fine"});
    h5::writeStrings(runs, "message", {""});
    h5::writeMatrix(runs, "wall_time", {0.0}, 1, 0);
  }
  EXPECT_NO_THROW(readSweepFile(dir + "/s.h5"));
  EXPECT_THROW(readSweepFile(dir + "/bad.h5"), ConfigError);
}

TEST(Fnv1a, KnownValuesTheFilesDependOn) {
  // Published FNV-1a 64 test vectors.
  EXPECT_EQ(fnv1a(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a("foobar"), 0x85944171f73967e8ULL);
  // Chaining equals hashing the concatenation; bytes and text agree.
  EXPECT_EQ(fnv1a("bar", fnv1a("foo")), fnv1a("foobar"));
  EXPECT_EQ(fnv1a("foobar", 6, kFnv1aOffset), fnv1a("foobar"));
  static_assert(hashName("a") == 0xaf63dc4c8601ec8cULL, "stream seeds hash names with FNV-1a");
}

// Two formsim runs to one new output: the second to finish must not replace the first's file.
TEST(WriteAtomically, NeverReplacesAFileThatAppearedMeanwhile) {
  const std::string dir = folder("noreplace");
  const std::string path = dir + "/out.txt";
  try {
    writeAtomically(
        path,
        [&](const std::string& tmp) {
          std::ofstream(tmp) << "mine";
          std::ofstream(path) << "theirs";  // the other run finished first
        },
        Replace::never);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.message().find("not kept anywhere"), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(path), "theirs");
  EXPECT_EQ(entries(dir), 1u);  // and no temporary is left
  writeAtomically(
      path, [](const std::string& tmp) { std::ofstream(tmp) << "new"; }, Replace::allowed);
  EXPECT_EQ(slurp(path), "new");
  const std::string fresh = dir + "/fresh.txt";
  writeAtomically(
      fresh, [](const std::string& tmp) { std::ofstream(tmp) << "x"; }, Replace::never);
  EXPECT_EQ(slurp(fresh), "x");
}

TEST(OutputPath, RefusesBadPathsNamingThem) {
  const std::string dir = folder("outpath");
  const auto message = [](const std::string& path, bool force) {
    try {
      checkOutputPath(path, force);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("", false).find("empty"), std::string::npos);
  EXPECT_NE(message(dir, true).find("is a directory"), std::string::npos);
  EXPECT_NE(message(dir + "/no/out.h5", false).find(dir + "/no/out.h5: cannot write output"),
            std::string::npos);
  std::ofstream(dir + "/plain") << "x";
  EXPECT_NE(message(dir + "/plain/out.h5", false).find("is not a folder"), std::string::npos);
  EXPECT_NE(message(dir + "/plain", false).find("--force"), std::string::npos);
  EXPECT_EQ(message(dir + "/plain", true), "accepted");
  EXPECT_EQ(message(dir + "/new.h5", false), "accepted");
  EXPECT_EQ(entries(dir), 1u);  // the probe file is gone again
}

// The child's failure, whatever it is, becomes a ConfigError naming the file it was reading.
std::string childError(const std::vector<std::string>& paths,
                       const std::function<void(const std::string&)>& read) {
  try {
    readInChild(paths, "test", read);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReadInChild, TurnsCrashesHangsAndErrorsIntoConfigErrors) {
  EXPECT_EQ(childError({"a", "b"}, [](const std::string&) {}), "no error");
  EXPECT_EQ(childError({}, [](const std::string&) { std::abort(); }), "no error");
  const std::string crash = childError({"good", "bad"}, [](const std::string& p) {
    if (p == "bad") std::raise(SIGSEGV);
  });
  EXPECT_EQ(crash.find("bad: not a readable formsim test file (the reader crashed"), 0u) << crash;
  const std::string abort = childError({"x"}, [](const std::string&) { std::abort(); });
  EXPECT_NE(abort.find("x: not a readable formsim test file (the reader crashed: Abort"),
            std::string::npos)
      << abort;
  const std::string error =
      childError({"y"}, [](const std::string&) { throw std::runtime_error("HDF5: cannot x"); });
  EXPECT_EQ(error, "y: not a readable formsim test file (HDF5: cannot x)");
  const std::string config =
      childError({"z"}, [](const std::string& p) { throw ConfigError(p, 3, "a.b", "bad value"); });
  EXPECT_EQ(config, "z:3: key 'a.b': bad value");
  ::setenv("FORMSIM_READ_TIMEOUT", "0.3", 1);
  const std::string hang = childError({"ok", "slow"}, [](const std::string& p) {
    if (p == "slow") std::this_thread::sleep_for(std::chrono::seconds(30));
  });
  ::unsetenv("FORMSIM_READ_TIMEOUT");
  EXPECT_NE(hang.find("slow: not a readable formsim test file (no answer within 0.3 s"),
            std::string::npos)
      << hang;
}

// Files of formsim 0.1.0 hold variable-length strings; they are still read.
TEST(SweepFile, ReadsOldVariableLengthStringFiles) {
  const std::string old = std::string(FORMSIM_SOURCE_DIR) + "/tests/data/invalid/h5/old_sweep.h5";
  const SweepTable t = readSweepFile(old);
  ASSERT_EQ(t.rows.size(), 12u);
  EXPECT_EQ(t.rows[0].status, RunStatus::broken);
  EXPECT_FALSE(t.rows[0].message.empty());
  EXPECT_FALSE(t.attrs.experiment_hash.empty());
  EXPECT_NO_THROW(checkSweepFile(old));
}

// A sweep table of `runs` runs over one parameter "k", its rows left to the caller.
SweepTable oneParameterTable(std::uint64_t runs, bool numeric) {
  SweepTable t;
  t.attrs.experiment = "name: x\n";
  t.attrs.experiment_hash = "abc";
  t.attrs.run_count = runs;
  t.param_keys = {"k"};
  t.param_numeric = {numeric};
  return t;
}

// New files hold fixed-length strings only: nothing in them goes through the global heap.
TEST(SweepFile, WritesFixedLengthStringsThatReadBack) {
  const std::string dir = folder("fixed");
  SweepTable t = oneParameterTable(2, false);
  for (std::uint64_t i = 0; i < 2; ++i) {
    RunRow r;
    r.index = i;
    r.status = RunStatus::ok;
    r.message = i == 0 ? "" : std::string(300, 'm');
    r.params.push_back(SweepValue::fromText(i == 0 ? "a" : ""));
    r.params.back().numeric = false;
    t.rows.push_back(r);
  }
  writeSweepFile(dir + "/s.h5", t);
  const SweepTable back = readSweepFile(dir + "/s.h5");
  ASSERT_EQ(back.rows.size(), 2u);
  EXPECT_EQ(back.rows[0].message, "");
  EXPECT_EQ(back.rows[1].message, std::string(300, 'm'));
  EXPECT_EQ(back.rows[0].params[0].text, "a");
  EXPECT_EQ(back.rows[1].params[0].text, "");
  EXPECT_EQ(back.attrs.experiment_file, "");
  EXPECT_EQ(back.attrs.experiment, "name: x\n");
  EXPECT_NO_THROW(checkSweepFile(dir + "/s.h5"));
}

// The opt-in series (docs/hdf5_layout.md) as written: read back value for value, counted by
// readRunFile (what `formsim info` prints), read whole by the untrusted-file check; a run without
// them has none of their datasets.
TEST(RunFile, KeepsParticleCloudsContactsAndWaitingWhenAskedFor) {
  const std::string dir = folder("clouds");
  ControllerRegistry registry = builtinControllers();
  const std::string base = std::string(FORMSIM_SOURCE_DIR) + "/scenarios/eight_offset_amcl.yaml";
  LoadOptions options;
  options.overrides = {"duration=4", "robots.leader.amcl.record_particles=25",
                       "robots.follower.amcl.record_particles=25", "record.events=true"};
  const ScenarioSpec spec = loadScenario(base, options, registry);
  const RunResult result = runScenario(spec, registry);
  writeRunFile(dir + "/with.h5", spec, result, false);
  EXPECT_NO_THROW(checkRunFile(dir + "/with.h5"));
  const RunFileInfo info = readRunFile(dir + "/with.h5");
  const ParticleClouds& c = *result.robots[0].particle_clouds;
  ASSERT_EQ(c.samples(), 100u);  // 4 s at 25 Hz
  const RunFileInfo::Recorded& leader = info.recorded.at("leader");
  const auto rows = [](const std::optional<std::uint64_t>& n) {  // -1: absent
    return n ? static_cast<long long>(*n) : -1LL;
  };
  EXPECT_EQ(rows(leader.particle_samples), 100);
  EXPECT_EQ(rows(leader.particles), static_cast<long long>(c.weight.size()));
  EXPECT_EQ(rows(leader.contact_begins), 0);  // empty, but there
  EXPECT_EQ(rows(leader.waiting), static_cast<long long>(result.time.size()));
  EXPECT_EQ(rows(leader.scans), -1);

  h5::Handle f = h5::openFile(dir + "/with.h5", false);
  h5::Handle g = h5::openGroup(f, "robots/leader");
  EXPECT_EQ(h5::readDoubles(g, "particle_time"), c.time);
  EXPECT_EQ(h5::readU64(g, "particle_offset"), c.offset);
  EXPECT_EQ(h5::shapeOf(g, "particle_pose"), (std::vector<std::uint64_t>{c.weight.size(), 3}));
  const std::vector<double> pose = h5::readDoubles(g, "particle_pose");
  ASSERT_EQ(pose.size(), c.pose.size());
  for (std::size_t i = 0; i < pose.size(); ++i) ASSERT_EQ(pose[i], static_cast<double>(c.pose[i]));
  const std::vector<double> weight = h5::readDoubles(g, "particle_weight");
  ASSERT_EQ(weight.size(), c.weight.size());
  for (std::size_t i = 0; i < weight.size(); ++i)
    ASSERT_EQ(weight[i], static_cast<double>(c.weight[i]));
  EXPECT_TRUE(h5::readDoubles(g, "contact_time").empty());
  EXPECT_EQ(h5::readU64(g, "waiting"), std::vector<std::uint64_t>(result.time.size(), 0));

  options.overrides = {"duration=4"};
  const ScenarioSpec plain_spec = loadScenario(base, options, registry);
  writeRunFile(dir + "/plain.h5", plain_spec, runScenario(plain_spec, registry), false);
  const RunFileInfo plain = readRunFile(dir + "/plain.h5");
  for (const auto& [robot, rec] : plain.recorded) {
    EXPECT_FALSE(rec.particle_samples || rec.particles || rec.contact_begins || rec.waiting)
        << robot;
  }
  h5::Handle p = h5::openFile(dir + "/plain.h5", false);
  for (const char* name : {"particle_time", "particle_offset", "particle_pose", "particle_weight",
                           "contact_time", "waiting"})
    EXPECT_FALSE(h5::exists(p, std::string("robots/leader/") + name)) << name;
}

// Every dataset a run writes says what it is: its unit and description from the one catalog
// (sim/series_catalog.hpp), and where its rows pair with another dataset's, which. Checked on a
// run keeping everything it can (scans, particle clouds, events), as a run file and a series part.
TEST(RunFile, EveryDatasetCarriesItsUnitAndDescription) {
  const std::string dir = folder("described");
  ControllerRegistry registry = builtinControllers();
  LoadOptions options;
  options.overrides = {"duration=0.5", "robots.leader.amcl.record_particles=25",
                       "record.events=true", "robots.leader.laser.record=true"};
  const ScenarioSpec spec = loadScenario(
      std::string(FORMSIM_SOURCE_DIR) + "/scenarios/eight_offset_amcl.yaml", options, registry);
  const RunResult result = runScenario(spec, registry);
  writeRunFile(dir + "/run.h5", spec, result, false);
  writeSeriesPart(dir + "/part.h5", sceneOf(spec), result);
  for (const char* file : {"/run.h5", "/part.h5"}) {
    SCOPED_TRACE(file);
    h5::Handle f = h5::openFile(dir + file, false);
    std::vector<std::string> seen;
    const auto check = [&](const h5::Handle& g, const std::string& where, const std::string& name) {
      SCOPED_TRACE(where + name);
      const h5::Handle ds = h5::openObject(g, name);
      ASSERT_TRUE(h5::hasAttr(ds, "unit"));
      ASSERT_TRUE(h5::hasAttr(ds, "description"));
      EXPECT_FALSE(h5::readStringAttr(ds, "unit").empty());
      EXPECT_GT(h5::readStringAttr(ds, "description").size(), 10u);
      if (!h5::hasAttr(ds, "rows")) return;
      // The rows pair one to one with the dataset the attribute names.
      const std::string rows = h5::readStringAttr(ds, "rows");
      const h5::Handle& owner = rows == "time" ? f : g;
      ASSERT_TRUE(h5::exists(owner, rows)) << rows;
      EXPECT_EQ(h5::shapeOf(g, name)[0], h5::shapeOf(owner, rows)[0]) << rows;
    };
    check(f, "/", "time");
    for (const std::string& robot : h5::children(h5::openGroup(f, "robots"))) {
      const h5::Handle g = h5::openGroup(f, "robots/" + robot);
      for (const std::string& name : h5::children(g)) {
        check(g, "/robots/" + robot + "/", name);
        if (robot == "leader") seen.push_back(name);
      }
    }
    // The walk met every kind of series, the opt-in ones and the derived ones too.
    for (const char* name : {"truth", "scan", "scan_time", "particle_time", "particle_offset",
                             "particle_pose", "particle_weight", "contact_time", "waiting",
                             "localization_error", "heading_error", "path"})
      EXPECT_NE(std::find(seen.begin(), seen.end(), name), seen.end()) << name;
    EXPECT_TRUE(h5::exists(f, "robots/follower/target_distance"));
    EXPECT_TRUE(h5::exists(f, "robots/follower/distance_error"));
  }
}

// Swarms: the resolved scenario of 300 robots (about 100 KB) and an experiment text of the same
// size are attributes beyond the 64 KiB a version-1.0 object header holds.
TEST(RunFile, AScenarioOfHundredsOfRobotsIsWrittenWhole) {
  const std::string dir = folder("swarm");
  std::string text = "name: swarm\nduration: 0.05\nrobots:\n";
  for (int i = 0; i < 300; ++i)
    text += "  robot_" + std::to_string(i) + ":\n    start: [" + std::to_string(2 * i) +
            ", 0, 0]\n    path: {type: line, from: [" + std::to_string(2 * i) + ", 0], to: [" +
            std::to_string(2 * i) + ", 5]}\n    controller: {type: giovanni}\n";
  std::ofstream(dir + "/swarm.yaml") << text;
  ControllerRegistry registry = builtinControllers();
  const ScenarioSpec spec = loadScenario(dir + "/swarm.yaml", {}, registry);
  const RunResult result = runScenario(spec, registry);
  writeRunFile(dir + "/swarm.h5", spec, result, false);
  const RunFileInfo info = readRunFile(dir + "/swarm.h5");
  EXPECT_GT(info.scenario_yaml.size(), 65536u);
  EXPECT_EQ(info.metrics.size(), 300u);
  EXPECT_NO_THROW(checkRunFile(dir + "/swarm.h5"));

  SweepTable t;
  t.attrs.experiment = std::string(100000, 'e');
  t.attrs.experiment_hash = "abc";
  t.attrs.run_count = 0;
  writeSweepFile(dir + "/s.h5", t);
  EXPECT_EQ(readSweepFile(dir + "/s.h5").attrs.experiment, t.attrs.experiment);
}

// Runs the shipped scenario `name` for `seconds` and writes its run file to `path`.
void writeShortRun(const std::string& name, const std::string& seconds, const std::string& path) {
  ControllerRegistry registry = builtinControllers();
  LoadOptions options;
  options.overrides = {"duration=" + seconds};
  const ScenarioSpec spec = loadScenario(
      std::string(FORMSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml", options, registry);
  writeRunFile(path, spec, runScenario(spec, registry), false);
}

// Every value a run file holds is checksummed, the scalar metrics too: a metric's 8 bytes live in
// its dataset's object header (compact), which HDF5 checksums, so a flipped byte there is an
// error for every reader, never another number read silently (docs/hdf5_layout.md).
TEST(RunFile, AFlippedByteInAMetricIsAnErrorNeverAnotherNumber) {
  const std::string dir = folder("flipped");
  writeShortRun("eight_distance", "3", dir + "/run.h5");
  const RunFileInfo intact = readRunFile(dir + "/run.h5");
  const std::string bytes = slurp(dir + "/run.h5");
  int metrics_checked = 0, flips = 0, errors = 0;
  for (const auto& [robot, metrics] : intact.metrics) {
    for (const auto& [name, value] : metrics) {
      // A value whose bytes are common in the file (0, 1, small integers) cannot be found.
      std::string needle(sizeof(double), '\0');
      std::memcpy(needle.data(), &value, sizeof(double));
      std::vector<std::size_t> at;
      for (std::size_t p = bytes.find(needle); p != std::string::npos;
           p = bytes.find(needle, p + 1))
        at.push_back(p);
      if (at.empty() || at.size() > 3) continue;
      ++metrics_checked;
      for (const std::size_t p : at) {
        for (const std::size_t k : {std::size_t{0}, sizeof(double) - 1}) {
          std::string damaged = bytes;
          damaged[p + k] = static_cast<char>(damaged[p + k] ^ 0x01);
          std::ofstream(dir + "/flip.h5", std::ios::binary) << damaged;
          ++flips;
          // As `formsim info` reads it: first in a child (libhdf5 leaks on some damaged files,
          // and may crash on others), then, where that succeeded, here.
          std::optional<RunFileInfo> read;
          try {
            readInChild({dir + "/flip.h5"}, "run", [](const std::string& f) { readRunFile(f); });
            read = readRunFile(dir + "/flip.h5");
          } catch (const ConfigError&) {
            ++errors;
            continue;
          }
          const auto of = read->metrics.find(robot);
          ASSERT_TRUE(of != read->metrics.end() && of->second.count(name) == 1)
              << robot << "/" << name << ": byte " << p + k << " flipped";
          EXPECT_EQ(of->second.at(name), value)
              << robot << "/" << name << ": byte " << p + k << " flipped";
        }
      }
    }
  }
  EXPECT_GE(metrics_checked, 10);
  // Both flips of each metric's own bytes at least; other places holding the same bytes may be
  // checksummed data too.
  EXPECT_GE(errors, 2 * metrics_checked) << flips << " flips";
}

// The file driver builds a new file's many small pieces in memory and writes them at the end;
// bulk data (chunks of 64 KB and more) ends that and goes to the file as it comes, and what is
// written after it, into the part held in memory or past it, goes where it belongs. Every value
// reads back, every checksum holds, and the same file reopened and added to keeps all of it.
TEST(HdfFile, SmallPiecesAroundBulkDataReadBackAsWritten) {
  const std::string path = folder("image") + "/f.h5";
  const auto small = [](int g) {
    std::vector<double> m(30);
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = g * 100.0 + static_cast<double>(i);
    return m;
  };
  std::vector<double> bulk(60000 * 3);
  for (std::size_t i = 0; i < bulk.size(); ++i) bulk[i] = std::sin(static_cast<double>(i));
  {
    h5::Handle file = h5::createFile(path);
    for (int g = 0; g < 600; ++g) {
      if (g == 300) h5::writeMatrix(file, "bulk", bulk, 60000, 3, false, {});
      const h5::Handle group = h5::createGroup(file, std::string("g").append(std::to_string(g)));
      h5::writeScalar(group, "v", g);
      h5::writeMatrix(group, "m", small(g), 10, 3, false, {});
    }
    // A header written before the bulk data, changed after it.
    h5::writeAttr(h5::openGroup(file, "g0"), "late", std::string("after the bulk data"));
    h5::finish(file);
  }
  const auto check = [&](int groups) {
    EXPECT_NO_THROW(h5::readEveryObject(path));
    const h5::Handle file = h5::openFile(path, false);
    EXPECT_EQ(h5::readDoubles(file, "bulk"), bulk);
    for (int g = 0; g < groups; ++g) {
      const h5::Handle group = h5::openGroup(file, std::string("g").append(std::to_string(g)));
      ASSERT_EQ(h5::readDoubles(group, "v"), std::vector<double>{static_cast<double>(g)}) << g;
      ASSERT_EQ(h5::readDoubles(group, "m"), small(g)) << g;
    }
    EXPECT_EQ(h5::readStringAttr(h5::openGroup(file, "g0"), "late"), "after the bulk data");
  };
  check(600);
  {
    h5::Handle file = h5::openFile(path, true);
    for (int g = 600; g < 700; ++g) {
      const h5::Handle group = h5::createGroup(file, std::string("g").append(std::to_string(g)));
      h5::writeScalar(group, "v", g);
      h5::writeMatrix(group, "m", small(g), 10, 3, false, {});
    }
    h5::finish(file);
  }
  check(700);
}

// The version-2 object headers ("OHDR", version, flags) of an HDF5 file's bytes, and how many
// of them record times (flag bit 5: access, modification, change and birth times follow).
struct HeaderCount {
  int headers = 0, timed = 0;
};
HeaderCount objectHeaders(const std::string& bytes) {
  HeaderCount c;
  for (std::size_t p = bytes.find("OHDR\x02"); p != std::string::npos && p + 5 < bytes.size();
       p = bytes.find("OHDR\x02", p + 1)) {
    ++c.headers;
    if (static_cast<unsigned char>(bytes[p + 5]) & 0x20) ++c.timed;
  }
  return c;
}

// A file is a function of what it holds: no object header records when it was written, so two
// runs of one scenario and seed write the same bytes whenever they run. Every writer: the run
// file (its root, groups, scene, series and metrics) and the sweep file.
TEST(RunFile, NoObjectRecordsWhenItWasWritten) {
  const std::string dir = folder("untimed");
  writeShortRun("eight_offset", "2", dir + "/run.h5");
  const HeaderCount run = objectHeaders(slurp(dir + "/run.h5"));
  EXPECT_GT(run.headers, 50);
  EXPECT_EQ(run.timed, 0) << "of " << run.headers << " object headers";

  SweepTable t = oneParameterTable(1, true);
  RunRow r;
  r.status = RunStatus::ok;
  r.params.push_back(SweepValue::fromNumber(1.0));
  t.rows.push_back(r);
  writeSweepFile(dir + "/s.h5", t);
  const HeaderCount sweep = objectHeaders(slurp(dir + "/s.h5"));
  EXPECT_GT(sweep.headers, 5);
  EXPECT_EQ(sweep.timed, 0) << "of " << sweep.headers << " object headers";
}

}  // namespace
}  // namespace formsim
