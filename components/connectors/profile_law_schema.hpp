// The schema keys that the two profile laws (wheel_rail_profile: a wheelset's
// contact from its table against y; wheel_rail_elastic: one wheel's Hertz
// contacts) share: the steel's constants, the profile pair's placement and the
// knife edge's crown, stated once, in the order both laws read p[]; and the
// profile files. Each law's schema() puts its own keys around them.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "components/schema/physical_bounds.hpp"
#include "railcar/parameter_spec.hpp"

namespace railcar {

/// A profile law's parameters: friction_coefficient (its doc the law's own:
/// per wheel or per contact), young_modulus, poisson_ratio, then `before`, the
/// pair's placement (gauge, back_to_back, nominal_radius, rail_inclination),
/// `table` (the law's own table ranges), knife_edge_crown_radius and `after`.
inline std::vector<ParameterSpec> profile_law_parameters(const std::string& friction_doc,
                                                         std::vector<ParameterSpec> before,
                                                         std::vector<ParameterSpec> table,
                                                         std::vector<ParameterSpec> after) {
  using namespace bounds;
  std::vector<ParameterSpec> out = {
      with_default("friction_coefficient", "1", 0.3, kMinPositive, 10.0, friction_doc),
      with_default("young_modulus", "N/m^2", 2.1e11, 1e9, 1e13, "E of wheel and rail steel (Hertz)"),
      with_default("poisson_ratio", "1", 0.3, 0.0, 0.5, "nu of wheel and rail steel (Hertz, Kalker)")};
  out.insert(out.end(), before.begin(), before.end());
  const ParameterSpec placement[] = {
      with_default("gauge", "m", 1.4351, 0.5, 2.0,
                   "track gauge between the gauge faces 15.9 mm below the crown (56.5 in); on knife-edge rails "
                   "the distance between the knife edges"),
      with_default("back_to_back", "m", 1.3462, 0.5, 2.0, "the wheels' back-to-back distance (53 in)"),
      with_default("nominal_radius", "m", 0.4572, kMinPositive, kMaxLength,
                   "the wheels' rolling radius at the tape line (36 in wheels)"),
      with_default("rail_inclination", "1", 40.0, 0.0, 1000.0,
                   "rail cant as 1:N (0: upright rails), the rails' inward inclination")};
  out.insert(out.end(), std::begin(placement), std::end(placement));
  out.insert(out.end(), table.begin(), table.end());
  out.push_back(with_default("knife_edge_crown_radius", "m", 0.254, 1e-3, 10.0,
                             "on a knife-edge rail only: the rail's lateral radius for the Hertz ellipse (10 in)"));
  out.insert(out.end(), after.begin(), after.end());
  return out;
}

/// The profile files of a profile law (both required paths).
inline std::vector<TextSpec> profile_law_texts() {
  return {{"wheel_profile", std::nullopt, "the wheel profile file (docs/lateral.md, \"Profile files\")", true},
          {"rail_profile", std::nullopt, "the rail profile file", true}};
}

}  // namespace railcar
