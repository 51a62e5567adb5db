#include "core/rail/rail_check.hpp"

#include <exception>
#include <string>

#include "core/rail/profile_rail.hpp"

namespace railcar {

// The generator's message already starts with the generator key's position
// (make_generator_rail); it is kept whole, without repeating the position.
void check_generator_rail(const AssemblySpec& spec, const Model& m, Diagnostics& diag) {
  if (spec.rail.generator.empty() || m.axle_x.empty()) return;
  try {
    (void)make_generator_rail(spec.rail, spec.solver, m.axle_x);
  } catch (const std::exception& e) {
    const SourcePos& at = spec.rail.generator_pos;
    const std::string prefix =
        at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": error: rail: ";
    std::string what = e.what();
    if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
    diag.error(at, "rail", what);
  }
}

}  // namespace railcar
