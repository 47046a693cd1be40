#include "network/network.hpp"

#include <algorithm>

namespace formsim {

void Network::addLink(int from, int to, const std::string& from_name, const std::string& to_name,
                      const LinkParams& params) {
  links_.push_back(
      {from, to, params, RandomStream(streamSeed(seed_, from_name + "->" + to_name, "network"))});
}

void Network::send(int from, const Message& msg, std::uint64_t now) {
  for (Link& link : links_) {
    if (link.from != from) continue;
    ++sent_;
    // Draw loss and jitter unconditionally so an outage does not shift the link's stream.
    const bool dropped = link.params.loss > 0.0 && link.rng.bernoulli(link.params.loss);
    const std::uint64_t extra = link.params.jitter ? link.rng.below(link.params.jitter + 1) : 0;
    const bool blackout =
        std::any_of(link.params.outages.begin(), link.params.outages.end(),
                    [&](const Outage& o) { return now >= o.begin && now < o.end; });
    if (dropped || blackout) {
      ++lost_;
      continue;
    }
    InFlight f{now + link.params.latency + extra, order_++, link.to, msg};
    const auto pos = std::upper_bound(in_flight_.begin(), in_flight_.end(), f,
                                      [](const InFlight& a, const InFlight& b) {
                                        return a.due != b.due ? a.due < b.due : a.order < b.order;
                                      });
    in_flight_.insert(pos, std::move(f));
  }
}

void Network::deliver(std::uint64_t now, std::vector<std::vector<Message>>& inboxes) {
  std::size_t n = 0;
  while (n < in_flight_.size() && in_flight_[n].due <= now) {
    inboxes[static_cast<std::size_t>(in_flight_[n].to)].push_back(std::move(in_flight_[n].msg));
    ++n;
  }
  in_flight_.erase(in_flight_.begin(), in_flight_.begin() + static_cast<std::ptrdiff_t>(n));
}

}  // namespace formsim
