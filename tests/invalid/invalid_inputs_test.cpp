// The bad-input suite: every case runs the formsim binary on one invalid input and checks the
// promise made to users: the expected exit code, a message naming the file, line and key, no
// output left behind, and never a crash or a hang (a child killed by a signal or by the time
// limit fails the case whatever the exit code it was expected to give).
//
// Cases live in tests/data/invalid/<group>/, in two forms (docs/testing.md):
//  - a case file: any *.yaml in a group folder whose first lines carry `# expect: TEXT` (and
//    optionally `# line: N`, `# exit: N`, `# args: ...`). By default formsim runs
//    `validate FILE` and must exit 2 with "FILE:N:" and TEXT in its output.
//  - cases.yaml in a group folder: a list of cases with args, files written first, set-up
//    commands, byte corruption, hand edits of HDF5 objects, expected fragments and files that
//    must stay absent.
// Placeholders in args and paths: {here} (the group folder), {tmp} (a fresh folder per case,
// removed when the case passes), {src} (the checkout), {file} (a case file's path).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "io/h5.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;
const std::string kCli = FORMSIM_CLI;
const std::string kSource = FORMSIM_SOURCE_DIR;
const fs::path kRoot = fs::path(kSource) / "tests/data/invalid";

struct Corruption {
  std::string file;
  long offset = 0;  // negative: from the end
  unsigned xor_mask = 0xff;
  long truncate = -1;  // >= 0: cut the file to this many bytes instead
};

// A hand edit of an HDF5 file, as a user with h5py would make one (checksums stay valid, unlike
// a flipped byte): remove an object or an attribute, copy an object, set an attribute, or
// replace a dataset by other doubles or strings.
struct H5Edit {
  std::string file;
  std::string remove;                // an object's path
  std::string copy, to;              // an object's path and where its copy goes
  std::string object, attr;          // set (or with `drop`, remove) attribute `attr` of it
  std::optional<std::uint64_t> u64;  // its new value: one of these three
  std::optional<double> number;
  std::optional<std::string> text;
  bool drop = false;
  std::string dataset;  // replaced by `doubles` or `strings`
  std::optional<std::vector<double>> doubles;
  std::optional<std::vector<std::string>> strings;
};

struct Case {
  std::string name;    // <group>.<case>, the gtest parameter name
  std::string origin;  // where it is defined, for failure messages
  fs::path here;
  std::vector<std::string> args;
  std::map<std::string, std::string> files;  // written into {tmp} first
  std::map<std::string, std::string> copy;   // source path -> name in {tmp}, copied first
  std::vector<std::vector<std::string>> setup;
  std::vector<Corruption> corrupt;
  std::vector<H5Edit> edit;
  int exit = 2;
  std::vector<std::string> expect;  // fragments that must all appear in stdout+stderr
  std::vector<std::string> absent;  // paths that must not exist afterwards
  std::vector<std::string> intact;  // paths whose bytes must be unchanged by the failing command
  double timeout = 60;
};

std::string gtestName(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

std::vector<std::string> splitArgs(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string word;
  while (in >> word) out.push_back(word);
  return out;
}

// A case file states its expectation in leading comment lines.
Case readCaseFile(const fs::path& file, const std::string& group) {
  Case c;
  c.name = gtestName(group + "." + file.stem().string());
  c.origin = file.string();
  c.here = file.parent_path();
  c.args = {"validate", "{file}"};
  int line = 0;
  std::ifstream in(file);
  std::string l;
  std::string text;
  while (std::getline(in, l) && l.rfind('#', 0) == 0) {
    auto value = [&](const char* key) -> const char* {
      const std::size_t n = std::strlen(key);
      return l.compare(0, n, key) == 0 ? l.c_str() + n : nullptr;
    };
    if (const char* v = value("# expect: ")) text = v;
    if (const char* v = value("# line: ")) line = std::stoi(v);
    if (const char* v = value("# exit: ")) c.exit = std::stoi(v);
    if (const char* v = value("# args: ")) c.args = splitArgs(v);
  }
  if (!text.empty()) c.expect.push_back(text);
  c.expect.push_back(line > 0 ? file.filename().string() + ":" + std::to_string(line) + ":"
                              : file.filename().string());
  c.absent.push_back("{tmp}/out.h5");
  return c;
}

std::vector<std::string> strings(const YAML::Node& n) {
  std::vector<std::string> out;
  if (!n) return out;
  if (n.IsScalar()) return {n.as<std::string>()};
  for (const auto& e : n) out.push_back(e.as<std::string>());
  return out;
}

std::vector<Case> readManifest(const fs::path& file, const std::string& group) {
  std::vector<Case> out;
  const YAML::Node root = YAML::LoadFile(file.string());
  for (const auto& n : root) {
    Case c;
    c.name = gtestName(group + "." + n["name"].as<std::string>());
    c.origin = file.string() + ":" + std::to_string(n.Mark().line + 1);
    c.here = file.parent_path();
    c.args = strings(n["args"]);
    if (n["files"])
      for (const auto& f : n["files"])
        c.files[f.first.as<std::string>()] = f.second.as<std::string>();
    if (n["copy"])
      for (const auto& f : n["copy"])
        c.copy[f.first.as<std::string>()] = f.second.as<std::string>();
    if (n["setup"])
      for (const auto& s : n["setup"]) c.setup.push_back(strings(s));
    if (n["corrupt"])
      for (const auto& k : n["corrupt"]) {
        Corruption x;
        x.file = k["file"].as<std::string>();
        if (k["offset"]) x.offset = k["offset"].as<long>();
        if (k["xor"]) x.xor_mask = k["xor"].as<unsigned>();
        if (k["truncate"]) x.truncate = k["truncate"].as<long>();
        c.corrupt.push_back(x);
      }
    if (n["edit"])
      for (const auto& k : n["edit"]) {
        H5Edit e;
        const auto text = [&](const char* key) {
          return k[key] ? k[key].as<std::string>() : std::string();
        };
        e.file = text("file");
        e.remove = text("remove");
        e.copy = text("copy");
        e.to = text("to");
        e.object = text("object");
        e.attr = text("attr");
        e.dataset = text("dataset");
        e.drop = k["drop"] && k["drop"].as<bool>();
        if (k["u64"]) e.u64 = k["u64"].as<std::uint64_t>();
        if (k["number"]) e.number = k["number"].as<double>();
        if (k["text"]) e.text = k["text"].as<std::string>();
        if (k["doubles"]) e.doubles = k["doubles"].as<std::vector<double>>();
        if (k["strings"]) e.strings = k["strings"].as<std::vector<std::string>>();
        c.edit.push_back(std::move(e));
      }
    if (n["exit"]) c.exit = n["exit"].as<int>();
    c.expect = strings(n["expect"]);
    c.absent = strings(n["absent"]);
    c.intact = strings(n["intact"]);
    if (n["timeout"]) c.timeout = n["timeout"].as<double>();
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Case> allCases() {
  std::vector<Case> out;
  if (!fs::is_directory(kRoot)) return out;
  std::vector<fs::path> groups;
  for (const auto& g : fs::directory_iterator(kRoot))
    if (g.is_directory()) groups.push_back(g.path());
  std::sort(groups.begin(), groups.end());
  for (const fs::path& g : groups) {
    const std::string group = g.filename().string();
    std::vector<fs::path> files;
    for (const auto& f : fs::directory_iterator(g)) files.push_back(f.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      if (f.filename() == "cases.yaml") {
        for (Case& c : readManifest(f, group)) out.push_back(std::move(c));
      } else if (f.extension() == ".yaml") {
        std::ifstream in(f);
        std::string first;
        std::getline(in, first);
        if (first.rfind("# expect: ", 0) == 0) out.push_back(readCaseFile(f, group));
      }
    }
  }
  return out;
}

struct Outcome {
  bool timed_out = false;
  int signal = 0;  // the child died of this signal
  int code = -1;
  std::string out;
};

// Runs formsim with argv, collecting stdout and stderr together, killing it after `timeout` s.
Outcome runCli(const std::vector<std::string>& args, const fs::path& cwd, double timeout) {
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    dup2(pipe_fd[1], 1);
    dup2(pipe_fd[1], 2);
    close(pipe_fd[0]);
    close(pipe_fd[1]);
    if (chdir(cwd.c_str()) != 0) _exit(127);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(kCli.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(kCli.c_str(), argv.data());
    _exit(127);
  }
  close(pipe_fd[1]);
  Outcome o;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  char buf[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      o.timed_out = true;
      kill(-pid, SIGKILL);
      break;
    }
    pollfd p{pipe_fd[0], POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(std::min<long>(left.count(), 1000))) <= 0) continue;
    const ssize_t n = read(pipe_fd[0], buf, sizeof buf);
    if (n <= 0) break;
    if (o.out.size() < (1u << 20)) o.out.append(buf, static_cast<std::size_t>(n));
  }
  close(pipe_fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  if (WIFEXITED(status)) o.code = WEXITSTATUS(status);
  return o;
}

std::string expand(std::string s, const Case& c, const fs::path& tmp) {
  const std::pair<std::string, std::string> subs[] = {{"{here}", c.here.string()},
                                                      {"{tmp}", tmp.string()},
                                                      {"{src}", kSource},
                                                      {"{file}", c.origin}};
  for (const auto& [key, value] : subs)
    for (std::size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
  return s;
}

std::vector<std::string> expand(const std::vector<std::string>& v, const Case& c,
                                const fs::path& tmp) {
  std::vector<std::string> out;
  for (const std::string& s : v) out.push_back(expand(s, c, tmp));
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void applyCorruption(const Corruption& k, const fs::path& file) {
  std::string bytes = slurp(file);
  ASSERT_FALSE(bytes.empty()) << file;
  if (k.truncate >= 0) {
    bytes.resize(std::min<std::size_t>(bytes.size(), static_cast<std::size_t>(k.truncate)));
  } else {
    const long at = k.offset >= 0 ? k.offset : static_cast<long>(bytes.size()) + k.offset;
    ASSERT_TRUE(at >= 0 && at < static_cast<long>(bytes.size())) << file << " offset " << at;
    bytes[static_cast<std::size_t>(at)] ^= static_cast<char>(k.xor_mask);
  }
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

void applyEdit(const H5Edit& e, const fs::path& file) {
  const h5::Handle f = h5::openFile(file.string(), true);
  if (!e.remove.empty()) h5::remove(f, e.remove);
  if (!e.copy.empty()) h5::copy(f, e.copy, f, e.to);
  if (!e.attr.empty()) {
    const h5::Handle obj = h5::openObject(f, e.object);
    if (h5::hasAttr(obj, e.attr)) h5::removeAttr(obj, e.attr);
    if (e.u64) h5::writeAttr(obj, e.attr, *e.u64);
    if (e.number) h5::writeAttr(obj, e.attr, *e.number);
    if (e.text) h5::writeAttr(obj, e.attr, *e.text);
  }
  if (!e.dataset.empty()) {
    // The column keeps its attributes (a parameter's `type`), as an edit in place would.
    const fs::path p(e.dataset);
    const h5::Handle parent = h5::openGroup(f, p.parent_path().string());
    const std::string name = p.filename().string();
    const h5::Handle old = h5::openObject(parent, name);
    const bool typed = h5::hasAttr(old, "type");
    const std::string type = typed ? h5::readStringAttr(old, "type") : "";
    h5::remove(parent, name);
    if (e.doubles) h5::writeMatrix(parent, name, *e.doubles, e.doubles->size(), 0);
    if (e.strings) h5::writeStrings(parent, name, *e.strings);
    if (typed) h5::writeAttr(h5::openObject(parent, name), "type", type);
  }
  h5::flush(f);
}

// gtest names a failing parameter by this instead of dumping its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.origin; }

class InvalidInput : public testing::TestWithParam<Case> {};

TEST_P(InvalidInput, FailsCleanly) {
  const Case& c = GetParam();
  const fs::path tmp = fs::path(testing::TempDir()) / ("invalid_" + c.name);
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  for (const auto& [name, text] : c.files)
    std::ofstream(tmp / name, std::ios::binary) << expand(text, c, tmp);
  // Binary fixtures (an HDF5 file of an older formsim) are damaged in a copy, never in place.
  for (const auto& [from, name] : c.copy) fs::copy_file(expand(from, c, tmp), tmp / name);
  for (const auto& s : c.setup) {
    const Outcome o = runCli(expand(s, c, tmp), tmp, 300);
    ASSERT_EQ(o.code, 0) << c.origin << ": set-up command failed:\n" << o.out;
  }
  for (const Corruption& k : c.corrupt) applyCorruption(k, expand(k.file, c, tmp));
  for (const H5Edit& e : c.edit) applyEdit(e, expand(e.file, c, tmp));
  std::map<std::string, std::string> before;
  for (const std::string& p : expand(c.intact, c, tmp)) before[p] = slurp(p);

  const Outcome o = runCli(expand(c.args, c, tmp), tmp, c.timeout);
  EXPECT_FALSE(o.timed_out) << c.origin << ": no answer within " << c.timeout << " s";
  EXPECT_EQ(o.signal, 0) << c.origin << ": killed by signal " << strsignal(o.signal) << "\n"
                         << o.out;
  EXPECT_EQ(o.code, c.exit) << c.origin << "\n" << o.out;
  for (const std::string& e : expand(c.expect, c, tmp))
    EXPECT_NE(o.out.find(e), std::string::npos) << c.origin << ": want '" << e << "' in\n" << o.out;
  for (const std::string& p : expand(c.absent, c, tmp))
    EXPECT_FALSE(fs::exists(p)) << c.origin << ": " << p << " was written";
  for (const auto& [p, bytes] : before)
    EXPECT_TRUE(slurp(p) == bytes) << c.origin << ": " << p << " was changed";
  if (!HasFailure()) fs::remove_all(tmp);
}

INSTANTIATE_TEST_SUITE_P(Suite, InvalidInput, testing::ValuesIn(allCases()),
                         [](const testing::TestParamInfo<Case>& p) { return p.param.name; });

// The suite is only as good as its size: the issue asks for at least this many cases, and a
// broken manifest reader must not pass by finding none.
TEST(InvalidInputSuite, HasItsCases) { EXPECT_GE(allCases().size(), FORMSIM_MIN_INVALID_CASES); }

}  // namespace
}  // namespace formsim
