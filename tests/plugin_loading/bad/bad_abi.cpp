// A plugin built against a different ABI: version 999 (or, as old_abi, the
// previous version) under the fixed alias.
// Its manifest alias exists too and would crash if called (it is never called:
// the host must refuse the library on the version alone).
#include <cstdint>
#include <cstdlib>

#include "railcar/plugin.hpp"

namespace {
// old_abi (OLD_ABI defined): the version before this one, a plugin built
// against the previous railcar (ABI 5 before RailProfile::sample_lane_rows).
#ifdef OLD_ABI
const std::uint32_t version = railcar::plugin::kAbiVersion - 1;
#else
const std::uint32_t version = 999;
#endif
railcar::plugin::Manifest manifest() { std::abort(); }
}  // namespace

BOOST_DLL_ALIAS(version, railcar_plugin_abi_version)
BOOST_DLL_ALIAS(manifest, railcar_plugin_manifest)
