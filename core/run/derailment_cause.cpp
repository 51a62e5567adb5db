#include "core/run/derailment_cause.hpp"

#include <cmath>

#include "core/assembler/wheel_forces.hpp"

namespace railcar {

std::string derailment_cause(const Model& m, int state) {
  if (state < 0 || state >= m.nq) return "";  // a rate: no place to judge
  const int body = m.body_of(state);
  if (body < 0) return "";
  const std::string& name = m.body_names[static_cast<size_t>(body)];
  if (m.body_dof(name, DofKind::translation(Axis::y)) != state) return "";
  for (const WheelsetSource& w : wheelset_sources(m)) {
    if (w.body != name) continue;
    const WheelPairForces rest = wheelset_rest(m, w);
    if (!std::isfinite(rest.flange_angle)) return "";  // no flange: a plain runaway
    return "likely cause: a derailment in the model: the wheelset is off its rails, far beyond its flangeway, where its "
           "wheel/rail law '" + w.law.name + "' is not valid (the run stops there); its place against the track and its "
           "wheels' contact angles (history channels wheelset." + w.name + ".lateral, wheel." + w.name +
           ".<left|right>.contact_angle; .wheel_climb is 1 once the wheel is past its contact table) show how it climbed (docs/chapter11.md, \"The empty hopper's yaw-and-sway runaway\")";
  }
  return "";
}

}  // namespace railcar
