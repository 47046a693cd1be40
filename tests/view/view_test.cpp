// formsim view's packer (src/view): the data block's arrays against the run file they came
// from, the quantization bound, the particle caps, and the command's refusals.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "io/h5.hpp"
#include "io/run_file.hpp"
#include "robot/volksbot.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"
#include "support/run_cli.hpp"
#include "view/json_writer.hpp"
#include "view/pack.hpp"
#include "view/page.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;
using testing_support::runCli;

const std::string kScenarios = std::string(FORMSIM_SOURCE_DIR) + "/scenarios/";

std::string tmp(const std::string& name) { return ::testing::TempDir() + "/" + name; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::uint8_t> unbase64(const std::string& s) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::vector<std::uint8_t> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char c : s) {
    const int v = value(c);
    if (v < 0) break;  // padding
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>((acc >> bits) & 0xff));
    }
  }
  return out;
}

// A typed array of the data block as doubles (i16 dequantized), with its shape.
struct Array {
  std::vector<std::size_t> shape;
  std::vector<double> values;
  std::vector<double> scale;  // i16 only
};
Array decode(const YAML::Node& n) {
  Array a;
  for (const auto& d : n["shape"]) a.shape.push_back(d.as<std::size_t>());
  const std::vector<std::uint8_t> bytes = unbase64(n["b64"].as<std::string>());
  const std::string dtype = n["dtype"].as<std::string>();
  const auto read = [&](auto zero) {
    using T = decltype(zero);
    EXPECT_EQ(bytes.size() % sizeof(T), 0u);
    for (std::size_t i = 0; i + sizeof(T) <= bytes.size(); i += sizeof(T)) {
      T v;
      std::memcpy(&v, &bytes[i], sizeof(T));
      a.values.push_back(static_cast<double>(v));
    }
  };
  if (dtype == "f64") read(double{});
  if (dtype == "f32") read(float{});
  if (dtype == "u8") read(std::uint8_t{});
  if (dtype == "u32") read(std::uint32_t{});
  if (dtype == "i16") {
    read(std::int16_t{});
    const std::size_t cols = n["scale"].size();
    for (std::size_t c = 0; c < cols; ++c) a.scale.push_back(n["scale"][c].as<double>());
    for (std::size_t i = 0; i < a.values.size(); ++i)
      a.values[i] = a.values[i] * a.scale[i % cols] + n["offset"][i % cols].as<double>();
  }
  return a;
}

std::size_t product(const std::vector<std::size_t>& shape) {
  std::size_t n = 1;
  for (const std::size_t d : shape) n *= d;
  return n;
}

// A 5 s run of the offset follower (two robots), written once for the suite.
class ViewPack : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // The suite's base folder (the build tree's test_tmp/), shared by the suite's tests.
    run_ = ::testing::TempDir() + "/view_suite_run." + std::to_string(::getpid()) + ".h5";
    const auto r =
        runCli("run " + kScenarios + "eight_offset.yaml --set duration=5 -o " + run_ + " --force");
    ASSERT_EQ(r.code, 0) << r.out;
  }
  static void TearDownTestSuite() { fs::remove(run_); }
  static std::string run_;
};
std::string ViewPack::run_;

TEST(ViewJson, Base64MatchesRfc4648Vectors) {
  const auto b = [](const std::string& s) {
    return view::base64({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()});
  };
  EXPECT_EQ(b(""), "");
  EXPECT_EQ(b("f"), "Zg==");
  EXPECT_EQ(b("fo"), "Zm8=");
  EXPECT_EQ(b("foo"), "Zm9v");
  EXPECT_EQ(b("foob"), "Zm9vYg==");
  EXPECT_EQ(b("fooba"), "Zm9vYmE=");
  EXPECT_EQ(b("foobar"), "Zm9vYmFy");
}

TEST(ViewJson, StringsCannotEndTheScriptElement) {
  const std::string s = view::jsonString("a</script><b>\"\\\n\x01");
  EXPECT_EQ(s.find('<'), std::string::npos);
  EXPECT_EQ(s, "\"a\\u003c/script>\\u003cb>\\\"\\\\\\n\\u0001\"");
}

TEST(ViewJson, QuantizationStaysWithinHalfAStep) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> x(-37.0, 81.0), th(-M_PI, M_PI);
  std::vector<double> v;
  for (int i = 0; i < 3000; ++i) {
    v.push_back(x(gen));
    v.push_back(x(gen) * 0.01);
    v.push_back(th(gen));
  }
  v[4] = std::nan("");
  const view::Quantization q = view::quantizationOf(v, 3);
  const std::vector<std::int16_t> raw = view::quantize(v, q);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isnan(v[i])) {
      EXPECT_EQ(raw[i], -32768);
      continue;
    }
    const double back = raw[i] * q.scale[i % 3] + q.offset[i % 3];
    ASSERT_LE(std::abs(back - v[i]), 0.5 * q.scale[i % 3] * (1 + 1e-9)) << i;
  }
  // About 118 m over 65534 steps: under 2 mm.
  EXPECT_LT(q.scale[0], 0.002);
}

TEST_F(ViewPack, ArraysHoldTheFileValuesInTheirShapes) {
  const YAML::Node d = YAML::Load(view::packRunFile(run_));
  EXPECT_EQ(d["kind"].as<std::string>(), "run");
  EXPECT_EQ(d["provenance"]["scenario_name"].as<std::string>(), "eight_offset");
  EXPECT_EQ(d["provenance"]["seed"].as<std::uint64_t>(), 1u);

  const h5::Handle f = h5::openFile(run_, false);
  const std::vector<double> time = h5::readDoubles(f, "time");
  const Array t = decode(d["run"]["time"]);
  ASSERT_EQ(t.shape, std::vector<std::size_t>{time.size()});
  EXPECT_EQ(t.values, time);
  EXPECT_EQ(d["run"]["frame_stride"].as<int>(), 1);

  const YAML::Node robots = d["run"]["robots"];
  ASSERT_EQ(robots.size(), 2u);
  // Scenario order: the leader first, as the file names it.
  EXPECT_EQ(robots[0]["name"].as<std::string>(), "leader");
  const YAML::Node fol = robots[1];
  EXPECT_EQ(fol["name"].as<std::string>(), "follower");
  EXPECT_EQ(fol["leader"].as<std::string>(), "leader");
  EXPECT_EQ(fol["formation_kind"].as<std::string>(), "offset");
  // The true size comes from the scenario (the Volksbot default).
  EXPECT_DOUBLE_EQ(fol["length"].as<double>(), 0.58);
  EXPECT_DOUBLE_EQ(fol["width"].as<double>(), 0.52);

  const h5::Handle g = h5::openGroup(f, "robots/follower");
  const std::vector<double> truth = h5::readDoubles(g, "truth");
  const std::vector<double> target = h5::readDoubles(g, "formation_target");
  const Array tr = decode(fol["truth"]);
  ASSERT_EQ(tr.shape, (std::vector<std::size_t>{time.size(), 3}));
  for (std::size_t i = 0; i < truth.size(); ++i)
    ASSERT_EQ(tr.values[i], static_cast<double>(static_cast<float>(truth[i]))) << i;
  // The derived series as recorded, to float precision (the page's arrays are f32).
  const std::vector<double> recorded = h5::readDoubles(g, "target_distance");
  const Array to_target = decode(fol["target_distance"]);
  ASSERT_EQ(to_target.shape, std::vector<std::size_t>{time.size()});
  for (std::size_t k = 0; k < time.size(); ++k)
    ASSERT_EQ(to_target.values[k], static_cast<double>(static_cast<float>(recorded[k]))) << k;
  // Ground-truth localization: no error recorded, none shown, and nothing missing.
  EXPECT_FALSE(h5::exists(g, "localization_error"));
  EXPECT_FALSE(fol["localization_error"]);
  EXPECT_FALSE(fol["not_recorded"]);
  const Array path = decode(robots[0]["path"]);
  EXPECT_EQ(path.shape.size(), 2u);
  EXPECT_EQ(path.shape[1], 2u);
  EXPECT_GT(path.shape[0], 10u);
  EXPECT_GT(d["run"]["metrics"]["follower"]["distance_travelled"].as<double>(), 0.5);
}

// A run file whose derived series are not what recomputing them from the poses gives: the page
// holds the recorded values (a packer that recomputes fails), and a file without them (as
// formsim wrote before recording them) gets no such curve, and the robot says what it lacks.
TEST(ViewDerived, ThePageHoldsTheRecordedSeriesAndNeverRecomputesThem) {
  ControllerRegistry registry = builtinControllers();
  LoadOptions options;
  options.overrides = {"duration=3"};
  const ScenarioSpec spec = loadScenario(kScenarios + "eight_offset_amcl.yaml", options, registry);
  RunResult result = runScenario(spec, registry);
  for (RobotResult& r : result.robots)
    for (Series& s : r.series)
      if (s.derived)
        for (std::size_t k = 0; k < s.data.size(); ++k)
          s.data[k] = 10.0 + static_cast<double>(k % 7);  // nothing a pose difference gives
  const std::string edited = tmp("derived_edited.h5"), old = tmp("derived_old.h5");
  writeRunFile(edited, spec, result, true);
  for (RobotResult& r : result.robots)
    std::erase_if(r.series, [](const Series& s) { return s.derived; });
  writeRunFile(old, spec, result, true);

  const YAML::Node page = YAML::Load(view::packRunFile(edited));
  std::size_t checked = 0;
  for (const YAML::Node& robot : page["run"]["robots"]) {
    const std::string name = robot["name"].as<std::string>();
    SCOPED_TRACE(name);
    const RobotResult& r = result.robots[name == "leader" ? 0 : 1];
    for (const char* key : {"localization_error", "target_distance"}) {
      if (!robot[key]) continue;
      const Array a = decode(robot[key]);
      ASSERT_EQ(product(a.shape), result.time.size());
      ASSERT_EQ(a.values.size(), result.time.size());
      for (std::size_t k = 0; k < a.values.size(); ++k)
        ASSERT_EQ(a.values[k], 10.0 + static_cast<double>(k % 7)) << key << " " << k;
      ++checked;
    }
    EXPECT_EQ(r.name, name);
    EXPECT_FALSE(robot["not_recorded"]);
  }
  EXPECT_EQ(checked, 3u);  // both robots' localization_error, the follower's target_distance

  const YAML::Node before = YAML::Load(view::packRunFile(old));
  for (const YAML::Node& robot : before["run"]["robots"]) {
    const std::string name = robot["name"].as<std::string>();
    SCOPED_TRACE(name);
    EXPECT_FALSE(robot["localization_error"] || robot["target_distance"]);
    std::vector<std::string> missing;
    for (const YAML::Node& m : robot["not_recorded"]) missing.push_back(m.as<std::string>());
    if (name == "follower")
      EXPECT_EQ(missing, (std::vector<std::string>{"localization_error", "target_distance"}));
    else
      EXPECT_EQ(missing, std::vector<std::string>{"localization_error"});
  }
  fs::remove(edited);
  fs::remove(old);
}

TEST_F(ViewPack, LongRunsAreStridedInTimeAndCrowdsQuantized) {
  view::PackLimits limits;
  limits.max_pose_samples = 200;  // 2 robots: 100 frames at most
  limits.max_detailed_robots = 1;
  const YAML::Node d = YAML::Load(view::packRunFile(run_, limits));
  const Array t = decode(d["run"]["time"]);
  EXPECT_LE(t.values.size(), 101u);
  const h5::Handle f = h5::openFile(run_, false);
  const std::vector<double> time = h5::readDoubles(f, "time");
  EXPECT_EQ(t.values.back(), time.back());  // the last record is always kept
  const std::size_t stride = d["run"]["frame_stride"].as<std::size_t>();
  EXPECT_EQ(t.values[1], time[stride]);
  const YAML::Node fol = d["run"]["robots"][1];
  EXPECT_FALSE(fol["detailed"].as<bool>());
  EXPECT_FALSE(fol["formation_distance"]);
  const Array tr = decode(fol["truth"]);
  ASSERT_EQ(fol["truth"]["dtype"].as<std::string>(), "i16");
  const std::vector<double> truth = h5::readDoubles(h5::openGroup(f, "robots/follower"), "truth");
  for (std::size_t k = 0; k + 1 < t.values.size(); ++k)
    for (int c = 0; c < 3; ++c)
      ASSERT_LE(std::abs(tr.values[k * 3 + c] - truth[k * stride * 3 + c]),
                0.5 * tr.scale[c] * (1 + 1e-9));
}

TEST_F(ViewPack, ParticlesAreCappedPerFrameAndContactsAndWaitsRead) {
  // The opt-in datasets of the particle recording, added to a copy of the run.
  const std::string path = tmp("with_particles.h5");
  fs::copy_file(run_, path);
  const std::vector<std::size_t> counts = {1000, 120, 640};
  {
    const h5::Handle f = h5::openFile(path, true);
    const h5::Handle g = h5::openGroup(f, "robots/follower");
    std::vector<std::uint64_t> offset{0};
    std::vector<double> pose, weight;
    for (const std::size_t n : counts) {
      for (std::size_t i = 0; i < n; ++i) {
        pose.insert(pose.end(), {0.001 * static_cast<double>(i), -1.0, 0.5});
        weight.push_back(static_cast<double>(i + 1));
      }
      offset.push_back(offset.back() + n);
    }
    h5::writeMatrix(g, "particle_time", {0.5, 1.0, 1.5}, 3, 0);
    h5::writeU64(g, "particle_offset", offset);
    h5::writeMatrix(g, "particle_pose", pose, pose.size() / 3, 3);
    h5::writeMatrix(g, "particle_weight", weight, weight.size(), 0);
    h5::writeMatrix(g, "contact_time", {1.25, 3.5}, 2, 0);
    const std::size_t n = h5::readDoubles(f, "time").size();
    std::vector<double> waiting(n, 0.0);
    for (std::size_t k = 100; k < 150; ++k) waiting[k] = 1.0;
    h5::writeMatrix(g, "waiting", waiting, n, 0);
  }
  const YAML::Node fol = YAML::Load(view::packRunFile(path))["run"]["robots"][1];
  const YAML::Node p = fol["particles"];
  ASSERT_TRUE(p) << "particles not packed";
  const Array offset = decode(p["offset"]);
  EXPECT_EQ(offset.values, (std::vector<double>{0, 300, 420, 720}));
  const Array pose = decode(p["pose"]);
  ASSERT_EQ(pose.shape, (std::vector<std::size_t>{720, 3}));
  // Evenly strided over the whole set: the first frame's last kept particle is near its end.
  EXPECT_NEAR(pose.values[299 * 3], 0.001 * (299 * 1000 / 300), 0.002);
  const Array w = decode(p["weight"]);
  EXPECT_EQ(w.values[0], std::round(255.0 / 1000.0));
  // A budget of two sets of 300 keeps the first and the last set.
  view::PackLimits small;
  small.layer_bytes = 2 * 7 * 300;
  const YAML::Node ps = YAML::Load(view::packRunFile(path, small))["run"]["robots"][1]["particles"];
  EXPECT_EQ(decode(ps["offset"]).values, (std::vector<double>{0, 300, 600}));
  EXPECT_EQ(decode(ps["time"]).values, (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(ps["recorded_frames"].as<int>(), 3);
  EXPECT_EQ(fol["contacts"].size(), 2u);
  EXPECT_DOUBLE_EQ(fol["contacts"][1].as<double>(), 3.5);
  ASSERT_EQ(fol["waits"].size(), 1u);
  EXPECT_NEAR(fol["waits"][0][0].as<double>(), 1.0, 1e-9);  // the record before row 100
  EXPECT_NEAR(fol["waits"][0][1].as<double>(), 1.5, 1e-9);  // row 149 ends at 1.50 s
}

TEST_F(ViewPack, CommandWritesAPageAndKeepsAnExistingOneWithoutForce) {
  const std::string page = tmp("run.html");
  auto r = runCli("view " + run_ + " -o " + page);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string html = slurp(page);
  EXPECT_NE(html.find("<script id=\"formsim-data\" type=\"application/json\">{\"kind\":\"run\""),
            std::string::npos);
  EXPECT_NE(html.find("FV.createReplay"), std::string::npos);
  // Self-contained: nothing is fetched from anywhere.
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("@FORMSIM_"), std::string::npos);

  std::ofstream(page) << "keep me";
  r = runCli("view " + run_ + " -o " + page);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(page), std::string::npos) << r.out;
  EXPECT_EQ(slurp(page), "keep me");
  r = runCli("view " + run_ + " -o " + page + " --force");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(slurp(page), "keep me");
  // Never the input itself, even with --force.
  const std::string before = slurp(run_);
  r = runCli("view " + run_ + " -o " + run_ + " --force");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("is the input file"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(run_), before);
}

// The page draws what /scene holds and never reads the recorded scenario text: with that text
// no YAML any more (naming a plugin that a load would refuse) and a body edited in /scene, the
// page shows the edited sizes and warns of nothing.
TEST_F(ViewPack, DrawsFromTheSceneNeverFromTheScenarioText) {
  const std::string run = tmp("scene_only.h5");
  fs::copy_file(run_, run, fs::copy_options::overwrite_existing);
  {
    const h5::Handle f = h5::openFile(run, true);
    h5::removeAttr(f, "scenario");
    h5::writeAttr(f, "scenario", std::string("plugins: [") + FORMSIM_PLUGIN_NO_ENTRY + "]\n{{[");
    const h5::Handle body = h5::openGroup(f, "scene/robots/body");
    h5::remove(body, "length");
    h5::writeMatrix(body, "length", {0.9, 0.4}, 2, 0);
    h5::writeAttr(h5::openObject(body, "length"), "type", std::string("number"));
  }
  const YAML::Node d = YAML::Load(view::packRunFile(run));
  const YAML::Node robots = d["run"]["robots"];
  ASSERT_EQ(robots.size(), 2u);
  EXPECT_EQ(robots[0]["name"].as<std::string>(), "leader");  // scenario order, from /scene
  EXPECT_EQ(robots[0]["length"].as<double>(), 0.9);
  EXPECT_EQ(robots[1]["length"].as<double>(), 0.4);
  EXPECT_EQ(d["run"]["warnings"].size(), 0u) << d["run"]["warnings"];
}

// A file of formsim 0.1.0 has no /scene: it still gives a page, which says what it could not draw.
TEST(ViewCommand, FileWithoutSceneGivesAPageThatSaysWhatIsMissing) {
  const YAML::Node d = YAML::Load(
      view::packRunFile(std::string(FORMSIM_SOURCE_DIR) + "/tests/data/invalid/h5/old_run.h5"));
  const YAML::Node warnings = d["run"]["warnings"];
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].as<std::string>().find("no /scene"), std::string::npos);
  EXPECT_NE(warnings[0].as<std::string>().find("default size"), std::string::npos);
  EXPECT_NE(warnings[0].as<std::string>().find("no world"), std::string::npos);
  ASSERT_GE(d["run"]["robots"].size(), 1u);
  EXPECT_EQ(d["run"]["robots"][0]["length"].as<double>(), VolksbotParams{}.length);
  EXPECT_EQ(d["run"]["world"]["boxes"].size(), 0u);
  EXPECT_FALSE(d["run"]["world"]["map"]);
}

// A sweep that changes the world: each series replays in its own run's world, not the base's.
TEST(ViewCommand, EachSweepSeriesIsDrawnWithItsOwnScene) {
  const std::string exp = tmp("boxes_exp.yaml");
  std::ofstream(exp) << "name: boxes\nbase: " << kScenarios << "eight_single.yaml\n"
                     << "set: {duration: 1}\nsweep:\n  zip:\n"
                     << "    world.boxes: [[{center: [5, 5], size: [1, 1]}], "
                        "[{center: [-5, 4], size: [2, 1]}, {center: [0, 9], size: [1, 3]}]]\n"
                     << "    robots.solo.body.length: [0.4, 0.7]\n";
  const std::string sweep = tmp("boxes_sweep.h5");
  const auto r = runCli("sweep " + exp + " --series -q --force -o " + sweep);
  ASSERT_EQ(r.code, 0) << r.out;
  const YAML::Node d = YAML::Load(view::packSweepFile(sweep));
  const YAML::Node s0 = d["series"]["0"], s1 = d["series"]["1"];
  ASSERT_TRUE(s0 && s1);
  ASSERT_EQ(s0["world"]["boxes"].size(), 1u);
  EXPECT_EQ(s0["world"]["boxes"][0]["center"][0].as<double>(), 5.0);
  ASSERT_EQ(s1["world"]["boxes"].size(), 2u);
  EXPECT_EQ(s1["world"]["boxes"][0]["center"][0].as<double>(), -5.0);
  EXPECT_EQ(s1["world"]["boxes"][1]["size"][1].as<double>(), 3.0);
  EXPECT_EQ(s0["robots"][0]["length"].as<double>(), 0.4);
  EXPECT_EQ(s1["robots"][0]["length"].as<double>(), 0.7);
  EXPECT_EQ(s1["warnings"].size(), 0u);
}

// The page's data block is JSON whatever the file's texts hold: a hand-edited run file whose
// scenario name and path carry quotes, backslashes, control characters, "</script>" and bytes
// that are not UTF-8 still gives a block that a strict parser reads, and one <script> element.
TEST_F(ViewPack, AwkwardTextsInTheFileGiveADataBlockThatParses) {
  const std::string run = tmp("awkward_texts.h5");
  fs::copy_file(run_, run, fs::copy_options::overwrite_existing);
  // Bytes given to Python as \x escapes, so that no shell or C++ quoting is involved.
  const std::string edit =
      "/usr/bin/python3 -c \"import h5py, numpy, sys; f = h5py.File(sys.argv[1], 'r+'); "
      "odd = b'q\\\"x \\\\\\\\ </script><!-- tab\\x09 nl\\x0a cr\\x0d \\x01\\x1f \\xc3\\xa9 "
      "\\xff'; "
      "[f.attrs.__delitem__(k) for k in ('scenario_name', 'scenario_file')]; "
      "f.attrs['scenario_name'] = numpy.bytes_(odd); "
      "f.attrs['scenario_file'] = numpy.bytes_(b'/odd/' + odd + b'.yaml')\" " +
      run;
  ASSERT_EQ(std::system(edit.c_str()), 0) << edit;
  const std::string expected =
      "q\"x \\ </script><!-- tab\t nl\n cr\r \x01\x1f \xc3\xa9 \xef\xbf\xbd";

  const nlohmann::json packed = nlohmann::json::parse(view::packRunFile(run));
  EXPECT_EQ(packed["provenance"]["scenario_name"], expected);
  EXPECT_EQ(packed["provenance"]["scenario_file"], "/odd/" + expected + ".yaml");

  const std::string page = tmp("awkward_texts.html");
  const auto r = runCli("view " + run + " -o " + page + " --force");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string html = slurp(page);
  const std::string open = "<script id=\"formsim-data\" type=\"application/json\">";
  const std::size_t from = html.find(open);
  ASSERT_NE(from, std::string::npos);
  const std::size_t to = html.find("</script>", from);
  const nlohmann::json block =
      nlohmann::json::parse(html.substr(from + open.size(), to - from - open.size()));
  EXPECT_EQ(block, packed);
}

TEST(ViewCommand, RefusesFilesThatAreNotFormsimFilesNamingThem) {
  const std::string text = tmp("not_hdf5.h5");
  std::ofstream(text) << "hello";
  auto r = runCli("view " + text + " -o " + tmp("x.html"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(text), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(tmp("x.html")));
  // A file of formsim 0.1.0 still views; damaged where 0.1.0's reader crashed libhdf5, it is
  // exit 2 from the child's read (tests/data/invalid/h5/cases.yaml, old_run_info_crash_2233).
  const std::string old_run = tmp("old_run.h5");
  fs::copy_file(std::string(FORMSIM_SOURCE_DIR) + "/tests/data/invalid/h5/old_run.h5", old_run);
  r = runCli("view " + old_run + " -o " + tmp("old.html"));
  EXPECT_EQ(r.code, 0) << r.out;
  {
    std::fstream f(old_run, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(2233);
    const char c = static_cast<char>(f.get() ^ 0xff);
    f.seekp(2233);
    f.put(c);
  }
  r = runCli("view " + old_run + " -o " + tmp("damaged.html"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(old_run + ": not a readable formsim run or sweep file"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(tmp("damaged.html")));
  r = runCli("view " + tmp("missing.h5") + " -o " + tmp("z.html"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("missing.h5"), std::string::npos) << r.out;
}

TEST(ViewCommand, SweepPageHoldsTheRunsTableAndSeriesReplays) {
  const std::string sweep = tmp("smoke.h5");
  auto r = runCli("sweep " + std::string(FORMSIM_SOURCE_DIR) +
                  "/experiments/smoke.yaml --set duration=1 --series -q -o " + sweep);
  ASSERT_EQ(r.code, 0) << r.out;
  const YAML::Node d = YAML::Load(view::packSweepFile(sweep));
  EXPECT_EQ(d["kind"].as<std::string>(), "sweep");
  EXPECT_EQ(d["rows"].as<std::size_t>(), 12u);
  EXPECT_EQ(d["status"].size(), 12u);
  ASSERT_EQ(d["params"].size(), 2u);
  EXPECT_EQ(decode(d["params"][0]["values"]).values.size(), 12u);
  EXPECT_TRUE(d["metrics"]["solo/distance_travelled"]);
  EXPECT_EQ(d["series_recorded"].as<std::size_t>(), 12u);
  const YAML::Node run0 = d["series"]["0"];
  ASSERT_TRUE(run0);
  EXPECT_EQ(run0["robots"][0]["name"].as<std::string>(), "solo");
  EXPECT_GT(decode(run0["time"]).values.size(), 50u);
  // Series replays are capped in frames (here 60 of the 101 records of a 1 s run).
  view::PackLimits few;
  few.series_frames = 60;
  const YAML::Node capped = YAML::Load(view::packSweepFile(sweep, few))["series"]["0"];
  EXPECT_LE(decode(capped["time"]).values.size(), 61u);
  EXPECT_GE(decode(capped["time"]).values.size(), 50u);
  EXPECT_EQ(runCli("view " + sweep).code, 0);
  EXPECT_TRUE(fs::exists(tmp("smoke.html")));
}

}  // namespace
}  // namespace formsim
