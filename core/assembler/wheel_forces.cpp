#include "core/assembler/wheel_forces.hpp"

#include <algorithm>
#include <cmath>

#include "core/assembler/lateral_law_input.hpp"

namespace railcar {

namespace {

/// The body of a coordinate's first term (a connector to "ground" has terms on one body only).
int body_of_coordinate(const Model& m, int c) {
  const int k = m.coords.start[c];
  return k < m.coords.start[c + 1] ? m.body_of(m.coords.dof[k]) : -1;
}

/// The vertical contacts (role wheel_load) of the wheels of `body`, left and
/// right: the first on an odd rail channel, the first on an even one (index
/// into contacts; -1 none). The one pairing of a wheelset's law with its wheels.
void wheel_contacts(const Model& m, int body, const std::vector<MetricSource>& contacts, int (&out)[2]) {
  out[0] = out[1] = -1;
  for (size_t c = 0; c < contacts.size(); ++c) {
    const MetricSource& k = contacts[c];
    if (body < 0 || body_of_coordinate(m, k.coord) != body) continue;
    const int rail = m.batches[static_cast<size_t>(k.type)].rail[static_cast<size_t>(k.index)];
    if (rail < 0) continue;
    const int side = rail % 2 == 0 ? 1 : 0;  // rail channels: even right, odd left (history's rail.N.right/left)
    if (out[side] < 0) out[side] = static_cast<int>(c);
  }
}

}  // namespace

std::vector<WheelsetSource> wheelset_sources(const Model& m) {
  std::vector<WheelsetSource> out;
  const std::vector<MetricSource> contacts = metric_sources(m, MetricRole::wheel_load);
  for (const MetricSource& law : metric_sources(m, MetricRole::axle_lateral)) {
    if (connector_info(law.type).wheels == nullptr) continue;
    WheelsetSource w;
    w.law = law;
    w.name = law.name;
    const int body = body_of_coordinate(m, law.coord);
    if (body >= 0) w.body = m.body_names[static_cast<size_t>(body)];
    wheel_contacts(m, body, contacts, w.contact);
    out.push_back(w);
  }
  // Per-wheel laws: each body's wheel_load instances with a wheel_side hook,
  // paired as the contacts are (wheel_contacts: the first on an odd rail
  // channel is the left wheel, on an even one the right), so each wheel's V is
  // its own row 0.
  std::vector<int> seen;
  for (const MetricSource& k : contacts) {
    if (connector_info(k.type).wheel_side == nullptr) continue;
    const int body = body_of_coordinate(m, k.coord);
    if (body < 0 || std::find(seen.begin(), seen.end(), body) != seen.end()) continue;
    seen.push_back(body);
    WheelsetSource w;
    w.per_wheel = true;
    w.body = w.name = m.body_names[static_cast<size_t>(body)];
    wheel_contacts(m, body, contacts, w.contact);
    // Both wheels on this law's kind, else not a per-wheel wheelset (the
    // assembler's whole_wheel refuses any other wheel law on these wheels).
    if (w.contact[0] < 0 || w.contact[1] < 0) continue;
    bool both = true;
    for (int s = 0; s < 2; ++s) {
      w.wheel[s] = contacts[static_cast<size_t>(w.contact[s])];
      both = both && connector_info(w.wheel[s].type).wheel_side != nullptr;
    }
    if (!both) continue;
    w.law = w.wheel[0];
    out.push_back(w);
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> resolve_wheel_loads(Model& m) {
  std::vector<std::pair<std::string, std::string>> wrong;
  const std::vector<MetricSource> contacts = metric_sources(m, MetricRole::wheel_load);
  for (ConnectorBatch& b : m.batches) {
    const ConnectorTypeInfo& info = connector_info(b.type);
    b.load_from.clear();
    if (b.count == 0 || info.reads_wheel_loads == nullptr) continue;
    for (int i = 0; i < b.count; ++i) {
      if (!info.reads_wheel_loads(b.law[static_cast<size_t>(i)])) continue;
      if (b.load_from.empty()) b.load_from.assign(static_cast<size_t>(b.count) * 4, -1);
      int side[2];
      wheel_contacts(m, body_of_coordinate(m, b.coord[static_cast<size_t>(i * b.rows_per)]), contacts, side);
      if (side[0] < 0 || side[1] < 0) {
        wrong.emplace_back(b.names[static_cast<size_t>(i)],
                           std::string("reads its wheels' loads, but its body (a) has no vertical wheel contact (") +
                               "a wheel_rail_contact) on its " + (side[0] < 0 ? "left" : "right") + " rail");
        continue;
      }
      bool ordered = true;
      for (int s = 0; s < 2; ++s) {
        const MetricSource& k = contacts[static_cast<size_t>(side[s])];
        // The kernels evaluate the types in list order: the load must be known first.
        if (static_cast<int>(k.type) >= static_cast<int>(b.type)) {
          wrong.emplace_back(b.names[static_cast<size_t>(i)], "reads the load of '" + k.name + "', whose type " +
                                                                  connector_info(k.type).name +
                                                                  " is evaluated after its own");
          ordered = false;
        }
      }
      if (!ordered) continue;  // both sources or none (ConnectorBatch::loads reads the first)
      for (int s = 0; s < 2; ++s) {
        const MetricSource& k = contacts[static_cast<size_t>(side[s])];
        b.load_from[static_cast<size_t>(i) * 4 + 2 * s] = static_cast<int>(k.type);
        b.load_from[static_cast<size_t>(i) * 4 + 2 * s + 1] = k.offset;
      }
    }
  }
  return wrong;
}

namespace {

/// A connector's rows' coordinate terms, R of them.
template <int R>
void row_terms(const Model& m, const MetricSource& c, CoordinateTerms (&rows)[R]) {
  const ConnectorBatch& b = m.batches[static_cast<size_t>(c.type)];
  for (int r = 0; r < R; ++r) rows[r] = coordinate_terms(m, b.coord[static_cast<size_t>(c.offset + r)]);
}

/// A per-wheel law's vertical rail channel (uses_rail), -1 without.
int vertical_rail_of(const Model& m, const MetricSource& c) {
  const ConnectorBatch& b = m.batches[static_cast<size_t>(c.type)];
  return connector_info(c.type).uses_rail ? b.rail[static_cast<size_t>(c.index)] : -1;
}

/// The wheelset's WheelPairForces from its two wheels' sides.
WheelPairForces paired(const WheelSideForces (&s)[2]) {
  WheelPairForces f{{s[0].lateral, s[1].lateral},
                    {s[0].vertical, s[1].vertical},
                    {s[0].contact_angle, s[1].contact_angle},
                    s[0].flange_angle,
                    s[0].friction,
                    {s[0].beyond_table, s[1].beyond_table}};
  return f;
}

}  // namespace

WheelSideForces wheel_side_at(const Model& m, const MetricSource& wheel, const double* y, const Data* d) {
  const ConnectorBatch& b = m.batches[static_cast<size_t>(wheel.type)];
  CoordinateTerms rows[4];
  row_terms<4>(m, wheel, rows);
  const LawInput<4> in = law_input<4>(rows, y, static_cast<size_t>(m.nq), d, vertical_rail_of(m, wheel),
                                      b.lateral_rail[static_cast<size_t>(wheel.index)]);
  return connector_info(wheel.type).wheel_side(b.p(wheel.index), b.law[static_cast<size_t>(wheel.index)], in);
}

WheelPairForces law_wheels(const Model& m, const WheelsetSource& w, const double* y, const Data* d) {
  if (w.per_wheel) {
    const WheelSideForces s[2] = {wheel_side_at(m, w.wheel[0], y, d), wheel_side_at(m, w.wheel[1], y, d)};
    return paired(s);
  }
  const MetricSource& law = w.law;
  const ConnectorBatch& b = m.batches[static_cast<size_t>(law.type)];
  CoordinateTerms rows[2];
  row_terms<2>(m, law, rows);
  // The axle's rails and curve as the kernels give them (lateral_law_input), so
  // that the wheels' forces are the run's on alignment, gauge variation and curves.
  const LawInput<2> in =
      lateral_law_input(rows, y, static_cast<size_t>(m.nq), d, b.lateral_rail[static_cast<size_t>(law.index)],
                        b.loads(law.index));
  return connector_info(law.type).wheels(b.p(law.index), b.law[static_cast<size_t>(law.index)], in);
}

WheelPairForces wheelset_rest(const Model& m, const WheelsetSource& w) {
  if (w.per_wheel) {
    WheelSideForces s[2];
    for (int k = 0; k < 2; ++k) {
      const ConnectorBatch& b = m.batches[static_cast<size_t>(w.wheel[k].type)];
      s[k] = connector_info(b.type).wheel_side(b.p(w.wheel[k].index), b.law[static_cast<size_t>(w.wheel[k].index)],
                                               LawInput<4>{});
    }
    return paired(s);
  }
  const ConnectorBatch& b = m.batches[static_cast<size_t>(w.law.type)];
  return connector_info(b.type).wheels(b.p(w.law.index), b.law[static_cast<size_t>(w.law.index)], LawInput<2>{});
}

BeyondTableProbe::BeyondTableProbe(const Model& m, const WheelsetSource& w) {
  const MetricSource& law = w.law;
  const ConnectorTypeInfo& info = connector_info(law.type);
  const ConnectorBatch& b = m.batches[static_cast<size_t>(law.type)];
  p_ = b.p(law.index);
  mode_ = b.law[static_cast<size_t>(law.index)];
  rail_ = b.lateral_rail[static_cast<size_t>(law.index)];  // no loads: the placement reads the coordinates, rails and curve
  speed_slot_ = info.speed_slot;
  nq_ = static_cast<size_t>(m.nq);
  if (w.per_wheel) {
    wheel_hook_ = info.wheel_beyond_table;
    for (int s = 0; s < 2; ++s) {
      const MetricSource& c = w.wheel[s];
      const ConnectorBatch& cb = m.batches[static_cast<size_t>(c.type)];
      row_terms<4>(m, c, wheels_[s].rows);
      wheels_[s].p = cb.p(c.index);
      wheels_[s].mode = cb.law[static_cast<size_t>(c.index)];
      wheels_[s].vertical_rail = vertical_rail_of(m, c);
      wheels_[s].rail = cb.lateral_rail[static_cast<size_t>(c.index)];
    }
    return;
  }
  hook_ = info.beyond_table;
  row_terms<2>(m, law, rows_);
}

double BeyondTableProbe::speed() const { return speed_slot_ < 0 ? std::nan("") : p_[speed_slot_]; }

WheelsetForces wheelset_forces(const Model& m, const WheelsetSource& w, const std::vector<MetricSource>& contacts,
                               const double* y, const Data& d) {
  const WheelPairForces f = law_wheels(m, w, y, &d);
  WheelsetForces out{};
  for (int s = 0; s < 2; ++s) {
    out.lateral[s] = f.lateral[s];
    out.contact_angle[s] = f.contact_angle[s];
    out.from_contact[s] = w.contact[s] >= 0;
    out.beyond_table[s] = f.beyond_table[s];
    // V: the vertical contact's load plus the creep force's vertical part that the lateral law does
    // not apply (WheelPairForces::creep_vertical), else the law's own vertical force (which has it).
    out.vertical[s] = out.from_contact[s] ? *contacts[static_cast<size_t>(w.contact[s])].force(d) + f.creep_vertical[s]
                                          : f.vertical[s];
  }
  out.flange_angle = f.flange_angle;
  out.friction = f.friction;
  return out;
}

}  // namespace railcar
