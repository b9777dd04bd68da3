#include "hypan/batch/panel_cases.h"

#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hypan/batch/mesh_output.h"
#include "hypan/engine/bodies.h"
#include "hypan/engine/errors.h"
#include "hypan/engine/loads.h"
#include "hypan/engine/panels.h"
#include "hypan/engine/steady_linear.h"
#include "hypan/kernels/pressure_rules.h"

namespace hypan::batch {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

kernels::PressureRule RuleOf(const std::string& name) {
  if (name == "linear") return kernels::PressureRule::kLinear;
  if (name == "slender-body") return kernels::PressureRule::kSlenderBody;
  if (name == "second-order") return kernels::PressureRule::kSecondOrder;
  return kernels::PressureRule::kIsentropic;
}

int ComponentIndex(const engine::Panels& p, const std::string& name) {
  for (std::size_t c = 0; c < p.component_names.size(); ++c)
    if (p.component_names[c] == name) return static_cast<int>(c);
  return -1;
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

engine::LoadReference PanelReference(const Job& job) {
  engine::LoadReference ref;
  if (job.reference.area) {
    ref.area = *job.reference.area;
  } else {
    const double rb = engine::BaseRadius(job.body);
    ref.area = std::numbers::pi * rb * rb;
  }
  ref.length = job.reference.length.value_or(engine::BodyLength(job.body));
  ref.moment_center = {job.reference.moment_center[0], job.reference.moment_center[1],
                       job.reference.moment_center[2]};
  return ref;
}

RunResult RunPanelJob(const Job& job, const PanelRunOptions& options) {
  if (IsConeModel(job.method.model))
    throw JobError(fmt::format("{}: model '{}' is not a panel model", job.path, job.method.model));
  const engine::BodySurface surface = engine::MakeBodySurface(job.body);
  const engine::Panels panels = engine::MakePanels(surface.mesh);

  RunResult out;
  const engine::LoadReference ref = PanelReference(job);
  out.reference_area = ref.area;
  out.reference_length = ref.length;

  engine::SteadyLinearOptions opt;
  opt.pressure = RuleOf(job.method.pressure);
  opt.gamma = job.flow.gamma;
  const int base = ComponentIndex(panels, "base");
  const bool base_loads = job.method.base_pressure != BasePressure::kNone && base >= 0;
  const std::vector<bool> include = engine::ForebodyComponents(panels, base_loads);
  // The bent nose's hinge moment: the nose about the y-parallel axis through the hinge station.
  const int hinged = job.body.kind == "bent-nose" ? ComponentIndex(panels, "nose") : -1;
  const Eigen::Vector3d hinge{job.body.hinge_x >= 0 ? job.body.hinge_x : job.body.nose_length, 0, 0};

  for (double mach : job.flow.mach) {
    for (double k : job.flow.k) {
      DerivativeRow d;
      d.mach = mach;
      d.k = k;
      std::optional<engine::SteadyLinearModel> model;
      const auto start = std::chrono::steady_clock::now();
      try {
        model.emplace(panels, mach, opt);
        const engine::SteadySurfaceFlow f0 = model->Solve(0.0, 0.0);
        const engine::BodyLoads la = engine::IntegrateLoads(panels, f0.cp_alpha, ref, include);
        d.CN_alpha = la.CN;
        d.Cm_alpha = la.Cm;
        d.xcp = ref.moment_center.x() / ref.length - la.Cm / la.CN;
      } catch (const engine::SuperinclinedError& e) {
        d.status = "failed";
        d.message = fmt::format("{}: mach = {}: {}", job.flow.mach_location, mach, e.what());
      } catch (const engine::NumericalError& e) {
        d.status = "failed";
        d.message = fmt::format("{}: mach = {}: {}", job.flow.mach_location, mach, e.what());
      }
      out.derivatives.push_back(d);
      if (model && options.log) {
        const auto& st = model->statistics();
        options.log(fmt::format("M = {}: {} panels ({} active), {} influence pairs, {} blocks (largest {}), "
                                "assembled and factored in {:.3f} s",
                                mach, st.panels, st.active_panels, st.nonzeros, st.blocks.blocks,
                                st.blocks.largest_block, Seconds(start)));
      }
      const double vacuum_cp = kernels::VacuumCp(mach, job.flow.gamma);
      const auto cases_start = std::chrono::steady_clock::now();
      const std::size_t cases_before = out.cases.size();
      for (double alpha_deg : job.flow.alpha_deg) {
        for (double beta_deg : job.flow.beta_deg) {
          CaseResult r = StartCase(mach, alpha_deg, beta_deg, k, d);
          if (r.status != "ok") {
            out.cases.push_back(r);
            continue;
          }
          const double a = alpha_deg * kDeg, b = beta_deg * kDeg;
          engine::SteadySurfaceFlow f;
          try {
            f = model->Solve(a, b);
          } catch (const engine::InputError& e) {
            r.status = "failed";
            r.message = e.what();
            out.cases.push_back(r);
            continue;
          }
          if (base_loads) {
            const double cpb = job.method.base_pressure == BasePressure::kVacuum ? vacuum_cp : job.method.base_cp;
            for (std::size_t i = 0; i < panels.count; ++i)
              if (panels.component[i] == base) f.cp[i] = cpb;
          }
          engine::BodyLoads l = engine::IntegrateLoads(panels, f.cp, ref, include);
          engine::AddWindAxisLoads(l, a, b);
          if (!std::isfinite(l.CN + l.CA + l.CY + l.Cm + l.Cn + l.Cl)) {  // never NaN output: say so
            r.status = "failed";
            r.message = "non-finite loads (a degenerate or Mach-inclined panel?); please report the job";
            out.cases.push_back(r);
            continue;
          }
          r.CN = l.CN;
          r.CA = l.CA;
          r.CY = l.CY;
          r.CL = l.CL;
          r.CD = l.CD;
          r.Cm = l.Cm;
          r.Cn = l.Cn;
          r.Cl = l.Cl;
          // At zero normal force the centre of pressure is the derivatives' (its limit).
          r.xcp = std::abs(l.CN) > 1e-9 ? ref.moment_center.x() / ref.length - l.Cm / l.CN : d.xcp;
          if (hinged >= 0) r.Ch = engine::HingeMoment(panels, f.cp, hinged, hinge, ref);
          const std::vector<engine::BodyLoads> per = engine::IntegrateComponentLoads(panels, f.cp, ref);
          for (std::size_t c = 0; c < per.size(); ++c) {
            if (!include[c]) continue;
            const engine::BodyLoads& lc = per[c];
            r.components.push_back({panels.component_names[c], lc.CN, lc.CA, lc.CY, lc.Cm, lc.Cn, lc.Cl});
          }
          if (f.vacuum_panels)
            r.message = fmt::format("{} panels at the vacuum limit Cp = {:.4f}", f.vacuum_panels, vacuum_cp);
          if (options.keep_cp || !options.cp_vtp.empty())
            out.cp_fields.push_back({fmt::format("Cp M={} alpha={} beta={}", mach, alpha_deg, beta_deg), f.cp});
          out.cases.push_back(r);
        }
      }
      if (model && options.log)
        options.log(fmt::format("M = {}: {} cases (Cp, derivatives, loads) in {:.3f} s", mach,
                                out.cases.size() - cases_before, Seconds(cases_start)));
    }
  }
  if (!options.cp_vtp.empty()) {
    std::vector<CellArray> arrays;
    for (const auto& f : out.cp_fields) arrays.push_back({f.name, &f.cp});
    WriteVtp(surface.mesh, options.cp_vtp, arrays);
    if (options.log) options.log(fmt::format("wrote the Cp of {} cases to {}", arrays.size(), options.cp_vtp));
    if (!options.keep_cp) out.cp_fields.clear();
  }
  return out;
}

}  // namespace hypan::batch
