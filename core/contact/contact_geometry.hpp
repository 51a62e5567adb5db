// Rigid wheel/rail contact geometry of a wheelset on tangent track, from two
// profiles (core/contact/profile.hpp), precomputed against the wheelset's
// lateral displacement (docs/lateral.md, "Contact geometry").
//
// Track frame: x forward, y to the LEFT, z up; origin on the track centreline
// at the height of the rail crowns. The wheelset: lateral displacement y (left
// positive) is the independent coordinate; its roll (left side up positive)
// and the rise of its axle centre follow from keeping both wheels on their
// rails (rigid profiles, no yaw). Both wheels carry the same wheel profile and
// both rails the same rail profile, mirrored on the right-hand side.
//
// The contact of one wheel is where the vertical distance between the (rolled)
// wheel surface and the rail head is least; both wheels touch when both least
// distances are zero. A second local minimum of that distance on the same
// wheel (the flange, while the tread carries) is reported with its gap: the
// contact jumps there when the gap closes.
#pragma once

#include <vector>

#include "core/contact/profile.hpp"
#include "core/contact/profile_curve.hpp"

namespace railcar::contact {

/// Where the profiles sit: the wheelset and the track.
struct ContactSetup {
  double nominal_radius = 0.4572;           ///< r0: rolling radius at the tape line [m] (36 in wheel)
  double tape_line_half_distance = 0.7595;  ///< wheelset centre to each wheel's tape line [m]
  double rail_half_distance = 0.7545;       ///< track centre to each rail's centre line [m]
  double rail_cant = 0.0;                   ///< inward inclination of each rail [rad] (1:40: atan(1/40))
};

/// The placement from the track gauge (between the rails' gauge faces,
/// `gauge_depth` below the crown) and the wheels' back-to-back distance
/// (between the flange backs: the wheel profile's first point, smallest s).
/// The cant is not taken into account here (it moves the gauge point by
/// under 0.1 mm for 1:40). Throws std::invalid_argument if the rail head does
/// not reach `gauge_depth` on its gauge side or the result overlaps.
ContactSetup placement_from_gauge(const Profile& wheel, const Profile& rail, double gauge, double back_to_back,
                                  double gauge_depth, double nominal_radius, double rail_cant);

/// The placement of a profile pair as the profile contact laws take it
/// (wheel_rail_profile, wheel_rail_elastic): placement_from_gauge at 15.9 mm
/// (5/8 in) below the crown; on a knife-edge rail (no gauge face) the tape
/// lines stand over the knife edges, `gauge` apart (as `railcar contact`).
/// rail_inclination is 1:N (0: upright rails).
ContactSetup placement_for_law(const Profile& wheel, const Profile& rail, double gauge, double back_to_back,
                               double nominal_radius, double rail_inclination);

/// One wheel's contact with its rail.
struct ContactPoint {
  double lateral = 0;            ///< y of the point in the track frame [m] (left positive)
  double height = 0;             ///< z of the point in the track frame [m]
  double wheel_s = 0;            ///< where on the wheel profile (its file frame) [m]
  double rail_s = 0;             ///< where on the rail profile (its file frame, before cant) [m]
  double rolling_radius = 0;     ///< distance from the axle's axis [m]
  /// Angle of the contact normal from the track's vertical [rad]: positive when
  /// the rail's push on the wheel leans towards the track centre (a tread on a
  /// 1:20 cone, a flange), so the lateral force on the left wheel is -N sin(angle).
  double contact_angle = 0;
  double axle_contact_angle = 0; ///< the same angle measured from the normal to the axle (roll removed) [rad]
  double wheel_curvature = 0;    ///< lateral curvature of the wheel profile, convex positive [1/m] (hollow tread < 0)
  double rail_curvature = 0;     ///< lateral curvature of the rail head, convex positive [1/m] (knife edge: +inf)
  double rolling_curvature = 0;  ///< wheel's curvature in the rolling direction, cos(axle angle)/r [1/m]
  double gap = 0;                ///< vertical clearance: 0 at the contact, > 0 for a second point
};

/// Hertz's principal relative curvatures of a contact on tangent track [1/m]:
/// A along the rolling direction (the rail is straight), B lateral.
struct RelativeCurvatures {
  double A = 0, B = 0;
};
RelativeCurvatures relative_curvatures(const ContactPoint& c);

struct WheelContact {
  ContactPoint contact;         ///< where the wheel touches (gap 0)
  bool has_second = false;      ///< another local minimum of the clearance on this wheel
  ContactPoint second;          ///< that point, with its gap
};

/// The wheelset at one lateral displacement.
struct ContactState {
  double y = 0;     ///< lateral displacement [m], left positive
  double roll = 0;  ///< [rad], left side up positive
  double rise = 0;  ///< axle centre height above the centred one [m]
  WheelContact left, right;
  /// r_left - r_right [m]: positive for y > 0 on coned wheels.
  double radius_difference() const { return left.contact.rolling_radius - right.contact.rolling_radius; }
};

/// Solves the contact at lateral displacement y. Throws std::domain_error
/// when a wheel runs off the profiles' common extent (the search needs the
/// rail under the wheel) or the roll does not converge.
ContactState solve_contact(const ProfileCurve& wheel, const ProfileCurve& rail, const ContactSetup& setup, double y);

/// How the roll iteration finds each wheel's least distance (docs/lateral.md,
/// "Contact search"): `full` scans the whole rail at every trial roll;
/// `bracketed` scans it once at the row's first guess and then refines only
/// near the minima found, checked by a full scan at the roll it settles on
/// (where that differs, the row is solved again with `full`). The same
/// contacts to the roll's tolerance, a fraction of the work.
enum class ContactSearch { full, bracketed };

/// The range and resolution of a table (docs/lateral.md): -y_max..y_max in steps.
struct ContactTableSpec {
  double y_max = 0.012;  ///< [m]
  double step = 1e-4;    ///< [m]
  ContactSearch search = ContactSearch::bracketed;
};

/// The contact functions against y, row k at y = -y_max + k*step. Rows beyond
/// where the search fails (a wheel off the rail: flange climb) are cut off and
/// the range shrunk symmetrically, so the table is always centred.
class ContactTable {
 public:
  ContactTable(std::vector<ContactState> rows, double step);
  const std::vector<ContactState>& rows() const { return rows_; }
  double step() const { return step_; }
  double y_max() const { return rows_.back().y; }
  /// Linear interpolation of every scalar between the two neighbouring rows
  /// (roll, rise, each wheel's contact point, without the second points).
  /// Throws std::out_of_range beyond +-y_max.
  ContactState at(double y) const;
  /// The displacements where a wheel's contact point jumps laterally by more
  /// than `jump` [m] between neighbouring rows (tread to flange): the midpoint
  /// of the two rows, sorted.
  std::vector<double> contact_jumps(double jump = 0.003) const;

 private:
  std::vector<ContactState> rows_;
  double step_;
};

ContactTable tabulate_contact(const Profile& wheel, const Profile& rail, const ContactSetup& setup,
                              const ContactTableSpec& spec = {});

// ---- One wheel over its rail, the roll given (the elastic contact's geometry) ----
// docs/lateral.md, "Per-wheel contact geometry". For an elastic (penetration)
// contact the wheelset's roll is a coordinate of its own, not a result of
// keeping both wheels on rigid rails, and each wheel's contact is found alone:
// the least vertical distance g(y, roll) between its profile (the wheelset
// shifted by y, rolled by roll, its axle centre at the height of the rail
// crowns) and its rail. A least value over the rail's points, so one number
// for each (y, roll) whatever the flange angle (the two-wheel fold of the
// rigid table does not arise: the wheels are not tied to each other here).
// Where two local minima are equal the contact point jumps (tread to flange):
// the second is reported with its own g, and a table cell across such a jump
// is marked. With the axle centre at height h (above the crowns) the wheel's
// vertical clearance is g + h; its vertical penetration, -(g + h).
// The same search as the rigid table's (side_gaps, refine), at one roll.

enum class WheelSide { left, right };

/// One wheel's least vertical distance and where it is. `contact.gap` is g
/// [m] (axle centre at the crowns' height); `second.gap` the other local
/// minimum's, if any. Track frame, as ContactPoint's: for the right wheel the
/// lateral position and contact angle are mirrored as in ContactState.
struct WheelGap {
  ContactPoint contact;
  bool has_second = false;
  ContactPoint second;
  /// Every local minimum, least first (points[0] is `contact`, points[1]
  /// `second`): an elastic contact loads each one that penetrates (a
  /// two-point contact, the throat and the face, may have the tread's as its
  /// second and the face's as its third).
  std::vector<ContactPoint> points;
};

/// The wheel's gap at wheelset lateral displacement y [m] and roll [rad] (left
/// up). The right wheel is the left one mirrored: g_right(y, roll) =
/// g_left(-y, -roll). Throws std::domain_error as solve_contact does (a wheel
/// off its rail, a contact at the end of a profile).
WheelGap wheel_gap(const ProfileCurve& wheel, const ProfileCurve& rail, const ContactSetup& setup, double y,
                   double roll, WheelSide side = WheelSide::left);

/// The vertical distance at one point of the rail (its profile coordinate
/// sigma, before cant) up to the wheel at (y, roll), the axle centre at the
/// crowns' height: the overlap of the two profiles there is -(gap + h). For a
/// contact spread over an overlap (a conformal arc, where the least distance
/// is flat and its point jumps across it): docs/lateral.md. `angle` is the
/// rail surface's inclination there in the track frame, signed as
/// ContactPoint::contact_angle; `arc` = dl/dsigma, the surface's length per
/// unit sigma. Not valid where the wheel is not above the point.
struct RailPointGap {
  bool valid = false;
  double gap = 0, lateral = 0, height = 0, angle = 0, arc = 0;
};
RailPointGap rail_point_gap(const ProfileCurve& wheel, const ProfileCurve& rail, const ContactSetup& setup, double y,
                            double roll, double sigma, WheelSide side = WheelSide::left);

/// The range and resolution of a per-wheel table (docs/lateral.md): y in
/// -y_max..y_max by y_step, roll in -roll_max..roll_max by roll_step.
struct WheelGapTableSpec {
  double y_max = 0.025, y_step = 2e-4;      ///< [m]
  double roll_max = 0.015, roll_step = 1e-3;  ///< [rad]
  /// The contact bands (WheelGapTable::bands): the wheel profile is cut where
  /// a run of at least this width [m] holds no node's local minimum.
  double band_gap = 1e-3;
};

/// One wheel's g and contact against (y, roll), for the LEFT wheel (the right
/// one by the mirror, `at(..., WheelSide::right)`). Nodes where the search
/// fails (off the rail) are invalid; `at` refuses a cell that has one.
///
/// The contact branches (docs/lateral.md, "Contact branches"): besides the
/// least point, each node keeps one local minimum per branch of the wheel
/// profile: the tread, the flange (everything inward of the tread) and the
/// field side (everything outward of it: a hollow-worn wheel's false flange).
/// The branches are found from the table's own nodes: every valid node's
/// local minima, sorted by their wheel profile coordinate, are cut into bands
/// where consecutive ones lie more than spec.band_gap apart (a part of the
/// wheel that is never a contact point at any node); the tread is the band of
/// the centred contact, the flange branch the bands inward of it, the field
/// branch those outward. A branch's minimum at a node is the least of its
/// bands' (AAR-1B's flange branch: the throat and the face, which meet across
/// the conformal arc, where its point jumps and its g stays continuous, as the
/// least's does). A two-point contact is two branches at one node, each with
/// its own g and penetration.
enum class ContactBranch { flange = 0, tread = 1, field = 2 };

class WheelGapTable {
 public:
  struct Value {
    ContactPoint contact;      ///< contact.gap = g (cubic Hermite), the rest bilinear in the cell
    bool across_jump = false;  ///< the cell's corners have their contact points more than `jump` apart laterally
  };
  /// A contact band: the wheel profile coordinates [lo, hi] of its nodes' minima [m].
  struct Band {
    double lo = 0, hi = 0;
  };
  /// One branch at (y, roll). `valid` is false where the band has no local
  /// minimum at one of the cell's corners (no contact on that branch there).
  /// `gap_y`, `gap_roll`: dg/dy [1] and dg/droll [m/rad], the interpolant's
  /// own derivatives (so a force from a potential in g is its gradient; at the
  /// nodes they are the exact forms g_y = -tan(theta), g_roll = (Y - y) +
  /// tan(theta) Z), for the right wheel in its own (y, roll).
  struct BranchValue {
    bool valid = false;
    ContactPoint contact;
    bool across_jump = false;
    double gap_y = 0, gap_roll = 0;
  };
  WheelGapTable(const ProfileCurve& wheel, const ProfileCurve& rail, const ContactSetup& setup,
                const WheelGapTableSpec& spec = {}, double jump = 0.003);
  /// g by cubic Hermite in y and roll with its exact derivatives at the nodes
  /// (g_y = -tan(theta), g_roll = (Y - y) + tan(theta) Z: docs/lateral.md),
  /// bilinear in a cell across a jump; the other scalars bilinear (as
  /// ContactTable::at). Throws std::out_of_range beyond the range or in a
  /// cell with an invalid node.
  Value at(double y, double roll, WheelSide side = WheelSide::left) const;
  int y_nodes() const { return ny_; }
  int roll_nodes() const { return nr_; }
  const WheelGapTableSpec& spec() const { return spec_; }
  /// Node (i, j) at y = -y_max + i*y_step, roll = -roll_max + j*roll_step.
  const WheelGap& node(int i, int j) const { return nodes_[static_cast<size_t>(i) * nr_ + j]; }
  bool valid(int i, int j) const { return valid_[static_cast<size_t>(i) * nr_ + j] != 0; }

  /// The contact bands, innermost (flange side, smallest wheel s) first.
  const std::vector<Band>& bands() const { return bands_; }
  /// The band of the centred contact (y = 0, roll = 0): the tread.
  int tread_band() const { return tread_band_; }
  /// Whether the branch has a band (a cone on a knife edge has the tread only).
  bool has_branch(ContactBranch b) const {
    return b == ContactBranch::tread || (b == ContactBranch::flange ? tread_band_ > 0
                                                                    : tread_band_ + 1 < static_cast<int>(bands_.size()));
  }
  /// The branch at (y, roll): throws std::out_of_range as `at` does (beyond
  /// the range, or a node off the rail); `valid` false where the branch has no
  /// minimum at a corner of the cell. Between nodes as `at`, on that branch's minima.
  BranchValue branch(ContactBranch b, double y, double roll, WheelSide side = WheelSide::left) const;
  /// Whether node (i, j) has a minimum on branch b, and that minimum (left wheel).
  bool branch_valid(ContactBranch b, int i, int j) const { return branch_valid_[branch_index(b, i, j)] != 0; }
  const ContactPoint& branch_node(ContactBranch b, int i, int j) const { return branch_nodes_[branch_index(b, i, j)]; }

 private:
  struct Cell {
    int i, j;
    double s, t;
  };
  Cell cell(double y_left, double roll_left) const;
  size_t branch_index(ContactBranch b, int i, int j) const {
    return (static_cast<size_t>(b) * ny_ + i) * nr_ + j;
  }
  WheelGapTableSpec spec_;
  double jump_;
  int ny_ = 0, nr_ = 0;
  std::vector<WheelGap> nodes_;
  std::vector<char> valid_;
  std::vector<Band> bands_;
  int tread_band_ = 0;
  std::vector<ContactPoint> branch_nodes_;
  std::vector<char> branch_valid_;
};

}  // namespace railcar::contact
