// The layout-specialised force kernel (docs/model.md, "The compiled kernel"):
// generate_kernel_source writes one C++ translation unit that computes exactly
// what railcar::derivative (core/kernel/force_kernel.cpp) computes for one
// Model, as straight-line code keyed by the layout only: every index a
// constant and every geometric coefficient (the coordinates' and the
// constraints' terms) a literal that round-trips exactly, while the connector
// parameters, masses, stiffnesses and gravity are read from the Model's arrays
// (so a new parameter value needs no new kernel); the connector laws are the
// very functions of components/connectors/*.hpp, which the unit includes; and the floating-point
// operations in the generic kernel's order (coordinate sums term by term, the
// per-coordinate force sums in connector order, the Qi sums, the mass solve),
// so that, compiled without reassociation (-O2 -ffp-contract=off, no
// -ffast-math), its results are bit-identical. core/kernel/compiled_kernel.cpp
// compiles and loads it.
//
// The unit exports (extern "C"):
//   int  railcar_generated_abi();   // kGeneratedKernelAbi
//   void railcar_generated_derivative(const double* y, double* ydot, RailcarGeneratedData* d);
//   void railcar_generated_commit(const double* y, RailcarGeneratedData* d);  // commit_step's sliders
#pragma once

#include <string>

#include "core/assembler/model.hpp"

namespace railcar {

/// Version of the interface below; part of the generated source, so a change
/// also changes every cache key.
/// 2: slip_rate (integrated slider memories). 3: parameters and body terms read from arrays.
inline constexpr int kGeneratedKernelAbi = 3;

// What the generated functions read and write beyond y and ydot: pointers into
// the Model and Data arrays, bound per call (core/kernel/compiled_kernel.cpp).
// One definition, pasted as text into the generated unit. `force` is indexed by
// ConnectorType (Data::force), and so is params (ConnectorBatch::params); plugin_failed is set to the plugin connector
// index whose law threw, before the exception is rethrown.
#define RAILCAR_GENERATED_DATA_STRUCT                                     \
  struct RailcarGeneratedData {                                           \
    double* slip;                                                         \
    double* slip_trial;                                                   \
    double* slip_rate;                                                    \
    double* qdd_prev;                                                     \
    const double* rail_z;                                                 \
    const double* rail_zd;                                                \
    double* force[::railcar::kConnectorTypeCount];                        \
    const double* params[::railcar::kConnectorTypeCount];                 \
    const double* gravity;                                                \
    const double* body_coef;                                              \
    const double* lag_coef;                                               \
    const double* diag_inv;                                               \
    const double* dense_inv;                                              \
    double* plugin_memory;                                                \
    double* plugin_force;                                                 \
    const double* plugin_params;                                          \
    double (*const* plugin_law)(const double*, double, double, double*); \
    int plugin_failed;                                                    \
  };

RAILCAR_GENERATED_DATA_STRUCT

/// The generated translation unit for `m` (its numerics decide the slider
/// commit rule and the lag terms). Deterministic: the same Model gives the same text.
std::string generate_kernel_source(const Model& m);

}  // namespace railcar
