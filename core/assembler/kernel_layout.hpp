// Compiles the parts of a Model that the force kernel reads in its hot loop
// (Model::kernel): coordinate groups of fixed width, the connector forces mapped
// straight onto the independent DOFs, the reduced body terms and the mass solve.
#pragma once

#include "core/assembler/model.hpp"

namespace railcar {

/// Reorders m.coords (rated first, then by width; every batch's coord indices
/// are remapped) and fills m.kernel. Called once, at the end of assemble().
void lay_out_kernel(Model& m, const Eigen::MatrixXd& lag);

}  // namespace railcar
