// railcar chapter11 CAR [--empty FILE] [--loads empty,loaded] [--regimes LIST]
// [--out DIR] [--jobs N] [--regimen FILE]: the AAR Chapter XI regimen of
// assemblies/chapter11/regimen.toml as one command (docs/chapter11.md).
//
// The study is core/studies/chapter11_study.hpp: each regime and load a sweep
// (core/studies/sweep_runner.hpp), the cases of all of them one list run on
// --jobs threads through SweepPlan::run, the sweep's own case runner, or over
// MPI ranks under mpirun (mpi_chapter11_main: the sweep's MPI engine), each
// case's folder (DIR/<regime>-<load>/cases/NNN-speed-V) written by
// write_case_files, so `railcar rerun` redoes any row. A plan that cannot be
// built, a case that fails or gives NaN, a criterion not computed and a regime
// not run are each a FAIL with its reason (core/studies/chapter11_report.hpp).
#include <numeric>

#include "cli/commands.hpp"
#include "core/studies/chapter11_study.hpp"
#include "core/studies/mpi_sweep.hpp"
#include "core/util/stop_signals.hpp"

namespace railcar {

namespace {

int chapter11_main(const Chapter11Options& o) {
  if (mpi_launched()) return mpi_chapter11_main(o);
  const std::atomic<bool>& stop = install_stop_handlers();
  Chapter11Study study(o);  // the regimen, loads and cars checked before anything is written
  StagedOutput out(o.out, o.force);
  study.plan();
  std::vector<size_t> all(study.size());
  std::iota(all.begin(), all.end(), size_t{0});
  Progress progress("chapter11", o.quiet);
  CaseFilesSink files = [&](SweepRow& row, CaseFiles&& f) { study.write_case_files(row, f, out); };
  const std::vector<SweepRow> rows = study.run_cases(all, study.jobs(), &stop, &progress, files);
  progress.finish();
  return study.finish(rows, out, stop.load(), {study.jobs(), 0});
}

}  // namespace

void add_chapter11_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<Chapter11Options>();
  CLI::App* cmd = app.add_subcommand("chapter11", "the AAR Chapter XI regimen of a car: every regime, load and speed judged");
  cmd->add_option("CAR", o->car, "the car (its loaded variant unless --loaded)")->required()->type_name("CAR.toml");
  cmd->add_option("--empty", o->empty, "the car's empty variant (e.g. assemblies/hopper_3d_empty.toml)")->type_name("FILE");
  cmd->add_option("--loaded", o->loaded, "the car's loaded variant (default: CAR)")->type_name("FILE");
  cmd->add_option("--loads", o->loads, "empty and/or loaded, comma-separated (default: loaded, and empty with --empty)")
      ->type_name("LIST");
  cmd->add_option("--regimes", o->regimes, "the regimes to run, comma-separated (default: all of the regimen)")
      ->type_name("LIST");
  cmd->add_option("--regimen", o->regimen, "the regimen file (default: assemblies/chapter11/regimen.toml)")->type_name("FILE");
  cmd->add_option("--out", o->out, "write chapter11.csv, chapter11.json, figures/ and the case folders into DIR")
      ->check(output_folder())
      ->type_name("DIR");
  cmd->add_option("--jobs,-j", o->jobs,
                  "parallel cases (default: the hardware's threads; under mpirun, per rank: the node's divided among its ranks)")
      ->check(count_in(1, 1024));
  cmd->add_flag("--force", o->force, "replace --out DIR even if it is not a railcar output");
  cmd->add_flag("--quiet,-q", o->quiet, "no progress output");
  cmd->footer(
      "Example:\n"
      "  railcar chapter11 assemblies/hopper_3d.toml --empty assemblies/hopper_3d_empty.toml --out ch11\n"
      "  mpirun -n 4 railcar chapter11 assemblies/hopper_3d.toml --out ch11   (the cases over MPI ranks: the same files)\n"
      "Exit status: 0 every row passes, 3 the regimen fails (a criterion, a case that did not complete, a regime\n"
      "not run), 2 bad input, 130/143/129 interrupted, 1 internal error.\n");
  cmd->callback([o, &action] { action = [o] { return chapter11_main(*o); }; });
}

}  // namespace railcar
