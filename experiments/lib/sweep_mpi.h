#pragma once
// MPI as the transport of a distributed sweep (sweep_scheduler.h). Only
// this pair of files includes <mpi.h>; the sweep program compiles it when
// CMake finds MPI, and the experiment library never depends on it.

#include <memory>

#include "experiments/lib/sweep_scheduler.h"

namespace rli::sweep {

// MPI_Init_thread (funnelled: only the main thread talks to the other
// processes) and MPI_Finalize, when the program was started by an MPI
// launcher (mpirun, mpiexec, srun); otherwise nothing, and transport() is
// null: the sweep runs on threads.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  Transport* transport() { return transport_.get(); }

 private:
  std::unique_ptr<Transport> transport_;
};

// True when the environment shows an MPI launcher started this process.
bool launched_by_mpi();

}  // namespace rli::sweep
