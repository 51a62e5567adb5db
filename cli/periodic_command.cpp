// railcar periodic ASSEMBLY.toml --track harmonic [--track-param ...] --speeds A:B:
// the car's steady periodic responses on periodic track, continued in speed
// (core/studies/periodic/speed_response.hpp, docs/periodic.md): per branch
// point its speed, stability (Floquet multipliers), roll peak to peak, lowest
// wheel load ratio and sidebearer contact fraction; the speed of the peak and
// of every jump. --out DIR writes DIR/periodic.csv (through a staging folder,
// core/output/staged_output.hpp). --check runs the time-domain stepped sweep
// up and down over the same speeds (core/studies/stepped_sweep.hpp), prints
// how far the two are apart and writes DIR/stepped-sweep.csv; --plot draws
// DIR/periodic.png, the sweep overlaid (core/plotting/plot_data.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <memory>
#include <sstream>

#include "components/schema/solver_schema.hpp"
#include "core/util/exact_number.hpp"
#include "core/studies/periodic/poincare_section.hpp"
#include "core/studies/periodic/speed_response.hpp"
#include "core/studies/periodic/sweep_check.hpp"
#include "core/case/case_options.hpp"
#include "core/case/case_run.hpp"
#include "cli/commands.hpp"
#include "core/util/exit_codes.hpp"
#include "core/output/staged_output.hpp"
#include "core/output/csv_header.hpp"
#include "core/plotting/figure_drawing.hpp"
#include "core/plotting/plot_data.hpp"
#include "core/rail/profile_rail.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/studies/periodic_track.hpp"
#include "core/studies/stepped_sweep.hpp"
#include "core/util/stop_signals.hpp"

namespace railcar {

namespace {

struct PeriodicOptions {
  CaseOptions c;
  std::string speeds, out;
  int points = 60, periods = 1, settle = 30, stability_every = 1, predictor_periods = 0, block = 1;
  std::string shooting = "newton";
  std::string lanes = "auto";  // --lanes: auto, 1, 4 or 8
  std::string classify_start = "rest";  // --classify-start: rest at every speed, or carried from the previous speed
  std::string arclength_scale = "step", tangent = "null-vector", differences = "forward";
  bool force = false, quiet = false, check = false, plot = false, classify = false;
  bool shared_rail_samples = false;  // --shared-rail-samples
  bool settle_given = false;  // --settle-periods on the command line (--classify's default is 200, not 30)
  double check_settle = 20.0, check_measure = 5.0;  // [s] per speed of the --check sweep
};

/// --speeds A:B, both within [solver] speed's bounds, A != B.
std::pair<double, double> speed_range(const std::string& text) {
  const size_t colon = text.find(':');
  auto number = [&](const std::string& t) {
    size_t used = 0;
    double v = NAN;
    try {
      v = std::stod(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (t.empty() || used != t.size() || !std::isfinite(v)) throw BadInput("--speeds: expected FIRST:LAST [m/s], got '" + text + "'");
    const auto* key = solver_schema().find("speed");
    if (v < key->min || v > key->max)
      throw BadInput("--speeds: " + t + " m/s is outside [" + exact(key->min) + ", " + exact(key->max) +
                     "] m/s (the bounds of [solver] speed)");
    return v;
  };
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos)
    throw BadInput("--speeds: expected FIRST:LAST [m/s] (two speeds, the range the response is continued over), got '" +
                   text + "'");
  const double a = number(text.substr(0, colon)), b = number(text.substr(colon + 1));
  if (a == b) throw BadInput("--speeds: FIRST and LAST are the same speed (" + exact(a) + " m/s): nothing to continue over");
  return {a, b};
}

std::string periodic_csv(const periodic::SpeedResponse& r) {
  std::ostringstream os;
  os << "point,branch,speed [m/s],stable,roll_p2p [deg],wheel_load_ratio_min [1],sidebearer_contact_fraction [1],"
        "max_multiplier [1],perturbation_growth [1],held_memories [1],event,event_speed [m/s],stability_speed [m/s]\n";
  for (size_t i = 0; i < r.points.size(); ++i) {
    const periodic::ResponsePoint& p = r.points[i];
    os << i << ',' << p.branch << ',' << exact_number(p.speed) << ',' << (p.stable ? 1 : 0) << ','
       << exact_number(p.measures.roll_p2p_deg) << ',' << exact_number(p.measures.wheel_load_ratio_min) << ','
       << exact_number(p.measures.sidebearer_contact_fraction) << ',' << exact_number(p.max_multiplier) << ','
       << (p.perturbation_growth < 0 ? std::string() : exact_number(p.perturbation_growth)) << ',' << p.held_memories << ',' << p.event << ',' << (p.event.empty() ? std::string() : exact_number(p.event_speed)) << ','
       << exact_number(p.stability_speed) << '\n';
  }
  return os.str();
}

/// --check's console: each leg's peak, then every stable periodic point at a
/// sweep speed against the nearer of the settled responses there, and the
/// peak speeds (issue #27's must-hold: within 0.5 m/s and 2 % of roll p-p).
void print_check(const periodic::SpeedResponse& r, const std::vector<SteppedSweepLeg>& legs) {
  const periodic::SweepCheck c = periodic::compare_with_sweep(r, legs);
  for (const periodic::SweepCheck::Peak& p : c.peaks)
    std::printf("  check: sweep %s: peak at %.4f m/s, roll p-p %.4f deg\n", p.direction.c_str(), p.speed, p.roll_p2p_deg);
  if (c.compared > 0)
    std::printf("  check: %d stable points at the sweep's speeds, roll p-p within %.2f %% of the sweep's (largest at "
                "%.4f m/s; issue #27 asks 2 %%)\n",
                c.compared, 100 * c.worst, c.worst_speed);
  else
    std::printf("  check: no stable periodic point at a speed of the sweep\n");
  if (r.peak_roll_p2p_deg > 0)
    for (const periodic::SweepCheck::Peak& p : c.peaks)
      std::printf("  check: peak speed %s: periodic %.4f m/s, sweep %.4f m/s, %.4f m/s apart (issue #27 asks 0.5)\n",
                  p.direction.c_str(), r.peak_speed, p.speed, std::fabs(r.peak_speed - p.speed));
}

/// The section's settle: --settle-periods if given, else 200 (docs/periodic.md:
/// from rest the corrected car's transients at 9-15 m/s die within 200 periods
/// where it is period one; 30 is the shooting's, which Newton finishes).
periodic::SectionOptions section_options(const PeriodicOptions& o) {
  periodic::SectionOptions so;
  if (o.settle_given) so.settle_periods = o.settle;
  return so;
}

std::string motion_csv(const std::vector<std::pair<double, periodic::MotionClass>>& rows, int max_order) {
  std::ostringstream os;
  os << "speed [m/s],kind,order [periods]";
  for (int k = 1; k <= max_order; ++k) os << ",d_" << k << " [1]";
  os << ",lyapunov [1/period],lyapunov_bound [1/period],spread [1],carrier,carrier_change [1],d_1_lateral [1],"
        "d_1_rest [1],rest_order [periods]\n";
  for (const auto& [v, c] : rows) {
    os << exact_number(v) << ',' << c.kind << ',' << c.order;
    for (int k = 0; k < max_order; ++k) os << ',' << (k < static_cast<int>(c.distance.size()) ? exact_number(c.distance[k]) : "");
    os << ',' << (std::isfinite(c.lyapunov) ? exact_number(c.lyapunov) : "") << ','
       << (std::isfinite(c.lyapunov) ? exact_number(c.lyapunov_bound) : "") << ',' << exact_number(c.spread) << ','
       << (c.carriers.empty() ? "" : c.carriers[0].name) << ','
       << (c.carriers.empty() ? "" : exact_number(c.carriers[0].change)) << ','
       << (c.distance_lateral.empty() ? "" : exact_number(c.distance_lateral[0])) << ','
       << (c.distance_rest.empty() ? "" : exact_number(c.distance_rest[0])) << ',' << c.rest_order << '\n';
  }
  return os.str();
}

/// --classify: no shooting; at each speed of the grid, from rest, the motion's
/// Poincare section classified (poincare_section.hpp), and the speed bands
/// where it is not periodic (of period <= 8) reported.
int classify_main(const PeriodicOptions& o, double first, double last, periodic::CarPeriodMap& map,
                  StagedOutput* out) {
  const periodic::SectionOptions so = section_options(o);
  std::printf("  classify: at each of %d speeds, %d periods from rest, then %d section points (d_k = max |x_{n+k} - "
              "x_n| / scale over the last %d, k = 1..%d; period k where d_k < %g), the largest Lyapunov exponent "
              "from two starts %g apart over %d periods where none is\n",
              o.points, so.settle_periods, so.window + so.max_order, so.window, so.max_order, so.tolerance,
              so.lyapunov_size, so.lyapunov_periods);
  const bool carried = o.classify_start == "carried";
  if (carried)
    std::printf("  classify: each speed from the previous speed's last section point (from rest at the first): a stepped "
                "sweep seen once a period\n");
  std::vector<std::pair<double, periodic::MotionClass>> rows;
  std::vector<double> x = map.rest_state();
  for (int i = 0; i < o.points; ++i) {
    const double v = i == o.points - 1 ? last : first + (last - first) * i / (o.points - 1);
    periodic::MotionClass c = periodic::classify_motion(map, v, carried ? x : map.rest_state(), so);
    if (carried && !c.integrated) {
      std::printf("  %10.4f m/s  %s: the carried sweep ends here\n", v, periodic::describe(c).c_str());
      rows.emplace_back(v, std::move(c));
      break;
    }
    if (carried) x = c.last;
    std::printf("  %10.4f m/s  %s\n", v, periodic::describe(c).c_str());
    std::fflush(stdout);
    c.last.clear();
    rows.emplace_back(v, std::move(c));
  }
  // Bands of consecutive grid speeds with no periodic response.
  bool any = false;
  for (size_t i = 0; i < rows.size();) {
    if (rows[i].second.order > 0 || !rows[i].second.integrated) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j + 1 < rows.size() && rows[j + 1].second.order == 0 && rows[j + 1].second.integrated) ++j;
    std::printf("  no periodic response of period <= %d input periods at %.4f to %.4f m/s (%zu of the speeds)\n",
                so.max_order, rows[i].first, rows[j].first, j - i + 1);
    any = true;
    i = j + 1;
  }
  if (!any) std::printf("  every speed's motion is periodic (period <= %d input periods)\n", so.max_order);
  if (out) {
    out->write("motion.csv", motion_csv(rows, so.max_order));
    if (!out->commit()) return kExitBadInput;
    std::printf("  wrote %s/motion.csv\n", out->dir().string().c_str());
  }
  return kExitCompleted;
}

int periodic_main(const PeriodicOptions& o) {
  const auto [first, last] = speed_range(o.speeds);
  if (o.block > 1 && o.shooting != "newton")
    throw BadInput("--block " + std::to_string(o.block) + ": block shooting is Newton's (--shooting newton), not " +
                   o.shooting);
  LoadedCase lc = load_case(o.c);
  const Model& m = *lc.model;
  double wavelength = 0;
  try {
    wavelength = periodic::track_wavelength(lc.spec);
  } catch (const std::invalid_argument& e) {
    throw BadInput(o.c.file + ": " + e.what());
  }
  std::unique_ptr<StagedOutput> out;
  if (!o.out.empty()) out = std::make_unique<StagedOutput>(o.out, o.force);
  periodic::CarPeriodMap map(lc.spec, m, case_metrics_options(lc.spec, m, AarCase::none, 0.0),
                            o.lanes == "auto" ? 0 : std::stoi(o.lanes),  // one of auto, 1, 4, 8 (checked)
                            o.shared_rail_samples);
  periodic::SpeedResponseOptions so;
  so.first = first, so.last = last, so.points = o.points, so.periods = o.periods, so.settle_periods = o.settle;
  so.stability_every = o.stability_every;
  so.predictor_periods = o.predictor_periods;
  so.block = o.block;
  periodic::shooting_method_named(o.shooting, so.shooting);  // --shooting is checked to be one of the names
  so.scale_from_slope = o.arclength_scale == "slope";     // each of these three is checked to be one of its two names
  so.secant_tangent = o.tangent == "secant";
  so.central_differences = o.differences == "central";
  std::printf("railcar periodic: %s, %d DOFs, %s numerics, track %s, wavelength %.4g m, speeds %g to %g m/s\n",
              o.c.file.c_str(), m.nq, lc.spec.solver.numerics.c_str(), rail_name(lc.spec).c_str(), wavelength, first,
              last);
  // Said on every run: on the cars the arclength corrector gives up and sequential shooting follows the stable
  // branch only; checked against up-and-down sweeps on the corrected car alone (docs/periodic.md).
  std::printf("  experimental: on the cars the arclength continuation gives up and sequential shooting follows the "
              "stable branch only; checked against up-and-down sweeps on listing_car_corrected (3, 6, 12.7 mm "
              "joints); listing_car has no periodic response to find (docs/periodic.md)\n");
  std::printf("  state: %d components; shooting on %d period(s) of the input, step at most %g s; sequential shooting by %s\n",
              map.dimension(), o.periods, lc.spec.solver.step, o.shooting.c_str());
  if (map.shared_samples())
    std::printf("  shared rail samples: %ld steps per period rounded up to a multiple of %ld, the rails of lanes at one "
                "step count sampled once a stage (results as --lanes 1 up to rounding, not bit for bit)\n",
                map.steps_per_period(first), periodic::CarPeriodMap::kSharedStepQuantum);
  if (map.lanes() > 1)
    std::printf("  lanes: %d (each batch of period integrations, the monodromy's columns and the perturbation check's "
                "runs, %d at a time in the lane kernel; %s)\n",
                map.lanes(), map.lanes(), map.shared_samples() ? "the rails shared across speeds" : "the same results as --lanes 1");
  else
    std::printf("  lanes: 1 (one period integration at a time%s%s)\n", map.lanes_note().empty() ? "" : ": ",
                map.lanes_note().c_str());
  std::printf("  arclength: speed scale %s, tangent %s, %s differences\n",
              o.arclength_scale == "slope" ? "from the branch's slope" : "one speed step", o.tangent.c_str(),
              o.differences.c_str());
  if (o.plot) require_gnuplot("--plot");  // before the long computation, not after it
  if (o.classify) return classify_main(o, first, last, map, out.get());
  const periodic::SpeedResponse r = periodic::speed_response(map, so);
  // --check: the time-domain sweep up and down over the same speeds, from the model's own start.
  std::vector<SteppedSweepLeg> legs;
  int sweep_status = kExitCompleted;
  if (o.check) {
    const std::atomic<bool>& stop = install_stop_handlers();
    std::printf("  check: time-domain stepped sweep up and down, %d speeds, settle %g s and measure %g s per speed\n",
                o.points, o.check_settle, o.check_measure);
    legs = periodic::check_sweep(lc.spec, m, first, last, o.points, o.check_settle, o.check_measure, &stop);
    for (const SteppedSweepLeg& l : legs)
      for (const SpeedResponse& x : l.responses)
        if (x.status != RunStatus::completed) {
          std::printf("  check: sweep %s at %.4f m/s: %s: %s\n", l.direction.c_str(), x.speed, to_string(x.status),
                      x.reason.c_str());
          sweep_status = x.status == RunStatus::interrupted ? interrupted_exit_code() : kExitRunFailed;
          break;
        }
  }
  // The files: periodic.csv, the sweep's with --check, the figure with --plot.
  auto write_out = [&]() -> bool {
    if (!out) return true;
    out->write("periodic.csv", periodic_csv(r));
    if (o.check) out->write("stepped-sweep.csv", stepped_sweep_csv(legs));
    if (!out->commit()) return false;
    std::printf("  wrote %s/periodic.csv%s\n", out->dir().string().c_str(), o.check ? " and stepped-sweep.csv" : "");
    if (o.plot) {
      const Figure f = periodic_figure(parse_csv(periodic_csv(r)), parse_csv(o.check ? stepped_sweep_csv(legs) : ""),
                                       o.c.file + ", " + rail_name(lc.spec));
      if (draw_figures({f}, out->dir()) != 0) return false;
    }
    return true;
  };
  // Where the shooting stopped short of the last speed: what the motion is
  // there (a speed with no periodic response says so, not only Newton's failure).
  auto classify_stop = [&] {
    if (!std::isfinite(r.failed_speed)) return;
    const periodic::SectionOptions so = section_options(o);
    const periodic::MotionClass c = periodic::classify_motion(map, r.failed_speed, r.failed_from, so);
    std::printf("  motion at %.4f m/s, where the shooting stopped (%d periods from %s, then its section): %s\n",
                r.failed_speed, so.settle_periods, r.converged ? "the last orbit" : "rest",
                periodic::describe(c).c_str());
    if (c.order > 1 && c.order % o.periods != 0)
      std::printf("  the motion there repeats every %d input periods: --periods %d shoots for it\n", c.order, c.order);
    else if (c.order == 0 && c.integrated) {
      std::printf("  no periodic response of period <= %zu input periods at %.4f m/s: the motion is %s\n",
                  c.distance.size(), r.failed_speed, c.kind.c_str());
      // A stable k-period orbit with a multiplier near 1 is approached too slowly for the section to repeat
      // (found at 13 m/s: period 2, |mu| 0.96; docs/periodic.md), and looks quasi-periodic: name the nearest return.
      const auto nearest = std::min_element(c.distance.begin(), c.distance.end());
      const int k = static_cast<int>(nearest - c.distance.begin()) + 1;
      if (c.kind != "chaotic" && k > 1)
        std::printf("  its nearest return is after %d input periods (d_%d %.3g): a slowly attracting orbit of %d "
                    "periods, if there is one, is what --periods %d --settle-periods N shoots for\n",
                    k, k, *nearest, k, k);
    }
    else if (c.order > 0)
      std::printf("  the motion there repeats every %d input period(s) to the tolerance: a response the time domain "
                  "reaches and the shooting did not\n", c.order);
  };
  if (!r.converged) {
    std::printf("  %s\n", r.reason.c_str());
    classify_stop();
    write_out();
    return kExitRunFailed;
  }
  std::printf("  %-6s %-6s %10s %-9s %12s %12s %12s %10s %8s %5s  %s\n", "point", "branch", "speed m/s", "stability",
              "roll p-p deg", "wheel min/st", "sb contact", "max |mu|", "growth", "held", "event");
  for (size_t i = 0; i < r.points.size(); ++i) {
    const periodic::ResponsePoint& p = r.points[i];
    char growth[32] = "-";
    if (p.perturbation_growth >= 0) std::snprintf(growth, sizeof growth, "%.4f", p.perturbation_growth);
    std::printf("  %-6zu %-6d %10.4f %-9s %12.4f %12.4f %12.3f %10.4f %8s %5d  %s", i, p.branch, p.speed,
                p.stable ? "stable" : "unstable", p.measures.roll_p2p_deg, p.measures.wheel_load_ratio_min,
                p.measures.sidebearer_contact_fraction, p.max_multiplier, growth, p.held_memories, p.event.c_str());
    if (!p.event.empty()) std::printf(" at %.4f m/s", p.event_speed);
    if (p.stability_speed != p.speed) std::printf(" (stability as judged at %.4f m/s)", p.stability_speed);
    std::printf("\n");
  }
  std::printf("  continuation: %s; %zu points, %ld period integrations (%ld RK4 steps)\n", r.stop.c_str(),
              r.points.size(), r.integrations, r.steps);
  if (map.lanes() > 1)
    std::printf("  lanes: %ld of the %ld RK4 steps in lanes, by %ld lane-batch steps of up to %d lanes\n", r.lane_steps,
                r.steps, r.batch_steps, map.lanes());
  if (o.block > 1)
    std::printf("  block shooting: %d blocks of up to %d speeds gave %d of the points\n", r.blocks, o.block,
                r.block_points);
  {
    // Where the cost went (docs/periodic.md, "Where a point's cost goes").
    auto part = [](const char* name, const periodic::SpeedResponse::CostPart& c) {
      std::printf(" %s %ld (%.2f M RK4 steps, %.2f M in lanes);", name, c.integrations, c.steps / 1e6, c.lane_steps / 1e6);
    };
    std::printf("  cost by part, period integrations:");
    part("start", r.cost_start);
    part("arclength corrector", r.cost_arclength);
    part("sequential shooting", r.cost_sequential);
    part("judging", r.cost_judging);
    part("measures", r.cost_measures);
    std::printf(" the sequential shooting's %d points: %.1f a point, %.1f of them in monodromies\n", r.sequential_points,
                r.sequential_points ? static_cast<double>(r.cost_sequential.integrations) / r.sequential_points : 0.0,
                r.sequential_points ? static_cast<double>(r.sequential_monodromy_integrations) / r.sequential_points
                                    : 0.0);
    std::printf("  sequential shooting: %d shots (%d did not converge), %ld Newton steps, %ld settles between steps\n",
                r.shots, r.failed_shots, r.newton_steps, r.settles);
  }
  classify_stop();
  if (r.peak_roll_p2p_deg > 0)
    std::printf("  peak of the stable response: roll p-p %.4f deg at %.4f m/s\n", r.peak_roll_p2p_deg, r.peak_speed);
  const bool any_stable = std::any_of(r.points.begin(), r.points.end(), [](const auto& p) { return p.stable; });
  if (!any_stable) std::printf("  no stable point in this range: no peak, no jump (a sweep would not settle on these)\n");
  else if (r.jumps.empty()) std::printf("  jumps: none in this range (one stable branch)\n");
  for (const periodic::Jump& j : r.jumps)
    std::printf("  jump: at %.4f m/s (%s), sweeping %s in speed\n", j.speed, j.kind.c_str(), j.sweep.c_str());
  if (o.check) print_check(r, legs);
  if (!write_out()) return kExitBadInput;
  return sweep_status;
}

}  // namespace

void add_periodic_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<PeriodicOptions>();
  CLI::App* cmd = app.add_subcommand(
      "periodic",
      "steady periodic responses on periodic track (--track harmonic), by shooting, continued in speed, with their "
      "stability (docs/periodic.md)");
  CaseOptions& c = o->c;
  cmd->add_option("assembly", c.file, "the car file (TOML, docs/assembly-format.md)")->required()->type_name("ASSEMBLY.toml");
  cmd->add_option("--speeds", o->speeds, "FIRST:LAST [m/s]: the range the response is continued over, from FIRST")
      ->required()
      ->type_name("A:B");
  cmd->add_option("--points", o->points, "the resolution: speed steps of at most |B - A| / (N - 1) (default 60)")
      ->check(count_in(2, 10000));
  cmd->add_option("--periods", o->periods, "responses of this many input periods (subharmonics; default 1)")
      ->check(count_in(1, 16));
  cmd->add_option("--settle-periods", o->settle,
                  "time integration from rest before the first shooting (default 30; with --classify, and where the "
                  "shooting stops, before the section: default 200)")
      ->check(count_in(0, 100000));
  cmd->add_flag("--classify", o->classify,
                "no shooting: at each speed of the grid classify the motion from rest by its Poincare section (period "
                "k = 1..8, quasi-periodic or chaotic by a Lyapunov estimate; docs/periodic.md), report the bands with "
                "no periodic response and write motion.csv with --out");
  cmd->add_option("--classify-start", o->classify_start,
                  "--classify: each speed from rest (the default) or carried from the previous speed's last section "
                  "point (a stepped sweep from A towards B)")
      ->check(CLI::IsMember({"rest", "carried"}))
      ->type_name("START");
  cmd->add_option("--stability-every", o->stability_every,
                  "judge stability (monodromy and perturbation check) at every K-th point and at B; the points "
                  "between carry the last verdict (default 1: every point)")
      ->check(count_in(1, 10000))
      ->type_name("K");
  cmd->add_option("--shooting", o->shooting,
                  "the sequential shooting's method: newton (full finite-difference monodromies, the Broyden chord; the "
                  "default) or newton-picard (Newton on the dominant Floquet subspace, |mu| > 0.5, Picard on the rest; "
                  "stability from the dominant multipliers)")
      ->check(CLI::IsMember(std::vector<std::string>(std::begin(periodic::kShootingMethodNames),
                                                     std::end(periodic::kShootingMethodNames))))
      ->type_name("METHOD");
  cmd->add_option("--predictor-periods", o->predictor_periods,
                  "along the sequential shooting, periods of time integration from each point's predicted orbit "
                  "before Newton (default 0: Newton from the prediction; docs/periodic.md \"Between the points\")")
      ->check(count_in(0, 1000))
      ->type_name("N");
  cmd->add_option("--block", o->block,
                  "along the sequential shooting, W speeds of the grid at once: each predicted on the secant through "
                  "the last two orbits, their Newton steps together (in lanes, each at its own speed); default 1 (one "
                  "at a time); needs --shooting newton (docs/periodic.md \"Block shooting\")")
      ->check(count_in(1, 64))
      ->type_name("W");
  cmd->add_flag("--shared-rail-samples", o->shared_rail_samples,
                "every period integration takes a step count per period rounded up to a multiple of 128, so that "
                "lanes at neighbouring speeds (--block's) are at the same distances along the track and their rails "
                "are sampled once a stage, each lane's rates scaled by its speed; results within rounding of the "
                "same step counts without it, not bit for bit (docs/periodic.md \"Shared rail samples\")");
  cmd->add_option("--lanes", o->lanes,
                  "period integrations of one batch (the monodromy's columns, the perturbation check's runs, "
                  "Newton-Picard's directional derivatives) run together in one thread's SIMD lanes (the lane "
                  "kernel): auto (the CPU's width where the car's laws are lane ready, the default), 1, 4 or 8; the "
                  "same results bit for bit (docs/periodic.md)")
      ->check(CLI::IsMember({"auto", "1", "4", "8"}))
      ->type_name("auto|1|4|8");
  cmd->add_option("--arclength-scale", o->arclength_scale,
                  "the speed's weight in the arclength: step (one speed step, the default) or slope (from the first "
                  "tangent, so that its speed and state parts are equal; docs/periodic.md)")
      ->check(CLI::IsMember({"step", "slope"}))
      ->type_name("WEIGHT");
  cmd->add_option("--tangent", o->tangent,
                  "the arclength predictor's direction: null-vector (of the point's Jacobian, the default) or secant "
                  "(through the last two points, from the second on)")
      ->check(CLI::IsMember({"null-vector", "secant"}))
      ->type_name("KIND");
  cmd->add_option("--differences", o->differences,
                  "every monodromy by forward (the default) or central differences (twice the integrations)")
      ->check(CLI::IsMember({"forward", "central"}))
      ->type_name("KIND");
  cmd->add_option("--dt", c.dt, "the largest integration step [s] (default: [solver] step)")->check(solver_bounds("step"))->type_name("S");
  cmd->add_option("--numerics", c.numerics, "listing or exact (default: [solver] numerics)")->check(CLI::IsMember({"listing", "exact"}));
  cmd->add_option("--kernel", c.kernel, "compiled (the default) or generic; same results")->check(CLI::IsMember({"compiled", "generic"}));
  cmd->add_option("--track", c.load.track, "the track generator: harmonic (docs/track-inputs.md)")->type_name("NAME");
  cmd->add_option("--track-param", c.load.track_params, "one of its parameters (repeatable)")->type_name("KEY=VALUE")->allow_extra_args(false);
  cmd->add_option("--unset", c.load.unsets, "remove a key by dotted path, before any --set (repeatable)")->type_name("PATH")->allow_extra_args(false);
  cmd->add_option("--set", c.load.sets, "override a key by dotted path (repeatable)")->type_name("PATH=VALUE")->allow_extra_args(false);
  cmd->add_option("--out", o->out, "write periodic.csv into DIR (replaced whole; an existing DIR only if it is a railcar output)")
      ->check(output_folder())
      ->type_name("DIR");
  cmd->add_flag("--force", o->force, "replace --out DIR even if it is not a railcar output");
  cmd->add_flag("--check", o->check,
                "also run the time-domain stepped sweep up and down over the same speeds (the continuation's grid, the "
                "state carried from speed to speed), print how far the responses are from it and write "
                "stepped-sweep.csv with --out");
  cmd->add_option("--check-settle", o->check_settle, "--check: settle time per speed [s] (whole periods; default 20)")
      ->check(number_in(0, 1e5, "s"))
      ->type_name("S");
  cmd->add_option("--check-measure", o->check_measure, "--check: measure window per speed [s] (whole periods; default 5)")
      ->check(number_in(1e-3, 1e5, "s"))
      ->type_name("S");
  cmd->add_flag("--plot", o->plot,
                "also draw DIR/periodic.png (needs --out and gnuplot): roll p-p, lowest wheel load and sidebearer "
                "share against speed, stable and unstable, with --check the sweep up and down overlaid");
  cmd->footer(
      "Examples:\n"
      "  railcar periodic assemblies/listing_car_corrected.toml --track harmonic --track-param amplitude=0.006 --speeds 8:20\n"
      "  railcar periodic assemblies/listing_car.toml --track harmonic --speeds 20:4 --points 40 --out periodic\n"
      "  railcar periodic assemblies/listing_car_corrected.toml --track harmonic --track-param amplitude=0.0127 "
      "--speeds 13:15 --points 9 --check --plot --out periodic\n"
      "Exit status: 0 done, 2 bad input, 3 no periodic response found at the first speed.\n");
  cmd->callback([o, cmd, &action] {
    if (o->plot && o->out.empty()) throw CLI::ValidationError("--plot", "needs --out (the folder for periodic.png)");
    o->settle_given = cmd->count("--settle-periods") > 0;
    if (!o->classify && cmd->count("--classify-start")) throw CLI::ValidationError("--classify-start", "only with --classify");
    if (o->classify && (o->check || o->plot)) throw CLI::ValidationError("--classify", "not with --check or --plot (no branch to check or draw)");
    if (!o->check && (cmd->count("--check-settle") || cmd->count("--check-measure")))
      throw CLI::ValidationError("--check-settle/--check-measure", "only with --check");
    action = [o] { return periodic_main(*o); };
  });
}

}  // namespace railcar
