#pragma once
// `hypan run --out FILE.h5`: a job's cases in groups of what the matrix depends on (Mach number
// and k for a fixed body), each group checkpointed as a part file as soon as it is done, merged
// into FILE.h5 at the end. A run killed at any moment loses at most the group in flight;
// --resume skips the groups already on disk. Writes are atomic (temporary file, then rename).
#include <atomic>
#include <functional>
#include <string>

#include "hypan/batch/job.h"
#include "hypan/batch/run_result.h"

namespace hypan::batch {

struct SweepProgress {
  std::size_t groups_done = 0, groups_total = 0, cases_done = 0, cases_total = 0;
  double elapsed_s = 0, cases_per_s = 0, eta_s = 0;
};

// How one process takes part in a sweep shared by several (MPI ranks): collective operations
// that every member calls in the same order. The defaults are a team of one.
struct SweepTeam {
  int rank = 0, size = 1;
  std::function<void()> barrier;      // every member's part files are on disk after it
  std::function<long long()> claim;   // the next index into the pending groups, shared counter
  std::function<long long()> finish;  // counts one finished group; returns the total so far
  std::function<bool(bool)> any;      // logical OR over the members
};

struct SweepOptions {
  std::string out;      // the result file
  bool resume = false;  // continue an interrupted run of the same job
  SweepTeam team;
  // A job-array slice: only groups g with g % shards == shard. Slices share FILE.h5.parts (same
  // job text required); the slice that completes the set writes FILE.h5.
  int shard = 0, shards = 1;
  std::function<void(const std::string&)> log;
  std::function<void(const SweepProgress&)> progress;
  const std::atomic<bool>* stop = nullptr;  // checked between groups (Ctrl-C)
};

struct SweepOutcome {
  RunResult result;  // every case of the finished groups (on the writing member)
  bool wrote_file = false;  // this member wrote FILE.h5
  std::size_t groups_run = 0, groups_resumed = 0, groups_total = 0;
  bool interrupted = false;  // stopped early: FILE.h5 holds the finished groups, parts are kept
};

// Throws JobError when the part folder belongs to another job or exists without --resume.
SweepOutcome RunSweep(const Job& job, const SweepOptions& options);

// The part folder of a result file: FILE.h5.parts
std::string PartsFolder(const std::string& out);

}  // namespace hypan::batch
