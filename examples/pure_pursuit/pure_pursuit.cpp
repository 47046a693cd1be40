// An example controller plugin: pure pursuit (Coulter 1992) on the robot's known path - a
// user-written alternative to the Giovanni law. It sees only what every formsim controller sees:
// its parameters, its pose estimate and its inbox.
#include <cmath>

#include "control/plugin.hpp"
#include "core/schema.hpp"

namespace {

using formsim::ControllerContext;
using formsim::ControllerInfo;
using formsim::ControlOutput;
using formsim::Observation;
using formsim::ParamSet;
using formsim::Path;
using formsim::Pose2;
using formsim::Range;
using formsim::Schema;
using formsim::Vec2;

// The plugin's parameters, described once: the defaults are the initialisers.
struct PurePursuitParams {
  double speed = 0.3;      ///< m/s
  double lookahead = 0.5;  ///< m
  static const Schema<PurePursuitParams>& schema() {
    using P = PurePursuitParams;
    static const Schema<P> s =
        Schema<P>()
            .number("speed", &P::speed, "m/s", Range::above(0.0, 10.0),
                    "constant forward speed, at most the robot's max forward speed")
            .number("lookahead", &P::lookahead, "m", Range::closed(0.05, 10.0),
                    "distance to the goal point");
    return s;
  }
};

class PurePursuit : public formsim::Controller {
 public:
  void configure(const ParamSet& params, const ControllerContext& context) override {
    const PurePursuitParams p = PurePursuitParams::schema().from(params);
    if (p.speed > context.limits.max_speed)
      throw params.error("speed", "must not exceed the robot's max forward speed " +
                                      formsim::formatNumber(context.limits.max_speed) + " m/s");
    speed_ = p.speed;
    lookahead_ = p.lookahead;
    if (context.path == nullptr || context.path->size() < 2)
      throw params.error("type", "pure_pursuit needs a path of at least two points");
    path_ = *context.path;
  }
  void reset(const Pose2&) override {
    s_ = 0.0;
    done_ = false;
  }
  void compute(const Observation& obs, ControlOutput& out) override {
    // Progress along the path from a window around the last progress (the path may cross).
    const Vec2 p = obs.pose.position();
    s_ = path_.projectWithin(p, s_ - 0.2, s_ + lookahead_ + 0.5).s;
    if (s_ >= path_.length() - 0.02) done_ = true;
    if (done_) {
      out.cmd = {};
      return;
    }
    // The goal point one lookahead ahead; curvature 2 y / L^2 in the robot frame.
    const Vec2 goal = path_.pointAt(s_ + lookahead_);
    const Vec2 d = formsim::rotate(goal - p, -obs.pose.theta);
    const double l2 = std::max(d.squaredNorm(), 1e-6);
    out.cmd = {speed_, speed_ * 2.0 * d.y() / l2};
  }
  bool finished() const override { return done_; }

 private:
  double speed_ = 0.0, lookahead_ = 0.0, s_ = 0.0;
  bool done_ = false;
  Path path_;
};

}  // namespace

extern "C" int formsim_plugin_api_version() { return FORMSIM_PLUGIN_API_VERSION; }

extern "C" void formsim_register_controllers(formsim::ControllerRegistry* registry) {
  ControllerInfo info;
  info.type = "pure_pursuit";
  info.description = "pure pursuit on the robot's known path (example plugin)";
  info.params = PurePursuitParams::schema().specs();
  info.needs_path = true;
  info.create = [] { return std::make_unique<PurePursuit>(); };
  registry->add(std::move(info));
}
