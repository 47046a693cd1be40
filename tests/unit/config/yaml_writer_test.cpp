// writeYaml writes exactly what yaml-cpp's emitter writes (formsim stores and hashes that text):
// on every YAML file in the repository that parses, on trees built in code as the loader builds
// the resolved scenario, and on scalars chosen to sit on each side of the plain/quoted line.
#include "config/yaml_writer.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "yaml_files.hpp"

namespace formsim {
namespace {

using yaml_files::emitterText;

TEST(YamlWriter, SameTextAsTheEmitterForEveryYamlFileHere) {
  const int files = yaml_files::forEachRepositoryYaml([](const auto& path, const YAML::Node& n) {
    EXPECT_EQ(writeYaml(n), emitterText(n)) << path;
  });
  EXPECT_GT(files, 100);
}

TEST(YamlWriter, SameTextForScalarsOnBothSidesOfPlain) {
  const std::vector<std::string> scalars = {"0.58",
                                            "-1",
                                            "1e-06",
                                            "+3",
                                            ".5",
                                            "-.inf",
                                            ".nan",
                                            "true",
                                            "no",
                                            "leader",
                                            "a_b.c",
                                            "null",
                                            "Null",
                                            "NULL",
                                            "~",
                                            "",
                                            "-",
                                            "--",
                                            "-x",
                                            "- x",
                                            "a: b",
                                            "a:b",
                                            "a #b",
                                            "a#b",
                                            "#a",
                                            "[1]",
                                            "{a}",
                                            "a,b",
                                            "?",
                                            "?a",
                                            "!tag",
                                            "&a",
                                            "*a",
                                            "|",
                                            ">",
                                            "'q'",
                                            "\"q\"",
                                            "%",
                                            "@",
                                            "`",
                                            " lead",
                                            "trail ",
                                            "tab\there",
                                            "line\nbreak",
                                            "ünï",
                                            std::string(1025, 'x'),
                                            std::string(1024, 'y'),
                                            "x=1",
                                            "a/b",
                                            "C:\\path"};
  YAML::Node block(YAML::NodeType::Map), flow_seq(YAML::NodeType::Sequence);
  flow_seq.SetStyle(YAML::EmitterStyle::Flow);
  YAML::Node flow_map(YAML::NodeType::Map);
  flow_map.SetStyle(YAML::EmitterStyle::Flow);
  YAML::Node block_seq(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < scalars.size(); ++i) {
    const std::string& s = scalars[i];
    const std::string index = std::to_string(i);
    block[std::string("k").append(index)] = s;
    block[s.empty() ? std::string("empty") : s] = i;  // as a key too
    flow_seq.push_back(s);
    flow_map[std::string("f").append(index)] = s;
    block_seq.push_back(s);
  }
  YAML::Node root(YAML::NodeType::Map);
  root["block"] = block;
  root["flow_seq"] = flow_seq;
  root["flow_map"] = flow_map;
  root["block_seq"] = block_seq;
  root["numbers"] = std::vector<double>{0.1, 1e300, -2.5};
  root["nothing"] = YAML::Node(YAML::NodeType::Null);
  root["empty_map"] = YAML::Node(YAML::NodeType::Map);
  root["empty_seq"] = YAML::Node(YAML::NodeType::Sequence);
  for (const YAML::Node& n : {root, block, flow_seq, flow_map, block_seq})
    EXPECT_EQ(writeYaml(n), emitterText(n));
}

TEST(YamlWriter, ANodeReachedTwiceIsWrittenWithTheEmittersAnchor) {
  YAML::Node shared(YAML::NodeType::Map);
  shared["type"] = "leader";
  YAML::Node root(YAML::NodeType::Map);
  root["a"] = shared;
  root["b"] = shared;
  const std::string text = writeYaml(root);
  EXPECT_EQ(text, emitterText(root));
  EXPECT_NE(text.find('&'), std::string::npos) << text;
  // And from a file with an alias.
  const YAML::Node parsed = YAML::Load("x: &c {type: leader}\ny: *c\n");
  EXPECT_EQ(writeYaml(parsed), emitterText(parsed));
}

}  // namespace
}  // namespace formsim
