#pragma once
// The umbrella header of hypan's C++ package (find_package(hypan), target hypan::hypan): the
// engine's bodies, panel models and cone theory, and the batch layer's jobs and runners.
#include "hypan/batch/job.h"
#include "hypan/batch/job_runner.h"
#include "hypan/batch/panel_cases.h"
#include "hypan/batch/report.h"
#include "hypan/engine/blunt_faces.h"
#include "hypan/engine/bodies.h"
#include "hypan/engine/cone_theory.h"
#include "hypan/engine/errors.h"
#include "hypan/engine/loads.h"
#include "hypan/engine/panel_analysis.h"
#include "hypan/engine/panels.h"
#include "hypan/engine/steady_linear.h"
#include "hypan/engine/unified_model.h"
#include "hypan/engine/unsteady_linear.h"
#include "hypan/version.h"

namespace hypan {
// The library's version, as `hypan --version` says it ("0.1.0").
inline const char* version() { return kVersion; }
}  // namespace hypan
