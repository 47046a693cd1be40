#include "control/announcer.hpp"

#include <gtest/gtest.h>

namespace formsim {
namespace {

int count(const std::vector<Message>& out, const char* topic) {
  int n = 0;
  for (const Message& m : out) n += m.topic == topic;
  return n;
}

TEST(Announcer, PointsAsSegmentsBeginPositionsAtTheirRateFinishRepeated) {
  PathTracker tracker(Path({{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  Announcer a;
  a.configure(0.1, 0.01);  // a position every 10 control steps
  a.reset();
  std::vector<Message> out;
  a.announce(tracker, {0, 0, 0}, false, out);
  // Points 0 and 1 (the current segment's ends), then the first position.
  ASSERT_EQ(count(out, kTopicPath), 2);
  EXPECT_EQ(out[1].data, (MessageData{1, 0, 1}));
  EXPECT_EQ(count(out, kTopicPosition), 1);
  out.clear();
  for (int k = 1; k < 10; ++k) a.announce(tracker, {0.5, 0, 0}, false, out);
  EXPECT_TRUE(out.empty());     // nothing new until the next position is due
  tracker.advance({1.2, 0.0});  // passes point 1: point 2 ends the new segment
  a.announce(tracker, {1.2, 0, 0}, false, out);
  ASSERT_EQ(count(out, kTopicPath), 1);
  EXPECT_EQ(out[0].data[2], 2.0);
  EXPECT_EQ(count(out, kTopicPosition), 1);
  out.clear();
  for (int k = 0; k < 20; ++k) a.announce(tracker, {1.2, 0, 0}, true, out);
  EXPECT_EQ(count(out, kTopicFinish), 2);  // with each position, twice in 20 steps
}

}  // namespace
}  // namespace formsim
