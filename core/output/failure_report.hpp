// How a command's failure is said on stderr and which exit status it gives
// (docs/cli.md): one place for railcar_main and for an MPI rank, which must
// say it before a collective that lets the other ranks exit (mpirun may then
// end the job before the rank returns to main).
#pragma once

#include <exception>

namespace railcar {

/// Prints `failure` as railcar says it (a loader diagnostic as is, otherwise
/// "railcar: error: ...", "railcar: ...interrupted..." or "railcar: internal
/// error: ...") and returns its exit status (2, 128 + N or 1).
int report_failure(const std::exception_ptr& failure);

}  // namespace railcar
