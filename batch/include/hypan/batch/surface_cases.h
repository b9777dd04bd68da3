#pragma once
// Runs a job of isolated thin lifting surfaces ([body] kind = "none" with [[surface]] tables;
// docs/lifting-surfaces.md): per Mach number the planforms of a plane (several tables one behind
// another: tandem surfaces) are laid out with their diaphragm and wakes and the linear lifting
// problem solved once per incidence pattern; every (alpha, beta) is a combination of those
// solutions. A failing Mach number is recorded with its reason, never fatal.
#include "hypan/batch/job.h"
#include "hypan/batch/run_result.h"

namespace hypan::batch {

// Throws JobError for a job that is not one of isolated lifting surfaces.
RunResult RunSurfaceJob(const Job& job);

}  // namespace hypan::batch
