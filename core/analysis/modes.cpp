#include "core/analysis/modes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "core/analysis/force_evaluation.hpp"

namespace railcar {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

std::string stem_of(const std::string& body) { return body.substr(0, body.find('_')); }

const std::string& body_of(const Model& m, int dof) { return m.body_names[static_cast<size_t>(m.body_of(dof))]; }

/// What a mode name calls motion in full DOF k, from its declared kind: bounce,
/// lateral, roll, pitch...; a modal coordinate by its own name (bending, torsion).
std::string word(const Model& m, int k) {
  const DofKind& d = m.dof_kinds[static_cast<size_t>(k)];
  if (d.modal()) return m.dof_names[static_cast<size_t>(k)].substr(body_of(m, k).size() + 1);
  static const char* const along[] = {"longitudinal", "lateral", "bounce"};  // x, y, z
  static const char* const about[] = {"roll", "pitch", "yaw"};
  return (d.motion == DofKind::Motion::rotation ? about : along)[static_cast<int>(d.axis)];
}

/// The freedoms a carbody sways in: lateral translation and roll (its rigid ones).
bool sway(const DofKind& d) { return d.is_translation(Axis::y) || d.is_rotation(Axis::x); }

/// dd/dq_i of coordinate c: d = sum coeff q_full, q_full = T q_i.
Eigen::VectorXd gradient_of(const Model& m, int c) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m.ni);
  for (int k = m.coords.start[c]; k < m.coords.start[c + 1]; ++k)
    g += m.coords.coeff[k] * m.T.row(m.coords.dof[k]).transpose();
  return g;
}

/// Each instance of a law that declares a describing function, its rows
/// described at the amplitude (switched off in the differentiated copy by the caller).
void describe_rows(const Model& m, ConnectorType type, int i, const Eigen::VectorXd& q, LinearModel& lin) {
  const ConnectorBatch& b = m.batch(type);
  std::vector<double> rest;
  for (int k = 0; k < b.rows_per; ++k) rest.push_back(m.coords.value(b.coord[i * b.rows_per + k], q.data()));
  for (int k = 0; k < b.rows_per; ++k) {
    DescribedRow d;
    d.type = type;
    d.mode = b.law[i];
    d.row = k;
    d.name = b.names[i];
    d.p.assign(b.p(i), b.p(i) + b.stride);
    d.rest = rest;
    d.gradient = gradient_of(m, b.coord[i * b.rows_per + k]);
    lin.described.push_back(std::move(d));
  }
}

/// What --amplitude did, said in the notes: per described type its count and
/// contact fractions, and which laws present declare no describing function.
void describe_notes(const Model& m, LinearModel& lin) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "--amplitude %.4g m: the relative displacement amplitude across each friction and gap "
                "connector, linearised by its describing function about its rest coordinate", lin.amplitude);
  lin.notes.push_back(buf);
  for (int t = 0; t < static_cast<int>(ConnectorType::count); ++t) {
    const ConnectorType type = static_cast<ConnectorType>(t);
    if (m.batch(type).count == 0) continue;
    const ConnectorTypeInfo& info = connector_info(type);
    if (!info.describe) continue;
    int rows = 0;
    double lo = 2.0, hi = -1.0;
    for (const DescribedRow& d : lin.described) {
      if (d.type != type) continue;
      ++rows;
      const LawDescribing f = info.describe(d.p.data(), d.mode, d.row, d.rest.data(), lin.amplitude, 1.0);
      if (f.contact_fraction >= 0.0) {
        lo = std::min(lo, f.contact_fraction);
        hi = std::max(hi, f.contact_fraction);
      }
    }
    std::string line = std::string(info.name) + ": " + std::to_string(rows) + " rows by describing function";
    if (hi >= 0.0) {
      std::snprintf(buf, sizeof buf, ", in contact %.0f-%.0f %% of the cycle", 100.0 * lo, 100.0 * hi);
      line += buf;
    }
    lin.notes.push_back(line);
  }
  std::string fallback;
  for (const ConnectorBatch& b : m.batches)
    if (b.count > 0 && !connector_info(b.type).describe) fallback += (fallback.empty() ? "" : ", ") + connector_type_name(b.type);
  if (m.plugin_connectors.count > 0) fallback += std::string(fallback.empty() ? "" : ", ") + "plugin connectors";
  if (!fallback.empty())
    lin.notes.push_back("no describing function declared, linearised about rest (their tangent, exact for a linear "
                        "law): " + fallback);
}

}  // namespace

void add_described(const LinearModel& lin, double omega, Eigen::MatrixXd& K, Eigen::MatrixXd& C) {
  for (const DescribedRow& d : lin.described) {
    const LawDescribing f =
        connector_info(d.type).describe(d.p.data(), d.mode, d.row, d.rest.data(), lin.amplitude, omega);
    const Eigen::MatrixXd ggT = d.gradient * d.gradient.transpose();
    if (f.stiffness != 0.0) K += f.stiffness * ggT;
    if (f.damping != 0.0 && lin.damping) C += f.damping * ggT;
  }
}

LinearModel linearise(const Model& m, const EquilibriumResult& r, const ModalOptions& o) {
  LinearModel lin;
  ForceEvaluation ev(m);
  const int ni = m.ni;
  for (int j = 0; j < ni; ++j) lin.dof_names.push_back(m.dof_names[m.indep_full[j]]);
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(r.q.data(), m.nq);
  Eigen::VectorXd qi(ni);
  for (int j = 0; j < ni; ++j) qi[j] = q[m.indep_full[j]];
  const bool amplitude = o.amplitude > 0.0;
  lin.amplitude = o.amplitude;
  lin.damping = o.damping;
  // --amplitude: a law that declares its describing function: out of the
  // differentiated copy (its open(), or a friction force of 0), in lin.described.
  const auto described = [&](ConnectorType type) { return amplitude && connector_info(type).describe != nullptr; };
  for (int t = 0; t < static_cast<int>(ConnectorType::count); ++t) {
    const ConnectorType type = static_cast<ConnectorType>(t);
    if (!described(type)) continue;
    for (int i = 0; i < m.batch(type).count; ++i) {
      describe_rows(m, type, i, q, lin);
      ev.switch_off(type, i);
    }
  }

  // Contacts as at rest: what is open stays open (switched off in the copy).
  size_t row = 0;
  int off = 0;
  for (int t = 0; t < static_cast<int>(ConnectorType::count); ++t) {
    const ConnectorType type = static_cast<ConnectorType>(t);
    const ConnectorBatch& b = m.batch(type);
    const ConnectorTypeInfo& info = connector_info(type);
    for (int i = 0; i < b.count; ++i)
      for (int k = 0; k < b.rows_per; ++k, ++row) {
        const ConnectorRest& c = r.connectors[row];
        if (k != 0 || !c.gap_element || described(type)) continue;
        if (!c.in_contact) {
          ev.switch_off(type, i);  // the law's open(): no force, no stiffness, no damping
          ++off;
        } else if (std::abs(c.clearance) < 10.0 * o.position_step && !info.has_clearance_edge) {
          lin.notes.push_back("'" + c.name + "' is in contact within 10 steps of its edge: the differences may cross it");
        }
      }
  }
  PluginConnectorBatch& pb = ev.model.plugin_connectors;  // plugin gap elements (plugin ABI 3)
  for (int i = 0; i < pb.count; ++i, ++row) {
    const ConnectorRest& c = r.connectors[row];
    if (!c.gap_element || c.in_contact) continue;
    pb.force[i] = [](const double*, double, double, double*) { return 0.0; };
    ++off;
  }
  lin.notes.push_back(std::to_string(off) + " gap elements and contacts open at rest are left out");

  // Friction: locked (memory of the rest force) or sliding (constant force).
  int locked = 0, friction_described = 0;
  for (const FrictionElement& fe : ev.friction) {
    if (described(fe.type)) {
      ev.slider_force[fe.slot] = 0.0;  // no force, no stiffness: its describing function stands in
      ++friction_described;
      continue;
    }
    const ConnectorTypeInfo& info = connector_info(fe.type);
    const double* p = ev.model.batch(fe.type).p(fe.index);
    const std::string& name = m.batch(fe.type).names[fe.index];
    const double s = r.slip[fe.slot];
    const double d = ev.coordinate(fe.coord, q);
    const double force = info.force_of_memory(p, d, s);
    const bool can_lock = std::abs(force) + p[0] * o.position_step < info.capacity(p, d);
    if (o.friction == FrictionLinearisation::locked && can_lock) {
      ev.slider_fixed[fe.slot] = 1;
      ev.slider_memory[fe.slot] = s;
      ++locked;
    } else {
      if (o.friction == FrictionLinearisation::locked)
        lin.notes.push_back("'" + name + "' carries its breakaway force at rest: treated as sliding");
      ev.slider_force[fe.slot] = force;
      if (force != 0.0) ev.hold(fe);
    }
  }
  if (!ev.friction.empty() && friction_described < static_cast<int>(ev.friction.size()))
    lin.notes.push_back(std::to_string(locked) + " of " + std::to_string(ev.friction.size()) +
                        " friction elements locked");
  if (amplitude) describe_notes(m, lin);

  lin.M = ev.mass();
  lin.K.resize(ni, ni);
  lin.C = Eigen::MatrixXd::Zero(ni, ni);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(ni);
  for (int j = 0; j < ni; ++j) {
    Eigen::VectorXd qp = qi, qm = qi;
    qp[j] += o.position_step;
    qm[j] -= o.position_step;
    lin.K.col(j) = -(ev.forces(qp, zero) - ev.forces(qm, zero)) / (2.0 * o.position_step);
    if (o.damping) {
      Eigen::VectorXd vp = zero, vm = zero;
      vp[j] = o.rate_step;
      vm[j] = -o.rate_step;
      lin.C.col(j) = -(ev.forces(qi, vp) - ev.forces(qi, vm)) / (2.0 * o.rate_step);
    }
  }
  return lin;
}

namespace {

void sort_modes(std::vector<Mode>& modes) {
  std::stable_sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) {
    if (a.oscillatory != b.oscillatory) return a.oscillatory;
    return a.frequency < b.frequency;
  });
}

/// The modes of M, C, K as they stand (no described rows).
std::vector<Mode> solve_modes(const LinearModel& lin, const Model& m) {
  const int n = static_cast<int>(lin.M.rows());
  const Eigen::MatrixXd Minv = lin.M.llt().solve(Eigen::MatrixXd::Identity(n, n));
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -Minv * lin.K;
  A.bottomRightCorner(n, n) = -Minv * lin.C;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A);
  // Carbodies, by their declared DOF kinds: modal DOFs (bending, torsion) or both
  // a rigid pitch and roll (a rigid carbody; a bolster has no pitch, a sideframe no roll).
  std::set<std::string> flexible, pitches, rolls;
  for (int k = 0; k < m.nq; ++k) {
    const DofKind& d = m.dof_kinds[k];
    if (d.modal()) flexible.insert(body_of(m, k));
    if (d.is_rotation(Axis::y)) pitches.insert(body_of(m, k));
    if (d.is_rotation(Axis::x)) rolls.insert(body_of(m, k));
  }
  for (const auto& b : pitches)
    if (rolls.count(b)) flexible.insert(b);

  std::vector<Mode> modes;
  for (int k = 0; k < 2 * n; ++k) {
    const std::complex<double> lam = es.eigenvalues()[k];
    const double mag = std::abs(lam);
    const bool osc = std::abs(lam.imag()) > 1e-9 * std::max(mag, 1.0);
    if (osc && lam.imag() < 0) continue;  // one of each conjugate pair
    Mode md;
    md.eigenvalue = lam;
    md.oscillatory = osc;
    md.frequency = mag / kTwoPi;
    md.damped_frequency = osc ? lam.imag() / kTwoPi : 0.0;
    md.damping_ratio = mag > 0 ? -lam.real() / mag : 0.0;
    if (std::abs(md.damping_ratio) < 1e-12) md.damping_ratio = 0.0;  // round-off of an undamped pair
    Eigen::VectorXcd phi = es.eigenvectors().col(k).head(n);
    int big = 0;
    phi.cwiseAbs().maxCoeff(&big);
    phi /= phi[big];
    md.shape = phi;
    // Energy fractions and the name.
    Eigen::VectorXd e(n);
    for (int j = 0; j < n; ++j) e[j] = lin.M(j, j) * std::norm(phi[j]);
    e /= e.sum();
    std::vector<int> order(n);
    for (int j = 0; j < n; ++j) order[j] = j;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return e[a] > e[b]; });
    for (int j : order)
      if (e[j] >= 0.05 && md.dominant.size() < 5) md.dominant.push_back({lin.dof_names[j], e[j]});
    std::map<std::string, double> category;
    std::map<std::string, std::vector<int>> members;
    for (int j = 0; j < n; ++j) {
      const int k = m.indep_full[j];
      const std::string& body = body_of(m, k);
      std::string key;
      if (flexible.count(body))
        key = sway(m.dof_kinds[k]) ? body + " sway" : body + " " + word(m, k);
      else
        key = stem_of(body) + " " + word(m, k);
      category[key] += e[j];
      members[key].push_back(j);
    }
    auto top = std::max_element(category.begin(), category.end(),
                                [](const auto& a, const auto& b) { return a.second < b.second; });
    std::string name = top->first;
    const std::vector<int>& mem = members[top->first];
    if (name.size() > 5 && name.ends_with(" sway")) {
      const std::string body = name.substr(0, name.size() - 5);
      int y = -1, r = -1;
      for (int j : mem) (m.dof_kinds[m.indep_full[j]].is_translation(Axis::y) ? y : r) = j;
      if (r < 0 || e[r] < 0.1 * top->second) {
        name = body + " lateral";
      } else {
        const double dz = y < 0 ? 0.0 : (phi[y] * std::conj(phi[r])).real() / std::norm(phi[r]);
        char buf[96];
        std::snprintf(buf, sizeof buf, "%s roll (centre %.2f m %s the cg)", dz < 0 ? "lower-centre" : "upper-centre",
                      std::abs(dz), dz < 0 ? "below" : "above");
        name = buf;
      }
    } else if (mem.size() >= 2) {
      // Two or more bodies of one kind (both bolsters, all wheelsets): in phase or not.
      std::vector<int> ms = mem;
      std::sort(ms.begin(), ms.end(), [&](int a, int b) { return e[a] > e[b]; });
      if (e[ms[1]] >= 0.2 * top->second) name += (phi[ms[0]] * std::conj(phi[ms[1]])).real() > 0 ? ", in phase" : ", anti-phase";
    }
    if (!osc && mag < 1e-6) name += " (rigid: no stiffness)";
    md.name = name;
    modes.push_back(md);
  }
  sort_modes(modes);
  return modes;
}

/// Modal assurance criterion |a^H b|^2 / (|a|^2 |b|^2): 1 for the same shape.
double shape_likeness(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  const double den = a.squaredNorm() * b.squaredNorm();
  return den > 0.0 ? std::norm(a.dot(b)) / den : 0.0;
}

/// The same mode found twice: its eigenvalue and its shape (a repeated
/// eigenvalue, the lead and trailing trucks' twin modes, has two shapes).
bool same_eigenvalue(const Mode& a, const Mode& b) {
  return std::abs(a.eigenvalue - b.eigenvalue) <= 1e-7 * std::max(std::abs(a.eigenvalue), 1e-12) &&
         shape_likeness(a.shape, b.shape) > 0.99;
}

}  // namespace

std::vector<Mode> modes_of(const LinearModel& lin, const Model& m) {
  if (lin.described.empty()) return solve_modes(lin, m);
  // The describing functions damp by frequency (friction 4 F_C / (pi w X), the
  // Stucki damper at w X): each mode is the eigenpair of the model evaluated at
  // its own frequency, found by fixed-point iteration from a 1 Hz start and
  // followed by its shape. Frequencies are floored at 0.01 Hz (a rigid mode).
  const auto at = [&](double hz) {
    LinearModel l;
    l.M = lin.M;
    l.K = lin.K;
    l.C = lin.C;
    l.dof_names = lin.dof_names;
    l.damping = lin.damping;
    add_described(lin, kTwoPi * std::max(hz, 0.01), l.K, l.C);
    return solve_modes(l, m);
  };
  std::vector<Mode> out;
  for (const Mode& start : at(1.0)) {
    if (!start.oscillatory) continue;
    Mode cur = start;
    for (int it = 0; it < 60; ++it) {
      const std::vector<Mode> next = at(cur.frequency);
      size_t best = 0;
      for (size_t j = 1; j < next.size(); ++j)
        if (shape_likeness(cur.shape, next[j].shape) > shape_likeness(cur.shape, next[best].shape)) best = j;
      const bool settled = std::abs(next[best].frequency - cur.frequency) <= 1e-9 * std::max(cur.frequency, 1e-12);
      cur = next[best];
      if (settled || !cur.oscillatory) break;
    }
    if (std::none_of(out.begin(), out.end(), [&](const Mode& e) { return same_eigenvalue(e, cur); }))
      out.push_back(cur);
  }
  // The real eigenvalues (overdamped or rigid) with the damping of the lowest mode's frequency.
  double lowest = 1.0;
  bool any = false;
  for (const Mode& md : out)
    if (md.oscillatory) {
      lowest = any ? std::min(lowest, md.frequency) : md.frequency;
      any = true;
    }
  for (const Mode& md : at(lowest))
    if (!md.oscillatory && std::none_of(out.begin(), out.end(), [&](const Mode& e) { return same_eigenvalue(e, md); }))
      out.push_back(md);
  sort_modes(out);
  return out;
}

ModalResult modal_analysis(const Model& m, const ModalOptions& o) {
  ModalResult res;
  res.equilibrium = static_equilibrium(m, o.equilibrium);
  if (!res.equilibrium.found) return res;
  res.linear = linearise(m, res.equilibrium, o);
  res.modes = modes_of(res.linear, m);
  return res;
}

std::string linearised_about(const Model& /*m*/, const ModalResult& r) {
  char buf[160];
  if (r.linear.amplitude > 0.0) {
    std::snprintf(buf, sizeof buf, "describing functions at X = %.4g m", r.linear.amplitude);
    return buf;
  }
  // The sidebearers: the contacts whose time in contact the run metrics count.
  int total = 0, open = 0;
  for (const ConnectorRest& c : r.equilibrium.connectors)
    if (c.role == MetricRole::contact_time && c.gap_element) {
      ++total;
      open += c.in_contact ? 0 : 1;
    }
  if (total == 0) return "linear about rest";
  std::snprintf(buf, sizeof buf, "linear about rest, the sidebearers %s (%d of %d open)",
                open == total ? "open" : (open == 0 ? "closed" : "partly open"), open, total);
  return buf;
}

std::string modes_report(const ModalResult& r) {
  std::ostringstream o;
  char line[512];
  for (const auto& n : r.linear.notes) o << "  note: " << n << "\n";
  o << "  mode  f_n [Hz]  zeta     name                                      dominant DOFs (kinetic energy share)\n";
  int k = 0;
  for (const Mode& md : r.modes) {
    std::string dom;
    for (const auto& d : md.dominant) {
      char b[96];
      std::snprintf(b, sizeof b, "%s%s %.0f%%", dom.empty() ? "" : ", ", d.dof.c_str(), 100.0 * d.fraction);
      dom += b;
    }
    if (md.oscillatory)
      std::snprintf(line, sizeof line, "  %4d  %8.3f  %7.4f  %-40s  %s\n", ++k, md.frequency, md.damping_ratio,
                    md.name.c_str(), dom.c_str());
    else
      std::snprintf(line, sizeof line, "  %4d  real eigenvalue %+.4g 1/s (non-oscillatory)  %-24s  %s\n", ++k,
                    md.eigenvalue.real(), md.name.c_str(), dom.c_str());
    o << line;
  }
  return o.str();
}

}  // namespace railcar
