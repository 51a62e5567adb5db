#include "core/studies/chapter11_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "core/case/case_options.hpp"
#include "core/plotting/figure_drawing.hpp"
#include "core/studies/chapter11_report.hpp"
#include "core/studies/mpi_sweep.hpp"
#include "core/studies/sweep_grid.hpp"
#include "core/util/exact_number.hpp"
#include "core/util/exit_codes.hpp"
#include "core/util/stop_signals.hpp"

namespace railcar {

namespace fs = std::filesystem;

/// One regime and load: its sweep, or why it could not be planned.
struct Chapter11Study::Run {
  const Chapter11Regime* regime = nullptr;
  std::string load, file, folder;  // folder: "<regime>-<load>" in DIR
  std::unique_ptr<SweepPlan> plan;
  std::string not_built;  // the planning error
};

namespace {

std::vector<std::pair<std::string, std::string>> chosen_loads(const Chapter11Options& o) {
  const std::string loaded = o.loaded.empty() ? o.car : o.loaded;
  std::string list = o.loads.empty() ? (o.empty.empty() ? "loaded" : "loaded,empty") : o.loads;
  std::vector<std::pair<std::string, std::string>> loads;
  for (const std::string& l : split_list(list, ',')) {
    if (l == "loaded") loads.emplace_back(l, loaded);
    else if (l == "empty") {
      if (o.empty.empty())
        throw BadInput("--loads: 'empty' needs --empty FILE (the car's empty variant, e.g. assemblies/hopper_3d_empty.toml)");
      loads.emplace_back(l, o.empty);
    } else {
      throw BadInput("--loads: unknown load '" + l + "' (expected empty and/or loaded, comma-separated)");
    }
    for (size_t i = 0; i + 1 < loads.size(); ++i)
      if (loads[i].first == l) throw BadInput("--loads: '" + l + "' given twice");
  }
  return loads;
}

std::vector<const Chapter11Regime*> chosen_regimes(const Chapter11Regimen& g, const std::string& list) {
  std::vector<const Chapter11Regime*> out;
  if (list.empty()) {
    for (const auto& r : g.regimes) out.push_back(&r);
    return out;
  }
  for (const std::string& name : split_list(list, ',')) {
    const Chapter11Regime* r = g.find(name);
    if (!r) throw BadInput("--regimes: unknown regime '" + name + "' (the regimen's: " + g.names() + ")");
    if (std::find(out.begin(), out.end(), r) != out.end()) throw BadInput("--regimes: '" + name + "' given twice");
    out.push_back(r);
  }
  return out;
}

SweepOptions regime_sweep(const Chapter11Regime& r, const std::string& car, unsigned jobs) {
  SweepOptions o;
  o.c.file = car;
  o.c.load.track = r.generator;
  for (const auto& [k, v] : r.params) o.c.load.track_params.push_back(k + "=" + v);
  o.c.geometry = r.geometry;
  for (AarCase c : {AarCase::none, AarCase::twist_and_roll, AarCase::pitch_and_bounce})
    if (aar_word(c) == r.aar) o.c.aar = c;
  const double slowest = *std::min_element(r.speeds.begin(), r.speeds.end());
  o.c.duration = r.distance.value / slowest;
  std::string speeds;
  for (double v : r.speeds) speeds += (speeds.empty() ? "" : ",") + exact_number(v, NumberForm::shortest);
  o.speeds = speeds;
  o.jobs = jobs;
  o.lanes = 1;  // one case at a time: the cases of all the plans share the threads of run_cases
  o.quiet = true;
  o.case_outputs = true;
  return o;
}

/// The result of criterion `name` in a row (null: the row has none; the first of that name).
const Chapter11Result* result_named(const Chapter11Row& row, const std::string& name) {
  for (const Chapter11Result& r : row.results)
    if (r.criterion == name) return &r;
  return nullptr;
}

}  // namespace

std::vector<Figure> chapter11_figures(const std::vector<const Chapter11Regime*>& regimes,
                                      const std::vector<Chapter11Row>& rows) {
  std::vector<Figure> figures;
  const Chapter11Criterion climb = wheel_climb_criterion();
  for (const Chapter11Regime* g : regimes) {
    if (!g->not_run.empty()) continue;
    Figure f;
    f.title = "Chapter XI " + (g->title.empty() ? g->name : g->title);
    f.note = g->perturbation_verified() ? "" : "perturbation UNVERIFIED (docs/chapter11.md)";
    f.file = g->name + ".png";
    // The legend in a slot of its own: on the first panel (top left, opaque) it
    // hid the limit's label there, e.g. yaw and sway's truck side L/V 0.6.
    f.legend_slot = true;
    std::vector<std::string> loads;
    for (const Chapter11Row& row : rows)
      if (row.c->regime == g && std::find(loads.begin(), loads.end(), row.c->load) == loads.end())
        loads.push_back(row.c->load);
    std::vector<const Chapter11Criterion*> criteria;
    for (const Chapter11Criterion& c : g->criteria) criteria.push_back(&c);
    for (const Chapter11Row& row : rows)
      if (row.c->regime == g && result_named(row, climb.name)) {
        criteria.push_back(&climb);
        break;
      }
    for (size_t k = 0; k < criteria.size(); ++k) {
      const Chapter11Criterion* c = criteria[k];
      // The regime's criteria are the row's first results, in order; the wheel climb is found by its name.
      auto result_of = [&](const Chapter11Row& row) -> const Chapter11Result* {
        if (k < g->criteria.size()) return k < row.results.size() ? &row.results[k] : nullptr;
        return result_named(row, climb.name);
      };
      Panel p;
      p.key = c->column;
      p.title = c->name + (c->limit.verified() ? "" : " (limit UNVERIFIED)");
      p.xlabel = "speed [m/s]";
      p.ylabel = c->unit;
      p.points = true;
      p.limits.push_back({c->limit.value, "limit " + c->pass_if + " " + exact_number(c->limit.value, NumberForm::shortest)});
      int colour = 1;
      for (const std::string& load : loads) {
        Curve cv;
        cv.title = load;
        cv.colour = colour++;
        for (const Chapter11Row& row : rows)
          if (row.c->regime == g && row.c->load == load)
            if (const Chapter11Result* r = result_of(row)) {
              cv.x.push_back(row.c->speed);
              cv.y.push_back(r->worst);
              cv.verdict.push_back(std::isfinite(r->worst) ? (r->pass ? 1 : 0) : -1);
            }
        p.curves.push_back(cv);
      }
      f.panels.push_back(p);
    }
    figures.push_back(f);
  }
  return figures;
}

std::vector<SweepInput> chapter11_inputs_given(const Chapter11Options& o) {
  const std::vector<std::string> a = {o.car,     "--empty", o.empty,   "--loaded", o.loaded,       "--loads", o.loads,
                                      "--regimes", o.regimes, "--regimen", o.regimen, "--out",    o.out,
                                      "--jobs",  std::to_string(o.jobs), o.force ? "--force" : ""};
  std::string joined;
  for (const std::string& s : a) joined += s + '\0';  // argv strings hold no NUL
  std::vector<SweepInput> inputs = {{"the options", joined}, file_input(o.car)};
  inputs.push_back(file_input(o.regimen.empty() ? default_chapter11_regimen().string() : o.regimen));
  return inputs;
}

Chapter11Study::Chapter11Study(Chapter11Options o) : o_(std::move(o)) {
  g_ = read_chapter11_regimen(o_.regimen.empty() ? default_chapter11_regimen() : fs::path(o_.regimen));
  loads_ = chosen_loads(o_);
  regimes_ = chosen_regimes(g_, o_.regimes);
  for (const auto& [name, file] : loads_) {  // a car that does not load is bad input (exit 2), before anything runs
    CaseOptions c;
    c.file = file;
    load_case(c);
  }
}

Chapter11Study::~Chapter11Study() = default;

unsigned Chapter11Study::jobs() const { return o_.jobs ? o_.jobs : std::max(1u, std::thread::hardware_concurrency()); }

void Chapter11Study::plan() {
  runs_.clear();
  work_.clear();
  for (const Chapter11Regime* r : regimes_)
    for (const auto& [load, file] : loads_) {
      Run x;
      x.regime = r;
      x.load = load;
      x.file = file;
      x.folder = r->name + "-" + load;
      if (r->not_run.empty()) {
        try {
          x.plan = std::make_unique<SweepPlan>(regime_sweep(*r, file, jobs()));
        } catch (const BadInput& e) {
          x.not_built = std::string("not built: ") + e.what();
        }
      }
      runs_.push_back(std::move(x));
    }
  for (size_t k = 0; k < runs_.size(); ++k)
    if (runs_[k].plan)
      for (size_t i = 0; i < runs_[k].plan->size(); ++i) work_.emplace_back(k, i);
}

std::vector<SweepInput> Chapter11Study::inputs_read() const {
  std::vector<SweepInput> inputs = {file_input(g_.file.string())};
  for (const Run& x : runs_) {
    if (!x.plan) continue;
    for (SweepInput& i : sweep_inputs_read(*x.plan)) inputs.push_back(std::move(i));  // with its track's files
  }
  return inputs;
}

SweepRow Chapter11Study::run(size_t n, const std::atomic<bool>* stop, CaseFiles* files) const {
  const auto [k, i] = work_.at(n);
  const Run& x = runs_[k];
  SweepRow row = x.plan->run(i, stop, files);
  row.index = n;
  if (files) {
    files->index = n;
    files->folder = x.folder + "/" + files->folder;
  }
  return row;
}

SweepRow Chapter11Study::unrun_row(size_t n, RunStatus status, const std::string& reason) const {
  const auto [k, i] = work_.at(n);
  SweepRow row = runs_[k].plan->unrun_row(i, status, reason);
  row.index = n;
  return row;
}

void Chapter11Study::write_case_files(SweepRow& row, const CaseFiles& files, const StagedOutput& out) const {
  const auto [k, i] = work_.at(row.index);
  const uint64_t n = row.index;
  if (files.index != n)
    throw std::logic_error("case files " + std::to_string(files.index) + " with row " + std::to_string(n));
  // The sweep's own writer, on the regime's plan (its case index i).
  SweepRow local = std::move(row);
  local.index = i;
  CaseFiles f = files;
  f.index = i;
  railcar::write_case_files(*runs_[k].plan, local, f, out);
  row = std::move(local);
  row.index = n;
}

std::vector<SweepRow> Chapter11Study::run_cases(const std::vector<size_t>& ns, unsigned jobs,
                                                const std::atomic<bool>* stop, Progress* progress,
                                                const CaseFilesSink& files, size_t progress_before,
                                                size_t progress_total) const {
  std::vector<SweepRow> rows(ns.size());
  if (progress_total == 0) progress_total = ns.size();
  std::atomic<size_t> next{0}, done{progress_before};
  std::mutex mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    try {
      for (size_t m; (m = next.fetch_add(1)) < ns.size();) {
        if (stop && stop->load()) {
          rows[m] = unrun_row(ns[m], RunStatus::interrupted, "not started (interrupted)");
          continue;
        }
        if (files) {
          CaseFiles made;
          rows[m] = run(ns[m], stop, &made);
          files(rows[m], std::move(made));
        } else {
          rows[m] = run(ns[m], stop, nullptr);
        }
        if (progress) progress->update(static_cast<double>(++done) / static_cast<double>(progress_total));
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 0; j < std::min<size_t>(jobs, std::max<size_t>(1, ns.size())); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return rows;
}

std::vector<SweepRow> Chapter11Study::in_case_order(std::vector<SweepRow> rows) const {
  std::vector<SweepRow> all(work_.size());
  std::vector<char> have(work_.size(), 0);
  for (SweepRow& r : rows) {
    if (r.index >= work_.size() || have[r.index])
      throw std::runtime_error("chapter11 row " + std::to_string(r.index) + " is not one of the regimen's cases, or came twice");
    const auto [k, i] = work_[r.index];
    const SweepPlan& p = *runs_[k].plan;
    if (r.speed != p.cases()[i].speed || r.values.size() != p.value_columns().size())
      throw std::runtime_error("chapter11 row " + std::to_string(r.index) + " does not match the regimen's case");
    have[r.index] = 1;
    all[r.index] = std::move(r);
  }
  for (size_t n = 0; n < all.size(); ++n)
    if (!have[n]) all[n] = unrun_row(n, RunStatus::interrupted, "not started (interrupted)");
  return all;
}

int Chapter11Study::finish(const std::vector<SweepRow>& all, StagedOutput& out, bool stopped,
                           const SweepParallelism& how) const {
  if (all.size() != work_.size()) throw std::logic_error("chapter11: the rows are not the regimen's cases");
  // Each regime and load's rows, by its sweep's case index.
  std::vector<std::vector<SweepRow>> rows_of(runs_.size());
  for (size_t k = 0; k < runs_.size(); ++k)
    if (runs_[k].plan) rows_of[k].resize(runs_[k].plan->size());
  for (size_t n = 0; n < all.size(); ++n) {
    const auto [k, i] = work_[n];
    rows_of[k][i] = all[n];
    rows_of[k][i].index = i;
  }

  // Each regime and load's sweep.csv and summary.json (rerun-able as a sweep); the cases judged.
  std::vector<Chapter11Case> cases;
  for (size_t k = 0; k < runs_.size(); ++k) {
    const Run& x = runs_[k];
    if (!x.plan) {
      Chapter11Case c;
      c.regime = x.regime;
      c.load = x.load;
      c.speed = std::nan("");
      c.ran = !x.not_built.empty();  // built or not: a regime that runs
      c.reason = x.not_built.empty() ? x.regime->not_run : x.not_built;
      if (c.ran) {  // not built: one FAIL row per speed, no values
        c.status = RunStatus::failed;
        for (double v : x.regime->speeds) {
          c.speed = v;
          cases.push_back(c);
        }
      } else {
        cases.push_back(c);
      }
      continue;
    }
    out.write(x.folder + "/sweep.csv", sweep_csv(*x.plan, rows_of[k]));
    out.write(x.folder + "/summary.json", sweep_summary_json(*x.plan, rows_of[k], stopped, how));
    out.write(x.folder + "/" + kOutputMarker, kOutputMarkerText);
    for (const SweepRow& row : rows_of[k]) {
      Chapter11Case c;
      c.regime = x.regime;
      c.load = x.load;
      c.speed = row.speed;
      c.ran = true;
      c.status = row.status;
      c.reason = row.reason;
      char folder[64];
      std::snprintf(folder, sizeof folder, "cases/%03zu-speed-%g", static_cast<size_t>(row.index) + 1, row.speed);
      c.folder = x.folder + "/" + folder;
      c.columns = x.plan->value_columns();
      c.values = row.values;
      cases.push_back(std::move(c));
    }
  }
  const std::vector<Chapter11Row> rows = judge_chapter11(cases);
  out.write("chapter11.csv", chapter11_csv(rows));
  out.write("chapter11.json", json_text(chapter11_json(g_, o_.car, loads_, rows)) + "\n");
  const std::vector<Figure> figures = chapter11_figures(regimes_, rows);
  if (!figures.empty()) {
    try {
      fs::create_directories(out.path("figures"));
      // The staged folder's path is not the user's: the report's last line names the figures.
      if (draw_figures(figures, out.path("figures"), false) != 0) std::fprintf(stderr, "railcar: warning: chapter11: some figures were not drawn\n");
    } catch (const BadInput& e) {  // no gnuplot: the report stands without its figures
      std::fprintf(stderr, "railcar: warning: chapter11: figures not drawn: %s\n", e.what());
    }
  }
  bool pass = true;
  for (const auto& r : rows) pass = pass && r.pass;
  std::cout << "AAR Chapter XI regimen (" << g_.file.string() << "), " << o_.car << "\n" << chapter11_text(rows);
  std::cout << "regimen: " << (pass ? "PASS" : "FAIL") << " (" << rows.size() << " rows; UNVERIFIED marks a limit or "
            << "perturbation we could not read in the standard: docs/chapter11.md)\n";
  const bool clean = out.commit();
  std::cout << "wrote " << o_.out << "/chapter11.csv, " << o_.out << "/chapter11.json, " << o_.out
            << "/figures and the case folders\n";
  std::cout.flush();
  if (stopped) return 128 + stop_signal();
  if (!clean) return kExitBadInput;
  return pass ? kExitCompleted : kExitRunFailed;
}

// ---- over MPI ranks: the sweep's engine (core/studies/mpi_sweep.hpp) with the regimen's cases.

namespace {

class Chapter11MpiStudy : public MpiStudy {
 public:
  explicit Chapter11MpiStudy(const Chapter11Options& o) : o_(o) {}
  std::string name() const override { return "chapter11"; }
  std::string options_order() const override { return "the car, then the chapter11 options"; }
  std::vector<SweepInput> inputs_given() const override { return chapter11_inputs_given(o_); }
  void quiet() override { o_.quiet = true; }
  void plan() override {
    study_ = std::make_unique<Chapter11Study>(o_);
    study_->plan();
  }
  std::vector<SweepInput> inputs_read() const override { return study_->inputs_read(); }
  size_t size() const override { return study_->size(); }
  std::vector<size_t> run_order() const override {
    std::vector<size_t> all(study_->size());
    for (size_t n = 0; n < all.size(); ++n) all[n] = n;
    return all;
  }
  void load_cases(const std::vector<size_t>&) override {}  // plan() planned every regime and load
  std::vector<SweepRow> run_cases(const std::vector<size_t>& block, unsigned jobs, const std::atomic<bool>* stop,
                                  Progress* progress, const CaseFilesSink& sink, size_t from,
                                  size_t total) const override {
    return study_->run_cases(block, jobs, stop, progress, sink, from, total);
  }
  void write_case_files(SweepRow& row, const CaseFiles& f, const StagedOutput& out) const override {
    study_->write_case_files(row, f, out);
  }
  std::vector<SweepRow> in_case_order(std::vector<SweepRow> rows) const override {
    return study_->in_case_order(std::move(rows));
  }
  int finish(const std::vector<SweepRow>& rows, StagedOutput* out, bool stopped,
             const SweepParallelism& how) const override {
    return study_->finish(rows, *out, stopped, how);
  }
  MpiStudySettings settings() const override { return {o_.out, o_.force, true, o_.quiet, o_.jobs}; }

 private:
  Chapter11Options o_;
  std::unique_ptr<Chapter11Study> study_;
};

}  // namespace

int mpi_chapter11_main(const Chapter11Options& o) {
  Chapter11MpiStudy s(o);
  return mpi_study_main(s);
}

}  // namespace railcar
