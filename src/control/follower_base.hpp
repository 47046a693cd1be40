// What every follower shares: it listens to its direct leader only (the network delivers just
// that link), keeps the leader's latest position, learns of the finish, and builds a track that
// the Giovanni law follows. To its own followers it is a leader: it announces its own track
// point by point as it passes them, its position, and the finish it has reached - so chains
// (1 -> 2 -> 3) need no other messages.
#pragma once

#include <optional>
#include <string>

#include "control/announcer.hpp"
#include "control/controller.hpp"
#include "control/giovanni_controller.hpp"
#include "control/path_tracker.hpp"
#include "control/point_order.hpp"

namespace formsim {

/// The parameters every follower has: the Giovanni ones, segment splitting, announcements.
struct FollowerParams {
  GiovanniParams giovanni;
  double max_segment = 0.0;  ///< m, split received segments longer than this; 0 = off
  /// "leader_index" (control/point_order.hpp) or "arrival": fold points in as they arrive, as
  /// the thesis's followers (and formsim before it ordered them) did, to study that defect.
  std::string point_order = "leader_index";
  AnnouncerParams announce;

  void validate(const ParamSet& at) const { giovanni.validate(at); }
  static const Schema<FollowerParams>& schema();
};

class FollowerBase : public Controller {
 public:
  void reset(const Pose2& start) override;
  bool finished() const override { return finished_; }
  void compute(const Observation& obs, ControlOutput& out) final;

  /// The track built so far (the start, then points derived from the leader's, in leader order).
  const Path& track() const { return tracker_.path(); }
  /// The leader points received, by leader index.
  const ReceivedPoints& received() const { return received_; }
  /// Late points dropped because the follower had passed their place; repeats ignored.
  std::size_t stalePoints() const { return stale_; }
  std::size_t duplicatePoints() const { return duplicates_; }

 protected:
  /// Track points reserved at reset: no allocation while receiving up to this many (an hour of
  /// the thesis's Eight), and one per doubling after that.
  static constexpr std::size_t kReservedTrackPoints = 8192;
  /// Takes the Giovanni and common parameters (already validated) and checks the speed
  /// against the robot's limits.
  void configureCommon(const FollowerParams& p, const ParamSet& params,
                       const ControllerContext& context);
  /// Folds point `index` of the leader's track into the follower's track. Called in leader
  /// order: each index is larger than every index folded in since the last rewind().
  virtual void onPathPoint(const Vec2& p, std::size_t index) = 0;
  /// Restores the fold's memory to what it was right after leader point `after` was folded in
  /// (empty: before the first); the track has already been cut back to that moment.
  virtual void rewind(std::optional<std::size_t> after) = 0;
  /// One control step after the inbox was read: sets out.cmd (and out.waiting).
  virtual void step(const Observation& obs, ControlOutput& out) = 0;

  /// A goal reached while points were still coming (the end-of-path model) left the follower
  /// standing short of its last track point: it has stalled, its task is not done.
  bool stoppedShort() const { return tracker_.goalReached() && !tracker_.reachedFinalEnd(); }

  /// Appends a point to the track, splitting segments longer than max_segment.
  void appendToTrack(const Vec2& p);

  GiovanniGains gains_;
  double base_speed_ = 0.0;
  double max_segment_ = 0.0;
  PathTracker tracker_;
  std::optional<Pose2> leader_pose_;
  bool finish_received_ = false;
  bool finished_ = false;  ///< set by step(): the follower's task is done

 private:
  /// Places a received "path" message by the leader's index (control/point_order.hpp).
  void receivePathPoint(const Vec2& p, std::size_t index);

  Announcer announcer_;
  ReceivedPoints received_;
  std::size_t stale_ = 0, duplicates_ = 0;
  bool arrival_order_ = false;
  std::size_t arrivals_ = 0;  ///< points folded in arrival order, their stand-in index
};

}  // namespace formsim
