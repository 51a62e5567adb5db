// The lateral creepage and the lateral creep force of one wheel/rail contact
// resolved in the contact's own plane (issues 25 and 28; docs/lateral.md
// "Creepages and creep forces in the contact plane"): the one place where both
// profile contact laws (wheel_rail_profile.hpp, the rigid law, and
// wheel_rail_elastic.hpp, the elastic wheel law) turn a contact's lateral
// tangent into track-frame components. <cmath> only: the generated kernel
// compiles it.
//
// Frame and signs (the laws' own): track frame y lateral (+ left), z up; a
// wheel's side s = +1 left, -1 right; its contact angle delta from the track
// vertical, positive where the contact normal tilts towards the track centre
// (the flange's way): the rail's normal force on the wheel is
//   n = (-s sin delta, cos delta)              (y, z),
// so the lateral tangent of the contact patch, in the plane of the axle and
// perpendicular to n, pointing to the field side on a tread (+y on the left
// wheel), is
//   t = (cos delta, s sin delta).
// The longitudinal tangent stays x (the normal has no x part: the contact in
// the plane through the axle, small yaw), so the longitudinal creepage and
// force are unchanged by the rotation.
//
// Creepage (Kalker's definition: the rigid-body slip velocity of the wheel's
// material point at the contact relative to the rail's, resolved on the
// patch's tangents, over the rolling speed V; Kalker, Three-dimensional
// elastic bodies in rolling contact, 1990, ch. 1; Shabana, Zaazaa &
// Sugiyama, Railroad Vehicle Dynamics, CRC 2008, the creepages as the
// relative velocity projected on the contact frame's tangents): the wheel's
// contact point moves at (v_y, v_z) against its rail (from the wheelset's
// lateral, vertical and roll rates), and the axle's rolling at the yaw psi
// slides it laterally at -V psi in the track frame (the rolling velocity
// along the yawed wheel's heading); along t:
//   eta = (v_y cos delta + s v_z sin delta) / V - psi cos delta.
// At delta = 0 this is the track plane's (v_y/V - psi). A law whose wheelset
// follows the rail rigidly (the rigid profile law: its rise and roll follow y
// through the contact geometry) has no normal slip, v . n = 0, so v_z = s
// tan(delta) v_y and eta = v_y / (V cos delta) - psi cos delta: the contact
// point slides up the slope at v_y / cos delta.
//
// Force: Kalker's tangential force F along t (F = -f22 eta - f23 phi, then
// saturated, in the laws' creep path) acts on the wheel with
//   lateral  F cos delta,    vertical  s F sin delta.
// With the normal force N along n and a saturated F = mu N along +t (the rail
// resisting a flange climb on the left wheel) the wheel's L = N sin delta - mu N
// cos delta (flange-ward) and V = N cos delta + mu N sin delta, so L/V is
// Nadal's (tan delta - mu) / (1 + mu tan delta) exactly (Nadal 1908; Iwnicki
// (ed.), Handbook of Railway Vehicle Dynamics, 2006, the derailment chapter).
#pragma once

#include <cmath>

namespace railcar {

/// A contact's lateral tangent t = (cos delta, s sin delta) in the track frame
/// (y, z): cos(delta) and the side-signed sin(delta).
struct ContactTangent {
  double c;   // cos(delta)
  double ss;  // s sin(delta), s = +1 left wheel, -1 right
};

/// The tangent at contact angle delta [rad] (flange-ward positive) of the
/// wheel on side s (+1 left, -1 right).
inline ContactTangent contact_tangent(double delta, double s) { return {std::cos(delta), s * std::sin(delta)}; }

/// The tangent from tan(delta) (the rigid law's tables give tan(delta) as its
/// normal forces' push): cos = 1 / sqrt(1 + tan^2), sin = tan cos, so that
/// c^2 + ss^2 = 1 wherever the tables are read (between rows included).
inline ContactTangent contact_tangent_from_tan(double tan_delta, double s) {
  const double c = 1.0 / std::sqrt(1.0 + tan_delta * tan_delta);
  return {c, s * tan_delta * c};
}

/// The lateral creepage along t of a contact point moving at (vy, vz) [m/s]
/// against its rail, with the wheelset's yaw psi [rad] at speed V [m/s].
inline double contact_lateral_creepage(const ContactTangent& t, double vy, double vz, double V, double psi) {
  return (vy * t.c + t.ss * vz) / V - psi * t.c;
}

/// The vertical velocity of a contact point that slides along its rail's
/// surface at lateral velocity vy (no normal slip, v . n = 0): s tan(delta) vy.
inline double contact_constrained_rise_rate(const ContactTangent& t, double vy) { return t.ss / t.c * vy; }

/// A tangential force F [N] along t in the track frame: lateral F cos(delta),
/// vertical s F sin(delta).
struct TrackComponents {
  double fy, fz;
};
inline TrackComponents contact_tangent_force(const ContactTangent& t, double F) { return {F * t.c, F * t.ss}; }

}  // namespace railcar
