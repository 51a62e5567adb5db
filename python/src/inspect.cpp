// What a Model holds, as Python values (the content of `railcar describe`):
// the DOFs and states, bodies, connectors and constraints with their
// parameters and source positions, the parameters by the dotted paths `set`
// takes, the [solver] and [rail] settings, the history channels and the weight.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/plotting/history_channels.hpp"
#include "core/assembler/total_weight.hpp"
#include "core/plugins/plugin_registry.hpp"
#include "core/run/run.hpp"
#include "python/src/bindings.hpp"
#include "python/src/model.hpp"

namespace py = pybind11;

namespace railcar::python {

namespace {

py::dict parameter_dict(const ParameterValues& v) {
  py::dict d;
  for (const auto& [k, x] : v.numbers) d[py::str(k)] = x;
  for (const auto& [k, w] : v.words) d[py::str(k)] = w;
  return d;
}

std::string where(const SourcePos& p) { return p.file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column); }

py::tuple point(const Eigen::Vector3d& p) { return py::make_tuple(p.x(), p.y(), p.z()); }

py::dict connector_dict(const ComponentSpec& c, const std::string& type, const ParameterValues& values, bool plugin) {
  py::dict d;
  d["name"] = c.name;
  d["type"] = type;
  d["plugin"] = plugin;
  d["a"] = c.a;
  d["b"] = c.b;
  d["rail"] = c.rail;
  d["direction"] = c.direction;
  d["point"] = point(c.position);
  d["parameters"] = parameter_dict(values);
  d["source"] = where(c.pos);
  return d;
}

}  // namespace

void bind_inspect(py::class_<PyModel>& c) {
  c.def_property_readonly(
       "dofs", [](const PyModel& s) { return s.model().dof_names; }, "the DOF names, in state order")
      .def_property_readonly(
          "independent_dofs",
          [](const PyModel& s) {
            std::vector<std::string> names;
            for (int k : s.model().indep_full) names.push_back(s.model().dof_names[static_cast<size_t>(k)]);
            return names;
          },
          "the independent DOFs (the others follow from constraints)")
      .def_property_readonly(
          "states", [](const PyModel& s) { return state_names(s.model()); },
          "the 2 nq state names: the DOFs, then '<dof>.rate' (the YMAX table's rows)")
      .def_property_readonly(
          "bodies",
          [](const PyModel& s) {
            py::list l;
            for (const ComponentSpec& b : s.spec().bodies) {
              py::dict d;
              d["name"] = b.name;
              d["type"] = b.type();
              d["position"] = point(b.position);
              d["parameters"] = parameter_dict(b.values);
              d["source"] = where(b.pos);
              l.append(d);
            }
            return l;
          },
          "one dict per body: name, type, position [m], parameters (defaults filled in), source")
      .def_property_readonly(
          "connectors",
          [](const PyModel& s) {
            py::list l;
            for (const ComponentSpec& k : s.spec().connectors) l.append(connector_dict(k, k.type(), k.values, false));
            for (const PluginConnectorSpec& k : s.spec().plugin_connectors)
              l.append(connector_dict(k.base, k.law->type, k.base.values, true));
            return l;
          },
          "one dict per connector: name, type, plugin, a, b, rail, direction, point [m], parameters, source")
      .def_property_readonly(
          "constraints",
          [](const PyModel& s) {
            py::list l;
            for (const ComponentSpec& k : s.spec().constraints) {
              py::dict d;
              d["name"] = k.name;
              d["type"] = k.type();
              d["sideframe"] = k.sideframe;
              d["wheelsets"] = k.wheelsets;
              d["source"] = where(k.pos);
              l.append(d);
            }
            return l;
          })
      .def_property_readonly(
          "parameters",
          [](const PyModel& s) {
            // By the paths `set` takes: a truck's bodies and connectors by their suffixed names.
            py::dict d;
            const SolverSpec& v = s.spec().solver;
            d["solver.numerics"] = v.numerics;
            d["solver.gravity"] = v.gravity;
            d["solver.step"] = v.step;
            d["solver.duration"] = v.duration;
            d["solver.speed"] = v.speed;
            d["solver.start"] = v.start;
            for (const ComponentSpec& b : s.spec().bodies)
              for (const auto& [k, x] : parameter_dict(b.values)) d[py::str("body." + b.name + "." + k.cast<std::string>())] = x;
            for (const ComponentSpec& b : s.spec().connectors)
              for (const auto& [k, x] : parameter_dict(b.values))
                d[py::str("connector." + b.name + "." + k.cast<std::string>())] = x;
            for (const PluginConnectorSpec& b : s.spec().plugin_connectors)
              for (const auto& [k, x] : parameter_dict(b.base.values))
                d[py::str("connector." + b.base.name + "." + k.cast<std::string>())] = x;
            return d;
          },
          "every component parameter and [solver] setting in force, keyed by its dotted --set path")
      .def_property_readonly(
          "rail",
          [](const PyModel& s) {
            const RailSpec& r = s.spec().rail;
            py::dict d;
            if (r.generator.empty()) {
              d["type"] = r.type;
              d["track_class"] = r.track_class;
              d["seed"] = r.seed;
              d["amplitude"] = r.amplitude;
              d["period"] = r.period;
            } else {
              d["generator"] = r.generator;
              d["parameters"] = parameter_dict(r.generator_values);
            }
            return d;
          },
          "the [rail] table in force: a built-in type and its keys, or a generator and its parameters")
      .def_property_readonly(
          "channels",
          [](const PyModel& s) {
            py::dict d;
            for (const HistoryChannel& h : all_history_channels(s.model())) d[py::str(h.name)] = h.unit;
            return d;
          },
          "every history channel the run can record, name -> unit (docs/cli.md, history.csv)")
      .def_property_readonly(
          "total_weight", [](const PyModel& s) { return total_weight(s.model()); }, "the car's weight [N]")
      .def_property_readonly(
          "files",
          [](const PyModel& s) {
            py::dict d;
            for (const auto& [path, hash] : s.files()) d[py::str(path)] = hash;
            return d;
          },
          "the files the load read, path -> FNV-1a hash of their bytes then (summary.json's reproduce.files); "
          "a use that finds one changed raises BadInput")
      .def_property_readonly("description", [](const PyModel& s) { return s.spec().description; });
}

}  // namespace railcar::python
