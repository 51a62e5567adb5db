#include "core/kernel/force_kernel.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

#include "components/connectors/centreplate.hpp"
#include "components/connectors/clearance_spring.hpp"
#include "components/connectors/constant_contact_sidebearer.hpp"
#include "components/connectors/linear_spring.hpp"
#include "components/connectors/sidebearer.hpp"
#include "components/connectors/slider_friction.hpp"
#include "components/connectors/stucki_damper.hpp"
#include "components/connectors/viscous_damper.hpp"
#include "components/connectors/wheel_rail_contact.hpp"
#include "core/kernel/compiled_kernel.hpp"

namespace railcar {

namespace {

template <ConnectorType T>
const ConnectorBatch& batch_of(const Model& m) {
  return m.batches[static_cast<int>(T)];
}
template <ConnectorType T>
double* force_of(Data& d) {
  return d.force[static_cast<int>(T)].data();
}

/// Coordinates of one group: `width` terms each, unrolled at compile time.
template <int W>
void gather_fixed(const KernelLayout::Group& g, const int* dof, const double* coeff, const double* q, double* x) {
  dof += g.term;
  coeff += g.term;
  for (int c = g.begin; c < g.end; ++c, dof += W, coeff += W) {
    double s = coeff[0] * q[dof[0]];
#pragma GCC unroll 16
    for (int j = 1; j < W; ++j) s += coeff[j] * q[dof[j]];
    x[c] = s;
  }
}

void gather_any(const KernelLayout::Group& g, const int* dof, const double* coeff, const double* q, double* x) {
  dof += g.term;
  coeff += g.term;
  for (int c = g.begin; c < g.end; ++c, dof += g.width, coeff += g.width) {
    double s = 0.0;
    for (int j = 0; j < g.width; ++j) s += coeff[j] * q[dof[j]];
    x[c] = s;
  }
}

void gather(const std::vector<KernelLayout::Group>& groups, const CoordinateTable& ct, const double* q, double* x) {
  const int* dof = ct.dof.data();
  const double* coeff = ct.coeff.data();
  for (const auto& g : groups) {
    switch (g.width) {
      case 1: gather_fixed<1>(g, dof, coeff, q, x); break;
      case 2: gather_fixed<2>(g, dof, coeff, q, x); break;
      case 3: gather_fixed<3>(g, dof, coeff, q, x); break;
      case 4: gather_fixed<4>(g, dof, coeff, q, x); break;
      case 5: gather_fixed<5>(g, dof, coeff, q, x); break;
      case 6: gather_fixed<6>(g, dof, coeff, q, x); break;
      case 7: gather_fixed<7>(g, dof, coeff, q, x); break;
      case 8: gather_fixed<8>(g, dof, coeff, q, x); break;
      default: gather_any(g, dof, coeff, q, x); break;
    }
  }
}

/// Force rows of one group: Qi[dof[r]] -= sum of `W` coeff * f[coord] terms.
template <int W>
void scatter_fixed(const KernelLayout::Group& g, const int* row_dof, const int* coord, const double* coeff,
                   const double* f, double* Qi) {
  coord += g.term;
  coeff += g.term;
  for (int r = g.begin; r < g.end; ++r, coord += W, coeff += W) {
    double s = coeff[0] * f[coord[0]];
#pragma GCC unroll 16
    for (int j = 1; j < W; ++j) s += coeff[j] * f[coord[j]];
    Qi[row_dof[r]] -= s;
  }
}

void scatter_any(const KernelLayout::Group& g, const int* row_dof, const int* coord, const double* coeff,
                 const double* f, double* Qi) {
  coord += g.term;
  coeff += g.term;
  for (int r = g.begin; r < g.end; ++r, coord += g.width, coeff += g.width) {
    double s = 0.0;
    for (int j = 0; j < g.width; ++j) s += coeff[j] * f[coord[j]];
    Qi[row_dof[r]] -= s;
  }
}

void scatter(const KernelLayout& L, const double* f, double* Qi) {
  const int* row_dof = L.force_dof.data();
  const int* coord = L.force_coord.data();
  const double* coeff = L.force_coeff.data();
  for (const auto& g : L.force_groups) {
    switch (g.width) {
      case 1: scatter_fixed<1>(g, row_dof, coord, coeff, f, Qi); break;
      case 2: scatter_fixed<2>(g, row_dof, coord, coeff, f, Qi); break;
      case 3: scatter_fixed<3>(g, row_dof, coord, coeff, f, Qi); break;
      case 4: scatter_fixed<4>(g, row_dof, coord, coeff, f, Qi); break;
      case 5: scatter_fixed<5>(g, row_dof, coord, coeff, f, Qi); break;
      case 6: scatter_fixed<6>(g, row_dof, coord, coeff, f, Qi); break;
      case 7: scatter_fixed<7>(g, row_dof, coord, coeff, f, Qi); break;
      case 8: scatter_fixed<8>(g, row_dof, coord, coeff, f, Qi); break;
      case 10: scatter_fixed<10>(g, row_dof, coord, coeff, f, Qi); break;
      case 12: scatter_fixed<12>(g, row_dof, coord, coeff, f, Qi); break;
      default: scatter_any(g, row_dof, coord, coeff, f, Qi); break;
    }
  }
}

/// d_c for every coordinate and, where a connector reads it, its rate.
void evaluate_coordinates(const Model& m, const double* q, const double* qd, double* x, double* v) {
  gather(m.kernel.position_groups, m.coords, q, x);
  gather(m.kernel.rate_groups, m.coords, qd, v);
}

// Sliders: param[0] = K_F, param[1] = F_C, law = SliderMemory. `commit` writes
// d.slip, else d.slip_trial; integrated sliders read d.slip and write d.slip_rate.
// With `accumulate`, the forces are added to the coordinates' sums (a derivative
// evaluation); without, only the memories are updated (commit_step).
void sliders(const Model& m, Data& d, bool commit, bool accumulate) {
  const ConnectorBatch& b = batch_of<ConnectorType::slider_friction>(m);
  double* out = force_of<ConnectorType::slider_friction>(d);
  double* memory = commit ? d.slip.data() : d.slip_trial.data();
  const double* K = b.param[0].data();
  const double* FC = b.param[1].data();
  const double *x = d.coord_x.data(), *v = d.coord_v.data();
  double* f = d.coord_f.data();
  for (int i = 0; i < b.count; ++i) {
    const int s = b.memory[i], c = b.coord[i];
    if (b.law[i] == static_cast<int>(SliderMemory::integrated)) {
      if (!accumulate) continue;  // its memory is the integrator's, never committed here
      const SliderRate r = integrated_slider_friction(K[i], FC[i], x[c], v[c], d.slip[s]);
      d.slip_rate[s] = r.slip_rate;
      out[i] = r.force;
      f[c] += r.force;
      continue;
    }
    const SliderResult r = slider_friction(K[i], FC[i], x[c], v[c], d.slip[s]);
    memory[s] = r.slip;
    out[i] = r.force;
    if (accumulate) f[c] += r.force;
  }
}

}  // namespace

void derivative(const Model& m, Data& d, const double* y, double* ydot) {
  if (m.compiled_kernel) return compiled_derivative(m, d, y, ydot);
  const int nq = m.nq;
  const double* q = y;
  const double* qd = y + nq;
  std::memcpy(ydot, qd, sizeof(double) * nq);
  evaluate_coordinates(m, q, qd, d.coord_x.data(), d.coord_v.data());
  const double *x = d.coord_x.data(), *v = d.coord_v.data();
  double* f = d.coord_f.data();
  for (int c = 0; c < m.coords.count; ++c) f[c] = 0.0;

  {  // Linear springs: param[0] = K.
    const ConnectorBatch& b = batch_of<ConnectorType::linear_spring>(m);
    double* out = force_of<ConnectorType::linear_spring>(d);
    const double* K = b.param[0].data();
    for (int i = 0; i < b.count; ++i) {
      const double F = linear_spring_force(K[i], x[b.coord[i]]);
      out[i] = F;
      f[b.coord[i]] += F;
    }
  }
  {  // Viscous dampers: param[0] = C.
    const ConnectorBatch& b = batch_of<ConnectorType::viscous_damper>(m);
    double* out = force_of<ConnectorType::viscous_damper>(d);
    const double* C = b.param[0].data();
    for (int i = 0; i < b.count; ++i) {
      const double F = viscous_damper_force(C[i], v[b.coord[i]]);
      out[i] = F;
      f[b.coord[i]] += F;
    }
  }
  {  // Clearance springs: param = K, tension clearance, compression clearance.
    const ConnectorBatch& b = batch_of<ConnectorType::clearance_spring>(m);
    double* out = force_of<ConnectorType::clearance_spring>(d);
    const double *K = b.param[0].data(), *CT = b.param[1].data(), *CC = b.param[2].data();
    for (int i = 0; i < b.count; ++i) {
      const double F =
          clearance_spring_force(K[i], CT[i], CC[i], static_cast<ClearanceLaw>(b.law[i]), x[b.coord[i]]);
      out[i] = F;
      f[b.coord[i]] += F;
    }
  }
  sliders(m, d, m.numerics == Numerics::listing, true);
  {  // Stucki dampers: param = C1, C2, C0, breakpoint velocity.
    const ConnectorBatch& b = batch_of<ConnectorType::stucki_damper>(m);
    double* out = force_of<ConnectorType::stucki_damper>(d);
    const double *C1 = b.param[0].data(), *C2 = b.param[1].data(), *C0 = b.param[2].data(), *VB = b.param[3].data();
    for (int i = 0; i < b.count; ++i) {
      const double F = stucki_damper_force(C1[i], C2[i], C0[i], VB[i], v[b.coord[i]]);
      out[i] = F;
      f[b.coord[i]] += F;
    }
  }
  {  // Wheel/rail contacts: param = K, C; d = z_rail - z_wheel.
    const ConnectorBatch& b = batch_of<ConnectorType::wheel_rail_contact>(m);
    double* out = force_of<ConnectorType::wheel_rail_contact>(d);
    const double *K = b.param[0].data(), *C = b.param[1].data();
    const double *rz = d.rail_z.data(), *rzd = d.rail_zd.data();
    for (int i = 0; i < b.count; ++i) {
      const int r = b.rail[i], c = b.coord[i];
      const double F = wheel_rail_contact_force(K[i], C[i], rz[r] + x[c], rzd[r] + v[c]);
      out[i] = F;
      f[c] += F;
    }
  }
  {  // Centreplate edges: param = K_V, K_L; rows 2i (vertical), 2i+1 (lateral).
    const ConnectorBatch& b = batch_of<ConnectorType::centreplate>(m);
    double* out = force_of<ConnectorType::centreplate>(d);
    const double *KV = b.param[0].data(), *KL = b.param[1].data();
    for (int i = 0; i < b.count; ++i) {
      const int cv = b.coord[2 * i], cl = b.coord[2 * i + 1];
      const CentreplateForces F = centreplate_forces(KV[i], KL[i], x[cv], x[cl]);
      out[2 * i] = F.vertical;
      out[2 * i + 1] = F.lateral;
      f[cv] += F.vertical;
      f[cl] += F.lateral;
    }
  }
  {  // Sidebearers: param = K, gap.
    const ConnectorBatch& b = batch_of<ConnectorType::sidebearer>(m);
    double* out = force_of<ConnectorType::sidebearer>(d);
    const double *K = b.param[0].data(), *G = b.param[1].data();
    for (int i = 0; i < b.count; ++i) {
      const double F = sidebearer_force(K[i], G[i], static_cast<ClearanceLaw>(b.law[i]), x[b.coord[i]]);
      out[i] = F;
      f[b.coord[i]] += F;
    }
  }
  {  // Constant-contact sidebearers: param = K, preload, C.
    const ConnectorBatch& b = batch_of<ConnectorType::constant_contact_sidebearer>(m);
    double* out = force_of<ConnectorType::constant_contact_sidebearer>(d);
    const double *K = b.param[0].data(), *P = b.param[1].data(), *C = b.param[2].data();
    for (int i = 0; i < b.count; ++i) {
      const int c = b.coord[i];
      const double F = constant_contact_sidebearer_force(K[i], P[i], C[i], x[c], v[c]);
      out[i] = F;
      f[c] += F;
    }
  }

  {  // Plugin connector laws, once per instance through the law's pointer.
    const PluginConnectorBatch& pb = m.plugin_connectors;
    double* mem = d.plugin_memory.data();
    for (int i = 0; i < pb.count; ++i) {
      const int c = pb.coord[i];
      double F;
      try {
        F = pb.force[i](pb.params.data() + pb.param_start[i], x[c], v[c], mem + pb.memory_start[i]);
      } catch (const std::exception& e) {
        throw std::runtime_error("connector '" + pb.names[i] + "' (" + pb.label[i] + "): " + e.what());
      } catch (...) {
        throw std::runtime_error("connector '" + pb.names[i] + "' (" + pb.label[i] + "): unknown exception");
      }
      d.plugin_force[i] = F;
      f[c] += F;
    }
  }

  // Generalised forces on the independent DOFs: gravity, modal stiffness and
  // damping, the listing lag, and every coordinate's summed force through (J T)^T.
  const KernelLayout& L = m.kernel;
  double* Qi = d.Qi.data();
  std::memcpy(Qi, L.gravity.data(), sizeof(double) * m.ni);
  for (size_t e = 0; e < L.body_coef.size(); ++e) Qi[L.body_row[e]] += L.body_coef[e] * y[L.body_state[e]];
  for (size_t e = 0; e < L.lag_coef.size(); ++e) Qi[L.lag_row[e]] -= L.lag_coef[e] * d.qdd_prev[L.lag_col[e]];
  scatter(L, f, Qi);

  // Mass solve, writing the reduced and the full accelerations.
  double* qddi = d.qddi.data();
  double* qdd = ydot + nq;
  for (size_t i = 0; i < L.diag_dof.size(); ++i) {
    const double a = L.diag_inv[i] * Qi[L.diag_dof[i]];
    qddi[L.diag_dof[i]] = a;
    qdd[L.diag_full[i]] = a;
  }
  for (size_t bk = 0; bk + 1 < L.dense_start.size(); ++bk) {
    const int s = L.dense_start[bk], n = L.dense_start[bk + 1] - s;
    const double* inv = L.dense_inv.data() + L.dense_inv_start[bk];
    for (int r = 0; r < n; ++r) {
      double acc = 0.0;
      for (int c = 0; c < n; ++c) acc += inv[r * n + c] * Qi[L.dense_dof[s + c]];
      qddi[L.dense_dof[s + r]] = acc;
      qdd[m.indep_full[L.dense_dof[s + r]]] = acc;
    }
  }
  // Constrained DOFs: qdd_dep = T_dep qdd_i.
  {
    const int ndep = static_cast<int>(m.dep_full.size());
    const int *ds = m.dep_start.data(), *dc = m.dep_col.data(), *df = m.dep_full.data();
    const double* dcoef = m.dep_coef.data();
    for (int i = 0; i < ndep; ++i) {
      double acc = 0.0;
      for (int e = ds[i]; e < ds[i + 1]; ++e) acc += dcoef[e] * qddi[dc[e]];
      qdd[df[i]] = acc;
    }
  }
  for (int c : L.lag_cols) d.qdd_prev[c] = qdd[c];
}

void commit_step(const Model& m, Data& d, const double* y) {
  if (m.numerics == Numerics::listing) return;
  if (m.compiled_kernel) return compiled_commit_step(m, d, y);
  evaluate_coordinates(m, y, y + m.nq, d.coord_x.data(), d.coord_v.data());
  sliders(m, d, true, false);
}

}  // namespace railcar
