// The weight the wheels carry at rest, from the assembled model: used by the
// run (wheel-load metrics) and by the static-equilibrium solver alike, so it
// sits with the model, below both.
#pragma once

#include "core/assembler/model.hpp"

namespace railcar {

/// Minus the sum of the gravity forces on the rigid vertical translations, by their
/// declared kind [N]. A mode's gravity term (weight_on_bending) is the same weight's
/// generalised force on the mode, not more weight, so it is left out.
double total_weight(const Model& m);

}  // namespace railcar
