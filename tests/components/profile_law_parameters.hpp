// The wheel_rail_profile law's stored parameters for a shipped profile pair,
// tabulated as the assembler tabulates them (keys in the schema's order), for
// the component tests of the law (wheel_rail_profile_test.cpp, its wheel-loads
// and track-relative tests): one place for the keys' order and the fixtures'
// common values (mu 0.3, E 210 GPa, nu 0.3, W 100 kN, back to back 1.3462 m,
// r0 0.4572 m, knife-edge crown 0.254 m).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <string>
#include <vector>

#include "components/connectors/connector_types.hpp"
#include "core/contact/contact_geometry.hpp"
#include "core/contact/profile.hpp"
#include "core/contact/profile_curve.hpp"

namespace railcar {

/// A shipped profile file, assemblies/profiles/NAME.
inline std::string profile_file(const char* name) {
  return std::string(RAILCAR_ASSEMBLIES_DIR) + "/profiles/" + name;
}

/// The law's parameters for WHEEL on RAIL at the given gauge [m], rail
/// inclination (1:N; 0 for none), table half width [m] and speed [m/s].
inline std::vector<double> profile_law_parameters(const char* wheel, const char* rail, double gauge,
                                                  double inclination, double half_width, double speed) {
  using P = WheelRailProfile;
  std::vector<double> p(P::stored, 0.0);
  const double keys[] = {0.3, 2.1e11, 0.3, 1e5, gauge, 1.3462, 0.4572, inclination, half_width, 0.254};
  std::copy(std::begin(keys), std::end(keys), p.begin());
  ParameterValues v;
  v.words = {{"wheel_profile", profile_file(wheel)}, {"rail_profile", profile_file(rail)}};
  EXPECT_EQ(P::tabulate(p.data(), v), "");
  p[P::kSpeed] = speed;
  return p;
}

/// The cone on knife edges at lateral displacement y, from core/contact itself
/// (the hand values' source), at nominal radius r0 and rail half distance b.
inline contact::ContactState cone_contact(double y, double r0, double b) {
  contact::ContactSetup setup;
  setup.nominal_radius = r0;
  setup.rail_half_distance = setup.tape_line_half_distance = b;
  return contact::solve_contact(contact::ProfileCurve(contact::read_profile(profile_file("conical_wheel.csv"))),
                                contact::ProfileCurve(contact::read_profile(profile_file("knife_edge_rail.csv"))),
                                setup, y);
}

}  // namespace railcar
