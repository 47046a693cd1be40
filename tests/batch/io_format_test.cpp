// The file-format building blocks in src/io/: writeAtomically, the status and end-reason string
// tables, and the one FNV-1a whose values the files and the golden hash depend on.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/config_error.hpp"
#include "core/hash.hpp"
#include "core/random.hpp"
#include "io/atomic_write.hpp"
#include "io/h5.hpp"
#include "io/journal.hpp"
#include "io/sweep_csv.hpp"
#include "io/sweep_file.hpp"
#include "sim/result.hpp"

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
  // The CSV export spells them the same way, and is written atomically.
  writeSweepCsvFile(dir + "/s.csv", back, {"wall_time", "message"}, false);
  EXPECT_EQ(slurp(dir + "/s.csv"), "index,seed,status\n0,0,ok\n1,0,broken\n2,0,failed\n");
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

}  // namespace
}  // namespace formsim
