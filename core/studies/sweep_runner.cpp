#include "core/studies/sweep_runner.hpp"

#include <algorithm>
#include <cmath>
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "components/schema/solver_schema.hpp"
#include "core/output/csv_header.hpp"
#include "core/case/case_result.hpp"
#include "core/util/exit_codes.hpp"
#include "core/case/run_record.hpp"
#include "core/util/stop_signals.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/curved_track.hpp"
#include "core/kernel/lane_batch.hpp"
#include "core/run/lane_run.hpp"
#include "core/util/exact_number.hpp"

namespace railcar {

namespace {

namespace fs = std::filesystem;

double parse_speed(const std::string& s) {
  const std::optional<double> v = read_exact_number(s);
  const ParameterSpec& bounds = *solver_schema().find("speed");
  if (!v || !std::isfinite(*v) || !bounds.in_range(*v))
    throw BadInput("--speeds: expected numbers in [" + exact(bounds.min) + ", " + exact(bounds.max) +
                   "] m/s (the bounds of [solver] speed), got '" + s + "'");
  return *v;
}

std::vector<std::string> column_names(const CaseRun& c) {
  std::vector<std::string> names;
  for (const auto& [name, v] : case_columns(c)) names.push_back(name);
  return names;
}

std::vector<double> column_values(const CaseRun& c) {
  std::vector<double> values;
  for (const auto& [name, v] : case_columns(c)) values.push_back(v);
  return values;
}

/// Every grid point with its options and label, none loaded yet.
std::vector<SweepVariant> grid_variants(const SweepOptions& o, const SweepGrid& grid) {
  std::vector<SweepVariant> variants;
  const auto columns = grid_columns(grid, true);
  for (const GridPoint& p : grid_points(grid)) {
    SweepVariant v;
    v.point = p;
    v.options = point_options(o.c, grid, p);
    const auto values = grid_values(grid, p, true);
    for (size_t i = 0; i < columns.size(); ++i) v.label += (i ? " " : "") + columns[i] + "=" + values[i];
    variants.push_back(std::move(v));
  }
  return variants;
}

/// A grid point loaded as `run` would load it with its options (bad input:
/// BadInput naming the point); `head`, if given, the first point, whose metric
/// columns every point must have.
void load_variant(SweepVariant& v, double first_speed, const SweepVariant* head) {
  try {
    v.lc = load_case(v.options);
    AssemblySpec first = v.lc.spec;  // bad rail input: bad input, before any case runs
    first.solver.speed = first_speed;
    make_case_rail(first, *v.lc.model, v.options.ramp_in);
  } catch (const DiagnosedInput& e) {  // whole lines, and the point's name on one of its own
    if (v.label.empty()) throw;
    throw DiagnosedInput(std::string(e.what()) + "(in the sweep's grid point " + v.label + ")\n");
  } catch (const BadInput& e) {  // a message: it gets railcar's prefix
    if (v.label.empty()) throw;
    throw BadInput(std::string(e.what()) + " (in the sweep's grid point " + v.label + ")");
  }
  v.metrics = case_metrics_options(v.lc.spec, *v.lc.model, v.options.aar, settle_time(v.options));
  v.channels = default_history_channels(*v.lc.model);
  if (head && column_names(unrun_case(*v.lc.model, v.metrics, RunStatus::interrupted, "")) !=
                  column_names(unrun_case(*head->lc.model, head->metrics, RunStatus::interrupted, "")))
    throw BadInput("the sweep's grid point " + v.label + " has other metric columns than " + head->label +
                   " (a different layout): sweep.csv needs one set of columns");
}

SweepRow make_row(const SweepCase& c, const CaseRun& run) {
  SweepRow r;
  r.index = c.index;
  r.status = run.output.status;
  r.speed = c.speed;
  r.values = column_values(run);
  r.reason = run.output.reason;
  return r;
}

}  // namespace

std::vector<double> parse_speeds(const std::string& text) {
  const char sep = text.find(':') != std::string::npos ? ':' : ',';
  const std::vector<std::string> parts = split_list(text, sep);
  for (const auto& p : parts)  // "6," or "6:8:1:" is a typo, not a list of one
    if (p.empty()) throw BadInput("--speeds: an empty value in '" + text + "' (a separator too many?)");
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

namespace {

/// Between grid points of a plan: a stop signal, or the plan's own stop.
void check_planning_stop(const std::atomic<bool>* stop) {
  throw_if_stopped("sweep: planning");
  if (stop && stop->load()) throw Interrupted("sweep: planning: interrupted; nothing written");
}

}  // namespace

SweepPlan::SweepPlan(SweepOptions o, bool load_all, const std::atomic<bool>* stop)
    : o_(std::move(o)), mutex_(std::make_unique<std::mutex>()) {
  speeds_ = parse_speeds(o_.speeds);
  grid_ = parse_sweep_grid(o_.grid);
  refuse_speed_sets(o_.c.load.sets);
  const size_t seeds = std::max<size_t>(1, grid_.seeds.size());
  if (grid_point_count(grid_) * static_cast<double>(speeds_.size()) > 100000)
    throw BadInput("sweep: more than 100000 cases (grid points x speeds)");
  if (!grid_.seeds.empty()) check_seeds_apply(grid_, load_case(o_.c).spec);
  variants_ = grid_variants(o_, grid_);
  // Bad input anywhere in the grid fails the whole sweep (exit 2) before any case runs.
  check_planning_stop(stop);
  load_variant(variants_.front(), speeds_.front(), nullptr);
  // A stop signal during a long plan (fra_psd: 0.4 s a seed) ends it between grid points.
  if (load_all)
    for (size_t v = 1; v < variants_.size(); ++v) {
      check_planning_stop(stop);
      load_variant(variants_[v], speeds_.front(), &variants_.front());
    }
  const SweepVariant& head = variants_.front();
  const CaseRun unrun = unrun_case(*head.lc.model, head.metrics, RunStatus::interrupted, "");
  columns_ = column_names(unrun);
  headers_ = case_column_headers(unrun);
  for (size_t g = 0; g < variants_.size() / seeds; ++g)
    for (double v : speeds_)
      for (size_t k = 0; k < seeds; ++k) cases_.push_back({cases_.size(), v, g * seeds + k});
}

void SweepPlan::load_cases(const std::vector<size_t>& indices) {
  for (size_t i : indices) {
    SweepVariant& v = variants_[cases_.at(i).variant];
    if (v.lc.model) continue;
    throw_if_stopped("sweep: planning");
    load_variant(v, speeds_.front(), &variants_.front());
  }
}

std::vector<size_t> SweepPlan::track_major(const std::vector<size_t>& indices) const {
  std::vector<size_t> order(indices.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return cases_.at(indices[a]).variant < cases_.at(indices[b]).variant; });
  return order;
}

std::vector<size_t> SweepPlan::run_order() const {
  std::vector<size_t> all(cases_.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  return track_major(all);  // positions of `all`: the case indices themselves
}

bool SweepPlan::loaded(size_t i) const { return variants_[cases_.at(i).variant].lc.model != nullptr; }

std::vector<std::string> SweepPlan::csv_columns() const {
  std::vector<std::string> c{csv_header("speed", "m/s")};
  for (const auto& g : grid_columns(grid_, true)) c.push_back(g);
  c.push_back("status");
  c.insert(c.end(), headers_.begin(), headers_.end());
  c.push_back("reason");
  return c;
}

SweepRow SweepPlan::unrun_row(size_t i, RunStatus status, const std::string& reason) const {
  const SweepCase& c = cases_.at(i);
  // A point not loaded here (another rank's) has the first point's columns (load_variant checks).
  const SweepVariant& var = variants_[c.variant].lc.model ? variants_[c.variant] : variants_.front();
  return make_row(c, unrun_case(*var.lc.model, var.metrics, status, reason));
}

/// A case made ready to run (SweepPlan::run's first half): its spec at its
/// speed, its Model, rail input and history, and its CaseRunner; or, if its
/// rail could not be made, its finished (failed) result.
struct PreparedCase {
  size_t index = 0;
  AssemblySpec spec;
  Model m;
  std::unique_ptr<RailInput> rail;
  std::ostringstream history;
  CaseIo io;
  std::unique_ptr<CaseRunner> runner;
  CaseRun result;  // without a rail: the failed case
};

std::unique_ptr<PreparedCase> SweepPlan::prepare(size_t i, const std::atomic<bool>* stop, CaseFiles* files) const {
  const SweepCase& slot = cases_.at(i);
  const SweepVariant& var = variants_[slot.variant];
  if (!var.lc.model) throw std::logic_error("sweep case " + std::to_string(i) + ": its grid point is not loaded (load_cases)");
  auto p = std::make_unique<PreparedCase>();
  p->index = i;
  AssemblySpec& spec = p->spec;
  spec = var.lc.spec;
  spec.solver.speed = slot.speed;
  // A rest on the track at t = 0 depends on the speed (the listing's lags): at this case's speed.
  const bool restart = rests_on_track(spec, var.options.ramp_in) && spec.solver.speed != var.lc.spec.solver.speed;
  Model& m = p->m;
  m = *var.lc.model;
  set_running_speed(m, spec.solver.speed);  // a law that reads V (the creep law) at this case's speed
  if (restart) {
    std::lock_guard<std::mutex> lock(*mutex_);  // it makes a rail input (plugin code)
    m = case_model_at_start(spec, m, var.options.ramp_in);
  }
  if (files) {
    char folder[64];
    std::snprintf(folder, sizeof folder, "cases/%03zu-speed-%g", i + 1, slot.speed);
    *files = CaseFiles{i, folder, {}};
  }
  try {
    std::lock_guard<std::mutex> lock(*mutex_);
    p->rail = on_track_geometry(make_rail_input(spec, m, var.options.ramp_in), m, spec.solver.speed);
  } catch (const std::exception& e) {
    p->result = unrun_case(m, var.metrics, RunStatus::failed, e.what());  // no case folder
    return p;
  }
  // The history in memory (a case's, about 1 MB for 10 s: docs/scaling.md), to be
  // written by write_case_files() here or on MPI rank 0.
  CaseIo& io = p->io;
  io.metrics = &var.metrics;
  io.history = files ? &p->history : nullptr;
  io.channels = &var.channels;
  io.stop = stop;
  p->runner = std::make_unique<CaseRunner>(spec, m, io);
  return p;
}

SweepRow SweepPlan::finish(PreparedCase& p, CaseFiles* files) const {
  const SweepCase& slot = cases_.at(p.index);
  const SweepVariant& var = variants_[slot.variant];
  if (files && p.rail) {
    CaseOptions as_run = var.options;  // the case as a single `run` (rerun-able; CaseIo's history period)
    as_run.speed = slot.speed;
    files->files.emplace_back("history.csv", std::move(p.history).str());
    files->files.emplace_back("ymax.csv", ymax_csv(p.m, p.result.output));
    Json summary = summary_document(
        p.spec, var.lc.kernel, p.result,
        reproduce_record(as_run, p.spec, var.lc.kernel, {"run", {"--every", "100"}}, var.lc.source_files));
    summary["plot_channels"] = plot_channels(p.m, var.channels);  // what `railcar plot` draws by default
    files->files.emplace_back("summary.json", summary_json(summary));
  }
  return make_row(slot, p.result);
}

SweepRow SweepPlan::run(size_t i, const std::atomic<bool>* stop, CaseFiles* files) const {
  if (!loaded(i)) throw std::logic_error("sweep case " + std::to_string(i) + ": its grid point is not loaded (load_cases)");
  try {
    std::unique_ptr<PreparedCase> p = prepare(i, stop, files);
    if (p->rail) p->result = p->runner->run(*p->rail);
    return finish(*p, files);
  } catch (const std::exception& e) {
    if (files) files->files.clear();
    return unrun_row(i, RunStatus::failed, e.what());
  }
}

std::shared_ptr<const LaneKernel> SweepPlan::lane_kernel(size_t variant, int lanes, LaneConstants constants,
                                                         std::string* why) const {
  std::lock_guard<std::mutex> lock(*mutex_);
  auto& k = lane_kernels_[{variant, lanes, constants}];
  if (!k.kernel && k.why.empty()) {
    const Model& m = *variants_[variant].lc.model;
    if (!m.compiled_kernel) k.why = "the compiled kernel is unavailable";
    else k.kernel = compile_lane_kernel(m, lanes, &k.why, constants);
    if (!k.kernel && k.why.empty()) k.why = "no lane kernel";
  }
  if (why) *why = k.why;
  return k.kernel;
}

std::string SweepPlan::lane_mismatch_of(size_t a, size_t b) const {
  if (a == b) return "";
  std::lock_guard<std::mutex> lock(*mutex_);
  auto& r = lane_mismatch_[{std::min(a, b), std::max(a, b)}];
  if (!r) r = lane_mismatch(*variants_[a].lc.model, *variants_[b].lc.model);
  return *r;
}

void SweepPlan::say_once(const std::string& note) const {
  std::lock_guard<std::mutex> lock(*mutex_);
  if (said_ || o_.quiet) return;
  said_ = true;
  std::fprintf(stderr, "railcar: note: %s\n", note.c_str());
}

int SweepPlan::lanes() const {
  if (o_.lanes != 0) return o_.lanes;
  // auto: the CPU's register width where the lanes pay, that is where the
  // whole derivative runs on vectors (lanes_do_not_pay); else one case at a
  // time, and the sweep says why, once (docs/performance.md, "The lane kernel").
  const SweepVariant* v = nullptr;
  for (const SweepVariant& x : variants_)
    if (x.lc.model) {
      v = &x;
      break;
    }
  if (!v) return 1;
  // The generic kernel (--kernel generic, or no compiler: said where the kernel is chosen) has no lanes.
  if (!v->lc.model->compiled_kernel) return 1;
  std::string why;
  const int w = auto_lanes(*v->lc.model, &why);
  if (w == 1) say_once("sweep: the cases run one at a time (--lanes auto): " + why);
  return w;
}

std::vector<SweepRow> SweepPlan::run_batch(const std::vector<size_t>& indices, int lanes,
                                           const std::atomic<bool>* stop, std::vector<CaseFiles>* files) const {
  const size_t n = indices.size();
  for (size_t i : indices)  // as run(): a caller's mistake, not a failed case
    if (!loaded(i)) throw std::logic_error("sweep case " + std::to_string(i) + ": its grid point is not loaded (load_cases)");
  std::vector<SweepRow> rows(n);
  std::vector<std::unique_ptr<PreparedCase>> prepared(n);
  if (files) files->assign(n, CaseFiles{});
  std::vector<char> done(n, 0);
  auto fail = [&](size_t k, const std::exception& e) {
    if (files) (*files)[k].files.clear();
    rows[k] = unrun_row(indices[k], RunStatus::failed, e.what());
    done[k] = 1;
  };
  for (size_t k = 0; k < n; ++k) {
    try {
      prepared[k] = prepare(indices[k], stop, files ? &(*files)[k] : nullptr);
    } catch (const std::exception& e) {
      fail(k, e);
    }
  }
  // The cases that join the lanes: of the first runnable case's layout.
  std::vector<size_t> lane;
  size_t first = n;
  for (size_t k = 0; k < n; ++k) {
    if (done[k] || !prepared[k]->rail) continue;
    const size_t v = cases_.at(indices[k]).variant;
    if (first == n) first = k;
    const std::string why = lane_mismatch_of(cases_.at(indices[first]).variant, v);
    if (why.empty()) lane.push_back(k);
    else say_once("sweep: case " + std::to_string(indices[k] + 1) + " runs on its own, not in lanes: " + why);
  }
  std::shared_ptr<const LaneKernel> kernel;
  std::vector<LaneCase> cases;
  if (lane.size() > 1) {
    std::vector<const Model*> models;
    for (size_t k : lane) models.push_back(&prepared[k]->m);
    // One constant pack for every lane where the cases' cars are the same bits
    // (a Monte Carlo, a speed sweep), else each lane its own.
    std::string why;
    kernel = lane_kernel(cases_.at(indices[lane[0]]).variant, lanes, lane_constants_of(models), &why);
    if (!kernel) say_once("sweep: the cases run one at a time, not in " + std::to_string(lanes) + " lanes: " + why);
  }
  if (kernel) {
    // The lanes save the copies of each case's state out of the batch except
    // at the steps a recorder reads it: a car whose recorder reads every step
    // copies at every step (docs/metrics.md "Wheel climb"; the cost in
    // docs/performance.md): said once, as a case that cannot join is.
    if (const std::string why = prepared[lane[0]]->runner->every_step_state(); !why.empty())
      say_once("sweep: the cases in " + std::to_string(lanes) + " lanes copy their state out of the batch at every step: " +
               why);
    for (size_t k : lane) {
      PreparedCase& p = *prepared[k];
      cases.push_back({&p.m, p.rail.get(), p.runner->settings(), p.runner->observer()});
    }
    const std::vector<LaneCaseEnd> ends = run_lanes(kernel, cases);
    for (size_t j = 0; j < lane.size(); ++j) {
      PreparedCase& p = *prepared[lane[j]];
      if (!ends[j].error) {
        p.result = p.runner->finish(ends[j].output);
        continue;
      }
      try {
        std::rethrow_exception(ends[j].error);
      } catch (const std::exception& e) {
        p.result = p.runner->finish(e);
      }
    }
  } else {
    lane.clear();
  }
  for (size_t k = 0; k < n; ++k) {
    if (done[k]) continue;
    try {
      PreparedCase& p = *prepared[k];
      const bool in_lanes = std::find(lane.begin(), lane.end(), k) != lane.end();
      if (p.rail && !in_lanes) p.result = p.runner->run(*p.rail);
      rows[k] = finish(p, files ? &(*files)[k] : nullptr);
    } catch (const std::exception& e) {
      fail(k, e);
    }
  }
  return rows;
}

void write_case_files(const SweepPlan& plan, SweepRow& row, const CaseFiles& files, const StagedOutput& out) {
  if (files.files.empty()) return;
  try {
    if (files.index != row.index) throw std::logic_error("case files " + std::to_string(files.index) + " with row " +
                                                         std::to_string(row.index));
    {
      static std::mutex folders;  // cases/ itself, made by whichever case is first
      std::lock_guard<std::mutex> lock(folders);
      fs::create_directories(out.path(files.folder));
    }
    for (const auto& [name, content] : files.files) out.write(files.folder + "/" + name, content);
  } catch (const std::exception& e) {  // e.g. a case folder that cannot be written: this case fails
    row = plan.unrun_row(row.index, RunStatus::failed, e.what());
  }
}

std::vector<SweepRow> run_sweep_cases(const SweepPlan& plan, const std::vector<size_t>& indices, unsigned jobs,
                                      const std::atomic<bool>* stop, Progress* progress, const CaseFilesSink& files,
                                      size_t progress_before, size_t progress_total) {
  std::vector<SweepRow> rows(indices.size());
  std::vector<char> started(indices.size(), 0);
  jobs = std::max(1u, std::min<unsigned>(jobs, static_cast<unsigned>(std::max<size_t>(1, indices.size()))));
  if (progress_total == 0) progress_total = indices.size();
  std::mutex mutex;  // progress
  // Run the cases that differ only in speed one after another: they share one
  // track (same generator, parameters and seed), which a generator may keep
  // (fra_psd keeps its last 4: making its 10 km table costs more than a 5 s
  // run). The rows do not depend on the order.
  const std::vector<size_t> order = plan.track_major(indices);
  std::atomic<size_t> next{0};
  size_t done = progress_before;
  // An exception that escapes a case (not a failed case: an internal error,
  // e.g. std::bad_alloc or plugin code throwing what is not a std::exception)
  // ends the cases not begun and is rethrown here, not std::terminate in its thread.
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  // With lanes, each worker takes a batch of consecutive cases (as many as
  // the lanes, fewer where the cases would not keep every worker busy) and
  // runs them together (SweepPlan::run_batch); the rows are the same.
  const size_t lanes = static_cast<size_t>(std::max(1, plan.lanes()));
  const size_t per_job = (order.size() + jobs - 1) / jobs;
  const size_t chunk = std::max<size_t>(1, std::min(lanes, per_job));
  auto run_cases = [&] {
    for (size_t n; (n = next.fetch_add(chunk)) < order.size();) {
      if ((stop && stop->load()) || failed.load()) return;
      const size_t end = std::min(order.size(), n + chunk);
      if (end - n == 1) {
        const size_t k = order[n];
        started[k] = 1;
        if (files) {
          CaseFiles made;
          rows[k] = plan.run(indices[k], stop, &made);
          files(rows[k], std::move(made));
        } else {
          rows[k] = plan.run(indices[k], stop);
        }
      } else {
        std::vector<size_t> batch;
        for (size_t j = n; j < end; ++j) started[order[j]] = 1, batch.push_back(indices[order[j]]);
        std::vector<CaseFiles> made;
        std::vector<SweepRow> got = plan.run_batch(batch, static_cast<int>(lanes), stop, files ? &made : nullptr);
        for (size_t j = n; j < end; ++j) {
          rows[order[j]] = std::move(got[j - n]);
          if (files) files(rows[order[j]], std::move(made[j - n]));
        }
      }
      std::lock_guard<std::mutex> lock(mutex);
      done += end - n;
      if (progress) progress->update(static_cast<double>(done) / static_cast<double>(progress_total));
    }
  };
  auto worker = [&] {
    try {
      run_cases();
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  for (size_t k = 0; k < indices.size(); ++k)
    if (!started[k]) rows[k] = plan.unrun_row(indices[k], RunStatus::interrupted, "not started (the sweep was interrupted)");
  return rows;
}

std::vector<SweepRow> rows_in_case_order(const SweepPlan& plan, std::vector<SweepRow> rows) {
  std::vector<SweepRow> all(plan.size());
  std::vector<char> have(plan.size(), 0);
  for (SweepRow& r : rows) {
    if (r.index >= plan.size() || have[r.index])
      throw std::runtime_error("sweep row " + std::to_string(r.index) + " is not one of the plan's cases, or came twice");
    if (r.speed != plan.cases()[r.index].speed || r.values.size() != plan.value_columns().size())
      throw std::runtime_error("sweep row " + std::to_string(r.index) + " does not match the plan's case");
    have[r.index] = 1;
    all[r.index] = std::move(r);
  }
  for (size_t i = 0; i < all.size(); ++i)
    if (!have[i]) all[i] = plan.unrun_row(i, RunStatus::interrupted, "not started (the sweep was interrupted)");
  return all;
}

}  // namespace railcar
