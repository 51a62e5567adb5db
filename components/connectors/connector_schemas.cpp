#include "components/connectors/connector_schemas.hpp"

#include "components/schema/physical_bounds.hpp"

namespace railcar {

namespace {
using namespace bounds;
const std::map<std::string, std::vector<std::string>> kLawChoice = {{"law", {"continuous", "listing"}}};
}

const ComponentSchema& linear_spring_schema() {
  static const ComponentSchema s{"linear_spring", ComponentKind::connector,
                                 "Linear spring F = K d along one axis (listing FSR1V, FSR1L).",
                                 {required("stiffness", "N/m", kMinPositive, kMaxStiffness, "K (listing KSUSV, KSUSL)")}};
  return s;
}

const ComponentSchema& viscous_damper_schema() {
  static const ComponentSchema s{"viscous_damper", ComponentKind::connector,
                                 "Viscous damper F = C v along one axis.",
                                 {required("damping", "N s/m", 0.0, kMaxDamping, "C")}};
  return s;
}

const ComponentSchema& clearance_spring_schema() {
  static const ComponentSchema s{
      "clearance_spring",
      ComponentKind::connector,
      "Spring acting outside a clearance band -compression_clearance <= d <= tension_clearance "
      "(listing CFSR1V, CFSR1L: suspension bottoming and lateral stops). law = continuous: "
      "K (d -/+ clearance); law = listing: K d.",
      {required("stiffness", "N/m", kMinPositive, kMaxStiffness, "K (listing KSUSCV, KSUSCL)"),
       required("tension_clearance", "m", 0.0, kMaxClearance, "clearance for d > 0 (listing CSVT, CSLT)"),
       required("compression_clearance", "m", 0.0, kMaxClearance, "clearance for d < 0 (listing CSVC, CSLC)")},
      ConnectorAxes::vertical_or_lateral,
      kLawChoice};
  return s;
}

const ComponentSchema& slider_friction_schema() {
  static const ComponentSchema s{
      "slider_friction",
      ComponentKind::connector,
      "Coulomb friction of Heller et al. (eqs. 3.6.1-3.6.5): friction spring K_F in series with a slip "
      "memory; sticks below the breakaway force F_C (listing QFSR1V, XR1OLD). memory = numerics: the slip "
      "memory is updated as [solver] numerics says (listing: at every evaluation; exact: once per step); "
      "memory = integrated: the stuck position is a state integrated with the car, ds/dt = -v while sliding "
      "in the direction of the force, 0 while stuck, the force clamped to F_C (docs/model.md).",
      {required("stiffness", "N/m", kMinPositive, kMaxStiffness, "friction spring K_F (listing KSUSFV, KSUSFL)"),
       required("breakaway_force", "N", 0.0, kMaxForce, "F_C (listing FRICTV, FRICTL)")},
      ConnectorAxes::vertical_or_lateral,
      {{"memory", {"numerics", "integrated"}}}};
  return s;
}

const ComponentSchema& stucki_damper_schema() {
  static const ComponentSchema s{
      "stucki_damper",
      ComponentKind::connector,
      "Stucki stabiliser, compression only: C1 v for 0 < v < v_b, C2 v + C0 above, 0 for v <= 0 "
      "(listing DFSR1V).",
      {required("c1", "N s/m", 0.0, kMaxDamping, "region-1 coefficient (listing CSUSV1)"),
       required("c2", "N s/m", 0.0, kMaxDamping, "region-2 coefficient (listing CSUSV2)"),
       required("c0", "N", 0.0, kMaxForce, "region-2 intercept (listing C0)"),
       with_default("breakpoint_velocity", "m/s", 0.0254, kMinPositive, kMaxVelocity, "v_b between the regions (listing .0254)")}};
  return s;
}

const ComponentSchema& wheel_rail_contact_schema() {
  static const ComponentSchema s{
      "wheel_rail_contact",
      ComponentKind::connector,
      "Vertical wheel/rail contact against a rail input: K d + C v while d = z_rail - z_wheel > 0, "
      "0 when the wheel lifts (listing FWRFR1).",
      {required("stiffness", "N/m", kMinPositive, kMaxStiffness, "K_rail (listing KRAIL)"),
       required("damping", "N s/m", 0.0, kMaxDamping, "C_rail (listing CRAIL)")},
      ConnectorAxes::vertical_to_rail};
  return s;
}

const ComponentSchema& centreplate_schema() {
  static const ComponentSchema s{
      "centreplate",
      ComponentKind::connector,
      "Centreplate edge: compression-only vertical spring and a lateral spring that acts only while the "
      "vertical one is in contact (listing FCER1V, FCER1L).",
      {required("vertical_stiffness", "N/m", kMinPositive, kMaxStiffness, "K_cen,v (listing KCENV)"),
       required("lateral_stiffness", "N/m", kMinPositive, kMaxStiffness, "K_cen,l (listing KCENL)")},
      ConnectorAxes::vertical_and_lateral};
  return s;
}

const ComponentSchema& sidebearer_schema() {
  static const ComponentSchema s{
      "sidebearer",
      ComponentKind::connector,
      "Sidebearer: compression-only spring with a gap (listing FCBR1, eq. 3.4.19). law = continuous: "
      "K (d - gap); law = listing: K d once d > gap.",
      {required("stiffness", "N/m", kMinPositive, kMaxStiffness, "K_cb (listing KCB)"),
       required("gap", "m", 0.0, kMaxClearance, "clearance (listing CCB)")},
      ConnectorAxes::vertical_or_lateral,
      kLawChoice};
  return s;
}

const ComponentSchema& constant_contact_sidebearer_schema() {
  static const ComponentSchema s{
      "constant_contact_sidebearer",
      ComponentKind::connector,
      "Constant-contact sidebearer: a preloaded elastic pad, preload + K d + C v while the elastic force "
      "preload + K d is positive, never pulling; lifts off at d = -preload/K. Replaces the gapped "
      "sidebearer of the listing (eq. 3.4.19) in layouts with constant-contact sidebearers.",
      {required("stiffness", "N/m", kMinPositive, kMaxStiffness, "pad stiffness K (typically 1-2 MN/m)"),
       required("preload", "N", 0.0, kMaxForce, "pad force at d = 0, both bodies at their nominal positions"),
       with_default("damping", "N s/m", 0.0, 0.0, kMaxDamping, "pad damping C")}};
  return s;
}

}  // namespace railcar
