#include "core/assembler/wheel_forces.hpp"

#include "core/assembler/lateral_law_input.hpp"

namespace railcar {

namespace {

/// The body of a coordinate's first term (a connector to "ground" has terms on one body only).
int body_of_coordinate(const Model& m, int c) {
  const int k = m.coords.start[c];
  return k < m.coords.start[c + 1] ? m.body_of(m.coords.dof[k]) : -1;
}

}  // namespace

std::vector<WheelsetSource> wheelset_sources(const Model& m) {
  std::vector<WheelsetSource> out;
  const std::vector<MetricSource> contacts = metric_sources(m, MetricRole::wheel_load);
  for (const MetricSource& law : metric_sources(m, MetricRole::axle_lateral)) {
    if (connector_info(law.type).wheels == nullptr) continue;
    WheelsetSource w;
    w.law = law;
    const int body = body_of_coordinate(m, law.coord);
    if (body >= 0) w.body = m.body_names[static_cast<size_t>(body)];
    for (size_t c = 0; c < contacts.size(); ++c) {
      const MetricSource& k = contacts[c];
      if (body < 0 || body_of_coordinate(m, k.coord) != body) continue;
      const int rail = m.batches[static_cast<size_t>(k.type)].rail[static_cast<size_t>(k.index)];
      if (rail < 0) continue;
      const int side = rail % 2 == 0 ? 1 : 0;  // rail channels: even right, odd left (history's rail.N.right/left)
      if (w.contact[side] < 0) w.contact[side] = static_cast<int>(c);
    }
    out.push_back(w);
  }
  return out;
}

WheelPairForces law_wheels(const Model& m, const MetricSource& law, const double* y, const Data* d) {
  const ConnectorBatch& b = m.batches[static_cast<size_t>(law.type)];
  const CoordinateTerms rows[2] = {coordinate_terms(m, b.coord[static_cast<size_t>(law.offset)]),
                                   coordinate_terms(m, b.coord[static_cast<size_t>(law.offset + 1)])};
  // The axle's rails and curve as the kernels give them (lateral_law_input), so
  // that the wheels' forces are the run's on alignment, gauge variation and curves.
  const LawInput<2> in = lateral_law_input(rows, y, static_cast<size_t>(m.nq), d, b.rail[static_cast<size_t>(law.index)]);
  return connector_info(law.type).wheels(b.p(law.index), b.law[static_cast<size_t>(law.index)], in);
}

WheelsetForces wheelset_forces(const Model& m, const WheelsetSource& w, const std::vector<MetricSource>& contacts,
                               const double* y, const Data& d) {
  const WheelPairForces f = law_wheels(m, w.law, y, &d);
  WheelsetForces out{};
  for (int s = 0; s < 2; ++s) {
    out.lateral[s] = f.lateral[s];
    out.contact_angle[s] = f.contact_angle[s];
    out.from_contact[s] = w.contact[s] >= 0;
    out.beyond_table[s] = f.beyond_table[s];
    out.vertical[s] = out.from_contact[s] ? *contacts[static_cast<size_t>(w.contact[s])].force(d) : f.vertical[s];
  }
  out.flange_angle = f.flange_angle;
  out.friction = f.friction;
  return out;
}

}  // namespace railcar
