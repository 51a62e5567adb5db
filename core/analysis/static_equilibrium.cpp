#include "core/analysis/static_equilibrium.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "components/connectors/clearance_law.hpp"
#include "core/analysis/force_evaluation.hpp"
#include "core/assembler/total_weight.hpp"

namespace railcar {

namespace {

constexpr double kHuge = 1e300;

/// A gap element pinned at its clearance edge, held by the sliders on its coordinate.
struct Pin {
  ConnectorType type;
  int index;             // in its batch
  int coord;
  double edge;           // d at the edge [m]
  int holder;            // slider (batch index) that carries the reaction
  std::vector<int> sliders;
};

/// Gate of every gap element and contact row: in contact (force != 0).
std::vector<char> gates(const Model& m, const Data& d) {
  std::vector<char> g;
  for (ConnectorType t : {ConnectorType::clearance_spring, ConnectorType::sidebearer, ConnectorType::centreplate,
                          ConnectorType::wheel_rail_contact, ConnectorType::constant_contact_sidebearer}) {
    const auto& f = d.force[static_cast<int>(t)];
    const int rows = m.batch(t).rows_per;
    for (size_t r = 0; r < f.size(); r += rows) g.push_back(f[r] != 0.0);
  }
  return g;
}

/// (type, index) of gate number k in `gates` order.
std::pair<ConnectorType, int> gate_element(const Model& m, int k) {
  for (ConnectorType t : {ConnectorType::clearance_spring, ConnectorType::sidebearer, ConnectorType::centreplate,
                          ConnectorType::wheel_rail_contact, ConnectorType::constant_contact_sidebearer}) {
    if (k < m.batch(t).count) return {t, k};
    k -= m.batch(t).count;
  }
  return {ConnectorType::count, -1};
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

struct Solve {
  bool converged = false;
  Eigen::VectorXd qi, s;  // independent positions, holder memories
  int iterations = 0;
  double residual = 0.0, pin_residual = 0.0;
  std::vector<int> flips;  // per gate, over the last iterations
};

/// Newton on R(x) = [Q_i(q_i, s); edge - d_pin(q)] over x = [q_i, s_holders],
/// with (K + M/tau^2) on the q block for the first iterations (tau doubling
/// from 0.01 s: a pseudo-transient start that falls onto the contacts from q = 0).
Solve newton(ForceEvaluation& ev, const std::vector<Pin>& pins, Eigen::VectorXd qi, const EquilibriumOptions& o,
             double weight) {
  const Model& m = ev.model;
  const int ni = m.ni, np = static_cast<int>(pins.size()), n = ni + np;
  const Eigen::MatrixXd M = ev.mass();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(ni);
  Eigen::VectorXd x(n);
  x.head(ni) = qi;
  for (int p = 0; p < np; ++p) x[ni + p] = 0.0;
  auto residual = [&](const Eigen::VectorXd& xx) {
    for (int p = 0; p < np; ++p) ev.slider_memory[pins[p].holder] = xx[ni + p];
    Eigen::VectorXd r(n);
    r.head(ni) = ev.forces(xx.head(ni), zero);
    const Eigen::VectorXd q = ev.full(xx.head(ni));
    for (int p = 0; p < np; ++p) r[ni + p] = pins[p].edge - ev.coordinate(pins[p].coord, q);
    return r;
  };
  Solve out;
  std::vector<std::vector<char>> history;
  for (int it = 0;; ++it) {
    const Eigen::VectorXd r = residual(x);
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
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd xh = x;
      xh[j] += o.fd_step;
      A.col(j) = -(residual(xh) - r) / o.fd_step;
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

}  // namespace

EquilibriumResult static_equilibrium(const Model& m, const EquilibriumOptions& o) {
  EquilibriumResult res;
  res.total_weight = total_weight(m);
  const double weight = res.total_weight > 0 ? res.total_weight : 1.0;
  const ConnectorBatch& sliders = m.batch(ConnectorType::slider_friction);
  std::vector<Pin> pins;
  Eigen::VectorXd qi = Eigen::VectorXd::Zero(m.ni);
  Solve s;
  std::string failure;
  ForceEvaluation ev(m);
  for (int round = 0;; ++round) {
    ev = ForceEvaluation(m);
    for (const Pin& p : pins) {
      ev.switch_off(p.type, p.index);  // at its edge: open, as the gate d > edge says
      ev.model.batches[static_cast<int>(ConnectorType::slider_friction)].param[1][p.holder] = kHuge;
      ev.slider_fixed[p.holder] = 1;
    }
    s = newton(ev, pins, qi, o, weight);
    res.iterations += s.iterations;
    qi = s.qi;
    if (s.converged) break;
    // Not converged: which K*delta gap elements keep switching?
    std::vector<Pin> added;
    std::string why;
    for (size_t k = 0; k < s.flips.size(); ++k) {
      if (s.flips[k] < 2) continue;
      const auto [t, i] = gate_element(m, static_cast<int>(k));
      const ConnectorBatch& b = m.batch(t);
      const std::string name = "'" + b.names[i] + "'";
      if (t != ConnectorType::clearance_spring && t != ConnectorType::sidebearer) {
        why += "; " + name + " keeps opening and closing";
        continue;
      }
      if (b.law[i] != static_cast<int>(ClearanceLaw::listing)) {
        why += "; " + name + " keeps switching";
        continue;
      }
      const int c = b.coord[i];
      const double d = ev.coordinate(c, ev.full(qi));
      Pin p{t, i, c, 0.0, -1, {}};
      p.edge = t == ConnectorType::sidebearer ? b.param[1][i] : (d > 0 ? b.param[1][i] : -b.param[2][i]);
      p.edge -= std::copysign(o.pin_inside, p.edge);
      for (int j = 0; j < sliders.count; ++j)
        if (sliders.coord[j] == c) p.sliders.push_back(j);
      const double jump = std::abs(b.param[0][i] * p.edge);
      if (p.sliders.empty() || !o.friction_may_hold) {
        why += "; " + name + " (K*delta law) needs a load inside its jump of " + fmt("%.4g", jump) +
               " N at contact (d = " + fmt("%.4g", p.edge) + " m), and " +
               (p.sliders.empty() ? "no friction acts on its coordinate" : "friction may not hold it");
        continue;
      }
      p.holder = p.sliders.front();
      added.push_back(p);
    }
    if (!why.empty() || added.empty()) {
      failure = "no equilibrium without friction" + (why.empty() ? std::string(": Newton did not converge") : why);
      if (why.empty()) failure += " (residual " + fmt("%.3g", s.residual) + ")";
      break;
    }
    for (const Pin& p : added) pins.push_back(p);
  }

  // The state found (or the last iterate) and its report.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.ni);
  for (size_t p = 0; p < pins.size(); ++p) ev.slider_memory[pins[p].holder] = s.s.size() ? s.s[p] : 0.0;
  ev.forces(qi, zero);
  const Eigen::VectorXd q = ev.full(qi);
  res.q.assign(q.data(), q.data() + m.nq);
  res.residual = s.residual;
  res.slip.assign(m.slider_count, 0.0);
  const auto& slider_forces = ev.data.force[static_cast<int>(ConnectorType::slider_friction)];
  for (int j = 0; j < sliders.count; ++j) {
    const double d = ev.coordinate(sliders.coord[j], q);
    res.slip[sliders.memory[j]] = slider_forces[j] == 0.0 ? -d : slider_forces[j] / sliders.param[0][j] - d;
  }
  std::string held_failure;
  for (const Pin& p : pins) {
    HeldElement h;
    h.clearance_element = m.batch(p.type).names[p.index];
    for (int j : p.sliders) {
      h.sliders.push_back(sliders.names[j]);
      h.capacity += sliders.param[1][j];
      h.friction_force += slider_forces[j];
    }
    h.edge = p.edge;
    if (std::abs(h.friction_force) > h.capacity && held_failure.empty())
      held_failure = "no equilibrium: friction cannot hold '" + h.clearance_element + "' at its clearance edge (d = " +
                     fmt("%.4g", h.edge) + " m): it would carry " + fmt("%.4g", std::abs(h.friction_force)) +
                     " N, its breakaway force is " + fmt("%.4g", h.capacity) +
                     " N; with the friction unloaded the load lies inside the K*delta jump of " +
                     fmt("%.4g", std::abs(m.batch(p.type).param[0][p.index] * p.edge)) + " N";
    res.held.push_back(h);
  }
  if (!failure.empty()) {
    res.status = failure;
  } else if (!held_failure.empty()) {
    res.status = held_failure;
  } else {
    res.found = true;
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
        c.name = b.names[i];
        c.type = connector_type_name(type);
        if (type == ConnectorType::centreplate) c.row = r == 0 ? "vertical" : "lateral";
        const int coord = b.coord[i * b.rows_per + r];
        c.deflection = ev.data.coord_x[coord];
        c.force = ev.data.force[t][i * b.rows_per + r];
        bool pinned = false;
        for (const Pin& p : pins) pinned |= p.type == type && p.index == i;
        if (type == ConnectorType::clearance_spring) {
          c.gap_element = true;
          c.clearance = c.deflection >= 0 ? b.param[1][i] - c.deflection : b.param[2][i] + c.deflection;
          c.in_contact = !pinned && c.force != 0.0;
        } else if (type == ConnectorType::sidebearer) {
          c.gap_element = true;
          c.clearance = b.param[1][i] - c.deflection;
          c.in_contact = !pinned && c.force != 0.0;
        } else if (type == ConnectorType::constant_contact_sidebearer) {
          c.gap_element = true;  // lifts off at d = -preload/K
          c.clearance = b.param[0][i] > 0.0 ? -(c.deflection + b.param[1][i] / b.param[0][i]) : 0.0;
          c.in_contact = c.force != 0.0;
        } else if (type == ConnectorType::centreplate || type == ConnectorType::wheel_rail_contact) {
          c.gap_element = r == 0;
          c.clearance = -c.deflection;
          c.in_contact = c.deflection > 0.0;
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
    res.connectors.push_back(c);
  }
  return res;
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
    if (c.type == "wheel_rail_contact") {
      std::snprintf(line, sizeof line, "    %-36s %12.2f  (compression %.6f m)\n", c.name.c_str(), c.force, c.deflection);
      o << line;
      wheels += c.force;
    }
  std::snprintf(line, sizeof line, "    sum %.2f N = %.12f x total weight\n", wheels,
                r.total_weight != 0 ? wheels / r.total_weight : 0.0);
  o << line;
  o << "  centreplates and sidebearers: load [N], d [m], clearance [m]:\n";
  for (const auto& c : r.connectors)
    if (c.type == "centreplate" || c.type == "sidebearer" || c.type == "constant_contact_sidebearer") {
      std::snprintf(line, sizeof line, "    %-32s %-9s %12.2f  d %+.6f  clearance %+.6f  %s\n", c.name.c_str(),
                    c.row.c_str(), c.force, c.deflection, c.clearance,
                    c.in_contact || (c.type == "centreplate" && c.row == "lateral" && c.force != 0) ? "contact" : "open");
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
