#include "hypan/batch/job_runner.h"

#include <fmt/format.h>

#include "hypan/batch/cone_cases.h"

namespace hypan::batch {

Job JobForBody(const Job& job, const BodyVariant& body) {
  Job one = job;
  one.body = body.spec;
  one.body_sweep.clear();
  return one;
}

void TagBody(RunResult& r, const BodyVariant& body) {
  for (auto& c : r.cases) {
    c.body = body.values;
    c.reference_area = r.reference_area;
    c.reference_length = r.reference_length;
  }
  for (auto& d : r.derivatives) d.body = body.values;
}

RunResult RunJobCases(const Job& job, const PanelRunOptions& options) {
  const std::vector<BodyVariant> bodies = BodyVariants(job);
  if (bodies.size() > 1 && !options.cp_vtp.empty())
    throw JobError(fmt::format("{}: --cp / [output] cp write one mesh; this job sweeps {} bodies (use --out)",
                               job.path, bodies.size()));
  RunResult all;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Job one = JobForBody(job, bodies[b]);
    RunResult r = IsConeModel(job.method.model) ? RunConeJob(one) : RunPanelJob(one, options);
    TagBody(r, bodies[b]);
    if (b == 0) {
      all.reference_area = r.reference_area;
      all.reference_length = r.reference_length;
    }
    all.cases.insert(all.cases.end(), r.cases.begin(), r.cases.end());
    all.derivatives.insert(all.derivatives.end(), r.derivatives.begin(), r.derivatives.end());
    all.cp_fields.insert(all.cp_fields.end(), r.cp_fields.begin(), r.cp_fields.end());
  }
  return all;
}

}  // namespace hypan::batch
