// Plugin connector laws: the interface between the loader (ours) and the
// assembler and force kernel (the lead's), MuJoCo style: a plugin connector is
// evaluated once per instance, after the built-in loops, through its law's
// plain function pointer.
//
// What the loader guarantees (core/loader/toml_loader.cpp):
//  - A [[connector]] whose `type` is no built-in component type is looked up
//    here (loading the library of that name from the search path if needed).
//    Its keys are validated exactly like a built-in connector's (structural
//    keys name, type, a, b, point, direction; then the law's schema: required,
//    ranges, whole numbers; same messages, same file:line:col format), and the
//    law's own check() runs on the values.
//  - It is stored in AssemblySpec::plugin_connectors, NOT in
//    AssemblySpec::connectors (so an assembler that does not know plugin
//    connectors never sees one), as a PluginConnectorSpec:
//      base.name, base.pos, base.position (the point, car frame), base.a,
//      base.b ("ground" allowed), base.direction, base.a_pos, base.b_pos as for
//      a built-in connector; base.entry == nullptr (do not call base.type());
//      law: the resolved law; params: the values in law->schema.parameters
//      order with defaults filled in, ready for law->law->force.
//  - Names are unique across connectors and plugin connectors;
//    [options] omit_types may name a plugin type.
//
// What the assembler and kernel are expected to do (the lead's part):
//  - Compile each PluginConnectorSpec like a one-axis built-in connector (one
//    row, d = u_b(point) - u_a(point) along `direction`), keeping per instance:
//    params (copied: a flat array), memory_slots doubles of memory (zero at the
//    start of a run; the memory commit rule of the numerics is the kernel's
//    choice, docs/model.md), and the law pointer `law->law->force`.
//  - After the built-in loops, for each instance:
//      F = force(params, d, d_rate, memory);  then Q[dof] -= coeff * F
//    (+F on body a, -F on body b, as every built-in connector).
//  - force must not throw (plugin.hpp says so); a kernel that wants to be
//    defensive can wrap the plugin loop in one try/catch and report
//    law->label() (the type, plugin and library).
//  - Keep `law` (a pointer into the process-wide registry) in the Model: the
//    registry never unloads libraries, so the pointer stays valid for the
//    process lifetime; law->owner also keeps the library loaded.
//  - Until that lands, cli/railcar_main.cpp refuses an assembly with
//    plugin connectors ("the force kernel does not evaluate plugin connectors
//    yet") rather than silently dropping them; remove that check with it.
#pragma once

#include <string>

#include "core/plugins/plugin_registry.hpp"
#include "core/spec/assembly_spec.hpp"

namespace railcar {

/// The plugin connector law of TOML type `type` in the process-wide registry,
/// loading the library named `type` from the search path if no loaded plugin
/// provides it; nullptr if none does. Throws PluginError if a library fails to
/// load (see PluginRegistry).
inline const PluginConnectorLaw* find_plugin_connector_law(const std::string& type) {
  return plugin_registry().connector_law(type);
}

}  // namespace railcar
