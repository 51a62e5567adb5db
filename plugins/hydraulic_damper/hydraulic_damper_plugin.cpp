// hydraulic_damper as a plugin: a connector law (linear with blow-off) usable
// from TOML as `type = "hydraulic_damper"`. Parameters in schema order are the
// six HydraulicDamperOptions; the relative rate is v = du_b/dt - du_a/dt, the
// built-in viscous damper's convention, so F = C1 v below blow-off.
#include <stdexcept>

#include "hydraulic_damper/hydraulic_damper.hpp"
#include "railcar/plugin.hpp"

namespace {

using namespace railcar;
using hydraulic_damper::HydraulicDamperOptions;

HydraulicDamperOptions options(const double* p) { return {p[0], p[1], p[2], p[3], p[4], p[5]}; }

double force(const double* params, double, double rate, double*) {
  return hydraulic_damper::hydraulic_damper_force(options(params), rate);
}

/// Steepest where it is linear: the larger slope below blow-off (C2 <= C1).
void tangent(const double* params, double* stiffness, double* damping) {
  const HydraulicDamperOptions o = options(params);
  *stiffness = 0.0;
  *damping = o.c1_rebound > o.c1_compression ? o.c1_rebound : o.c1_compression;
}

std::string check(const double* params) {
  try {
    hydraulic_damper::HydraulicDamper d(options(params));  // validates c2 <= c1 and the signs
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

plugin::Manifest manifest() {
  plugin::ConnectorLaw l;
  l.name = "hydraulic_damper";
  l.version = "1.0";
  l.schema = {"hydraulic_damper", ComponentKind::connector,
              "Hydraulic damper with blow-off along one axis: F = C1 v up to the blow-off force Fb, then "
              "Fb + C2 (v - Fb/C1), separately in rebound (v >= 0) and compression (docs/track-inputs.md).",
              {required("c1_rebound", "N s/m", 0.0, kInf, "C1r, slope below blow-off in rebound (> 0)"),
               required("c2_rebound", "N s/m", 0.0, kInf, "C2r, slope beyond blow-off, <= c1_rebound"),
               required("blowoff_rebound", "N", 0.0, kInf, "Fbr, rebound blow-off force (> 0)"),
               required("c1_compression", "N s/m", 0.0, kInf, "C1c (> 0)"),
               required("c2_compression", "N s/m", 0.0, kInf, "C2c, <= c1_compression"),
               required("blowoff_compression", "N", 0.0, kInf, "Fbc (> 0)")}};
  l.memory_slots = 0;
  l.force = &force;
  l.check = &check;
  l.tangent = &tangent;
  return {"hydraulic_damper", "1.0", {}, {l}};
}

}  // namespace

RAILCAR_PLUGIN(manifest)
