// A collision-avoidance safety filter over any controller: decentralised barrier certificates for
// unicycles (Wang, Ames & Egerstedt, IEEE T-RO 33(3), 2017, as the Robotarium uses them).
//
// The robot is represented by the point p = (x, y) + l (cos theta, sin theta), a look-ahead l in
// front of its axle, whose velocity is p' = J(theta) [v, omega]' with
//   J = [cos -l sin; sin l cos].
// For each neighbour j, h_ij = |p_i - p_j|^2 - D_s^2 must stay >= 0; the barrier condition
// h' >= -gamma alpha(h) with alpha(h) = h^3 (Robotarium, `class_k: cubic`) or h (`linear`) is
// split between the two robots, each taking half (both run the filter):
//   -2 (p_i - p_j)' J [v, omega]' <= gamma alpha(h_ij) / 2.
// A laser return o within `laser_range` is a static obstacle, h = |p_i - o|^2 - D_o^2, whose
// whole condition the robot takes. The command is the one closest to the controller's in the
// point's velocity, min |J ([v, omega] - [v0, omega0])|^2 (H = J'J = diag(1, l^2)), within the
// wheels' speed limit |v +- omega b / 2| <= r w_max, found by `DenseQpSolver`. A nominal command
// that already satisfies every barrier row passes unchanged (bit for bit); a QP without a
// solution (boxed in, already inside D_s on several sides) brakes: v = omega = 0.
//
// What the robot knows: its own estimate and the neighbours' announcements, each
// [x, y, theta, v, omega, l] of the sender's estimate and filtered command, received over the
// simulated network with its latency, jitter and loss. An announcement `age` ticks old is carried
// forward along the announced (v, omega) arc (`predict`), and forgotten after `neighbour_timeout`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/pose.hpp"
#include "core/schema.hpp"
#include "network/message.hpp"
#include "safety/qp_solver.hpp"
#include "sensors/laser_scan.hpp"

namespace formsim {

inline constexpr const char* kTopicSafetyPose = "safety_pose";  ///< [x, y, theta, v, omega, l]

struct BarrierFilterParams {
  std::string type = "barrier";    ///< the filter kind; only barrier certificates so far
  double safe_distance = 1.0;      ///< D_s between two robots' look-ahead points, m
  double gamma = 10.0;             ///< gain of the class-K term (cubic: 1/(m^4 s); linear: 1/s)
  std::string class_k = "cubic";   ///< alpha(h): "cubic" h^3 (Robotarium) or "linear" h
  double look_ahead = 0.05;        ///< l, m ahead of the axle
  double range = 4.0;              ///< m: neighbours whose point is farther are not constrained
  double neighbour_timeout = 0.5;  ///< s after which an announcement is forgotten
  bool predict = true;             ///< carry announcements forward over their age
  int announce_every = 1;          ///< ticks between two announcements of this robot's pose
  bool use_laser = false;          ///< laser returns as static obstacles (needs a laser)
  double laser_range = 1.0;        ///< m: returns nearer than this are obstacles
  double obstacle_distance = 0.5;  ///< D_o between the look-ahead point and a return, m
  int laser_sectors = 16;          ///< the nearest return of each of this many sectors is kept
  /// m/s the filtered command may drive backwards. A laser that looks forward cannot see what
  /// a reversing robot drives into, and neighbours' announcements are only as good as their
  /// localisation: 0 keeps a robot from backing blind into another. The default, above any
  /// wheel's speed, sets no limit.
  double max_reverse = 100.0;

  void validate(const ParamSet& at) const;
  static const Schema<BarrierFilterParams>& schema();
};

/// The robot's limits the filtered command keeps (its nominal geometry, as the firmware uses).
struct FilterLimits {
  double wheel_speed = 0.8;      ///< r * w_max, m/s at each wheel's rim
  double half_wheelbase = 0.22;  ///< b / 2, m
};

/// What one tick of the filter did.
struct FilterOutcome {
  enum class State { kPassed, kModified, kBraked };
  Twist cmd;
  State state = State::kPassed;
  int neighbours = 0;  ///< barrier rows from neighbours
  int obstacles = 0;   ///< barrier rows from laser returns
};

class BarrierFilter {
 public:
  BarrierFilter() = default;
  /// `robots`: how many robots may announce (indices of `hear`); `dt` the tick, s.
  BarrierFilter(const BarrierFilterParams& params, const FilterLimits& limits, std::size_t robots,
                double dt);

  const BarrierFilterParams& params() const { return params_; }
  /// Whether this tick sends an announcement.
  bool announces(std::uint64_t tick) const {
    return tick % static_cast<std::uint64_t>(params_.announce_every) == 0;
  }
  /// What the robot announces: its estimate and the command it drives.
  MessageData announcement(const Pose2& estimate, const Twist& cmd) const;
  /// An announcement from robot `from`, sent at `sent_tick`; older ones than held are ignored.
  void hear(std::size_t from, const MessageData& data, std::uint64_t sent_tick);
  /// The safe command for this tick. `scan` (with `mount`, the sensor's pose in the robot
  /// frame) is read only with use_laser; null: no obstacles.
  FilterOutcome filter(const Pose2& estimate, const Twist& nominal, std::uint64_t tick,
                       const LaserScan* scan = nullptr, const Pose2& mount = {});

 private:
  struct Neighbour {
    bool known = false;
    std::uint64_t sent_tick = 0;
    Pose2 pose;
    Twist cmd;
    double look_ahead = 0.0;
  };
  void addRow(const Vec2& e, double h, double share);

  BarrierFilterParams params_;
  FilterLimits limits_;
  double dt_ = 0.01;
  std::uint64_t timeout_ticks_ = 50;
  bool cubic_ = true;
  std::vector<Neighbour> neighbours_;
  // Scratch, reused tick to tick.
  Eigen::MatrixXd A_;
  Eigen::VectorXd b_;
  int rows_ = 0;
  double jc_ = 1.0, js_ = 0.0;  // cos and sin of the heading, for J
  std::vector<double> sector_best_;
  DenseQpSolver solver_;
};

}  // namespace formsim
