#include "core/assembler/kernel_layout.hpp"

#include <algorithm>
#include <map>
#include <numeric>

namespace railcar {

namespace {

/// Sorts the coordinates (rated first, then by number of terms) and remaps the batches.
void order_coordinates(Model& m) {
  CoordinateTable& ct = m.coords;
  std::vector<int> order(ct.count);
  std::iota(order.begin(), order.end(), 0);
  auto width = [&](int c) { return ct.start[c + 1] - ct.start[c]; };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (ct.rated[a] != ct.rated[b]) return ct.rated[a] > ct.rated[b];
    return width(a) < width(b);
  });
  std::vector<int> new_index(ct.count);
  CoordinateTable sorted;
  for (int n = 0; n < ct.count; ++n) {
    const int c = order[n];
    new_index[c] = n;
    for (int k = ct.start[c]; k < ct.start[c + 1]; ++k) {
      sorted.dof.push_back(ct.dof[k]);
      sorted.coeff.push_back(ct.coeff[k]);
    }
    sorted.start.push_back(static_cast<int>(sorted.dof.size()));
    sorted.rated.push_back(ct.rated[c]);
  }
  sorted.count = ct.count;
  ct = std::move(sorted);
  for (auto& b : m.batches)
    for (int& c : b.coord) c = new_index[c];
  for (int& c : m.plugin_connectors.coord) c = new_index[c];
}

void group(const CoordinateTable& ct, bool rated_only, std::vector<KernelLayout::Group>& out) {
  for (int c = 0; c < ct.count;) {
    if (rated_only && !ct.rated[c]) break;
    const int w = ct.start[c + 1] - ct.start[c];
    int e = c + 1;
    while (e < ct.count && ct.start[e + 1] - ct.start[e] == w && (!rated_only || ct.rated[e])) ++e;
    out.push_back({c, e, w, ct.start[c]});
    c = e;
  }
}

}  // namespace

void lay_out_kernel(Model& m, const Eigen::MatrixXd& lag) {
  order_coordinates(m);
  KernelLayout& k = m.kernel;
  k = KernelLayout{};
  group(m.coords, false, k.position_groups);
  group(m.coords, true, k.rate_groups);

  const int nq = m.nq, ni = m.ni;
  // T^T as rows over the full DOFs: Tt[j] = {(full k, T(k, j))}.
  std::vector<std::map<int, double>> Tt(ni);
  for (int kf = 0; kf < nq; ++kf)
    for (int j = 0; j < ni; ++j)
      if (m.T(kf, j) != 0.0) Tt[j][kf] = m.T(kf, j);

  // Connector forces: Qi[j] -= sum_c (sum_k T(k,j) * scale_k * J(c,k)) f_c.
  std::vector<std::vector<std::pair<int, double>>> rows(ni);
  for (int j = 0; j < ni; ++j) {
    std::map<int, double> row;  // coordinate -> coefficient
    for (const auto& [kf, t] : Tt[j])
      for (int c = 0; c < m.coords.count; ++c)
        for (int e = m.coords.start[c]; e < m.coords.start[c + 1]; ++e)
          if (m.coords.dof[e] == kf) row[c] += t * m.load_scale[kf] * m.coords.coeff[e];
    for (const auto& [c, a] : row)
      if (a != 0.0) rows[j].emplace_back(c, a);
  }
  std::vector<int> by_width(ni);
  std::iota(by_width.begin(), by_width.end(), 0);
  std::stable_sort(by_width.begin(), by_width.end(), [&](int a, int b) { return rows[a].size() < rows[b].size(); });
  for (int r = 0; r < ni;) {
    const int w = static_cast<int>(rows[by_width[r]].size());
    int e = r;
    const int term = static_cast<int>(k.force_coord.size());
    for (; e < ni && static_cast<int>(rows[by_width[e]].size()) == w; ++e) {
      k.force_dof.push_back(by_width[e]);
      for (const auto& [c, a] : rows[by_width[e]]) {
        k.force_coord.push_back(c);
        k.force_coeff.push_back(a);
      }
    }
    if (w > 0) k.force_groups.push_back({r, e, w, term});
    r = e;
  }

  // Body terms: gravity (constant), modal stiffness on q and damping on qd.
  k.gravity.assign(ni, 0.0);
  for (int j = 0; j < ni; ++j)
    for (const auto& [kf, t] : Tt[j]) {
      k.gravity[j] += t * m.gravity_force[kf];
      if (m.stiffness[kf] != 0.0) {
        k.body_row.push_back(j);
        k.body_state.push_back(kf);
        k.body_coef.push_back(-t * m.stiffness[kf]);
      }
      if (m.damping[kf] != 0.0) {
        k.body_row.push_back(j);
        k.body_state.push_back(nq + kf);
        k.body_coef.push_back(-t * m.damping[kf]);
      }
    }

  // Listing lag.
  for (int r = 0; r < nq; ++r)
    for (int c = 0; c < nq; ++c)
      if (lag(r, c) != 0.0)
        for (int j = 0; j < ni; ++j)
          if (m.T(r, j) != 0.0) {
            k.lag_row.push_back(j);
            k.lag_col.push_back(c);
            k.lag_coef.push_back(m.T(r, j) * lag(r, c));
            if (std::find(k.lag_cols.begin(), k.lag_cols.end(), c) == k.lag_cols.end()) k.lag_cols.push_back(c);
          }

  // Mass solve.
  const int nblocks = static_cast<int>(m.block_inv_start.size());
  for (int b = 0; b < nblocks; ++b) {
    const int s = m.block_start[b], n = m.block_start[b + 1] - s;
    const double* inv = m.block_inv.data() + m.block_inv_start[b];
    if (n == 1) {
      k.diag_dof.push_back(m.block_dof[s]);
      k.diag_full.push_back(m.indep_full[m.block_dof[s]]);
      k.diag_inv.push_back(inv[0]);
      continue;
    }
    k.dense_inv_start.push_back(static_cast<int>(k.dense_inv.size()));
    k.dense_inv.insert(k.dense_inv.end(), inv, inv + n * n);
    k.dense_dof.insert(k.dense_dof.end(), m.block_dof.begin() + s, m.block_dof.begin() + s + n);
    k.dense_start.push_back(static_cast<int>(k.dense_dof.size()));
  }
}

}  // namespace railcar
