#include "core/formation_goal.hpp"

#include <cmath>

namespace formsim {

const Schema<FormationSpec>& FormationSpec::schema() {
  static const Schema<FormationSpec> s =
      Schema<FormationSpec>()
          .choice("kind", &FormationSpec::kind, {"offset", "along_track"},
                  "offset: a point fixed in the leader's path frame; along_track: a distance "
                  "behind it on its track")
          .vec2("offset", &FormationSpec::offset, "m", Range::closed(-1000.0, 1000.0),
                "kind offset: the point in the leader's path frame, [along, left]")
          .number("along_track", &FormationSpec::along_track, "m", Range::above(0.0, 1000.0),
                  "kind along_track: the distance behind the leader on its track")
          .number("band", &FormationSpec::band, "m", Range::above(0.0, 100.0),
                  "formation error counted as in formation (time_in_formation)");
  return s;
}

void FormationSpec::validate(const ParamSet& at) const {
  if (kind == "offset" && offset.norm() == 0.0)
    throw at.error("offset", "a formation point on the leader itself: give a non-zero offset");
}

FormationGoal FormationSpec::goal() const {
  FormationGoal g;
  g.band = band;
  if (kind == "offset") {
    g.kind = FormationGoal::Kind::kOffset;
    g.offset = offset;
    g.d_target = offset.norm();
  } else {
    g.kind = FormationGoal::Kind::kAlongTrack;
    g.d_target = along_track;
  }
  return g;
}

}  // namespace formsim
