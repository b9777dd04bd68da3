#pragma once
// Runs every case of a job in one process, whatever the model, for every body of a [body]
// parameter sweep: rows carry the swept values of their body.
#include "hypan/batch/job.h"
#include "hypan/batch/panel_cases.h"
#include "hypan/batch/run_result.h"

namespace hypan::batch {

// `options.cp_vtp` needs a single body (throws JobError otherwise).
RunResult RunJobCases(const Job& job, const PanelRunOptions& options = {});

// A job without body panels (HasBodyPanels false): a cone model's, or isolated lifting surfaces'.
RunResult RunWithoutBodyPanels(const Job& job);

// The job restricted to one body of its sweep (no sweep left).
Job JobForBody(const Job& job, const BodyVariant& body);

// Tags every row of r with the body's swept values.
void TagBody(RunResult& r, const BodyVariant& body);

// A row whose results are not all finite (e.g. a reference area of 1e-320, a mode of 1e300
// amplitude) fails, naming the quantities; every failed row's results become NaN, so that no
// reader takes them for values (JSON null, NaN in the HDF5 tables).
void FailNonFinite(RunResult& r);

}  // namespace hypan::batch
