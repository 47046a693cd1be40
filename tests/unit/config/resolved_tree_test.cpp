// The resolved tree is written exactly as yaml-cpp's emitter writes its yaml-cpp twin (formsim
// stores and hashes that text, and a resolved scenario must not change when its storage does):
// with every kind of value, every scalar on each side of the plain/quoted line, as keys too,
// and every YAML file of the repository copied in as input.
#include "config/resolved_tree.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "config/yaml_writer.hpp"
#include "yaml_files.hpp"

namespace formsim {
namespace {

using yaml_files::emitterText;

const std::vector<std::string> kScalars = {
    "0.58", "-1",   "1e-06", "+3",    ".5",   "-.inf", ".nan", "true", "no",    "leader",
    "a_b",  "null", "Null",  "~",     "",     "-",     "--",   "-x",   "- x",   "a: b",
    "a:b",  "a #b", "#a",    "[1]",   "{a}",  "a,b",   "?",    "!tag", "&a",    "*a",
    "|",    ">",    "'q'",   "\"q\"", "%",    "@",     " x",   "x ",   "t\tab", "line\nbreak",
    "ünï",  "x=1",  "a/b",   "C:\\p", "3.0e", "0x1F"};

TEST(ResolvedTree, WrittenAsTheEmitterWritesItsYamlCppTwin) {
  ResolvedMap root = ResolvedMap::root();
  ResolvedMap scalars = root.putMap("scalars", false);
  ResolvedMap keys = root.putMap("keys", false);
  for (std::size_t i = 0; i < kScalars.size(); ++i) {
    scalars.putScalar(std::string("k").append(std::to_string(i)), kScalars[i], false);
    keys.putScalar(kScalars[i].empty() ? "empty" : kScalars[i], std::to_string(i), false);
  }
  root.putList("flow", kScalars, true, false);
  root.putList("block", kScalars, false, false);
  root.putList("empty_flow", {}, true, false);
  root.putList("empty_block", {}, false, false);
  root.putLists("points", {{"0", "1.5"}, {"-2", "1e+300"}}, false);
  root.putLists("no_points", {}, false);
  root.putMap("empty_map", false);
  ResolvedMap deep = root.putMap("a", false).putMap("b", false).putMap("c", false);
  deep.putList("v", {"1", "2"}, true, false);
  ResolvedMap copies = root.putMap("files", false);
  int copied = 0;
  const int files = yaml_files::forEachRepositoryYaml([&](const auto&, const YAML::Node& n) {
    // Only trees the emitter writes without anchors: one alias would send the whole tree to
    // the emitter (the next test), and the rest of this one would go untested.
    if (emitterText(n).find("&1") != std::string::npos) return;
    copies.putYaml(std::string("f").append(std::to_string(copied++)), YAML::Clone(n), false);
  });
  EXPECT_GT(files, 100);
  const std::string text = writeYaml(root);
  EXPECT_EQ(text, emitterText(root.toYaml()));
  EXPECT_EQ(text.find("&1"), std::string::npos);  // yaml-cpp's first anchor: there is none
  for (ResolvedMap m : {scalars, keys, deep, copies})
    EXPECT_EQ(writeYaml(m), emitterText(m.toYaml()));
}

TEST(ResolvedTree, AnInputCopyWithAnAliasIsWrittenWithTheEmittersAnchor) {
  ResolvedMap root = ResolvedMap::root();
  root.putScalar("name", "x", false);
  root.putYaml("walls", YAML::Clone(YAML::Load("- &w {closed: true}\n- *w\n")), false);
  root.putScalar("after", "1", false);
  const std::string text = writeYaml(root);
  EXPECT_EQ(text, emitterText(root.toYaml()));
  EXPECT_NE(text.find("&1"), std::string::npos) << text;
}

TEST(ResolvedTree, APutOfAKeyThatMayExistReplacesItInPlace) {
  ResolvedMap root = ResolvedMap::root();
  root.putScalar("a", "1", false);
  root.putScalar("b", "2", false);
  root.putList("a", {"3", "4"}, true, true);
  root.putScalar("c", "5", true);  // may exist, does not: appended
  EXPECT_EQ(root.size(), 3u);
  EXPECT_EQ(writeYaml(root), "a: [3, 4]\nb: 2\nc: 5");
}

TEST(ResolvedTree, ADefaultMapKeepsNothing) {
  ResolvedMap none;
  none.putScalar("a", "1", false);
  ResolvedMap child = none.putMap("m", false);
  child.putScalar("b", "2", false);
  EXPECT_FALSE(none.keeps());
  EXPECT_FALSE(child.keeps());
  EXPECT_EQ(none.size(), 0u);
  EXPECT_EQ(writeYaml(none), emitterText(YAML::Node(YAML::NodeType::Map)));
}

}  // namespace
}  // namespace formsim
