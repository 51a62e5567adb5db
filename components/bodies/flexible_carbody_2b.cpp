#include "components/bodies/flexible_carbody_2b.hpp"

#include <cmath>

#include "components/bodies/flexible_carbody.hpp"
#include "components/schema/physical_bounds.hpp"

namespace railcar {

using namespace bounds;

namespace carbody {
double second_bending_shape(double dx, double length) {
  const double ba = kSecondBendingHalfWavenumber, b = ba / (length / 2.0);
  return (std::sin(b * dx) + (std::sin(ba) / std::sinh(ba)) * std::sinh(b * dx)) / (2.0 * std::sin(ba));
}
}  // namespace carbody

namespace {
BodyDof second_bending(double length) {
  return {"bending_2",
          DofKind::modal_translation(Axis::z, "phi2(x), free-free beam mode 2, 1 at the front end"),
          [length](const Eigen::Vector3d& r) {
            // The centre is a node: exact zero there, no term.
            return r.x() == 0.0 ? 0.0 : carbody::second_bending_shape(r.x(), length);
          }, {}};
}
}  // namespace

const ComponentSchema& flexible_carbody_2b_schema() {
  static const ComponentSchema s = [] {
    ComponentSchema f = flexible_carbody_schema();
    f.type = "flexible_carbody_2b";
    f.doc = "Flexible carbody with a second vertical bending mode bending_2: the first antisymmetric free-free "
            "beam mode over the carbody length, 1 at the front end and -1 at the rear (Blevins Table 8-1, "
            "mode 2; modal mass M_C/4, stiffness EI 7.8532^4 / (4 L_car^3)). DOFs: vertical, lateral, pitch, "
            "roll, bending, torsion, bending_2. Everything else as flexible_carbody: " + f.doc;
    f.parameters.push_back(with_default("bending_2_damping", "N s/m", 125000.0, 0.0, kMaxModalDamping,
                                        "modal damping of bending_2 (default: the first mode's listing value)"));
    return f;
  }();
  return s;
}

BodyModel build_flexible_carbody_2b(const ParameterValues& v, const Eigen::Vector3d& position) {
  const double L = v.at("length");
  BodyModel b = carbody::flexible_part(v, position, {second_bending(L)});
  const int q2 = 6;
  const double lambda = 2.0 * carbody::kSecondBendingHalfWavenumber;  // b L_car
  const double l2 = lambda * lambda;
  b.mass(q2, q2) = v.at("mass") / 4.0;
  b.stiffness(q2) = v.at("bending_stiffness") * (l2 * l2) / (4.0 * (L * L * L));
  b.damping(q2) = v.at("bending_2_damping");
  // The weight (a uniform field) does no work on an odd mode: no gravity term.
  return b;
}

}  // namespace railcar
