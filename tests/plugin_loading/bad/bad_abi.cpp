// A plugin built against a different ABI: version 999 under the fixed alias.
// Its manifest alias exists too and would crash if called (it is never called:
// the host must refuse the library on the version alone).
#include <cstdint>
#include <cstdlib>

#include "railcar/plugin.hpp"

namespace {
const std::uint32_t version = 999;
railcar::plugin::Manifest manifest() { std::abort(); }
}  // namespace

BOOST_DLL_ALIAS(version, railcar_plugin_abi_version)
BOOST_DLL_ALIAS(manifest, railcar_plugin_manifest)
