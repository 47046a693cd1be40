#include "network/network.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace formsim {
namespace {

Message msg(double v) {
  Message m;
  m.topic = "position";
  m.data = {v};
  return m;
}

TEST(Network, DeliversAfterTheLatencyInOrder) {
  Network net(1);
  LinkParams lp;
  lp.latency = 3;
  net.addLink(0, 1, "a", "b", lp);
  std::vector<std::vector<Message>> inbox(2);
  net.send(0, msg(1), 10);
  net.send(0, msg(2), 10);
  for (std::uint64_t t = 10; t < 13; ++t) {
    net.deliver(t, inbox);
    EXPECT_TRUE(inbox[1].empty()) << t;
  }
  net.deliver(13, inbox);
  ASSERT_EQ(inbox[1].size(), 2u);
  EXPECT_EQ(inbox[1][0].data[0], 1.0);
  EXPECT_EQ(inbox[1][1].data[0], 2.0);
  EXPECT_TRUE(inbox[0].empty());
}

TEST(Network, LossRateMatchesItsProbability) {
  Network net(2);
  LinkParams lp;
  lp.loss = 0.2;
  net.addLink(0, 1, "a", "b", lp);
  std::vector<std::vector<Message>> inbox(2);
  const int n = 20000;
  for (int i = 0; i < n; ++i) net.send(0, msg(i), static_cast<std::uint64_t>(i));
  net.deliver(n + 10, inbox);
  const double received = static_cast<double>(inbox[1].size());
  EXPECT_NEAR(received, 0.8 * n, 5 * std::sqrt(n * 0.2 * 0.8));
  EXPECT_EQ(net.lost() + inbox[1].size(), static_cast<std::uint64_t>(n));
}

TEST(Network, OutageDropsEverythingInsideTheWindow) {
  Network net(3);
  LinkParams lp;
  lp.outages = {{100, 200}};
  net.addLink(0, 1, "a", "b", lp);
  std::vector<std::vector<Message>> inbox(2);
  for (std::uint64_t t = 0; t < 300; ++t) net.send(0, msg(static_cast<double>(t)), t);
  net.deliver(1000, inbox);
  EXPECT_EQ(inbox[1].size(), 200u);
  for (const Message& m : inbox[1]) EXPECT_TRUE(m.data[0] < 100 || m.data[0] >= 200);
}

TEST(Network, JitterIsBoundedAndDeterministic) {
  auto run = [] {
    Network net(4);
    LinkParams lp;
    lp.latency = 2;
    lp.jitter = 5;
    net.addLink(0, 1, "a", "b", lp);
    std::vector<std::vector<Message>> inbox(2);
    std::vector<std::uint64_t> arrival;
    for (std::uint64_t t = 0; t < 200; ++t) {
      if (t < 100) net.send(0, msg(static_cast<double>(t)), t);
      net.deliver(t, inbox);
      for (const Message& m : inbox[1]) {
        const auto delay = t - static_cast<std::uint64_t>(m.data[0]);
        EXPECT_GE(delay, 2u);
        EXPECT_LE(delay, 7u);
        arrival.push_back(t);
      }
      inbox[1].clear();
    }
    return arrival;
  };
  EXPECT_EQ(run(), run());
}

TEST(Network, LinksHaveIndependentStreams) {
  // Traffic on link a->c must not change which messages a->b loses.
  auto lost_on_ab = [](bool busy_ac) {
    Network net(5);
    LinkParams lossy;
    lossy.loss = 0.5;
    net.addLink(0, 1, "a", "b", lossy);
    Network other(5);
    other.addLink(0, 1, "a", "b", lossy);
    other.addLink(0, 2, "a", "c", lossy);
    Network& use = busy_ac ? other : net;
    std::vector<std::vector<Message>> inbox(3);
    for (int i = 0; i < 500; ++i) use.send(0, msg(i), static_cast<std::uint64_t>(i));
    use.deliver(10000, inbox);
    std::vector<double> got;
    for (const Message& m : inbox[1]) got.push_back(m.data[0]);
    return got;
  };
  EXPECT_EQ(lost_on_ab(false), lost_on_ab(true));
}

}  // namespace
}  // namespace formsim
