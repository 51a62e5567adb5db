// The force kernel's statements, described once (docs/model.md, "The kernel's
// statements"): what a derivative and a commit do around the connector laws,
// as a short sequence of typed steps that lay_out_kernel
// (core/assembler/kernel_layout.cpp) builds from a Model's layout. The generic
// kernel (core/kernel/force_kernel.cpp) interprets it; the generator
// (core/kernel/kernel_codegen.cpp) emits code from it, step by step and row by
// row. Every arithmetic statement outside the laws (the coordinates' gather,
// the generalised-force sums, the lag, the mass solve, the constrained DOFs) is
// one form, a KernelSum row, whose meaning both follow:
//
//   target[t] (= | += | -=) c_0 * a_0 + c_1 * a_1 + ... + c_{w-1} * a_{w-1}
//
// summed left to right from the first product (no terms: -0.0, the sum that
// adds nothing: -0.0 + a is a for every a), without reassociation or fused
// multiply-adds (-ffp-contract=off in both). Which statements there are, in
// which order, with which operands and coefficients, is data here and
// nowhere else, so the two kernels' bits agree by construction.
#pragma once

#include <vector>

namespace railcar {

/// Where a statement reads or writes, indexed as given.
enum class KernelSpace : unsigned char {
  state,                 // y: positions [0, nq), rates [nq, 2 nq)
  coordinate,            // d_c (Data::coord_x)
  coordinate_rate,       // its rate (Data::coord_v; never written for unrated coordinates: 0)
  coordinate_force,      // the connectors' summed force on it (Data::coord_f)
  generalised_force,     // Q on an independent DOF (Data::Qi)
  reduced_acceleration,  // qdd of independent DOF j (Data::qddi), and so of its full DOF Model::indep_full[j]
  acceleration,          // qdd of a full DOF (ydot + nq)
  lagged_acceleration,   // the previous evaluation's qdd (Data::qdd_prev)
  one,                   // no operand: the term is its coefficient
};

/// Where a statement's coefficients come from: geometry, baked into a compiled
/// kernel as literals (KernelProgram::literal), or one of the Model's value
/// arrays (KernelLayout), read at run time by both kernels, so that a new value
/// needs no new compiled kernel.
enum class KernelValues : unsigned char { literal, gravity, body_coef, lag_coef, diag_inv, dense_inv };

/// `rows` statements of `width` terms each. Row r writes target[target_at + r];
/// its term k reads operand[operand_at + r * width + k] times coefficient
/// value_at + r * width + k of `values`.
struct KernelSum {
  enum class Op : unsigned char { assign, add, subtract };
  KernelSpace target, operand;
  KernelValues values;
  Op op;
  int rows, width;
  int target_at, operand_at, value_at;
  /// The rows' targets are consecutive, target[target_at] + r (the coordinates,
  /// their force sums, gravity): a fact of the indices, for the interpreter's speed.
  bool consecutive = false;
};

struct KernelStep {
  enum class Kind : unsigned char {
    rates,              // ydot[0, nq) = y[nq, 2 nq): the positions' derivatives
    sum,                // sums[index]
    connectors,         // every built-in connector batch, in the type list's order (connector_law.hpp)
    plugin_connectors,  // the plugin laws, once per instance
    copy,               // copies[index]
  };
  Kind kind;
  int index = -1;
};

/// `rows` copies, no arithmetic: target[target_at + r] = operand[operand_at + r].
struct KernelCopy {
  KernelSpace target, operand;
  int rows, target_at, operand_at;
};

/// One function's steps (KernelLayout::derivative, KernelLayout::commit).
/// target and operand hold the indices of every sum and copy, literal the
/// geometric coefficients.
struct KernelProgram {
  std::vector<KernelStep> steps;
  std::vector<KernelSum> sums;
  std::vector<KernelCopy> copies;
  std::vector<int> target, operand;
  std::vector<double> literal;
};

}  // namespace railcar
