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

struct SweepOptions {
  std::string out;      // the result file
  bool resume = false;  // continue an interrupted run of the same job
  std::function<void(const std::string&)> log;
  std::function<void(const SweepProgress&)> progress;
  const std::atomic<bool>* stop = nullptr;  // checked between groups (Ctrl-C)
};

struct SweepOutcome {
  RunResult result;  // every case of the finished groups
  std::size_t groups_run = 0, groups_resumed = 0, groups_total = 0;
  bool interrupted = false;  // stopped early: FILE.h5 holds the finished groups, parts are kept
};

// Throws JobError when the part folder belongs to another job or exists without --resume.
SweepOutcome RunSweep(const Job& job, const SweepOptions& options);

// The part folder of a result file: FILE.h5.parts
std::string PartsFolder(const std::string& out);

}  // namespace hypan::batch
