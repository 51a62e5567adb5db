// railcar.BadInput: what the command line reports with exit status 2 (bad
// input: the loader's and assembler's `file:line:col: error:` lines, an option
// out of its bounds), raised with the same text. A ValueError, as NumPy and
// the standard library raise for a bad argument value.
#include <pybind11/pybind11.h>

#include "core/util/exit_codes.hpp"
#include "python/src/bindings.hpp"

namespace railcar::python {

void bind_errors(pybind11::module_& m) {
  pybind11::register_exception<BadInput>(m, "BadInput", PyExc_ValueError);
}

}  // namespace railcar::python
