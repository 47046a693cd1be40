// formsim regress's statistics and comparison (batch/regress.hpp).
#include "batch/regress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "core/config_error.hpp"

namespace formsim {
namespace {

RegressSuite suiteWith(std::vector<ToleranceRule> rules) {
  RegressSuite s;
  s.file = "CASES.yaml";
  s.rules = std::move(rules);
  return s;
}

TEST(Regress, QuantileIsLinearBetweenOrderStatistics) {
  const std::vector<double> v{1.0, 2.0, 3.0, 4.0, 5.0};
  EXPECT_DOUBLE_EQ(quantileOf(v, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantileOf(v, 0.1), 1.4);
  EXPECT_DOUBLE_EQ(quantileOf(v, 0.9), 4.6);
  EXPECT_DOUBLE_EQ(quantileOf(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantileOf(v, 1.0), 5.0);
  EXPECT_EQ(quantileName(0.1), "p10");
  EXPECT_EQ(quantileName(0.025), "p2.5");
}

TEST(Regress, QuantileStandardErrorMatchesTheNormalTheoryForANormalSample) {
  // Evenly spaced normal quantiles of 2001 points: SE of the median ~ sqrt(pi/2) / sqrt(n).
  const std::size_t n = 2001;
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i) {
    const double p = (static_cast<double>(i) + 0.5) / static_cast<double>(n);
    // Inverse normal by bisection on erfc: plenty for a test.
    double lo = -10.0, hi = 10.0;
    for (int k = 0; k < 100; ++k) {
      const double mid = 0.5 * (lo + hi);
      (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
    }
    v.push_back(0.5 * (lo + hi));
  }
  const double expected = std::sqrt(M_PI / 2.0) / std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(quantileStandardError(v, 0.5), expected, 0.05 * expected);
}

TEST(Regress, EnsembleToleranceIsKStandardErrorsTimesRootTwoWithARuleFloor) {
  RegressCase c;
  c.id = "chaotic";
  c.mode = RegressMode::kEnsemble;
  c.ensemble.k = 4.0;
  c.ensemble.quantiles = {0.5};
  RegressSamples samples;
  samples[{"r", "spread"}] = {1.0, 2.0, 3.0, 4.0};
  samples[{"r", "constant"}] = {5.0, 5.0, 5.0, 5.0};
  const RegressSuite suite = suiteWith({{"all", "*", "*", std::nullopt, false, 0.01, "floor"}});
  const std::vector<BaselineRow> rows = baselineRows(suite, c, samples);
  ASSERT_EQ(rows.size(), 4u);  // (constant, spread) x (mean, p50)
  const BaselineRow& mean = rows[2];
  EXPECT_EQ(mean.metric, "spread");
  EXPECT_EQ(mean.stat, "mean");
  EXPECT_DOUBLE_EQ(mean.baseline, 2.5);
  const double se = std::sqrt(5.0 / 3.0) / 2.0;  // sample sd / sqrt(n)
  EXPECT_NEAR(mean.tol, 4.0 * se * std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(rows[0].tol, 0.01);  // a constant metric gets the rule's floor
}

TEST(Regress, CompareNamesWhatMovedAndWhatIsMissing) {
  Baseline b;
  b.rows = {{"r", "a", "mean", 1.0, 0.1, ""},
            {"r", "b", "mean", 1.0, 0.1, ""},
            {"r", "c", "value", std::numeric_limits<double>::quiet_NaN(), 0.0, ""}};
  const std::vector<BaselineRow> now = {{"r", "a", "mean", 1.05, 0, ""},
                                        {"r", "c", "value", std::nan(""), 0, ""},
                                        {"r", "d", "mean", 3.0, 0, ""}};
  const CaseOutcome o = compareWithBaseline("x", b, now);
  EXPECT_EQ(o.compared, 3u);
  ASSERT_EQ(o.moved.size(), 1u);  // b is missing; a within 0.1; NaN matches NaN
  EXPECT_EQ(o.moved[0].row.metric, "b");
  EXPECT_FALSE(o.moved[0].now.has_value());
  ASSERT_EQ(o.notes.size(), 1u);  // d is new
  const CaseOutcome worse = compareWithBaseline("x", b, {{"r", "a", "mean", 1.2, 0, ""}});
  EXPECT_EQ(worse.moved[0].row.metric, "a");
  EXPECT_NE(formatMoved(worse).find("1.2"), std::string::npos);
}

// A metric that is +infinity for a failure (time_to_localize of a run that never localizes)
// equals itself in a baseline, and a quantile between two infinite members is infinite, not
// the NaN of inf - inf; a finite value against an infinite baseline still moves.
TEST(Regress, InfiniteValuesCompareEqualToThemselves) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(quantileOf({1.0, inf, inf}, 0.9), inf);
  EXPECT_EQ(quantileOf({1.0, 2.0, inf}, 0.25), 1.5);
  Baseline b;
  b.rows = {{"r", "t", "mean", inf, inf, ""}, {"r", "u", "q0.9", inf, 0.0, ""}};
  EXPECT_TRUE(
      compareWithBaseline("x", b, {{"r", "t", "mean", inf, 0, ""}, {"r", "u", "q0.9", inf, 0, ""}})
          .moved.empty());
  EXPECT_EQ(
      compareWithBaseline("x", b, {{"r", "t", "mean", inf, 0, ""}, {"r", "u", "q0.9", 3.0, 0, ""}})
          .moved.size(),
      1u);
}

TEST(Regress, JunitCountsFailures) {
  CaseOutcome pass, fail;
  pass.id = "a";
  fail.id = "b<&>";
  fail.moved.push_back({{"r", "m", "mean", 1.0, 0.1, "why"}, 2.0});
  const std::string xml = junitXml("CASES.yaml", {pass, fail});
  EXPECT_NE(xml.find("tests=\"2\" failures=\"1\""), std::string::npos);
  EXPECT_NE(xml.find("name=\"b&lt;&amp;&gt;\""), std::string::npos);
  EXPECT_NE(xml.find("<testcase classname=\"formsim.regress\" name=\"a\""), std::string::npos);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// update_baselines.sh writes each baseline with writeBaseline from the rows it computed; the rows
// read back from a checked-in baseline must write it again byte for byte, or an update that
// changes no value would still rewrite the files.
TEST(Regress, EveryCheckedInBaselineReadsBackAndRewritesToItsOwnBytes) {
  const RegressSuite suite =
      loadRegressSuite(std::string(FORMSIM_SOURCE_DIR) + "/tests/regression/cases.yaml");
  ASSERT_GT(suite.cases.size(), 10u);
  std::size_t rows = 0;
  for (const RegressCase& c : suite.cases) {
    const std::string path = baselinePath(suite, c);
    const Baseline b = readBaseline(path);
    EXPECT_EQ(b.signature, caseSignature(c)) << path;
    ASSERT_FALSE(b.rows.empty()) << path;
    rows += b.rows.size();
    const std::string again = ::testing::TempDir() + "/rewritten_" + c.id + ".csv";
    writeBaseline(again, suite, c, b.rows);
    EXPECT_EQ(slurp(again), slurp(path)) << path;
    std::filesystem::remove(again);
  }
  EXPECT_GT(rows, 100u);
}

TEST(Regress, ABaselineWithAwkwardTextRoundTrips) {
  RegressSuite suite = suiteWith({});
  RegressCase c;
  c.id = "awkward";
  c.scenario = "s.yaml";
  const std::vector<BaselineRow> rows = {
      {"a", "m", "value", 1.5, 0.0, "why, with \"quotes\", commas\nand a line break"},
      {"b", "m", "mean", std::numeric_limits<double>::quiet_NaN(), 0.25, " padded "},
  };
  const std::string path = ::testing::TempDir() + "/awkward.csv";
  writeBaseline(path, suite, c, rows);
  const Baseline b = readBaseline(path);
  ASSERT_EQ(b.rows.size(), 2u);
  EXPECT_EQ(b.rows[0].why, rows[0].why);
  EXPECT_EQ(b.rows[1].why, rows[1].why);
  EXPECT_TRUE(std::isnan(b.rows[1].baseline));
  EXPECT_EQ(b.rows[1].tol, 0.25);
  EXPECT_EQ(b.signature, caseSignature(c));
  std::filesystem::remove(path);
}

TEST(Regress, AMalformedBaselineNamesItsFileAndLine) {
  const std::string path = ::testing::TempDir() + "/malformed.csv";
  std::ofstream(path) << "# comment\nkey,metric,stat,baseline,tol,why\na,m,value,1,0,\"open\n";
  try {
    readBaseline(path);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 3);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace formsim
