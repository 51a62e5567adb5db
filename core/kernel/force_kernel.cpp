#include "core/kernel/force_kernel.hpp"

#include "components/connectors/centreplate.hpp"
#include "components/connectors/clearance_spring.hpp"
#include "components/connectors/linear_spring.hpp"
#include "components/connectors/sidebearer.hpp"
#include "components/connectors/slider_friction.hpp"
#include "components/connectors/stucki_damper.hpp"
#include "components/connectors/viscous_damper.hpp"
#include "components/connectors/wheel_rail_contact.hpp"

namespace railcar {

namespace {

inline double gather(const ConnectorBatch& b, int row, const double* x) {
  double s = 0.0;
  for (int k = b.row_start[row]; k < b.row_start[row + 1]; ++k) s += b.coeff[k] * x[b.dof[k]];
  return s;
}

inline void scatter(const ConnectorBatch& b, int row, double F, double* Q) {
  for (int k = b.row_start[row]; k < b.row_start[row + 1]; ++k) Q[b.dof[k]] -= b.coeff[k] * F;
}

template <ConnectorType T>
const ConnectorBatch& batch_of(const Model& m) {
  return m.batches[static_cast<int>(T)];
}
template <ConnectorType T>
double* force_of(Data& d) {
  return d.force[static_cast<int>(T)].data();
}

// Sliders: param[0] = K_F, param[1] = F_C. `commit` writes d.slip, else d.slip_trial.
void sliders(const Model& m, Data& d, const double* q, const double* qd, double* Q, bool commit) {
  const ConnectorBatch& b = batch_of<ConnectorType::slider_friction>(m);
  double* out = force_of<ConnectorType::slider_friction>(d);
  double* memory = commit ? d.slip.data() : d.slip_trial.data();
  const double* K = b.param[0].data();
  const double* FC = b.param[1].data();
  for (int i = 0; i < b.count; ++i) {
    const int s = b.memory[i];
    const SliderResult r = slider_friction(K[i], FC[i], gather(b, i, q), gather(b, i, qd), d.slip[s]);
    memory[s] = r.slip;
    out[i] = r.force;
    if (Q) scatter(b, i, r.force, Q);
  }
}

}  // namespace

void derivative(const Model& m, Data& d, const double* y, double* ydot) {
  const int nq = m.nq;
  const double* q = y;
  const double* qd = y + nq;
  double* Q = d.Q.data();
  for (int k = 0; k < nq; ++k) {
    ydot[k] = qd[k];
    Q[k] = 0.0;
  }

  {  // Linear springs: param[0] = K.
    const ConnectorBatch& b = batch_of<ConnectorType::linear_spring>(m);
    double* out = force_of<ConnectorType::linear_spring>(d);
    const double* K = b.param[0].data();
    for (int i = 0; i < b.count; ++i) {
      const double F = linear_spring_force(K[i], gather(b, i, q));
      out[i] = F;
      scatter(b, i, F, Q);
    }
  }
  {  // Viscous dampers: param[0] = C.
    const ConnectorBatch& b = batch_of<ConnectorType::viscous_damper>(m);
    double* out = force_of<ConnectorType::viscous_damper>(d);
    const double* C = b.param[0].data();
    for (int i = 0; i < b.count; ++i) {
      const double F = viscous_damper_force(C[i], gather(b, i, qd));
      out[i] = F;
      scatter(b, i, F, Q);
    }
  }
  {  // Clearance springs: param = K, tension clearance, compression clearance.
    const ConnectorBatch& b = batch_of<ConnectorType::clearance_spring>(m);
    double* out = force_of<ConnectorType::clearance_spring>(d);
    const double *K = b.param[0].data(), *CT = b.param[1].data(), *CC = b.param[2].data();
    for (int i = 0; i < b.count; ++i) {
      const double F =
          clearance_spring_force(K[i], CT[i], CC[i], static_cast<ClearanceLaw>(b.law[i]), gather(b, i, q));
      out[i] = F;
      scatter(b, i, F, Q);
    }
  }
  sliders(m, d, q, qd, Q, m.numerics == Numerics::listing);
  {  // Stucki dampers: param = C1, C2, C0, breakpoint velocity.
    const ConnectorBatch& b = batch_of<ConnectorType::stucki_damper>(m);
    double* out = force_of<ConnectorType::stucki_damper>(d);
    const double *C1 = b.param[0].data(), *C2 = b.param[1].data(), *C0 = b.param[2].data(), *VB = b.param[3].data();
    for (int i = 0; i < b.count; ++i) {
      const double F = stucki_damper_force(C1[i], C2[i], C0[i], VB[i], gather(b, i, qd));
      out[i] = F;
      scatter(b, i, F, Q);
    }
  }
  {  // Wheel/rail contacts: param = K, C; d = z_rail - z_wheel.
    const ConnectorBatch& b = batch_of<ConnectorType::wheel_rail_contact>(m);
    double* out = force_of<ConnectorType::wheel_rail_contact>(d);
    const double *K = b.param[0].data(), *C = b.param[1].data();
    const double *rz = d.rail_z.data(), *rzd = d.rail_zd.data();
    for (int i = 0; i < b.count; ++i) {
      const int r = b.rail[i];
      const double F = wheel_rail_contact_force(K[i], C[i], rz[r] + gather(b, i, q), rzd[r] + gather(b, i, qd));
      out[i] = F;
      scatter(b, i, F, Q);
    }
  }
  {  // Centreplate edges: param = K_V, K_L; rows 2i (vertical), 2i+1 (lateral).
    const ConnectorBatch& b = batch_of<ConnectorType::centreplate>(m);
    double* out = force_of<ConnectorType::centreplate>(d);
    const double *KV = b.param[0].data(), *KL = b.param[1].data();
    for (int i = 0; i < b.count; ++i) {
      const CentreplateForces F = centreplate_forces(KV[i], KL[i], gather(b, 2 * i, q), gather(b, 2 * i + 1, q));
      out[2 * i] = F.vertical;
      out[2 * i + 1] = F.lateral;
      scatter(b, 2 * i, F.vertical, Q);
      scatter(b, 2 * i + 1, F.lateral, Q);
    }
  }
  {  // Sidebearers: param = K, gap.
    const ConnectorBatch& b = batch_of<ConnectorType::sidebearer>(m);
    double* out = force_of<ConnectorType::sidebearer>(d);
    const double *K = b.param[0].data(), *G = b.param[1].data();
    for (int i = 0; i < b.count; ++i) {
      const double F = sidebearer_force(K[i], G[i], static_cast<ClearanceLaw>(b.law[i]), gather(b, i, q));
      out[i] = F;
      scatter(b, i, F, Q);
    }
  }

  // Body forces: connector loads (scaled: the listing's torsion factor), gravity,
  // internal modal stiffness and damping.
  for (int k = 0; k < nq; ++k)
    Q[k] = Q[k] * m.load_scale[k] + m.gravity_force[k] - m.stiffness[k] * q[k] - m.damping[k] * qd[k];
  // Listing lag: coupling mass times the previous evaluation's accelerations.
  for (size_t e = 0; e < m.lag_value.size(); ++e) Q[m.lag_row[e]] -= m.lag_value[e] * d.qdd_prev[m.lag_col[e]];

  // T^T Q.
  double* Qi = d.Qi.data();
  for (int j = 0; j < m.ni; ++j) Qi[j] = Q[m.indep_full[j]];
  const int ndep = static_cast<int>(m.dep_full.size());
  for (int i = 0; i < ndep; ++i) {
    const double Qdep = Q[m.dep_full[i]];
    for (int e = m.dep_start[i]; e < m.dep_start[i + 1]; ++e) Qi[m.dep_col[e]] += m.dep_coef[e] * Qdep;
  }
  // Block solve with the stored inverses.
  double* qddi = d.qddi.data();
  const int nblocks = static_cast<int>(m.block_inv_start.size());
  for (int bk = 0; bk < nblocks; ++bk) {
    const int s = m.block_start[bk], n = m.block_start[bk + 1] - s;
    const double* inv = m.block_inv.data() + m.block_inv_start[bk];
    if (n == 1) {
      qddi[m.block_dof[s]] = inv[0] * Qi[m.block_dof[s]];
      continue;
    }
    for (int r = 0; r < n; ++r) {
      double acc = 0.0;
      for (int c = 0; c < n; ++c) acc += inv[r * n + c] * Qi[m.block_dof[s + c]];
      qddi[m.block_dof[s + r]] = acc;
    }
  }
  // qdd_full = T qdd.
  double* qdd = ydot + nq;
  for (int j = 0; j < m.ni; ++j) qdd[m.indep_full[j]] = qddi[j];
  for (int i = 0; i < ndep; ++i) {
    double acc = 0.0;
    for (int e = m.dep_start[i]; e < m.dep_start[i + 1]; ++e) acc += m.dep_coef[e] * qddi[m.dep_col[e]];
    qdd[m.dep_full[i]] = acc;
  }
  if (!m.lag_value.empty())
    for (int k = 0; k < nq; ++k) d.qdd_prev[k] = qdd[k];
}

void commit_step(const Model& m, Data& d, const double* y) {
  if (m.numerics == Numerics::listing) return;
  sliders(m, d, y, y + m.nq, nullptr, true);
}

}  // namespace railcar
