#include "python/src/model.hpp"

#include <filesystem>

#include <pybind11/stl.h>

#include "core/util/exit_codes.hpp"
#include "core/case/run_record.hpp"
#include "python/src/arguments.hpp"
#include "python/src/bindings.hpp"

namespace py = pybind11;

namespace railcar::python {

std::mutex& load_mutex() {
  static std::mutex m;
  return m;
}

PyModel::PyModel(std::string file, std::vector<std::string> sets) : file_(std::move(file)), sets_(std::move(sets)) {
  py::gil_scoped_release release;  // loading may run plugin code and the equilibrium's nothing: still, no GIL needed
  std::lock_guard<std::mutex> lock(load_mutex());
  loaded_ = std::make_shared<const AnalysisModel>(load_analysis_model(file_, sets_, "", {}));
  for (const std::string& f : assembly_files(loaded_->spec, loaded_->source_files)) files_.emplace_back(f, file_fnv1a64(f));
}

void PyModel::check_unchanged() const {
  for (const auto& [path, hash] : files_)
    if (file_fnv1a64(path) != hash)
      throw BadInput(path + ": changed on disk since railcar.load read it (this Model's dofs, bodies and parameters "
                     "are the file as it was then): load it again (railcar.load) to use the file as it is now");
}

void PyModel::set(const std::vector<std::string>& more) {
  check_unchanged();  // else the Model would change file under its old overrides without a word
  std::vector<std::string> all = sets_;
  all.insert(all.end(), more.begin(), more.end());
  PyModel checked(file_, all);  // throws before anything changes
  sets_ = std::move(all);
  loaded_ = checked.loaded_;
  files_ = checked.files_;
}

std::string value_text(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::float_>(v)) return py::repr(v).cast<std::string>();  // shortest text that reads back
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {  // a TOML array
    std::string s = "[";
    bool first = true;
    for (const py::handle& x : v) {
      s += (first ? "" : ", ") + (py::isinstance<py::str>(x) ? py::repr(x).cast<std::string>() : value_text(x));
      first = false;
    }
    return s + "]";
  }
  return py::str(v).cast<std::string>();  // int, numpy scalars
}

std::vector<std::string> key_value_texts(const py::handle& values, const char* what) {
  std::vector<std::string> texts;
  if (values.is_none()) return texts;
  if (py::isinstance<py::dict>(values)) {
    for (const auto& [k, v] : values.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k)) throw py::type_error(std::string(what) + ": expected str keys (dotted paths), got " + described(k));
      texts.push_back(without_nul(text_argument(k, what) + "=" + value_text(v), what));
    }
    return texts;
  }
  if (!py::isinstance<py::str>(values) && !py::isinstance<py::list>(values) && !py::isinstance<py::tuple>(values))
    throw py::type_error(std::string(what) + ": expected a dict {key: value} or a list of \"KEY=VALUE\" strings, got " +
                         described(values));
  return texts_argument(values, what);
}

std::vector<std::string> set_texts(const py::handle& set) { return key_value_texts(set, "set"); }

void bind_model(py::module_& m) {
  py::class_<PyModel> c(m, "Model",
                        "A car file with its --set overrides, loaded and validated as `railcar run` loads it "
                        "(railcar.load; docs/python.md).");
  c.def_property_readonly("file", &PyModel::file, "the car file, as given to load()")
      .def_property_readonly("sets", &PyModel::sets, "the overrides in force, as --set texts (PATH=VALUE), in order")
      .def(
          "set",
          [](PyModel& self, const py::object& set, const py::kwargs& kw) {
            if (kw.size()) throw py::type_error("Model.set: give the overrides as a dict (dotted paths are not keywords)");
            self.set(set_texts(set));
          },
          py::arg("set"),
          "Applies more overrides, validated like --set (later ones win); raises BadInput and leaves the model "
          "unchanged on bad input.")
      .def(
          "with_set",
          [](const PyModel& self, const py::object& set) {
            PyModel copy = self;
            copy.set(set_texts(set));
            return copy;
          },
          py::arg("set"), "A new Model with more overrides (this one unchanged).")
      .def("__repr__",
           [](const PyModel& self) {
             return "<railcar.Model '" + self.file() + "', " + std::to_string(self.model().nq) + " DOFs, " +
                    std::to_string(self.sets().size()) + " overrides>";
           })
      // Pickled as the file's absolute path and the overrides (a Dask worker loads it again).
      .def(py::pickle(
          [](const PyModel& self) {
            return py::make_tuple(std::filesystem::absolute(self.file()).string(), self.sets());
          },
          [](const py::tuple& t) {
            return PyModel(t[0].cast<std::string>(), t[1].cast<std::vector<std::string>>());
          }));
  m.def(
      "load",
      [](const py::object& path, const py::object& set) { return PyModel(path_argument(path, "path"), set_texts(set)); },
      py::arg("path"),
      py::arg("set") = py::none(),
      "Loads a car file (TOML) with overrides set={dotted.path: value} validated like --set; raises BadInput "
      "with the `file:line:col: error:` lines.");
  bind_inspect(c);
  bind_run(c);
  bind_analysis(c);
  bind_periodic(c);
}

}  // namespace railcar::python
