// The warp stop of a three-piece truck (issue 28; docs/lateral.md,
// "Connectors", warp_stop): a bolster end sits in its sideframe's window between the columns,
// and its gibs or lands face the sideframe's column lugs across a small gap.
// A relative yaw of bolster and sideframe (truck warp, lozenging) is free
// until the gap closes at the warp angle psi_c, and then the casting's lugs
// bear on the gibs: a stiff restoring moment. One yaw row at the bolster end
// (a = the bolster, b = the sideframe, d = yaw_b - yaw_a [rad]), both senses
// alike:
//   M = 0                       |d| <= psi_c
//   M = K (d -+ psi_c)          beyond (the continuous clearance-spring law)
// It is clearance_spring's continuous law in yaw with equal clearances, and
// reuses that law's force, rest gap, open element and describing function
// (the dead-zone spring's closed form); only its axis, keys and schema are its
// own. Where the clearance comes from (US 6,227,122: a warp angle limited to
// less than 2 degrees by the gib-to-lug gap) and what is ours (the stiffness)
// is in docs/lateral.md and at the truck that uses it.
#pragma once

#include "components/connectors/clearance_spring.hpp"

namespace railcar {

struct WarpStop : ClearanceSpring {
  static constexpr const char* name = "warp_stop";
  static constexpr MetricRole metric_role = MetricRole::none;  // a yaw stop is not the suspension's bottoming
  static constexpr const char* keys[] = {"stiffness", "warp_clearance"};
  static constexpr int stored = 3;  // K, psi_c, psi_c: clearance_spring's K, CT, CC
  static constexpr RowAxis row_axes[] = {RowAxis::yaw};
  static constexpr int kContinuous = static_cast<int>(ClearanceLaw::continuous);
  static void derive(double* p) { p[2] = p[1]; }
  template <class T>
  static LawOutput<1, T> evaluate(const T* p, int, const LawInput<1, T>& in) {
    return ClearanceSpring::evaluate(p, kContinuous, in);
  }
  static double pin_edge(const double*, int, double) { return NAN; }  // continuous: no jump
#ifndef RAILCAR_GENERATED_KERNEL
  static LawDescribing describe(const double* p, int, int row, const double* rest, double X, double w) {
    return ClearanceSpring::describe(p, kContinuous, row, rest, X, w);
  }
  static int mode(const std::map<std::string, std::string>&) { return kContinuous; }
  static const ComponentSchema& schema() {
    using namespace bounds;
    static const ComponentSchema s{
        "warp_stop",
        ComponentKind::connector,
        "Warp stop of a three-piece truck's bolster end (the gibs or lands against the sideframe's column lugs): "
        "one yaw row (a = the bolster, b = the sideframe), free for |d| <= warp_clearance, K (d -+ warp_clearance) "
        "beyond (clearance_spring's continuous law in yaw; docs/lateral.md).",
        {required("stiffness", "N m/rad", kMinPositive, kMaxStiffness, "K, the stop's yaw stiffness once closed"),
         required("warp_clearance", "rad", 0.0, kMaxAngleClearance, "psi_c, the warp angle where the gap closes")},
        ConnectorAxes::vertical_and_lateral};
    return s;
  }
#endif
};

}  // namespace railcar
