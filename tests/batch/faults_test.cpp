// The formsim binary under faults (issue 22, docs/testing.md "Faults"): a full disk, a write,
// sync or rename that fails midway (tests/support/fault_shim.c), too little memory, the output
// folder taken away, and signals. Each must end in a message and exit 1 (or 128 + the signal),
// never a crash, and leave at the output path nothing or a complete file; a sweep resumed
// afterwards must equal an undisturbed one. The exhaustive "every k" sweep of injection points
// is scripts/inject_faults.py; here a sample of them.
//
// Suites are named so that the TSan job (^(Sweep|ResumePlan|...)\.) does not pick them up: they
// run the binary, not threads of their own.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "io/h5.hpp"
#include "io/journal.hpp"
#include "io/run_file.hpp"
#include "io/sweep_file.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;
const std::string kCli = FORMSIM_CLI;
const std::string kShim = FORMSIM_FAULT_SHIM;
const std::string kSource = FORMSIM_SOURCE_DIR;
const std::string kSmoke = kSource + "/experiments/smoke.yaml";
const std::string kSingle = kSource + "/scenarios/eight_single.yaml";  // an 800 KB run file
// The ASan build (Debug) runs formsim some ten times slower: fewer and shorter runs do there.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif

struct Ended {
  int code = -1;  // exit status (a shell reports a signal as 128 + it)
  std::string out;
};

// Runs a shell command line, stderr merged into stdout.
Ended shell(const std::string& command) {
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  Ended e;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) e.out.append(buf, n);
  const int status = pclose(p);
  e.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return e;
}

Ended formsim(const std::string& args, const std::string& env = "") {
  return shell((env.empty() ? "" : "env " + env + " ") + kCli + " " + args);
}

std::string tmp(const std::string& name) { return testing::TempDir() + name; }

// What a folder holds besides `keep`: a writer's leftovers (temporaries, half files).
std::vector<std::string> leftovers(const std::string& dir, const std::vector<std::string>& keep) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (std::find(keep.begin(), keep.end(), n) == keep.end()) names.push_back(n);
  }
  return names;
}

// A failure is a runtime failure: exit 1 with formsim's error line, not a signal.
void expectRuntimeFailure(const Ended& e, const std::string& why) {
  EXPECT_EQ(e.code, 1) << e.out;
  EXPECT_NE(e.out.find("formsim: error: "), std::string::npos) << e.out;
  if (!why.empty()) {
    EXPECT_NE(e.out.find(why), std::string::npos) << e.out;
  }
}

void expectSameRows(const SweepTable& a, const SweepTable& b) {
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i)
    EXPECT_TRUE(a.rows[i].sameResult(b.rows[i])) << "row " << i;
}

// A tmpfs of `kb` KB at <test dir>/disk, unmounted when the test ends. Needs root (CI is root).
class Tmpfs {
 public:
  explicit Tmpfs(int kb) : dir_(tmp("disk")) {
    fs::create_directories(dir_);
    if (geteuid() != 0) return;
    mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0,
                       ("size=" + std::to_string(kb) + "k").c_str()) == 0;
  }
  ~Tmpfs() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const std::string& dir() const { return dir_; }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  // More room, as when someone frees space on a full disk.
  void grow(int kb) {
    ASSERT_EQ(::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT,
                      ("size=" + std::to_string(kb) + "k").c_str()),
              0);
  }
  // Fills the disk but for about `leave` bytes, with the file "filler".
  void fill(std::size_t leave) {
    {
      std::ofstream f(path("filler"), std::ios::binary);
      const std::string block(4096, 'x');
      while (f.write(block.data(), block.size())) {
      }
    }
    const std::uintmax_t size = fs::file_size(path("filler"));
    fs::resize_file(path("filler"), size > leave ? size - leave : 0);
  }

 private:
  std::string dir_;
  bool mounted_ = false;
};

// AddressSanitizer reserves terabytes of address space for its shadow: no ulimit -v fits it.
#define REQUIRE_NO_ASAN() \
  if (kAddressSanitizer) GTEST_SKIP() << "ulimit -v cannot hold AddressSanitizer's shadow"

#define REQUIRE_TMPFS(disk) \
  if (!(disk).mounted()) GTEST_SKIP() << "needs root to mount a tmpfs (CI is root)"

// --- a full disk ---------------------------------------------------------------------------

TEST(FullDisk, RunExitsOneAndLeavesNoFile) {
  Tmpfs disk(600);
  REQUIRE_TMPFS(disk);
  expectRuntimeFailure(formsim("run " + kSingle + " -o " + disk.path("r.h5")),
                       "No space left on device");
  EXPECT_EQ(leftovers(disk.dir(), {}), std::vector<std::string>{});
}

// The reproduction: a run with particle clouds printed its error and then died of
// SIGSEGV (libhdf5's shutdown closing a file whose close had failed).
TEST(FullDisk, RunWithParticlesExitsOne) {
  Tmpfs disk(600);
  REQUIRE_TMPFS(disk);
  const Ended e = formsim("run " + kSource + "/scenarios/eight_offset_amcl.yaml --set " +
                          "robots.leader.amcl.record_particles=25 -o " + disk.path("r.h5"));
  expectRuntimeFailure(e, "cannot write " + disk.path("r.h5") + ": HDF5: cannot write");
  EXPECT_EQ(leftovers(disk.dir(), {}), std::vector<std::string>{});
}

// A sweep that fills the disk stops with exit 1 and its journal; with more room, --resume
// ends where an undisturbed sweep ends, series included.
void sweepThenResume(bool series, std::size_t leave, bool isolate = false) {
  const std::string flags =
      std::string(" -q -j 1") + (series ? " --series" : "") + (isolate ? " --isolate" : "");
  const std::string ref = tmp("ref.h5");
  ASSERT_EQ(formsim("sweep " + kSmoke + " -o " + ref + flags).code, 0);
  Tmpfs disk(600);
  REQUIRE_TMPFS(disk);
  if (leave > 0) disk.fill(leave);
  const std::string out = disk.path("s.h5");
  const Ended full = formsim("sweep " + kSmoke + " -o " + out + flags);
  expectRuntimeFailure(full, "No space left on device");
  // Nothing or a complete file: never a torn one.
  if (fs::exists(out)) {
    EXPECT_NO_THROW(h5::readEveryObject(out));
  }
  for (const std::string& n : leftovers(disk.dir(), {}))
    EXPECT_EQ(n.find(".tmp."), std::string::npos) << n;
  // The disk's failure is the sweep's, not a run's: no run is journaled as failed for it.
  for (const RunRow& r : readJournal(out + ".journal").rows)
    EXPECT_NE(r.status, RunStatus::failed) << "run " << r.index << ": " << r.message;
  fs::remove(disk.path("filler"));
  disk.grow(8192);
  const Ended resumed = formsim("sweep " + kSmoke + " -o " + out + flags + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  const SweepTable a = readSweepFile(ref), b = readSweepFile(out);
  expectSameRows(a, b);
  EXPECT_EQ(b.series.size(), series ? a.rows.size() : 0u);
  EXPECT_EQ(leftovers(disk.dir(), {"s.h5"}), std::vector<std::string>{});
}

TEST(FullDisk, SweepWithSeriesThenResumeEqualsAnUndisturbedSweep) { sweepThenResume(true, 0); }

TEST(FullDisk, SweepThenResumeEqualsAnUndisturbedSweep) { sweepThenResume(false, 12 << 10); }

// With --isolate a child writes the series part: its full disk is the sweep's failure, not a
// `failed` run (which --resume would keep).
TEST(FullDisk, IsolatedSweepWithSeriesThenResumeEqualsAnUndisturbedSweep) {
  sweepThenResume(true, 0, true);
}

// merge, export and view on a full disk: exit 1, no output, no temporary left.
TEST(FullDisk, MergeExportAndViewExitOne) {
  const std::string sweep = tmp("s.h5"), run = tmp("r.h5");
  ASSERT_EQ(formsim("sweep " + kSmoke + " -o " + sweep + " -q").code, 0);
  ASSERT_EQ(formsim("run " + kSingle + " -o " + run).code, 0);
  Tmpfs disk(600);
  REQUIRE_TMPFS(disk);
  disk.fill(0);
  for (const std::string& args :
       {"merge " + sweep + " -o " + disk.path("out"),
        "export " + sweep + " --csv -o " + disk.path("out"),
        "view " + run + " -o " + disk.path("out"), "view " + sweep + " -o " + disk.path("out")}) {
    SCOPED_TRACE(args);
    expectRuntimeFailure(formsim(args), "No space left on device");
    EXPECT_EQ(leftovers(disk.dir(), {"filler"}), std::vector<std::string>{});
  }
}

// --- a write, sync or rename that fails midway ---------------------------------------------

// How many counted calls (tests/support/fault_shim.c) `args` makes.
long countCalls(const std::string& args) {
  const std::string count = tmp("calls");
  const Ended e = formsim(args, "ASAN_OPTIONS=verify_asan_link_order=0 LD_PRELOAD=" + kShim +
                                    " FORMSIM_FAULT_COUNT=" + count);
  EXPECT_EQ(e.code, 0) << e.out;
  std::ifstream in(count);
  long n = 0;
  in >> n;
  return n;
}

// k = 1, 2, the middle, the last three and `random` seeded at random: the sample the suite runs
// (scripts/inject_faults.py tries every k).
std::vector<long> sample(long n, unsigned seed, int random = 3) {
  if (kAddressSanitizer) return {1, n / 2, n};
  std::vector<long> ks = {1, 2, n / 2, n - 2, n - 1, n};
  std::mt19937 rng(seed);
  for (int i = 0; i < random; ++i) ks.push_back(1 + static_cast<long>(rng() % n));
  std::vector<long> kept;
  for (long k : ks)
    if (k >= 1 && k <= n && std::find(kept.begin(), kept.end(), k) == kept.end()) kept.push_back(k);
  return kept;
}

std::string fault(long k, const char* error) {
  return "ASAN_OPTIONS=verify_asan_link_order=0 LD_PRELOAD=" + kShim +
         " FORMSIM_FAULT_AT=" + std::to_string(k) + " FORMSIM_FAULT_ERRNO=" + error;
}

TEST(FaultInjection, RunFailsCleanlyAtEveryCallSampled) {
  const std::string dir = tmp("out"), out = dir + "/r.h5";
  fs::create_directories(dir);
  const std::string args = "run " + kSingle + " -o " + out;
  const long n = countCalls(args + " --force");
  ASSERT_GT(n, 3);
  const RunFileInfo ref = readRunFile(out);
  fs::remove(out);
  for (const char* error : {"EIO", "EACCES"}) {
    for (long k : sample(n, 1)) {
      SCOPED_TRACE(std::string(error) + " at call " + std::to_string(k) + " of " +
                   std::to_string(n));
      expectRuntimeFailure(formsim(args, fault(k, error)), error == std::string("EIO")
                                                               ? "Input/output error"
                                                               : "Permission denied");
      // Only the folder's sync comes after the rename: then the file is there and whole.
      if (fs::exists(out)) {
        EXPECT_EQ(k, n);
        EXPECT_NO_THROW(h5::readEveryObject(out));
        EXPECT_EQ(readRunFile(out).metrics, ref.metrics);
        fs::remove(out);
      }
      EXPECT_EQ(leftovers(dir, {}), std::vector<std::string>{});
    }
  }
}

TEST(FaultInjection, SweepResumesToTheSameRunsAfterAFailureAtEveryCallSampled) {
  const std::string ref = tmp("ref.h5"), dir = tmp("out"), out = dir + "/s.h5";
  fs::create_directories(dir);
  const std::string args = "sweep " + kSmoke + " -o " + out + " -q -j 1 --series";
  const long n = countCalls(args);
  fs::rename(out, ref);
  const SweepTable want = readSweepFile(ref);
  for (long k : sample(n, 2, 1)) {
    SCOPED_TRACE("EIO at call " + std::to_string(k) + " of " + std::to_string(n));
    expectRuntimeFailure(formsim(args, fault(k, "EIO")), "Input/output error");
    if (fs::exists(out)) {
      EXPECT_NO_THROW(h5::readEveryObject(out));
    }
    const Ended resumed = formsim(args + " --resume");
    ASSERT_EQ(resumed.code, 0) << resumed.out;
    const SweepTable got = readSweepFile(out);
    expectSameRows(want, got);
    EXPECT_EQ(got.series.size(), want.rows.size());
    EXPECT_EQ(leftovers(dir, {"s.h5"}), std::vector<std::string>{});
    fs::remove(out);
  }
}

TEST(FaultInjection, MergeExportAndViewFailCleanlyAtEveryCallSampled) {
  const std::string sweep = tmp("s.h5"), dir = tmp("out"), out = dir + "/o";
  ASSERT_EQ(formsim("sweep " + kSmoke + " -o " + sweep + " -q").code, 0);
  fs::create_directories(dir);
  for (const std::string& args :
       {"merge " + sweep + " -o " + out, "export " + sweep + " --csv -o " + out,
        "view " + sweep + " -o " + out}) {
    const long n = countCalls(args);
    fs::remove(out);
    for (long k : sample(n, 3, 1)) {
      SCOPED_TRACE(args + ": EACCES at call " + std::to_string(k) + " of " + std::to_string(n));
      expectRuntimeFailure(formsim(args, fault(k, "EACCES")), "Permission denied");
      if (k < n) {
        EXPECT_FALSE(fs::exists(out));
      }
      fs::remove(out);
      EXPECT_EQ(leftovers(dir, {}), std::vector<std::string>{});
    }
  }
}

// --- too little memory ----------------------------------------------------------------------

// Under `ulimit -v` a 1,000-robot run died of an uncaught std::bad_alloc (exit 134): the heap's
// 64 MB growth step alone failed before any command ran.
TEST(OutOfMemory, ARunSaysOutOfMemoryAndExitsOne) {
  REQUIRE_NO_ASAN();
  const std::string swarm = tmp("swarm.yaml");
  ASSERT_EQ(formsim("generate swarm --robots 1000 -o " + swarm).code, 0);
  expectRuntimeFailure(shell("ulimit -v 30000; " + kCli + " run " + swarm + " -o " + tmp("s.h5")),
                       "formsim: error: out of memory");
  EXPECT_FALSE(fs::exists(tmp("s.h5")));
}

// A run that does not fit is failed; the sweep goes on with the next, which fits.
TEST(OutOfMemory, ASweepFailsTheRunThatDoesNotFitAndGoesOn) {
  REQUIRE_NO_ASAN();
  const std::string x = tmp("oom.yaml");
  std::ofstream(x) << "name: oom\nbase: " << kSource
                   << "/scenarios/eight_single_amcl.yaml\n"
                      "set: {robots.solo.amcl.record_particles: 25}\n"
                      // 3000 s of clouds reserve about 1.2 GB up front; 2 s, 0.8 MB.
                      "sweep: {grid: {duration: [3000, 2, 3000, 2]}}\nseeds: 1\n";
  const Ended e =
      shell("ulimit -v 300000; " + kCli + " sweep " + x + " -o " + tmp("oom.h5") + " -q -j 1");
  ASSERT_EQ(e.code, 0) << e.out;
  const SweepTable t = readSweepFile(tmp("oom.h5"));
  ASSERT_EQ(t.rows.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(t.rows[i].status, i % 2 == 0 ? RunStatus::failed : RunStatus::ok) << i;
    if (i % 2 == 0) {
      EXPECT_EQ(t.rows[i].message, "out of memory");
    }
  }
}

// --- the output folder taken away during a sweep -------------------------------------------

pid_t spawn(const std::vector<std::string>& args, const std::string& log,
            const std::string& as_user = "") {
  std::vector<std::string> argv;
  if (!as_user.empty())
    argv = {"/usr/bin/setpriv", "--reuid=" + as_user, "--regid=" + as_user, "--clear-groups"};
  argv.push_back(kCli);
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* f = std::fopen(log.c_str(), "w");
    dup2(fileno(f), 1);
    dup2(fileno(f), 2);
    std::vector<char*> c;
    for (std::string& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    execv(c[0], c.data());
    _exit(127);
  }
  return pid;
}

int waitCode(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::size_t lines(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

bool waitForLines(const std::string& path, std::size_t n) {
  for (int i = 0; i < 20000; ++i) {
    if (lines(path) >= n) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

// 240 runs of 20 simulated seconds on one thread, each journaled with an fdatasync: about a
// second, long enough to be caught in the middle (a run alone takes about a millisecond); 48
// of 10 s under ASan.
const std::vector<std::string> kLong = {
    "--seeds", kAddressSanitizer ? "8" : "40",
    "--set",   kAddressSanitizer ? "duration=10" : "duration=20",
    "-j",      "1",
    "-q"};

std::vector<std::string> longSweep(const std::string& out) {
  std::vector<std::string> a = {"sweep", kSmoke, "-o", out};
  a.insert(a.end(), kLong.begin(), kLong.end());
  return a;
}

void removeFolderMidSweep(bool replace_by_file) {
  const std::string dir = tmp("out"), out = dir + "/s.h5", log = tmp("log");
  fs::create_directories(dir);
  const pid_t pid = spawn(longSweep(out), log);
  ASSERT_TRUE(waitForLines(out + ".journal", 3));
  fs::remove_all(dir);
  if (replace_by_file) std::ofstream(dir) << "not a folder\n";
  EXPECT_EQ(waitCode(pid), 1) << slurp(log);
  EXPECT_NE(slurp(log).find("was removed while the sweep ran"), std::string::npos) << slurp(log);
}

TEST(OutputFolder, RemovedDuringASweepExitsOne) { removeFolderMidSweep(false); }

TEST(OutputFolder, ReplacedByAFileDuringASweepExitsOne) { removeFolderMidSweep(true); }

// Read-only for the user formsim runs as (root writes anyway, so the sweep runs as nobody):
// the journal keeps the runs, the output cannot be written (exit 1), and --resume once the
// folder is writable again ends as an undisturbed sweep.
TEST(OutputFolder, MadeReadOnlyDuringASweepExitsOneThenResumes) {
  if (geteuid() != 0 || !fs::exists("/usr/bin/setpriv")) GTEST_SKIP() << "needs root and setpriv";
  const std::string dir = tmp("out"), out = dir + "/s.h5", log = tmp("log"), ref = tmp("ref.h5");
  std::vector<std::string> ref_args = longSweep(ref);
  std::string joined;
  for (const std::string& a : ref_args) joined += " " + a;
  ASSERT_EQ(formsim(joined.substr(1)).code, 0);
  fs::create_directories(dir);
  ASSERT_EQ(::chown(dir.c_str(), 65534, 65534), 0);
  // nobody must reach the folder through the test's own.
  for (fs::path p = dir; p != p.root_path(); p = p.parent_path())
    if (fs::status(p).permissions() == fs::perms::none) GTEST_SKIP();
  const pid_t pid = spawn(longSweep(out), log, "65534");
  if (!waitForLines(out + ".journal", 3)) {
    kill(pid, SIGKILL);
    waitCode(pid);
    GTEST_SKIP() << "nobody cannot run formsim here: " << slurp(log);
  }
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                           fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  EXPECT_EQ(waitCode(pid), 1) << slurp(log);
  EXPECT_NE(slurp(log).find("Permission denied"), std::string::npos) << slurp(log);
  EXPECT_FALSE(fs::exists(out));
  fs::permissions(dir, fs::perms::owner_write, fs::perm_options::add);
  std::vector<std::string> resume = longSweep(out);
  resume.push_back("--resume");
  const pid_t again = spawn(resume, log, "65534");
  ASSERT_EQ(waitCode(again), 0) << slurp(log);
  expectSameRows(readSweepFile(ref), readSweepFile(out));
}

// --- signals --------------------------------------------------------------------------------

// SIGTERM, SIGINT and SIGHUP at seeded random moments of a sweep: exit 128 + the signal, and
// the journal resumes to the runs of an undisturbed sweep.
TEST(Signals, AtRandomMomentsOfASweepResumeToIdenticalRuns) {
  const std::string ref = tmp("ref.h5"), out = tmp("s.h5"), log = tmp("log");
  std::string joined;
  for (const std::string& a : longSweep(ref)) joined += " " + a;
  ASSERT_EQ(formsim(joined.substr(1)).code, 0);
  const SweepTable want = readSweepFile(ref);
  std::mt19937 rng(22);
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    SCOPED_TRACE(strsignal(sig));
    fs::remove(out);
    fs::remove(out + ".journal");
    const pid_t pid = spawn(longSweep(out), log);
    ASSERT_TRUE(waitForLines(out + ".journal", 1 + rng() % 12));
    std::this_thread::sleep_for(std::chrono::milliseconds(rng() % 50));
    kill(pid, sig);
    const int code = waitCode(pid);
    // 0 only when the sweep was already done: then there is nothing to resume.
    EXPECT_TRUE(code == 128 + sig || (code == 0 && !fs::exists(out + ".journal")))
        << code << ": " << slurp(log);
    std::vector<std::string> resume = longSweep(out);
    resume.push_back("--resume");
    ASSERT_EQ(waitCode(spawn(resume, log)), 0) << slurp(log);
    expectSameRows(want, readSweepFile(out));
  }
}

// The same at random moments of a run, a merge and a view: 128 + the signal (or 0 when it came
// after the end), and at the output path nothing or the complete file; no temporary and no
// probe of the output folder left (a signal between creating and removing one left it).
TEST(Signals, AtRandomMomentsOfARunAndAMergeLeaveNothingOrTheWholeFile) {
  const std::string sweep = tmp("s.h5"), out = tmp("o.h5"), log = tmp("log");
  ASSERT_EQ(formsim("sweep " + kSmoke + " -o " + sweep + " -q --series").code, 0);
  std::mt19937 rng(29);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", kSource + "/scenarios/eight_offset_amcl.yaml", "-o", out},
        std::vector<std::string>{"merge", sweep, "-o", out},
        std::vector<std::string>{"view", sweep, "-o", out}}) {
    for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
      SCOPED_TRACE(args[0] + " " + strsignal(sig));
      fs::remove(out);
      const pid_t pid = spawn(args, log);
      std::this_thread::sleep_for(std::chrono::milliseconds(rng() % 400));
      kill(pid, sig);
      const int code = waitCode(pid);
      EXPECT_TRUE(code == 128 + sig || code == 0) << code << ": " << slurp(log);
      if (code == 0) {
        EXPECT_TRUE(fs::exists(out));
      }
      if (fs::exists(out) && args[0] == "view") {
        const std::string page = slurp(out);
        EXPECT_EQ(page.substr(page.size() - std::min<std::size_t>(page.size(), 8)), "</html>\n");
      } else if (fs::exists(out)) {
        EXPECT_NO_THROW(h5::readEveryObject(out));
      }
      EXPECT_EQ(leftovers(testing::TempDir(), {"s.h5", "o.h5", "log"}), std::vector<std::string>{});
    }
  }
}

}  // namespace
}  // namespace formsim
