#include "core/kernel/force_kernel.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

#include "components/connectors/connector_list.hpp"
#include "core/kernel/compiled_kernel.hpp"

// The generic kernel interprets the Model's kernel programs
// (core/assembler/kernel_program.hpp) step by step; the generated kernel
// (kernel_codegen.cpp) is the same programs written out. Each KernelSum runs
// as one loop, unrolled for its width where the width is common.

namespace railcar {

namespace {

/// The arrays the KernelSpaces name, for one evaluation (kernel_program.hpp),
/// indexed by the space: a load per step, not a branch (the steps are many and short).
struct Spaces {
  double* at[static_cast<int>(KernelSpace::one) + 1];
  const double* y;
  const int* indep_full;

  const double* in(KernelSpace s) const { return s == KernelSpace::state ? y : at[static_cast<int>(s)]; }
  double* out(KernelSpace s) const { return at[static_cast<int>(s)]; }
};

/// How a KernelSum row's value reaches its target.
struct Assign {
  double* t;
  void operator()(int i, double a) const { t[i] = a; }
};
struct Add {
  double* t;
  void operator()(int i, double a) const { t[i] += a; }
};
struct Subtract {
  double* t;
  void operator()(int i, double a) const { t[i] -= a; }
};
/// An independent DOF's acceleration is also its full DOF's.
struct ReducedAcceleration {
  double *qddi, *qdd;
  const int* indep_full;
  void operator()(int j, double a) const {
    qddi[j] = a;
    qdd[indep_full[j]] = a;
  }
};

/// A sum's targets: listed, or consecutive from the first (KernelSum::consecutive).
struct Listed {
  const int* t;
  int operator[](int r) const { return t[r]; }
};
struct Consecutive {
  int first;
  int operator[](int r) const { return first + r; }
};

/// The rows of a sum of `W` terms, unrolled at compile time: from the first product, left to right.
template <int W, class Targets, class Store>
void sum_fixed(int rows, Targets target, const int* operand, const double* c, const double* in, Store store) {
  for (int r = 0; r < rows; ++r, operand += W, c += W) {
    double s = c[0] * in[operand[0]];
#pragma GCC unroll 16
    for (int j = 1; j < W; ++j) s += c[j] * in[operand[j]];
    store(target[r], s);
  }
}

/// Any width: from -0.0, which adds nothing (-0.0 + a is a), so the bits are
/// those of a sum from the first product, as the generated code writes it.
template <class Targets, class Store>
void sum_any(int rows, int width, Targets target, const int* operand, const double* c, const double* in,
             Store store) {
  for (int r = 0; r < rows; ++r, operand += width, c += width) {
    double s = -0.0;
    for (int j = 0; j < width; ++j) s += c[j] * in[operand[j]];
    store(target[r], s);
  }
}

template <class Targets, class Store>
void sum_rows(const KernelSum& s, Targets target, const int* operand, const double* c, const double* in,
              Store store) {
  if (s.operand == KernelSpace::one) {  // terms without operands: width 1, the coefficient; width 0, -0.0
    if (s.width == 0)
      for (int r = 0; r < s.rows; ++r) store(target[r], -0.0);
    else
      for (int r = 0; r < s.rows; ++r) store(target[r], c[r]);
    return;
  }
  switch (s.width) {
    case 1: return sum_fixed<1>(s.rows, target, operand, c, in, store);
    case 2: return sum_fixed<2>(s.rows, target, operand, c, in, store);
    case 3: return sum_fixed<3>(s.rows, target, operand, c, in, store);
    case 4: return sum_fixed<4>(s.rows, target, operand, c, in, store);
    case 5: return sum_fixed<5>(s.rows, target, operand, c, in, store);
    case 6: return sum_fixed<6>(s.rows, target, operand, c, in, store);
    case 7: return sum_fixed<7>(s.rows, target, operand, c, in, store);
    case 8: return sum_fixed<8>(s.rows, target, operand, c, in, store);
    case 10: return sum_fixed<10>(s.rows, target, operand, c, in, store);
    case 12: return sum_fixed<12>(s.rows, target, operand, c, in, store);
    default: return sum_any(s.rows, s.width, target, operand, c, in, store);
  }
}

template <class Store>
void sum_rows(const KernelSum& s, const int* target, const int* operand, const double* c, const double* in,
              Store store) {
  if (s.consecutive) return sum_rows(s, Consecutive{target[0]}, operand, c, in, store);
  sum_rows(s, Listed{target}, operand, c, in, store);
}

/// The coefficients each KernelValues names, indexed by it.
struct Values {
  const double* at[static_cast<int>(KernelValues::dense_inv) + 1];
};

void run_sum(const KernelProgram& p, const KernelSum& s, const Spaces& sp, const Values& values) {
  const int* target = p.target.data() + s.target_at;
  const int* operand = p.operand.data() + s.operand_at;
  const double* c = values.at[static_cast<int>(s.values)] + s.value_at;
  const double* in = sp.in(s.operand);
  if (s.target == KernelSpace::reduced_acceleration)  // only assigned (kernel_layout.cpp)
    return sum_rows(s, target, operand, c, in, ReducedAcceleration{sp.out(s.target), sp.out(KernelSpace::acceleration), sp.indep_full});
  double* t = sp.out(s.target);
  switch (s.op) {
    case KernelSum::Op::assign: return sum_rows(s, target, operand, c, in, Assign{t});
    case KernelSum::Op::add: return sum_rows(s, target, operand, c, in, Add{t});
    case KernelSum::Op::subtract: return sum_rows(s, target, operand, c, in, Subtract{t});
  }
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
    if constexpr (Law::uses_lateral_rail) {
      const int a = b.lateral_rail[i];  // the axle's right lateral channel, -1 off the rails
      if (a >= 0 && !d.rail_y.empty()) {
        in.rail_y[0] = d.rail_y[a], in.rail_y[1] = d.rail_y[a + 1];
        in.rail_yd[0] = d.rail_yd[a], in.rail_yd[1] = d.rail_yd[a + 1];
        if (!d.track_curve.empty())  // a run on track geometry (Data::track_curve)
          for (int k = 0; k < 4; ++k) in.curve[k] = d.track_curve[2 * a + k];
      }
    }
    if (const int* lf = b.loads(i)) {  // its wheels' loads, evaluated earlier in this step (connector_law.hpp)
      in.load[0] = d.force[lf[0]][lf[1]];
      in.load[1] = d.force[lf[2]][lf[3]];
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


/// Plugin connector laws, once per instance through the law's pointer.
void evaluate_plugin_connectors(const Model& m, Data& d) {
  const PluginConnectorBatch& pb = m.plugin_connectors;
  const double *x = d.coord_x.data(), *v = d.coord_v.data();
  double* f = d.coord_f.data();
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

/// Interprets one of the Model's kernel programs (KernelLayout::derivative or
/// commit); `commit` and `accumulate` are what its connectors step does with
/// the friction memories and the forces (evaluate_batch).
void run(const Model& m, const KernelProgram& p, Data& d, const double* y, double* ydot, bool commit,
         bool accumulate, size_t step_count) {
  const KernelLayout& L = m.kernel;
  Spaces sp{};
  sp.y = y;
  sp.indep_full = m.indep_full.data();
  sp.at[static_cast<int>(KernelSpace::coordinate)] = d.coord_x.data();
  sp.at[static_cast<int>(KernelSpace::coordinate_rate)] = d.coord_v.data();
  sp.at[static_cast<int>(KernelSpace::coordinate_force)] = d.coord_f.data();
  sp.at[static_cast<int>(KernelSpace::generalised_force)] = d.Qi.data();
  sp.at[static_cast<int>(KernelSpace::reduced_acceleration)] = d.qddi.data();
  sp.at[static_cast<int>(KernelSpace::acceleration)] = ydot ? ydot + m.nq : nullptr;
  sp.at[static_cast<int>(KernelSpace::lagged_acceleration)] = d.qdd_prev.data();
  // A run on track geometry reads the gravity terms with the curve's body forces (Data::track_gravity).
  const double* gravity = d.track_gravity.empty() ? L.gravity.data() : d.track_gravity.data();
  const Values values{{p.literal.data(), gravity, L.body_coef.data(), L.lag_coef.data(), L.diag_inv.data(),
                       L.dense_inv.data()}};
  for (size_t k = 0; k < step_count; ++k) {
    const KernelStep& step = p.steps[k];
    switch (step.kind) {
      case KernelStep::Kind::rates: std::memcpy(ydot, y + m.nq, sizeof(double) * m.nq); break;
      case KernelStep::Kind::sum: run_sum(p, p.sums[step.index], sp, values); break;
      case KernelStep::Kind::connectors: evaluate_connectors(m, d, commit, accumulate); break;
      case KernelStep::Kind::plugin_connectors: evaluate_plugin_connectors(m, d); break;
      case KernelStep::Kind::copy: {
        const KernelCopy& c = p.copies[step.index];
        const double* in = sp.in(c.operand);
        double* out = sp.out(c.target);
        const int *t = p.target.data() + c.target_at, *a = p.operand.data() + c.operand_at;
        for (int r = 0; r < c.rows; ++r) out[t[r]] = in[a[r]];
        break;
      }
    }
  }
}

}  // namespace

void derivative(const Model& m, Data& d, const double* y, double* ydot) {
  if (m.compiled_kernel) return compiled_derivative(m, d, y, ydot);
  const KernelProgram& p = m.kernel.derivative;
  run(m, p, d, y, ydot, m.numerics == Numerics::listing, true, p.steps.size());
}

size_t generalised_force_steps(const KernelProgram& p) {
  size_t n = 0;
  for (size_t k = 0; k < p.steps.size(); ++k)
    if (p.steps[k].kind == KernelStep::Kind::sum && p.sums[p.steps[k].index].target == KernelSpace::generalised_force)
      n = k + 1;
  return n;
}

void generalised_forces(const Model& m, Data& d, const double* y, double* ydot, size_t steps) {
  run(m, m.kernel.derivative, d, y, ydot, m.numerics == Numerics::listing, true, steps);
}

void commit_step(const Model& m, Data& d, const double* y) {
  if (m.kernel.commit.steps.empty()) return;  // listing numerics, or no memory to commit
  if (m.compiled_kernel) return compiled_commit_step(m, d, y);
  run(m, m.kernel.commit, d, y, nullptr, true, false, m.kernel.commit.steps.size());
}

}  // namespace railcar
