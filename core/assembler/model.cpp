#include "core/assembler/model.hpp"

namespace railcar {

int Model::dof(const std::string& name) const {
  for (int k = 0; k < nq; ++k)
    if (dof_names[k] == name) return k;
  return -1;
}

std::pair<ConnectorType, int> Model::connector(const std::string& name) const {
  for (const auto& b : batches)
    for (int i = 0; i < b.count; ++i)
      if (b.names[i] == name) return {b.type, i};
  return {ConnectorType::count, -1};
}

Data::Data(const Model& m)
    : slip(m.slider_count, 0.0),
      slip_trial(m.slider_count, 0.0),
      slip_rate(m.slider_count, 0.0),
      qdd_prev(m.nq, 0.0),
      rail_z(m.rail_channels, 0.0),
      rail_zd(m.rail_channels, 0.0),
      Qi(m.ni, 0.0),
      qddi(m.ni, 0.0),
      coord_x(m.coords.count, 0.0),
      coord_v(m.coords.count, 0.0),
      coord_f(m.coords.count, 0.0),
      plugin_memory(m.plugin_connectors.memory_start.back(), 0.0),
      plugin_force(m.plugin_connectors.count, 0.0) {
  for (size_t t = 0; t < force.size(); ++t) force[t].assign(m.batches[t].count * m.batches[t].rows_per, 0.0);
  if (static_cast<int>(m.slip0.size()) == m.slider_count) slip = slip_trial = m.slip0;
}

}  // namespace railcar
