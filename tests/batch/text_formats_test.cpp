// formsim's text formats, each pinned here in one place: the JSON writer (io/json_writer), the
// CSV writer and reader (io/csv) and the run row's record and summary (io/run_row_text).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/config_error.hpp"
#include "io/csv.hpp"
#include "io/json_writer.hpp"
#include "io/run_row_text.hpp"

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

// ---------------------------------------------------------------------------------------------
// CSV

std::vector<std::vector<std::string>> readAll(const std::string& text,
                                              const CsvReader::Options& options = {}) {
  std::istringstream in(text);
  CsvReader reader(in, "test.csv", options);
  std::vector<std::vector<std::string>> out;
  for (std::vector<std::string> f; reader.next(f);) out.push_back(f);
  return out;
}

TEST(CsvFormat, FieldsAreQuotedWhereRfc4180NeedsItAndNowhereElse) {
  EXPECT_EQ(csvField("plain"), "plain");
  EXPECT_EQ(csvField(""), "");
  EXPECT_EQ(csvField("1.5e-07"), "1.5e-07");
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csvField("cr\r"), "\"cr\r\"");
  EXPECT_EQ(csvField(" padded "), "\" padded \"");
  EXPECT_EQ(csvField("inner space"), "inner space");
  EXPECT_EQ(CsvRecord().add("a").add("").add("b,c").text(), "a,,\"b,c\"");
}

TEST(CsvFormat, WhatTheWriterWritesTheReaderReadsBack) {
  const std::vector<std::vector<std::string>> records = {
      {"index", "message", "why"},
      {"1", "a, b", "say \"hi\""},
      {"2", "two\nlines\nhere", "\"\""},
      {"3", "crlf\r\ninside", " lead and trail "},
      {"", "", ""},
      {"\"", ",", "\n"},
      {"last"},
  };
  std::string text;
  for (const auto& r : records) {
    CsvRecord line;
    for (const std::string& f : r) line.add(f);
    text += line.text() + "\n";
  }
  EXPECT_EQ(readAll(text), records);
  // And with CRLF line ends (a file saved on Windows): the same records.
  std::string crlf;
  for (const auto& r : records) {
    CsvRecord line;
    for (const std::string& f : r) line.add(f);
    crlf += line.text() + "\r\n";
  }
  EXPECT_EQ(readAll(crlf), records);
  // A whole record from a string.
  EXPECT_EQ(parseCsvRecord("a,\"b\nc\",\"d\"\"e\""),
            (std::vector<std::string>{"a", "b\nc", "d\"e"}));
}

TEST(CsvFormat, CommentsBlankLinesAndLineNumbers) {
  std::vector<std::pair<std::string, int>> comments;
  CsvReader::Options o;
  o.comment = '#';
  o.skip_blank_lines = true;
  o.on_comment = [&](const std::string& line, int n) { comments.emplace_back(line, n); };
  std::istringstream in("# one\nh1,h2\n\n\"multi\nline\",x\n# two\nlast,\"#not a comment\"\n");
  CsvReader reader(in, "c.csv", o);
  std::vector<std::string> f;
  ASSERT_TRUE(reader.next(f));
  EXPECT_EQ(reader.line(), 2);
  ASSERT_TRUE(reader.next(f));
  EXPECT_EQ(reader.line(), 4);
  EXPECT_EQ(f, (std::vector<std::string>{"multi\nline", "x"}));
  ASSERT_TRUE(reader.next(f));
  EXPECT_EQ(reader.line(), 7);
  EXPECT_EQ(f, (std::vector<std::string>{"last", "#not a comment"}));
  EXPECT_FALSE(reader.next(f));
  EXPECT_EQ(comments, (std::vector<std::pair<std::string, int>>{{"# one", 1}, {"# two", 6}}));
  // Without skip_blank_lines an empty line is a record of one empty field.
  EXPECT_EQ(readAll("a\n\nb\n"), (std::vector<std::vector<std::string>>{{"a"}, {""}, {"b"}}));
}

TEST(CsvFormat, MalformedTextIsAnErrorNamingTheFileAndLine) {
  const auto error = [](const std::string& text) -> std::string {
    try {
      readAll(text);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error("ok\n\"open,\nstill open\n"),
            "test.csv:2: a quoted field is not closed before the end of the input");
  EXPECT_EQ(error("a,\"b\"c\n"), "test.csv:1: text after the closing quote of a field");
  EXPECT_EQ(error("x\na\"b\n"),
            "test.csv:2: a quote inside an unquoted field (quote the whole field)");
}

// ---------------------------------------------------------------------------------------------
// The run row

RunRow awkwardRow() {
  RunRow r;
  r.index = 12;
  r.seed = 3;
  r.status = RunStatus::broken;
  r.message = "collision\tof a and b\nat 50% of\r the lap";
  r.wall_time = 0.1;
  r.ticks = std::numeric_limits<std::uint64_t>::max();
  r.metrics["a/tracking_error_rms"] = 1.0 / 3.0;
  r.metrics["a/localization_error"] = std::nan("");
  r.metrics["b/time_to_wait"] = std::numeric_limits<double>::infinity();
  r.metrics["b/min_gap"] = -4.9e-324;
  return r;
}

TEST(RunRowText, TheRecordIsPinned) {
  RunRow r;
  r.index = 7;
  r.seed = 2;
  r.status = RunStatus::failed;
  r.message = "50%\tdone\n";
  r.wall_time = 0.5;
  r.metrics["a/x"] = 1.0;
  r.ticks = 1234;
  EXPECT_EQ(runRowRecord(r), "run\t7\t2\tfailed\t0x1p-1\t1234\t50%25%09done%0A\t1\ta/x\t0x1p+0");
  // A journal from before the ticks were recorded lacks that field: it reads, ticks unknown.
  const std::optional<RunRow> old =
      parseRunRowRecord("run\t7\t2\tfailed\t0x1p-1\t50%25%09done%0A\t1\ta/x\t0x1p+0");
  ASSERT_TRUE(old);
  EXPECT_EQ(old->ticks, 0u);
  EXPECT_EQ(old->message, r.message);
  EXPECT_EQ(old->metrics.at("a/x"), 1.0);
  EXPECT_FALSE(parseRunRowRecord("run\t7\t2\tfailed\t0x1p-1\t12x\tdone\t1\ta/x\t0x1p+0"));
}

TEST(RunRowText, TheRecordReadsBackExactly) {
  const RunRow r = awkwardRow();
  const std::string text = runRowRecord(r);
  EXPECT_EQ(text.find('\n'), std::string::npos);
  EXPECT_EQ(text.find('\r'), std::string::npos);
  const std::optional<RunRow> back = parseRunRowRecord(text);
  ASSERT_TRUE(back);
  EXPECT_TRUE(back->sameResult(r));
  EXPECT_EQ(back->index, r.index);
  EXPECT_EQ(back->seed, r.seed);
  EXPECT_EQ(back->message, r.message);
  EXPECT_EQ(back->wall_time, r.wall_time);
  EXPECT_EQ(back->ticks, r.ticks);
  EXPECT_EQ(std::signbit(back->metrics.at("b/min_gap")), true);
  // Anything else is no record: a torn line, a wrong count, a stray word.
  for (const std::string& bad :
       {text.substr(0, text.size() - 3), std::string("walk") + text.substr(3),
        std::string("run\t1\t2\tok\t0x0p+0\t\t1"),
        std::string("run\t1\t2\tok\t0x0p+0\t\t99999999999"),
        std::string("run\t-1\t2\tok\t0x0p+0\t\t0"), std::string("run\t1\t2\tfine\t0x0p+0\t\t0")})
    EXPECT_FALSE(parseRunRowRecord(bad)) << bad;
}

TEST(RunRowText, TheSummaryIsPinned) {
  SweepTable t;
  RunRow r = awkwardRow();
  // Without swept keys: index, seed, status, message.
  EXPECT_EQ(runRowSummary(t, r), "   12     3 broken  collision of a and b\\nat 50% of  the lap");
  t.param_keys = {"gain", "mode"};
  r.params = {SweepValue::fromNumber(0.123456789), SweepValue{"fast", false, 0.0}};
  EXPECT_EQ(runRowParams(t, r), "gain=0.123457 mode=fast");
  r.message = "over";
  r.status = RunStatus::failed;
  EXPECT_EQ(runRowSummary(t, r), "   12     3 failed  gain=0.123457 mode=fast: over");
}

}  // namespace
}  // namespace formsim
