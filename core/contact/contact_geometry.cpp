// The contact search (docs/lateral.md, "Contact search"): for a trial roll,
// each wheel's least vertical distance to its rail, over the rail's points;
// the roll at which both least distances are equal puts both wheels on their
// rails once the wheelset is lowered by that distance. The right-hand side is
// the left-hand one mirrored (y -> -y, roll -> -roll), so one routine, written
// for the left wheel in its outward coordinate, serves both.
#include "core/contact/contact_geometry.hpp"
#include "core/contact/illinois.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace railcar::contact {

namespace {

/// The rail sampling of the first pass; local minima are then refined.
constexpr double kSampleStep = 2e-4;  // [m]
/// Golden-section refinement of a minimum, in the rail's coordinate.
constexpr int kRefineIterations = 80;
/// The roll is solved until the two wheels' least distances agree to this.
constexpr double kRollTolerance = 1e-14;  // [m]

struct Side {
  const ProfileCurve& wheel;
  const ProfileCurve& rail;
  const ContactSetup& setup;
};

/// The left wheel's surface in the track frame (axle centre at height 0),
/// outward coordinate = track y. Y(s) and Z(s) at profile coordinate s.
struct WheelPose {
  double y, roll, cr, sr;
  WheelPose(double y_, double roll_) : y(y_), roll(roll_), cr(std::cos(roll_)), sr(std::sin(roll_)) {}
};

double wheel_Y(const Side& c, const WheelPose& p, double s) {
  const double w = c.setup.tape_line_half_distance + s, v = c.wheel.height(s) - c.setup.nominal_radius;
  return p.y + w * p.cr - v * p.sr;
}
double wheel_Z(const Side& c, const WheelPose& p, double s) {
  const double w = c.setup.tape_line_half_distance + s, v = c.wheel.height(s) - c.setup.nominal_radius;
  return w * p.sr + v * p.cr;
}

/// The wheel's profile coordinate whose point lies at track lateral Y, or NaN
/// if Y is beyond the wheel. Newton's method inside a bracket (bisection when
/// a step leaves it): Y(s) increases with s except on a face steeper than the
/// roll's complement, which no tread or flange face is.
double wheel_s_at(const Side& c, const WheelPose& p, double Y) {
  double lo = c.wheel.first(), hi = c.wheel.last();
  double flo = wheel_Y(c, p, lo) - Y, fhi = wheel_Y(c, p, hi) - Y;
  if (flo > 0.0 || fhi < 0.0) return std::numeric_limits<double>::quiet_NaN();
  double s = (Y - p.y) / p.cr - c.setup.tape_line_half_distance;
  s = std::clamp(s, lo, hi);
  for (int i = 0; i < 100; ++i) {
    const double f = wheel_Y(c, p, s) - Y;
    if (std::fabs(f) < 1e-15) return s;  // 1e-15 m: below a double's resolution of a track position
    if (f < 0.0) lo = s;
    else hi = s;
    const double d = p.cr - c.wheel.slope(s) * p.sr;
    double next = d > 0.0 ? s - f / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - s) < 1e-15 || hi - lo < 1e-15) return next;
    s = next;
  }
  return s;
}

/// The rail's point at profile coordinate sigma, canted, in the left side's frame.
void rail_point(const Side& c, double sigma, double& Y, double& Z) {
  const double z = c.rail.height(sigma), cc = std::cos(c.setup.rail_cant), sc = std::sin(c.setup.rail_cant);
  Y = c.setup.rail_half_distance + sigma * cc - z * sc;
  Z = sigma * sc + z * cc;
}

struct GapPoint {
  double sigma = 0, s = 0, gap = 0;
  bool valid = false;
};

GapPoint gap_at(const Side& c, const WheelPose& p, double sigma) {
  double Y, Z;
  rail_point(c, sigma, Y, Z);
  GapPoint g;
  g.sigma = sigma;
  g.s = wheel_s_at(c, p, Y);
  if (std::isnan(g.s)) return g;
  g.gap = wheel_Z(c, p, g.s) - Z;
  g.valid = true;
  return g;
}

/// d(gap)/d(sigma): the wheel's slope in the track frame, tan(roll + atan z'),
/// times the rail's dY/dsigma, less the rail's dZ/dsigma. Zero where the two
/// surfaces are parallel: the contact.
double gap_slope(const Side& c, const WheelPose& p, double sigma, double s) {
  const double zw = c.wheel.slope(s), zr = c.rail.slope(sigma);
  const double cc = std::cos(c.setup.rail_cant), sc = std::sin(c.setup.rail_cant);
  const double wheel_dZdY = (p.sr + zw * p.cr) / (p.cr - zw * p.sr);
  return wheel_dZdY * (cc - zr * sc) - (sc + zr * cc);
}

/// The minimum of the gap between two samples. Where the gap's slope changes
/// sign, its zero is found (regula falsi, Illinois): that locates a contact to
/// the rounding of the slopes, where a search on the gap's value alone would
/// stop at the square root of it (1e-8 m on conformal profiles). Golden
/// section otherwise (a kink: a profile corner).
GapPoint refine(const Side& c, const WheelPose& p, double lo, double hi) {
  GapPoint glo = gap_at(c, p, lo), ghi = gap_at(c, p, hi);
  if (glo.valid && ghi.valid) {
    double flo = gap_slope(c, p, lo, glo.s), fhi = gap_slope(c, p, hi, ghi.s);
    if (flo < 0.0 && fhi > 0.0) {
      GapPoint best = glo.gap < ghi.gap ? glo : ghi;
      IllinoisBracket k{lo, flo, hi, fhi};  // flo < 0 < fhi, lo < hi
      for (int i = 0; i < 200 && k.width() > 1e-15; ++i) {
        const double x = k.next();
        const GapPoint g = gap_at(c, p, x);
        if (!g.valid) break;
        const double moved = std::fabs(x - best.sigma);
        best = g;
        const double f = gap_slope(c, p, x, g.s);
        // Parallel to the rounding of the slopes, or the point no longer moving.
        if (std::fabs(f) < 1e-15 || moved < 1e-16) break;
        k.take(x, f);
      }
      return best;
    }
  }
  constexpr double r = 0.6180339887498949;
  double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
  GapPoint g1 = gap_at(c, p, x1), g2 = gap_at(c, p, x2);
  for (int i = 0; i < kRefineIterations && hi - lo > 1e-13; ++i) {
    if (g1.gap < g2.gap) {
      hi = x2, x2 = x1, g2 = g1;
      x1 = hi - r * (hi - lo), g1 = gap_at(c, p, x1);
    } else {
      lo = x1, x1 = x2, g1 = g2;
      x2 = lo + r * (hi - lo), g2 = gap_at(c, p, x2);
    }
  }
  return g1.gap < g2.gap ? g1 : g2;
}

/// The least vertical distance (the contact) and the second local minimum, if any.
struct SideGaps {
  GapPoint first, second;
  bool has_second = false;
  /// Each refined local minimum's bracket of rail samples: where the minima
  /// lie, for the roll iteration's cheaper search (near_least_gap).
  std::vector<std::pair<double, double>> brackets;
  /// Every valid local minimum, least first (first, second, ...): the
  /// per-wheel contact's points (wheel_gap).
  std::vector<GapPoint> all;
};

SideGaps side_gaps(const Side& c, const WheelPose& p) {
  SideGaps out;
  if (c.rail.knife_edge()) {
    out.first = gap_at(c, p, c.rail.first());
    if (!out.first.valid) throw std::domain_error("the knife-edge rail is beyond the wheel profile");
    return out;
  }
  const double lo = c.rail.first(), hi = c.rail.last();
  const int n = std::max(8, static_cast<int>(std::ceil((hi - lo) / kSampleStep)));
  std::vector<GapPoint> g(n + 1);
  for (int i = 0; i <= n; ++i) g[i] = gap_at(c, p, lo + (hi - lo) * i / n);
  // The valid run: rail points under the wheel.
  std::vector<GapPoint> minima;
  for (int i = 0; i <= n; ++i) {
    if (!g[i].valid) continue;
    const bool left_ok = i == 0 || !g[i - 1].valid || g[i].gap <= g[i - 1].gap;
    const bool right_ok = i == n || !g[i + 1].valid || g[i].gap < g[i + 1].gap;
    if (!(left_ok && right_ok)) continue;
    const bool at_end = i == 0 || i == n || !g[i - 1].valid || !g[i + 1].valid;
    if (at_end) {
      // A least distance at the end of the common extent: the wheel would
      // touch beyond the profiles (off the rail, or the profiles too short).
      minima.push_back(g[i]);
      minima.back().valid = false;
      continue;
    }
    minima.push_back(refine(c, p, g[i - 1].sigma, g[i + 1].sigma));
    out.brackets.emplace_back(g[i - 1].sigma, g[i + 1].sigma);
  }
  if (minima.empty()) throw std::domain_error("the wheel is beyond the rail profile");
  std::sort(minima.begin(), minima.end(), [](const GapPoint& a, const GapPoint& b) { return a.gap < b.gap; });
  if (!minima[0].valid)
    throw std::domain_error("the contact would lie at the end of a profile (wheel off the rail, or a profile too short)");
  out.first = minima[0];
  for (const GapPoint& m : minima)
    if (m.valid) out.all.push_back(m);
  for (size_t k = 1; k < minima.size(); ++k)
    if (minima[k].valid) {
      out.second = minima[k];
      out.has_second = true;
      break;
    }
  return out;
}

ContactPoint point_of(const Side& c, const WheelPose& p, const GapPoint& g, double lowering) {
  ContactPoint q;
  double Y, Z;
  rail_point(c, g.sigma, Y, Z);
  q.lateral = Y;
  q.height = Z;
  q.wheel_s = g.s;
  q.rail_s = g.sigma;
  q.rolling_radius = c.setup.nominal_radius - c.wheel.height(g.s);
  q.axle_contact_angle = std::atan(c.wheel.slope(g.s));
  q.contact_angle = q.axle_contact_angle + p.roll;
  q.wheel_curvature = c.wheel.curvature(g.s);
  q.rail_curvature = c.rail.knife_edge() ? std::numeric_limits<double>::infinity() : -c.rail.curvature(g.sigma);
  q.rolling_curvature = std::cos(q.axle_contact_angle) / q.rolling_radius;
  q.gap = g.gap - lowering;
  return q;
}

struct RawState {
  ContactState state;
  double centre_height;  // axle centre above the crowns [m]
  /// The minima's brackets of the full scans at this row's roll, left and
  /// right: the next row's starting candidates (ContactSearch::bracketed).
  std::vector<std::pair<double, double>> left_brackets, right_brackets;
};

/// The least vertical distance near known minima: each bracket (a full
/// scan's, at a nearby roll) widened by kBracketWidening each side and
/// refined again. A few dozen gap evaluations instead of a scan of the whole
/// rail; exact where the minima have not left their widened brackets, which
/// raw_solve checks at the roll it finds.
constexpr double kBracketWidening = 2.0 * kSampleStep;
double near_least_gap(const Side& c, const WheelPose& p, const std::vector<std::pair<double, double>>& brackets) {
  double least = std::numeric_limits<double>::infinity();
  for (const auto& [lo, hi] : brackets) {
    const GapPoint g = refine(c, p, std::max(c.rail.first(), lo - kBracketWidening),
                              std::min(c.rail.last(), hi + kBracketWidening));
    if (g.valid) least = std::fmin(least, g.gap);
  }
  if (std::isinf(least)) throw std::domain_error("the wheel is beyond the rail profile");
  return least;
}

/// The roll at which `imbalance` (left least distance - right least distance)
/// vanishes: bracketed around the guess, then regula falsi (Illinois). The
/// imbalance increases with roll except near a flange face steeper than about
/// 72 degrees (AAR-1B's 75), where it has three roots in a band of y: this
/// finds the one nearest the guess, so the table follows the lowest branch to
/// its end and then jumps (docs/lateral.md "Contact geometry", the fold).
template <class Imbalance>
double balance_roll(const Imbalance& imbalance, double roll_guess) {
  double w = 2e-4, a = roll_guess - w, b = roll_guess + w;  // rows are close: a narrow first bracket
  double fa = imbalance(a), fb = imbalance(b);
  for (int i = 0; fa > 0.0 && i < 12; ++i) a -= (w *= 2.0), fa = imbalance(a);
  for (int i = 0; fb < 0.0 && i < 12; ++i) b += (w *= 2.0), fb = imbalance(b);
  if (fa > 0.0 || fb < 0.0) throw std::domain_error("the wheelset roll does not balance the two wheels");
  double roll = 0.5 * (a + b);
  IllinoisBracket k{a, fa, b, fb};  // fa <= 0 <= fb, a < b
  for (int i = 0; i < 200; ++i) {
    roll = k.next();
    const double f = imbalance(roll);
    if (std::fabs(f) < kRollTolerance || k.b - k.a < 1e-15) break;
    k.take(roll, f);
  }
  return roll;
}

/// Two near_least_gap figures are the same minimum as a full scan's when they
/// agree to this (a refinement from another bracket lands on the same zero of
/// the gap's slope to the rounding of the slopes; another minimum differs by
/// far more).
constexpr double kSameMinimum = 1e-13;  // [m]

RawState raw_solve(const Side& c, double y, double roll_guess, ContactSearch search,
                   const RawState* neighbour = nullptr) {
  // The roll iteration: near the minima of the neighbouring row's full scans
  // (or of one full scan at the guess, for the first row) with
  // ContactSearch::bracketed (docs/lateral.md), else a full scan at every trial roll.
  double roll = 0.0;
  bool solved = false;
  SideGaps gl, gr;  // the full scans at the roll found
  if (search == ContactSearch::bracketed) {
    std::vector<std::pair<double, double>> lb, rb;
    if (neighbour) {
      lb = neighbour->left_brackets, rb = neighbour->right_brackets;
    } else {
      lb = side_gaps(c, WheelPose(y, roll_guess)).brackets, rb = side_gaps(c, WheelPose(-y, -roll_guess)).brackets;
    }
    const auto near_imbalance = [&](double r) {
      return near_least_gap(c, WheelPose(y, r), lb) - near_least_gap(c, WheelPose(-y, -r), rb);
    };
    try {
      roll = balance_roll(near_imbalance, roll_guess);
      // The full scans at that roll must find the same least distances (no
      // minimum has left its bracket, no other has become the least).
      const double nl = near_least_gap(c, WheelPose(y, roll), lb);
      const double nr = near_least_gap(c, WheelPose(-y, -roll), rb);
      gl = side_gaps(c, WheelPose(y, roll));
      gr = side_gaps(c, WheelPose(-y, -roll));
      solved = std::fabs(gl.first.gap - nl) <= kSameMinimum && std::fabs(gr.first.gap - nr) <= kSameMinimum;
    } catch (const std::domain_error&) {
      solved = false;  // the full search below decides
    }
  }
  if (!solved) {
    const auto imbalance = [&](double r) {
      return side_gaps(c, WheelPose(y, r)).first.gap - side_gaps(c, WheelPose(-y, -r)).first.gap;
    };
    roll = balance_roll(imbalance, roll_guess);
    gl = side_gaps(c, WheelPose(y, roll));
    gr = side_gaps(c, WheelPose(-y, -roll));
  }
  const WheelPose left(y, roll), right(-y, -roll);
  // Lower the wheelset until the nearer wheel touches (both, to kRollTolerance).
  const double lowering = std::min(gl.first.gap, gr.first.gap);
  RawState out;
  out.centre_height = -lowering;
  out.left_brackets = gl.brackets;
  out.right_brackets = gr.brackets;
  ContactState& s = out.state;
  s.y = y;
  s.roll = roll;
  s.left.contact = point_of(c, left, gl.first, lowering);
  s.left.has_second = gl.has_second;
  if (gl.has_second) s.left.second = point_of(c, left, gl.second, lowering);
  s.right.contact = point_of(c, right, gr.first, lowering);
  s.right.has_second = gr.has_second;
  if (gr.has_second) s.right.second = point_of(c, right, gr.second, lowering);
  // The right side was solved mirrored: back to the track frame.
  for (ContactPoint* q : {&s.right.contact, &s.right.second}) {
    q->lateral = -q->lateral;
    q->contact_angle = q->axle_contact_angle - roll;
  }
  s.left.contact.gap = s.right.contact.gap = 0.0;
  return out;
}

ContactPoint lerp(const ContactPoint& a, const ContactPoint& b, double t) {
  auto l = [t](double x, double y) { return x + t * (y - x); };
  ContactPoint q;
  q.lateral = l(a.lateral, b.lateral);
  q.height = l(a.height, b.height);
  q.wheel_s = l(a.wheel_s, b.wheel_s);
  q.rail_s = l(a.rail_s, b.rail_s);
  q.rolling_radius = l(a.rolling_radius, b.rolling_radius);
  q.contact_angle = l(a.contact_angle, b.contact_angle);
  q.axle_contact_angle = l(a.axle_contact_angle, b.axle_contact_angle);
  q.wheel_curvature = l(a.wheel_curvature, b.wheel_curvature);
  q.rail_curvature = std::isinf(a.rail_curvature) ? a.rail_curvature : l(a.rail_curvature, b.rail_curvature);
  q.rolling_curvature = l(a.rolling_curvature, b.rolling_curvature);
  q.gap = 0.0;
  return q;
}

}  // namespace

RelativeCurvatures relative_curvatures(const ContactPoint& c) {
  return {0.5 * c.rolling_curvature, 0.5 * (c.wheel_curvature + c.rail_curvature)};
}

ContactSetup placement_for_law(const Profile& wheel, const Profile& rail, double gauge, double back_to_back,
                               double nominal_radius, double rail_inclination) {
  const double cant = rail_inclination > 0.0 ? std::atan(1.0 / rail_inclination) : 0.0;
  if (!rail.knife_edge()) return placement_from_gauge(wheel, rail, gauge, back_to_back, 0.0159, nominal_radius, cant);
  ContactSetup setup;
  setup.nominal_radius = nominal_radius;
  setup.rail_half_distance = setup.tape_line_half_distance = 0.5 * gauge;
  setup.rail_cant = cant;
  return setup;
}

ContactSetup placement_from_gauge(const Profile& wheel, const Profile& rail, double gauge, double back_to_back,
                                  double gauge_depth, double nominal_radius, double rail_cant) {
  if (rail.knife_edge()) throw std::invalid_argument("a knife-edge rail has no gauge face: give the placement");
  const ProfileCurve r(rail);
  // The gauge point: scanning from the crown (z = 0 nearest s = 0) towards
  // the track centre, the first point gauge_depth below the crown.
  double s_hi = std::clamp(0.0, r.first(), r.last());
  const double target = r.height(s_hi) - gauge_depth;
  const double ds = 1e-5;
  double s_lo = s_hi;
  while (s_lo - ds >= r.first() && r.height(s_lo - ds) > target) s_lo -= ds;
  if (s_lo - ds < r.first())
    throw std::invalid_argument("the rail profile does not reach the gauge depth on its gauge side");
  double a = s_lo - ds, b = s_lo;
  for (int i = 0; i < 60; ++i) {
    const double m = 0.5 * (a + b);
    (r.height(m) > target ? b : a) = m;
  }
  ContactSetup setup;
  setup.nominal_radius = nominal_radius;
  setup.rail_cant = rail_cant;
  setup.rail_half_distance = 0.5 * gauge - 0.5 * (a + b);
  setup.tape_line_half_distance = 0.5 * back_to_back - wheel.s.front();
  if (!(setup.rail_half_distance > 0.0 && setup.tape_line_half_distance > 0.0))
    throw std::invalid_argument("the gauge and back-to-back distance place the profiles across the centreline");
  return setup;
}

ContactState solve_contact(const ProfileCurve& wheel, const ProfileCurve& rail, const ContactSetup& setup, double y) {
  const Side c{wheel, rail, setup};
  const RawState centred = raw_solve(c, 0.0, 0.0, ContactSearch::full);
  RawState s = raw_solve(c, y, 0.0, ContactSearch::full);
  s.state.rise = s.centre_height - centred.centre_height;
  return s.state;
}

ContactTable::ContactTable(std::vector<ContactState> rows, double step) : rows_(std::move(rows)), step_(step) {
  if (rows_.size() < 3 || rows_.size() % 2 == 0 || !(step_ > 0.0))
    throw std::invalid_argument("a contact table needs an odd number (>= 3) of rows, centred on y = 0");
}

ContactState ContactTable::at(double y) const {
  const double y0 = rows_.front().y;
  const double u = (y - y0) / step_;
  if (!(u >= -1e-9 && u <= static_cast<double>(rows_.size() - 1) + 1e-9))
    throw std::out_of_range("lateral displacement beyond the contact table's range");
  size_t i = static_cast<size_t>(std::clamp(std::floor(u), 0.0, static_cast<double>(rows_.size() - 2)));
  const double t = u - static_cast<double>(i);
  const ContactState &a = rows_[i], &b = rows_[i + 1];
  ContactState s;
  s.y = y;
  s.roll = a.roll + t * (b.roll - a.roll);
  s.rise = a.rise + t * (b.rise - a.rise);
  s.left.contact = lerp(a.left.contact, b.left.contact, t);
  s.right.contact = lerp(a.right.contact, b.right.contact, t);
  return s;
}

std::vector<double> ContactTable::contact_jumps(double jump) const {
  std::vector<double> out;
  for (size_t i = 0; i + 1 < rows_.size(); ++i) {
    const ContactState &a = rows_[i], &b = rows_[i + 1];
    if (std::fabs(a.left.contact.lateral - b.left.contact.lateral) > jump ||
        std::fabs(a.right.contact.lateral - b.right.contact.lateral) > jump)
      out.push_back(0.5 * (a.y + b.y));
  }
  return out;
}

namespace {

/// The right wheel, solved mirrored, back to the track frame (as raw_solve does).
void mirror_to_right(ContactPoint& q, double roll) {
  q.lateral = -q.lateral;
  q.contact_angle = q.axle_contact_angle - roll;
}

}  // namespace

WheelGap wheel_gap(const ProfileCurve& wheel, const ProfileCurve& rail, const ContactSetup& setup, double y,
                   double roll, WheelSide side) {
  const Side c{wheel, rail, setup};
  const bool right = side == WheelSide::right;
  const WheelPose p(right ? -y : y, right ? -roll : roll);
  const SideGaps g = side_gaps(c, p);
  WheelGap out;
  out.contact = point_of(c, p, g.first, 0.0);
  out.has_second = g.has_second;
  if (g.has_second) out.second = point_of(c, p, g.second, 0.0);
  for (const GapPoint& m : g.all) out.points.push_back(point_of(c, p, m, 0.0));
  if (c.rail.knife_edge()) out.points.push_back(out.contact);
  if (right) {
    mirror_to_right(out.contact, roll);
    if (out.has_second) mirror_to_right(out.second, roll);
    for (ContactPoint& q : out.points) mirror_to_right(q, roll);
  }
  return out;
}

RailPointGap rail_point_gap(const ProfileCurve& wheel, const ProfileCurve& rail, const ContactSetup& setup, double y,
                            double roll, double sigma, WheelSide side) {
  const Side c{wheel, rail, setup};
  const bool right = side == WheelSide::right;
  const WheelPose p(right ? -y : y, right ? -roll : roll);
  RailPointGap out;
  const GapPoint g = gap_at(c, p, sigma);
  if (!g.valid) return out;
  double Y, Z;
  rail_point(c, sigma, Y, Z);
  const double zr = rail.knife_edge() ? 0.0 : rail.slope(sigma);
  const double cc = std::cos(setup.rail_cant), sc = std::sin(setup.rail_cant);
  out.valid = true;
  out.gap = g.gap;
  out.lateral = right ? -Y : Y;
  out.height = Z;
  out.angle = std::atan2(sc + zr * cc, cc - zr * sc);  // dZ/dY of the rail in the left side's frame
  out.arc = std::sqrt(1.0 + zr * zr);
  return out;
}

WheelGapTable::WheelGapTable(const ProfileCurve& wheel, const ProfileCurve& rail, const ContactSetup& setup,
                             const WheelGapTableSpec& spec, double jump)
    : spec_(spec), jump_(jump) {
  if (!(spec.y_step > 0.0) || !(spec.y_max > 0.0) || !(spec.roll_step > 0.0) || !(spec.roll_max > 0.0) ||
      spec.y_max / spec.y_step > 1e4 || spec.roll_max / spec.roll_step > 1e4 || !(spec.band_gap > 0.0))
    throw std::invalid_argument(
        "a per-wheel table needs positive steps, ranges and band gap, at most 10000 steps each way");
  const int hy = static_cast<int>(std::floor(spec.y_max / spec.y_step + 1e-9));
  const int hr = static_cast<int>(std::floor(spec.roll_max / spec.roll_step + 1e-9));
  if (hy < 1 || hr < 1) throw std::invalid_argument("a per-wheel table needs at least one step each side of zero");
  spec_.y_max = hy * spec.y_step;
  spec_.roll_max = hr * spec.roll_step;
  ny_ = 2 * hy + 1;
  nr_ = 2 * hr + 1;
  nodes_.resize(static_cast<size_t>(ny_) * nr_);
  valid_.assign(nodes_.size(), 0);
  for (int i = 0; i < ny_; ++i)
    for (int j = 0; j < nr_; ++j) {
      const size_t k = static_cast<size_t>(i) * nr_ + j;
      try {
        nodes_[k] = wheel_gap(wheel, rail, setup, (i - hy) * spec.y_step, (j - hr) * spec.roll_step);
        valid_[k] = 1;
      } catch (const std::domain_error&) {
        valid_[k] = 0;  // off the rail: at() refuses the cells around it
      }
    }
  // The contact bands: every valid node's minima by wheel coordinate, cut at
  // runs wider than band_gap that no minimum touches.
  std::vector<double> ws;
  for (size_t k = 0; k < nodes_.size(); ++k)
    if (valid_[k])
      for (const ContactPoint& q : nodes_[k].points) ws.push_back(q.wheel_s);
  if (ws.empty()) throw std::invalid_argument("a per-wheel table with no contact at any node");
  std::sort(ws.begin(), ws.end());
  bands_.push_back({ws.front(), ws.front()});
  for (double w : ws) {
    if (w - bands_.back().hi > spec.band_gap) bands_.push_back({w, w});
    bands_.back().hi = w;
  }
  const auto band_of = [&](double w) {
    for (size_t b = 0; b < bands_.size(); ++b)
      if (w >= bands_[b].lo && w <= bands_[b].hi) return static_cast<int>(b);
    return -1;  // not reached: every minimum made the bands
  };
  const size_t centre = static_cast<size_t>(hy) * nr_ + hr;
  if (!valid_[centre]) throw std::invalid_argument("a per-wheel table whose centred wheel has no contact");
  tread_band_ = band_of(nodes_[centre].contact.wheel_s);
  // Per branch and node, the least minimum of the branch's bands (points are least first).
  branch_nodes_.resize(3 * nodes_.size());
  branch_valid_.assign(branch_nodes_.size(), 0);
  for (size_t k = 0; k < nodes_.size(); ++k) {
    if (!valid_[k]) continue;
    for (const ContactPoint& q : nodes_[k].points) {
      const int band = band_of(q.wheel_s);
      const size_t b = band < tread_band_ ? 0 : (band == tread_band_ ? 1 : 2);
      const size_t at = b * nodes_.size() + k;
      if (branch_valid_[at]) continue;
      branch_nodes_[at] = q;
      branch_valid_[at] = 1;
    }
  }
}

namespace {

/// One cell's interpolation (WheelGapTable::at and ::branch): corners a (i, j),
/// b (i+1, j), c (i, j+1), d (i+1, j+1), fractions s in y and t in roll, y0 the
/// y of column i, h the steps; the left wheel's frame.
struct CellValue {
  ContactPoint contact;
  bool across_jump = false;
  double gap_y = 0, gap_roll = 0;  // the interpolant's own derivatives
};
CellValue interpolate_cell(const ContactPoint& a, const ContactPoint& b, const ContactPoint& c,
                           const ContactPoint& d, double s, double t, double y0, double hy, double hr, double jump) {
  CellValue out;
  // Bilinear as two linear steps in y, then one in roll (lerp keeps a knife edge's infinite curvature).
  out.contact = lerp(lerp(a, b, s), lerp(c, d, s), t);
  double lo = a.lateral, hi = a.lateral;
  for (const ContactPoint* q : {&b, &c, &d}) lo = std::fmin(lo, q->lateral), hi = std::fmax(hi, q->lateral);
  out.across_jump = hi - lo > jump;
  if (out.across_jump) {
    // Two contact branches at the corners: g has a kink inside, bilinear (a cubic would overshoot it).
    const double g0 = a.gap + s * (b.gap - a.gap), g1 = c.gap + s * (d.gap - c.gap);
    out.contact.gap = g0 + t * (g1 - g0);
    out.gap_y = ((b.gap - a.gap) + t * ((d.gap - c.gap) - (b.gap - a.gap))) / hy;
    out.gap_roll = (g1 - g0) / hr;
  } else {
    // g by cubic Hermite with its exact derivatives at the nodes (the envelope theorem at the least
    // distance, the rail point held): g_y = -tan(theta), g_roll = (Y - y) + tan(theta) Z, Y, Z the
    // contact's track position with the axle centre at the crowns' height. In y at both rolls, then
    // in roll with g_roll linear in y.
    const auto gy = [](const ContactPoint& q) { return -std::tan(q.contact_angle); };
    const auto gr = [](const ContactPoint& q, double yq) {
      return (q.lateral - yq) + std::tan(q.contact_angle) * (q.height + q.gap);
    };
    const auto hermite = [](double x, double f0, double d0, double f1, double d1, double h) {
      const double x2 = x * x, x3 = x2 * x;
      return (2 * x3 - 3 * x2 + 1) * f0 + (x3 - 2 * x2 + x) * h * d0 + (-2 * x3 + 3 * x2) * f1 + (x3 - x2) * h * d1;
    };
    const double G0 = hermite(s, a.gap, gy(a), b.gap, gy(b), hy), G1 = hermite(s, c.gap, gy(c), d.gap, gy(d), hy);
    const double D0 = gr(a, y0) + s * (gr(b, y0 + hy) - gr(a, y0)), D1 = gr(c, y0) + s * (gr(d, y0 + hy) - gr(c, y0));
    out.contact.gap = hermite(t, G0, D0, G1, D1, hr);
    // Its derivatives (the force of a potential in g is then its gradient): d/dx of the cubic over h.
    const auto slope = [](double x, double f0, double d0, double f1, double d1, double h) {
      const double x2 = x * x;
      return ((6 * x2 - 6 * x) * (f0 - f1)) / h + (3 * x2 - 4 * x + 1) * d0 + (3 * x2 - 2 * x) * d1;
    };
    const double G0y = slope(s, a.gap, gy(a), b.gap, gy(b), hy), G1y = slope(s, c.gap, gy(c), d.gap, gy(d), hy);
    const double D0y = (gr(b, y0 + hy) - gr(a, y0)) / hy, D1y = (gr(d, y0 + hy) - gr(c, y0)) / hy;
    out.gap_y = hermite(t, G0y, D0y, G1y, D1y, hr);
    out.gap_roll = slope(t, G0, D0, G1, D1, hr);
  }
  return out;
}

}  // namespace

WheelGapTable::Cell WheelGapTable::cell(double yl, double rl) const {
  const double u = (yl + spec_.y_max) / spec_.y_step, v = (rl + spec_.roll_max) / spec_.roll_step;
  if (!(u >= -1e-9 && u <= ny_ - 1 + 1e-9 && v >= -1e-9 && v <= nr_ - 1 + 1e-9))
    throw std::out_of_range("wheel displacement or roll beyond the per-wheel table's range");
  const int i = static_cast<int>(std::clamp(std::floor(u), 0.0, static_cast<double>(ny_ - 2)));
  const int j = static_cast<int>(std::clamp(std::floor(v), 0.0, static_cast<double>(nr_ - 2)));
  if (!(valid(i, j) && valid(i + 1, j) && valid(i, j + 1) && valid(i + 1, j + 1)))
    throw std::out_of_range("the per-wheel table has no contact there (the wheel off its rail)");
  return {i, j, u - i, v - j};
}

WheelGapTable::Value WheelGapTable::at(double y, double roll, WheelSide side) const {
  const bool right = side == WheelSide::right;
  const Cell q = cell(right ? -y : y, right ? -roll : roll);
  const CellValue v = interpolate_cell(node(q.i, q.j).contact, node(q.i + 1, q.j).contact, node(q.i, q.j + 1).contact,
                                       node(q.i + 1, q.j + 1).contact, q.s, q.t, -spec_.y_max + q.i * spec_.y_step,
                                       spec_.y_step, spec_.roll_step, jump_);
  Value out{v.contact, v.across_jump};
  if (right) mirror_to_right(out.contact, roll);
  return out;
}

WheelGapTable::BranchValue WheelGapTable::branch(ContactBranch band, double y, double roll, WheelSide side) const {
  const bool right = side == WheelSide::right;
  const double yl = right ? -y : y, rl = right ? -roll : roll;
  const Cell q = cell(yl, rl);
  BranchValue out;
  for (int di = 0; di < 2; ++di)
    for (int dj = 0; dj < 2; ++dj)
      if (!branch_valid(band, q.i + di, q.j + dj)) return out;  // no minimum of this band at a corner
  const CellValue v =
      interpolate_cell(branch_node(band, q.i, q.j), branch_node(band, q.i + 1, q.j), branch_node(band, q.i, q.j + 1),
                       branch_node(band, q.i + 1, q.j + 1), q.s, q.t, -spec_.y_max + q.i * spec_.y_step,
                       spec_.y_step, spec_.roll_step, jump_);
  out.valid = true;
  out.contact = v.contact;
  out.across_jump = v.across_jump;
  out.gap_y = v.gap_y;  // left frame; the mirror turns both signs
  out.gap_roll = v.gap_roll;
  if (right) {
    mirror_to_right(out.contact, roll);
    out.gap_y = -out.gap_y;
    out.gap_roll = -out.gap_roll;
  }
  return out;
}

ContactTable tabulate_contact(const Profile& wheel, const Profile& rail, const ContactSetup& setup,
                              const ContactTableSpec& spec) {
  if (!(spec.step > 0.0) || !(spec.y_max > 0.0) || spec.y_max / spec.step > 1e5)
    throw std::invalid_argument("a contact table needs 0 < step, 0 < y_max and at most 100000 steps");
  const ProfileCurve w(wheel), r(rail);
  const Side c{w, r, setup};
  const int half = static_cast<int>(std::floor(spec.y_max / spec.step + 1e-9));
  const RawState centred = raw_solve(c, 0.0, 0.0, spec.search);
  // Outwards from the centre on both sides, each row starting from its
  // neighbour's roll; the first failure on either side ends the table there.
  std::vector<ContactState> plus{centred.state}, minus;
  int reach = half;
  for (int dir : {1, -1}) {
    RawState previous = centred;
    for (int k = 1; k <= reach; ++k) {
      try {
        RawState s = raw_solve(c, dir * k * spec.step, previous.state.roll, spec.search, &previous);
        s.state.rise = s.centre_height - centred.centre_height;
        (dir > 0 ? plus : minus).push_back(s.state);
        previous = std::move(s);
      } catch (const std::domain_error&) {
        reach = k - 1;
        break;
      }
    }
  }
  if (reach < 1) throw std::domain_error("no contact beyond the centred position: check the profiles and placement");
  plus.resize(reach + 1);
  minus.resize(reach);
  std::vector<ContactState> rows(minus.rbegin(), minus.rend());
  rows.insert(rows.end(), plus.begin(), plus.end());
  rows[reach].rise = 0.0;
  return ContactTable(std::move(rows), spec.step);
}

}  // namespace railcar::contact
