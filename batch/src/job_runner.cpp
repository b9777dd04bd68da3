#include "hypan/batch/job_runner.h"

#include <cmath>
#include <complex>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "hypan/batch/cone_cases.h"
#include "hypan/batch/finned_body_cases.h"
#include "hypan/batch/surface_cases.h"

namespace hypan::batch {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The names of the quantities that are not finite ("" when all are).
class NonFinite {
 public:
  void Check(const std::string& name, double v) {
    if (!std::isfinite(v)) names_ += fmt::format("{}{} = {}", names_.empty() ? "" : ", ", name, v);
  }
  void Check(const std::string& name, std::complex<double> v) {
    Check(name + ".re", v.real());
    Check(name + ".im", v.imag());
  }
  // Marks the row failed when something was not finite.
  template <class Row>
  void FailIfAny(Row& row) const {
    if (names_.empty() || row.status != "ok") return;
    row.status = "failed";
    row.message = fmt::format("non-finite result ({}): check [reference] area and length, and the mode files", names_);
  }

 private:
  std::string names_;
};

void CheckCase(CaseResult& c) {
  NonFinite bad;
  for (const auto& [name, v] : NamedCoefficients(c)) bad.Check(name, v);
  if (c.Ch) bad.Check("Ch", *c.Ch);
  for (const auto& k : c.components)
    for (const auto& [name, v] : {std::pair<const char*, double>{"CN", k.CN},
                                  {"CY", k.CY},
                                  {"Cm", k.Cm},
                                  {"Cn", k.Cn},
                                  {"Cl", k.Cl},
                                  {"Ch", k.Ch.value_or(0.0)}})
      bad.Check(k.name + " " + name, v);
  for (const auto& m : c.motions)
    for (const auto& [name, v] : {std::pair<const char*, std::complex<double>>{"CN", m.CN}, {"Cm", m.Cm}, {"CA", m.CA},
                                  {"CY", m.CY}, {"Cn", m.Cn}, {"Cl", m.Cl}})
      bad.Check(m.name + " " + name, v);
  for (const auto& m : c.motions)
    for (const auto& [name, ch] : m.component_Ch) bad.Check(m.name + " " + name + " Ch", ch);
  for (std::size_t i = 0; i < c.gaf.size(); ++i)
    for (std::size_t j = 0; j < c.gaf[i].size(); ++j) bad.Check(fmt::format("Q[{}][{}]", i, j), c.gaf[i][j]);
  bad.FailIfAny(c);
}

void BlankCase(CaseResult& c) {
  c.CN = c.CA = c.CY = c.CL = c.CD = c.Cm = c.Cn = c.Cl = c.xcp = kNaN;
  c.CA_pressure = c.CA_friction = c.CA_base = c.CN_crossflow = c.Cm_crossflow = kNaN;
  if (c.Ch) c.Ch = kNaN;
  for (auto& k : c.components) {
    k.CN = k.CA = k.CY = k.Cm = k.Cn = k.Cl = kNaN;
    if (k.Ch) k.Ch = kNaN;
  }
  const std::complex<double> z(kNaN, kNaN);
  for (auto& m : c.motions) {
    m.CN = m.CA = m.CY = m.Cm = m.Cn = m.Cl = z;
    if (m.Ch) m.Ch = z;
    for (auto& [_, ch] : m.component_Ch) ch = z;
  }
  for (auto& row : c.gaf)
    for (auto& q : row) q = z;
}

void CheckDerivatives(DerivativeRow& d) {
  NonFinite bad;
  bad.Check("CN_alpha", d.CN_alpha);
  bad.Check("Cm_alpha", d.Cm_alpha);
  bad.Check("xcp", d.xcp);
  if (d.sideslip) {
    bad.Check("CY_beta", d.sideslip->CY_beta);
    bad.Check("Cn_beta", d.sideslip->Cn_beta);
    bad.Check("Cl_beta", d.sideslip->Cl_beta);
  }
  if (d.dynamic) {
    const auto& y = *d.dynamic;
    bad.Check("CNq_plus_CNalphadot", y.CNq_plus_CNalphadot);
    bad.Check("Cmq_plus_Cmalphadot", y.Cmq_plus_Cmalphadot);
    bad.Check("CN_alphadot", y.CN_alphadot);
    bad.Check("Cm_alphadot", y.Cm_alphadot);
    bad.Check("CN_q", y.CN_q);
    bad.Check("Cm_q", y.Cm_q);
  }
  for (const auto& [name, damping] : {std::pair{"yaw", &d.yaw_damping}, std::pair{"roll", &d.roll_damping}})
    if (*damping) {
      bad.Check(fmt::format("{} damping CY", name), (*damping)->CY);
      bad.Check(fmt::format("{} damping Cn", name), (*damping)->Cn);
      bad.Check(fmt::format("{} damping Cl", name), (*damping)->Cl);
    }
  bad.FailIfAny(d);
}

void BlankDerivatives(DerivativeRow& d) {
  d.CN_alpha = d.Cm_alpha = d.xcp = kNaN;
  if (d.sideslip) *d.sideslip = {kNaN, kNaN, kNaN};
  if (d.dynamic) {
    auto& y = *d.dynamic;
    y.CNq_plus_CNalphadot = y.Cmq_plus_Cmalphadot = y.CN_alphadot = y.Cm_alphadot = y.CN_q = y.Cm_q = kNaN;
  }
  if (d.yaw_damping) *d.yaw_damping = {kNaN, kNaN, kNaN};
  if (d.roll_damping) *d.roll_damping = {kNaN, kNaN, kNaN};
}

}  // namespace

RunResult RunWithoutBodyPanels(const Job& job) {
  return IsConeModel(job.method.model) ? RunConeJob(job) : RunSurfaceJob(job);
}

void FailNonFinite(RunResult& r) {
  for (auto& c : r.cases) {
    CheckCase(c);
    if (c.status != "ok") BlankCase(c);
  }
  for (auto& d : r.derivatives) {
    CheckDerivatives(d);
    if (d.status != "ok") BlankDerivatives(d);
  }
}

Job JobForBody(const Job& job, const BodyVariant& body) {
  Job one = job;
  one.body = body.spec;
  one.body_sweep.clear();
  one.flow.flight = body.flight;
  one.flight_sweep.clear();
  if (body.cases) {  // this flight condition's [[case]] tables: their Mach numbers and k in order
    one.flow.cases = *body.cases;
    one.flow.case_flight_key.clear();
    one.flow.GroupCases();
  }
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
    // Fins on the body: checked against it before any work, solved apart and added.
    std::optional<FinsOnBody> fins;
    std::optional<engine::LoadReference> ref;
    if (HasBodyPanels(one) && !one.surfaces.empty()) {
      const engine::SurfaceMesh mesh = engine::MakeBodySurface(one.body).mesh;
      ref = PanelReference(one, &mesh);
      fins = FinsOf(one, mesh, *ref);
    }
    RunResult r = HasBodyPanels(one) ? RunPanelJob(BodyAlone(one), options) : RunWithoutBodyPanels(one);
    if (fins) AddFins(r, RunSurfaceJob(fins->job, fins->tables), *fins, *ref);
    FailNonFinite(r);
    TagBody(r, bodies[b]);
    AddWarnings(all, r.warnings);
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
