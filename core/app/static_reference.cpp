#include "core/app/static_reference.hpp"

#include <map>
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
  for (const ConnectorRest& c : r.connectors)
    if (c.type == "wheel_rail_contact") force[c.name] = c.force;
  const ConnectorBatch& w = m.batch(ConnectorType::wheel_rail_contact);
  for (int i = 0; i < w.count; ++i) {
    const auto f = force.find(w.names[i]);
    if (f == force.end())
      throw std::logic_error("static reference: no rest force for wheel '" + w.names[i] + "'");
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
