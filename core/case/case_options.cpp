#include "core/case/case_options.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstdio>

#include "core/case/analysis_model.hpp"
#include "core/util/exit_codes.hpp"
#include "core/output/staged_output.hpp"
#include "core/analysis/rest_start.hpp"
#include "core/analysis/step_stability.hpp"
#include "core/assembler/assembler.hpp"
#include "core/kernel/compiled_kernel.hpp"
#include "core/rail/reference_tracks.hpp"
#include "components/schema/number_format.hpp"
#include "components/schema/solver_schema.hpp"
#include "core/rail/rail_check.hpp"
#include "core/util/exact_number.hpp"
#include "core/plugins/builtin_rail.hpp"
#include "core/rail/track_geometry_file.hpp"
#include "core/run/curved_track.hpp"

namespace railcar {

CLI::Validator number_in(double lo, double hi, const std::string& unit, const std::string& what) {
  const std::string expected = "expected a number in " + range_text(lo, hi, unit) + (what.empty() ? "" : " (" + what + ")");
  return CLI::Validator(
      [lo, hi, expected](std::string& s) -> std::string {
        const std::optional<double> x = read_exact_number(s);
        if (!x || !std::isfinite(*x) || *x < lo || *x > hi) return expected + ", got '" + s + "'";
        return "";
      },
      "NUMBER");
}

CLI::Validator count_in(long lo, long hi) {
  const std::string expected = "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, expected](std::string& s) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long x = std::strtol(s.c_str(), &end, 10);
        if (s.empty() || *end != '\0' || errno == ERANGE || x < lo || x > hi) return expected + ", got '" + s + "'";
        return "";
      },
      "COUNT");
}

CLI::Validator output_folder() {
  return CLI::Validator([](std::string& s) { return output_folder_problem(s); }, "DIR");
}


std::string aar_word(AarCase c) {
  std::string w = to_string(c);
  std::replace(w.begin(), w.end(), ' ', '-');
  return w;
}

namespace {

/// --aar: one of the regimes' words, passed on as the enum's number (CLI11
/// converts enums from numbers); a number itself is not a documented value.
CLI::Validator aar_regime() {
  static const AarCase regimes[] = {AarCase::none, AarCase::twist_and_roll, AarCase::pitch_and_bounce};
  std::string expected;
  for (AarCase c : regimes) expected += (expected.empty() ? "" : ", ") + aar_word(c);
  return CLI::Validator(
      [expected](std::string& s) -> std::string {
        for (AarCase c : regimes)
          if (s == aar_word(c)) {
            s = std::to_string(static_cast<int>(c));
            return "";
          }
        return "expected one of " + expected + ", got '" + s + "'";
      },
      "REGIME");
}

}  // namespace

CLI::Validator solver_bounds(const std::string& key) {
  const ParameterSpec* p = solver_schema().find(key);
  return number_in(p->min, p->max, p->unit, "the bounds of [solver] " + key);
}

void add_case_options(CLI::App& cmd, CaseOptions& o, bool with_speed) {
  // A scalar option given twice: the last one wins (use_railcar_option_defaults, for every command).
  // A list option takes one value per occurrence (repeat it): `--set a=1 car.toml`
  // must not read car.toml as a second override.
  cmd.add_option("assembly", o.file, "the car file (TOML, docs/assembly-format.md)")->required()->type_name("ASSEMBLY.toml");
  if (with_speed)
    cmd.add_option("--speed", o.speed, "forward speed [m/s] (default: [solver] speed)")->check(solver_bounds("speed"))->type_name("M/S");
  cmd.add_option("--duration", o.duration, "simulated time [s] (default: [solver] duration)")->check(solver_bounds("duration"))->type_name("S");
  cmd.add_option("--dt", o.dt, "integration step [s] (default: [solver] step)")->check(solver_bounds("step"))->type_name("S");
  cmd.add_option("--numerics", o.numerics, "listing (the TERM listing's) or exact (default: [solver] numerics)")
      ->check(CLI::IsMember({"listing", "exact"}));
  cmd.add_option("--kernel", o.kernel, "compiled (generated and cached, the default) or generic; same results")
      ->check(CLI::IsMember({"compiled", "generic"}));
  cmd.add_option("--track", o.load.track, "a plugin track generator replacing [rail] (docs/plugins.md)")->type_name("NAME");
  cmd.add_option("--track-param", o.load.track_params, "one of its parameters (repeatable)")->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  cmd.add_option("--unset", o.load.unsets, "remove a key, table or named entry by dotted path, before any --set (repeatable; docs/assembly-format.md)")
      ->type_name("PATH")
      ->allow_extra_args(false);
  cmd.add_option("--set", o.load.sets,
                 "override any key of the assembly by dotted path, validated like the file (repeatable; docs/assembly-format.md)")
      ->type_name("PATH=VALUE")
      ->allow_extra_args(false);
  cmd.add_option("--aar", o.aar, "the AAR Chapter XI regime the verdict in summary.json is for (docs/metrics.md)")
      ->transform(aar_regime())
      ->type_name("none|twist-and-roll|pitch-and-bounce");
  cmd.add_flag("--allow-unstable-step", o.unstable_step,
               "run with a --dt above the RK4 stability estimate of the stiffest element (to study the failure)");
  cmd.add_flag("--allow-long", o.allow_long, "run more than 1e8 steps (duration / step; refused by default as a likely typo)");
  cmd.add_option("--ramp-in", o.ramp_in,
                 "fade the track in over this distance travelled [m] (0: none; default 10 for a start at rest, "
                 "0 from the file's initial state; docs/track-inputs.md)")
      ->check(number_in(0, 1e5, "m", "a ramp-in distance"))
      ->type_name("M");
  cmd.add_option("--settle-time", o.settle_time_s, "the metrics skip t <= this [s] (the start-up transient; default 0.5)")
      ->check(number_in(0, solver_schema().find("duration")->max, "s", "at most the longest [solver] duration"))
      ->type_name("S");
}

void add_geometry_option(CLI::App& cmd, CaseOptions& o) {
  cmd.add_option("--geometry", o.geometry,
                 "run on this track geometry: tangents, spirals and curves as CSV (s_m,curvature_1/m,cant_m) or "
                 "TOML [track.curve] (docs/curving.md); needs lateral wheel/rail laws; runs on the generic kernel")
      ->type_name("FILE");
}

namespace {

/// --geometry's file on the assembled car (docs/curving.md "Dynamic curving"):
/// read (every problem a diagnostic at its line), and refused on a car
/// without lateral wheel/rail laws, which has nothing to steer round a curve.
std::shared_ptr<const TrackGeometry> case_geometry(const CaseOptions& o, const Model& m) {
  Diagnostics diag;
  std::optional<TrackGeometry> g = read_track_geometry(o.geometry, diag);
  if (!diag.ok() || !g) throw DiagnosedInput(diag.text());
  // A run cannot honour the file's rail cant: the profile law builds its contact
  // table at assembly with its own rail_inclination. Refused, not ignored.
  if (g->rail_cant != TrackGeometry{}.rail_cant)
    throw BadInput("--geometry " + o.geometry +
                   ": rail_cant is not applied in a run (the wheel/rail profile law's contact table is built at "
                   "assembly with its own rail_inclination): remove it, or set the law's rail_inclination with --set");
  if (!m.lateral_rail)
    throw BadInput("--geometry " + o.geometry + ": " + o.file +
                   " has no lateral wheel/rail law on an axle (wheel_rail_creep, wheel_rail_profile or wheel_rail_elastic): a run on "
                   "curves needs wheelsets that steer");
  return std::make_shared<const TrackGeometry>(std::move(*g));
}

}  // namespace

LoadedCase load_case(const CaseOptions& o) {
  LoadResult loaded = load_assembly(o.file, o.load);
  if (!loaded.ok()) throw DiagnosedInput(loaded.diagnostics.text());
  LoadedCase c;
  c.spec = std::move(loaded.spec);
  c.source_files = std::move(loaded.source_files);
  // The explicit options win over the file and over --set.
  if (o.speed) c.spec.solver.speed = *o.speed;
  if (o.duration) c.spec.solver.duration = *o.duration;
  if (o.dt) c.spec.solver.step = *o.dt;
  if (!o.numerics.empty()) c.spec.solver.numerics = o.numerics;
  if (c.spec.solver.duration < c.spec.solver.step) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "duration %g s is shorter than one step (%g s): nothing would be computed",
                  c.spec.solver.duration, c.spec.solver.step);
    throw BadInput(buf);
  }
  if (const double steps = c.spec.solver.duration / c.spec.solver.step; steps > kMaxSteps && !o.allow_long) {
    throw BadInput("duration " + exact(c.spec.solver.duration) + " s at step " + exact(c.spec.solver.step) +
                   " s is " + exact(std::floor(steps)) + " steps, more than the limit of " + exact(kMaxSteps) +
                   " (a run of hours to years): check --duration and --dt, or pass --allow-long to run it");
  }
  Diagnostics diag;
  auto model = assemble(c.spec, diag);
  if (model) check_generator_rail(c.spec, *model, diag);  // with the speed and duration of this run
  if (!diag.ok()) throw DiagnosedInput(diag.text());
  resolve_rest_gaps(c.spec, *model);
  // A step RK4 cannot take on this model is bad input (exit 2), named by the
  // element that limits it (core/analysis/step_stability.hpp), unless asked for.
  if (!o.unstable_step) {
    StepStability stability;
    try {
      stability = step_stability(*model);
    } catch (const std::exception& e) {  // a plugin law that throws when probed
      throw BadInput(o.file + ": the stable-step estimate (before the run): " + e.what());
    }
    const std::string why = step_too_large_message(stability, c.spec.solver.step);
    if (!why.empty()) throw BadInput(why + " (--allow-unstable-step runs it anyway)");
  }
  // [solver] start: the file's [initial_state] (TERM's Y0) or the rest position.
  *model = case_model_at_start(c.spec, *model, o.ramp_in);
  c.model = std::make_unique<Model>(std::move(*model));
  c.kernel = "generic";
  // A run on track geometry: the kernel reads the curve's per-axle inputs and
  // body forces from Data (Model::track_geometry), which only the generic kernel does.
  if (!o.geometry.empty()) c.model->track_geometry = case_geometry(o, *c.model);
  else if (o.kernel == "compiled" && attach_compiled_kernel(*c.model)) c.kernel = "compiled";  // warns on fallback
  return c;
}

std::unique_ptr<RailInput> make_case_rail(const AssemblySpec& spec, const Model& m, std::optional<double> ramp_in) {
  try {
    return on_track_geometry(make_rail_input(spec, m, ramp_in), m, spec.solver.speed);
  } catch (const std::exception& e) {
    // A generator's refusal is a diagnostic at its [rail] key (make_generator_rail); any other is a message.
    const std::string what = e.what(), at = spec.rail.generator_pos.file;
    if (!at.empty() && what.rfind(at + ":", 0) == 0) throw DiagnosedInput(what + "\n");
    throw BadInput(what);
  }
}

bool rests_on_track(const AssemblySpec& spec, std::optional<double> ramp_in) {
  return spec.solver.start == "rest" && ramp_in_distance(spec, ramp_in) == 0.0 && !rail_is_level(spec.rail);
}

Model case_model_at_start(const AssemblySpec& spec, const Model& m, std::optional<double> ramp_in) {
  std::vector<double> rail_z;
  if (rests_on_track(spec, ramp_in)) {
    // A rail input of its own: sampling one changes its state (the listing's
    // shape filters advance), and the run's must start untouched.
    const std::unique_ptr<RailInput> rail = make_case_rail(spec, m, ramp_in);
    rail_z.assign(static_cast<size_t>(m.rail_channels), 0.0);
    std::vector<double> rate(rail_z.size(), 0.0);
    try {
      rail->update(0.0, true, rail_z.data(), rate.data());
    } catch (const std::exception& e) {
      throw BadInput(spec.file + ": the rail heights at t = 0 (for the rest on the track): " + e.what());
    }
  }
  try {
    return model_at_start(m, spec.solver.start, rail_z);
  } catch (const std::exception& e) {
    throw BadInput(spec.file + ": [solver] start = \"" + spec.solver.start + "\"" +
                   (rail_z.empty() ? "" : " (on the rail heights at t = 0, --ramp-in 0)") + ": " + e.what());
  }
}

std::string rail_name(const AssemblySpec& spec) {
  std::string name = spec.rail.generator.empty() ? spec.rail.type : "generator " + spec.rail.generator;
  for (const RailOverlaySpec& o : spec.rail.overlays) {
    const auto shape = o.values.words.find("shape");  // the defect plugin's
    name += " + " + o.generator + (shape != o.values.words.end() ? " " + shape->second : "");
  }
  return name;
}

}  // namespace railcar
