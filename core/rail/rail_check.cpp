#include "core/rail/rail_check.hpp"

#include <exception>
#include <string>

#include "core/plugins/builtin_rail.hpp"
#include "core/rail/profile_rail.hpp"

namespace railcar {

// The generator's message already starts with the generator key's position
// (make_generator_rail); it is kept whole, without repeating the position.
void check_generator_rail(const AssemblySpec& spec, const Model& m, Diagnostics& diag) {
  // A track needs something on it: blamed on the key that asked for it.
  if (m.axle_x.empty() && rail_needs_axles(spec.rail)) {
    const bool generator = !spec.rail.generator.empty();
    diag.error(generator ? spec.rail.generator_pos : spec.rail.type_pos, "rail",
               std::string("key '") + (generator ? "generator" : "type") + "': '" +
                   (generator ? spec.rail.generator : spec.rail.type) +
                   "' needs at least one axle on the rails, and the car has none (no wheel_rail_contact)");
    return;
  }
  if (spec.rail.generator.empty()) return;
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
