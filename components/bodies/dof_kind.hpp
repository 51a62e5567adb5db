// What a body's freedom is, as the body declares it (Drake's declared state):
// every consumer (units, total weight, metrics, modes' names, the lateral
// check) reads this, never the DOF's name, so a body may name its freedoms as
// it likes.
//
// Axes are the car frame's (docs/assembly-format.md, body_model.hpp): x
// longitudinal (forward), y lateral (left), z vertical (up). A rigid-body
// freedom is a translation along an axis (longitudinal x, lateral y, vertical
// z) or a small rotation about one (roll about x, pitch about y, yaw about z).
// A modal coordinate is the amplitude of a deformation shape; it is measured
// as a translation (the bending modes: a displacement along z) or as a
// rotation (the torsion mode: a roll angle), and names the shape it scales.
// The unit follows from the motion: m for a translation, rad for a rotation.
#pragma once

#include <string>

namespace railcar {

enum class Axis { x, y, z };

struct DofKind {
  enum class Motion { translation, rotation };
  Motion motion = Motion::translation;
  Axis axis = Axis::z;
  /// A modal coordinate's shape reference: what shape the amplitude scales and
  /// where it is normalised ("cos(pi x / L_cen), 1 at the car centre (eq.
  /// 3.3.1)"). Empty for a rigid-body freedom.
  std::string shape;

  static DofKind translation(Axis a) { return {Motion::translation, a, {}}; }
  static DofKind rotation(Axis a) { return {Motion::rotation, a, {}}; }
  static DofKind modal_translation(Axis a, std::string shape) { return {Motion::translation, a, std::move(shape)}; }
  static DofKind modal_rotation(Axis a, std::string shape) { return {Motion::rotation, a, std::move(shape)}; }

  bool modal() const { return !shape.empty(); }
  /// The coordinate's unit: "m" for a translation, "rad" for a rotation (rigid or modal).
  const char* unit() const { return motion == Motion::rotation ? "rad" : "m"; }
  /// A rigid-body translation along `a` (not a mode measured along it).
  bool is_translation(Axis a) const { return !modal() && motion == Motion::translation && axis == a; }
  /// A rigid-body rotation about `a` (not a mode measured about it).
  bool is_rotation(Axis a) const { return !modal() && motion == Motion::rotation && axis == a; }
  bool operator==(const DofKind&) const = default;
};

}  // namespace railcar
