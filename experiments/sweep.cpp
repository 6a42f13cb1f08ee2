// sweep: a parameter study. A base configuration and --grid axes, expanded
// into (configuration, replication) jobs, run with dynamic load balancing on
// threads, and over every process when started by mpirun or srun
// (experiments/lib/sweep_main.h, doc/SWEEPS.md).

#include <cstdio>
#include <cstdlib>

#include "experiments/lib/sweep_main.h"
#ifdef RLI_HAVE_MPI
#include "experiments/lib/sweep_mpi.h"
#endif

int main(int argc, char* argv[]) {
#ifdef RLI_HAVE_MPI
  rli::sweep::MpiSession mpi(argc, argv);
  return rli::sweep::sweep_main(argc, argv, "sweep", mpi.transport());
#else
  // Several copies started by an MPI launcher would each run the whole sweep into the same folder.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name); v != nullptr && std::atoi(v) > 1) {
      std::fprintf(stderr, "sweep: error: this sweep was built without MPI; run it without mpirun (it uses threads), "
                           "or rebuild with MPI (apt-get install libopenmpi-dev)\n");
      return 2;
    }
  return rli::sweep::sweep_main(argc, argv, "sweep", nullptr);
#endif
}
