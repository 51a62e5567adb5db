// The quasi-static curving report (`railcar curving` and Python's
// Model.curving, docs/curving.md): the curve as the command states it, each
// wheel's L/V in the flange-climbing sense and Nadal's limit at its contact
// angle (the derailment quotients' nadal_limit, core/run/derailment_quotients.hpp),
// and curving.csv, warp.csv and the console lines, in one place for both.
#pragma once

#include <string>
#include <vector>

#include "core/analysis/curving.hpp"

namespace railcar {

/// A constant curve as the command takes it: signed curvature (+ left), cant signed as the curve, its angle.
struct CurveStatement {
  double curvature = 0.0, cant = 0.0, theta = 0.0, spacing = 1.5;
  /// From the command's radius R (signed, + left), cant C (+ raises the outer rail) and rail spacing;
  /// BadInput naming `<dashes>radius` or `<dashes>cant` for |R| below 10 m or |C| not below the spacing.
  static CurveStatement of(double radius, double cant, double rail_spacing, const std::string& dashes = "--");
  /// The cant deficiency [m] in the curve's own sense (+: the car above its balance speed), whichever way it turns.
  double deficiency(double speed, double g) const;
  /// The uncompensated lateral acceleration [m/s^2] of p in the curve's own sense.
  double unbalanced(const CurvingPoint& p) const;
};

/// BadInput unless the car has lateral wheel/rail laws (curving needs them).
void require_wheelsets(const Model& m, const std::string& file);

/// A wheel's L/V in the flange-climbing sense: the rail pushing the wheel
/// outward from the track centre is positive (the left wheel's -L, the right's
/// +L; docs/metrics.md, "Derailment quotients"). side 0 left, 1 right.
double wheel_l_over_v(const WheelsetCurving& w, int side);

/// Nadal's limit (tan d - mu) / (1 + mu tan d) at the wheel's contact angle d
/// and the law's friction mu; NaN where the law does not know the angle (the cone law).
double wheel_nadal_limit(const WheelsetCurving& w, int side);

/// none, left, right or both (a law with a flange), n/a (the cone law).
std::string flange_word(const WheelsetCurving& w);
/// none, left, right or both: the wheels past their law's contact table on
/// their flange's side (WheelsetCurving::beyond_table), a wheel climb; n/a (the cone law).
std::string wheel_climb_word(const WheelsetCurving& w);

std::string curving_csv(const std::vector<CurvingPoint>& points, const CurveStatement& c, double g);
std::string warp_csv(const std::vector<CurvingPoint>& points);
/// The console lines of one speed.
std::string curving_lines(const CurvingPoint& p, const CurveStatement& c, double g);

}  // namespace railcar
