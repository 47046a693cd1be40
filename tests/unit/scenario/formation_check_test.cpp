// Checks across robots: which communication graphs let a formation agree, and which places two
// bodies can hold at once. The bad-input suite has the failing files; these are the graphs and
// places that must pass, and the boundaries between the two.
#include "scenario/formation_check.hpp"

#include <gtest/gtest.h>

namespace formsim {
namespace {

RobotSpec robot(const std::string& name, const std::string& leader = "") {
  RobotSpec r;
  r.name = name;
  r.leader = leader;
  return r;
}

using Listens = std::vector<std::vector<std::string>>;

TEST(CommunicationGraph, ALeaderlessRingAgreesAndNeedsNoLeader) {
  const std::vector<RobotSpec> r = {robot("a"), robot("b"), robot("c")};
  EXPECT_FALSE(communicationProblem(r, Listens{{"b"}, {"c"}, {"a"}}));
}

TEST(CommunicationGraph, OneRobotHeardByAllThroughOthersIsASpanningTree) {
  // a hears nobody in the graph but b and c learn from it: a is the root.
  const std::vector<RobotSpec> r = {robot("a"), robot("b"), robot("c")};
  EXPECT_FALSE(communicationProblem(r, Listens{{"x"}, {"a"}, {"b"}}));
  // Two robots that only speak (hear nobody) cannot both be followed: no root.
  const std::vector<RobotSpec> r4 = {robot("a"), robot("b"), robot("c"), robot("d")};
  const auto p = communicationProblem(r4, Listens{{"x"}, {"x"}, {"a", "b"}, {"c"}});
  ASSERT_TRUE(p);
  EXPECT_NE(p->message.find("not connected"), std::string::npos);
}

TEST(CommunicationGraph, EveryRobotMustBeReachedFromOneWithALeader) {
  const std::vector<RobotSpec> r = {robot("lead"), robot("b", "lead"), robot("c"), robot("d")};
  EXPECT_FALSE(communicationProblem(r, Listens{{}, {"c"}, {"b"}, {"c"}}));
  // d hears only c, and c only d: nothing from b reaches them.
  const auto p = communicationProblem(r, Listens{{}, {"c"}, {"d"}, {"c"}});
  ASSERT_TRUE(p);
  EXPECT_EQ(p->robot, 2u);
  EXPECT_EQ(p->key, "type");  // these robots' controllers have no neighbours parameter
}

TEST(CommunicationGraph, RobotsThatListenToNobodyAreNotPartOfIt) {
  const std::vector<RobotSpec> r = {robot("a"), robot("b", "a"), robot("c", "b")};
  EXPECT_FALSE(communicationProblem(r, Listens{{}, {}, {}}));
}

FormationGoal offset(double along, double left) {
  FormationGoal g;
  g.kind = FormationGoal::Kind::kOffset;
  g.offset = {along, left};
  g.d_target = g.offset.norm();
  return g;
}

TEST(FormationPlaces, PlacesWhoseBodiesJustTouchAreAllowed) {
  const VolksbotParams body;
  const std::vector<RobotSpec> r = {robot("a"), robot("b", "a"), robot("c", "a")};
  // Side by side exactly one body width apart, one body length behind the leader.
  EXPECT_FALSE(overlappingPlaces(
      r, {std::nullopt, offset(-body.length, 0.0), offset(-body.length, body.width)}));
  const auto p = overlappingPlaces(
      r, {std::nullopt, offset(-body.length, 0.0), offset(-body.length, 0.999 * body.width)});
  ASSERT_TRUE(p);
  EXPECT_EQ(p->robot, 2u);
}

TEST(FormationPlaces, FollowersOfDifferentLeadersMayShareAnOffset) {
  // A column: each robot 1 m behind its own leader, all at the same offset from theirs.
  const std::vector<RobotSpec> r = {robot("a"), robot("b", "a"), robot("c", "b")};
  EXPECT_FALSE(overlappingPlaces(r, {std::nullopt, offset(-1, 0), offset(-1, 0)}));
}

TEST(FormationPlaces, AnAlongTrackDistanceIsAPlaceOnTheTrack) {
  FormationGoal behind;
  behind.kind = FormationGoal::Kind::kAlongTrack;
  behind.d_target = 0.3;  // shorter than a body: on the leader
  const std::vector<RobotSpec> r = {robot("a"), robot("b", "a")};
  const auto p = overlappingPlaces(r, {std::nullopt, behind});
  ASSERT_TRUE(p);
  EXPECT_NE(p->message.find("its leader's"), std::string::npos);
  behind.d_target = 1.0;
  EXPECT_FALSE(overlappingPlaces(r, {std::nullopt, behind}));
}

}  // namespace
}  // namespace formsim
