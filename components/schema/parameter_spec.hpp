// The parameter schema moved to the public header directory (plugins declare
// their parameters with the same types); kept so that existing includes work.
#pragma once

#include "railcar/parameter_spec.hpp"
