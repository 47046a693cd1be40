// Issue 24: the baseline formation controllers converge by simulation, from offset starts, on
// true poses. Each error is computed here from the recorded true poses, in the controller's own
// terms (l and psi, the two distances, the consensus disagreement, the place in the body).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "scenario_runs.hpp"

namespace formsim {
namespace {

using testing_support::metric;

RunResult runFixture(const std::string& name, const std::vector<std::string>& overrides = {}) {
  ControllerRegistry registry = builtinControllers();
  LoadOptions o;
  o.overrides = overrides;
  const ScenarioSpec spec = loadScenario(
      std::string(FORMSIM_SOURCE_DIR) + "/tests/data/formation/" + name + ".yaml", o, registry);
  return runScenario(spec, builtinControllers());
}

// The true poses of every robot, one per record.
std::map<std::string, std::vector<Pose2>> truths(const RunResult& r) {
  std::map<std::string, std::vector<Pose2>> out;
  for (const RobotResult& rr : r.robots) {
    const Series* s = rr.find("truth");
    if (s == nullptr) throw std::out_of_range(rr.name + "/truth");
    for (std::size_t i = 0; i < s->rows(); ++i)
      out[rr.name].push_back({s->data[3 * i], s->data[3 * i + 1], s->data[3 * i + 2]});
  }
  return out;
}

Vec2 ahead(const Pose2& p, double d) { return p.position() + d * p.heading(); }

// The first record at or after time t.
std::size_t at(const RunResult& r, double t) {
  return static_cast<std::size_t>(std::lower_bound(r.time.begin(), r.time.end(), t) -
                                  r.time.begin());
}

TEST(SeparationBearing, LAndPsiConvergeExponentiallyBehindALeaderOnALine) {
  // Desai et al.'s claim: with the leader on a straight line, l - l_d and psi - psi_d decay as
  // exp(-k t). Measured: the decay rate between 1 s and 5 s within 25 % of k = 0.5 /s (the
  // wheels' acceleration limit and the 10 Hz broadcasts cost a little), and both errors small
  // after 15 s.
  const RunResult r = runFixture("line_separation_bearing");
  const auto poses = truths(r);
  const std::vector<Pose2>& lead = poses.at("leader");
  const std::vector<Pose2>& me = poses.at("follower");
  auto errors = [&](std::size_t i) {
    const Vec2 rel = ahead(me[i], 0.2) - lead[i].position();
    const double psi = wrapAngle(std::atan2(rel.y(), rel.x()) - lead[i].theta);
    return std::pair{rel.norm() - 1.0, wrapAngle(psi - std::numbers::pi)};
  };
  const auto [l1, p1] = errors(at(r, 1.0));
  const auto [l5, p5] = errors(at(r, 5.0));
  const double k = 0.5;
  EXPECT_NEAR(std::log(l1 / l5) / 4.0, k, 0.25 * k) << l1 << " " << l5;
  EXPECT_NEAR(std::log(p1 / p5) / 4.0, k, 0.25 * k) << p1 << " " << p5;
  for (std::size_t i = at(r, 15.0); i < me.size(); ++i) {
    const auto [el, ep] = errors(i);
    ASSERT_LT(std::abs(el), 0.01) << r.time[i];
    ASSERT_LT(std::abs(ep), 0.01) << r.time[i];
  }
}

// eight_separation_bearing's follower against its l = 1.2 m, psi = 3 pi / 4 (at d = 0.2 m
// ahead of its axle): the largest errors in l (m) and psi (rad) from `from` s to the end.
std::pair<double, double> worstSeparationBearingAfter(const RunResult& r, double from) {
  const auto poses = truths(r);
  const std::vector<Pose2>& lead = poses.at("leader");
  const std::vector<Pose2>& me = poses.at("follower");
  double worst_l = 0.0, worst_psi = 0.0;
  for (std::size_t i = at(r, from); i < me.size(); ++i) {
    const Vec2 rel = ahead(me[i], 0.2) - lead[i].position();
    worst_l = std::max(worst_l, std::abs(rel.norm() - 1.2));
    worst_psi = std::max(
        worst_psi, std::abs(wrapAngle(std::atan2(rel.y(), rel.x()) - lead[i].theta - 2.35619449)));
  }
  return {worst_l, worst_psi};
}

TEST(SeparationBearing, HoldsItsPlaceOnTheEight) {
  // From 0.8 m off its place: within 5 cm in l and 0.05 rad in psi after 15 s, for the rest
  // of the Eight (its R = 1.5 m curves included); formsim's formation error (the axle's centre
  // against leader + place on the leader's path) stays small too.
  const RunResult r = testing_support::runShipped("eight_separation_bearing");
  const auto [worst_l, worst_psi] = worstSeparationBearingAfter(r, 15.0);
  EXPECT_LT(worst_l, 0.05);
  EXPECT_LT(worst_psi, 0.05);
  EXPECT_EQ(r.end_reason, EndReason::finished);
  // The mean over the whole run, its 0.8 m start included (0.16 m as built).
  EXPECT_LT(metric(r, "follower", "formation_error_mean"), 0.2);
}

TEST(SeparationBearing, HoldsOnTheBenchmarksDegradedNetworkOnEverySeed) {
  // Latency 10 ticks, jitter 3, loss 5 % (issue 24's degraded network): within 0.1 m in l and
  // 0.1 rad in psi after 15 s on each of 5 seeds (about 0.05-0.07 as built).
  for (int seed = 1; seed <= 5; ++seed) {
    const RunResult r = testing_support::runShipped(
        "eight_separation_bearing", {"seed=" + std::to_string(seed), "network.latency=10",
                                     "network.jitter=3", "network.loss=0.05"});
    const auto [worst_l, worst_psi] = worstSeparationBearingAfter(r, 15.0);
    EXPECT_LT(worst_l, 0.1) << "seed " << seed;
    EXPECT_LT(worst_psi, 0.1) << "seed " << seed;
  }
}

TEST(SeparationSeparation, WedgeOfFiveFormsAndHolds) {
  // The rear corners f3, f4 hold both distances to the first row within 5 cm after 25 s, on
  // the side behind it (the l-l law has a mirror solution ahead of the row).
  const RunResult r = testing_support::runShipped("wedge5_separation_separation", {"duration=80"});
  const auto poses = truths(r);
  const double l1 = 1.2806248474865698, l2 = 3.104834939252005;
  struct Corner {
    const char *me, *first, *second;
  };
  for (const Corner c : {Corner{"f3", "f1", "f2"}, Corner{"f4", "f2", "f1"}}) {
    double worst = 0.0, most_ahead = -1e9;
    for (std::size_t i = at(r, 25.0); i < r.time.size(); ++i) {
      const Vec2 p = ahead(poses.at(c.me)[i], 0.2);
      worst = std::max({worst, std::abs((p - poses.at(c.first)[i].position()).norm() - l1),
                        std::abs((p - poses.at(c.second)[i].position()).norm() - l2)});
      const Pose2& lead = poses.at("lead")[i];
      most_ahead = std::max(most_ahead, rotate(p - lead.position(), -lead.theta).x());
    }
    EXPECT_LT(worst, 0.05) << c.me;
    EXPECT_LT(most_ahead, -1.2) << c.me;  // behind the first row, at about -1.8
  }
  for (const char* f : {"f1", "f2"}) EXPECT_LT(metric(r, f, "formation_error_mean"), 0.15) << f;
}

// The consensus disagreement of robots `names` at record i: the largest distance of a robot's
// formation origin xi = look-ahead point - place from `reference` (when given) or from their mean.
double disagreement(const std::map<std::string, std::vector<Pose2>>& poses,
                    const std::vector<std::pair<std::string, Vec2>>& places, std::size_t i,
                    const std::optional<Vec2>& reference) {
  Vec2 mean = Vec2::Zero();
  for (const auto& [n, r] : places) mean += ahead(poses.at(n)[i], 0.2) - r;
  mean /= static_cast<double>(places.size());
  const Vec2 to = reference ? *reference : mean;
  double worst = 0.0;
  for (const auto& [n, r] : places)
    worst = std::max(worst, (ahead(poses.at(n)[i], 0.2) - r - to).norm());
  return worst;
}

TEST(Consensus, SixRobotsAgreeOverALossyJitteryRingOnEverySeed) {
  // No leader: the hexagon forms where the robots agree. From up to 2 m of disagreement, within
  // 5 cm after 25 s on each of 6 seeds (latency 8, jitter 4, loss 5 %: each seed its own
  // message fates).
  const std::vector<std::pair<std::string, Vec2>> places = {
      {"a", {1.5, 0.0}},  {"b", {0.75, 1.3}},   {"c", {-0.75, 1.3}},
      {"d", {-1.5, 0.0}}, {"e", {-0.75, -1.3}}, {"f", {0.75, -1.3}}};
  for (int seed = 1; seed <= 6; ++seed) {
    const RunResult r = runFixture("consensus_ring6", {"seed=" + std::to_string(seed)});
    const auto poses = truths(r);
    EXPECT_GT(disagreement(poses, places, 0, std::nullopt), 1.0);
    double worst = 0.0;
    for (std::size_t i = at(r, 25.0); i < r.time.size(); ++i)
      worst = std::max(worst, disagreement(poses, places, i, std::nullopt));
    EXPECT_LT(worst, 0.05) << "seed " << seed;
  }
}

TEST(Consensus, FourRobotsFollowAMovingLeaderOnEverySeed) {
  // Only r0 and r2 hear the leader; r1 and r3 learn its motion through the ring. Latency 5,
  // jitter 3: every robot's origin within 5 cm of the leader's look-ahead point after 30 s, on
  // each of 5 seeds.
  const std::vector<std::pair<std::string, Vec2>> places = {
      {"r0", {-1.0, 0.75}}, {"r1", {-2.0, 0.75}}, {"r2", {-1.0, -0.75}}, {"r3", {-2.0, -0.75}}};
  for (int seed = 1; seed <= 5; ++seed) {
    const RunResult r =
        testing_support::runShipped("consensus4", {"seed=" + std::to_string(seed), "duration=50"});
    const auto poses = truths(r);
    double worst = 0.0;
    for (std::size_t i = at(r, 30.0); i < r.time.size(); ++i)
      worst = std::max(worst, disagreement(poses, places, i, ahead(poses.at("lead")[i], 0.2)));
    EXPECT_LT(worst, 0.05) << "seed " << seed;
    // The leader moved on: the formation came with it.
    EXPECT_GT(poses.at("lead").back().x, 8.0);
  }
}

TEST(VirtualStructure, WedgeHoldsItsPlacesInTheMovingBody) {
  // From 0.3-0.5 m off: every robot within 5 cm of its place (leader pose + R(theta_L) place)
  // from 20 s through the first R = 4 m curve (to 70 s). Where the Eight reverses its curvature
  // (78 s, then 95 s) the body's omega jumps by 0.15 rad/s, so a place 2.8 m from the leader
  // has a kink in its path (its velocity jumps by about 0.4 m/s) that no tracker follows
  // exactly: there the bound is 0.35 m, and the RMS over 20-110 s stays below 10 cm.
  const RunResult r = testing_support::runShipped("virtual_structure_wedge", {"duration=110"});
  const auto poses = truths(r);
  const std::map<std::string, Vec2> places = {
      {"v1", {-1, 1}}, {"v2", {-1, -1}}, {"v3", {-2, 2}}, {"v4", {-2, -2}}};
  for (const auto& [name, place] : places) {
    auto error = [&](std::size_t i) {
      const Pose2& lead = poses.at("lead")[i];
      return (poses.at(name)[i].position() - (lead.position() + rotate(place, lead.theta))).norm();
    };
    EXPECT_GT(error(0), 0.3) << name;
    double curve = 0.0, worst = 0.0, sq = 0.0;
    const std::size_t from = at(r, 20.0), to = at(r, 70.0);
    for (std::size_t i = from; i < r.time.size(); ++i) {
      const double e = error(i);
      if (i < to) curve = std::max(curve, e);
      worst = std::max(worst, e);
      sq += e * e;
    }
    EXPECT_LT(curve, 0.05) << name;
    EXPECT_LT(worst, 0.35) << name;
    EXPECT_LT(std::sqrt(sq / static_cast<double>(r.time.size() - from)), 0.1) << name;
    EXPECT_LT(metric(r, name, "formation_error_mean"), 0.1) << name;
  }
}

}  // namespace
}  // namespace formsim
