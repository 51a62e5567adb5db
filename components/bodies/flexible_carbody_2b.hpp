// Flexible carbody with a second vertical bending mode: the flexible carbody
// (thesis 3.3, first bending q = cos(pi x/L_cen), first torsion r) plus q2, the
// first antisymmetric free-free bending mode of a uniform beam of the carbody's
// length L_car (the "S" mode, nodes at the centre and near the trucks):
//
//   phi2(x) = [sin(b x) + (sin(b a) / sinh(b a)) sinh(b x)] / (2 sin(b a)),
//   a = L_car / 2,  b a = 3.92660231 (root of tan = tanh; b L_car = 7.85320462),
//
// normalised to 1 at the front end (x = a) and -1 at the rear (Blevins,
// Formulas for Natural Frequency and Mode Shape, 1979, Table 8-1, free-free
// beam, mode 2; Timoshenko, Vibration Problems in Engineering, 5.3). For a mass
// spread evenly over L_car it is orthogonal to bounce, pitch and q (odd in x),
// its modal mass is M_C / 4 (int phi2^2 dx = L_car / 4) and its modal stiffness
// EI int phi2''^2 dx = EI (b L_car)^4 / (4 L_car^3).
#pragma once

#include "components/bodies/body_model.hpp"
#include "components/schema/parameter_spec.hpp"

namespace railcar {

const ComponentSchema& flexible_carbody_2b_schema();
BodyModel build_flexible_carbody_2b(const ParameterValues& v, const Eigen::Vector3d& position);

namespace carbody {
/// b a of phi2 above: the first positive root of tan(b a) = tanh(b a) above pi.
inline constexpr double kSecondBendingHalfWavenumber = 3.92660231204791877;
/// phi2 at the offset dx from the centre of a carbody of length `length`.
double second_bending_shape(double dx, double length);
}  // namespace carbody

}  // namespace railcar
