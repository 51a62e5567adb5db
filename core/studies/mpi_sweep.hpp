// `mpirun -n N railcar sweep ...` (docs/cli.md "railcar sweep", docs/scaling.md):
// the plan on every rank, the cases dealt in contiguous blocks over the ranks
// (each rank loading only its block's grid points and running its cases on
// its threads), the rows gathered as bytes (core/studies/sweep_row.hpp) on rank 0,
// with --case-outputs each case's files too (core/output/case_files.hpp, in rounds
// of bounded size), which alone writes the files and prints: the same sweep.csv
// and case folders, bit for bit, as one process, with no shared file system.
// Every rank plans from its own command line and files, so the ranks first
// check that they were given the same (core/studies/sweep_inputs.hpp) and refuse
// otherwise; while the cases run, a vote of the ranks carries a stop signal on
// any one to all. Only core/studies/mpi_sweep.cpp includes mpi.h; without
// RAILCAR_MPI, core/studies/mpi_sweep_none.cpp stands in.
#pragma once

#include "core/studies/sweep_runner.hpp"

namespace railcar {

/// The world size mpirun (Open MPI, or a PMI launcher such as MPICH's hydra
/// or Slurm's) announces in the environment; 0 when not launched by one.
/// Read before MPI_Init, so that a plain `railcar` never initialises MPI.
int mpi_launch_size();

/// Whether sweep_main takes the MPI path: launched by mpirun and built with
/// MPI (without MPI, a launch of more than one rank is refused by mpi_sweep_main).
bool mpi_launched();

/// The sweep over the ranks; the exit status, the same on every rank (rank
/// 0's). Initialises and finalises MPI.
int mpi_sweep_main(const SweepOptions& o);

}  // namespace railcar
