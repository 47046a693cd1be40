#include <stdexcept>

#include "control/consensus_controller.hpp"
#include "control/controller.hpp"
#include "control/distance_follower.hpp"
#include "control/giovanni_controller.hpp"
#include "control/leader_controller.hpp"
#include "control/offset_follower.hpp"
#include "control/separation_bearing.hpp"
#include "control/separation_separation.hpp"
#include "control/virtual_structure.hpp"
#include "control/wander_controller.hpp"

namespace formsim {

void ControllerRegistry::add(ControllerInfo info) {
  if (find(info.type) != nullptr)
    throw std::invalid_argument("controller type '" + info.type + "' is already registered");
  entries_.push_back(std::move(info));
}

const ControllerInfo* ControllerRegistry::find(const std::string& type) const {
  for (const ControllerInfo& e : entries_)
    if (e.type == type) return &e;
  return nullptr;
}

bool ControllerRegistry::hasPlugin(const std::string& library) const {
  for (const std::string& p : plugins_)
    if (p == library) return true;
  return false;
}

std::string ControllerRegistry::typeList() const {
  std::string s;
  for (const ControllerInfo& e : entries_) s += (s.empty() ? "" : ", ") + e.type;
  return s;
}

// The table of built-in controller types, in the order `formsim list controllers` prints them.
ControllerRegistry builtinControllers() {
  ControllerRegistry r;
  r.add(GiovanniController::info());
  r.add(LeaderController::info());
  r.add(DistanceFollower::info());
  r.add(OffsetFollower::info());
  r.add(WanderController::info());
  r.add(SeparationBearingController::info());
  r.add(SeparationSeparationController::info());
  r.add(ConsensusController::info());
  r.add(VirtualStructureController::info());
  return r;
}

}  // namespace formsim
