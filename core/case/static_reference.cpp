#include "core/case/static_reference.hpp"

#include <map>

#include "core/assembler/metric_sources.hpp"
#include <stdexcept>

namespace railcar {

StaticReference static_reference(const Model& m, const EquilibriumResult& r) {
  StaticReference ref;
  if (!r.found) {
    // The metrics name the fallback (total weight / wheels) themselves; say why it is used.
    ref.source = "the static-equilibrium solver found no rest: " + r.status;
    return ref;
  }
  std::map<std::string, double> force;
  // Connector names are unique; a wheel's load is its law's row 0 (the first of its rows).
  for (const ConnectorRest& c : r.connectors) force.emplace(c.name, c.force);
  for (const MetricSource& w : metric_sources(m, MetricRole::wheel_load)) {
    const auto f = force.find(w.name);
    if (f == force.end()) throw std::logic_error("static reference: no rest force for wheel '" + w.name + "'");
    ref.wheel_load.push_back(f->second);
  }
  ref.q = r.q;
  ref.source = "static equilibrium (" + r.status + ")";
  return ref;
}

StaticReference static_reference(const Model& m, const EquilibriumOptions& options) {
  return static_reference(m, static_equilibrium(m, options));
}

}  // namespace railcar
