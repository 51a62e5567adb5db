// railcar run ASSEMBLY.toml [options]: one simulation (docs/cli.md). Writes
// DIR/ymax.csv, DIR/history.csv and DIR/summary.json through a staging folder
// (core/output/staged_output.hpp) and prints the short human summary.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>

#include "core/case/case_options.hpp"
#include "core/case/case_result.hpp"
#include "core/case/case_run.hpp"
#include "cli/commands.hpp"
#include "core/util/exit_codes.hpp"
#include "core/case/run_record.hpp"
#include "core/output/staged_output.hpp"
#include "core/util/stop_signals.hpp"
#include "core/rail/reference_tracks.hpp"

namespace railcar {

namespace {

struct RunOptions {
  CaseOptions c;
  std::string out;
  int every = 100;
  std::vector<std::string> channels;
  bool quiet = false, force = false;
};

/// A number of the result document (NaN where it holds null or nothing).
double number(const Json& object, const std::string& key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_number() ? it->get<double>() : std::numeric_limits<double>::quiet_NaN();
}

std::string text(const Json& object, const std::string& key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_string() ? it->get<std::string>() : std::string();
}

/// The short human summary (docs/cli.md), a view of the summary document
/// (core/case/case_result.hpp): run conditions; the metrics over t > settle
/// time (each carbody's roll, bounce about rest and relative to the rail, and
/// pitch; the ride indices; the wheel loads over each wheel's own static load),
/// the listing's signed YMAX of the first carbody over every step, wall time,
/// the AAR verdicts. Every figure with its unit, every angle in degrees.
void print_summary(const std::string& file, const Model& m, const Json& doc, const CaseOptions& co) {
  const Json& cond = doc.at("conditions");
  const Json& s = doc.at("metrics");
  const Json& results = doc.at("results");
  const std::string status = text(doc, "status");
  std::printf("railcar: %s, %d DOFs, %s numerics, rail %s\n", file.c_str(), m.nq, text(cond, "numerics").c_str(),
              text(cond, "track").c_str());
  std::printf("  speed %g m/s, step %g s, duration %g s (%ld steps)\n", number(cond, "speed"), number(cond, "dt"),
              number(cond, "duration"), doc.at("steps").get<long>());
  if (!co.geometry.empty())  // said once here, not only in summary.json's kernel
    std::printf("  track geometry %s, on the generic kernel (the compiled kernel does not read a curve's per-axle "
                "inputs)\n", co.geometry.c_str());
  if (status != "completed") std::printf("  status                  %s: %s\n", status.c_str(), text(doc, "reason").c_str());
  // A failed run's extremes are those of a blown-up state: its reason says enough.
  if (status == "failed") return;
  const double settle = number(s, "settle_time_s");
  const long steps = static_cast<long>(number(s, "steps"));
  std::printf("  metrics over t > %g s (--settle-time%s), %ld steps; static loads: %s\n", settle,
              co.settle_time_s ? "" : ", the default", steps, text(s, "static_load_source").c_str());
  if (steps == 0) std::printf("  no step after the settling time: no metrics (a shorter --settle-time gives them)\n");
  const Json& carbodies = doc.at("aar_carbodies");  // one verdict per carbody, in their order
  if (carbodies.empty()) std::printf("  no body with role \"carbody\": no roll, bounce or pitch figures\n");
  for (const Json& v : carbodies) {
    const std::string name = text(v, "body"), p = "carbody." + name + ".";
    auto at = [&](const char* key) { return number(s, p + key); };
    std::printf("  carbody %s\n", name.c_str());
    std::printf("    roll                  |max| %.3f deg at t = %.4f s, peak-to-peak %.3f deg (max %+.3f, min %+.3f deg)\n",
                at("roll_abs_max_deg"), at("roll_abs_max_time_s"), at("roll_p2p_deg"), at("roll_max_deg"), at("roll_min_deg"));
    std::printf("    bounce about rest     |max| %.2f mm at t = %.4f s, peak-to-peak %.2f mm (max %+.2f, min %+.2f mm)\n",
                at("bounce_abs_max_m") * 1e3, at("bounce_abs_max_time_s"), at("bounce_p2p_m") * 1e3,
                at("bounce_max_m") * 1e3, at("bounce_min_m") * 1e3);
    std::printf("    bounce to the rail    |max| %.2f mm, peak-to-peak %.2f mm (max %+.2f, min %+.2f mm): the suspension's "
                "motion\n",
                at("bounce_to_rail_abs_max_m") * 1e3, at("bounce_to_rail_p2p_m") * 1e3, at("bounce_to_rail_max_m") * 1e3,
                at("bounce_to_rail_min_m") * 1e3);
    std::printf("    pitch                 |max| %.4f deg, peak-to-peak %.4f deg\n", at("pitch_abs_max_deg"),
                at("pitch_p2p_deg"));
  }
  const Json& ride = doc.at("ride");
  if (!ride.empty()) {
    std::printf("  ride quality            at the carbody points, t > %g s, sampled every %g s (docs/metrics.md)\n",
                settle, number(ride.front(), "sample_dt_s"));
    std::printf("    %-38s %9s %9s %11s %11s\n", "point (x [m])", "Wz vert", "Wz lat", "a_w Wk", "a_w Wd");
    for (const Json& p : ride) {
      char label[160];
      std::snprintf(label, sizeof label, "%s.%s (%+.2f)", text(p, "body").c_str(), text(p, "point").c_str(),
                    number(p, "x_m"));
      std::printf("    %-38s %9.3f %9.3f %7.4f m/s2 %7.4f m/s2\n", label, number(p, "sperling_wz_vertical"),
                  number(p, "sperling_wz_lateral"), number(p, "iso2631_aw_vertical_m_s2"),
                  number(p, "iso2631_aw_lateral_m_s2"));
    }
    // Laws that jump on contact (F = K delta: the listing's clearance law, which
    // static equilibrium pins at its edge) put spikes into the accelerations.
    int jumps = 0;
    for (const ConnectorBatch& b : m.batches)
      for (int i = 0; i < b.count; ++i) jumps += !std::isnan(connector_info(b.type).pin_edge(b.p(i), b.law[i], 1.0));
    if (jumps > 0)
      std::printf("    note: %d connector(s) use law = listing (F = K delta, a jump at contact): their force jumps\n"
                  "    put spikes into the accelerations and can dominate these indices; judge ride on law = continuous\n    (listing_car_corrected.toml)\n",
                  jumps);
  }
  // The wheels with the lowest and the highest load ratio (the metrics name them).
  const std::string lo = text(s, "wheel_load_ratio_min_at"), hi = text(s, "wheel_load_ratio_max_at");
  if (!lo.empty() && !hi.empty() && steps > 0) {
    const std::string l = "wheel." + lo + ".", h = "wheel." + hi + ".";
    std::printf("  wheel unloading         min F/F_static %.3f (-) at %s, t = %.4f s (its static load %.1f kN); "
                "wheel lift %.4f s\n",
                number(s, l + "ratio_min"), lo.c_str(), number(s, l + "force_min_time_s"),
                number(s, l + "static_load_N") / 1e3, number(s, "wheel_lift_time_s"));
    std::printf("  peak wheel/rail force   %.3f x static (%.1f kN at %s; its static load %.1f kN)\n",
                number(s, h + "ratio_max"), number(s, h + "force_max_N") / 1e3, hi.c_str(),
                number(s, h + "static_load_N") / 1e3);
  }
  if (!carbodies.empty()) {  // the listing's YMAX (signed, from the initial state, every step)
    const std::string name = text(carbodies.front(), "body");
    const int roll = m.body_dof(name, DofKind::rotation(Axis::x));
    const int bounce = m.body_dof(name, DofKind::translation(Axis::z));
    constexpr double kDeg = 180.0 / 3.14159265358979323846;
    if (roll >= 0)
      std::printf("  max carbody roll        %+.3f deg at t = %.4f s (YMAX of %s: signed, every step)\n",
                  number(results, "carbody_roll_max_rad") * kDeg, number(results, "carbody_roll_time_s"),
                  m.dof_names[roll].c_str());
    if (bounce >= 0)
      std::printf("  max carbody bounce      %+.5f m from the initial state at t = %.4f s (YMAX of %s)\n",
                  number(results, "carbody_bounce_max_m"), number(results, "carbody_bounce_time_s"),
                  m.dof_names[bounce].c_str());
  }
  // A car whose lateral laws declare their wheels: 49 CFR 238 Appendix C's
  // verdict on each quotient held over 5 ft (docs/metrics.md, "Derailment quotients").
  if (doc.contains("derailment") && steps > 0) {
    const Json& c = doc.at("derailment").at("cfr238_appendix_c");
    std::printf("  derailment quotients    held over 5 ft against 49 CFR 238 Appendix C (a passenger rule: a reference)\n");
    for (const char* key : {"single_wheel_l_v", "net_axle_lateral", "vertical_ratio", "truck_side_l_v"}) {
      const Json& v = c.at(key);
      const Json& pass = v.at("pass");
      std::printf("    %-52s %8.4f: %s\n", text(v, "rule").c_str(), number(v, "value"),
                  pass.is_boolean() ? (pass.get<bool>() ? "pass" : "FAIL") : "not judged");
    }
    // Our own criterion beside Appendix C's: no wheel past its law's contact table.
    const Json& d = doc.at("derailment");
    const Json& climb = d.at("wheel_climb").at("pass");
    if (!climb.is_boolean())
      std::printf("  wheel climb             not judged (no law with a flange and a contact table)\n");
    else if (climb.get<bool>())
      std::printf("  wheel climb             no wheel past its contact table: pass\n");
    else
      std::printf("  wheel climb             past its contact table longest %s, %.4g m (%.4g s); the first climb at t = %.4f s: FAIL\n",
                  text(d, "wheel_climb_at").c_str(), number(d, "wheel_climb_m"), number(d, "wheel_climb_s"),
                  number(d, "wheel_climb_first_time_s"));
  }
  std::printf("  wall time               %.3f s\n", number(doc, "wall_seconds"));
  // Always: without --aar the line says the verdict does not apply, with the figures it would judge.
  std::printf("  %s\n", text(doc.at("aar"), "text").c_str());
  if (carbodies.size() > 1)
    for (const Json& v : carbodies) std::printf("    %s\n", text(v, "text").c_str());
}

int run_main(const RunOptions& o) {
  const std::atomic<bool>& stop = install_stop_handlers();
  LoadedCase lc = load_case(o.c);
  const Model& m = *lc.model;
  const std::vector<HistoryChannel> channels = select_history_channels(m, o.channels);
  std::unique_ptr<RailInput> rail = make_case_rail(lc.spec, m, o.c.ramp_in);
  std::unique_ptr<StagedOutput> out;
  std::ofstream history;
  if (!o.out.empty()) {
    out = std::make_unique<StagedOutput>(o.out, o.force);
    out->write("history.csv", "");  // created exclusively in the fresh staging folder, then streamed into
    history.open(out->path("history.csv"), std::ios::binary | std::ios::trunc);
    if (!history) throw BadInput("cannot write '" + out->path("history.csv").string() + "'");
  }
  const MetricsOptions metrics = case_metrics_options(lc.spec, m, o.c.aar, settle_time(o.c));
  Progress progress("run", o.quiet);
  progress.set_simulated_time(lc.spec.solver.duration);
  CaseIo io;
  io.metrics = &metrics;
  io.history = out ? &history : nullptr;
  io.channels = &channels;
  io.every = o.every;
  io.progress = &progress;
  io.stop = &stop;
  const CaseRun c = run_case(lc.spec, m, *rail, io);
  bool clean = true;  // the previous output, if any, is gone (StagedOutput::commit)
  if (out) {
    history.close();
    if (!history) throw BadInput("cannot write '" + out->path("history.csv").string() + "' (disk full or not writable?)");
    out->write("ymax.csv", ymax_csv(m, c.output));
    RerunCommand command{"run", {"--every", std::to_string(o.every)}};
    for (const auto& p : o.channels) command.arguments.insert(command.arguments.end(), {"--channels", p});
    Json summary = summary_document(lc.spec, lc.kernel, c, reproduce_record(o.c, lc.spec, lc.kernel, command, lc.source_files));
    summary["plot_channels"] = plot_channels(m, channels);  // what `railcar plot` draws by default
    out->write("summary.json", summary_json(summary));
    clean = out->commit();
  }
  print_summary(o.c.file, m, summary_document(lc.spec, lc.kernel, c), o.c);
  if (out) {
    const std::string d = out->dir().string();
    std::printf("  wrote %s/ymax.csv, %s/history.csv and %s/summary.json\n", d.c_str(), d.c_str(), d.c_str());
  }
  switch (c.output.status) {
    case RunStatus::completed: return clean ? kExitCompleted : kExitBadInput;
    case RunStatus::failed: return kExitRunFailed;
    case RunStatus::interrupted: return interrupted_exit_code();
  }
  return kExitInternal;
}

}  // namespace

void add_run_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "simulate one car at one speed on its track");
  add_case_options(*cmd, o->c, true);
  add_geometry_option(*cmd, o->c);
  cmd->add_option("--out", o->out,
                  "write ymax.csv, history.csv and summary.json into DIR (replaced whole; an existing DIR only if it "
                  "is a railcar output)")
      ->check(output_folder())
      ->type_name("DIR");
  cmd->add_flag("--force", o->force, "replace --out DIR even if it is not a railcar output (all it holds is lost)");
  cmd->add_option("--every", o->every, "history.csv period [steps] (default 100)")
      ->check(count_in(1, std::numeric_limits<int>::max()));
  cmd->add_option("--channels", o->channels,
                  "history.csv columns: glob patterns on the channel names (repeatable; default: the states, "
                  "wheel/rail and sidebearer forces)")
      ->type_name("PATTERN")
      ->allow_extra_args(false);
  cmd->add_flag("--quiet,-q", o->quiet, "no progress output");
  cmd->footer(
      "Examples:\n"
      "  railcar run assemblies/listing_car.toml --out run-default\n"
      "  railcar run assemblies/listing_car.toml --speed 12 --duration 10 --numerics exact --out fast\n"
      "  railcar run assemblies/listing_car.toml --set parameters.MC=80000 --set body.carbody.cg_height=1.9 --out light\n"
      "  railcar run assemblies/listing_car.toml --track fra_psd --track-param track_class=5 --out fra5\n"
      "  railcar run assemblies/listing_car.toml --channels 'carbody.*' --channels 'force.wheel_*' --every 10 --out wheels\n"
      "Exit status: 0 completed, 2 bad input or an output that cannot be written, 3 the run failed (numerically\n"
      "or a plugin threw), 130/143/129 interrupted (SIGINT/SIGTERM/SIGHUP; what was computed is saved),\n"
      "1 internal error (docs/cli.md).\n");
  cmd->callback([o, &action] { action = [o] { return run_main(*o); }; });
}

}  // namespace railcar
