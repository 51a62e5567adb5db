// railcar._railcar.Chapter11Study: `railcar chapter11` as a library
// (core/studies/chapter11_study.hpp) for railcar.chapter11
// (python/railcar/chapter11.py): the command's study (the regimen, loads,
// every regime and load's sweep planned), any case run alone with the GIL
// released, its row and files handed back as bytes (core/studies/sweep_row.hpp,
// core/output/case_files.hpp: the doubles' own bytes, so rows and files from
// a Dask worker write the same text), and the command's report written from them.
#include <atomic>
#include <memory>
#include <optional>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/studies/chapter11_study.hpp"
#include "core/util/exit_codes.hpp"
#include "python/src/bindings.hpp"
#include "python/src/model.hpp"

namespace py = pybind11;

namespace railcar::python {

namespace {

/// The study, and with `output` the staging folder of its --out DIR (made
/// before any case runs, as the command makes it: an unwritable DIR fails first).
struct PyChapter11 {
  std::unique_ptr<Chapter11Study> study;
  std::unique_ptr<StagedOutput> out;
  bool finished = false;
};

}  // namespace

void bind_chapter11(py::module_& m) {
  py::class_<PyChapter11, std::shared_ptr<PyChapter11>>(m, "Chapter11Study",
                                                        "The cases of the Chapter XI regimen, planned as `railcar "
                                                        "chapter11` plans them (internal: railcar.chapter11 uses it).")
      .def(py::init([](const std::string& car, const std::string& empty, const std::string& loaded,
                       const std::string& loads, const std::string& regimes, const std::string& regimen,
                       const std::string& out, bool force, bool output) {
             Chapter11Options o;
             o.car = car;
             o.empty = empty;
             o.loaded = loaded;
             o.loads = loads;
             o.regimes = regimes;
             o.regimen = regimen;
             o.out = out;
             o.force = force;
             o.quiet = true;
             auto s = std::make_shared<PyChapter11>();
             py::gil_scoped_release release;  // planning compiles (or finds) the kernels
             std::lock_guard<std::mutex> lock(load_mutex());
             s->study = std::make_unique<Chapter11Study>(o);
             if (output) s->out = std::make_unique<StagedOutput>(o.out, o.force);
             s->study->plan();
             return s;
           }),
           py::arg("car"), py::arg("empty"), py::arg("loaded"), py::arg("loads"), py::arg("regimes"),
           py::arg("regimen"), py::arg("out"), py::arg("force"), py::arg("output"))
      .def("__len__", [](const PyChapter11& s) { return s.study->size(); })
      .def_property_readonly(
          "inputs",
          [](const PyChapter11& s) {
            std::vector<std::pair<std::string, std::string>> v;
            for (const SweepInput& i : s.study->inputs_read()) v.emplace_back(i.what, i.bytes);
            return v;
          },
          "every file the plans read, (what, FNV-1a 64 hash): a worker's check that it sees the same files")
      .def(
          "run",
          [](const PyChapter11& s, size_t n, const std::shared_ptr<SweepStop>& stop) {
            if (n >= s.study->size())
              throw py::index_error("case " + std::to_string(n) + " of " + std::to_string(s.study->size()));
            std::string row, files;
            {
              py::gil_scoped_release release;
              CaseFiles f;
              append_row_bytes(row, s.study->run(n, stop ? &stop->flag : nullptr, &f));
              append_case_files_bytes(files, f);
            }
            return py::make_tuple(py::bytes(row), py::bytes(files));
          },
          py::arg("n"), py::arg("stop") = nullptr,
          "Runs case n alone (the GIL released): (its row's bytes, its files' bytes). A SweepStop, once set, "
          "ends the case at its next step (its row then says interrupted).")
      .def(
          "discard", [](PyChapter11& s) { s.out.reset(); },
          "Gives the report up (a stop, an error while the cases run): removes the staging folder, leaving "
          "the output folder as it was.")
      .def(
          "finish",
          [](PyChapter11& s, const std::vector<py::bytes>& rows, const std::vector<py::bytes>& files, unsigned jobs) {
            if (!s.out) throw std::logic_error("this Chapter11Study writes no output (output=False)");
            if (s.finished) throw std::logic_error("the report is written once");
            if (rows.size() != s.study->size() || files.size() != rows.size())
              throw std::logic_error("finish: one row and one files record per case");
            std::vector<SweepRow> all;
            for (size_t n = 0; n < rows.size(); ++n) {
              std::vector<SweepRow> got = rows_from_bytes(std::string_view(rows[n]));
              std::vector<CaseFiles> made = case_files_from_bytes(std::string_view(files[n]));
              if (got.size() != 1 || made.size() != 1 || got[0].index != n || made[0].index != n)
                throw std::runtime_error("finish: the bytes of case " + std::to_string(n) + " are not its row and files");
              s.study->write_case_files(got[0], made[0], *s.out);
              all.push_back(std::move(got[0]));
            }
            py::gil_scoped_release release;
            s.finished = true;
            return s.study->finish(s.study->in_case_order(std::move(all)), *s.out, false, {jobs, 0});
          },
          py::arg("rows"), py::arg("files"), py::arg("jobs"),
          "Writes each case's files and the report into the output folder, prints the report; the exit status "
          "(0 pass, 3 fail, 2 the previous output could not be removed).");
}

}  // namespace railcar::python
