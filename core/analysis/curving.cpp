#include "core/analysis/curving.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/assembler/wheel_forces.hpp"
#include "core/kernel/force_kernel.hpp"
#include "core/rail/track_geometry.hpp"

namespace railcar {

namespace {

/// The bodies coordinate c moves (the ground moves none).
std::set<int> bodies_of(const Model& m, int c) {
  std::set<int> b;
  for (int k = m.coords.start[static_cast<size_t>(c)]; k < m.coords.start[static_cast<size_t>(c) + 1]; ++k)
    if (m.coords.coeff[static_cast<size_t>(k)] != 0.0) b.insert(m.body_of(m.coords.dof[static_cast<size_t>(k)]));
  return b;
}

/// Row r of connector `name` at rest.
const ConnectorRest* row_of(const EquilibriumResult& r, const std::string& name, const std::string& row) {
  for (const ConnectorRest& c : r.connectors)
    if (c.name == name && c.row == row) return &c;
  return nullptr;
}

}  // namespace

CurvingPoint curving_at(const Model& m, double speed, double curvature, double cant_angle, const CurvingOptions& o) {
  Model at = m;
  set_running_speed(at, speed);
  CurvingPoint out;
  out.speed = speed;
  out.uncompensated = uncompensated_acceleration(speed, curvature, cant_angle, m.gravity);
  // Continuation from tangent track: the curve and cant in equal steps, each
  // solve starting at the last one's state, so that Newton follows the branch
  // that grows from the centred run (the profile law's contact functions are
  // not monotonic: started from q = 0 on the full curve it can land on another
  // equilibrium, e.g. one beyond the contact table's range).
  // Step 0 is the tangent track, the friction unloaded (the rule at rest);
  // with friction holding, each later step sticks every friction element at
  // its memory of the step before (sliding where that exceeds its breakaway).
  // On tangent track the later steps start at the converged state and stay there.
  EquilibriumOptions eo = o.equilibrium;
  out.equilibrium = static_equilibrium(at, eo);
  if (!o.friction_holds) {
    for (int step = 1; step <= o.continuation_steps && out.equilibrium.found; ++step) {
      const double f = static_cast<double>(step) / o.continuation_steps;
      eo.start = out.equilibrium.q;
      set_track_curve(at, f * curvature, f * cant_angle, speed);
      out.equilibrium = static_equilibrium(at, eo);
    }
  } else {
    // With friction holding each step sticks every friction element at its memory
    // of the step before (sliding where that exceeds its breakaway), solved from the
    // last step's state, downhill (EquilibriumOptions::from_nearby_state: the
    // pseudo-transient start's first steps carried the stiff car to other branches).
    // A step that finds no steady state is halved and tried again from the last
    // converged state, down to 1/2^max_step_halvings of a nominal step; after a
    // step that converges the next one is twice as long again, up to the nominal.
    const double nominal = 1.0 / o.continuation_steps, smallest = std::ldexp(nominal, -o.max_step_halvings);
    double f = 0.0, df = nominal;
    EquilibriumResult last = out.equilibrium;
    eo.from_nearby_state = true;
    while (last.found && f < 1.0) {
      const double next = std::min(1.0, f + df);
      eo.start = last.q;
      eo.stuck_memory = last.slip;
      set_track_curve(at, next * curvature, next * cant_angle, speed);
      out.equilibrium = static_equilibrium(at, eo);
      ++out.continuation_solves;
      if (out.equilibrium.found) {
        f = next;
        last = out.equilibrium;
        df = std::min(nominal, 2.0 * df);
      } else if (df * 0.5 >= smallest) {
        df *= 0.5;
      } else {
        out.equilibrium.status += " (at " + std::to_string(next) + " of the curve, in steps down to 1/" +
                                  std::to_string(static_cast<long>(std::llround(1.0 / smallest))) + ")";
        break;
      }
    }
    if (out.equilibrium.found && out.continuation_solves > o.continuation_steps)  // some step was halved: say so
      out.equilibrium.status += " (" + std::to_string(out.continuation_solves) + " continuation solves, steps halved)";
  }
  const double outward = curvature < 0.0 ? 1.0 : -1.0;  // +y is the outside of a right curve
  // Each wheel's L and V at the steady state: the state y = [q, 0] evaluated
  // once through the force kernel (the vertical contacts' forces in d), then
  // each lateral wheel/rail law's wheels hook (core/assembler/wheel_forces.hpp),
  // as the run's derailment quotients read them.
  Data d(at);
  std::vector<double> y(static_cast<size_t>(2 * at.nq), 0.0), ydot(y.size(), 0.0);
  if (out.equilibrium.q.size() == static_cast<size_t>(at.nq))
    std::copy(out.equilibrium.q.begin(), out.equilibrium.q.end(), y.begin());
  if (out.equilibrium.slip.size() == d.slip.size()) d.slip = out.equilibrium.slip;
  std::fill(d.qdd_prev.begin(), d.qdd_prev.end(), 0.0);
  derivative(at, d, y.data(), ydot.data());
  const std::vector<MetricSource> contacts = metric_sources(at, MetricRole::wheel_load);
  for (const WheelsetSource& source : wheelset_sources(at)) {
    const ConnectorBatch& b = at.batch(source.law.type);
    const int slot = connector_info(source.law.type).curve_slot;
    const double* p = b.p(source.law.index);
    WheelsetCurving w;
    w.law = source.name;
    const std::set<int> bodies = bodies_of(at, b.coord[static_cast<size_t>(source.law.offset)]);
    if (!bodies.empty()) {
      w.body = at.body_names[static_cast<size_t>(*bodies.begin())];
      w.x = at.body_x[static_cast<size_t>(*bodies.begin())];
    }
    const ConnectorRest* lat = row_of(out.equilibrium, source.law.name, "lateral");
    const ConnectorRest* yaw = row_of(out.equilibrium, source.law.name, "yaw");
    if (!lat || !yaw) continue;
    // As the law reads them: d = -y and -psi in the car's frame, less the track under the wheelset.
    w.lateral = -lat->deflection - (slot >= 0 ? p[slot + 1] : 0.0);
    w.yaw_from_radial = -yaw->deflection - (slot >= 0 ? p[slot + 2] : 0.0);
    w.angle_of_attack = outward * w.yaw_from_radial;
    w.lateral_force = lat->force;
    w.yaw_moment = yaw->force;
    if (source.per_wheel) {  // the wheelset's force and moment: its two wheels' rows (both read -y and -psi)
      const ConnectorRest* lat_r = row_of(out.equilibrium, source.wheel[1].name, "lateral");
      const ConnectorRest* yaw_r = row_of(out.equilibrium, source.wheel[1].name, "yaw");
      if (!lat_r || !yaw_r) continue;
      w.lateral_force += lat_r->force;
      w.yaw_moment += yaw_r->force;
    }
    const WheelsetForces f = wheelset_forces(at, source, contacts, y.data(), d);
    for (int side = 0; side < 2; ++side) {
      w.wheel_lateral[side] = f.lateral[side];
      w.wheel_vertical[side] = f.vertical[side];
      w.contact_angle[side] = f.contact_angle[side];
      w.beyond_table[side] = f.beyond_table[side];
      // A law that knows its contact angles (the profile law) says where the contact is.
      w.flange[side] = !std::isnan(f.contact_angle[side]) && !std::isnan(f.flange_angle) &&
                       f.contact_angle[side] >= o.flange_contact_angle;
    }
    w.profile = !std::isnan(f.flange_angle);
    w.friction = f.friction;
    out.wheelsets.push_back(w);
  }
  // Trucks: the rows of the laws that declare truck_warp, grouped by the body they share (the bolster).
  struct WarpRow {
    const ConnectorBatch* batch;
    int index;
  };
  std::map<int, std::vector<WarpRow>> by_body;
  for (const ConnectorBatch& b : at.batches)
    if (connector_info(b.type).truck_warp)
      for (int i = 0; i < b.count; ++i)
        for (int body : bodies_of(at, b.coord[static_cast<size_t>(i)])) by_body[body].push_back({&b, i});
  const std::vector<int>& sliding = out.equilibrium.friction_sliding;
  for (const auto& [body, rows] : by_body) {
    if (rows.size() < 2) continue;  // a sideframe: one row each
    TruckCurving tr;
    tr.bolster = at.body_names[static_cast<size_t>(body)];
    tr.warp_rows = static_cast<int>(rows.size());
    for (const WarpRow& r : rows) {
      const ConnectorRest* c = row_of(out.equilibrium, r.batch->names[static_cast<size_t>(r.index)], "");
      if (c) tr.warp += c->deflection / static_cast<double>(rows.size());
      const int slot = r.batch->memory.empty() ? -1 : r.batch->memory[static_cast<size_t>(r.index)];
      if (slot >= 0 && static_cast<size_t>(slot) < sliding.size()) tr.warp_sliding += sliding[static_cast<size_t>(slot)] != 0;
    }
    out.trucks.push_back(tr);
  }
  return out;
}

}  // namespace railcar
