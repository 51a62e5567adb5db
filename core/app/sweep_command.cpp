// railcar sweep ASSEMBLY.toml --speeds A:B:STEP [options]: the same car at many
// speeds, and over a grid of overrides (--vary, --vary-track, --seeds,
// --load-case: core/app/sweep_grid.hpp), cases in parallel on std::thread
// workers (docs/cli.md). Each grid point is loaded, validated and assembled
// from the sweep's options plus its overrides, exactly as `railcar run` with
// them would be. Each case is independent: its own spec copy (with its speed),
// Model copy, Data (inside run()) and RailInput; the compiled kernel is shared
// by a point's cases, being stateless (function pointers into a loaded
// library; all mutable numbers live in Data). A case runs through the same
// run_case() as `railcar run`, so its row equals a single run with the same
// options bit for bit. A failed case does not stop the others. With --seeds,
// sweep-stats.csv holds each metric's statistics over the seeds
// (core/app/seed_statistics.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/app/case_options.hpp"
#include "core/app/case_run.hpp"
#include "core/app/commands.hpp"
#include "core/app/exit_codes.hpp"
#include "core/app/run_record.hpp"
#include "core/app/seed_statistics.hpp"
#include "core/app/sweep_grid.hpp"
#include "core/app/staged_output.hpp"
#include "core/app/stop_signals.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/json_text.hpp"
#include "components/schema/solver_schema.hpp"

namespace railcar {

namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  CaseOptions c;
  SweepGridOptions grid;
  std::string speeds, out;
  unsigned jobs = 0;  // 0: hardware_concurrency
  bool quiet = false, case_outputs = false, force = false;
};

double parse_speed(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  const ParameterSpec& bounds = *solver_schema().find("speed");
  if (s.empty() || *end != '\0' || !std::isfinite(v) || !bounds.in_range(v))
    throw BadInput("--speeds: expected numbers in [" + exact(bounds.min) + ", " + exact(bounds.max) +
                   "] m/s (the bounds of [solver] speed), got '" + s + "'");
  return v;
}

/// "A:B:STEP" (A, A + STEP, ... up to B, each computed as A + i STEP, not by
/// repeated addition) or a list "A,B,C".
std::vector<double> parse_speeds(const std::string& text) {
  std::vector<std::string> parts;
  const char sep = text.find(':') != std::string::npos ? ':' : ',';
  std::stringstream ss(text);
  for (std::string p; std::getline(ss, p, sep);) parts.push_back(p);
  std::vector<double> v;
  if (sep == ',') {
    for (const auto& p : parts) v.push_back(parse_speed(p));
    if (v.empty()) throw BadInput("--speeds: no speed given");
    return v;
  }
  if (parts.size() != 3) throw BadInput("--speeds: expected FIRST:LAST:STEP (e.g. 4:12:0.25) or a list 4,6,8, got '" + text + "'");
  const double a = parse_speed(parts[0]), b = parse_speed(parts[1]), step = parse_speed(parts[2]);
  if (b < a) throw BadInput("--speeds: LAST (" + parts[1] + ") is below FIRST (" + parts[0] + ")");
  // The 1e-9 keeps a LAST that is a whole number of steps away despite rounding (4:12:0.1).
  const double n = std::floor((b - a) / step + 1e-9);
  if (n > 100000) throw BadInput("--speeds: more than 100000 cases");
  for (int i = 0; i <= static_cast<int>(n); ++i) v.push_back(a + i * step);
  return v;
}

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : ch == '\n' ? std::string(" ") : std::string(1, ch);
  return q + "\"";
}

/// The sweep's own options, for summary.json's record (core/app/run_record.hpp).
RerunCommand sweep_rerun(const SweepOptions& o) {
  RerunCommand c{"sweep", {"--speeds", o.speeds}};
  for (const auto& v : o.grid.vary) c.arguments.insert(c.arguments.end(), {"--vary", v});
  for (const auto& v : o.grid.vary_track) c.arguments.insert(c.arguments.end(), {"--vary-track", v});
  if (!o.grid.seeds.empty()) c.arguments.insert(c.arguments.end(), {"--seeds", o.grid.seeds});
  for (const auto& v : o.grid.load_cases) c.arguments.insert(c.arguments.end(), {"--load-case", v});
  if (o.jobs) c.arguments.insert(c.arguments.end(), {"--jobs", std::to_string(o.jobs)});
  if (o.case_outputs) c.arguments.emplace_back("--case-outputs");
  return c;
}

/// One grid point (with its seed): its options, loaded case and what its cases share.
struct Variant {
  GridPoint point;
  CaseOptions options;
  LoadedCase lc;
  MetricsOptions metrics;
  std::vector<HistoryChannel> channels;
  std::string label;  // "load_case=empty truck.lead.parameters.FRICTV=20000 seed=3" (empty without a grid)
};

struct CaseSlot {
  double speed = 0;
  size_t variant = 0;
  bool started = false;
  CaseRun run;
};

std::vector<std::string> column_names(const CaseRun& c) {
  std::vector<std::string> names;
  for (const auto& [name, v] : case_columns(c)) names.push_back(name);
  return names;
}

/// Every grid point loaded as `run` would load it with its options: bad input
/// anywhere in the grid fails the whole sweep (exit 2) before any case runs.
std::vector<Variant> load_variants(const SweepOptions& o, const SweepGrid& grid, double first_speed) {
  if (!grid.seeds.empty()) check_seeds_apply(grid, load_case(o.c).spec);
  std::vector<Variant> variants;
  for (const GridPoint& p : grid_points(grid)) {
    Variant v;
    v.point = p;
    v.options = point_options(o.c, grid, p);
    const auto columns = grid_columns(grid, true);
    const auto values = grid_values(grid, p, true);
    for (size_t i = 0; i < columns.size(); ++i) v.label += (i ? " " : "") + columns[i] + "=" + values[i];
    try {
      v.lc = load_case(v.options);
      AssemblySpec first = v.lc.spec;  // bad rail input: bad input, before any case runs
      first.solver.speed = first_speed;
      make_case_rail(first, *v.lc.model, v.options.ramp_in);
    } catch (const BadInput& e) {
      if (v.label.empty()) throw;
      std::string what = e.what();  // loader diagnostics are whole lines; other messages get railcar's prefix
      const bool lines = !what.empty() && what.back() == '\n';
      throw BadInput(what + (lines ? "" : " ") + "(in the sweep's grid point " + v.label + ")" + (lines ? "\n" : ""));
    }
    v.metrics = case_metrics_options(v.lc.spec, *v.lc.model, v.options.aar, settle_time(v.options));
    v.channels = default_history_channels(*v.lc.model);
    if (!variants.empty() && column_names(unrun_case(*v.lc.model, v.metrics, RunStatus::interrupted, "")) !=
                                 column_names(unrun_case(*variants.front().lc.model, variants.front().metrics,
                                                         RunStatus::interrupted, "")))
      throw BadInput("the sweep's grid point " + v.label + " has other metric columns than " + variants.front().label +
                     " (a different layout): sweep.csv needs one set of columns");
    variants.push_back(std::move(v));
  }
  return variants;
}

/// sweep-stats.csv: per grid point without the seed and per speed, the
/// statistics over its completed seeds of every numeric column of sweep.csv.
std::string stats_csv(const SweepGrid& grid, const std::vector<Variant>& variants, const std::vector<CaseSlot>& slots) {
  const size_t seeds = grid.seeds.size();
  std::ostringstream csv;
  csv << "speed_m_s";
  for (const auto& c : grid_columns(grid, false)) csv << ',' << csv_text(c);
  csv << ",seeds,completed";
  const std::vector<std::string> names = column_names(slots.front().run);
  for (const auto& n : names) csv << ',' << n << ".mean," << n << ".sd," << n << ".p5," << n << ".p50," << n << ".p95";
  csv << '\n';
  // Rows of sweep.csv are point-major, then speed, the seed innermost.
  for (size_t first = 0; first < slots.size(); first += seeds) {
    std::vector<std::vector<double>> values(names.size());
    size_t completed = 0;
    for (size_t k = first; k < first + seeds; ++k) {
      if (slots[k].run.output.status != RunStatus::completed) continue;
      ++completed;
      const Scalars cols = case_columns(slots[k].run);
      for (size_t c = 0; c < names.size(); ++c) values[c].push_back(cols[c].second);
    }
    const Variant& v = variants[slots[first].variant];
    csv << number_text(slots[first].speed);
    for (const auto& x : grid_values(grid, v.point, false)) csv << ',' << csv_text(x);
    csv << ',' << seeds << ',' << completed;
    for (auto& col : values) {
      const SeedStatistics s = seed_statistics(std::move(col));
      for (double x : {s.mean, s.sd, s.p5, s.p50, s.p95}) csv << ',' << number_text(x);
    }
    csv << '\n';
  }
  return csv.str();
}

int sweep_main(const SweepOptions& o) {
  const std::atomic<bool>& stop = install_stop_handlers();
  const std::vector<double> speeds = parse_speeds(o.speeds);
  const SweepGrid grid = parse_sweep_grid(o.grid);
  const size_t seeds = std::max<size_t>(1, grid.seeds.size());
  if (grid_point_count(grid) * static_cast<double>(speeds.size()) > 100000)
    throw BadInput("sweep: more than 100000 cases (grid points x speeds)");
  const std::vector<Variant> variants = load_variants(o, grid, speeds.front());
  const Variant& head = variants.front();  // the sweep's own options when there is no grid
  std::unique_ptr<StagedOutput> out;
  if (!o.out.empty()) out = std::make_unique<StagedOutput>(o.out, o.force);

  // Rows: grid point (without the seed) outermost, then speed, the seed innermost.
  std::vector<CaseSlot> slots;
  for (size_t g = 0; g < variants.size() / seeds; ++g)
    for (double v : speeds)
      for (size_t k = 0; k < seeds; ++k) slots.push_back({v, g * seeds + k, false, {}});
  unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = std::min<unsigned>(jobs, static_cast<unsigned>(slots.size()));
  Progress progress("sweep", o.quiet);
  std::mutex mutex;  // guards rail creation (plugin code), progress and the output folder
  std::atomic<size_t> next{0};
  size_t done = 0;
  auto run_one = [&](CaseSlot& slot, size_t i) {
    const Variant& var = variants[slot.variant];
    AssemblySpec spec = var.lc.spec;
    spec.solver.speed = slot.speed;
    // A rest on the track at t = 0 depends on the speed (the listing's lags): at this case's speed.
    const bool restart = rests_on_track(spec, var.options.ramp_in) && spec.solver.speed != var.lc.spec.solver.speed;
    Model m = *var.lc.model;
    if (restart) {
      std::lock_guard<std::mutex> lock(mutex);  // it makes a rail input (plugin code)
      m = case_model_at_start(spec, m, var.options.ramp_in);
    }
    char folder[64];
    std::snprintf(folder, sizeof folder, "cases/%03zu-speed-%g", i + 1, slot.speed);
    std::ofstream history;
    std::unique_ptr<RailInput> rail;
    try {
      std::lock_guard<std::mutex> lock(mutex);
      rail = make_rail_input(spec, m, var.options.ramp_in);
      if (out && o.case_outputs) {
        fs::create_directories(out->path(folder));
        history.open(out->path(std::string(folder) + "/history.csv"), std::ios::binary | std::ios::trunc);
      }
    } catch (const std::exception& e) {
      slot.run = unrun_case(m, var.metrics, RunStatus::failed, e.what());
    }
    if (rail) {
      CaseIo io;
      io.metrics = &var.metrics;
      io.history = history.is_open() ? &history : nullptr;
      io.channels = &var.channels;
      io.stop = &stop;
      slot.run = run_case(spec, m, *rail, io);
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (out && o.case_outputs && rail) {
      history.close();  // a full disk: this case fails, saying so (the worker's catch)
      if (!history) throw BadInput("cannot write '" + out->path(std::string(folder) + "/history.csv").string() + "'");
      out->write(std::string(folder) + "/ymax.csv", ymax_csv(m, slot.run.output));
      CaseOptions as_run = var.options;  // the case as a single `run` (rerun-able; CaseIo's history period)
      as_run.speed = slot.speed;
      out->write(std::string(folder) + "/summary.json",
                 summary_json(spec, var.lc.kernel, slot.run, reproduce_json(as_run, spec, var.lc.kernel, {"run", {"--every", "100"}}, var.lc.source_files)));
    }
  };
  auto worker = [&] {
    for (size_t i; (i = next++) < slots.size();) {
      if (stop.load()) return;
      CaseSlot& slot = slots[i];
      slot.started = true;
      try {
        run_one(slot, i);
      } catch (const std::exception& e) {  // e.g. a case folder that cannot be written: this case fails
        slot.run = unrun_case(*variants[slot.variant].lc.model, variants[slot.variant].metrics, RunStatus::failed, e.what());
      }
      std::lock_guard<std::mutex> lock(mutex);
      progress.update(static_cast<double>(++done) / static_cast<double>(slots.size()));
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  progress.finish();

  // sweep.csv: one row per case, in row order (speed order without a grid).
  std::ostringstream csv;
  csv << "speed_m_s";
  for (const auto& c : grid_columns(grid, true)) csv << ',' << csv_text(c);
  csv << ",status";
  for (const auto& name : column_names(unrun_case(*head.lc.model, head.metrics, RunStatus::interrupted, ""))) csv << ',' << name;
  csv << ",reason\n";
  int failed = 0, interrupted = 0;
  for (auto& s : slots) {
    const Variant& var = variants[s.variant];
    if (!s.started)
      s.run = unrun_case(*var.lc.model, var.metrics, RunStatus::interrupted, "not started (the sweep was interrupted)");
    failed += s.run.output.status == RunStatus::failed;
    interrupted += s.run.output.status == RunStatus::interrupted;
    csv << number_text(s.speed);
    for (const auto& x : grid_values(grid, var.point, true)) csv << ',' << csv_text(x);
    csv << ',' << to_string(s.run.output.status);
    for (const auto& [name, v] : case_columns(s.run)) csv << ',' << number_text(v);
    csv << ',' << csv_text(s.run.output.reason) << '\n';
  }
  const bool stopped = stop.load();
  bool clean = true;  // the previous output, if any, is gone (StagedOutput::commit)
  if (out) {
    out->write("sweep.csv", csv.str());
    if (!grid.seeds.empty()) out->write("sweep-stats.csv", stats_csv(grid, variants, slots));
    std::ostringstream j;
    j << "{\n  \"file\": " << json_string(head.lc.spec.file) << ",\n  \"reproduce\": "
      << reproduce_json(o.c, head.lc.spec, head.lc.kernel, sweep_rerun(o), head.lc.source_files) << ",\n  \"speeds\": " << json_string(o.speeds);
    if (!grid.empty()) j << ",\n  \"grid\": " << grid_json(grid, speeds);
    j << ",\n  \"cases\": " << slots.size() << ",\n  \"jobs\": " << jobs
      << ",\n  \"completed\": " << slots.size() - static_cast<size_t>(failed + interrupted) << ",\n  \"failed\": " << failed
      << ",\n  \"interrupted\": " << interrupted << ",\n  \"status\": \""
      << (stopped ? "interrupted" : failed ? "failed" : "completed") << "\"\n}\n";
    out->write("summary.json", j.str());
    clean = out->commit();
  }
  const AssemblySpec& spec = head.lc.spec;
  if (grid.empty())
    std::printf("railcar sweep: %s, %zu speeds, %u jobs, %s numerics, rail %s, kernel %s\n", o.c.file.c_str(),
                slots.size(), jobs, spec.solver.numerics.c_str(), rail_name(spec).c_str(), head.lc.kernel.c_str());
  else
    std::printf("railcar sweep: %s, %zu cases (%zu grid points x %zu speeds), %u jobs, %s numerics, rail %s, kernel %s\n",
                o.c.file.c_str(), slots.size(), variants.size(), speeds.size(), jobs, spec.solver.numerics.c_str(),
                rail_name(spec).c_str(), head.lc.kernel.c_str());
  std::printf("  %10s  %-11s  %14s  %14s  %s\n", "speed m/s", "status", "max roll rad", "wheel max/st", "wheel min/st");
  for (const auto& s : slots) {
    const auto& r = s.run.results;
    const std::string& label = variants[s.variant].label;
    std::printf("  %10g  %-11s  %+14.5f  %14.3f  %.3f%s%s%s%s\n", s.speed, to_string(s.run.output.status), r[0].second,
                r[5].second, r[7].second, label.empty() ? "" : "  ", label.c_str(), s.run.output.reason.empty() ? "" : "  ",
                s.run.output.reason.c_str());
  }
  if (out && !grid.seeds.empty())
    std::printf("  wrote %s/sweep.csv, %s/sweep-stats.csv and %s/summary.json\n", out->dir().c_str(), out->dir().c_str(),
                out->dir().c_str());
  else if (out)
    std::printf("  wrote %s/sweep.csv and %s/summary.json\n", out->dir().c_str(), out->dir().c_str());
  if (stopped) return interrupted_exit_code();
  return failed ? kExitRunFailed : clean ? kExitCompleted : kExitBadInput;
}

}  // namespace

void add_sweep_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand("sweep", "run one car at many speeds, in parallel; one row per speed in sweep.csv");
  add_case_options(*cmd, o->c, false);
  cmd->add_option("--speeds", o->speeds, "FIRST:LAST:STEP [m/s] (inclusive) or a list A,B,C")->required()->type_name("SPEEDS");
  cmd->add_option("--vary", o->grid.vary,
                  "vary an assembly key, applied as --set (repeatable; each a grid axis): PATH=FIRST:LAST:STEP or PATH=A,B,C")
      ->type_name("PATH=VALUES")
      ->allow_extra_args(false);
  cmd->add_option("--vary-track", o->grid.vary_track,
                  "vary a track generator parameter, applied as --track-param (repeatable): KEY=FIRST:LAST:STEP or KEY=A,B,C")
      ->type_name("KEY=VALUES")
      ->allow_extra_args(false);
  cmd->add_option("--seeds", o->grid.seeds,
                  "the track generator's seed parameter, FIRST:LAST[:STEP] (whole numbers) or A,B,C; statistics over them "
                  "in sweep-stats.csv")
      ->type_name("SEEDS")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  cmd->add_option("--load-case", o->grid.load_cases,
                  "a named load case, NAME=PATH=VALUE, one --set override of it per occurrence (repeat NAME for more); "
                  "the cases are a grid axis")
      ->type_name("NAME=PATH=VALUE")
      ->allow_extra_args(false);
  cmd->add_option("--jobs,-j", o->jobs, "parallel cases (default: the hardware's threads)")->check(count_in(1, 1024));
  CLI::Option* out = cmd->add_option("--out", o->out,
                                     "write sweep.csv and summary.json into DIR (replaced whole; an existing DIR only "
                                     "if it is a railcar output)")
                         ->type_name("DIR");
  cmd->add_flag("--force", o->force, "replace --out DIR even if it is not a railcar output (all it holds is lost)");
  cmd->add_flag("--case-outputs", o->case_outputs, "also DIR/cases/NNN-speed-V/{ymax.csv,history.csv,summary.json}")
      ->needs(out);
  cmd->add_flag("--quiet,-q", o->quiet, "no progress output");
  cmd->footer(
      "Examples:\n"
      "  railcar sweep assemblies/listing_car.toml --speeds 4:12:0.25 --out sweep\n"
      "  railcar sweep assemblies/table4_car.toml --speeds 5,7,9 --duration 10 --jobs 2 --case-outputs --out t4\n"
      "  railcar sweep assemblies/listing_car.toml --speeds 4:12:1 --set parameters.MC=60000 --out light\n"
      "  railcar sweep assemblies/listing_car.toml --speeds 6,8 --vary truck.lead.parameters.FRICTV=20e3:60e3:20e3 --out frict\n"
      "  railcar sweep assemblies/listing_car.toml --speeds 7 --track fra_psd --seeds 1:3 --out seeds\n"
      "  railcar sweep assemblies/listing_car.toml --speeds 7 --load-case empty=parameters.MC=25000 "
      "--load-case loaded=parameters.MC=100000 --out loads\n"
      "Exit status: 0 every case completed, 2 bad input, 3 some case failed (the others still ran),\n"
      "130/143/129 interrupted (rows of finished cases kept), 1 internal error.\n");
  cmd->callback([o, &action] { action = [o] { return sweep_main(*o); }; });
}

}  // namespace railcar
