// MapReader's lookups and numbers give what yaml-cpp's own lookup and conversion give: the
// first entry of a key, and bit for bit the double of every numeric spelling (the decimal ones
// take a fast path, the others yaml-cpp's), with the same refusals.
#include "config/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "config/yaml_writer.hpp"

namespace formsim {
namespace {

MapReader reader(const YAML::Node& n) {
  auto source = std::make_shared<YamlSource>();
  source->file = "test.yaml";
  return MapReader(source, n, "");
}

TEST(MapReader, NumbersAreYamlCppsConversionBitForBit) {
  const std::vector<std::string> spellings = {"0",
                                              "-0",
                                              "7",
                                              "007",
                                              "-12",
                                              "0.58",
                                              "3.14159265358979323846",
                                              "1e-06",
                                              "1E+300",
                                              "-2.5e3",
                                              "1e22",
                                              "9007199254740993",
                                              "4.9406564584124654e-324",
                                              "2.2250738585072011e-308",
                                              "0.1",
                                              "123456789012345678901234567890",
                                              "1.5e-7",
                                              ".5",
                                              "+1",
                                              "5.",
                                              "1e5",
                                              "0x10",
                                              "1_000",
                                              "1e",
                                              "-",
                                              "--1",
                                              "1.2.3",
                                              ".inf",
                                              "-.inf",
                                              ".nan",
                                              "1e400",
                                              "-1e400",
                                              "1e-400",
                                              " 1",
                                              "1 ",
                                              "abc",
                                              ""};
  for (const std::string& s : spellings) {
    YAML::Node n(YAML::NodeType::Map);
    n["x"] = s;
    double want = 0.0;
    bool yaml_ok = true;
    try {
      want = n["x"].as<double>();
    } catch (const YAML::Exception&) {
      yaml_ok = false;
    }
    MapReader r = reader(n);
    if (yaml_ok && std::isfinite(want)) {
      double got = 0.0;
      ASSERT_NO_THROW(got = r.number("x", 0.0)) << "'" << s << "'";
      EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want))
          << "'" << s << "'";
    } else {
      EXPECT_THROW(r.number("x", 0.0), ConfigError) << "'" << s << "'";
    }
  }
}

TEST(MapReader, LooksUpTheKeyItWasAskedFor) {
  const YAML::Node n = YAML::Load("a: 1\nab: 2\nb: {c: 3}\n'1': 4\nnothing: ~\n");
  MapReader r = reader(n);
  EXPECT_EQ(r.number("ab", 0.0), 2.0);
  EXPECT_EQ(r.number("a", 0.0), 1.0);
  EXPECT_EQ(r.number("1", 0.0), 4.0);
  EXPECT_EQ(r.number("absent", 9.0), 9.0);
  EXPECT_TRUE(r.has("b"));
  EXPECT_FALSE(r.has("nothing"));  // null counts as absent
  EXPECT_FALSE(r.has("c"));        // not at this level
  EXPECT_EQ(r.map("b").number("c", 0.0), 3.0);
}

// The resolved tree (what run files record) holds each key once, in the order it was first
// read, with the value read last: a key read twice is replaced in place, not appended again.
TEST(MapReader, TheResolvedTreeHoldsEachKeyOnceInTheOrderRead) {
  const YAML::Node n = YAML::Load("b: 2\na: 1\nm: {c: 3}\nflag: true\nname: x\nv: [1, 2]\n");
  auto source = std::make_shared<YamlSource>();
  source->file = "test.yaml";
  ResolvedMap out = ResolvedMap::root();
  MapReader r(source, n, "", out);
  r.number("a", 0.0);
  r.number("b", 0.0);
  r.text("name", "");
  r.boolean("flag", false);
  r.numbers("v", 2);
  r.map("m").number("c", 0.0);
  r.number("absent", 5.0);
  r.number("a", 0.0);
  r.integer("absent", 6, 0, 10);
  EXPECT_EQ(writeYaml(out), "a: 1\nb: 2\nname: x\nflag: true\nv: [1, 2]\nm:\n  c: 3\nabsent: 6");
}

// A key something else already wrote into the reader's output (the loader sets the seed
// itself) is replaced, not appended a second time: the reader appends without looking only
// while every entry of its output is one it wrote.
TEST(MapReader, AKeyAnotherWriterPutIsReplacedNotRepeated) {
  const YAML::Node n = YAML::Load("seed: 4\nname: x\n");
  auto source = std::make_shared<YamlSource>();
  source->file = "test.yaml";
  ResolvedMap out = ResolvedMap::root();
  MapReader r(source, n, "", out);
  r.text("name", "");
  out.putScalar("seed", "9",
                true);  // written beside the reader, as readRunSettings does for --seed
  r.integer("seed", 1, 0, 100);
  r.text("name", "");
  r.number("extra", 2.5);
  EXPECT_EQ(writeYaml(out), "name: x\nseed: 4\nextra: 2.5");
}

}  // namespace
}  // namespace formsim
