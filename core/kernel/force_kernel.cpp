#include "core/kernel/force_kernel.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

#include "components/connectors/connector_list.hpp"
#include "core/kernel/compiled_kernel.hpp"

namespace railcar {

namespace {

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
    double s = -0.0;  // -0.0 + a is a: the compiled kernel starts at the first term (kernel_codegen.cpp)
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
    double s = -0.0;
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

/// One batch of one law (connector_law.hpp), in connector order: each
/// instance's rows read their coordinates (row 0 against the rail for a
/// wheel/rail law), the law gives the forces, which are stored per row and, with
/// `accumulate`, added to the coordinates' sums. A friction memory is written to
/// d.slip when `commit` (listing numerics: every evaluation; commit_step), else
/// to d.slip_trial; an integrated one is the integrator's: its rate goes to
/// d.slip_rate and commit_step leaves it alone. Without `accumulate` (commit_step)
/// only laws with memory run.
template <class Law>
void evaluate_batch(const ConnectorBatch& b, Data& d, bool commit, bool accumulate) {
  constexpr int R = Law::rows;
  if constexpr (Law::memory_slots == 0) {
    if (!accumulate) return;
  }
  double* out = d.force[static_cast<int>(b.type)].data();
  const double *x = d.coord_x.data(), *v = d.coord_v.data();
  double* f = d.coord_f.data();
  double* memory = commit ? d.slip.data() : d.slip_trial.data();
  for (int i = 0; i < b.count; ++i) {
    LawInput<R> in;
    const int* c = b.coord.data() + i * R;
    for (int r = 0; r < R; ++r) {
      in.x[r] = x[c[r]];
      in.v[r] = Law::reads_rate ? v[c[r]] : 0.0;
    }
    if constexpr (Law::uses_rail) {
      const int rl = b.rail[i];
      in.x[0] = d.rail_z[rl] + x[c[0]];
      in.v[0] = d.rail_zd[rl] + v[c[0]];
    }
    in.memory = Law::memory_slots > 0 ? d.slip[b.memory[i]] : 0.0;
    if constexpr (Law::memory_slots > 0) {
      if (!accumulate && Law::integrated(b.law[i])) continue;  // its memory is the integrator's
    }
    const LawOutput<R> o = Law::evaluate(b.p(i), b.law[i], in);
    if constexpr (Law::memory_slots > 0) {
      if (Law::integrated(b.law[i])) d.slip_rate[b.memory[i]] = o.memory_rate;
      else memory[b.memory[i]] = o.memory;
    }
    for (int r = 0; r < R; ++r) {
      out[i * R + r] = o.f[r];
      if (accumulate) f[c[r]] += o.f[r];
    }
  }
}

using BatchEvaluator = void (*)(const ConnectorBatch&, Data&, bool, bool);
#define RAILCAR_EVALUATOR_ONE(name, Law) &evaluate_batch<Law>,
constexpr BatchEvaluator kEvaluate[] = {RAILCAR_CONNECTOR_TYPES(RAILCAR_EVALUATOR_ONE)};
#undef RAILCAR_EVALUATOR_ONE

/// Every built-in batch, in list order.
void evaluate_connectors(const Model& m, Data& d, bool commit, bool accumulate) {
  for (int t = 0; t < kConnectorTypeCount; ++t)
    if (m.batches[t].count > 0) kEvaluate[t](m.batches[t], d, commit, accumulate);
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
  for (int c = 0; c < m.coords.count; ++c) f[c] = -0.0;  // sums from -0.0: see gather_any

  evaluate_connectors(m, d, m.numerics == Numerics::listing, true);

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
      double acc = -0.0;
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
      double acc = -0.0;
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
  evaluate_connectors(m, d, true, false);
}

}  // namespace railcar
