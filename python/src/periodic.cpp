// Model.periodic: `railcar periodic` (cli/periodic_command.cpp) as Python
// values: the car's periodic responses on periodic track, continued in speed
// (core/studies/periodic/speed_response.hpp, docs/periodic.md). The GIL is
// released while it computes.
#include <cmath>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "components/schema/solver_schema.hpp"
#include "core/studies/periodic/speed_response.hpp"
#include "core/studies/periodic/sweep_check.hpp"
#include "core/util/exit_codes.hpp"
#include "python/src/arguments.hpp"
#include "python/src/bindings.hpp"
#include "python/src/run.hpp"

namespace py = pybind11;

namespace railcar::python {

namespace {

template <class T, class F>
py::array_t<T> column(const std::vector<periodic::ResponsePoint>& points, F f) {
  py::array_t<T> a(static_cast<py::ssize_t>(points.size()));
  auto v = a.template mutable_unchecked<1>();
  for (size_t i = 0; i < points.size(); ++i) v(static_cast<py::ssize_t>(i)) = f(points[i]);
  return a;
}

py::dict response_dict(const periodic::SpeedResponse& r) {
  py::dict d;
  using P = periodic::ResponsePoint;
  d["speed"] = column<double>(r.points, [](const P& p) { return p.speed; });
  d["branch"] = column<int>(r.points, [](const P& p) { return p.branch; });
  d["stable"] = column<bool>(r.points, [](const P& p) { return p.stable; });
  d["roll_p2p_deg"] = column<double>(r.points, [](const P& p) { return p.measures.roll_p2p_deg; });
  d["wheel_load_ratio_min"] = column<double>(r.points, [](const P& p) { return p.measures.wheel_load_ratio_min; });
  d["sidebearer_contact_fraction"] =
      column<double>(r.points, [](const P& p) { return p.measures.sidebearer_contact_fraction; });
  d["max_multiplier"] = column<double>(r.points, [](const P& p) { return p.max_multiplier; });
  d["perturbation_growth"] = column<double>(r.points, [](const P& p) { return p.perturbation_growth < 0 ? NAN : p.perturbation_growth; });
  d["held_memories"] = column<int>(r.points, [](const P& p) { return p.held_memories; });
  d["stability_speed"] = column<double>(r.points, [](const P& p) { return p.stability_speed; });
  py::list events;
  for (const P& p : r.points)
    events.append(p.event.empty() ? py::object(py::none()) : py::object(py::make_tuple(p.event, p.event_speed)));
  d["events"] = events;
  py::list jumps;
  for (const periodic::Jump& j : r.jumps) {
    py::dict e;
    e["speed"] = j.speed;
    e["kind"] = j.kind;
    e["sweep"] = j.sweep;
    jumps.append(e);
  }
  d["jumps"] = jumps;
  d["peak_speed"] = r.peak_speed;
  d["peak_roll_p2p_deg"] = r.peak_roll_p2p_deg;
  d["converged"] = r.converged;
  d["reason"] = r.reason;
  d["stop"] = r.stop;
  d["integrations"] = r.integrations;
  d["steps"] = r.steps;
  d["lane_steps"] = r.lane_steps;
  d["batch_steps"] = r.batch_steps;
  d["blocks"] = r.blocks;
  d["block_points"] = r.block_points;
  return d;
}

/// check=True's result: the sweep's rows and the comparison (core/studies/periodic/sweep_check.hpp).
py::dict check_dict(const periodic::SpeedResponse& r, const std::vector<SteppedSweepLeg>& legs) {
  py::list direction, speed, roll, wheel, share, status;
  for (const SteppedSweepLeg& l : legs)
    for (const SpeedResponse& x : l.responses) {
      direction.append(l.direction), speed.append(x.speed), roll.append(x.roll_p2p_deg);
      wheel.append(x.wheel_load_ratio_min), share.append(x.sidebearer_contact_fraction);
      status.append(std::string(to_string(x.status)));
    }
  py::dict sweep;
  sweep["direction"] = direction, sweep["speed"] = speed, sweep["roll_p2p_deg"] = roll;
  sweep["wheel_load_ratio_min"] = wheel, sweep["sidebearer_contact_fraction"] = share, sweep["status"] = status;
  const periodic::SweepCheck c = periodic::compare_with_sweep(r, legs);
  py::list peaks;
  for (const periodic::SweepCheck::Peak& p : c.peaks) {
    py::dict e;
    e["direction"] = p.direction, e["speed"] = p.speed, e["roll_p2p_deg"] = p.roll_p2p_deg;
    peaks.append(e);
  }
  py::dict d;
  d["sweep"] = sweep;
  d["peaks"] = peaks;
  d["compared"] = c.compared;
  d["worst_roll_difference"] = c.compared ? py::object(py::float_(c.worst)) : py::object(py::none());
  d["worst_speed"] = c.compared ? py::object(py::float_(c.worst_speed)) : py::object(py::none());
  return d;
}

}  // namespace

void bind_periodic(py::class_<PyModel>& c) {
  c.def(
      "periodic",
      [](const PyModel& self, const py::object& speeds, const py::object& points, const py::object& periods,
         const py::object& settle_periods, const py::object& stability_every, const std::string& shooting,
         const std::string& arclength_scale, const std::string& tangent, const std::string& differences,
         const py::object& lanes_arg, const py::object& predictor_periods, const py::object& block,
         const py::object& shared_rail_samples, const py::object& check_flag,
         const py::object& check_settle,
         const py::object& check_measure, const py::kwargs& kw) {
        const std::vector<double> range = numbers_argument(speeds, "speeds");
        if (range.size() != 2) throw BadInput("speeds: expected (FIRST, LAST) [m/s], two speeds");
        const ParameterSpec* bounds = solver_schema().find("speed");
        for (double v : range)
          if (!(v >= bounds->min && v <= bounds->max))
            throw BadInput("speeds: " + exact(v) + " m/s is outside [" + exact(bounds->min) + ", " + exact(bounds->max) +
                           "] m/s (the bounds of [solver] speed)");
        if (range[0] == range[1]) throw BadInput("speeds: FIRST and LAST are the same speed: nothing to continue over");
        periodic::SpeedResponseOptions so;
        so.first = range[0], so.last = range[1];
        so.points = static_cast<int>(whole_argument(points, "points", 2, 10000));
        so.periods = static_cast<int>(whole_argument(periods, "periods", 1, 16));
        so.settle_periods = static_cast<int>(whole_argument(settle_periods, "settle_periods", 0, 100000));
        so.stability_every = static_cast<int>(whole_argument(stability_every, "stability_every", 1, 10000));
        so.predictor_periods = static_cast<int>(whole_argument(predictor_periods, "predictor_periods", 0, 1000));
        so.block = static_cast<int>(whole_argument(block, "block", 1, 64));
        if (!periodic::shooting_method_named(shooting, so.shooting))
          throw BadInput("shooting: expected newton or newton-picard (the sequential shooting's method), got '" + shooting +
                         "'");
        // As --arclength-scale, --tangent and --differences: one of two names each.
        if (arclength_scale != "step" && arclength_scale != "slope")
          throw BadInput("arclength_scale: expected step or slope (the speed's weight in the arclength), got '" +
                         arclength_scale + "'");
        if (tangent != "null-vector" && tangent != "secant")
          throw BadInput("tangent: expected null-vector or secant (the arclength predictor's direction), got '" + tangent +
                         "'");
        if (differences != "forward" && differences != "central")
          throw BadInput("differences: expected forward or central (every monodromy's differences), got '" + differences +
                         "'");
        if (so.block > 1 && so.shooting != periodic::ShootingMethod::newton)
          throw BadInput("block: block shooting is Newton's (shooting='newton'), not '" + shooting + "'");
        so.scale_from_slope = arclength_scale == "slope";
        so.secant_tangent = tangent == "secant";
        so.central_differences = differences == "central";
        // As --lanes: "auto" (0), 1, 4 or 8.
        int lanes = 0;
        if (!(py::isinstance<py::str>(lanes_arg) && lanes_arg.cast<std::string>() == "auto")) {
          if (py::isinstance<py::str>(lanes_arg))
            throw BadInput("lanes: expected \"auto\", 1, 4 or 8, got '" + lanes_arg.cast<std::string>() + "'");
          lanes = static_cast<int>(whole_argument(lanes_arg, "lanes", 1, 8));
          if (lanes != 1 && lanes != 4 && lanes != 8)
            throw BadInput("lanes: expected \"auto\", 1, 4 or 8, got " + std::to_string(lanes));
        }
        const bool shared = flag_argument(shared_rail_samples, "shared_rail_samples");  // as --shared-rail-samples
        // As --check, --check-settle and --check-measure (cli/periodic_command.cpp).
        const bool check = flag_argument(check_flag, "check");
        if (!check && (!check_settle.is_none() || !check_measure.is_none()))
          throw BadInput("check_settle/check_measure: only with check=True");
        const double settle_s = check_settle.is_none() ? 20.0 : number_argument(check_settle, "check_settle");
        const double measure_s = check_measure.is_none() ? 5.0 : number_argument(check_measure, "check_measure");
        if (!(settle_s >= 0 && settle_s <= 1e5)) throw BadInput("check_settle: expected a time in [0, 1e5] s, got " + exact(settle_s));
        if (!(measure_s >= 1e-3 && measure_s <= 1e5)) throw BadInput("check_measure: expected a time in [1e-3, 1e5] s, got " + exact(measure_s));
        const CaseOptions o = case_options(self, kw);
        if (!o.geometry.empty()) throw BadInput("geometry: a periodic response is on tangent track (geometry is for run and sweep)");
        periodic::SpeedResponse r;
        std::vector<SteppedSweepLeg> legs;
        {
          py::gil_scoped_release release;
          LoadedCase lc;
          {
            std::lock_guard<std::mutex> lock(load_mutex());
            self.check_unchanged();
            lc = load_case(o);
          }
          std::unique_ptr<periodic::CarPeriodMap> map;
          try {
            map = std::make_unique<periodic::CarPeriodMap>(
                lc.spec, *lc.model, case_metrics_options(lc.spec, *lc.model, AarCase::none, 0.0), lanes, shared);
          } catch (const std::invalid_argument& e) {
            throw BadInput(o.file + ": " + e.what());
          }
          r = periodic::speed_response(*map, so);
          lanes = map->lanes();
          if (check && r.converged)
            legs = periodic::check_sweep(lc.spec, *lc.model, so.first, so.last, so.points, settle_s, measure_s);
        }
        py::dict d = response_dict(r);
        d["lanes"] = lanes;
        if (check) d["check"] = check_dict(r, legs);
        return d;
      },
      py::arg("speeds"), py::arg("points") = 60, py::arg("periods") = 1, py::arg("settle_periods") = 30,
      py::arg("stability_every") = 1, py::arg("shooting") = "newton",
      py::arg("arclength_scale") = "step", py::arg("tangent") = "null-vector", py::arg("differences") = "forward",
      py::arg("lanes") = "auto", py::arg("predictor_periods") = 0, py::arg("block") = 1,
      py::arg("shared_rail_samples") = false, py::arg("check") = false, py::arg("check_settle") = py::none(),
      py::arg("check_measure") = py::none(),
      "The car's periodic responses on periodic track (track='harmonic'), by shooting, continued in speed over "
      "speeds=(FIRST, LAST), as `railcar periodic` (docs/periodic.md): per branch point speed, branch, stable, "
      "roll_p2p_deg, wheel_load_ratio_min, sidebearer_contact_fraction, max_multiplier, perturbation_growth (NaN: not checked), held_memories, stability_speed (where the verdict was judged: stability_every) (arrays) and events; shooting='newton' or 'newton-picard' as --shooting; "
      "periods (k: responses of k input periods), arclength_scale ('step' or 'slope'), tangent ('null-vector' or "
      "'secant') and differences ('forward' or 'central') as --periods, --arclength-scale, --tangent and --differences; "
      "lanes ('auto', 1, 4 or 8, as --lanes: the batches of period integrations in the lane kernel's SIMD lanes, the "
      "same results bit for bit; the result's 'lanes' is the number used, 'lane_steps' and 'batch_steps' the RK4 steps "
      "taken in lanes and the lane-batch steps that took them); predictor_periods (as --predictor-periods: periods "
      "of time integration from each sequential point's predicted orbit before Newton, default 0); block (as --block: "
      "W speeds of the grid shot at once, default 1; the result's 'blocks' and 'block_points' count them); "
      "shared_rail_samples (as --shared-rail-samples: step counts per period rounded up to a multiple of 128 and the "
      "rails of lanes at one step count sampled once, results within rounding, default False); "
      "jumps, peak_speed, peak_roll_p2p_deg. check=True (as --check; check_settle 20 s and check_measure 5 s per speed by "
      "default) adds 'check': the stepped sweep up and down over the same speeds (sweep: direction, speed, roll_p2p_deg, "
      "wheel_load_ratio_min, sidebearer_contact_fraction, status) and the comparison (peaks, compared, "
      "worst_roll_difference, worst_speed). Takes run's keywords (track, track_params, dt, numerics, set, kernel).");
}

}  // namespace railcar::python
