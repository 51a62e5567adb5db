#include "core/assembler/assembler.hpp"

#include "core/assembler/kernel_layout.hpp"
#include "core/assembler/wheel_forces.hpp"
#include "core/plugins/plugin_connectors.hpp"
#include "core/plugins/builtin_rail.hpp"
#include "components/bodies/rigid_carbody.hpp"
#include "components/connectors/row_kinematics.hpp"

#include <algorithm>
#include <map>


namespace railcar {

namespace {

struct BuiltBody {
  const ComponentSpec* spec;
  BodyModel model;
  int start;
};

/// The coordinate d = u_b - u_a, merged with an identical one already in the
/// table (same DOFs, same coefficients) or appended; repeated DOFs within it are
/// summed and zero sums dropped. Returns its index.
int add_coordinate(CoordinateTable& table, std::map<std::vector<std::pair<int, double>>, int>& known,
                   const AxisCoefficients* a, int a_start, const AxisCoefficients* b, int b_start) {
  std::map<int, double> row;
  if (a)
    for (size_t k = 0; k < a->dof.size(); ++k) row[a_start + a->dof[k]] -= a->coeff[k];
  if (b)
    for (size_t k = 0; k < b->dof.size(); ++k) row[b_start + b->dof[k]] += b->coeff[k];
  std::vector<std::pair<int, double>> terms;
  for (const auto& [dof, c] : row)
    if (c != 0.0) terms.emplace_back(dof, c);
  const auto it = known.find(terms);
  if (it != known.end()) return it->second;
  for (const auto& [dof, c] : terms) {
    table.dof.push_back(dof);
    table.coeff.push_back(c);
  }
  table.start.push_back(static_cast<int>(table.dof.size()));
  known.emplace(terms, table.count);
  return table.count++;
}


/// Something must carry the car (a wheel on a rail or a connector to the
/// ground), else it falls for ever; and the built-in rail inputs need an axle
/// to act on. Reported here, before a run, with the file's position.
void check_support(const AssemblySpec& spec, size_t axles, Diagnostics& diag) {
  bool grounded = axles > 0;
  for (const auto& c : spec.connectors) grounded = grounded || c.a == "ground" || c.b == "ground";
  for (const auto& c : spec.plugin_connectors) grounded = grounded || c.base.a == "ground" || c.base.b == "ground";
  if (!spec.bodies.empty() && !grounded)
    diag.error({spec.file, 1, 1}, "car",
               "nothing carries the car: no wheelset on a rail (wheel_rail_contact) and no connector to \"ground\"");
  if (spec.rail.generator.empty() && rail_needs_axles(spec.rail) && axles == 0 && grounded)
    diag.error({spec.file, 1, 1}, "rail",
               "rail type '" + spec.rail.type + "' needs at least one axle (a wheel_rail_contact), the car has none");
}

bool has_role(const ComponentSpec& b, const std::string& role) {
  const auto it = b.values.words.find("role");
  return it != b.values.words.end() && it->second == role;
}

/// Does a connector of `spec` (built-in or plugin) join the bodies named `x` and `y`?
bool connected(const AssemblySpec& spec, const std::string& x, const std::string& y) {
  auto joins = [&](const std::string& a, const std::string& b) { return (a == x && b == y) || (a == y && b == x); };
  for (const auto& c : spec.connectors)
    if (joins(c.a, c.b)) return true;
  for (const auto& c : spec.plugin_connectors)
    if (joins(c.base.a, c.base.b)) return true;
  return false;
}

/// The points of a carbody that declares none (docs/assembly-format.md): its
/// front end (x = +length / 2 from its position, where the body has a
/// `length`), the point over each of ITS bolsters (the bodies with role
/// "bolster" that a connector joins to it, in file order: a consist's other
/// car's bolsters are not under this body) and its rear end, on its centre
/// line at floor level, `floor_height` above its position (the centreplate
/// plane in the shipped cars): ride is judged on the floor, where the load and
/// any rider are, and the lateral motion of the floor under roll is that of a
/// point 1.35 m below the centre of gravity in the shipped cars, not 1.75 m.
std::vector<std::pair<std::string, Eigen::Vector3d>> default_points(const ComponentSpec& carbody,
                                                                   const AssemblySpec& spec) {
  std::vector<std::pair<std::string, Eigen::Vector3d>> out;
  const auto floor = carbody.values.numbers.find("floor_height");
  const double h = floor != carbody.values.numbers.end() ? floor->second : carbody::kDefaultFloorHeight_m;
  const Eigen::Vector3d p = carbody.position + Eigen::Vector3d(0.0, 0.0, h);
  const auto length = carbody.values.numbers.find("length");
  if (length != carbody.values.numbers.end())
    out.emplace_back("front_end", Eigen::Vector3d(p.x() + length->second / 2.0, p.y(), p.z()));
  for (const ComponentSpec& b : spec.bodies)
    if (has_role(b, "bolster") && connected(spec, carbody.name, b.name))
      out.emplace_back("over_" + b.name, Eigen::Vector3d(b.position.x(), p.y(), p.z()));
  if (length != carbody.values.numbers.end())
    out.emplace_back("rear_end", Eigen::Vector3d(p.x() - length->second / 2.0, p.y(), p.z()));
  return out;
}

/// Each body's points as coefficients on the full DOFs.
void add_points(const AssemblySpec& spec, const std::vector<BuiltBody>& bodies, Model& m) {
  for (size_t i = 0; i < bodies.size(); ++i) {
    const ComponentSpec& b = *bodies[i].spec;
    const bool carbody = has_role(b, "carbody");
    const auto points = !b.points.empty() || !carbody ? b.points : default_points(b, spec);
    for (const auto& [name, position] : points) {
      const PointKinematics k = bodies[i].model.point(position);
      BodyPoint p{b.name, name, position, carbody, {}, {}, {}, {}};
      for (size_t j = 0; j < k.vertical.dof.size(); ++j)
        p.vertical_dof.push_back(bodies[i].start + k.vertical.dof[j]), p.vertical_coeff.push_back(k.vertical.coeff[j]);
      for (size_t j = 0; j < k.lateral.dof.size(); ++j)
        p.lateral_dof.push_back(bodies[i].start + k.lateral.dof[j]), p.lateral_coeff.push_back(k.lateral.coeff[j]);
      m.points.push_back(std::move(p));
    }
  }
}

}  // namespace

std::optional<Model> assemble(const AssemblySpec& spec, Diagnostics& diag) {
  Model m;
  m.numerics = spec.solver.numerics == "listing" ? Numerics::listing : Numerics::exact;
  const double g = spec.solver.gravity;
  m.gravity = g;

  // ---- Bodies and DOF numbering, in the order of the spec (car file, then trucks).
  std::vector<BuiltBody> bodies;
  std::map<std::string, int> body_index;
  for (const auto& b : spec.bodies) {
    BuiltBody bb{&b, b.entry->build_body(b.values, b.position), m.nq};
    body_index[b.name] = static_cast<int>(bodies.size());
    m.body_names.push_back(b.name);
    m.body_dof_start.push_back(m.nq);
    m.body_x.push_back(b.position.x());
    m.body_dof_count.push_back(bb.model.size());
    for (const auto& d : bb.model.dofs) {
      m.dof_names.push_back(b.name + "." + d.name);
      m.dof_kinds.push_back(d.kind);
    }
    m.nq += bb.model.size();
    bodies.push_back(std::move(bb));
  }
  const int nq = m.nq;
  m.mass = Eigen::MatrixXd::Zero(nq, nq);
  Eigen::MatrixXd lag = Eigen::MatrixXd::Zero(nq, nq);
  m.stiffness.assign(nq, 0.0);
  m.damping.assign(nq, 0.0);
  m.gravity_force.assign(nq, 0.0);
  m.load_scale.assign(nq, 1.0);
  for (const auto& b : bodies) {
    const int n = b.model.size(), s = b.start;
    m.mass.block(s, s, n, n) = b.model.mass;
    lag.block(s, s, n, n) = b.model.lagged_mass;
    for (int k = 0; k < n; ++k) {
      m.stiffness[s + k] = b.model.stiffness(k);
      // Only where a body asks for it, so that the faithful cars keep their bits.
      if (b.model.gravity_stiffness(k) != 0.0) m.stiffness[s + k] += b.model.gravity_stiffness(k) * g;
      m.damping[s + k] = b.model.damping(k);
      m.gravity_force[s + k] = -(b.model.gravity_mass(k) * g);  // listing: - (MC * GRAV)
      m.load_scale[s + k] = b.model.load_scale(k);
    }
  }

  auto find_body = [&](const std::string& name, const SourcePos& at, const std::string& subject) -> const BuiltBody* {
    const auto it = body_index.find(name);
    if (it != body_index.end()) return &bodies[it->second];
    diag.error(at, subject, "unknown body '" + name + "'");
    return nullptr;
  };

  // ---- Constraints: each constraint component gives the rows of T that express
  // its subject's DOFs through other bodies' (components/constraints/).
  std::vector<int> dependent_of(nq, -1);  // full DOF -> row in the dependent list
  std::vector<std::map<int, double>> dep_rows;  // over full (independent) DOFs
  for (const auto& c : spec.constraints) {
    const std::string subject = "constraint '" + c.name + "'";
    const BuiltBody* sf = find_body(c.sideframe, c.refs_pos, subject);
    std::vector<PlacedBody> on;
    bool known = sf != nullptr;
    for (const auto& w : c.wheelsets)
      if (const BuiltBody* wb = find_body(w, c.refs_pos, subject))
        on.push_back({&wb->model, wb->start});
      else
        known = false;
    if (!known) continue;
    const ConstraintRows tie = c.entry->build_constraint({&sf->model, sf->start}, on, nq);
    if (!tie.error.empty()) {
      diag.error(c.refs_pos, subject, "body '" + c.sideframe + "': " + tie.error);
      continue;
    }
    for (int r = 0; r < static_cast<int>(tie.rows.size()); ++r) {
      const int full = sf->start + r;
      if (dependent_of[full] >= 0) {
        diag.error(c.pos, subject, "sideframe '" + c.sideframe + "' is constrained twice");
        continue;
      }
      dependent_of[full] = static_cast<int>(dep_rows.size());
      dep_rows.push_back(tie.rows[r]);
      m.dep_full.push_back(full);
    }
  }
  std::vector<int> indep_of(nq, -1);
  for (int k = 0; k < nq; ++k)
    if (dependent_of[k] < 0) {
      indep_of[k] = m.ni++;
      m.indep_full.push_back(k);
    }
  m.T = Eigen::MatrixXd::Zero(nq, m.ni);
  for (int k = 0; k < nq; ++k)
    if (indep_of[k] >= 0) m.T(k, indep_of[k]) = 1.0;
  for (size_t i = 0; i < dep_rows.size(); ++i) {
    for (const auto& [full, c] : dep_rows[i]) {
      if (indep_of[full] < 0) {
        diag.error(spec.constraints.front().pos, "constraint", "a constraint refers to a constrained DOF '" + m.dof_names[full] + "'");
        continue;
      }
      m.T(m.dep_full[i], indep_of[full]) = c;
      m.dep_col.push_back(indep_of[full]);
      m.dep_coef.push_back(c);
    }
    m.dep_start.push_back(static_cast<int>(m.dep_col.size()));
  }

  // ---- Reduced mass. exact: T^T M T. listing: without the lagged coupling and
  // without the inertia of constrained bodies (the listing's sideframes).
  Eigen::MatrixXd M = m.mass;
  if (m.numerics == Numerics::listing) {
    M -= lag;
    for (int full : m.dep_full) {
      M.row(full).setZero();
      M.col(full).setZero();
    }
    for (int r = 0; r < nq; ++r)
      for (int c = 0; c < nq; ++c)
        if (lag(r, c) != 0.0) {
          m.lag_row.push_back(r);
          m.lag_col.push_back(c);
          m.lag_value.push_back(lag(r, c));
        }
  }
  m.reduced_mass = m.T.transpose() * M * m.T;

  // Blocks: connected components of the reduced mass's sparsity, each factorised once.
  std::vector<int> block_of(m.ni, -1);
  for (int s = 0; s < m.ni; ++s) {
    if (block_of[s] >= 0) continue;
    std::vector<int> members{s}, stack{s};
    block_of[s] = s;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (int v = 0; v < m.ni; ++v)
        if (block_of[v] < 0 && (m.reduced_mass(u, v) != 0.0 || m.reduced_mass(v, u) != 0.0)) {
          block_of[v] = s;
          members.push_back(v);
          stack.push_back(v);
        }
    }
    std::sort(members.begin(), members.end());
    const int n = static_cast<int>(members.size());
    Eigen::MatrixXd Mb(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) Mb(i, j) = m.reduced_mass(members[i], members[j]);
    const Eigen::LLT<Eigen::MatrixXd> llt(Mb);
    if (llt.info() != Eigen::Success || Mb.diagonal().minCoeff() <= 0.0) {
      diag.error({spec.file, 1, 1}, "mass matrix",
                 "not positive definite on DOF '" + m.dof_names[m.indep_full[members.front()]] + "'");
      continue;
    }
    // 1x1 blocks keep the listing's COEFF = 1/m exactly; larger ones solve through the factor.
    const Eigen::MatrixXd inv = (n == 1) ? Eigen::MatrixXd::Constant(1, 1, 1.0 / Mb(0, 0))
                                         : Eigen::MatrixXd(llt.solve(Eigen::MatrixXd::Identity(n, n)));
    m.block_inv_start.push_back(static_cast<int>(m.block_inv.size()));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m.block_inv.push_back(inv(i, j));
    m.block_dof.insert(m.block_dof.end(), members.begin(), members.end());
    m.block_start.push_back(static_cast<int>(m.block_dof.size()));
  }

  // ---- Rail channels: wheelsets carrying a wheel/rail contact, front (largest x) first.
  std::vector<int> axle_bodies;
  for (const auto& c : spec.connectors)
    if (connector_info(c.entry->connector).uses_rail) {
      const auto it = body_index.find(c.a);
      if (it != body_index.end() && std::find(axle_bodies.begin(), axle_bodies.end(), it->second) == axle_bodies.end())
        axle_bodies.push_back(it->second);
    }
  std::stable_sort(axle_bodies.begin(), axle_bodies.end(),
                   [&](int x, int y) { return bodies[x].model.origin.x() > bodies[y].model.origin.x(); });
  for (int b : axle_bodies) m.axle_x.push_back(bodies[b].model.origin.x());
  m.rail_channels = 2 * static_cast<int>(axle_bodies.size());

  // ---- Connectors into their batches, their coordinates into the shared table.
  std::map<std::vector<std::pair<int, double>>, int> known_coordinates;
  std::vector<char> rated(0);
  // `needs_rate`: some connector on this coordinate reads its rate.
  auto coordinate = [&](const AxisCoefficients* ca, int sa, const AxisCoefficients* cb, int sb, bool needs_rate) {
    const int c = add_coordinate(m.coords, known_coordinates, ca, sa, cb, sb);
    rated.resize(m.coords.count, 0);
    if (needs_rate) rated[c] = 1;
    return c;
  };
  for (size_t t = 0; t < m.batches.size(); ++t) {
    const ConnectorTypeInfo& info = connector_types()[t];
    m.batches[t].type = info.type;
    m.batches[t].rows_per = info.rows;
    m.batches[t].stride = info.stored;
  }
  for (const auto& c : spec.connectors) {
    const std::string subject = "connector '" + c.name + "'";
    const BuiltBody* a = find_body(c.a, c.a_pos, subject);
    const BuiltBody* b = nullptr;
    const bool to_rail = c.entry->schema->axes == ConnectorAxes::vertical_to_rail;
    if (!to_rail && c.b != "ground") b = find_body(c.b, c.b_pos, subject);
    if (!a || (!to_rail && c.b != "ground" && !b)) continue;
    ConnectorBatch& batch = m.batches[static_cast<int>(c.entry->connector)];
    const ConnectorTypeInfo& info = connector_info(batch.type);
    const int bs = b ? b->start : 0;
    // Rows: one axis chosen by `direction`, or the law's row_axes (vertical, lateral; vertical, roll).
    for (int r = 0; r < info.rows; ++r) {
      const RowAxis ax = row_axis(info, r, c.direction);
      const AxisCoefficients ra = along_row(a->model, c.position, ax);
      const AxisCoefficients rb = b ? along_row(b->model, c.position, ax) : AxisCoefficients{};
      batch.coord.push_back(coordinate(&ra, a->start, b ? &rb : nullptr, bs, info.reads_rate));
    }
    int rail = -1, lateral_rail = -1;
    if (info.uses_rail) {
      const int body = body_index.at(c.a);
      const int axle = static_cast<int>(std::find(axle_bodies.begin(), axle_bodies.end(), body) - axle_bodies.begin());
      rail = 2 * axle + (c.rail == "right" ? 0 : 1);
    }
    if (info.uses_lateral_rail) {
      // The axle's right channel (its left is the next), if the wheelset is on
      // the rails (carries a wheel_rail_contact); else no lateral input (-1).
      const auto at = std::find(axle_bodies.begin(), axle_bodies.end(), body_index.at(c.a));
      if (at != axle_bodies.end()) {
        lateral_rail = 2 * static_cast<int>(at - axle_bodies.begin());
        m.lateral_rail = true;
      }
    }
    batch.rail.push_back(rail);
    batch.lateral_rail.push_back(lateral_rail);
    // Parameters in the order the law reads them, then what it derives.
    const size_t at = batch.params.size();
    batch.params.resize(at + info.stored, 0.0);
    for (size_t k = 0; k < info.keys.size(); ++k) batch.params[at + k] = c.values.at(info.keys[k]);
    info.derive(batch.params.data() + at);
    if (info.rail_side_slot >= 0) batch.params[at + static_cast<size_t>(info.rail_side_slot)] = c.rail == "right" ? -1.0 : 1.0;
    if (info.tabulate) {
      const std::string wrong = info.tabulate(batch.params.data() + at, c.values);
      if (!wrong.empty()) diag.error(c.pos, subject, wrong);
    }
    const int mode = info.mode(c.values.words);
    batch.law.push_back(mode);
    if (info.memory_slots > 0 && info.integrated(mode)) m.integrated_slip.push_back(m.slider_count);
    batch.memory.push_back(info.memory_slots > 0 ? m.slider_count++ : -1);
    batch.names.push_back(c.name);
    ++batch.count;
  }

  // ---- Plugin connectors: one-axis connectors like the built-ins, law through a pointer.
  for (const auto& pc : spec.plugin_connectors) {
    const ComponentSpec& c = pc.base;
    const std::string subject = "connector '" + c.name + "'";
    const BuiltBody* a = find_body(c.a, c.a_pos, subject);
    const BuiltBody* b = c.b != "ground" ? find_body(c.b, c.b_pos, subject) : nullptr;
    if (!a || (c.b != "ground" && !b)) continue;
    const RowAxis ax = direction_axis(c.direction);
    const AxisCoefficients ra = along_row(a->model, c.position, ax);
    const AxisCoefficients rb = b ? along_row(b->model, c.position, ax) : AxisCoefficients{};
    PluginConnectorBatch& pb = m.plugin_connectors;
    // A plugin law may read the rate.
    pb.coord.push_back(coordinate(&ra, a->start, b ? &rb : nullptr, b ? b->start : 0, true));
    pb.params.insert(pb.params.end(), pc.params.begin(), pc.params.end());
    pb.param_start.push_back(static_cast<int>(pb.params.size()));
    pb.memory_start.push_back(pb.memory_start.back() + pc.law->law->memory_slots);
    pb.force.push_back(pc.law->law->force);
    pb.tangent.push_back(pc.law->law->tangent);
    pb.clearance.push_back(pc.law->law->clearance);
    pb.label.push_back(pc.law->label());
    pb.names.push_back(c.name);
    ++pb.count;
  }
  m.coords.rated = rated;
  add_points(spec, bodies, m);
  // A law that carries its wheel whole (connector_law.hpp whole_wheel): no other
  // wheel/rail law on that wheel (a vertical contact on its rail, or a lateral
  // law of its wheelset, which has both wheels).
  for (const auto& w : spec.connectors) {
    if (!connector_info(w.entry->connector).whole_wheel) continue;
    for (const auto& o : spec.connectors) {
      if (&o == &w || o.a != w.a) continue;
      const ConnectorTypeInfo& oi = connector_info(o.entry->connector);
      const bool same_wheel = oi.metric_role == MetricRole::wheel_load && o.rail == w.rail;
      if (!same_wheel && oi.metric_role != MetricRole::axle_lateral) continue;
      diag.error(o.a_pos, "connector '" + o.name + "'",
                 "key 'a': '" + o.a + "'" + (same_wheel ? "'s " + w.rail + " wheel" : "") + " is carried whole by '" +
                     w.name + "' (" + w.entry->schema->type + "), which is its wheel/rail contact; a " +
                     o.entry->schema->type + " on it too would count its contact twice");
    }
  }
  // Laws that read their wheels' loads (connector_law.hpp reads_wheel_loads): their sources.
  for (const auto& [name, wrong] : resolve_wheel_loads(m)) {
    for (const auto& c : spec.connectors)
      if (c.name == name) diag.error(c.pos, "connector '" + c.name + "'", wrong);
  }

  // ---- Initial state.
  m.q0 = Eigen::VectorXd::Zero(nq);
  for (const auto& [name, value] : spec.initial_state) {
    const int k = m.dof(name);
    if (k < 0) {
      std::vector<std::string> names = m.dof_names;
      diag.error(spec.initial_state_pos.at(name), "initial_state", "unknown DOF '" + name + "'");
      continue;
    }
    m.q0(k) = value;
  }
  // Whole-car checks, once every part is known to be right (an unknown body
  // would otherwise also read as a car that nothing carries).
  if (diag.ok()) check_support(spec, m.axle_x.size(), diag);
  if (!diag.ok()) return std::nullopt;
  set_running_speed(m, spec.solver.speed);
  // The listing lag moves mass terms to the right-hand side; exact numerics keeps them in M.
  lay_out_kernel(m, m.numerics == Numerics::listing ? lag : Eigen::MatrixXd::Zero(nq, nq));
  return m;
}

}  // namespace railcar
