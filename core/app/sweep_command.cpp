// railcar sweep ASSEMBLY.toml --speeds A:B:STEP [options]: the same car at many
// speeds, cases in parallel on std::thread workers (docs/cli.md). Each case is
// independent: its own spec copy (with its speed), Model copy, Data (inside
// run()) and RailInput; the compiled kernel is shared, being stateless (function
// pointers into a loaded library; all mutable numbers live in Data). A case runs
// through the same run_case() as `railcar run`, so its row equals a single run
// of that speed bit for bit. A failed case does not stop the others.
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

struct CaseSlot {
  double speed = 0;
  bool started = false;
  CaseRun run;
};

int sweep_main(const SweepOptions& o) {
  const std::atomic<bool>& stop = install_stop_handlers();
  const std::vector<double> speeds = parse_speeds(o.speeds);
  const LoadedCase lc = load_case(o.c);
  const Model& base = *lc.model;
  {  // Bad rail input fails the whole sweep as bad input, before any case runs.
    AssemblySpec first = lc.spec;
    first.solver.speed = speeds.front();
    make_case_rail(first, base, o.c.ramp_in);
  }
  std::unique_ptr<StagedOutput> out;
  if (!o.out.empty()) out = std::make_unique<StagedOutput>(o.out, o.force);
  const std::vector<HistoryChannel> channels = default_history_channels(base);
  const MetricsOptions metrics = case_metrics_options(lc.spec, base, o.c.aar, settle_time(o.c));

  std::vector<CaseSlot> slots(speeds.size());
  for (size_t i = 0; i < speeds.size(); ++i) slots[i].speed = speeds[i];
  unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = std::min<unsigned>(jobs, static_cast<unsigned>(speeds.size()));
  Progress progress("sweep", o.quiet);
  std::mutex mutex;  // guards rail creation (plugin code), progress and the output folder
  std::atomic<size_t> next{0};
  size_t done = 0;
  auto run_one = [&](CaseSlot& slot, size_t i) {
    AssemblySpec spec = lc.spec;
    spec.solver.speed = slot.speed;
    const Model m = base;
    char folder[64];
    std::snprintf(folder, sizeof folder, "cases/%03zu-speed-%g", i + 1, slot.speed);
    std::ofstream history;
    std::unique_ptr<RailInput> rail;
    try {
      std::lock_guard<std::mutex> lock(mutex);
      rail = make_rail_input(spec, m, o.c.ramp_in);
      if (out && o.case_outputs) {
        fs::create_directories(out->path(folder));
        history.open(out->path(std::string(folder) + "/history.csv"), std::ios::binary | std::ios::trunc);
      }
    } catch (const std::exception& e) {
      slot.run = unrun_case(m, metrics, RunStatus::failed, e.what());
    }
    if (rail) {
      CaseIo io;
      io.metrics = &metrics;
      io.history = history.is_open() ? &history : nullptr;
      io.channels = &channels;
      io.stop = &stop;
      slot.run = run_case(spec, m, *rail, io);
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (out && o.case_outputs && rail) {
      history.close();  // a full disk: this case fails, saying so (the worker's catch)
      if (!history) throw BadInput("cannot write '" + out->path(std::string(folder) + "/history.csv").string() + "'");
      out->write(std::string(folder) + "/ymax.csv", ymax_csv(m, slot.run.output));
      out->write(std::string(folder) + "/summary.json", summary_json(spec, lc.kernel, slot.run, reproduce_json(o.c, spec, lc.kernel)));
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
        slot.run = unrun_case(base, metrics, RunStatus::failed, e.what());
      }
      std::lock_guard<std::mutex> lock(mutex);
      progress.update(static_cast<double>(++done) / static_cast<double>(slots.size()));
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  progress.finish();

  // sweep.csv: one row per case, in speed order.
  std::ostringstream csv;
  csv << "speed_m_s,status";
  for (const auto& [name, v] : case_columns(unrun_case(base, metrics, RunStatus::interrupted, ""))) csv << ',' << name;
  csv << ",reason\n";
  int failed = 0, interrupted = 0;
  for (auto& s : slots) {
    if (!s.started) s.run = unrun_case(base, metrics, RunStatus::interrupted, "not started (the sweep was interrupted)");
    failed += s.run.output.status == RunStatus::failed;
    interrupted += s.run.output.status == RunStatus::interrupted;
    csv << number_text(s.speed) << ',' << to_string(s.run.output.status);
    for (const auto& [name, v] : case_columns(s.run)) csv << ',' << number_text(v);
    csv << ',' << csv_text(s.run.output.reason) << '\n';
  }
  const bool stopped = stop.load();
  bool clean = true;  // the previous output, if any, is gone (StagedOutput::commit)
  if (out) {
    out->write("sweep.csv", csv.str());
    std::ostringstream j;
    j << "{\n  \"file\": " << json_string(lc.spec.file) << ",\n  \"reproduce\": " << reproduce_json(o.c, lc.spec, lc.kernel)
      << ",\n  \"speeds\": " << json_string(o.speeds) << ",\n  \"cases\": " << slots.size() << ",\n  \"jobs\": " << jobs
      << ",\n  \"completed\": " << slots.size() - static_cast<size_t>(failed + interrupted) << ",\n  \"failed\": " << failed
      << ",\n  \"interrupted\": " << interrupted << ",\n  \"status\": \""
      << (stopped ? "interrupted" : failed ? "failed" : "completed") << "\"\n}\n";
    out->write("summary.json", j.str());
    clean = out->commit();
  }
  std::printf("railcar sweep: %s, %zu speeds, %u jobs, %s numerics, rail %s, kernel %s\n", o.c.file.c_str(),
              slots.size(), jobs, lc.spec.solver.numerics.c_str(), rail_name(lc.spec).c_str(), lc.kernel.c_str());
  std::printf("  %10s  %-11s  %14s  %14s  %s\n", "speed m/s", "status", "max roll rad", "wheel max/st", "wheel min/st");
  for (const auto& s : slots) {
    const auto& r = s.run.results;
    std::printf("  %10g  %-11s  %+14.5f  %14.3f  %.3f%s%s\n", s.speed, to_string(s.run.output.status), r[0].second,
                r[5].second, r[7].second, s.run.output.reason.empty() ? "" : "  ", s.run.output.reason.c_str());
  }
  if (out) std::printf("  wrote %s/sweep.csv and %s/summary.json\n", out->dir().c_str(), out->dir().c_str());
  if (stopped) return interrupted_exit_code();
  return failed ? kExitRunFailed : clean ? kExitCompleted : kExitBadInput;
}

}  // namespace

void add_sweep_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand("sweep", "run one car at many speeds, in parallel; one row per speed in sweep.csv");
  add_case_options(*cmd, o->c, false);
  cmd->add_option("--speeds", o->speeds, "FIRST:LAST:STEP [m/s] (inclusive) or a list A,B,C")->required()->type_name("SPEEDS");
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
      "Exit status: 0 every case completed, 2 bad input, 3 some case failed (the others still ran),\n"
      "130/143/129 interrupted (rows of finished cases kept), 1 internal error.\n");
  cmd->callback([o, &action] { action = [o] { return sweep_main(*o); }; });
}

}  // namespace railcar
