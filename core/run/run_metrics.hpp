// The summary metrics of a run (issue #5; docs/metrics.md): carbody roll,
// bounce and pitch, wheel loads over their static values, wheel lift,
// sidebearer contact, centreplate separation, suspension travel and bottoming,
// and an AAR Chapter XI-style verdict for twist-and-roll and pitch-and-bounce runs.
//
// RunMetrics::record is called after every step (RunSettings::on_step) with
// the step's time, state y = [q, qd] and Data. It reads
//  - displacements from y (the committed state): carbody DOFs, and the
//    centreplate and spring-nest coordinates d_c = sum coeff q (CoordinateTable);
//  - contact states and forces from d.force, the step's last evaluation, the
//    forces RunOutput::wheel_force_max/min are taken from (as the listing printed them).
// Every record stands for the interval (t_prev, t] (t_prev = 0 for the first):
// a time metric is the sum of t - t_prev over the records in that state, i.e.
// steps x h up to the rounding of t by repeated addition. The time of an
// extreme is the later one on a tie (as the run loop's TMAX).
#pragma once

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "core/assembler/metric_sources.hpp"
#include "core/assembler/model.hpp"
#include "core/output/json_text.hpp"
#include "core/run/step_values.hpp"

namespace railcar {

/// The static reference the ratios and travels are measured from. Empty
/// vectors mean the fallback: each wheel carries total_weight(m) / wheels and
/// the spring nests' static coordinates are those of the model's q0.
/// core/case/static_reference.hpp fills it from the static-equilibrium solver.
struct StaticReference {
  std::vector<double> wheel_load;  // [N] per wheel (metric_sources(m, MetricRole::wheel_load) order)
  std::vector<double> q;           // full DOFs at rest [m, rad] (nq)
  std::string source;              // how the loads were found; with empty loads, why the fallback is used
};

/// The AAR Chapter XI test regimes the verdict applies to (the caller knows its track).
enum class AarCase { none, twist_and_roll, pitch_and_bounce };
const char* to_string(AarCase c);

struct MetricsOptions {
  double roll_limit_deg = 6.0;         // carbody roll, peak-to-peak [deg]
  double min_wheel_load_ratio = 0.10;  // lowest vertical wheel load / static [-]
  AarCase aar_case = AarCase::none;    // none: the verdict does not apply
  StaticReference statics;
  /// The bodies measured as carbodies: those with role "carbody" in the
  /// assembly (case_metrics_options fills it from the spec). None: NaN.
  std::vector<std::string> carbodies;
  /// Records at t <= settle_time_s are skipped: the start-up transient of a run
  /// that does not start at rest (the listing's Y0 lifts a wheel for ~16 ms).
  /// 0 keeps every step, so that the extremes match RunOutput's.
  double settle_time_s = 0.0;
};

/// One wheel/rail contact. Ratios are F / static_load; lifted means F <= 0
/// (no compressive load: the contact is open, or its damper pulls, as the listing allows).
struct WheelMetrics {
  std::string name;
  double static_load_N = 0;
  double force_min_N = 0, force_min_time_s = 0, force_max_N = 0;
  double ratio_min = 0, ratio_max = 0;  // force_min_N / static_load_N, force_max_N / static_load_N
  double lift_time_s = 0;
};

/// A connector's time in contact (sidebearer: F > 0).
struct ContactTime {
  std::string name;
  double time_s = 0;
};

/// One body with role "carbody" (components/bodies/body_role.hpp), from its
/// DOFs of the declared kinds roll (rotation about x), bounce (translation along z)
/// and pitch (rotation about y), whatever their names; NaN where the body has no such DOF.
/// Roll positive lowers the right side, pitch lowers the front. Bounce is
/// measured about the rest position z_rest (StaticReference::q, else q0).
struct CarbodyMetrics {
  std::string name;
  double roll_max_rad = 0, roll_min_rad = 0;             // signed extremes, from the nominal position
  double roll_abs_max_rad = 0, roll_abs_max_time_s = 0;  // max |roll| (ties: the later time)
  double roll_p2p_rad = 0;                               // roll_max - roll_min
  double bounce_rest_m = 0;                              // z_rest [m] (includes the static sag)
  double bounce_max_m = 0, bounce_min_m = 0;             // signed extremes of z - z_rest [m]
  double bounce_abs_max_m = 0, bounce_abs_max_time_s = 0;  // max |z - z_rest| [m]
  double bounce_p2p_m = 0;                               // bounce_max - bounce_min [m]
  double bounce_from_initial_max_m = 0, bounce_from_initial_time_s = 0;  // max |z - z0|, z0 = q0 (the listing's YMAX)
  /// Bounce relative to the rail, the suspension's motion: z - z_rest - r, r the
  /// mean height of the rails under every axle at that step (Data::rail_z; 0
  /// without rails), so that the track's own rise and fall is taken out.
  double bounce_to_rail_max_m = 0, bounce_to_rail_min_m = 0, bounce_to_rail_abs_max_m = 0, bounce_to_rail_p2p_m = 0;
  double pitch_max_rad = 0, pitch_min_rad = 0, pitch_abs_max_rad = 0, pitch_p2p_rad = 0;
};

/// One wheelset's net lateral force of the rails on its axle (a law with role
/// axle_lateral: the creep laws' lateral row, force on the wheelset).
struct AxleLateralMetrics {
  std::string name;                                       // the law's connector
  double force_abs_max_N = 0, force_abs_max_time_s = 0;  // max |F| and when (ties: the later)
};

/// Unavailable values (no carbody, no sidebearers, no record yet) are NaN.
struct MetricsSummary {
  long steps = 0;            // records counted (after the settling time)
  double time_s = 0;         // t of the last record [s]
  double settle_time_s = 0;  // records at t <= this were skipped [s]
  std::string static_load_source;

  // Every carbody (MetricsOptions::carbodies), in that order.
  std::vector<CarbodyMetrics> carbodies;
  // The headline over all carbodies: the largest of each unsigned figure (and
  // the body it is on), the signed roll extremes the largest and smallest of any.
  double roll_max_rad = 0, roll_min_rad = 0;
  double roll_abs_max_rad = 0, roll_abs_max_time_s = 0;
  double roll_p2p_rad = 0;
  std::string roll_p2p_at;  // the carbody of the largest roll_p2p_rad
  double bounce_abs_max_m = 0, bounce_p2p_m = 0;  // about the rest position
  double bounce_from_initial_max_m = 0, bounce_from_initial_time_s = 0;
  double bounce_to_rail_abs_max_m = 0, bounce_to_rail_p2p_m = 0;  // relative to the rail (CarbodyMetrics)
  double pitch_abs_max_rad = 0, pitch_p2p_rad = 0;

  // Wheel/rail contacts.
  std::vector<WheelMetrics> wheels;
  double wheel_load_ratio_min = 0, wheel_load_ratio_max = 0;  // over all wheels
  std::string wheel_load_ratio_min_at, wheel_load_ratio_max_at;
  double wheel_load_ratio_min_time_s = 0;
  double wheel_lift_time_s = 0;  // time with at least one wheel lifted (not the sum of the wheels' times)

  // Sidebearers (contact: F > 0).
  double sidebearer_force_max_N = 0;
  std::string sidebearer_force_max_at;
  double sidebearer_contact_time_s = 0;  // time with at least one sidebearer in contact
  std::vector<ContactTime> sidebearers;

  // Centreplate edges: separation = -d of the vertical row (d from y, d =
  // u_bolster - u_carbody, compression positive) at the steps where the edge is
  // unloaded (its vertical force 0 at the step's last evaluation); 0 if none lifts.
  double centreplate_separation_max_m = 0;
  std::string centreplate_separation_max_at;
  double centreplate_lift_time_s = 0;  // time with at least one edge unloaded (vertical F == 0)

  // Vertical suspension: travel = |d - d_static| of each vertical linear
  // spring (spring nest, pedestal); bottoming = a vertical clearance spring's F != 0.
  double suspension_travel_max_m = 0;
  std::string suspension_travel_max_at;
  double bottoming_time_s = 0;  // time with at least one vertical clearance spring engaged

  // Lateral wheel/rail laws (role axle_lateral); none on a car without lateral
  // wheel/rail contact, whose metrics then list nothing of them.
  std::vector<AxleLateralMetrics> axles;
  double axle_lateral_force_abs_max_N = 0;  // the largest over the axles
  std::string axle_lateral_force_abs_max_at;
};

class LaneMetrics;

class RunMetrics {
 public:
  /// Precomputes every index; throws std::invalid_argument if o.statics has
  /// the wrong sizes. Keeps a pointer to m: m must outlive this object.
  explicit RunMetrics(const Model& m, MetricsOptions o = {});
  /// After every step; no allocation.
  void record(double t, const std::vector<double>& y, const Data& d) { record(t, StepValues::of(y, d)); }
  /// The same from a step's values (a lane of a lane run: core/run/step_values.hpp).
  void record(double t, const StepValues& v);
  MetricsSummary summary() const;

  /// What record() reads and where it keeps what it accumulates, the same
  /// for every run of one layout: the state and force rows it reads (`index`,
  /// at the offsets below) and the slots of its accumulators and per-run
  /// constants in one block of doubles (`slots` of them: the globals, then
  /// per carbody, per wheel, per sidebearer, the nests' rests, per axle, and
  /// the coordinates' coefficients). One compact block, so that a lane run
  /// keeps W runs' metrics in a few cache lines (LaneMetrics).
  struct Layout {
    int carbodies = 0, wheels = 0, sidebearers = 0, plates = 0, nests = 0, stops = 0, axles = 0;
    // Offsets into `index`: per carbody its roll, bounce and pitch DOF (-1: none);
    // the force rows of the wheels, sidebearers, plates, stops and axles; the
    // coordinates' term boundaries (plates, then nests: plates + nests + 1 of
    // them) and their terms' DOFs.
    int carbody_at = 0, wheel_at = 0, sidebearer_at = 0, plate_at = 0, stop_at = 0, axle_at = 0, term_end_at = 0,
        term_dof_at = 0;
    std::vector<int> index;
    // Offsets into a run's block.
    int carbody_slots = 0, wheel_slots = 0, sidebearer_slots = 0, nest_rest_slots = 0, axle_slots = 0, coeff_slots = 0,
        slots = 0;
    bool operator==(const Layout&) const = default;
  };

 private:
  friend class LaneMetrics;
  const Model* m_;
  MetricsOptions o_;
  MetricsSummary s_;  // names and static loads filled in the constructor, the extremes from block_ in summary()
  Layout layout_;
  std::vector<double> block_;  // layout_.slots: this run's accumulators and constants
  // The connectors measured, by their laws' metric roles (core/assembler/metric_sources.hpp): their names.
  std::vector<MetricSource> contacts_, plates_, nests_;  // nests_: vertical ones only
};

/// The metrics of the W runs of a lane run (core/run/lane_run.hpp) as one
/// object: one Layout for every lane and the runs' blocks interleaved
/// ([slot][lane]: slot s of lane l at s * W + l), recorded in one pass with
/// RunMetrics::record's law written on a row of 4 lanes, or of 8 in one
/// AVX-512 register a value (Form; each update a select
/// per lane, no branch on one lane's values), each lane from its lane of the
/// batch's interleaved arrays. Each lane's block starts as its run's and goes
/// back into it with store(), so each run's summary() is what recording it
/// alone would give, bit for bit. W is 4 or 8 (else usable() is false).
class LaneMetrics {
 public:
  /// How a row of 8 lanes is recorded: `best`, as one AVX-512 register a
  /// value where the CPU has AVX-512F (and the build the form:
  /// core/integrator/wide_loop.hpp), else as two rows of 4; `rows_of_4`,
  /// always as two rows of 4 (the form of a CPU without AVX-512: for tests).
  /// The same bits either way.
  enum class Form { best, rows_of_4 };
  /// `runs[l]`: lane l's metrics (null: none; lanes beyond runs.size() are
  /// never recorded). usable() is false unless every run has one layout.
  LaneMetrics(const std::vector<RunMetrics*>& runs, int lanes, Form form = Form::best);
  bool usable() const { return usable_; }
  /// One step of the lanes whose bit l of `on` is set, lane l at time t[l]
  /// (t has W entries), from the batch's arrays (y[i * W + l], force[row * W + l], rail_z[c * W + l]).
  void record(const double* t, unsigned on, const double* y, const double* force, const double* rail_z,
              int rail_channels);
  /// Each lane's block back into its run.
  void store() const;

 private:
  std::vector<RunMetrics*> runs_;
  int lanes_;
  Form form_;
  bool usable_ = false;
  unsigned present_ = 0;  // bit l: lane l has a run
  const RunMetrics::Layout* layout_ = nullptr;
  std::vector<double> block_;  // layout_->slots rows of lanes_ lanes
};

/// One summary metric: its name (with its unit as a suffix where it has one:
/// "roll_max_deg"), value (NaN where unavailable) and SI unit ("deg", "m",
/// "N", "s"; "1" for a ratio or a count), the unit its CSV header carries.
struct FlatMetric {
  std::string name;
  double value;
  std::string unit;
};

/// Every metric in a stable order ("roll_max_deg", "carbody.carbody.roll_p2p_deg",
/// "wheel.wheel_front_right_lead.ratio_min", ...), each with its unit; the
/// metrics added since (added_metrics_with_units) last, so that the files
/// that list them keep their earlier fields in place.
std::vector<FlatMetric> flat_metrics_with_units(const MetricsSummary& s);

/// The metrics added after the first set, in order: the bounce relative to the
/// rail ("bounce_to_rail_abs_max_m", "bounce_to_rail_p2p_m", then per carbody
/// "carbody.NAME.bounce_to_rail_{max,min,abs_max,p2p}_m"); then, only on a car
/// with lateral wheel/rail laws, "axle_lateral_force_abs_max_N" and per law
/// "axle_lateral.NAME.force_abs_max_N", "..._time_s". flat_metrics_with_units ends with them.
std::vector<FlatMetric> added_metrics_with_units(const MetricsSummary& s);

/// flat_metrics_with_units' names and values.
std::vector<std::pair<std::string, double>> flat_metrics(const MetricsSummary& s);

/// The named texts beside the numbers: static_load_source and the *_at names
/// (the carbody, wheel, sidebearer, ... a headline figure is on), in a stable order.
std::vector<std::pair<std::string, std::string>> metrics_texts(const MetricsSummary& s);

/// The metrics as one document: metrics_texts(), then flat_metrics' names and
/// values (the doubles as they are; JSON text writes a non-finite one as null).
Json metrics_document(const MetricsSummary& s);

/// metrics_document as metrics.json: one member per line (json_lines) and a newline.
void write_metrics_json(std::ostream& os, const MetricsSummary& s);

/// AAR Chapter XI-style check (docs/metrics.md): roll_p2p_deg <= roll_limit_deg
/// and min_wheel_ratio >= min_wheel_limit, the limits inclusive. `pass` is
/// computed whether or not the verdict `applies` (o.aar_case != none); a
/// missing value (NaN) fails. The car's verdict reads the headline roll (the
/// largest carbody roll peak-to-peak); `body` is empty for it.
struct AarVerdict {
  bool applies;
  bool pass;
  double roll_p2p_deg, roll_limit_deg, min_wheel_ratio, min_wheel_limit;
  std::string text;
  std::string body;  // the carbody judged; empty: the whole car
};
AarVerdict aar_verdict(const MetricsSummary& s, const MetricsOptions& o);

/// One verdict per carbody: its own roll peak-to-peak and the car's lowest
/// wheel load (the wheels are not assigned to carbodies).
std::vector<AarVerdict> aar_verdicts_per_carbody(const MetricsSummary& s, const MetricsOptions& o);

}  // namespace railcar
