// railcar._railcar, the extension under the Python package railcar
// (python/railcar/__init__.py re-exports it; docs/python.md).
#include <pybind11/pybind11.h>

#include "python/src/bindings.hpp"

PYBIND11_MODULE(_railcar, m) {
  m.doc() = "railcar: railway freight-car dynamics (docs/python.md)";
  railcar::python::bind_errors(m);
  railcar::python::bind_model(m);
  railcar::python::bind_sweep_plan(m);
}
