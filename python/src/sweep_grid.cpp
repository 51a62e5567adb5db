// The grid of a sweep as `railcar sweep` makes it (core/app/sweep_grid.hpp:
// --vary, --vary-track, --seeds, --load-case, the same parsing, messages and
// point order), for railcar.sweep (python/railcar/sweep.py): each point's
// overrides as --set and --track-param texts, so that a case is exactly
// Model.run with them, wherever it runs (a thread, a Dask worker).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/app/exit_codes.hpp"
#include "core/app/sweep_grid.hpp"
#include "python/src/bindings.hpp"
#include "python/src/model.hpp"

namespace py = pybind11;

namespace railcar::python {

void bind_sweep_grid(py::module_& m) {
  m.def(
      "axis_values",
      [](const std::string& values) {
        SweepGridOptions go;
        go.vary = {"values=" + values};
        return parse_sweep_grid(go).vary.front().values;
      },
      py::arg("values"), "The values of a --vary axis, FIRST:LAST:STEP or A,B,C, as the command reads them (texts).");
  m.def(
      "sweep_grid",
      [](const PyModel& model, const std::string& track, const std::vector<std::string>& track_params,
         const std::vector<std::string>& vary, const std::vector<std::string>& vary_track, const std::string& seeds,
         const std::vector<std::string>& load_cases, double speeds) {
        SweepGridOptions go;
        go.vary = vary;
        go.vary_track = vary_track;
        go.seeds = seeds;
        go.load_cases = load_cases;
        CaseOptions base;
        base.file = model.file();
        base.load.sets = model.sets();
        base.load.track = track;
        base.load.track_params = track_params;
        SweepGrid grid;
        std::vector<GridPoint> points;
        {
          py::gil_scoped_release release;
          grid = parse_sweep_grid(go);
          if (grid_point_count(grid) * speeds > 100000) throw BadInput("sweep: more than 100000 cases (grid points x speeds)");
          if (!grid.seeds.empty()) {
            std::lock_guard<std::mutex> lock(load_mutex());
            base.kernel = "generic";  // only the spec is looked at
            check_seeds_apply(grid, load_case(base).spec);
          }
          points = grid_points(grid);
        }
        py::list out;
        for (const GridPoint& p : points) {
          const CaseOptions o = point_options(base, grid, p);
          py::dict d;
          d["values"] = grid_values(grid, p, true);
          d["sets"] = o.load.sets;
          d["track_params"] = o.load.track_params;
          d["group"] = p.group;
          out.append(d);
        }
        py::dict r;
        r["columns"] = grid_columns(grid, true);
        r["points"] = out;
        r["seeds"] = grid.seeds.size();
        return r;
      },
      py::arg("model"), py::arg("track"), py::arg("track_params"), py::arg("vary"), py::arg("vary_track"),
      py::arg("seeds"), py::arg("load_cases"), py::arg("speeds"),
      "The sweep's grid points (core/app/sweep_grid.hpp) with each point's --set and --track-param texts "
      "(internal: railcar.sweep uses it).");
}

}  // namespace railcar::python
