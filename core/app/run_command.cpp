// railcar run ASSEMBLY.toml [options]: one simulation (docs/cli.md). Writes
// DIR/ymax.csv, DIR/history.csv and DIR/summary.json through a staging folder
// (core/app/staged_output.hpp) and prints the short human summary.
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>

#include "core/app/case_options.hpp"
#include "core/app/case_run.hpp"
#include "core/app/commands.hpp"
#include "core/app/exit_codes.hpp"
#include "core/app/staged_output.hpp"
#include "core/app/stop_signals.hpp"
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

/// The short human summary (kept from before the CLI11 parser): run conditions,
/// carbody roll and bounce, the peak wheel/rail force over its static value, wall time.
void print_summary(const std::string& file, const AssemblySpec& spec, const Model& m, const RunOutput& res) {
  std::printf("railcar: %s, %d DOFs, %s numerics, rail %s\n", file.c_str(), m.nq, spec.solver.numerics.c_str(),
              rail_name(spec).c_str());
  std::printf("  speed %g m/s, step %g s, duration %g s (%ld steps)\n", spec.solver.speed, spec.solver.step,
              spec.solver.duration, res.steps);
  if (res.status != RunStatus::completed) std::printf("  status                  %s: %s\n", to_string(res.status), res.reason.c_str());
  // A failed run's extremes are those of a blown-up state: its reason says enough.
  if (res.ymax.empty() || res.status == RunStatus::failed) return;
  const int roll = m.dof("carbody.roll"), bounce = m.dof("carbody.vertical");
  if (roll >= 0)
    std::printf("  max carbody roll        %+.5f rad (%+.3f deg) at t = %.4f s\n", res.ymax[roll],
                res.ymax[roll] * 180.0 / 3.14159265358979323846, res.tmax[roll]);
  if (bounce >= 0)
    std::printf("  max carbody bounce      %+.5f m from the initial state at t = %.4f s\n", res.ymax[bounce],
                res.tmax[bounce]);
  const auto& names = m.batch(ConnectorType::wheel_rail_contact).names;
  if (!names.empty() && res.steps > 0) {
    const double static_load = total_weight(m) / static_cast<double>(names.size());
    size_t k = 0;
    for (size_t i = 1; i < names.size(); ++i)
      if (res.wheel_force_max[i] > res.wheel_force_max[k]) k = i;
    std::printf("  peak wheel/rail force   %.3f x static (%.1f kN at %s; static %.1f kN = total weight / %zu)\n",
                res.wheel_force_max[k] / static_load, res.wheel_force_max[k] / 1e3, names[k].c_str(),
                static_load / 1e3, names.size());
  }
  std::printf("  wall time               %.3f s\n", res.wall_seconds);
}

int run_main(const RunOptions& o) {
  const std::atomic<bool>& stop = install_stop_handlers();
  LoadedCase lc = load_case(o.c);
  const Model& m = *lc.model;
  const std::vector<HistoryChannel> channels = select_history_channels(m, o.channels);
  std::unique_ptr<RailInput> rail = make_case_rail(lc.spec, m);
  std::unique_ptr<StagedOutput> out;
  std::ofstream history;
  if (!o.out.empty()) {
    out = std::make_unique<StagedOutput>(o.out, o.force);
    history.open(out->path("history.csv"), std::ios::binary | std::ios::trunc);
    if (!history) throw BadInput("cannot write '" + out->path("history.csv").string() + "'");
  }
  const MetricsOptions metrics = case_metrics_options(m, o.c.aar, o.c.settle_time_s);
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
    out->write("summary.json", summary_json(lc.spec, lc.kernel, c));
    clean = out->commit();
  }
  print_summary(o.c.file, lc.spec, m, c.output);
  if (c.aar.applies) std::printf("  %s\n", c.aar.text.c_str());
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
  cmd->add_option("--out", o->out,
                  "write ymax.csv, history.csv and summary.json into DIR (replaced whole; an existing DIR only if it "
                  "is a railcar output)")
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
