#pragma once
// Runs a job whose model is one of the cone theories ("cone-exact", "cone-linear"): every
// (mach, alpha, beta, k) combination is a case; a failing case is recorded, never fatal.
#include "hypan/batch/job.h"
#include "hypan/batch/run_result.h"

namespace hypan::batch {

// Throws JobError for a model that is not a cone model.
RunResult RunConeJob(const Job& job);

}  // namespace hypan::batch
