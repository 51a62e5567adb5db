// A connector law with one defect in what it declares, chosen by BAD_SCHEMA
// (tests/plugin_loading/CMakeLists.txt builds one library per defect): the host
// must refuse each at load, naming the plugin (core/plugins/plugin_registry.cpp).
#include <cmath>
#include <limits>

#include "railcar/plugin.hpp"

namespace {
using namespace railcar;
double force(const double* p, double d, double, double*) { return p[0] * d; }
plugin::Manifest manifest() {
  plugin::ConnectorLaw l;
  l.name = "bad_schema_law";
  l.version = "0.1";
  ParameterSpec k = with_default("stiffness", "N/m", 1e6, 0, 1e9, "K");
  ParameterSpec c = with_default("damping", "N s/m", 0, 0, 1e6, "C");
#if BAD_SCHEMA == 1
  l.memory_slots = 2000000000;  // 16 GB per connector
#elif BAD_SCHEMA == 2
  k.fallback = 2e9;  // outside its own range
#elif BAD_SCHEMA == 3
  k.max = std::numeric_limits<double>::quiet_NaN();
#elif BAD_SCHEMA == 4
  c.key = "stiffness";  // twice
#elif BAD_SCHEMA == 5
  c.key = "point";  // a connector's structural key
#endif
  l.schema = {"", ComponentKind::connector, "a law with a defect", {k, c}};
  l.force = &force;
  return {"bad_schema", "0.1", {}, {l}};
}
}  // namespace

RAILCAR_PLUGIN(manifest)
