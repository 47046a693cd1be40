// End to end: the formsim binary runs a scenario, writes HDF5, and the file reads back.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "io/h5.hpp"
#include "io/version.hpp"
#include "scenario/sections.hpp"
#include "support/run_cli.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;
const std::string kScenarios = std::string(FORMSIM_SOURCE_DIR) + "/scenarios/";

using Result = testing_support::CliResult;
Result run(const std::string& args) { return testing_support::runCli(args); }

std::string tempPath(const std::string& name) {
  const std::string p = testing::TempDir() + "/formsim_cli_" + name;
  fs::remove(p);
  return p;
}

TEST(Cli, RunWritesAReadableRunFile) {
  const std::string out = tempPath("run.h5");
  const Result r = run("run " + kScenarios + "eight_single.yaml -o " + out + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  h5::Handle f = h5::openFile(out, false);
  const std::vector<double> time = h5::readDoubles(f, "/time");
  const std::vector<double> truth = h5::readDoubles(f, "/robots/solo/truth");
  const std::vector<double> cmd = h5::readDoubles(f, "/robots/solo/cmd");
  ASSERT_GT(time.size(), 6000u);
  EXPECT_EQ(truth.size(), 3 * time.size());
  EXPECT_EQ(cmd.size(), 2 * time.size());
  EXPECT_NEAR(time[1] - time[0], 0.01, 1e-12);
  EXPECT_NE(h5::readStringAttr(f, "scenario").find("type: giovanni"), std::string::npos);
  EXPECT_FALSE(h5::readStringAttr(f, "git_revision").empty());
  // The printed JSON metric equals the stored one.
  const double rms = h5::readDoubles(f, "/metrics/solo/tracking_error_rms")[0];
  const std::size_t at = r.out.find("\"tracking_error_rms\":");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_DOUBLE_EQ(std::stod(r.out.substr(at + 21)), rms);
  EXPECT_LT(rms, 0.03);
  // The robot starts at P(0,0) heading 45 degrees; the file records it.
  EXPECT_NEAR(truth[0], 0.0, 0.01);
  EXPECT_NEAR(truth[2], 0.785398, 0.01);
}

TEST(Cli, VersionPrintsTheVersionAndTheRevisionThatFilesRecord) {
  const Result r = run("--version");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out, std::string("formsim ") + kVersion + " (git " + kGitRevision + ")\n");
  // A semantic version and git's 12-digit short hash (or "unknown" outside a checkout).
  EXPECT_TRUE(std::regex_match(
      r.out, std::regex(R"(formsim \d+\.\d+\.\d+ \(git ([0-9a-f]{12}|unknown)\)\n)")))
      << r.out;
  // The revision --version names is the one a run file records.
  const std::string out = tempPath("version.h5");
  ASSERT_EQ(run("run " + kScenarios + "eight_single.yaml -o " + out + " --set duration=1").code, 0);
  h5::Handle f = h5::openFile(out, false);
  EXPECT_EQ(h5::readStringAttr(f, "git_revision"), kGitRevision);
  EXPECT_EQ(h5::readStringAttr(f, "formsim_version"), kVersion);
}

TEST(Cli, SetAndSeedOverrideAndAreRecorded) {
  const std::string out = tempPath("set.h5");
  const Result r = run("run " + kScenarios + "eight_single.yaml -o " + out +
                       " --seed 5 --set robots.solo.controller.speed=0.2 --set duration=5");
  ASSERT_EQ(r.code, 0) << r.out;
  h5::Handle f = h5::openFile(out, false);
  EXPECT_NE(h5::readStringAttr(f, "scenario").find("speed: 0.2"), std::string::npos);
  EXPECT_EQ(h5::readDoubles(f, "/time").size(), 500u);
}

TEST(Cli, BadInputExitsWithTwoAndWritesNothing) {
  const std::string out = tempPath("bad.h5");
  const Result r = run("run " + std::string(FORMSIM_SOURCE_DIR) +
                       "/tests/data/invalid/scenario/unknown_key.yaml -o " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("unknown_key.yaml:9: key 'robots.solo.controller.spede'"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(out));
  const Result set = run("run " + kScenarios + "eight_single.yaml -o " + out + " --set nokey");
  EXPECT_EQ(set.code, 2) << set.out;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run("run").code, 2);
}

TEST(Cli, ExistingOutputIsKeptWithoutForce) {
  const std::string out = tempPath("keep.h5");
  std::ofstream(out) << "precious";
  const Result r = run("run " + kScenarios + "eight_single.yaml -o " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--force"), std::string::npos);
  std::ifstream in(out);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "precious");
  EXPECT_EQ(
      run("run " + kScenarios + "eight_single.yaml --set duration=1 -o " + out + " --force").code,
      0);
  // No temporary file is left beside it.
  for (const auto& e : fs::directory_iterator(fs::path(out).parent_path()))
    EXPECT_EQ(e.path().string().find(out + ".tmp"), std::string::npos);
}

TEST(Cli, ValidateAndList) {
  EXPECT_EQ(run("validate " + kScenarios + "eight_single.yaml").code, 0);
  const Result l = run("list controllers");
  EXPECT_EQ(l.code, 0);
  EXPECT_NE(l.out.find("giovanni"), std::string::npos);
  EXPECT_NE(l.out.find("beta"), std::string::npos);
}

}  // namespace
}  // namespace formsim

namespace formsim {
namespace {

TEST(Cli, BadPluginsAreRefusedClearly) {
  const std::string out = tempPath("plugin.h5");
  const std::string scen = kScenarios + "eight_single.yaml -o " + out;
  const Result missing = run("run " + scen + " --set plugins=[/no/such/plugin.so]");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("plugin not found"), std::string::npos) << missing.out;
  const Result no_entry =
      run("run " + scen + " --set plugins=[" + std::string(FORMSIM_PLUGIN_NO_ENTRY) + "]");
  EXPECT_EQ(no_entry.code, 2);
  EXPECT_NE(no_entry.out.find("lacks the entry point"), std::string::npos) << no_entry.out;
  const Result taken =
      run("run " + scen + " --set plugins=[" + std::string(FORMSIM_PLUGIN_TAKEN_NAME) + "]");
  EXPECT_EQ(taken.code, 2);
  EXPECT_NE(taken.out.find("'giovanni' is already registered"), std::string::npos) << taken.out;
  EXPECT_FALSE(fs::exists(out));
}

// What formsim prints on stdout alone (stderr dropped): the text a JSON consumer reads.
std::string stdoutOf(const std::string& args, int& code) {
  FILE* p = popen((std::string(FORMSIM_CLI) + " " + args + " 2>/dev/null").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

// A second, independent parser: Python's json module on the bytes decoded as strict UTF-8.
bool pythonParses(const std::string& text) {
  FILE* p = popen(
      "/usr/bin/python3 -c 'import json, sys; json.loads(sys.stdin.buffer.read().decode()); "
      "print(\"ok\")' >/dev/null 2>&1",
      "w");
  std::fwrite(text.data(), 1, text.size(), p);
  const int status = pclose(p);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// Every command that prints JSON prints JSON that parses, also when a string holds quotes,
// backslashes, control characters, "</script>" or bytes that are not UTF-8 (a plugin's texts).
TEST(Cli, EveryJsonItPrintsParses) {
  using nlohmann::json;
  int code = 0;
  // run --json: each metric as in the file, NaN as null.
  const std::string out = tempPath("json.h5");
  const std::string metrics = stdoutOf(
      "run " + kScenarios + "eight_offset_amcl.yaml --set duration=2 -o " + out + " --json", code);
  ASSERT_EQ(code, 0) << metrics;
  EXPECT_TRUE(pythonParses(metrics)) << metrics;
  const json m = json::parse(metrics);
  h5::Handle f = h5::openFile(out, false);
  std::size_t values = 0;
  for (const auto& [robot, robot_metrics] : m.items())
    for (const auto& [name, value] : robot_metrics.items()) {
      const double stored = h5::readDoubles(f, "/metrics/" + robot + "/" + name)[0];
      if (std::isnan(stored)) {
        EXPECT_TRUE(value.is_null()) << robot << "/" << name;
      } else {
        EXPECT_EQ(value.get<double>(), stored) << robot << "/" << name;
      }
      ++values;
    }
  EXPECT_GT(values, 10u);
  // list --json, every section.
  for (const std::string& section : listSections()) {
    const std::string text = stdoutOf("list " + section + " --json", code);
    ASSERT_EQ(code, 0) << section;
    EXPECT_TRUE(pythonParses(text)) << section;
    const json j = json::parse(text);
    ASSERT_TRUE(j.is_array()) << section;
    EXPECT_FALSE(j.empty()) << section;
    EXPECT_TRUE(j[0]["params"].is_array()) << section;
  }
  // A plugin's descriptions with every awkward byte.
  const std::string text =
      stdoutOf("list controllers --json --plugin " + std::string(FORMSIM_PLUGIN_ODD_TEXT), code);
  ASSERT_EQ(code, 0) << text;
  EXPECT_TRUE(pythonParses(text)) << text;
  const json j = json::parse(text);
  const json* odd = nullptr;
  for (const json& c : j)
    if (c["name"] == "odd_text") odd = &c;
  ASSERT_NE(odd, nullptr) << text;
  const std::string description = (*odd)["description"].get<std::string>();
  EXPECT_EQ(description.rfind("description q\"x back\\slash </script> tab\tnewline\nreturn\r", 0),
            0u)
      << description;
  EXPECT_NE(description.find(std::string("\x01\x02\x03")), std::string::npos);
  EXPECT_NE(description.find("\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80"), std::string::npos);
  EXPECT_NE(description.find("\xef\xbf\xbd"), std::string::npos);  // U+FFFD for \xff
  ASSERT_EQ((*odd)["params"].size(), 2u);
  EXPECT_EQ((*odd)["params"][1]["default"], "a\"b");
}

// Every combination of a sweep is loaded from the base with its plugins, into a copy of the
// registry the base was loaded into: a plugin loaded already is not registered a second time.
TEST(Cli, SweepsAScenarioWithAPlugin) {
  const std::string dir = tempPath("plugin_sweep");
  fs::create_directories(dir);
  std::ifstream in(kScenarios + "eight_single.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The controller's section ends the file: odd_text takes gain and mode, not giovanni's keys.
  const std::size_t at = text.find("type: giovanni\n");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string::npos, "type: odd_text\n");
  const std::size_t duration = text.find("duration: 120");
  ASSERT_NE(duration, std::string::npos);
  text.replace(duration, 13, "duration: 5");
  std::ofstream(dir + "/base.yaml") << "plugins: [" << FORMSIM_PLUGIN_ODD_TEXT << "]\n" << text;
  std::ofstream(dir + "/x.yaml") << "base: base.yaml\nseeds: 2\nsweep:\n  grid:\n"
                                 << "    robots.solo.controller.gain: [0.5, 1.5]\n";
  for (const char* jobs : {"1", "2"}) {
    const std::string out = dir + "/sweep_" + jobs + ".h5";
    const Result r = run("sweep " + dir + "/x.yaml -o " + out + " -j " + jobs);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("4 ok"), std::string::npos) << r.out;
  }
}

TEST(Cli, ListShowsEveryBuiltInWithParameters) {
  const Result l = run("list controllers");
  for (const char* type : {"giovanni", "leader", "distance_follower", "offset_follower"})
    EXPECT_NE(l.out.find(std::string(type) + " - "), std::string::npos) << type;
  EXPECT_NE(l.out.find("head_margin"), std::string::npos);
  EXPECT_NE(l.out.find("m/s"), std::string::npos);
}

}  // namespace
}  // namespace formsim
