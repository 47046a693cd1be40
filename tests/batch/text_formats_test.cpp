// formsim's text formats, each pinned here in one place: the JSON writer (io/json_writer).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/json_writer.hpp"

namespace formsim {
namespace {

using nlohmann::json;

// Every byte a hand-made JSON string gets wrong, one string each.
std::vector<std::string> adversarialStrings() {
  std::vector<std::string> out = {"",
                                  "q\"x",
                                  "back\\slash",
                                  "\\\"",
                                  "line\nbreak\r\n",
                                  "tab\there",
                                  "</script><!--",
                                  "del\x7f",
                                  "\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80",  // é € 😀
                                  std::string("nul\0inside", 10)};
  for (int c = 1; c < 0x20; ++c) out.push_back("ctl" + std::string(1, static_cast<char>(c)));
  return out;
}

// Byte strings that are not UTF-8: stray continuation, truncated, overlong, surrogate, > U+10FFFF.
const std::vector<std::string> kNotUtf8 = {
    "\xff", "a\x80z", "\xc3", "\xe2\x82", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80"};

TEST(JsonWriter, EveryStringParsesBackToItself) {
  for (const bool script_safe : {false, true}) {
    JsonWriter w(JsonWriter::Options{.script_safe = script_safe});
    w.beginObject();
    const std::vector<std::string> strings = adversarialStrings();
    for (std::size_t i = 0; i < strings.size(); ++i) w.key(strings[i]).string(strings[i]);
    w.endObject();
    const json j = json::parse(w.text());  // throws on any invalid JSON or UTF-8
    ASSERT_EQ(j.size(), strings.size());
    for (const std::string& s : strings) {
      ASSERT_TRUE(j.contains(s)) << s;
      EXPECT_EQ(j.at(s).get<std::string>(), s);
    }
    if (script_safe) {
      EXPECT_EQ(w.text().find('<'), std::string::npos) << w.text();
    }
  }
}

TEST(JsonWriter, BytesThatAreNotUtf8BecomeTheReplacementCharacter) {
  for (const std::string& bad : kNotUtf8) {
    const std::string text = jsonString("a" + bad + "b");
    const json j = json::parse(text);  // a JSON text must be UTF-8: this throws if it is not
    const std::string back = j.get<std::string>();
    EXPECT_EQ(back.front(), 'a') << text;
    EXPECT_EQ(back.back(), 'b') << text;
    EXPECT_NE(back.find("\xef\xbf\xbd"), std::string::npos) << text;  // U+FFFD
  }
}

TEST(JsonWriter, EscapesArePinned) {
  EXPECT_EQ(jsonString("plain text"), "\"plain text\"");
  EXPECT_EQ(jsonString("q\"x\\"), "\"q\\\"x\\\\\"");
  EXPECT_EQ(jsonString("\n\r\t\x01\x1f"), "\"\\n\\r\\t\\u0001\\u001f\"");
  EXPECT_EQ(jsonString("a<b"), "\"a<b\"");
  EXPECT_EQ(jsonString("a<b", true), "\"a\\u003cb\"");
  EXPECT_EQ(jsonString("\xc3\xa9<", true), "\"\xc3\xa9\\u003c\"");  // UTF-8 is kept as it is
}

TEST(JsonWriter, NumbersAreExactAndNonFiniteOnesNull) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> values = {
      0.1,     -0.0, 1.0 / 3.0, 1e300, -2.5e-310, 1e22, 42.0, std::numeric_limits<double>::max(),
      -1e-320, 7e-5};
  JsonWriter w;
  w.beginArray();
  for (const double v : values) w.number(v);
  w.number(std::nan(""));
  w.number(inf);
  w.number(-inf);
  w.endArray();
  const json j = json::parse(w.text());
  ASSERT_EQ(j.size(), values.size() + 3);
  for (std::size_t i = 0; i < values.size(); ++i) {
    // Bit for bit, but for -0: "-0" is JSON's integer zero to most parsers (JS keeps the sign).
    const double back = j[i].get<double>();
    if (values[i] == 0.0) {
      EXPECT_EQ(back, 0.0) << w.text();
    } else {
      EXPECT_EQ(std::memcmp(&back, &values[i], sizeof back), 0) << w.text();
    }
  }
  for (std::size_t i = values.size(); i < j.size(); ++i) EXPECT_TRUE(j[i].is_null()) << w.text();
  EXPECT_EQ(jsonNumber(0.1), "0.10000000000000001");
  EXPECT_EQ(jsonNumber(42.0), "42");
}

TEST(JsonWriter, PutsInEveryCommaAndNoOther) {
  JsonWriter w;
  w.beginArray();
  w.integer(1);
  w.beginArray();
  w.endArray();
  w.beginObject();
  w.endObject();
  w.beginObject();
  w.key("a").beginArray();
  w.boolean(true);
  w.boolean(false);
  w.null();
  w.endArray();
  w.key("b").numbers({1.5, 2.0});
  w.key("c").integer(18446744073709551615ull);
  w.endObject();
  w.string("z");
  w.endArray();
  EXPECT_EQ(w.text(),
            "[1,[],{},{\"a\":[true,false,null],\"b\":[1.5,2],\"c\":18446744073709551615},"
            "\"z\"]");
}

}  // namespace
}  // namespace formsim
