#include "core/assembler/kernel_layout.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "components/connectors/connector_types.hpp"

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

/// Runs of coordinates of equal width, in order: [begin, end) and their width
/// (rated_only: the rated ones, which come first).
struct Run {
  int begin, end, width;
};
std::vector<Run> runs(const CoordinateTable& ct, bool rated_only) {
  std::vector<Run> out;
  for (int c = 0; c < ct.count;) {
    if (rated_only && !ct.rated[c]) break;
    const int w = ct.start[c + 1] - ct.start[c];
    int e = c + 1;
    while (e < ct.count && ct.start[e + 1] - ct.start[e] == w && (!rated_only || ct.rated[e])) ++e;
    out.push_back({c, e, w});
    c = e;
  }
  return out;
}

/// Appends steps to one KernelProgram.
class ProgramWriter {
 public:
  explicit ProgramWriter(KernelProgram& p) : p_(p) {}

  void step(KernelStep::Kind kind) { p_.steps.push_back({kind, -1}); }

  /// A sum of `width` terms per row; the rows' targets, operands and
  /// coefficients (literal: given here; a value array: from `value_at`) follow with row().
  void begin_sum(KernelSpace target, KernelSum::Op op, KernelSpace operand, KernelValues values, int width,
                 int value_at = 0) {
    p_.steps.push_back({KernelStep::Kind::sum, static_cast<int>(p_.sums.size())});
    p_.sums.push_back({target, operand, values, op, 0, width, static_cast<int>(p_.target.size()),
                       static_cast<int>(p_.operand.size()),
                       values == KernelValues::literal ? static_cast<int>(p_.literal.size()) : value_at});
  }
  /// One row of the current sum: target index, operand indices (width of them)
  /// and, for literal coefficients, the coefficients.
  void row(int target, const int* operand, const double* literal = nullptr) {
    KernelSum& s = p_.sums.back();
    ++s.rows;
    p_.target.push_back(target);
    p_.operand.insert(p_.operand.end(), operand, operand + s.width);
    if (s.values == KernelValues::literal && literal) p_.literal.insert(p_.literal.end(), literal, literal + s.width);
  }

  /// One row of the current sum of no terms (width 0): target = -0.0.
  void empty_row(int target) {
    ++p_.sums.back().rows;
    p_.target.push_back(target);
  }

  /// Marks the sums whose targets are consecutive (KernelSum::consecutive).
  void finish() {
    for (KernelSum& s : p_.sums) {
      s.consecutive = s.rows > 0;
      for (int r = 1; r < s.rows && s.consecutive; ++r)
        s.consecutive = p_.target[s.target_at + r] == p_.target[s.target_at] + r;
    }
  }

  void copy(KernelSpace target, KernelSpace operand, const std::vector<int>& index) {
    p_.steps.push_back({KernelStep::Kind::copy, static_cast<int>(p_.copies.size())});
    p_.copies.push_back({target, operand, static_cast<int>(index.size()), static_cast<int>(p_.target.size()),
                         static_cast<int>(p_.operand.size())});
    p_.target.insert(p_.target.end(), index.begin(), index.end());
    p_.operand.insert(p_.operand.end(), index.begin(), index.end());
  }

 private:
  KernelProgram& p_;
};

/// The coordinates' gather: d_c (from the positions), then the rates of the
/// rated ones (from the rates), one sum per run of equal width.
void gather(const Model& m, ProgramWriter& w) {
  const CoordinateTable& ct = m.coords;
  for (int pass = 0; pass < 2; ++pass)
    for (const Run& run : runs(ct, pass == 1)) {
      w.begin_sum(pass == 0 ? KernelSpace::coordinate : KernelSpace::coordinate_rate, KernelSum::Op::assign,
                  KernelSpace::state, KernelValues::literal, run.width);
      for (int c = run.begin; c < run.end; ++c) {
        std::vector<int> state(ct.dof.begin() + ct.start[c], ct.dof.begin() + ct.start[c + 1]);
        if (pass == 1)
          for (int& k : state) k += m.nq;
        w.row(c, state.data(), ct.coeff.data() + ct.start[c]);
      }
    }
}

}  // namespace

void lay_out_kernel(Model& m, const Eigen::MatrixXd& lag) {
  order_coordinates(m);
  KernelLayout& k = m.kernel;
  k = KernelLayout{};
  const int nq = m.nq, ni = m.ni;
  // T^T as rows over the full DOFs: Tt[j] = {(full k, T(k, j))}.
  std::vector<std::map<int, double>> Tt(ni);
  for (int kf = 0; kf < nq; ++kf)
    for (int j = 0; j < ni; ++j)
      if (m.T(kf, j) != 0.0) Tt[j][kf] = m.T(kf, j);

  ProgramWriter w(k.derivative);
  w.step(KernelStep::Kind::rates);
  gather(m, w);
  // The coordinates' force sums start at -0.0 (an empty sum), so the first
  // connector's force is the sum's first term.
  w.begin_sum(KernelSpace::coordinate_force, KernelSum::Op::assign, KernelSpace::one, KernelValues::literal, 0);
  for (int c = 0; c < m.coords.count; ++c) w.empty_row(c);
  w.step(KernelStep::Kind::connectors);
  w.step(KernelStep::Kind::plugin_connectors);

  // Body terms: gravity (constant), modal stiffness on q and damping on qd.
  k.gravity.assign(ni, 0.0);
  std::vector<int> body_row, body_state;
  for (int j = 0; j < ni; ++j)
    for (const auto& [kf, t] : Tt[j]) {
      k.gravity[j] += t * m.gravity_force[kf];
      if (m.stiffness[kf] != 0.0) {
        body_row.push_back(j);
        body_state.push_back(kf);
        k.body_coef.push_back(-t * m.stiffness[kf]);
      }
      if (m.damping[kf] != 0.0) {
        body_row.push_back(j);
        body_state.push_back(nq + kf);
        k.body_coef.push_back(-t * m.damping[kf]);
      }
    }
  // Generalised forces on the independent DOFs: gravity, then the body terms.
  w.begin_sum(KernelSpace::generalised_force, KernelSum::Op::assign, KernelSpace::one, KernelValues::gravity, 1);
  for (int j = 0; j < ni; ++j) w.row(j, &j);
  w.begin_sum(KernelSpace::generalised_force, KernelSum::Op::add, KernelSpace::state, KernelValues::body_coef, 1);
  for (size_t e = 0; e < body_row.size(); ++e) w.row(body_row[e], &body_state[e]);

  // Listing lag: Qi[row] -= coefficient * qdd_prev[col].
  w.begin_sum(KernelSpace::generalised_force, KernelSum::Op::subtract, KernelSpace::lagged_acceleration,
              KernelValues::lag_coef, 1);
  for (int r = 0; r < nq; ++r)
    for (int c = 0; c < nq; ++c)
      if (lag(r, c) != 0.0)
        for (int j = 0; j < ni; ++j)
          if (m.T(r, j) != 0.0) {
            w.row(j, &c);
            k.lag_coef.push_back(m.T(r, j) * lag(r, c));
            if (std::find(k.lag_cols.begin(), k.lag_cols.end(), c) == k.lag_cols.end()) k.lag_cols.push_back(c);
          }

  // Connector forces: Qi[j] -= sum_c (sum_k T(k,j) * scale_k * J(c,k)) f_c,
  // the rows ordered by their number of terms, one sum per width.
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
    const int width = static_cast<int>(rows[by_width[r]].size());
    int e = r;
    if (width > 0)
      w.begin_sum(KernelSpace::generalised_force, KernelSum::Op::subtract, KernelSpace::coordinate_force,
                  KernelValues::literal, width);
    for (; e < ni && static_cast<int>(rows[by_width[e]].size()) == width; ++e) {
      if (width == 0) continue;
      std::vector<int> coord;
      std::vector<double> coeff;
      for (const auto& [c, a] : rows[by_width[e]]) {
        coord.push_back(c);
        coeff.push_back(a);
      }
      w.row(by_width[e], coord.data(), coeff.data());
    }
    r = e;
  }

  // Mass solve: the 1x1 blocks (1/m), then the larger blocks (dense inverses).
  const int nblocks = static_cast<int>(m.block_inv_start.size());
  w.begin_sum(KernelSpace::reduced_acceleration, KernelSum::Op::assign, KernelSpace::generalised_force,
              KernelValues::diag_inv, 1);
  for (int b = 0; b < nblocks; ++b) {
    const int s = m.block_start[b];
    if (m.block_start[b + 1] - s != 1) continue;
    w.row(m.block_dof[s], &m.block_dof[s]);
    k.diag_inv.push_back(m.block_inv[m.block_inv_start[b]]);
  }
  for (int b = 0; b < nblocks; ++b) {
    const int s = m.block_start[b], n = m.block_start[b + 1] - s;
    if (n == 1) continue;
    const double* inv = m.block_inv.data() + m.block_inv_start[b];
    w.begin_sum(KernelSpace::reduced_acceleration, KernelSum::Op::assign, KernelSpace::generalised_force,
                KernelValues::dense_inv, n, static_cast<int>(k.dense_inv.size()));
    for (int r = 0; r < n; ++r) w.row(m.block_dof[s + r], &m.block_dof[s]);
    k.dense_inv.insert(k.dense_inv.end(), inv, inv + n * n);
  }
  // Constrained DOFs: qdd_dep = T_dep qdd_i, one sum per run of rows of equal width.
  const int ndep = static_cast<int>(m.dep_full.size());
  for (int i = 0, width = -1; i < ndep; ++i) {
    const int s = m.dep_start[i], n = m.dep_start[i + 1] - s;
    if (n != width)
      w.begin_sum(KernelSpace::acceleration, KernelSum::Op::assign, KernelSpace::reduced_acceleration,
                  KernelValues::literal, width = n);
    w.row(m.dep_full[i], m.dep_col.data() + s, m.dep_coef.data() + s);
  }
  // What the next evaluation's lag reads.
  if (!k.lag_cols.empty())
    w.copy(KernelSpace::lagged_acceleration, KernelSpace::acceleration, k.lag_cols);
  w.finish();

  // commit_step (exact numerics): the coordinates at the new state and the
  // laws with a memory, which commit it.
  bool commits = false;  // some law keeps a memory that is not the integrator's
  for (const ConnectorBatch& b : m.batches) {
    const ConnectorTypeInfo& info = connector_info(b.type);
    for (int i = 0; i < b.count && info.memory_slots > 0; ++i) commits = commits || !info.integrated(b.law[i]);
  }
  if (m.numerics == Numerics::exact && commits) {
    ProgramWriter c(k.commit);
    gather(m, c);
    c.step(KernelStep::Kind::connectors);
    c.finish();
  }
}

}  // namespace railcar
