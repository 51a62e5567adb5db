// The files and the printed table of `railcar sweep` from its rows in case
// order (core/studies/sweep_runner.hpp): sweep.csv, sweep-stats.csv (with
// --seeds, core/studies/seed_statistics.hpp) and summary.json (docs/cli.md).
#include <cstdio>
#include <sstream>

#include "core/case/case_options.hpp"
#include "core/util/exit_codes.hpp"
#include "core/case/run_record.hpp"
#include "core/studies/seed_statistics.hpp"
#include "core/util/stop_signals.hpp"
#include "core/studies/sweep_runner.hpp"
#include "core/output/csv_header.hpp"
#include "core/output/json_text.hpp"
#include "core/util/exact_number.hpp"

namespace railcar {

namespace {

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : ch == '\n' ? std::string(" ") : std::string(1, ch);
  return q + "\"";
}

struct Counts {
  size_t failed = 0, interrupted = 0;
};

Counts counts(const std::vector<SweepRow>& rows) {
  Counts c;
  for (const auto& r : rows) {
    c.failed += r.status == RunStatus::failed;
    c.interrupted += r.status == RunStatus::interrupted;
  }
  return c;
}

/// The sweep's own options, for summary.json's record (core/case/run_record.hpp).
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

/// A value column's index by name (the printed table's few).
size_t column(const SweepPlan& plan, const std::string& name) {
  const auto& c = plan.value_columns();
  for (size_t i = 0; i < c.size(); ++i)
    if (c[i] == name) return i;
  throw std::logic_error("sweep: no column " + name);
}

}  // namespace

std::string sweep_csv(const SweepPlan& plan, const std::vector<SweepRow>& rows) {
  std::ostringstream csv;
  csv << csv_header("speed", "m/s");
  for (const auto& c : grid_columns(plan.grid(), true)) csv << ',' << csv_text(c);
  csv << ",status";
  for (const auto& name : plan.value_headers()) csv << ',' << name;
  csv << ",reason\n";
  for (const auto& r : rows) {
    const SweepCase& c = plan.cases()[r.index];
    csv << exact_number(c.speed);
    for (const auto& x : grid_values(plan.grid(), plan.variants()[c.variant].point, true)) csv << ',' << csv_text(x);
    csv << ',' << to_string(r.status);
    for (double v : r.values) csv << ',' << exact_number(v);
    csv << ',' << csv_text(r.reason) << '\n';
  }
  return csv.str();
}

std::string sweep_stats_csv(const SweepPlan& plan, const std::vector<SweepRow>& rows) {
  const SweepGrid& grid = plan.grid();
  const size_t seeds = grid.seeds.size();
  std::ostringstream csv;
  csv << csv_header("speed", "m/s");
  for (const auto& c : grid_columns(grid, false)) csv << ',' << csv_text(c);
  csv << ',' << csv_header("seeds", "1") << ',' << csv_header("completed", "1");
  const std::vector<std::string>& names = plan.value_columns();
  for (const auto& n : plan.value_headers())
    for (const char* stat : {"mean", "sd", "p5", "p50", "p95"}) csv << ',' << csv_stat_header(n, stat);
  csv << '\n';
  // Rows of sweep.csv are point-major, then speed, the seed innermost.
  for (size_t first = 0; first < rows.size(); first += seeds) {
    std::vector<std::vector<double>> values(names.size());
    size_t completed = 0;
    for (size_t k = first; k < first + seeds; ++k) {
      if (rows[k].status != RunStatus::completed) continue;
      ++completed;
      for (size_t c = 0; c < names.size(); ++c) values[c].push_back(rows[k].values[c]);
    }
    const SweepCase& head = plan.cases()[first];
    csv << exact_number(head.speed);
    for (const auto& x : grid_values(grid, plan.variants()[head.variant].point, false)) csv << ',' << csv_text(x);
    csv << ',' << seeds << ',' << completed;
    for (auto& col : values) {
      const SeedStatistics s = seed_statistics(std::move(col));
      for (double x : {s.mean, s.sd, s.p5, s.p50, s.p95}) csv << ',' << exact_number(x);
    }
    csv << '\n';
  }
  return csv.str();
}

std::string sweep_summary_json(const SweepPlan& plan, const std::vector<SweepRow>& rows, bool stopped,
                               const SweepParallelism& how) {
  const SweepVariant& head = plan.variants().front();
  const Counts n = counts(rows);
  std::ostringstream j;
  j << "{\n  \"file\": " << json_string(head.lc.spec.file) << ",\n  \"reproduce\": "
    << reproduce_json(plan.options().c, head.lc.spec, head.lc.kernel, sweep_rerun(plan.options()), head.lc.source_files)
    << ",\n  \"speeds\": "
    << json_string(plan.options().speeds);
  if (!plan.grid().empty()) j << ",\n  \"grid\": " << grid_json(plan.grid(), plan.speeds());
  j << ",\n  \"cases\": " << rows.size() << ",\n  \"jobs\": " << how.jobs;
  if (how.ranks > 0) j << ",\n  \"ranks\": " << how.ranks;
  j << ",\n  \"completed\": " << rows.size() - n.failed - n.interrupted << ",\n  \"failed\": " << n.failed
    << ",\n  \"interrupted\": " << n.interrupted << ",\n  \"status\": \""
    << (stopped ? "interrupted" : n.failed ? "failed" : "completed") << "\"\n}\n";
  return j.str();
}

int finish_sweep(const SweepPlan& plan, const std::vector<SweepRow>& rows, StagedOutput* out, bool stopped,
                 const SweepParallelism& how) {
  const SweepOptions& o = plan.options();
  const SweepGrid& grid = plan.grid();
  bool clean = true;  // the previous output, if any, is gone (StagedOutput::commit)
  if (out) {
    out->write("sweep.csv", sweep_csv(plan, rows));
    if (!grid.seeds.empty()) out->write("sweep-stats.csv", sweep_stats_csv(plan, rows));
    out->write("summary.json", sweep_summary_json(plan, rows, stopped, how));
    clean = out->commit();
  }
  const SweepVariant& head = plan.variants().front();
  const AssemblySpec& spec = head.lc.spec;
  const std::string jobs = how.ranks > 0 ? std::to_string(how.ranks) + " ranks x " + std::to_string(how.jobs) + " jobs"
                                         : std::to_string(how.jobs) + " jobs";
  if (grid.empty())
    std::printf("railcar sweep: %s, %zu speeds, %s, %s numerics, rail %s, kernel %s\n", o.c.file.c_str(), rows.size(),
                jobs.c_str(), spec.solver.numerics.c_str(), rail_name(spec).c_str(), head.lc.kernel.c_str());
  else
    std::printf("railcar sweep: %s, %zu cases (%zu grid points x %zu speeds), %s, %s numerics, rail %s, kernel %s\n",
                o.c.file.c_str(), rows.size(), plan.variants().size(), plan.speeds().size(), jobs.c_str(),
                spec.solver.numerics.c_str(), rail_name(spec).c_str(), head.lc.kernel.c_str());
  // Every figure is the metric over t > the settling time (as sweep.csv's
  // metrics.* columns), the angle in degrees.
  std::printf("  metrics over t > %g s; wheel loads over each wheel's static load\n", settle_time(o.c));
  std::printf("  %10s  %-11s  %14s  %14s  %s\n", "speed m/s", "status", "roll p2p deg", "wheel max/st", "wheel min/st");
  const size_t roll = column(plan, "metrics.roll_p2p_deg"), wmax = column(plan, "metrics.wheel_load_ratio_max"),
               wmin = column(plan, "metrics.wheel_load_ratio_min");
  for (const auto& r : rows) {
    const SweepCase& c = plan.cases()[r.index];
    const std::string& label = plan.variants()[c.variant].label;
    std::printf("  %10g  %-11s  %14.4f  %14.3f  %.3f%s%s%s%s\n", c.speed, to_string(r.status), r.values[roll],
                r.values[wmax], r.values[wmin], label.empty() ? "" : "  ", label.c_str(), r.reason.empty() ? "" : "  ",
                r.reason.c_str());
  }
  if (out && !grid.seeds.empty())
    std::printf("  wrote %s/sweep.csv, %s/sweep-stats.csv and %s/summary.json\n", out->dir().c_str(), out->dir().c_str(),
                out->dir().c_str());
  else if (out)
    std::printf("  wrote %s/sweep.csv and %s/summary.json\n", out->dir().c_str(), out->dir().c_str());
  if (stopped) return interrupted_exit_code();
  return counts(rows).failed ? kExitRunFailed : clean ? kExitCompleted : kExitBadInput;
}

}  // namespace railcar
