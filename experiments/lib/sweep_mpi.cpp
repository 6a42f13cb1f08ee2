#include "experiments/lib/sweep_mpi.h"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace rli::sweep {

namespace {

// The message kind travels as the MPI tag.
class MpiTransport final : public Transport {
 public:
  MpiTransport() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  void send(const Message& m) override {
    std::string payload = m.text;
    if (m.kind == Message::Kind::job)
      payload = std::to_string(m.job.configuration) + " " + std::to_string(m.job.replication);
    // Small messages leave at once; a large result waits for the
    // coordinator, whose main thread receives whenever it polls.
    MPI_Send(payload.data(), static_cast<int>(payload.size()), MPI_CHAR, m.peer, static_cast<int>(m.kind),
             MPI_COMM_WORLD);
  }

  std::optional<Message> poll() override {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag == 0) return std::nullopt;
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    std::string payload(static_cast<std::size_t>(count), '\0');
    MPI_Recv(payload.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    Message m;
    m.kind = static_cast<Message::Kind>(status.MPI_TAG);
    m.peer = status.MPI_SOURCE;
    if (m.kind == Message::Kind::job) {
      if (std::sscanf(payload.c_str(), "%d %d", &m.job.configuration, &m.job.replication) != 2)
        throw std::runtime_error("a malformed job message from process " + std::to_string(m.peer));
    } else {
      m.text = std::move(payload);
    }
    return m;
  }

  int agree(int status) override {
    int all = 0;
    MPI_Allreduce(&status, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return all;
  }

  [[noreturn]] void abort(int status) override {
    MPI_Abort(MPI_COMM_WORLD, status);
    std::exit(status);
  }

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace

bool launched_by_mpi() {
  // Open MPI's mpirun, PMIx and PMI launchers (MPICH's Hydra, Slurm's srun).
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (const char* v = std::getenv(name); v != nullptr && *v != '\0') return true;
  return false;
}

MpiSession::MpiSession(int& argc, char**& argv) {
  // Started by hand: no MPI at all (an MPI singleton would only add a
  // start-up cost and a daemon); the sweep runs on threads.
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    std::fprintf(stderr, "sweep: error: the MPI library does not support threads (MPI_THREAD_FUNNELED)\n");
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  transport_ = std::make_unique<MpiTransport>();
}

MpiSession::~MpiSession() {
  if (transport_) {
    transport_.reset();
    MPI_Finalize();
  }
}

}  // namespace rli::sweep
