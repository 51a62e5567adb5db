// railcar stability ASSEMBLY.toml --speeds A:B:S [--out DIR]: linear hunting
// stability on tangent track against speed (core/analysis/stability.hpp,
// docs/lateral.md "Stability analysis", docs/cli.md): the least-damped mode per
// speed, the linear critical speed where its damping ratio crosses zero, and
// the mode there (frequency, kinematic wavelength, shape). --out DIR receives
// stability.csv (per speed), eigenvalues.csv (every mode at every speed) and
// critical.csv, staged like every output (core/output/staged_output.hpp).
// --friction and --amplitude are modes' (cli/analysis_options.hpp): about the
// centred run's rest by default, or every friction and gap connector by its
// describing function at X (docs/model.md, "Amplitude-dependent linearisation").
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/analysis_options.hpp"
#include "core/analysis/rest_start.hpp"
#include "core/analysis/stability.hpp"
#include "core/run/nonlinear_critical_speed.hpp"
#include "core/case/analysis_model.hpp"
#include "core/case/case_options.hpp"
#include "cli/commands.hpp"
#include "core/util/exit_codes.hpp"
#include "core/analysis/linearisation_report.hpp"
#include "core/output/staged_output.hpp"
#include "core/studies/sweep_runner.hpp"
#include "core/output/csv_header.hpp"

namespace railcar {

namespace {

constexpr double kRadToDeg = 57.295779513082320876798154814105;

struct StabilityCommandOptions {
  std::string file, numerics, friction, speeds, out;
  std::vector<std::string> sets, unsets;
  bool force = false;
  double nonlinear = 0.0;  // > 0: the disturbance of the nonlinear runs [m or rad]
  std::string dof;         // the disturbed DOF (default: the first lateral translation)
  double run_duration = 8.0;
  double ramp_down = 0.0;  // > 0: the ramp-down method at this deceleration [m/s per s]
  double amplitude = 0.0;  // > 0: --amplitude X, the describing functions at X; 0: linear about rest
};

std::string number(double v) {
  if (!std::isfinite(v)) return "nan";
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

/// A text field of a CSV row (mode names hold commas: "wheelset lateral, in phase").
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

const Mode* least(const StabilityPoint& p) {
  return p.least_damped < 0 ? nullptr : &p.modes[static_cast<size_t>(p.least_damped)];
}

std::string stability_csv(const StabilityResult& r) {
  std::ostringstream o;
  o << csv_header("speed", "m/s") << "," << csv_header("least_damped.damping_ratio", "1") << ","
    << csv_header("least_damped.frequency", "Hz") << "," << csv_header("least_damped.real", "1/s") << ","
    << csv_header("least_damped.wavelength", "m") << ",least_damped.name\n";
  for (const StabilityPoint& p : r.points) {
    const Mode* m = least(p);
    o << number(p.speed) << "," << number(m ? m->damping_ratio : NAN) << "," << number(m ? m->damped_frequency : NAN)
      << "," << number(m ? m->eigenvalue.real() : NAN) << ","
      << number(m && m->damped_frequency > 0 ? p.speed / m->damped_frequency : NAN) << "," << quoted(m ? m->name : "")
      << "\n";
  }
  return o.str();
}

std::string eigenvalues_csv(const StabilityResult& r) {
  std::ostringstream o;
  o << csv_header("speed", "m/s") << "," << csv_header("mode", "1") << "," << csv_header("real", "1/s") << ","
    << csv_header("imag", "1/s") << "," << csv_header("frequency", "Hz") << "," << csv_header("damping_ratio", "1")
    << ",name\n";
  for (const StabilityPoint& p : r.points)
    for (size_t k = 0; k < p.modes.size(); ++k) {
      const Mode& m = p.modes[k];
      o << number(p.speed) << "," << k + 1 << "," << number(m.eigenvalue.real()) << "," << number(m.eigenvalue.imag())
        << "," << number(m.damped_frequency) << "," << number(m.damping_ratio) << "," << quoted(m.name) << "\n";
    }
  return o.str();
}

/// The critical speed (a row of NaN if there is none) and the mode's shape, one row per DOF.
std::string critical_csv(const StabilityResult& r) {
  const CriticalSpeed& c = r.critical;
  const bool found = c.kind == CriticalSpeed::Kind::found;
  std::ostringstream o;
  o << csv_header("critical_speed", "m/s") << "," << csv_header("frequency", "Hz") << ","
    << csv_header("wavelength", "m") << ",dof," << csv_header("amplitude", "1") << ","
    << csv_header("phase", "deg") << "\n";
  for (size_t j = 0; j < r.dof_names.size(); ++j) {
    const std::complex<double> a = found ? c.mode.shape[static_cast<Eigen::Index>(j)] : std::complex<double>(NAN, NAN);
    o << number(found ? c.speed : NAN) << "," << number(found ? c.mode.damped_frequency : NAN) << ","
      << number(found ? c.wavelength : NAN) << "," << quoted(r.dof_names[j]) << "," << number(std::abs(a)) << ","
      << number(std::abs(a) > 0 ? std::arg(a) * kRadToDeg : NAN) << "\n";
  }
  return o.str();
}

/// The bifurcation diagram (one disturbed run per scan speed) and the bisection's runs.
std::string nonlinear_csv(const std::vector<DisturbedRun>& runs) {
  std::ostringstream o;
  o << csv_header("speed", "m/s") << "," << csv_header("amplitude_second_quarter", "m") << ","
    << csv_header("amplitude_third_quarter", "m") << "," << csv_header("amplitude_last_quarter", "m") << ","
    << csv_header("growth", "1") << "," << csv_header("asymptote", "m") << ",verdict,onset,failed\n";
  for (const DisturbedRun& r : runs)
    o << number(r.speed) << "," << number(r.amplitude_start) << "," << number(r.amplitude_mid) << ","
      << number(r.amplitude_end) << "," << number(r.growth) << "," << number(r.asymptote) << ","
      << verdict_name(r.verdict) << "," << (r.grows() ? 1 : 0) << "," << (r.failed ? 1 : 0) << "\n";
  return o.str();
}

/// The ramp-down's segments: the speed falling, the amplitude over each segment.
std::string ramp_csv(const RampDown& r) {
  std::ostringstream o;
  o << csv_header("time", "s") << "," << csv_header("speed", "m/s") << "," << csv_header("amplitude", "m") << "\n";
  for (const RampSegment& g : r.segments)
    o << number(g.time) << "," << number(g.speed) << "," << number(g.amplitude) << "\n";
  return o.str();
}

/// --ramp-down: from the scan's last speed down to its first (core/run/nonlinear_critical_speed.hpp).
std::string ramp_report(const Model& m, const std::vector<double>& speeds, const DisturbedRunOptions& d, double decel,
                        RampDown& r) {
  RampDownOptions ro;
  ro.v_start = speeds.back();
  ro.v_end = speeds.front();
  ro.decel = decel;
  ro.settle = d.duration;
  r = ramp_down(m, d, ro);
  std::ostringstream o;
  char line[512];
  std::snprintf(line, sizeof line,
                "ramp-down: %s disturbed by %g at %g m/s, %g s there, then the speed falling %g m/s per s in steps "
                "of %g m/s every %g s to %g m/s\n",
                d.dof.c_str(), d.disturbance, ro.v_start, ro.settle, decel, decel * ro.segment, ro.segment, ro.v_end);
  o << line;
  switch (r.kind) {
    case RampDown::Kind::found:
      std::snprintf(line, sizeof line,
                    "ramp-down critical speed: %.6g m/s (%.5g km/h): the limit cycle (amplitude %.4g at %g m/s) dies "
                    "under %g of it at %.6g m/s\n",
                    r.speed, 3.6 * r.speed, r.hunting_amplitude, ro.v_start, ro.death_fraction, r.segments.back().speed);
      break;
    case RampDown::Kind::no_hunting_at_start:
      std::snprintf(line, sizeof line,
                    "ramp-down critical speed: none: the disturbance decays at %g m/s (growth %.4g), no hunting state "
                    "to ramp down from\n",
                    ro.v_start, r.settle.growth);
      break;
    case RampDown::Kind::hunts_to_end:
      std::snprintf(line, sizeof line, "ramp-down critical speed: below the scan (still hunting at %g m/s)\n", ro.v_end);
      break;
    case RampDown::Kind::failed:
      std::snprintf(line, sizeof line, "ramp-down critical speed: none: the run failed (%s)\n", r.reason.c_str());
      break;
  }
  o << line;
  return o.str();
}

/// The first DOF of kind translation along y (a wheelset's lateral on the shipped lateral cars).
std::string first_lateral_dof(const Model& m) {
  for (int k = 0; k < m.nq; ++k)
    if (m.dof_kinds[static_cast<size_t>(k)] == DofKind::translation(Axis::y)) return m.dof_names[static_cast<size_t>(k)];
  return "";
}

/// The verdict of the run at speed v (the bisection's bracket ends are runs of it).
DisturbanceVerdict verdict_at(const std::vector<DisturbedRun>& runs, double v) {
  for (const DisturbedRun& r : runs)
    if (r.speed == v) return r.verdict;
  return DisturbanceVerdict::grows;
}

/// --nonlinear: a disturbed run at every scan speed, then bisection between the
/// first decaying and growing neighbours (core/run/nonlinear_critical_speed.hpp).
std::string nonlinear_report(const Model& m, const std::vector<double>& speeds, const DisturbedRunOptions& d,
                             std::vector<DisturbedRun>& diagram, std::vector<DisturbedRun>& bisection) {
  std::ostringstream o;
  char line[512];
  diagram = bifurcation_diagram(m, speeds, d);
  std::snprintf(line, sizeof line,
                "nonlinear: %s disturbed by %g, runs of %g s at dt = %g s; amplitude over the second, third and last "
                "quarters; it dies out below %g x the disturbance (docs/lateral.md)\n",
                d.dof.c_str(), d.disturbance, d.duration, d.step, kDiedOutFraction);
  o << line << "  speed [m/s]  amplitude (2nd q.)  amplitude (3rd q.)  amplitude (last q.)  growth   asymptote  verdict\n";
  for (const DisturbedRun& r : diagram) {
    std::snprintf(line, sizeof line, "  %11.4g  %18.4g  %18.4g  %19.4g  %6.4g  %10.4g  %s%s\n", r.speed,
                  r.amplitude_start, r.amplitude_mid, r.amplitude_end, r.growth, r.asymptote, verdict_name(r.verdict),
                  r.failed ? "  (ran away)" : "");
    o << line;
    if (r.failed && !r.reason.empty()) o << "               " << r.reason << "\n";
  }
  size_t k = 0;
  while (k < diagram.size() && !diagram[k].grows()) ++k;
  if (k == 0) {
    o << "nonlinear critical speed: below the scan (the disturbance does not die out at the first speed)\n";
  } else if (k == diagram.size()) {
    o << "nonlinear critical speed: above the scan (the disturbance dies out at every speed)\n";
  } else {
    const NonlinearCriticalSpeed c = nonlinear_critical_speed(m, diagram[k - 1].speed, diagram[k].speed, d);
    bisection.assign(c.runs.begin() + 2, c.runs.end());
    std::snprintf(line, sizeof line,
                  "nonlinear critical speed: %.6g m/s (%.5g km/h) for this disturbance: it decays at %.6g and %s "
                  "at %.6g m/s\n",
                  c.speed, 3.6 * c.speed, c.below, verdict_name(verdict_at(c.runs, c.above)), c.above);
    o << line;
  }
  return o.str();
}

std::string report(const StabilityResult& r) {
  std::ostringstream o;
  char line[512];
  o << "  speed [m/s]  least-damped mode: zeta   f [Hz]   V/f [m]  name\n";
  for (const StabilityPoint& p : r.points) {
    const Mode* m = least(p);
    if (m)
      std::snprintf(line, sizeof line, "  %11.4g  %24.5f  %7.4f  %8.3f  %s\n", p.speed, m->damping_ratio,
                    m->damped_frequency, m->damped_frequency > 0 ? p.speed / m->damped_frequency : NAN, m->name.c_str());
    else
      std::snprintf(line, sizeof line, "  %11.4g  no oscillatory mode\n", p.speed);
    o << line;
  }
  const CriticalSpeed& c = r.critical;
  switch (c.kind) {
    case CriticalSpeed::Kind::found: {
      std::snprintf(line, sizeof line,
                    "linear critical speed: %.6g m/s (%.5g km/h): the least-damped mode's damping ratio crosses zero "
                    "between %.6g and %.6g m/s (bisected %d times)\n",
                    c.speed, 3.6 * c.speed, c.below, c.above, c.bisections);
      o << line;
      std::snprintf(line, sizeof line, "  mode: %s, f = %.5g Hz, kinematic wavelength V / f = %.5g m\n",
                    c.mode.name.c_str(), c.mode.damped_frequency, c.wavelength);
      o << line << "  shape (largest entry 1):\n";
      for (size_t j = 0; j < r.dof_names.size(); ++j) {
        const std::complex<double> a = c.mode.shape[static_cast<Eigen::Index>(j)];
        if (std::abs(a) < 1e-6) continue;
        std::snprintf(line, sizeof line, "    %-32s %10.4g  %+8.2f deg\n", r.dof_names[j].c_str(), std::abs(a),
                      std::arg(a) * kRadToDeg);
        o << line;
      }
      break;
    }
    case CriticalSpeed::Kind::stable_throughout:
      o << "linear critical speed: above the scan (every oscillatory mode damped at every speed)\n";
      break;
    case CriticalSpeed::Kind::unstable_throughout:
      std::snprintf(line, sizeof line,
                    "linear critical speed: below the scan (the least-damped mode, %s, is unstable at %.6g m/s)\n",
                    c.mode.name.c_str(), r.points.front().speed);
      o << line;
      break;
    case CriticalSpeed::Kind::no_oscillatory_mode:
      o << "linear critical speed: none (no oscillatory mode)\n";
      break;
  }
  return o.str();
}

int stability_main(const StabilityCommandOptions& o) {
  const std::vector<double> speeds = parse_speeds(o.speeds);  // BadInput: exit 2
  for (size_t k = 1; k < speeds.size(); ++k)
    if (!(speeds[k] > speeds[k - 1]))
      throw BadInput("--speeds: expected ascending speeds (the critical speed is the first crossing), got '" +
                     o.speeds + "'");
  std::unique_ptr<StagedOutput> out;
  AnalysisModel am = load_analysis_model(o.file, o.sets, o.numerics, o.unsets);  // BadInput: exit 2
  if (!o.out.empty()) out = std::make_unique<StagedOutput>(o.out, o.force);  // refused before computing
  StabilityOptions so;
  if (o.friction == "locked") so.modal.friction = FrictionLinearisation::locked;
  so.modal.amplitude = o.amplitude;  // 0 (the default): linear about the centred run's rest
  const Model& m = am.model;
  std::printf("railcar stability: %s, %d DOFs (%d independent), %s numerics, %zu speeds %g to %g m/s\n",
              o.file.c_str(), m.nq, m.ni, m.numerics == Numerics::listing ? "listing" : "exact", speeds.size(),
              speeds.front(), speeds.back());
  const StabilityResult r = stability_scan(m, speeds, so);
  std::printf("static equilibrium (the centred run): %s\n", r.equilibrium.status.c_str());
  if (!r.equilibrium.found) return kExitRunFailed;
  std::fputs(linearisation_header(m, so.modal).c_str(), stdout);
  // What the figures are linear about, named as modes names it (linearised_about).
  ModalResult about;
  about.equilibrium = r.equilibrium;
  about.linear.amplitude = so.modal.amplitude;
  std::fputs(linearisation_point(m, about).c_str(), stdout);
  for (const auto& n : r.notes) std::printf("  note: %s\n", n.c_str());
  if (so.modal.amplitude > 0.0)
    std::printf("stability (describing functions at X = %.4g m):\n", so.modal.amplitude);
  else
    std::printf("stability (friction %s):\n", so.modal.friction == FrictionLinearisation::locked ? "locked" : "sliding");
  std::fputs(report(r).c_str(), stdout);
  std::vector<DisturbedRun> diagram, bisection;
  RampDown ramp;
  if (o.ramp_down > 0.0 && !(o.nonlinear > 0.0)) throw BadInput("--ramp-down: needs --nonlinear X (the disturbance)");
  if (o.ramp_down > 0.0 && speeds.size() < 2)
    throw BadInput("--ramp-down: needs at least two --speeds (it ramps from the last down to the first)");
  if (o.nonlinear > 0.0) {
    DisturbedRunOptions d;
    d.dof = o.dof.empty() ? first_lateral_dof(m) : o.dof;
    if (d.dof.empty()) throw BadInput("--nonlinear: the car has no lateral DOF to disturb; name one with --dof");
    if (m.dof(d.dof) < 0) throw BadInput("--dof: no DOF '" + d.dof + "' in " + o.file);
    d.disturbance = o.nonlinear;
    d.step = am.spec.solver.step;
    d.duration = o.run_duration;
    // The disturbed runs start from the centred run the linear scan is about
    // (the static equilibrium, with its friction memories), not from the
    // assembly's [initial_state]: a car that is not at rest would otherwise
    // settle onto its springs while it is being disturbed.
    const Model at_rest = model_at_start(m, "rest");
    std::fputs(nonlinear_report(at_rest, speeds, d, diagram, bisection).c_str(), stdout);
    if (o.ramp_down > 0.0) std::fputs(ramp_report(at_rest, speeds, d, o.ramp_down, ramp).c_str(), stdout);
  }
  if (out) {
    out->write("stability.csv", stability_csv(r));
    out->write("eigenvalues.csv", eigenvalues_csv(r));
    out->write("critical.csv", critical_csv(r));
    if (o.nonlinear > 0.0) {
      out->write("bifurcation.csv", nonlinear_csv(diagram));
      out->write("nonlinear_bisection.csv", nonlinear_csv(bisection));
    }
    if (o.ramp_down > 0.0) out->write("ramp_down.csv", ramp_csv(ramp));
    if (!out->commit()) return kExitInternal;
    std::printf("wrote %s/{stability,eigenvalues,critical%s%s}.csv\n", o.out.c_str(),
                o.nonlinear > 0.0 ? ",bifurcation,nonlinear_bisection" : "", o.ramp_down > 0.0 ? ",ramp_down" : "");
  }
  return kExitCompleted;
}

}  // namespace

void add_stability_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<StabilityCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "stability",
      "linear hunting stability on tangent track: eigenvalues against speed and the linear critical speed "
      "(docs/lateral.md)");
  // The car, its overrides, --friction and --amplitude: the linear-analysis
  // subcommands' one option table (cli/analysis_options.hpp), as for modes.
  add_car_options(cmd, o->file, o->numerics, o->sets, o->unsets);
  cmd->add_option("--speeds", o->speeds, "FIRST:LAST:STEP [m/s] (inclusive) or a list A,B,C, ascending")
      ->required()
      ->type_name("SPEEDS");
  CLI::Option* friction = add_friction_option(cmd, o->friction);
  add_amplitude_option(cmd, o->amplitude, friction);
  cmd->add_option("--out", o->out,
                  "write stability.csv, eigenvalues.csv and critical.csv into DIR (replaced whole; an existing DIR "
                  "only if it is a railcar output)")
      ->check(output_folder())
      ->type_name("DIR");
  cmd->add_flag("--force", o->force, "replace --out DIR even if it is not a railcar output (all it holds is lost)");
  cmd->add_option("--nonlinear", o->nonlinear,
                  "also the nonlinear critical speed: a run disturbed by X [m or rad] at every speed (the "
                  "bifurcation diagram, bifurcation.csv), then bisection between the last speed where it dies out and "
                  "the first where it does not (grows or settles on a limit cycle; docs/lateral.md)")
      ->check(CLI::Range(1e-6, 0.1))
      ->type_name("X");
  cmd->add_option("--dof", o->dof, "the DOF --nonlinear disturbs and measures (default: the first lateral translation)")
      ->type_name("BODY.DOF");
  cmd->add_option("--run-duration", o->run_duration, "each --nonlinear run's simulated time [s] (default 8)")
      ->check(CLI::Range(0.1, 600.0))
      ->type_name("S");
  cmd->add_option("--ramp-down", o->ramp_down,
                  "with --nonlinear: also the ramp-down method: hunting at the last speed, then the speed falling "
                  "RATE [m/s per s] to the first; the speed where the limit cycle dies (ramp_down.csv)")
      ->check(CLI::Range(1e-3, 100.0))
      ->type_name("RATE");
  cmd->footer(
      "Examples:\n"
      "  railcar stability assemblies/wheelset_sprung.toml --speeds 5:80:2.5\n"
      "  railcar stability assemblies/wheelset_sprung.toml --speeds 10,20,40 --set "
      "connector.creep.conicity=0.2 --out hunt\n"
      "  railcar plot hunt\n"
      "  railcar stability assemblies/hopper_3d_empty_worn.toml --speeds 5:80:5 --amplitude 0.003\n"
      "Exit status: 0 done, 2 bad input, 3 no static equilibrium (the status line says why).\n");
  cmd->callback([o, &action] { action = [o] { return stability_main(*o); }; });
}

}  // namespace railcar
