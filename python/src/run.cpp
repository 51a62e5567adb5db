#include "python/src/run.hpp"

#include <atomic>
#include <limits>
#include <map>
#include <optional>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <CLI/CLI.hpp>  // CLI::Validator (core/case/case_options.hpp declares it only)

#include "core/run/acceleration.hpp"
#include "core/case/case_result.hpp"
#include "core/util/exit_codes.hpp"
#include "components/schema/solver_schema.hpp"
#include "core/plotting/history_channels.hpp"
#include "core/rail/reference_tracks.hpp"
#include "python/src/arguments.hpp"
#include "python/src/bindings.hpp"

namespace py = pybind11;

namespace railcar::python {

namespace {

py::array_t<double> array(const std::vector<double>& v) { return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data()); }

/// A CLI11 check of core/case/case_options.hpp on the value's text, the message
/// naming the keyword as the command line names its option.
void check(const CLI::Validator& v, const char* keyword, const py::handle& value) {
  std::string text = value_text(value);
  const std::string why = v(text);
  if (!why.empty()) throw BadInput(std::string(keyword) + ": " + why);
}

/// kw[keyword] as a number (arguments.hpp), then within the command line's bounds.
double bounded_number(const py::dict& kw, const char* keyword, const CLI::Validator& bounds) {
  const double x = number_argument(kw[keyword], keyword);
  check(bounds, keyword, py::float_(x));
  return x;
}

std::string word(const py::handle& value, const char* keyword, const std::vector<std::string>& allowed) {
  const std::string w = text_argument(value, keyword);
  std::string list;
  for (const auto& a : allowed) {
    if (w == a) return w;
    list += (list.empty() ? "" : ", ") + a;
  }
  throw BadInput(std::string(keyword) + ": " + w + " not in {" + list + "}");
}

const std::vector<std::string> kRunKeywords = {"speed",    "duration",    "dt",      "track",
                                               "track_params", "numerics", "set",     "kernel",
                                               "aar",      "settle_time", "ramp_in", "allow_unstable_step",
                                               "allow_long", "geometry"};

}  // namespace

CaseOptions case_options(const PyModel& m, const py::dict& kw) {
  for (const auto& [k, v] : kw) {
    const std::string key = py::str(k).cast<std::string>();
    bool known = false;
    for (const auto& r : kRunKeywords) known |= key == r;
    if (!known) throw py::type_error("unexpected keyword argument '" + key + "'");
  }
  auto given = [&](const char* k) { return kw.contains(k) && !kw[k].is_none(); };
  CaseOptions o;
  o.file = m.file();
  o.load.sets = m.sets();
  if (given("set"))
    for (auto& s : set_texts(kw["set"])) o.load.sets.push_back(s);
  if (given("speed")) o.speed = bounded_number(kw, "speed", solver_bounds("speed"));
  if (given("duration")) o.duration = bounded_number(kw, "duration", solver_bounds("duration"));
  if (given("dt")) o.dt = bounded_number(kw, "dt", solver_bounds("step"));
  if (given("numerics")) o.numerics = word(kw["numerics"], "numerics", {"listing", "exact"});
  if (given("kernel")) o.kernel = word(kw["kernel"], "kernel", {"compiled", "generic"});
  if (given("track")) o.load.track = text_argument(kw["track"], "track");
  if (given("track_params")) o.load.track_params = key_value_texts(kw["track_params"], "track_params");
  if (given("aar")) {
    const std::string a = word(kw["aar"], "aar", {"none", "twist-and-roll", "pitch-and-bounce"});
    o.aar = a == "none" ? AarCase::none : a == "twist-and-roll" ? AarCase::twist_and_roll : AarCase::pitch_and_bounce;
  }
  if (given("settle_time"))
    o.settle_time_s = bounded_number(
        kw, "settle_time", number_in(0, solver_schema().find("duration")->max, "s", "at most the longest [solver] duration"));
  if (given("ramp_in")) o.ramp_in = bounded_number(kw, "ramp_in", number_in(0, 1e5, "m", "a ramp-in distance"));
  if (given("allow_unstable_step")) o.unstable_step = flag_argument(kw["allow_unstable_step"], "allow_unstable_step");
  if (given("allow_long")) o.allow_long = flag_argument(kw["allow_long"], "allow_long");
  if (given("geometry")) o.geometry = text_argument(kw["geometry"], "geometry");  // as --geometry (docs/curving.md)
  return o;
}

namespace {

/// A result document's value as Python: objects as dicts (in their order),
/// arrays as lists, numbers as int or float (a NaN stays nan), null as None.
py::object python_value(const Json& v) {
  switch (v.type()) {
    case Json::value_t::object: {
      py::dict d;
      for (const auto& [key, value] : v.items()) d[py::str(key)] = python_value(value);
      return d;
    }
    case Json::value_t::array: {
      py::list l;
      for (const Json& e : v) l.append(python_value(e));
      return l;
    }
    case Json::value_t::string: return py::str(v.get_ref<const std::string&>());
    case Json::value_t::boolean: return py::bool_(v.get<bool>());
    case Json::value_t::number_integer: return py::int_(v.get<long long>());
    case Json::value_t::number_unsigned: return py::int_(v.get<unsigned long long>());
    case Json::value_t::number_float: return py::float_(v.get<double>());
    default: return py::none();
  }
}

}  // namespace

py::dict case_dict(const LoadedCase& lc, const CaseRun& c) {
  const RunOutput& out = c.output;
  // summary.json's document (core/case/case_result.hpp) without its reproduce
  // record: file, conditions, status, reason, steps, t_end, wall_seconds,
  // results, metrics, aar, aar_carbodies, ride; then what only Python has.
  py::dict r = python_value(summary_document(lc.spec, lc.kernel, c)).cast<py::dict>();
  r["kernel"] = lc.kernel;
  py::dict columns;  // the sweep row's value columns (sweep.csv)
  for (const auto& [k, v] : case_columns(c)) columns[py::str(k)] = v;
  r["columns"] = columns;
  // The listing's YMAX table (ymax.csv): empty if the run threw before it finished.
  py::dict ymax;
  const bool have = out.ymax.size() == static_cast<size_t>(2 * lc.model->nq);
  ymax["name"] = have ? state_names(*lc.model) : std::vector<std::string>{};
  ymax["ymax"] = array(have ? out.ymax : std::vector<double>{});
  ymax["tmax"] = array(have ? out.tmax : std::vector<double>{});
  r["ymax"] = ymax;
  return r;
}

void bind_run(py::class_<PyModel>& c) {
  c.def(
      "run",
      [](const PyModel& self, const py::object& every_arg, const py::object& channels, const py::object& progress,
         const py::kwargs& kw) {
        const auto every = static_cast<int>(whole_argument(every_arg, "every", 1, std::numeric_limits<int>::max()));
        const CaseOptions o = case_options(self, kw);
        std::vector<std::string> patterns;
        if (!channels.is_none()) patterns = texts_argument(channels, "channels");
        LoadedCase lc;
        CaseRun run;
        std::vector<HistoryChannel> chosen;
        std::vector<double> time;
        std::vector<std::vector<double>> values;
        std::optional<py::error_already_set> error;  // from the callback or a signal (Ctrl-C)
        std::atomic<bool> stop{false};
        {
          py::gil_scoped_release release;  // other Python threads run meanwhile
          std::unique_ptr<RailInput> rail;
          {
            std::lock_guard<std::mutex> lock(load_mutex());
            self.check_unchanged();
            lc = load_case(o);
            chosen = select_history_channels(*lc.model, patterns);
            rail = make_case_rail(lc.spec, *lc.model, o.ramp_in);
          }
          const MetricsOptions metrics = case_metrics_options(lc.spec, *lc.model, o.aar, settle_time(o));
          values.resize(chosen.size());
          CaseIo io;
          io.metrics = &metrics;
          io.every = every;
          io.stop = &stop;
          // As run_case's history rows: accelerations from the state derivative at the row's state.
          const bool accelerations = needs_acceleration(chosen);
          AccelerationProbe probe;
          io.sample = [&](double t, const std::vector<double>& y, const Data& d) {
            const double* ydot = accelerations ? probe(*lc.model, d, y).data() : nullptr;
            time.push_back(t);
            for (size_t k = 0; k < chosen.size(); ++k) values[k].push_back(chosen[k].value(y, d, ydot));
          };
          double next = 0.0;  // the callback at every percent (the GIL is taken for it)
          io.report = [&](double fraction) {
            if (fraction < next && fraction < 1.0) return;
            next = fraction + 0.01;
            py::gil_scoped_acquire acquire;
            try {
              if (PyErr_CheckSignals() != 0) throw py::error_already_set();
              if (!progress.is_none()) progress(fraction);
            } catch (py::error_already_set& e) {
              if (!error) error.emplace(std::move(e));
              stop = true;  // the run ends as `interrupted` at the next step
            }
          };
          run = run_case(lc.spec, *lc.model, *rail, io);
        }
        if (error) throw *error;
        py::dict r = case_dict(lc, run);
        py::dict history, units;
        for (size_t k = 0; k < chosen.size(); ++k) {
          history[py::str(chosen[k].name)] = array(values[k]);
          units[py::str(chosen[k].name)] = chosen[k].unit;
        }
        r["time"] = array(time);
        r["history"] = history;
        r["units"] = units;
        return r;
      },
      py::kw_only(), py::arg("every") = 100, py::arg("channels") = py::none(), py::arg("progress") = py::none(),
      "Runs one case as `railcar run` would with the same options (speed, duration, dt, track, track_params, "
      "numerics, set, kernel, aar, settle_time, ramp_in, allow_unstable_step, allow_long, geometry; every and channels "
      "as --every and --channels), the GIL released. progress(fraction) is called at every percent. Returns a "
      "dict: time and history (NumPy arrays, the rows history.csv would hold), units, ymax (the YMAX table), "
      "results, metrics, columns, aar, aar_carbodies, ride, file, status, reason, steps, t_end, wall_seconds, kernel, "
      "conditions: summary.json's document (less reproduce) and what only Python has.");
}

}  // namespace railcar::python
