#include "core/analysis/static_equilibrium.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <optional>
#include <cstdio>
#include <deque>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "components/schema/number_format.hpp"
#include "core/analysis/equilibrium_key.hpp"
#include "core/analysis/force_evaluation.hpp"
#include "core/assembler/total_weight.hpp"
#include "core/util/private_cache.hpp"

namespace railcar {

namespace {

/// A gap element pinned at its clearance edge, held by the friction on its coordinate.
struct Pin {
  ConnectorType type;
  int index;             // in its batch
  int coord;
  double edge;           // d at the edge [m]
  int holder;            // friction element (index in ForceEvaluation::friction) that carries the reaction
  std::vector<int> sliders;  // every friction element on the coordinate (indices in ForceEvaluation::friction)
};

/// Gate of every gap element and contact (the laws that declare `gated`): in
/// contact (row 0's force != 0), in list order.
std::vector<char> gates(const Model& m, const Data& d) {
  std::vector<char> g;
  for (const ConnectorBatch& b : m.batches) {
    if (!connector_info(b.type).gated) continue;
    const auto& f = d.force[static_cast<int>(b.type)];
    for (size_t r = 0; r < f.size(); r += b.rows_per) g.push_back(f[r] != 0.0);
  }
  const PluginConnectorBatch& pb = m.plugin_connectors;  // plugin gap elements: in contact by their clearance
  for (int i = 0; i < pb.count; ++i)
    if (pb.clearance[i]) g.push_back(!(pb.clearance[i](&pb.params[pb.param_start[i]], d.coord_x[pb.coord[i]]) > 0.0));
  return g;
}

/// (type, index) of gate number k in `gates` order.
std::pair<ConnectorType, int> gate_element(const Model& m, int k) {
  for (const ConnectorBatch& b : m.batches) {
    if (!connector_info(b.type).gated) continue;
    if (k < b.count) return {b.type, k};
    k -= b.count;
  }
  return {ConnectorType::count, -1};
}

struct Solve {
  bool converged = false;
  bool stalled = false;  // the line search found no step that lowers the residual
  Eigen::VectorXd qi, s;  // independent positions, holder memories
  int iterations = 0;
  double residual = 0.0, pin_residual = 0.0;
  std::vector<int> flips;  // per gate, over the last iterations
};

/// Newton on R(x) = [Q_i(q_i, s); edge - d_pin(q)] over x = [q_i, s_holders],
/// with (K + M/tau^2) on the q block for the first iterations (tau doubling
/// from 0.01 s: a pseudo-transient start that falls onto the contacts from q = 0);
/// or, from a nearby state (from_nearby_state), the plain Newton step cut back by
/// halving until |R|^2 decreases by Armijo's rule (the laws' kinks, a contact
/// table's rows, make full steps cycle; a line search keeps each step downhill).
Solve newton(ForceEvaluation& ev, const std::vector<Pin>& pins, Eigen::VectorXd qi, const EquilibriumOptions& o,
             double weight) {
  const Model& m = ev.model;
  const int ni = m.ni, np = static_cast<int>(pins.size()), n = ni + np;
  const Eigen::MatrixXd M = ev.mass();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(ni);
  Eigen::VectorXd x(n);
  x.head(ni) = qi;
  for (int p = 0; p < np; ++p) x[ni + p] = 0.0;
  // R(xx) into rr; the pins' coordinates at the positions the forces were evaluated at.
  auto residual = [&](const Eigen::VectorXd& xx, Eigen::VectorXd& rr) {
    for (int p = 0; p < np; ++p) ev.slider_memory[ev.friction[pins[p].holder].slot] = xx[ni + p];
    rr.head(ni) = ev.forces(xx.head(ni), zero);
    const Eigen::VectorXd& q = ev.positions();
    for (int p = 0; p < np; ++p) rr[ni + p] = pins[p].edge - ev.coordinate(pins[p].coord, q);
  };
  Solve out;
  std::vector<std::vector<char>> history;
  Eigen::VectorXd r(n), rh(n), xh(n);
  for (int it = 0;; ++it) {
    residual(x, r);
    history.push_back(gates(m, ev.data));
    out.iterations = it;
    out.residual = r.head(ni).cwiseAbs().maxCoeff();
    out.pin_residual = np ? r.tail(np).cwiseAbs().maxCoeff() : 0.0;
    if (out.residual <= o.tolerance * weight && out.pin_residual <= 1e-12) {
      out.converged = true;
      break;
    }
    if (it >= o.max_iterations) break;
    Eigen::MatrixXd A(n, n);  // -dR/dx
    xh = x;
    for (int j = 0; j < n; ++j) {
      xh[j] += o.fd_step;
      residual(xh, rh);
      A.col(j) = -(rh - r) / o.fd_step;
      xh[j] = x[j];
    }
    if (o.from_nearby_state) {
      const double r2 = r.squaredNorm();
      constexpr double smallest = 0x1p-30;  // 30 halvings: below it the step is lost in round-off
      auto downhill = [&](const Eigen::VectorXd& dx, double h) {
        xh = x + h * dx;
        residual(xh, rh);
        return rh.squaredNorm() <= (1.0 - 1e-4 * h) * r2;
      };
      // Newton's direction from the forward differences, then, where no step along it
      // lowers |R| (at a kink of a law the forward difference sees one side only: a
      // contact table's row, a friction element's breakaway), from the backward ones.
      double step = 0.0;
      Eigen::VectorXd dx;
      for (int side = 0; side < 2 && step == 0.0; ++side) {
        if (side == 1) {
          for (int j = 0; j < n; ++j) {
            xh = x;
            xh[j] -= o.fd_step;
            residual(xh, rh);
            A.col(j) = -(r - rh) / o.fd_step;
          }
        }
        dx = A.completeOrthogonalDecomposition().solve(r);
        const double largest = dx.size() ? dx.cwiseAbs().maxCoeff() : 0.0;
        if (o.max_step > 0.0 && largest > o.max_step) dx *= o.max_step / largest;  // the trust region
        for (double h = 1.0; h >= smallest; h *= 0.5)
          if (downhill(dx, h)) {
            step = h;
            break;
          }
      }
      if (step == 0.0) {  // no step downhill on either side of the kink: stop, not converged
        out.stalled = true;
        residual(x, r);  // leave the state's forces in the evaluation
        break;
      }
      x += step * dx;
      continue;
    }
    const double tau = 0.01 * std::pow(2.0, it);
    if (tau < 1e4) A.topLeftCorner(ni, ni) += M / (tau * tau);
    const Eigen::VectorXd dx = A.completeOrthogonalDecomposition().solve(r);
    x += dx;
  }
  const int ng = static_cast<int>(history.back().size());
  out.flips.assign(ng, 0);
  const size_t from = history.size() > 21 ? history.size() - 21 : 0;
  for (size_t h = from + 1; h < history.size(); ++h)
    for (int k = 0; k < ng; ++k) out.flips[k] += history[h][k] != history[h - 1][k];
  out.qi = x.head(ni);
  out.s = x.tail(np);
  return out;
}

/// Friction holding: every friction element never breaks away in the kernel
/// (its law's hold()), and its force is set here by its return mapping at every
/// evaluation (ForceEvaluation::slider_return): stuck at its memory while that
/// force is within its breakaway (the law's capacity as assembled), at + or -
/// the breakaway in the trial force's sense beyond it.
void hold_friction(ForceEvaluation& ev, const std::vector<double>& stuck) {
  for (const FrictionElement& f : ev.friction) {
    ev.hold(f);
    ev.slider_fixed[f.slot] = 1;
    ev.slider_return[f.slot] = 1;
    ev.slider_memory[f.slot] = stuck[f.slot];
  }
}

/// Which friction elements slide at the solved state qi: those whose trial force
/// K_F (d + s) from their stuck memory s is beyond their breakaway, in its sense
/// (+1 or -1); 0 where it is within (the return mapping's own test, so the set is
/// the one the solve's forces used).
std::vector<int> sliding_set(const Model& m, const std::vector<FrictionElement>& friction, const ForceEvaluation& ev,
                             const Eigen::VectorXd& qi, const std::vector<double>& stuck) {
  const Eigen::VectorXd q = ev.full(qi);
  std::vector<int> sliding(static_cast<size_t>(m.slider_count), 0);
  for (const FrictionElement& f : friction) {
    const ConnectorTypeInfo& info = connector_info(f.type);
    const double* p = m.batch(f.type).p(f.index);
    const double d = ev.coordinate(f.coord, q);
    const double trial = info.force_of_memory(p, d, stuck[f.slot]), limit = info.capacity(p, d);
    if (std::abs(trial) > limit) sliding[f.slot] = trial > 0.0 ? 1 : -1;
  }
  return sliding;
}

/// The solve itself (static_equilibrium below looks in the cache first).
EquilibriumResult solve_equilibrium(const Model& m, const EquilibriumOptions& o) {
  EquilibriumResult res;
  res.total_weight = total_weight(m);
  const double weight = res.total_weight > 0 ? res.total_weight : 1.0;
  const std::vector<FrictionElement> friction = friction_elements(m);
  std::vector<Pin> pins;
  Eigen::VectorXd qi = Eigen::VectorXd::Zero(m.ni);
  if (static_cast<int>(o.start.size()) == m.nq)
    for (int j = 0; j < m.ni; ++j) qi[j] = o.start[static_cast<size_t>(m.indep_full[static_cast<size_t>(j)])];
  Solve s;
  std::string failure;
  if (!o.rail_z.empty() && static_cast<int>(o.rail_z.size()) != m.rail_channels)
    throw std::invalid_argument("static_equilibrium: " + std::to_string(o.rail_z.size()) + " rail heights for " +
                                std::to_string(m.rail_channels) + " rail channels");
  const bool holding = !o.stuck_memory.empty();
  if (holding && static_cast<int>(o.stuck_memory.size()) != m.slider_count)
    throw std::invalid_argument("static_equilibrium: " + std::to_string(o.stuck_memory.size()) +
                                " friction memories for " + std::to_string(m.slider_count) + " friction slots");
  std::vector<int> sliding(holding ? m.slider_count : 0, 0);  // the active set (friction holding)
  ForceEvaluation ev(m);
  for (;;) {
    ev = ForceEvaluation(m);
    if (!o.rail_z.empty()) ev.data.rail_z = o.rail_z;  // the kernel adds them to the wheels' d (rates stay 0)
    for (const Pin& p : pins) {
      ev.switch_off(p.type, p.index);  // at its edge: open, as the gate d > edge says
      ev.hold(friction[p.holder]);
      ev.slider_fixed[friction[p.holder].slot] = 1;
    }
    if (holding) hold_friction(ev, o.stuck_memory);
    s = newton(ev, pins, qi, o, weight);
    res.iterations += s.iterations;
    qi = s.qi;
    if (holding) sliding = sliding_set(m, friction, ev, qi, o.stuck_memory);
    if (s.converged) break;
    if (holding) {
      failure = "no steady state with friction holding: Newton did not converge (residual " +
                significant(s.residual, 3) + (s.stalled ? "; no step along Newton's direction lowers it" : "") + ")";
      break;
    }
    // Not converged: which K*delta gap elements keep switching?
    std::vector<Pin> added;
    std::string why;
    for (size_t k = 0; k < s.flips.size(); ++k) {
      if (s.flips[k] < 2) continue;
      const auto [t, i] = gate_element(m, static_cast<int>(k));
      if (t == ConnectorType::count) {  // a plugin gap element: never pinned
        why += "; a plugin gap element keeps opening and closing";
        continue;
      }
      const ConnectorBatch& b = m.batch(t);
      const ConnectorTypeInfo& info = connector_info(t);
      const std::string name = "'" + b.names[i] + "'";
      if (!info.has_clearance_edge) {
        why += "; " + name + " keeps opening and closing";
        continue;
      }
      const int c = b.coord[i];
      const double d = ev.coordinate(c, ev.full(qi));
      Pin p{t, i, c, info.pin_edge(b.p(i), b.law[i], d), -1, {}};
      if (std::isnan(p.edge)) {  // a continuous law: no jump to pin it at
        why += "; " + name + " keeps switching";
        continue;
      }
      p.edge -= std::copysign(o.pin_inside, p.edge);
      for (size_t j = 0; j < friction.size(); ++j)
        if (friction[j].coord == c) p.sliders.push_back(static_cast<int>(j));
      const double jump = std::abs(b.p(i)[0] * p.edge);
      if (p.sliders.empty() || !o.friction_may_hold) {
        why += "; " + name + " (K*delta law) needs a load inside its jump of " + significant(jump, 4) +
               " N at contact (d = " + significant(p.edge, 4) + " m), and " +
               (p.sliders.empty() ? "no friction acts on its coordinate" : "friction may not hold it");
        continue;
      }
      p.holder = p.sliders.front();
      added.push_back(p);
    }
    if (!why.empty() || added.empty()) {
      failure = "no equilibrium without friction" + (why.empty() ? std::string(": Newton did not converge") : why);
      if (why.empty()) failure += " (residual " + significant(s.residual, 3) + ")";
      break;
    }
    for (const Pin& p : added) pins.push_back(p);
  }

  // The state found (or the last iterate) and its report.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.ni);
  for (size_t p = 0; p < pins.size(); ++p) ev.slider_memory[friction[pins[p].holder].slot] = s.s.size() ? s.s[p] : 0.0;
  ev.forces(qi, zero);
  const Eigen::VectorXd q = ev.full(qi);
  res.q.assign(q.data(), q.data() + m.nq);
  res.residual = s.residual;
  res.slip.assign(m.slider_count, 0.0);
  auto friction_force = [&](const FrictionElement& f) { return ev.data.force[static_cast<int>(f.type)][f.index]; };
  for (const FrictionElement& f : friction) {
    const double d = ev.coordinate(f.coord, q);
    const ConnectorTypeInfo& info = connector_info(f.type);
    const double* p = m.batch(f.type).p(f.index);
    if (holding)  // exactly the memory it stuck at, or the one at its limit (the next step's)
      res.slip[f.slot] = sliding[f.slot] == 0 ? o.stuck_memory[f.slot]
                                              : info.memory_for_force(p, d, sliding[f.slot] * info.capacity(p, d));
    else
      res.slip[f.slot] = info.memory_for_force(p, d, friction_force(f));
  }
  res.friction_sliding = sliding;
  std::string held_failure;
  for (const Pin& p : pins) {
    HeldElement h;
    h.clearance_element = m.batch(p.type).names[p.index];
    for (int j : p.sliders) {
      const FrictionElement& f = friction[j];
      h.sliders.push_back(m.batch(f.type).names[f.index]);
      h.capacity += connector_info(f.type).capacity(m.batch(f.type).p(f.index), ev.coordinate(f.coord, q));
      h.friction_force += friction_force(f);
    }
    h.edge = p.edge;
    if (std::abs(h.friction_force) > h.capacity && held_failure.empty())
      held_failure = "no equilibrium: friction cannot hold '" + h.clearance_element + "' at its clearance edge (d = " +
                     significant(h.edge, 4) + " m): it would carry " + significant(std::abs(h.friction_force), 4) +
                     " N, its breakaway force is " + significant(h.capacity, 4) +
                     " N; with the friction unloaded the load lies inside the K*delta jump of " +
                     significant(std::abs(m.batch(p.type).p(p.index)[0] * p.edge), 4) + " N";
    res.held.push_back(h);
  }
  if (!failure.empty()) {
    res.status = failure;
  } else if (!held_failure.empty()) {
    res.status = held_failure;
  } else {
    res.found = true;
    int slides = 0;
    for (int v : sliding) slides += v != 0;
    if (holding)
      res.status = "steady state with friction holding: " + std::to_string(slides) + " of " +
                   std::to_string(sliding.size()) + " friction elements sliding at their breakaway";
    else
      res.status = pins.empty() ? "rest with the friction unloaded"
                                : "rest with friction holding " + std::to_string(pins.size()) +
                                      " gap element(s) at their clearance edge (the rest with the least friction load)";
  }

  // Connector rows.
  for (int t = 0; t < static_cast<int>(ConnectorType::count); ++t) {
    const ConnectorType type = static_cast<ConnectorType>(t);
    const ConnectorBatch& b = m.batch(type);
    for (int i = 0; i < b.count; ++i)
      for (int r = 0; r < b.rows_per; ++r) {
        ConnectorRest c;
        const ConnectorTypeInfo& info = connector_info(type);
        c.name = b.names[i];
        c.type = info.name;
        c.group = info.report_group;
        c.role = info.metric_role;
        c.row = info.row_names[r];
        c.row_index = r;
        const int coord = b.coord[i * b.rows_per + r];
        c.deflection = ev.data.coord_x[coord];
        // A wheel's compression is the rail height plus its relative coordinate (force_kernel.cpp).
        if (info.uses_rail && r == 0 && !o.rail_z.empty()) c.deflection += o.rail_z[static_cast<size_t>(b.rail[i])];
        c.force = ev.data.force[t][i * b.rows_per + r];
        bool pinned = false;
        for (const Pin& p : pins) pinned |= p.type == type && p.index == i;
        if (info.gated) {
          const LawGap g = info.rest_gap(b.p(i), b.law[i], r, c.deflection, c.force);
          c.gap_element = g.gap_element;
          c.clearance = g.clearance;
          c.in_contact = !pinned && g.in_contact;
        }
        if (pinned) c.clearance = 0.0;
        res.connectors.push_back(c);
      }
  }
  const PluginConnectorBatch& pb = m.plugin_connectors;
  for (int i = 0; i < pb.count; ++i) {
    ConnectorRest c;
    c.name = pb.names[i];
    c.type = pb.label[i];
    c.deflection = ev.data.coord_x[pb.coord[i]];
    c.force = ev.data.plugin_force[i];
    if (pb.clearance[i]) {  // a gap element by its own declaration (plugin ABI 3)
      c.gap_element = true;
      c.clearance = pb.clearance[i](&pb.params[pb.param_start[i]], c.deflection);
      c.in_contact = !(c.clearance > 0.0);
    }
    res.connectors.push_back(c);
  }
  return res;
}

/// The rests solved in this process, by their key (equilibrium_key.hpp): a
/// sweep's grid points that differ only in the track (seeds) load equal cars,
/// and each solved the same rest. Bounded: the oldest goes first.
struct EquilibriumCache {
  static constexpr size_t kEntries = 32;
  std::mutex mutex;
  std::deque<std::pair<std::string, EquilibriumResult>> entries;
  long hits = 0;
};

EquilibriumCache& equilibrium_cache() {
  static EquilibriumCache cache;
  return cache;
}

/// The rests kept across processes (equilibrium_key.hpp; core/util/private_cache.hpp's
/// read_kept and write_kept: rest-HASH.bin, the 256 most recently used).
constexpr size_t kMaxRests = 256;
constexpr std::uintmax_t kMaxRestFileBytes = std::uintmax_t{1} << 26;  // 64 MiB: far beyond any car's key

std::atomic<long> g_rest_file_hits{0};

std::optional<EquilibriumResult> read_rest(const std::string& key) {
  const std::optional<std::string> bytes = read_kept("rest", key, kMaxRestFileBytes);
  EquilibriumResult r;
  if (!bytes || !equilibrium_result_from_bytes(*bytes, 0, r)) return std::nullopt;
  ++g_rest_file_hits;
  return r;
}

}  // namespace

EquilibriumResult static_equilibrium(const Model& m, const EquilibriumOptions& o) {
  // Solved every time: a car with a plugin connector law (code the key names by
  // address only, which could keep state of its own between calls), and a car on
  // track geometry (named by its address, which a geometry made after this one is
  // freed may share within a process: Python, chapter11's regimes).
  if (m.plugin_connectors.count > 0 || m.track_geometry) return solve_equilibrium(m, o);
  std::string key = equilibrium_key(m, o);
  EquilibriumCache& cache = equilibrium_cache();
  {
    std::lock_guard<std::mutex> lock(cache.mutex);
    for (const auto& [k, r] : cache.entries)
      if (k == key) {
        ++cache.hits;
        return r;
      }
  }
  std::optional<EquilibriumResult> kept = read_rest(key);
  EquilibriumResult r = kept ? std::move(*kept) : solve_equilibrium(m, o);  // outside the lock: two threads may both solve, alike
  if (!kept) write_kept("rest", key, equilibrium_result_bytes(r), kMaxRests);
  std::lock_guard<std::mutex> lock(cache.mutex);
  if (cache.entries.size() >= EquilibriumCache::kEntries) cache.entries.pop_front();
  cache.entries.emplace_back(std::move(key), r);
  return r;
}

long equilibrium_file_hits() { return g_rest_file_hits.load(); }

void forget_equilibria_in_memory() {
  EquilibriumCache& cache = equilibrium_cache();
  std::lock_guard<std::mutex> lock(cache.mutex);
  cache.entries.clear();
}

long equilibrium_cache_hits() {
  EquilibriumCache& cache = equilibrium_cache();
  std::lock_guard<std::mutex> lock(cache.mutex);
  return cache.hits;
}

std::vector<double> rest_state(const Model& m, const EquilibriumResult& r) {
  std::vector<double> y(2 * m.nq, 0.0);
  std::copy(r.q.begin(), r.q.end(), y.begin());
  return y;
}

Model with_rest_initial_state(const Model& m, const EquilibriumResult& r) {
  Model out = m;
  out.q0 = Eigen::Map<const Eigen::VectorXd>(r.q.data(), m.nq);
  out.slip0 = r.slip;  // the memories that give the rest friction forces (Data starts there)
  return out;
}

std::string equilibrium_report(const Model& m, const EquilibriumResult& r) {
  std::ostringstream o;
  char line[256];
  o << "static equilibrium: " << r.status << "\n";
  std::snprintf(line, sizeof line, "  %d iterations, residual max |Q_i| = %.3g (N, N m), total weight %.2f N\n",
                r.iterations, r.residual, r.total_weight);
  o << line;
  o << "  rest position (DOFs not listed are 0):\n";
  for (int k = 0; k < m.nq; ++k)
    if (r.q[k] != 0.0) {
      std::snprintf(line, sizeof line, "    %-36s %+.6f\n", m.dof_names[k].c_str(), r.q[k]);
      o << line;
    }
  double wheels = 0.0;
  o << "  wheel loads [N]:\n";
  for (const auto& c : r.connectors)
    if (c.group == ReportGroup::wheel_rail_contact && c.row_index == 0) {  // its load; further rows are its own
      std::snprintf(line, sizeof line, "    %-36s %12.2f  (compression %.6f m)\n", c.name.c_str(), c.force, c.deflection);
      o << line;
      wheels += c.force;
    }
  std::snprintf(line, sizeof line, "    sum %.2f N = %.12f x total weight\n", wheels,
                r.total_weight != 0 ? wheels / r.total_weight : 0.0);
  o << line;
  o << "  centreplates and sidebearers: load [N], d [m], clearance [m]:\n";
  for (const auto& c : r.connectors)
    if (c.group == ReportGroup::centreplate || c.group == ReportGroup::sidebearer) {
      // A row that is no gap element (a plate's lateral row) is in contact while it carries force.
      std::snprintf(line, sizeof line, "    %-32s %-9s %12.2f  d %+.6f  clearance %+.6f  %s\n", c.name.c_str(),
                    c.row.c_str(), c.force, c.deflection, c.clearance,
                    c.in_contact || (!c.gap_element && c.force != 0) ? "contact" : "open");
      o << line;
    }
  o << "  every connector at rest: d [m], F [N]:\n";
  for (const auto& c : r.connectors) {
    std::snprintf(line, sizeof line, "    %-32s %-20s %-8s d %+.6f  F %+13.2f", c.name.c_str(), c.type.c_str(),
                  c.row.c_str(), c.deflection, c.force);
    o << line;
    if (c.gap_element) {
      std::snprintf(line, sizeof line, "  clearance %+.6f %s", c.clearance, c.in_contact ? "contact" : "open");
      o << line;
    }
    o << "\n";
  }
  for (const auto& h : r.held) {
    std::snprintf(line, sizeof line, "  held at its edge d = %+.4f m: %s, by friction %.2f N (breakaway %.2f N) in",
                  h.edge, h.clearance_element.c_str(), h.friction_force, h.capacity);
    o << line;
    for (const auto& s : h.sliders) o << " " << s;
    o << "\n";
  }
  return o.str();
}

}  // namespace railcar
