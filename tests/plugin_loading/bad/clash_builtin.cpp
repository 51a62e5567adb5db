// A plugin that claims the built-in connector type "linear_spring".
#include "railcar/plugin.hpp"

namespace {
using namespace railcar;
double force(const double* p, double d, double, double*) { return p[0] * d; }
plugin::Manifest manifest() {
  plugin::ConnectorLaw l;
  l.name = "linear_spring";
  l.version = "0.1";
  l.schema = {"", ComponentKind::connector, "a second linear spring", {required("stiffness", "N/m", 0, kInf, "K")}};
  l.force = &force;
  return {"clash_builtin", "0.1", {}, {l}};
}
}  // namespace

RAILCAR_PLUGIN(manifest)
