#include "hypan/batch/mpi_team.h"

#include <cstdlib>

// The C API only: the deprecated C++ bindings would need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

namespace hypan::batch {

// Rank 0's window holds two counters: [0] groups claimed, [1] groups finished.
struct MpiSession::Window {
  MPI_Win win = MPI_WIN_NULL;
  long long* counter = nullptr;
};

std::unique_ptr<MpiSession> MpiSession::StartIfLaunched(int& argc, char**& argv) {
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMIX_RANK") && !std::getenv("PMI_SIZE")) return nullptr;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);  // OpenMP threads make no MPI calls
  std::unique_ptr<MpiSession> s(new MpiSession());
  MPI_Comm_rank(MPI_COMM_WORLD, &s->rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &s->size_);
  s->window_ = std::make_unique<Window>();
  const MPI_Aint bytes = s->rank_ == 0 ? static_cast<MPI_Aint>(2 * sizeof(long long)) : 0;
  MPI_Win_allocate(bytes, sizeof(long long), MPI_INFO_NULL, MPI_COMM_WORLD, &s->window_->counter, &s->window_->win);
  if (s->rank_ == 0) s->window_->counter[0] = s->window_->counter[1] = 0;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Win_lock_all(0, s->window_->win);
  return s;
}

MpiSession::~MpiSession() {
  if (window_ && window_->win != MPI_WIN_NULL) {
    MPI_Win_unlock_all(window_->win);
    MPI_Win_free(&window_->win);
  }
  MPI_Finalize();
}

SweepTeam MpiSession::Team() {
  SweepTeam t;
  t.rank = rank_;
  t.size = size_;
  t.barrier = [] { MPI_Barrier(MPI_COMM_WORLD); };
  MPI_Win win = window_->win;
  // Atomically adds one to rank 0's counter `slot`; returns its previous value.
  auto add = [win](MPI_Aint slot) {
    const long long one = 1;
    long long got = -1;
    MPI_Fetch_and_op(&one, &got, MPI_LONG_LONG, 0, slot, MPI_SUM, win);
    MPI_Win_flush(0, win);
    return got;
  };
  t.claim = [add] { return add(0); };
  t.finish = [add] { return add(1) + 1; };
  t.any = [](bool mine) {
    int in = mine ? 1 : 0, out = 0;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
    return out != 0;
  };
  return t;
}

void MpiSession::Abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();
}

}  // namespace hypan::batch
