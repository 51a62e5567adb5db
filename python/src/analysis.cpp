// Model.equilibrium, Model.modes, Model.frequency_response and Model.curving:
// the analyses of `railcar equilibrium`, `modes`, `frequency-response` and `curving` on the model
// those commands load (core/case/analysis_model.hpp), as Python values, with
// the commands' printed reports alongside. The GIL is released while they compute.
#include <complex>

#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/analysis/frequency_response.hpp"
#include "core/analysis/linearisation_report.hpp"
#include "core/case/analysis_model.hpp"
#include "core/rail/track_geometry.hpp"
#include "core/run/curving_report.hpp"
#include "core/util/exit_codes.hpp"
#include "python/src/arguments.hpp"
#include "python/src/bindings.hpp"
#include "python/src/model.hpp"

namespace py = pybind11;

namespace railcar::python {

namespace {

std::string numerics_word(const py::object& v) {
  if (v.is_none()) return "";
  const std::string w = text_argument(v, "numerics");
  if (w != "listing" && w != "exact") throw BadInput("numerics: expected listing or exact, got '" + w + "'");
  return w;
}

/// amplitude= (modes, frequency_response): None about rest, else X [m] within
/// the bounds of the commands' --amplitude (core/analysis/modes.hpp).
double amplitude_argument(const py::object& v) {
  if (v.is_none()) return 0.0;
  const double x = number_argument(v, "amplitude");
  if (!(x >= kMinAmplitude && x <= kMaxAmplitude))
    throw BadInput("amplitude: expected a number in [1e-06, 0.1] m (the relative displacement amplitude across each "
                   "friction and gap connector)");
  return x;
}

/// friction= and amplitude= exclude each other, as --friction and --amplitude.
void check_friction_or_amplitude(const py::object& friction, double amplitude) {
  if (amplitude > 0.0 && !friction.is_none())
    throw BadInput("friction and amplitude exclude each other: at an amplitude each wedge sticks or slips as its "
                   "describing function says");
}

FrictionLinearisation friction_word(const py::object& v) {
  if (v.is_none()) return FrictionLinearisation::sliding;  // the default
  const std::string f = text_argument(v, "friction");
  if (f == "locked") return FrictionLinearisation::locked;
  if (f == "sliding") return FrictionLinearisation::sliding;
  throw BadInput("friction: expected locked or sliding, got '" + f + "'");
}

AnalysisModel analysis_model(const PyModel& self, const std::string& numerics) {
  std::lock_guard<std::mutex> lock(load_mutex());
  self.check_unchanged();
  return load_analysis_model(self.file(), self.sets(), numerics, {});
}

py::dict equilibrium_dict(const Model& m, const EquilibriumResult& r) {
  py::dict d;
  d["found"] = r.found;
  d["status"] = r.status;
  py::dict q;
  for (size_t k = 0; k < r.q.size() && k < m.dof_names.size(); ++k) q[py::str(m.dof_names[k])] = r.q[k];
  d["q"] = q;
  d["iterations"] = r.iterations;
  d["residual"] = r.residual;
  d["total_weight"] = r.total_weight;
  py::list connectors;
  for (const ConnectorRest& c : r.connectors) {
    py::dict e;
    e["name"] = c.name;
    e["type"] = c.type;
    e["row"] = c.row;
    e["deflection"] = c.deflection;
    e["force"] = c.force;
    e["clearance"] = c.clearance;
    e["gap_element"] = c.gap_element;
    e["in_contact"] = c.in_contact;
    connectors.append(e);
  }
  d["connectors"] = connectors;
  py::list held;
  for (const HeldElement& h : r.held) {
    py::dict e;
    e["clearance_element"] = h.clearance_element;
    e["sliders"] = h.sliders;
    e["edge"] = h.edge;
    e["friction_force"] = h.friction_force;
    e["capacity"] = h.capacity;
    held.append(e);
  }
  d["held"] = held;
  d["report"] = equilibrium_report(m, r);
  return d;
}

py::list modes_list(const std::vector<Mode>& modes) {
  py::list l;
  for (const Mode& md : modes) {
    py::dict e;
    e["eigenvalue"] = md.eigenvalue;
    e["oscillatory"] = md.oscillatory;
    e["frequency"] = md.frequency;
    e["damped_frequency"] = md.damped_frequency;
    e["damping_ratio"] = md.damping_ratio;
    e["name"] = md.name;
    py::list dom;
    for (const DofShare& s : md.dominant) dom.append(py::make_tuple(s.dof, s.fraction));
    e["dominant"] = dom;
    e["shape"] = Eigen::VectorXcd(md.shape);
    l.append(e);
  }
  return l;
}

py::array_t<std::complex<double>> complex_array(const std::vector<std::complex<double>>& v) {
  return py::array_t<std::complex<double>>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::dict curving_dict(const CurvingPoint& p, const CurveStatement& c, double g) {
  py::dict d;
  d["speed"] = p.speed;
  d["cant_deficiency"] = c.deficiency(p.speed, g);
  d["uncompensated_acceleration"] = c.unbalanced(p);
  d["found"] = p.equilibrium.found;
  d["status"] = p.equilibrium.status;
  py::list wheelsets;
  for (const WheelsetCurving& w : p.wheelsets) {
    py::dict e;
    e["law"] = w.law;
    e["body"] = w.body;
    e["x"] = w.x;
    e["lateral"] = w.lateral;
    e["yaw_from_radial"] = w.yaw_from_radial;
    e["angle_of_attack"] = w.angle_of_attack;
    e["lateral_force"] = w.lateral_force;
    e["yaw_moment"] = w.yaw_moment;
    // Each wheel's values as (left, right).
    auto pair = [](double l, double r) { return py::make_tuple(l, r); };
    e["contact_angle"] = pair(w.contact_angle[0], w.contact_angle[1]);
    e["L"] = pair(w.wheel_lateral[0], w.wheel_lateral[1]);
    e["V"] = pair(w.wheel_vertical[0], w.wheel_vertical[1]);
    e["L/V"] = pair(wheel_l_over_v(w, 0), wheel_l_over_v(w, 1));
    e["nadal"] = pair(wheel_nadal_limit(w, 0), wheel_nadal_limit(w, 1));
    e["flange_contact"] = flange_word(w);
    e["wheel_climb"] = wheel_climb_word(w);
    wheelsets.append(e);
  }
  d["wheelsets"] = wheelsets;
  py::list trucks;
  for (const TruckCurving& t : p.trucks) {
    py::dict e;
    e["bolster"] = t.bolster;
    e["warp"] = t.warp;
    e["warp_rows"] = t.warp_rows;
    e["warp_rows_sliding"] = t.warp_sliding;
    trucks.append(e);
  }
  d["trucks"] = trucks;
  return d;
}

}  // namespace

void bind_analysis(py::class_<PyModel>& c) {
  c.def(
       "equilibrium",
       [](const PyModel& self, const py::object& numerics) {
         const std::string n = numerics_word(numerics);
         AnalysisModel am;
         EquilibriumResult r;
         {
           py::gil_scoped_release release;
           am = analysis_model(self, n);
           r = static_equilibrium(am.model);
         }
         return equilibrium_dict(am.model, r);
       },
       py::kw_only(), py::arg("numerics") = py::none(),
       "The static equilibrium on level track (`railcar equilibrium`): found, status, q (DOF -> rest position), "
       "iterations, residual, total_weight, connectors, held, report (the command's text).")
      .def(
          "modes",
          [](const PyModel& self, const py::object& friction, const py::object& damping, const py::object& numerics,
             const py::object& amplitude) {
            ModalOptions o;
            o.amplitude = amplitude_argument(amplitude);
            check_friction_or_amplitude(friction, o.amplitude);
            o.friction = friction_word(friction);
            o.damping = flag_argument(damping, "damping");
            const std::string n = numerics_word(numerics);
            AnalysisModel am;
            ModalResult r;
            {
              py::gil_scoped_release release;
              am = analysis_model(self, n);
              r = modal_analysis(am.model, o);
            }
            py::dict d;
            d["equilibrium"] = equilibrium_dict(am.model, r.equilibrium);
            d["modes"] = modes_list(r.modes);
            d["dofs"] = r.linear.dof_names;
            d["M"] = r.linear.M;
            d["C"] = r.linear.C;
            d["K"] = r.linear.K;
            d["notes"] = r.linear.notes;
            d["linearisation"] = linearisation_header(am.model, o);
            d["report"] = r.equilibrium.found ? modes_report(r) : std::string();
            return d;
          },
          py::kw_only(), py::arg("friction") = py::none(), py::arg("damping") = true, py::arg("numerics") = py::none(),
          py::arg("amplitude") = py::none(),
          "The linear modes about rest (`railcar modes`; friction 'sliding' (the default) or 'locked', damping=False "
          "for --undamped; amplitude=X [m] as --amplitude: friction and gaps by their describing functions at X, "
          "excluding friction=): equilibrium, modes (frequency [Hz], damping_ratio, name, dominant, shape, ...), dofs, "
          "M, C, K, notes, linearisation and report (the command's text).")
      .def(
          "frequency_response",
          [](const PyModel& self, const py::object& frequencies, const py::object& from_arg, const py::object& to_arg,
             const py::object& points_arg, const py::object& speed, const py::object& input_arg, const py::object& friction,
             const py::object& numerics, const py::object& amplitude) {
            ModalOptions o;
            o.amplitude = amplitude_argument(amplitude);
            check_friction_or_amplitude(friction, o.amplitude);
            o.friction = friction_word(friction);
            const std::string n = numerics_word(numerics);
            const std::string input = text_argument(input_arg, "input");
            if (input != "travelling" && input != "common")
              throw BadInput("input: expected travelling or common, got '" + input + "'");
            std::vector<double> f;
            if (!frequencies.is_none()) {
              f = numbers_argument(frequencies, "frequencies");
            } else {
              const double from_hz = number_argument(from_arg, "from_hz"), to_hz = number_argument(to_arg, "to_hz");
              const long long points = whole_argument(points_arg, "points", 2, 100000);  // as --points
              if (!(from_hz > 0) || !(to_hz > from_hz)) throw BadInput("to_hz must be above from_hz, both positive");
              f = log_spaced_frequencies(from_hz, to_hz, static_cast<int>(points));
            }
            double v = 0.0;
            if (!speed.is_none()) {
              v = number_argument(speed, "speed");
              if (!(v >= 1e-6 && v <= 200.0))
                throw BadInput("speed: expected a number in [1e-06, 200] m/s (the bounds of [solver] speed)");
            }
            AnalysisModel am;
            FrequencyResponseTable t;
            {
              py::gil_scoped_release release;
              am = analysis_model(self, n);
              TrackInput in;
              in.travelling = input == "travelling";
              in.speed = v > 0.0 ? v : am.spec.solver.speed;
              t = frequency_response_table(am.model, f, o, "carbody.roll", "carbody.vertical", in);
            }
            py::dict d;
            d["equilibrium"] = equilibrium_dict(am.model, t.modal.equilibrium);
            d["frequency"] = py::array_t<double>(static_cast<py::ssize_t>(t.frequency.size()), t.frequency.data());
            d["roll_per_crosslevel"] = complex_array(t.roll_per_crosslevel);
            d["bounce_per_vertical"] = complex_array(t.bounce_per_vertical);
            d["roll_per_staggered"] = complex_array(t.roll_per_staggered);
            d["speed"] = t.input.speed;
            d["rail_length"] = t.input.rail_length;
            d["roll_frequency"] = t.roll_frequency;
            d["rock_and_roll_speed"] = t.rock_and_roll_speed;
            d["response_rock_and_roll_speed"] = t.response_rock_and_roll_speed;
            d["response_peak_at_grid_end"] = t.response_peak_at_grid_end;
            d["linearisation"] = linearisation_header(am.model, o);
            d["report"] = t.modal.equilibrium.found ? frequency_response_report(am.model, t) : std::string();
            return d;
          },
          py::kw_only(), py::arg("frequencies") = py::none(), py::arg("from_hz") = 0.2, py::arg("to_hz") = 10.0,
          py::arg("points") = 60, py::arg("speed") = py::none(), py::arg("input") = "travelling",
          py::arg("friction") = py::none(), py::arg("numerics") = py::none(), py::arg("amplitude") = py::none(),
          "The carbody's response to rail inputs (`railcar frequency-response`; friction and amplitude as in "
          "modes): frequency [Hz] (given, or "
          "from_hz..to_hz log-spaced as the command), roll_per_crosslevel [rad/m], bounce_per_vertical [m/m], "
          "roll_per_staggered (complex NumPy arrays), the rock-and-roll speeds, equilibrium and report.")
      .def(
          "curving",
          [](const PyModel& self, const py::object& radius_arg, const py::object& speeds_arg, const py::object& cant_arg,
             const py::object& spacing_arg, const py::object& flange_arg, const py::object& friction_arg,
             const py::object& numerics) {
            const double radius = number_argument(radius_arg, "radius"), cant = number_argument(cant_arg, "cant");
            const double spacing = number_argument(spacing_arg, "rail_spacing");
            const double flange = number_argument(flange_arg, "flange_angle");
            if (!(spacing >= 0.5 && spacing <= 3.0))  // as --rail-spacing
              throw BadInput("rail_spacing: expected a number in [0.5, 3] m");
            if (!(flange >= 1.0 && flange <= 89.0))  // as --flange-angle
              throw BadInput("flange_angle: expected a number in [1, 89] degrees");
            const std::string friction = text_argument(friction_arg, "friction");
            if (friction != "holding" && friction != "unloaded")
              throw BadInput("friction: expected holding or unloaded, got '" + friction + "'");
            const std::vector<double> speeds = numbers_argument(speeds_arg, "speeds");
            if (speeds.empty()) throw BadInput("speeds: no speed given");
            for (double v : speeds)
              if (!(v >= 1e-6 && v <= 200.0))
                throw BadInput("speeds: expected numbers in [1e-06, 200] m/s (the bounds of [solver] speed)");
            const CurveStatement c = CurveStatement::of(radius, cant, spacing, "");
            const std::string n = numerics_word(numerics);
            CurvingOptions o;
            o.flange_contact_angle = flange * 3.14159265358979323846 / 180.0;
            o.friction_holds = friction == "holding";
            AnalysisModel am;
            std::vector<CurvingPoint> points;
            {
              py::gil_scoped_release release;
              am = analysis_model(self, n);
              require_wheelsets(am.model, self.file());
              for (double v : speeds) points.push_back(curving_at(am.model, v, c.curvature, c.theta, o));
            }
            py::dict d;
            d["radius"] = radius;
            d["cant"] = cant;
            d["balance_speed"] = balance_speed(c.curvature, c.theta, am.model.gravity);
            py::list l;
            std::string report;
            for (const CurvingPoint& p : points) {
              l.append(curving_dict(p, c, am.model.gravity));
              report += curving_lines(p, c, am.model.gravity);
            }
            d["points"] = l;
            d["report"] = report;
            return d;
          },
          py::kw_only(), py::arg("radius"), py::arg("speeds"), py::arg("cant") = 0.0, py::arg("rail_spacing") = 1.5,
          py::arg("flange_angle") = 20.0, py::arg("friction") = "unloaded", py::arg("numerics") = py::none(),
          "Quasi-static curving on a constant curve (`railcar curving`; radius [m] signed, + left; cant [m] raising "
          "the outer rail; speeds [m/s]; friction 'unloaded' (the default) or 'holding'): radius, cant, "
          "balance_speed, points (per speed: speed, cant_deficiency, uncompensated_acceleration, found, status, "
          "wheelsets (law, x, lateral, angle_of_attack, lateral_force, L, V, L/V, nadal, flange_contact, ... each "
          "wheel as (left, right)), trucks (bolster, warp, warp_rows_sliding)) and report (the command's lines).");
}

}  // namespace railcar::python
