// railcar curving ASSEMBLY.toml --radius R [--cant C] --speeds A:B:S [--out DIR]:
// quasi-static curving on a constant curve (core/analysis/curving.hpp,
// docs/curving.md, docs/cli.md): at each speed the steady state found by the
// static equilibrium solver; per wheelset the lateral position, the angle of
// attack, the net lateral force and the flange contact, per three-piece truck
// the warp angle. --out DIR receives curving.csv (one row per speed and
// wheelset) and warp.csv (one per speed and truck), staged like every output.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "core/analysis/curving.hpp"
#include "core/assembler/wheel_forces.hpp"
#include "core/run/curving_report.hpp"
#include "core/case/analysis_model.hpp"
#include "core/case/case_options.hpp"
#include "core/output/staged_output.hpp"
#include "core/rail/track_geometry.hpp"
#include "core/rail/track_geometry_file.hpp"
#include "core/studies/sweep_runner.hpp"
#include "core/util/exit_codes.hpp"

namespace railcar {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct CurvingCommandOptions {
  std::string file, numerics, speeds, out, friction = "unloaded";
  std::vector<std::string> sets, unsets;
  bool force = false, report = false;
  double radius = 0.0, cant = 0.0, rail_spacing = 1.5, flange_angle = 20.0, max_step = 0.0;
};

int curving_main(const CurvingCommandOptions& o) {
  const std::vector<double> speeds = parse_speeds(o.speeds);                    // BadInput: exit 2
  const CurveStatement c = CurveStatement::of(o.radius, o.cant, o.rail_spacing);  // BadInput: exit 2
  std::unique_ptr<StagedOutput> out;
  AnalysisModel am = load_analysis_model(o.file, o.sets, o.numerics, o.unsets);  // BadInput: exit 2
  if (!o.out.empty()) out = std::make_unique<StagedOutput>(o.out, o.force);      // refused before computing
  const Model& m = am.model;
  require_wheelsets(m, o.file);
  std::printf("railcar curving: %s, %d DOFs (%d independent), radius %g m (%s), cant %g m over %g m (%.4f deg), "
              "balance speed %.4g m/s, %zu speeds %g to %g m/s\n",
              o.file.c_str(), m.nq, m.ni, std::fabs(o.radius), o.radius > 0 ? "to the left" : "to the right", o.cant,
              o.rail_spacing, c.theta * 180.0 / kPi, balance_speed(c.curvature, c.theta, m.gravity), speeds.size(),
              speeds.front(), speeds.back());
  CurvingOptions co;
  co.flange_contact_angle = o.flange_angle * kPi / 180.0;
  co.friction_holds = o.friction == "holding";
  co.equilibrium.max_step = o.max_step;
  std::vector<CurvingPoint> points;
  bool all = true;
  for (double v : speeds) {
    points.push_back(curving_at(m, v, c.curvature, c.theta, co));
    std::fputs(curving_lines(points.back(), c, m.gravity).c_str(), stdout);
    if (o.report) std::fputs(equilibrium_report(m, points.back().equilibrium).c_str(), stdout);
    all = all && points.back().equilibrium.found;
  }
  if (out) {
    out->write("curving.csv", curving_csv(points, c, m.gravity));
    out->write("warp.csv", warp_csv(points));
    if (!out->commit()) return kExitInternal;
    std::printf("wrote %s/{curving,warp}.csv\n", o.out.c_str());
  }
  return all ? kExitCompleted : kExitRunFailed;
}

}  // namespace

void add_curving_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<CurvingCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "curving",
      "quasi-static curving on a constant curve: per wheelset the angle of attack, lateral position, lateral "
      "force and flange contact, per truck the warp angle, at each speed (docs/curving.md)");
  cmd->add_option("assembly", o->file, "the car file (TOML)")->required()->type_name("ASSEMBLY.toml");
  cmd->add_option("--radius", o->radius, "the curve's radius [m], signed: positive to the left, negative to the right")
      ->required()
      ->type_name("R");
  cmd->add_option("--cant", o->cant,
                  "the cant [m]: the outer rail's height over the inner, over --rail-spacing (default 0; negative: "
                  "the inner rail higher)")
      ->type_name("C");
  cmd->add_option("--rail-spacing", o->rail_spacing, "the distance the cant is measured over [m] (default 1.5)")
      ->check(CLI::Range(0.5, 3.0))
      ->type_name("S");
  cmd->add_option("--speeds", o->speeds, "FIRST:LAST:STEP [m/s] (inclusive) or a list A,B,C")
      ->required()
      ->type_name("SPEEDS");
  cmd->add_option("--flange-angle", o->flange_angle,
                  "a wheel's contact is on its flange at or above this contact angle [deg] (default 20; profile "
                  "law only)")
      ->check(CLI::Range(1.0, 89.0))
      ->type_name("DEG");
  cmd->add_option("--friction", o->friction,
                  "unloaded (default): every friction element carries no load (the rule at rest: the trucks warp "
                  "and turn on their elastic elements only); holding: the friction elements hold from the tangent "
                  "track's state up to their breakaway and slide at it beyond (docs/curving.md)")
      ->check(CLI::IsMember({"holding", "unloaded"}))
      ->type_name("MODE");
  cmd->add_option("--max-step", o->max_step,
                  "with --friction holding: no DOF moves by more than this in one Newton step [m or rad] (a trust "
                  "region; default unbounded). 0.002 lets the elastic wheel law's car (hopper_3d_elastic) converge "
                  "on 400 and 291.1 m (docs/curving.md)")
      ->check(CLI::Range(1e-6, 1.0))
      ->type_name("M");
  cmd->add_option("--numerics", o->numerics, "listing or exact (default: [solver] numerics)")
      ->check(CLI::IsMember({"listing", "exact"}));
  cmd->add_option("--set", o->sets, "override a key by dotted path, as for run (repeatable)")->type_name("PATH=VALUE");
  cmd->add_option("--unset", o->unsets, "remove a key by dotted path, as for run (repeatable)")->type_name("PATH");
  cmd->add_option("--out", o->out,
                  "write curving.csv and warp.csv into DIR (replaced whole; an existing DIR only if it is a railcar "
                  "output)")
      ->check(output_folder())
      ->type_name("DIR");
  cmd->add_flag("--report", o->report,
                "also print the solver's whole report at each speed: every DOF (in the frame of the track's tangent "
                "at the car's centre) and every connector's deflection and force");
  cmd->add_flag("--force", o->force, "replace --out DIR even if it is not a railcar output (all it holds is lost)");
  cmd->footer(
      "Examples:\n"
      "  railcar curving assemblies/hopper_3d.toml --radius 291 --cant 0.076 --speeds 5:25:5\n"
      "  railcar curving assemblies/wheelset_free.toml --radius -500 --speeds 10,20 --out curve\n"
      "Exit status: 0 done, 2 bad input, 3 no steady state at some speed (its line says why).\n");
  cmd->callback([o, &action] { action = [o] { return curving_main(*o); }; });
}

}  // namespace railcar
