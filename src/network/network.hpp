// The simulated network: directed links with latency, jitter, loss and scheduled outages.
// Each link draws from its own random stream, so traffic on one link never changes another.
// Delivery happens in the communicate phase of a tick.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/random.hpp"
#include "core/schema.hpp"
#include "network/message.hpp"

namespace formsim {

struct Outage {
  std::uint64_t begin = 0;  ///< first tick without delivery
  std::uint64_t end = 0;    ///< first tick with delivery again
};

struct LinkParams {
  std::uint64_t latency = 1;    ///< ticks from send to delivery (>= 0)
  std::uint64_t jitter = 0;     ///< extra ticks, uniform in [0, jitter]
  double loss = 0.0;            ///< probability that a message is lost
  std::vector<Outage> outages;  ///< messages sent inside an outage are lost (a blackout)

  /// The per-message parameters; `outages` are given in seconds and read by the scenario loader.
  static const Schema<LinkParams>& schema() {
    using L = LinkParams;
    static const Schema<L> s = Schema<L>()
                                   .integer("latency", &L::latency, Range::closed(0, 1000000),
                                            "ticks from send to delivery")
                                   .integer("jitter", &L::jitter, Range::closed(0, 1000000),
                                            "extra ticks, uniform in [0, jitter]")
                                   .number("loss", &L::loss, "", Range::closed(0.0, 1.0),
                                           "probability that a message is lost");
    return s;
  }
};

class Network {
 public:
  explicit Network(std::uint64_t run_seed = 0) : seed_(run_seed) {}

  /// A directed link; names are used for the link's random stream.
  void addLink(int from, int to, const std::string& from_name, const std::string& to_name,
               const LinkParams& params);
  /// Queues `msg` on every link leaving robot `from`.
  void send(int from, const Message& msg, std::uint64_t now);
  /// Appends every message due at `now` to inboxes[to], in (delivery tick, send order) order.
  void deliver(std::uint64_t now, std::vector<std::vector<Message>>& inboxes);

  std::uint64_t sent() const { return sent_; }
  std::uint64_t lost() const { return lost_; }

 private:
  struct Link {
    int from, to;
    LinkParams params;
    RandomStream rng;
  };
  struct InFlight {
    std::uint64_t due;
    std::uint64_t order;
    int to;
    Message msg;
  };

  std::uint64_t seed_;
  std::vector<Link> links_;
  std::vector<InFlight> in_flight_;  // kept sorted by (due, order)
  std::uint64_t order_ = 0, sent_ = 0, lost_ = 0;
};

}  // namespace formsim
