#pragma once
// MPI for `mpirun -n N hypan run JOB.toml --out FILE.h5`: the ranks form one SweepTeam that
// claims groups from a shared counter (dynamic load balancing: MPI one-sided fetch-and-add on
// rank 0's window), and rank 0 merges the part files. MPI is initialised only when the process
// was started by an MPI launcher, so a plain `hypan` never pays for it.
#include <memory>

#include "hypan/batch/sweep.h"

namespace hypan::batch {

class MpiSession {
 public:
  // nullptr unless launched by mpirun/mpiexec (OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_SIZE set).
  static std::unique_ptr<MpiSession> StartIfLaunched(int& argc, char**& argv);
  ~MpiSession();  // MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  SweepTeam Team();
  [[noreturn]] void Abort(int code);

 private:
  MpiSession() = default;
  int rank_ = 0, size_ = 1;
  struct Window;
  std::unique_ptr<Window> window_;
};

}  // namespace hypan::batch
