// Compiles the parts of a Model that the force kernel reads in its hot loop
// (Model::kernel): the kernel's statements (kernel_program.hpp: the coordinates
// in runs of fixed width, the connector forces mapped straight onto the
// independent DOFs, the reduced body terms, the lag, the mass solve and the
// constrained DOFs), which both kernels follow, and the values they read.
#pragma once

#include "core/assembler/model.hpp"

namespace railcar {

/// Reorders m.coords (rated first, then by width; every batch's coord indices
/// are remapped) and fills m.kernel: its programs and values. Called once, at the end of assemble().
void lay_out_kernel(Model& m, const Eigen::MatrixXd& lag);

}  // namespace railcar
