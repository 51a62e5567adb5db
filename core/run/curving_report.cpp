#include "core/run/curving_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/assembler/wheel_forces.hpp"
#include "core/output/csv_header.hpp"
#include "core/rail/track_geometry.hpp"
#include "core/rail/track_geometry_file.hpp"
#include "core/run/derailment_quotients.hpp"
#include "core/util/exit_codes.hpp"

namespace railcar {

namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "nan";
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

double sense(double curvature) { return curvature < 0.0 ? -1.0 : 1.0; }

}  // namespace

CurveStatement CurveStatement::of(double radius, double cant, double rail_spacing, const std::string& dashes) {
  if (!(std::fabs(radius) >= 1.0 / kMaxTrackCurvature))
    throw BadInput(dashes + "radius: expected |R| >= " + number(1.0 / kMaxTrackCurvature) +
                   " m (signed: positive for a curve to the left), got " + number(radius));
  if (!(std::fabs(cant) < rail_spacing))
    throw BadInput(dashes + "cant: expected |C| below " + dashes + "rail-spacing (" + number(rail_spacing) +
                   " m), got " + number(cant));
  // Signed as the curve: positive cant raises the outer rail (the track leans into the curve).
  const double c = sense(radius) * cant;
  return {1.0 / radius, c, cant_angle(c, rail_spacing), rail_spacing};
}

double CurveStatement::deficiency(double speed, double g) const {
  return sense(curvature) * cant_deficiency(speed, curvature, cant, spacing, g);
}

double CurveStatement::unbalanced(const CurvingPoint& p) const { return sense(curvature) * p.uncompensated; }

void require_wheelsets(const Model& m, const std::string& file) {
  if (wheelset_sources(m).empty())
    throw BadInput(file + ": no lateral wheel/rail law (wheel_rail_creep, wheel_rail_profile or wheel_rail_elastic): "
                          "curving needs them (docs/lateral.md)");
}

double wheel_l_over_v(const WheelsetCurving& w, int side) {
  const double outward = side == 0 ? -w.wheel_lateral[0] : w.wheel_lateral[1];
  return outward / w.wheel_vertical[side];
}

double wheel_nadal_limit(const WheelsetCurving& w, int side) {
  if (std::isnan(w.contact_angle[side])) return NAN;
  return nadal_limit(w.contact_angle[side], w.friction);
}

std::string flange_word(const WheelsetCurving& w) {
  if (!w.profile) return "n/a";
  if (w.flange[0] && w.flange[1]) return "both";
  if (w.flange[0]) return "left";
  if (w.flange[1]) return "right";
  return "none";
}

std::string wheel_climb_word(const WheelsetCurving& w) {
  if (!w.profile) return "n/a";
  if (w.beyond_table[0] && w.beyond_table[1]) return "both";
  if (w.beyond_table[0]) return "left";
  if (w.beyond_table[1]) return "right";
  return "none";
}

std::string curving_csv(const std::vector<CurvingPoint>& points, const CurveStatement& c, double g) {
  std::ostringstream o;
  o << csv_header("speed", "m/s") << "," << csv_header("cant_deficiency", "m") << ","
    << csv_header("uncompensated_acceleration", "m/s^2") << ",wheelset," << csv_header("x", "m") << ","
    << csv_header("lateral", "m") << "," << csv_header("yaw_from_radial", "rad") << ","
    << csv_header("angle_of_attack", "rad") << "," << csv_header("lateral_force", "N") << ","
    << csv_header("yaw_moment", "N m") << "," << csv_header("contact_angle_left", "rad") << ","
    << csv_header("contact_angle_right", "rad") << "," << csv_header("L_left", "N") << "," << csv_header("V_left", "N")
    << "," << csv_header("L_right", "N") << "," << csv_header("V_right", "N") << "," << csv_header("L/V_left", "1")
    << "," << csv_header("L/V_right", "1") << "," << csv_header("Nadal_left", "1") << ","
    << csv_header("Nadal_right", "1") << ",flange_contact,wheel_climb,status\n";
  for (const CurvingPoint& p : points) {
    const bool ok = p.equilibrium.found;
    auto v = [ok](double x) { return number(ok ? x : NAN); };
    for (const WheelsetCurving& w : p.wheelsets)
      o << number(p.speed) << "," << number(c.deficiency(p.speed, g)) << "," << number(c.unbalanced(p)) << ","
        << w.law << "," << number(w.x) << "," << v(w.lateral) << "," << v(w.yaw_from_radial) << ","
        << v(w.angle_of_attack) << "," << v(w.lateral_force) << "," << v(w.yaw_moment) << ","
        << v(w.contact_angle[0]) << "," << v(w.contact_angle[1]) << "," << v(w.wheel_lateral[0]) << ","
        << v(w.wheel_vertical[0]) << "," << v(w.wheel_lateral[1]) << "," << v(w.wheel_vertical[1]) << ","
        << v(wheel_l_over_v(w, 0)) << "," << v(wheel_l_over_v(w, 1)) << "," << v(wheel_nadal_limit(w, 0)) << ","
        << v(wheel_nadal_limit(w, 1)) << "," << (ok ? flange_word(w) : "") << ","
        << (ok ? wheel_climb_word(w) : "") << "," << (ok ? "found" : "no equilibrium") << "\n";
  }
  return o.str();
}

std::string warp_csv(const std::vector<CurvingPoint>& points) {
  std::ostringstream o;
  o << csv_header("speed", "m/s") << ",truck," << csv_header("warp", "rad") << ",warp_rows_sliding,status\n";
  for (const CurvingPoint& p : points)
    for (const TruckCurving& t : p.trucks)
      o << number(p.speed) << "," << t.bolster << "," << number(p.equilibrium.found ? t.warp : NAN) << ","
        << t.warp_sliding << "," << (p.equilibrium.found ? "found" : "no equilibrium") << "\n";
  return o.str();
}

std::string curving_lines(const CurvingPoint& p, const CurveStatement& c, double g) {
  std::ostringstream o;
  char line[512];
  std::snprintf(line, sizeof line,
                "speed %.4g m/s: cant deficiency %+.1f mm, uncompensated lateral acceleration %+.4f m/s^2: %s\n",
                p.speed, 1e3 * c.deficiency(p.speed, g), c.unbalanced(p), p.equilibrium.status.c_str());
  o << line;
  if (!p.equilibrium.found) return o.str();
  std::snprintf(line, sizeof line, "  %-28s %8s %10s %10s %12s %9s %9s %9s %9s %10s\n", "wheelset law", "x [m]",
                "y [mm]", "AoA [mrad]", "F_lat [kN]", "L/V left", "Nadal", "L/V right", "Nadal", "flange");
  o << line;
  for (const WheelsetCurving& w : p.wheelsets) {
    std::snprintf(line, sizeof line, "  %-28s %8.3f %+10.3f %+10.3f %+12.3f %+9.3f %+9.3f %+9.3f %+9.3f %10s\n",
                  w.law.c_str(), w.x, 1e3 * w.lateral, 1e3 * w.angle_of_attack, 1e-3 * w.lateral_force,
                  wheel_l_over_v(w, 0), wheel_nadal_limit(w, 0), wheel_l_over_v(w, 1), wheel_nadal_limit(w, 1),
                  flange_word(w).c_str());
    o << line;
  }
  for (const WheelsetCurving& w : p.wheelsets)
    if (w.beyond_table[0] || w.beyond_table[1]) {
      std::snprintf(line, sizeof line,
                    "  wheel climb: %s, %s wheel past its contact table (a derailment in the model; its L/V "
                    "and Nadal are the table's end values)\n",
                    w.law.c_str(), wheel_climb_word(w).c_str());
      o << line;
    }
  for (const TruckCurving& t : p.trucks) {
    std::snprintf(line, sizeof line, "  truck %-22s warp %+.4f mrad (%d of %d warp rows sliding)\n",
                  t.bolster.c_str(), 1e3 * t.warp, t.warp_sliding, t.warp_rows);
    o << line;
  }
  return o.str();
}

}  // namespace railcar
