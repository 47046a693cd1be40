// The named parts of a sweep on their own: the resume plan, the worker pool and the output
// writer.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "batch/resume_plan.hpp"
#include "batch/sweep.hpp"
#include "batch/sweep_output.hpp"
#include "batch/worker_pool.hpp"
#include "core/config_error.hpp"
#include "core/hash.hpp"
#include "io/h5.hpp"
#include "io/run_file.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;
const std::string kSmoke = std::string(FORMSIM_SOURCE_DIR) + "/experiments/smoke.yaml";

const Experiment& smoke() {
  static const Experiment x = [] {
    ControllerRegistry registry = builtinControllers();
    return loadExperiment(kSmoke, {}, registry);
  }();
  return x;
}

SweepPaths freshPaths(const std::string& name) {
  SweepPaths p(testing::TempDir() + "/formsim_parts_" + name + ".h5");
  fs::remove(p.output);
  fs::remove(p.journal);
  fs::remove_all(p.parts);
  return p;
}

RunRow row(std::uint64_t index, RunStatus status = RunStatus::ok, double metric = 1.0) {
  RunRow r;
  r.index = index;
  r.seed = 99;  // wrong on purpose: the plan takes the seed from the index
  r.status = status;
  r.metrics["solo/m"] = metric;
  return r;
}

std::vector<std::uint64_t> keys(const std::map<std::uint64_t, RunRow>& m) {
  std::vector<std::uint64_t> k;
  for (const auto& [i, r] : m) k.push_back(i);
  return k;
}

// ---- resume plan ----

TEST(ResumePlan, NothingExistsEverythingToDo) {
  const SweepPaths p = freshPaths("fresh");
  const ResumePlan plan = planResume(smoke(), {1, 1}, {}, p);
  EXPECT_EQ(plan.total, 12u);
  EXPECT_TRUE(plan.done.empty());
  EXPECT_EQ(plan.todo.size(), 12u);
  EXPECT_FALSE(plan.journal);
  EXPECT_TRUE(plan.discard_parts);
}

TEST(ResumePlan, AShardHasEveryNthRun) {
  const SweepPaths p = freshPaths("shard");
  const ResumePlan plan = planResume(smoke(), {2, 5}, {}, p);
  EXPECT_EQ(plan.total, 3u);  // 1, 6, 11
  EXPECT_EQ(plan.todo, (std::vector<std::uint64_t>{1, 6, 11}));
}

TEST(ResumePlan, JournaledRunsOfThisShardAreDoneTheRestRemains) {
  const SweepPaths p = freshPaths("journal");
  {
    Journal j = Journal::create(p.journal, {smoke().hashHex(), "1/2", 12});
    j.append(row(0));
    j.append(row(4, RunStatus::broken));
    j.append(row(3));  // not of shard 1/2: ignored
  }
  std::ofstream(p.journal, std::ios::app) << "run\t6\t1\tok";  // torn tail
  const ResumePlan plan = planResume(smoke(), {1, 2}, {true, false, false}, p);
  EXPECT_EQ(plan.total, 6u);
  EXPECT_EQ(keys(plan.done), (std::vector<std::uint64_t>{0, 4}));
  EXPECT_EQ(plan.todo, (std::vector<std::uint64_t>{2, 6, 8, 10}));
  ASSERT_TRUE(plan.journal);
  EXPECT_EQ(plan.journal->dropped_lines, 1u);
  EXPECT_FALSE(plan.discard_parts);
  // Params and seed follow from the index, not from what was stored.
  EXPECT_EQ(plan.done.at(4).seed, smoke().point(4).seed);
  EXPECT_EQ(plan.done.at(4).params, smoke().values(smoke().point(4).combination));
  EXPECT_EQ(plan.done.at(4).status, RunStatus::broken);
}

TEST(ResumePlan, RefusesExistingFilesWithoutResumeOrForce) {
  const SweepPaths p = freshPaths("refuse");
  Journal::create(p.journal, {smoke().hashHex(), "1/1", 12});
  EXPECT_THROW(planResume(smoke(), {1, 1}, {}, p), std::runtime_error);
  // force: start over, the journal is not continued.
  const ResumePlan plan = planResume(smoke(), {1, 1}, {false, true, false}, p);
  EXPECT_FALSE(plan.journal);
  EXPECT_EQ(plan.todo.size(), 12u);
}

TEST(ResumePlan, AnotherExperimentOrShardIsRefusedUnlessForced) {
  const SweepPaths p = freshPaths("other");
  {
    Journal j = Journal::create(p.journal, {"0123456789abcdef", "1/1", 12});
    j.append(row(0));
  }
  try {
    planResume(smoke(), {1, 1}, {true, false, false}, p);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("another experiment"), std::string::npos) << e.what();
  }
  EXPECT_THROW(planResume(smoke(), {1, 3}, {true, false, false}, p), std::runtime_error);
  const ResumePlan plan = planResume(smoke(), {1, 1}, {true, true, false}, p);
  EXPECT_TRUE(plan.done.empty());
  EXPECT_FALSE(plan.journal);
}

TEST(ResumePlan, WithSeriesADoneRunWithoutItsSeriesIsRunAgain) {
  const SweepPaths p = freshPaths("series");
  {
    Journal j = Journal::create(p.journal, {smoke().hashHex(), "1/1", 12});
    j.append(row(1));
    j.append(row(2));
  }
  fs::create_directories(p.parts);
  // A real (empty) part: a resume reads each part in a child process before it trusts it.
  writeSeriesPart(p.part(2), Scene{}, RunResult{});
  const ResumePlan plan = planResume(smoke(), {1, 1}, {true, false, true}, p);
  EXPECT_EQ(keys(plan.done), (std::vector<std::uint64_t>{2}));
  ASSERT_EQ(plan.series.size(), 1u);
  EXPECT_EQ(plan.series.at(2), (SeriesRef{p.part(2), "/"}));
  EXPECT_EQ(plan.todo.front(), 0u);
  EXPECT_EQ(plan.todo[1], 1u);
  // Without series both journaled runs count.
  EXPECT_EQ(planResume(smoke(), {1, 1}, {true, false, false}, p).done.size(), 2u);
}

// A part a crashed attempt (or a damaged disk) left is read in a child before it is trusted.
TEST(ResumePlan, ADamagedSeriesPartIsBadInputNamingIt) {
  const SweepPaths p = freshPaths("damaged");
  {
    Journal j = Journal::create(p.journal, {smoke().hashHex(), "1/1", 12});
    j.append(row(2));
  }
  fs::create_directories(p.parts);
  writeSeriesPart(p.part(2), Scene{}, RunResult{});
  fs::resize_file(p.part(2), fs::file_size(p.part(2)) / 2);  // a torn write
  try {
    planResume(smoke(), {1, 1}, {true, false, true}, p);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), p.part(2));
    EXPECT_NE(e.message().find("not a readable formsim series part file"), std::string::npos)
        << e.what();
  }
}

TEST(ResumePlan, PrepareSideFilesRemovesWhatThePlanDoesNotKeep) {
  const SweepPaths p = freshPaths("prepare");
  Journal::create(p.journal, {smoke().hashHex(), "1/1", 12});
  fs::create_directories(p.parts);
  const ResumeMode force{false, true, true};
  const ResumePlan plan = planResume(smoke(), {1, 1}, force, p);
  prepareSideFiles(plan, force, p);
  EXPECT_FALSE(fs::exists(p.journal));
  EXPECT_TRUE(fs::is_directory(p.parts));  // made afresh: runs with series remain
  EXPECT_TRUE(fs::is_empty(p.parts));
}

// ---- worker pool ----

// A job whose result depends on its number only: a long chain of floating-point operations.
double chain(std::size_t k) {
  double v = static_cast<double>(k) + 0.5;
  for (int i = 0; i < 20000; ++i) v = std::sin(v) * 1.0001 + 1e-3 * static_cast<double>(k);
  return v;
}

std::map<std::size_t, double> runPool(std::size_t threads, std::size_t count) {
  WorkerPool<std::pair<std::size_t, double>> pool(threads, count);
  pool.start([](std::size_t k) { return std::make_pair(k, chain(k)); });
  std::map<std::size_t, double> results;
  bool finished = false;
  while (!finished)
    for (const auto& [k, v] : pool.collect(std::chrono::milliseconds(50), finished)) {
      EXPECT_TRUE(results.emplace(k, v).second) << "job " << k << " ran twice";
    }
  return results;
}

TEST(WorkerPool, EveryJobRunsOnceAndResultsDoNotDependOnTheThreadCount) {
  const std::map<std::size_t, double> one = runPool(1, 40);
  ASSERT_EQ(one.size(), 40u);
  for (std::size_t threads : {2u, 3u, 8u}) {
    const std::map<std::size_t, double> many = runPool(threads, 40);
    ASSERT_EQ(many.size(), 40u) << threads;
    for (const auto& [k, v] : one)  // bit for bit
      EXPECT_EQ(fnv1a(&v, sizeof v, kFnv1aOffset), fnv1a(&many.at(k), sizeof v, kFnv1aOffset));
  }
}

TEST(WorkerPool, NeverMoreThreadsThanJobsAndNoJobsFinishesAtOnce) {
  EXPECT_EQ(WorkerPool<int>(8, 3).threads(), 3u);
  EXPECT_GE(WorkerPool<int>(0, 100).threads(), 1u);
  WorkerPool<int> empty(4, 0);
  empty.start([](std::size_t) { return 0; });
  bool finished = false;
  EXPECT_TRUE(empty.collect(std::chrono::milliseconds(1000), finished).empty());
  EXPECT_TRUE(finished);
}

TEST(WorkerPool, AnOutsideStopStartsNoNewJob) {
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> started{0};
  WorkerPool<int> pool(2, 1000, &stop);
  pool.start([&](std::size_t k) {
    ++started;
    if (k == 5) stop = true;
    return static_cast<int>(k);
  });
  bool finished = false;
  std::size_t results = 0;
  while (!finished) results += pool.collect(std::chrono::milliseconds(50), finished).size();
  EXPECT_TRUE(pool.stopping());
  EXPECT_LT(started.load(), 1000u);
  EXPECT_EQ(results, started.load());  // a job that ran is never lost
}

// A job that throws (a run failing in `formsim regress`) stops the pool, and the collector gets
// the exception from join(), not the process a std::terminate from the worker thread.
TEST(WorkerPool, AJobThatThrowsStopsThePoolAndJoinRethrowsIt) {
  for (std::size_t threads : {1u, 2u}) {
    WorkerPool<int> pool(threads, 100);
    pool.start([](std::size_t k) {
      if (k == 3) throw std::runtime_error("job 3 failed");
      return static_cast<int>(k);
    });
    bool finished = false;
    std::size_t results = 0;
    while (!finished) results += pool.collect(std::chrono::milliseconds(50), finished).size();
    EXPECT_TRUE(pool.stopping());
    EXPECT_LT(results, 100u);
    try {
      pool.join();
      ADD_FAILURE() << "join() did not rethrow";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "job 3 failed");
    }
  }
}

// ---- output writer ----

// A row as the sweep hands it over: with the params of its index.
RunRow fullRow(std::uint64_t index, RunStatus status = RunStatus::ok) {
  RunRow r = row(index, status, static_cast<double>(index));
  r.seed = smoke().point(index).seed;
  r.params = smoke().values(smoke().point(index).combination);
  return r;
}

TEST(SweepOutput, RowsAreWrittenByIndexWhateverTheOrderTheyCameIn) {
  const SweepPaths p = freshPaths("output");
  SweepOutput out(p.output, sweepHeader(smoke(), ""), {{5, fullRow(5)}});
  for (std::uint64_t i : {9u, 2u, 7u, 0u})
    out.add(fullRow(i, i == 7 ? RunStatus::failed : RunStatus::ok));
  out.write();
  const SweepTable t = readSweepFile(p.output);
  std::vector<std::uint64_t> order;
  for (const RunRow& r : t.rows) order.push_back(r.index);
  EXPECT_EQ(order, (std::vector<std::uint64_t>{0, 2, 5, 7, 9}));
  EXPECT_EQ(t.rows[3].status, RunStatus::failed);
  EXPECT_EQ(t.rows[4].metrics.at("solo/m"), 9.0);
  EXPECT_EQ(t.attrs.experiment_hash, smoke().hashHex());
  EXPECT_EQ(t.attrs.run_count, 12u);
  // The file lists parameter columns by name.
  std::vector<std::string> swept = smoke().sweptKeys();
  std::sort(swept.begin(), swept.end());
  EXPECT_EQ(t.param_keys, swept);
  for (const RunRow& r : t.rows) {
    EXPECT_EQ(r.seed, smoke().point(r.index).seed);
    EXPECT_EQ(r.metrics.at("solo/m"), static_cast<double>(r.index));
  }
  // No temporary is left beside the output.
  for (const auto& e : fs::directory_iterator(fs::path(p.output).parent_path()))
    EXPECT_EQ(e.path().string().find(p.output + ".tmp"), std::string::npos) << e.path();
}

TEST(SweepOutput, SeriesMoveIntoTheOutputAndSurviveItsRewrite) {
  const SweepPaths p = freshPaths("output_series");
  // A series part: any HDF5 file with a group at its root stands for one.
  fs::create_directories(p.parts);
  {
    h5::Handle f = h5::createFile(p.part(3));
    h5::writeMatrix(f, "time", {0.0, 0.01, 0.02}, 3, 0);
  }
  SweepOutput out(p.output, sweepHeader(smoke(), ""));
  out.add(fullRow(3), SeriesRef{p.part(3), "/"});
  out.write();
  fs::remove_all(p.parts);  // from now on the series comes from the output itself
  out.add(fullRow(4));
  out.write();
  const SweepTable t = readSweepFile(p.output);
  ASSERT_EQ(t.rows.size(), 2u);
  ASSERT_EQ(t.series.size(), 1u);
  EXPECT_EQ(t.series.at(3), (SeriesRef{p.output, "/series/3"}));
  h5::Handle f = h5::openFile(p.output, false);
  EXPECT_EQ(h5::readDoubles(f, "/series/3/time"), (std::vector<double>{0.0, 0.01, 0.02}));
}

}  // namespace
}  // namespace formsim
