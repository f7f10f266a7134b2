#pragma once
// `kitewake sweep` under an MPI launcher (mpirun, srun): rank 0 plans the
// cases and their warm-start tree, hands ready cases to idle ranks (the
// cases a finished one unblocks first, so a chain of neighbours stays on the
// move), receives each result with every file of its run, and writes the
// output directory alone. The other ranks run their cases in a local scratch
// directory: no shared filesystem is needed. A case whose process dies, or
// whose rank goes silent for the sweep's `rank_timeout`, is reported and
// re-queued once. Private to the commands.

#include <filesystem>

#include "case.hpp"

namespace kitewake {

// True if an MPI launcher started this process (its environment says so);
// rank, size and hosts then come from MPI itself.
bool started_by_mpi_launcher();

// MPI_Init ... MPI_Finalize. Without MPI in the build, a RunError that says so.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Worker ranks on this rank's host (rank 0 does not compute).
  int host_workers() const { return host_workers_; }
  // A rank was lost: MPI_Finalize would wait for it, so it is skipped.
  void abandon() { abandoned_ = true; }

 private:
  int rank_ = 0, size_ = 1, host_workers_ = 1;
  bool abandoned_ = false;
};

// Rank 0: runs every unfinished case of ctx on ranks 1 .. size-1, then
// releases them. `rank_timeout`: seconds of silence after which a rank
// counts as lost.
void schedule_mpi_cases(MpiSession& mpi, const SweepContext& ctx, double rank_timeout);
// Rank 0 before it schedules (e.g. an invalid case): releases the workers.
void release_mpi_workers(MpiSession& mpi);
// The other ranks: run what rank 0 hands out until it releases them.
void serve_mpi_cases(MpiSession& mpi, const std::filesystem::path& executable);

}  // namespace kitewake
