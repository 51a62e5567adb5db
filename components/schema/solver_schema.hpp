// The numbers of an assembly's [solver] table, declared like a component's
// parameters so that the same bounds validate them and appear in
// docs/components.md. (`numerics` is a choice, read by the loader.)
#pragma once

#include "components/schema/parameter_spec.hpp"

namespace railcar {

const ComponentSchema& solver_schema();

}  // namespace railcar
