#include <cstdlib>
#include <string>

#include "core/studies/mpi_sweep.hpp"

namespace railcar {

int mpi_launch_size() {
  // Open MPI's mpirun; PMI-1/2 (MPICH hydra, Slurm srun --mpi=pmi2); PMIx (Slurm, prrte).
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    const char* v = std::getenv(name);
    if (v && *v) {
      const int n = std::atoi(v);
      if (n > 0) return n;
    }
  }
  return 0;
}

}  // namespace railcar
