#pragma once
// The body of the sweep program, and the library function a user's own main
// calls after registering its components (registry.h): a base configuration
// (--config FILE and every option of the experiment mains as a fixed
// override), one --grid KEY=V1,V2,... per swept option, expanded into
// (configuration, replication) jobs and run with dynamic load balancing
// (sweep_scheduler.h) on this process's threads and, with a transport, on
// every process of an MPI run. Writes DIR/sweep.csv, DIR/summary.json and
// the figures; DIR/jobs.journal keeps every finished job, so --resume runs
// only the missing ones. Exit status as the experiment mains: 0, 1 (runtime
// failure), 2 (bad command line or configuration), 130 (interrupted).

#include <string>

#include "experiments/lib/sweep_scheduler.h"

namespace rli::sweep {

// transport: the processes of an MPI run (sweep_mpi.h); nullptr runs on threads.
int sweep_main(int argc, char* argv[], const std::string& program, Transport* transport);

}  // namespace rli::sweep
