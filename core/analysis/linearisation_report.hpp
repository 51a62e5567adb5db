// The modes report's text on its linearisation: how each law was linearised
// and what the figures are linear about. Printed by railcar modes,
// frequency-response and stability above their tables, and returned by the
// Python module's modes and frequency_response as `linearisation`.
#pragma once

#include <string>

#include "core/analysis/modes.hpp"

namespace railcar {

/// The lines that say how friction and the Stucki dampers were linearised
/// (printed by modes and frequency-response above their tables).
std::string linearisation_header(const Model& m, const ModalOptions& o);

/// The line that names what the figures below are linear about (linearised_about),
/// and, about rest, what that leaves out and that --amplitude adds it.
std::string linearisation_point(const Model& m, const ModalResult& r);

}  // namespace railcar
