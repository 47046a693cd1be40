// Writes what the fuzzers start from that is not a shipped file (scripts/fuzz.sh copies those):
// seed files for the file harnesses, made by formsim's own writers (a run file, sweep files with
// and without series and of a shard, journals), and the dictionaries of YAML keys, generated from
// every section's schema (as `formsim list <section> --json` prints them) and from the keys of
// the YAML files named on the command line.
//
// Usage: fuzz_prepare OUT_DIR [YAML_FILE...]  ->  OUT_DIR/seeds/{h5,journal}/, OUT_DIR/dict/
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>

#include "batch/sweep.hpp"
#include "config/yaml_reader.hpp"
#include "core/config_error.hpp"
#include "fuzz_support.hpp"
#include "io/journal.hpp"
#include "io/run_file.hpp"
#include "scenario/loader.hpp"
#include "scenario/sections.hpp"
#include "sim/simulation.hpp"

using namespace formsim;
namespace fs = std::filesystem;

namespace {

void collectKeys(const YAML::Node& node, std::set<std::string>& keys) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      if (kv.first.IsScalar()) keys.insert(kv.first.Scalar());
      collectKeys(kv.second, keys);
    }
  } else if (node.IsSequence()) {
    for (const auto& v : node) collectKeys(v, keys);
  }
}

// A libFuzzer dictionary line: the token in double quotes, with \ and " and non-printing bytes
// escaped as \xNN.
std::string token(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\' || c < 0x20 || c > 0x7e) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

// libFuzzer refuses a whole dictionary for one empty token (`""`: "ParseDictionaryFile: error
// in line 1"), and the bad-input cases hold empty keys (a robot named ""): those are left out.
void writeDict(const fs::path& path, const std::set<std::string>& tokens) {
  std::ofstream out(path);
  for (const std::string& t : tokens)
    if (!t.empty()) out << token(t) << "\n";
}

SweepOptions smokeSweep(const fs::path& output) {
  SweepOptions o;
  o.experiment_file = (fuzz::sourceDir() / "experiments" / "smoke.yaml").string();
  o.output = output.string();
  o.experiment = fuzz::smokeOptions();
  o.jobs = 1;
  o.force = true;
  o.checkpoint_seconds = 0.0;
  o.progress = false;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: fuzz_prepare OUT_DIR [YAML_FILE...]\n";
    return 2;
  }
  const fs::path out = argv[1];
  const fs::path h5 = out / "seeds" / "h5";
  const fs::path journal = out / "seeds" / "journal";
  const fs::path dict = out / "dict";
  // Remade from scratch: the writers refuse to replace files a previous run left.
  for (const fs::path& d : {h5, journal, dict}) {
    fs::remove_all(d);
    fs::create_directories(d);
  }
  try {
    // Dictionaries: scenario and experiment keys (also the --set harness's dotted keys' parts).
    ControllerRegistry registry = builtinControllers();
    std::set<std::string> keys;
    for (const std::string& section : listSections())
      for (const SectionInfo& s : sectionInfo(section, registry)) {
        keys.insert(s.name);
        for (const ParamSpec& p : s.params) keys.insert(p.name);
      }
    for (int i = 2; i < argc; ++i) {
      try {
        const YAML::Node node = YAML::LoadFile(argv[i]);
        // Cases whose value contains itself or expands without bound are refused by this check
        // (as formsim refuses them); walking them for keys would never end.
        yaml::checkDuplicateKeys(node, argv[i], "");
        collectKeys(node, keys);
      } catch (const YAML::Exception&) {
        // The invalid cases include files that are not YAML; their keys are not needed.
      } catch (const ConfigError&) {
        // Nor those of the cases the key check refuses.
      }
    }
    std::set<std::string> yaml = keys;
    for (const char* t : {": ",
                          "- ",
                          "[",
                          "]",
                          "{",
                          "}",
                          ", ",
                          "\n  ",
                          "\n    ",
                          "#",
                          "~",
                          "null",
                          "true",
                          "false",
                          ".nan",
                          ".inf",
                          "-.inf",
                          "1e300",
                          "-1e300",
                          "1e-300",
                          "0x7fffffffffffffff",
                          "18446744073709551615",
                          "&a ",
                          "*a",
                          "<<: ",
                          "!!str ",
                          "\"",
                          "'",
                          "|",
                          ">"})
      yaml.insert(t);
    writeDict(dict / "yaml.dict", yaml);
    std::set<std::string> set_tokens = yaml;
    for (const char* t : {"=", ".", "robots.", "controller.", "world.", "physics.", "path."})
      set_tokens.insert(t);
    writeDict(dict / "set.dict", set_tokens);
    writeDict(
        dict / "map.dict",
        {"image: ", "resolution: ", "origin: ", "negate: ", "occupied_thresh: ", "free_thresh: ",
         "mode: ",  "trinary",      "scale",    "raw",      "image.pgm",         "P5",
         "P2",      "\n#PGM\n",     "255",      "65535",    "\n# c\n",           ".nan",
         ".inf",    "-.inf",        "1e300"});

    // A run file: eight_single for one simulated second.
    LoadOptions lo;
    lo.overrides = {"duration=1"};
    const ScenarioSpec spec = loadScenario(
        (fuzz::sourceDir() / "scenarios" / "eight_single.yaml").string(), lo, registry);
    writeRunFile((h5 / "run.h5").string(), spec, runScenario(spec, registry), true);

    // Sweep files of the smoke experiment: plain, with series, and shard 1 of 2.
    (void)runSweep(smokeSweep(h5 / "sweep.h5"));
    SweepOptions with_series = smokeSweep(h5 / "sweep_series.h5");
    with_series.series = true;
    (void)runSweep(with_series);
    SweepOptions shard = smokeSweep(h5 / "sweep_shard.h5");
    shard.shard_n = 2;
    (void)runSweep(shard);

    // Journals: every run of the plain sweep, and the same with a torn last line.
    const Experiment& x = fuzz::smokeExperiment();
    const SweepTable t = readSweepFile((h5 / "sweep.h5").string());
    {
      Journal j = Journal::create((journal / "full").string(), {x.hashHex(), "1/1", x.runCount()});
      for (const RunRow& r : t.rows) j.append(r);
    }
    {
      Journal j = Journal::create((journal / "torn").string(), {x.hashHex(), "1/1", x.runCount()});
      for (std::size_t i = 0; i + 1 < t.rows.size(); ++i) j.append(t.rows[i]);
    }
    fs::resize_file(journal / "torn", fs::file_size(journal / "torn") - 7);
    {
      Journal j =
          Journal::create((journal / "header").string(), {x.hashHex(), "1/1", x.runCount()});
    }
  } catch (const std::exception& e) {
    std::cerr << "fuzz_prepare: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
