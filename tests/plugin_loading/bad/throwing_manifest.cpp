// A plugin whose manifest factory throws.
#include <stdexcept>

#include "railcar/plugin.hpp"

namespace {
railcar::plugin::Manifest manifest() { throw std::runtime_error("manifest exploded on purpose"); }
}  // namespace

RAILCAR_PLUGIN(manifest)
