// The component tests' hand values, written against the laws' scalar
// arguments: each call packs its arguments into the law's parameter array and
// inputs and calls the law's evaluate() (components/connectors/*.hpp), the same
// function both kernels run.
#pragma once

#include "components/connectors/connector_list.hpp"

namespace railcar {

template <class Law, int R = Law::rows>
LawOutput<R> call_law(std::initializer_list<double> params, int mode, LawInput<R> in) {
  double p[Law::stored] = {};
  int k = 0;
  for (double v : params) p[k++] = v;
  Law::derive(p);
  return Law::evaluate(p, mode, in);
}

inline double linear_spring_force(double K, double d) { return call_law<LinearSpring>({K}, 0, {{d}, {0.0}, 0.0}).f[0]; }
inline double viscous_damper_force(double C, double v) { return call_law<ViscousDamper>({C}, 0, {{0.0}, {v}, 0.0}).f[0]; }
inline double clearance_spring_force(double K, double ct, double cc, ClearanceLaw law, double d) {
  return call_law<ClearanceSpring>({K, ct, cc}, static_cast<int>(law), {{d}, {0.0}, 0.0}).f[0];
}
inline double sidebearer_force(double K, double gap, ClearanceLaw law, double d) {
  return call_law<Sidebearer>({K, gap}, static_cast<int>(law), {{d}, {0.0}, 0.0}).f[0];
}
inline double constant_contact_sidebearer_force(double K, double preload, double C, double d, double v) {
  return call_law<ConstantContactSidebearer>({K, preload, C}, 0, {{d}, {v}, 0.0}).f[0];
}
inline double stucki_damper_force(double c1, double c2, double c0, double vb, double v) {
  return call_law<StuckiDamper>({c1, c2, c0, vb}, 0, {{0.0}, {v}, 0.0}).f[0];
}
inline double wheel_rail_contact_force(double K, double C, double d, double v) {
  return call_law<WheelRailContact>({K, C}, 0, {{d}, {v}, 0.0}).f[0];
}
struct CentreplateForces {
  double vertical, lateral;
};
inline CentreplateForces centreplate_forces(double kv, double kl, double dv, double dl) {
  const LawOutput<2> o = call_law<Centreplate>({kv, kl}, 0, {{dv, dl}, {0.0, 0.0}, 0.0});
  return {o.f[0], o.f[1]};
}
struct SliderResult {
  double force, slip;
};
inline SliderResult slider_friction(double K, double FC, double d, double v, double s) {
  const LawOutput<1> o = call_law<SliderFriction>({K, FC}, static_cast<int>(SliderMemory::numerics), {{d}, {v}, s});
  return {o.f[0], o.memory};
}
struct SliderRate {
  double force, slip_rate;
};
inline SliderRate integrated_slider_friction(double K, double FC, double d, double v, double s) {
  const LawOutput<1> o = call_law<SliderFriction>({K, FC}, static_cast<int>(SliderMemory::integrated), {{d}, {v}, s});
  return {o.f[0], o.memory_rate};
}

}  // namespace railcar
