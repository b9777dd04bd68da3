#include "hypan/batch/panel_cases.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <set>

#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hypan/batch/mesh_output.h"
#include "hypan/engine/blunt_faces.h"
#include "hypan/engine/bodies.h"
#include "hypan/engine/errors.h"
#include "hypan/engine/loads.h"
#include "hypan/engine/method_defaults.h"
#include "hypan/engine/panels.h"
#include "hypan/engine/steady_linear.h"
#include "hypan/engine/surface_fields.h"
#include "hypan/engine/taylor_maccoll.h"
#include "hypan/engine/unified_model.h"
#include "hypan/engine/unsteady_linear.h"
#include "hypan/engine/unsteady_loads.h"
#include "hypan/kernels/pressure_rules.h"

namespace hypan::batch {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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

// The k -> 0 limit of the damping derivatives is evaluated at this k (their O(k^2) change is
// ~1e-6 relative there, far below the discretisation error; docs/unsteady-linear.md).
constexpr double kQuasiSteadyK = 1e-3;

// compressibility_axis = "wind": the derivatives are central differences of the wind-axis
// solutions at ±this α [rad] (0.5°; CN is odd in α, so the error is O(h²) ~ 1e-4 relative).
constexpr double kWindDerivativeStep = 0.5 * std::numbers::pi / 180.0;

// A phase change above this across one panel (λ Δx) leaves fewer than ~10 panels per pressure
// wavelength: warn.
constexpr double kMaxPhasePerPanel = 0.6;

std::vector<engine::MotionField> JobMotions(const Job& job, const engine::SurfaceMesh& mesh,
                                            const engine::Panels& panels, const engine::LoadReference& ref) {
  std::vector<engine::MotionField> out;
  const double pivot = job.motion.pivot.value_or(ref.moment_center.x());
  for (const std::string& r : job.motion.rigid) {
    if (r == "pitch") out.push_back(engine::PitchMotion(panels, pivot, ref.length));
    if (r == "plunge") out.push_back(engine::PlungeMotion(panels, ref.length));
    if (r == "yaw") out.push_back(engine::YawMotion(panels, pivot, ref.length));
    if (r == "side") out.push_back(engine::SideMotion(panels, ref.length));
  }
  for (const ModeSpec& m : job.motion.modes)
    out.push_back(engine::VertexMotion(mesh, panels, m.name, engine::ReadModeFile(m.file, mesh.vertices.size()),
                                       ref.length));
  return out;
}

int MotionIndex(const std::vector<engine::MotionField>& motions, const std::string& name) {
  for (std::size_t i = 0; i < motions.size(); ++i)
    if (motions[i].name == name) return static_cast<int>(i);
  return -1;
}

// [method] max_memory_gb, or 80 % of the machine's physical memory (the rest for the system, the
// job's other arrays and the other processes of a sweep's node).
double MemoryLimitBytes(const MethodSpec& m) {
  if (m.max_memory_gb > 0) return m.max_memory_gb * 1e9;
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? 0.8 * static_cast<double>(pages) * static_cast<double>(page) : 0;
}

engine::LinearBoundaryCondition BoundaryConditionOf(const std::string& name) {
  if (name == "mass-flux") return engine::LinearBoundaryCondition::kMassFlux;
  if (name == "radial") return engine::LinearBoundaryCondition::kRadialVelocity;
  return engine::LinearBoundaryCondition::kExactTangency;
}

engine::UnifiedOptions UnifiedOptionsOf(const MethodSpec& m) {
  engine::UnifiedOptions o;
  o.local = m.equivalent_mach == "local";
  o.rule = m.equivalent_mach == "surface" ? engine::EquivalentMachRule::kSurfaceMach : engine::EquivalentMachRule::kShockAngle;
  o.equivalent_mach = m.equivalent_mach == "value" ? m.equivalent_mach_value : 0;
  o.physical_time_terms = m.k_mapping == "physical";
  o.correction = m.rotationality;
  o.min_half_angle = m.min_cone_angle_deg * kDeg;
  o.shock_expansion = m.steady_euler == "shock-expansion";
  o.receiver_mach = m.influence_mach == "receiver";
  return o;
}

// The unified options at one Mach number on `panels` (in the model's axes): the "auto" keys
// resolved from the geometry and flow, each choice appended to `choices`.
engine::UnifiedOptions ResolvedUnifiedOptions(const MethodSpec& m, engine::UnifiedOptions o, const engine::Panels& panels,
                                              const engine::SteadyLinearOptions& chain, double mach,
                                              std::vector<DerivativeRow::MethodChoice>& choices) {
  const std::vector<char> active = engine::ActiveFlags(panels, chain);
  auto record = [&](const engine::AutomaticChoice& c) { choices.push_back({c.key, c.value, c.reason}); };
  if (m.steady_euler == "auto") {
    const engine::AutomaticChoice c = engine::ChooseSteadyEuler(engine::SimilarityParameter(panels, active, mach));
    o.shock_expansion = c.value == "shock-expansion";
    record(c);
  }
  if (m.influence_mach == "auto" && o.local) {
    const engine::AutomaticChoice c = engine::ChooseInfluenceMach(engine::AdmissibleMach(panels, active), mach);
    o.receiver_mach = c.value == "receiver";
    record(c);
  }
  return o;
}

// Marks the blunt-face panels of `panels` at `mach` in `o` ([method] blunt_faces), and records
// the choice with its reason where there are any.
void SetBluntFaces(const MethodSpec& m, const engine::Panels& panels, double mach, engine::SteadyLinearOptions& o,
                   std::vector<DerivativeRow::MethodChoice>& choices) {
  const engine::BluntFaceModel model = engine::BluntFaceModelOf(m.blunt_faces);
  o.newtonian = engine::BluntFacePanels(panels, engine::ActiveFlags(panels, o.passive_components), mach, o.gamma, model);
  const auto count = std::count(o.newtonian.begin(), o.newtonian.end(), 1);
  if (count == 0) {
    o.newtonian.clear();
    return;
  }
  o.newtonian_cp_max = engine::NewtonianCpMax(model, mach, o.gamma);
  const double detach = engine::DetachmentAtMach(mach, o.gamma).half_angle / kDeg;
  choices.push_back({"blunt_faces", m.blunt_faces,
                     fmt::format("{} panels face the stream beyond the cone detachment half-angle {:.1f} deg at "
                                 "M = {}: Newtonian, Cp_max = {:.4f}",
                                 count, detach, mach, o.newtonian_cp_max)});
}

// A named per-panel array of the .vtp (components values per panel).
struct VtpArray {
  std::string name;
  std::vector<double> values;
  int components = 1;
};

// The panel fields of one case as .vtp arrays named "<field> <case>".
void AddFieldArrays(const engine::PanelFields& f, const std::string& case_name, std::vector<VtpArray>& out) {
  auto vectors = [](const std::vector<Eigen::Vector3d>& v) {
    std::vector<double> flat;
    flat.reserve(3 * v.size());
    for (const auto& x : v) flat.insert(flat.end(), {x.x(), x.y(), x.z()});
    return flat;
  };
  out.push_back({"velocity " + case_name, vectors(f.velocity), 3});
  out.push_back({"mach_local " + case_name, f.local_mach});
  out.push_back({"source " + case_name, f.source});
  out.push_back({"force " + case_name, vectors(f.force), 3});
  for (std::size_t r = 0; r < f.rule_cp.size(); ++r)
    out.push_back({fmt::format("Cp_{} {}", engine::kRuleNames[r], case_name), f.rule_cp[r]});
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

engine::LoadReference PanelReference(const Job& job, const engine::SurfaceMesh* mesh) {
  engine::LoadReference ref;
  if (job.body.kind == "mesh" && (!job.reference.area || !job.reference.length)) {
    // An imported body: its base (named, found at the downstream end, or an open base closed by
    // its boundary loop) and its x extent, as the parametric bodies' base area and length.
    const engine::SurfaceMesh own = mesh ? engine::SurfaceMesh{} : engine::MakeBodySurface(job.body).mesh;
    const engine::MeshProperties props = engine::ComputeMeshProperties(mesh ? *mesh : own);
    if (!job.reference.area && !(props.base_area > 0))
      throw JobError(fmt::format("{}: the imported mesh has no base to take the reference area from (no "
                                 "component 'base', no rear-facing end, no open base): give [reference] area",
                                 job.path));
    ref.area = job.reference.area.value_or(props.base_area);
    ref.length = job.reference.length.value_or(props.bbox_max.x() - props.bbox_min.x());
  } else {
    if (job.reference.area) {
      ref.area = *job.reference.area;
    } else {
      const double rb = engine::BaseRadius(job.body);
      ref.area = std::numbers::pi * rb * rb;
    }
    ref.length = job.reference.length.value_or(engine::BodyLength(job.body));
  }
  ref.moment_center = {job.reference.moment_center[0], job.reference.moment_center[1],
                       job.reference.moment_center[2]};
  return ref;
}

namespace {

// compressibility_axis = "wind" is an option for comparisons, not a better axis: says why, with
// the body's own measure of the error, β tan δ_max at the highest Mach number.
std::string WindAxisWarning(const engine::Panels& panels, const std::vector<double>& machs) {
  double tan_max = 0;
  for (std::size_t i = 0; i < panels.count; ++i) {
    const double nx = -panels.normal[0][i];  // sin δ of a panel facing the stream
    if (nx > 0 && nx < 1) tan_max = std::max(tan_max, nx / std::sqrt(1 - nx * nx));
  }
  const double mach = *std::max_element(machs.begin(), machs.end());
  return fmt::format(
      "compressibility_axis = \"wind\": each case is linearised about its own stream, off the body's "
      "axis; CN_alpha then changes at first order in alpha by terms of order (beta tan delta)^2 (here "
      "{:.2f} at M {}), and the unified model's local cones become tangent cones to the stream. The "
      "default axis follows the body (docs/steady-linear.md, \"Compressibility axis\")",
      std::sqrt(std::max(mach * mach - 1, 0.0)) * tan_max, mach);
}

}  // namespace

RunResult RunPanelJob(const Job& job, const PanelRunOptions& options) {
  if (IsConeModel(job.method.model))
    throw JobError(fmt::format("{}: model '{}' is not a panel model", job.path, job.method.model));
  const engine::BodySurface surface = engine::MakeBodySurface(job.body);
  const engine::Panels panels = engine::MakePanels(surface.mesh);

  RunResult out;
  out.warnings = surface.warnings;
  const engine::LoadReference ref = PanelReference(job, &surface.mesh);
  out.reference_area = ref.area;
  out.reference_length = ref.length;

  engine::SteadyLinearOptions opt;
  opt.pressure = RuleOf(job.method.pressure);
  opt.gamma = job.flow.gamma;
  opt.planar_quads = job.method.planar_quads;
  opt.boundary_condition = BoundaryConditionOf(job.method.boundary_condition);
  opt.memory_limit_bytes = MemoryLimitBytes(job.method);
  const int base = ComponentIndex(panels, "base");
  const bool base_loads = job.method.base_pressure != BasePressure::kNone && base >= 0;
  const std::vector<bool> include = engine::ForebodyComponents(panels, base_loads);
  // The bent nose's hinge moment: the nose about the y-parallel axis through the hinge station.
  const int hinged = job.body.kind == "bent-nose" ? ComponentIndex(panels, "nose") : -1;
  const Eigen::Vector3d hinge{job.body.hinge_x >= 0 ? job.body.hinge_x : job.body.nose_length, 0, 0};

  const bool unsteady = job.Unsteady();
  std::vector<CpField> motion_cp;  // harmonic panel Cp for the .vtp (not in /cp: one row per case there)
  std::vector<CpField> blunt_faces;  // per Mach number with blunt-face panels: 1 on them, for the .vtp
  std::vector<VtpArray> case_fields;     // each steady case's panel fields (velocity, σ, rule Cps, ...), for the .vtp
  std::set<std::string> case_fields_of;  // the cases in case_fields (each (M, α, β) repeats for every k)
  const std::vector<engine::MotionField> motions =
      unsteady ? JobMotions(job, surface.mesh, panels, ref) : std::vector<engine::MotionField>{};
  const int pitch = MotionIndex(motions, "pitch"), plunge = MotionIndex(motions, "plunge");
  engine::UnsteadyLinearOptions uopt;
  uopt.kernel.tolerance = job.method.harmonic_tolerance;
  uopt.kernel.max_level = job.method.harmonic_max_level;
  const bool unified = job.method.model == "unified";
  const engine::UnifiedOptions unified_options = UnifiedOptionsOf(job.method);
  engine::UnsteadyLinearOptions mach_uopt = uopt;  // per Mach number (the unified model's time terms)
  // Assembles the harmonic model at k with every motion.
  auto harmonic = [&](const engine::SteadyLinearModel& m, double k) {
    auto u = std::make_unique<engine::UnsteadyLinearModel>(m, k, ref.length, mach_uopt);
    for (const auto& motion : motions) u->AddMotion(motion);
    return u;
  };
  // The compressibility axis (docs/steady-linear.md): the model solves on the panels in axes
  // along it, the free stream and its derivatives mapped there; Cp is a scalar, so the loads
  // integrate on the body panels. "wind": the axes of each case's own free stream, a model per
  // case (solved at zero incidence there).
  const bool wind_axes = job.method.compressibility_axis == "wind";
  if (wind_axes) out.warnings.push_back(WindAxisWarning(panels, job.flow.mach));
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  std::vector<DerivativeRow::MethodChoice> job_choices;
  if (job.method.compressibility_axis == "auto") {
    Eigen::Vector3d axis;
    const engine::AutomaticChoice c = engine::ChooseCompressibilityAxis(job.body, unsteady, axis);
    axes = engine::AxesAlong(axis);
    job_choices.push_back({c.key, c.value, c.reason});
  } else if (job.method.compressibility_axis == "vector") {
    const auto& d = job.method.compressibility_direction;
    axes = engine::AxesAlong({d[0], d[1], d[2]});
  } else if (job.method.compressibility_axis == "nose" && job.body.kind == "bent-nose") {
    const double dn = job.body.nose_deflection_deg * kDeg;  // nose-up: the apex moves to +z
    axes = engine::AxesAlong({std::cos(dn), 0, -std::sin(dn)});
  }
  const bool rotated = !axes.isIdentity(0);
  const engine::Panels axis_panels = rotated ? engine::RotatedPanels(panels, axes) : engine::Panels{};
  const engine::Panels& model_panels = rotated ? axis_panels : panels;
  // What a case needs of its model while it lives: the model, its flow and its axes.
  using WithModel =
      std::function<void(const engine::SteadyLinearModel&, engine::SteadySurfaceFlow&, const Eigen::Matrix3d&)>;
  // The wind-axis flow at (a, b) with the unified options of its Mach number.
  auto wind_flow = [&](double mach, double a, double b, const engine::SteadyLinearOptions& base_opt,
                       const engine::UnifiedOptions& mach_unified, std::string& warning,
                       const WithModel& with_model = nullptr) {
    const engine::FlowDirection flow = engine::FlowDirectionOf(a, b);
    const Eigen::Matrix3d wind = engine::AxesAlong(flow.v);
    const engine::Panels wp = engine::RotatedPanels(panels, wind);
    double solve_mach = mach;
    engine::SteadyLinearOptions o = base_opt;
    if (unified) {
      const engine::UnifiedSetup u = engine::PrepareUnified(wp, mach, ref.length, base_opt, uopt, mach_unified, false);
      solve_mach = u.equivalent.mach;
      o = u.steady;
      warning = u.warning;
    }
    const engine::SteadyLinearModel model(wp, solve_mach, o);
    engine::SteadySurfaceFlow f = model.SolveDirection(flow.In(wind), a, b);
    if (with_model) with_model(model, f, wind);
    return f;
  };
  auto complex_of = [](const engine::ComplexBodyLoads& l, double engine::BodyLoads::*f) {
    return std::complex<double>(l.re.*f, l.im.*f);
  };

  for (double mach : job.flow.mach) {
    if (std::none_of(job.flow.k.begin(), job.flow.k.end(),
                     [&](double k) { return !job.flow.AnglesOf(mach, k).empty(); }))
      continue;  // an explicit case list without this Mach number
    std::optional<engine::SteadyLinearModel> model;
    DerivativeRow steady_row;
    steady_row.mach = mach;
    steady_row.choices = job_choices;
    engine::SteadySurfaceFlow f0;
    const auto start = std::chrono::steady_clock::now();
    engine::UnifiedOptions mach_unified = unified_options;
    // The blunt-face (Newtonian) panels at this Mach number: the base options of every model here.
    engine::SteadyLinearOptions mach_base = opt;
    try {
      double solve_mach = mach;
      SetBluntFaces(job.method, model_panels, mach, mach_base, steady_row.choices);
      if (!options.cp_vtp.empty() && !mach_base.newtonian.empty())  // which panels are Newtonian, to see
        blunt_faces.push_back({fmt::format("Newtonian M={}", mach),
                               std::vector<double>(mach_base.newtonian.begin(), mach_base.newtonian.end())});
      engine::SteadyLinearOptions mach_opt = mach_base;
      mach_uopt = uopt;
      if (unified) {
        mach_unified =
            ResolvedUnifiedOptions(job.method, unified_options, model_panels, mach_base, mach, steady_row.choices);
        const engine::UnifiedSetup u =
            engine::PrepareUnified(model_panels, mach, ref.length, mach_base, uopt, mach_unified, unsteady);
        solve_mach = u.equivalent.mach;
        mach_opt = u.steady;
        mach_uopt = u.unsteady;
        steady_row.unified = DerivativeRow::Unified{u.equivalent.mach, u.margin,
                                                    static_cast<double>(u.corrected_panels),
                                                    static_cast<double>(u.clamped_panels)};
        steady_row.message = u.warning;
      }
      model.emplace(model_panels, solve_mach, mach_opt);
      f0 = model->SolveDirection(engine::FlowDirectionOf(0, 0).In(axes), 0, 0);
      engine::BodyLoads la = engine::IntegrateLoads(panels, f0.cp_alpha, ref, include);
      if (wind_axes) {  // the axes turn with α: the derivative of the wind-axis solutions themselves
        std::string unused;
        const double h = kWindDerivativeStep;
        const engine::BodyLoads up =
            engine::IntegrateLoads(panels, wind_flow(mach, h, 0, mach_base, mach_unified, unused).cp, ref, include);
        const engine::BodyLoads down =
            engine::IntegrateLoads(panels, wind_flow(mach, -h, 0, mach_base, mach_unified, unused).cp, ref, include);
        la.CN = (up.CN - down.CN) / (2 * h);
        la.Cm = (up.Cm - down.Cm) / (2 * h);
      }
      steady_row.CN_alpha = la.CN;
      steady_row.Cm_alpha = la.Cm;
      steady_row.xcp = ref.moment_center.x() / ref.length - la.Cm / la.CN;
    } catch (const engine::CaseError& e) {  // superinclined, detached, not converged: this Mach number fails
      steady_row.status = "failed";
      steady_row.message = fmt::format("{}: mach = {}: {}", job.flow.mach_location, mach, e.what());
    }
    if (steady_row.status != "ok") model.reset();
    if (model && options.log) {
      const auto& st = model->statistics();
      options.log(fmt::format("M = {}{}: {} panels ({} active, {} planar quads), {} influence pairs, {} blocks (largest {}), "
                              "assembled and factored in {:.3f} s",
                              mach,
                              steady_row.unified ? fmt::format(" (unified: M_e = {:.4f}, margin {:.3f}, {} corrected panels)",
                                                               steady_row.unified->mach_equivalent,
                                                               steady_row.unified->superinclination_margin,
                                                               steady_row.unified->corrected_panels)
                                                 : "",
                              st.panels, st.active_panels, st.quad_pairs, st.nonzeros, st.blocks.blocks, st.blocks.largest_block,
                              Seconds(start)));
    }
    for (double k : job.flow.k) {
      if (job.flow.AnglesOf(mach, k).empty()) continue;
      DerivativeRow d = steady_row;
      d.k = k;
      std::unique_ptr<engine::UnsteadyLinearModel> um;
      if (model && unsteady) {
        const auto ustart = std::chrono::steady_clock::now();
        try {
          if (k > 0) um = harmonic(*model, k);
          if (pitch >= 0 && plunge >= 0) {
            std::unique_ptr<engine::UnsteadyLinearModel> quasi;
            const engine::UnsteadyLinearModel& dm = k > 0 ? *um : *(quasi = harmonic(*model, kQuasiSteadyK));
            const double ke = dm.k();
            const engine::ComplexBodyLoads lp = engine::IntegrateComplexLoads(panels, dm.Pressure(f0, pitch).cp, ref, include);
            const engine::ComplexBodyLoads lz = engine::IntegrateComplexLoads(panels, dm.Pressure(f0, plunge).cp, ref, include);
            const engine::PitchPlungeDerivatives pd = engine::DerivativesFromPitchPlunge(
                complex_of(lp, &engine::BodyLoads::CN), complex_of(lp, &engine::BodyLoads::Cm),
                complex_of(lz, &engine::BodyLoads::CN), complex_of(lz, &engine::BodyLoads::Cm), ke);
            const double rf = job.motion.rate_factor;
            d.dynamic = DerivativeRow::Dynamic{ke,
                                               rf * pd.CNq_plus_CNalphadot,
                                               rf * pd.Cmq_plus_Cmalphadot,
                                               rf * pd.CN_alphadot,
                                               rf * pd.Cm_alphadot,
                                               rf * pd.CN_q,
                                               rf * pd.Cm_q};
          }
          const engine::UnsteadyLinearModel* shown = um.get();
          if (shown) {
            const auto& us = shown->statistics();
            if (us.max_phase_per_panel > kMaxPhasePerPanel)
              d.message += fmt::format("{}k = {}: the phase changes by up to {:.2f} rad across a panel (λ Δx); "
                                      "below {} the mesh resolves the pressure wave (refine axially)",
                                      d.message.empty() ? "" : "; ", k, us.max_phase_per_panel, kMaxPhasePerPanel);
            if (options.log)
              options.log(fmt::format("M = {}, k = {}: harmonic system of {} pairs ({} sub-triangles), {} motions, "
                                      "assembled, factored and solved in {:.3f} s; max phase per panel {:.3f}",
                                      mach, k, us.pairs, us.triangles, motions.size(), Seconds(ustart),
                                      us.max_phase_per_panel));
          }
        } catch (const std::runtime_error& e) {  // input (a motion), numerical, superinclined (receiver Mach numbers)
          d.status = "failed";
          d.message = fmt::format("k = {}: {}", k, e.what());
          um.reset();
        }
      }
      out.derivatives.push_back(d);
      const double vacuum_cp = kernels::VacuumCp(mach, job.flow.gamma);
      const auto cases_start = std::chrono::steady_clock::now();
      const std::size_t cases_before = out.cases.size(), cp_before = out.cp_fields.size(),
                        motion_cp_before = out.motion_cp.size();
      for (const auto& [alpha_deg, beta_deg] : job.flow.AnglesOf(mach, k)) {
        {
          // A failed case keeps its rows of kept Cp (NaN; /cp and /cp_motions), so that row i of
          // a group is always its case i.
          const std::size_t cp_rows = out.cp_fields.size(), motion_rows = out.motion_cp.size();
          auto push_failed = [&](const CaseResult& failed) {
            if (options.keep_cp) {
              out.cp_fields.resize(cp_rows);
              out.cp_fields.push_back({fmt::format("failed M={} alpha={} beta={}", mach, alpha_deg, beta_deg),
                                       std::vector<double>(panels.count, kNaN)});
              out.motion_cp.resize(motion_rows);
              if (um) out.motion_cp.emplace_back(motions.size() * panels.count, std::complex<double>(kNaN, kNaN));
            }
            out.cases.push_back(failed);
          };
          CaseResult r = StartCase(mach, alpha_deg, beta_deg, k, d);
          if (r.status != "ok") {
            push_failed(r);
            continue;
          }
          r.message.clear();
          const double a = alpha_deg * kDeg, b = beta_deg * kDeg;
          engine::SteadySurfaceFlow f;
          std::string wind_warning;
          std::optional<engine::PanelFields> fields;  // for the .vtp
          const std::string case_name = fmt::format("M={} alpha={} beta={}", mach, alpha_deg, beta_deg);
          // The base pressure, then the panel fields of the final Cp while the model lives.
          auto finish = [&](const engine::SteadyLinearModel& m, engine::SteadySurfaceFlow& fl,
                            const Eigen::Matrix3d& ax) {
            if (base_loads) {
              const double cpb = job.method.base_pressure == BasePressure::kVacuum ? vacuum_cp : job.method.base_cp;
              for (std::size_t i = 0; i < panels.count; ++i)
                if (panels.component[i] == base) fl.cp[i] = cpb;
            }
            if (!options.cp_vtp.empty() && !case_fields_of.contains(case_name))  // once per (M, α, β)
              fields = engine::ComputePanelFields(m, fl, fl.cp, panels, ax, mach, ref.area);
          };
          try {
            if (panels.mirror_y && b != 0)
              throw engine::InputError("beta", "a half body (mirrored across y = 0) needs a symmetric flow: beta = 0");
            if (wind_axes && (a != 0 || b != 0)) {
              f = wind_flow(mach, a, b, mach_base, mach_unified, wind_warning, finish);
            } else {
              f = model->SolveDirection(engine::FlowDirectionOf(a, b).In(axes), a, b);
              finish(*model, f, axes);
            }
          } catch (const std::exception& e) {  // input, superinclined (wind axes), detached, numerical
            r.status = "failed";
            r.message = e.what();
            push_failed(r);
            continue;
          }
          engine::BodyLoads l = engine::IntegrateLoads(panels, f.cp, ref, include);
          engine::AddWindAxisLoads(l, a, b);
          if (!std::isfinite(l.CN + l.CA + l.CY + l.Cm + l.Cn + l.Cl)) {  // never NaN output: say so
            r.status = "failed";
            r.message = "non-finite loads (a degenerate or Mach-inclined panel?); please report the job";
            push_failed(r);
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
          std::vector<std::string> notes;
          if (!d.message.empty()) notes.push_back(d.message);
          if (!wind_warning.empty() && wind_warning != d.message) notes.push_back(wind_warning);
          if (f.vacuum_panels)
            notes.push_back(fmt::format("{} panels at the vacuum limit Cp = {:.4f}", f.vacuum_panels, vacuum_cp));
          if (um) {
            try {
              std::vector<std::vector<std::complex<double>>> cps;
              for (std::size_t m = 0; m < motions.size(); ++m) cps.push_back(um->Pressure(f, m).cp);
              if (!options.cp_vtp.empty()) {  // in-phase and out-of-phase panel Cp of each motion
                for (std::size_t m = 0; m < motions.size(); ++m) {
                  CpField re{fmt::format("Cp_re {} M={} k={} alpha={} beta={}", motions[m].name, mach, k, alpha_deg,
                                         beta_deg),
                             {}},
                      im{fmt::format("Cp_im {} M={} k={} alpha={} beta={}", motions[m].name, mach, k, alpha_deg,
                                     beta_deg),
                         {}};
                  for (const std::complex<double>& c : cps[m]) {
                    re.cp.push_back(c.real());
                    im.cp.push_back(c.imag());
                  }
                  motion_cp.push_back(std::move(re));
                  motion_cp.push_back(std::move(im));
                }
              }
              for (std::size_t m = 0; m < motions.size(); ++m) {
                const engine::ComplexBodyLoads lm = engine::IntegrateComplexLoads(panels, cps[m], ref, include);
                CaseResult::MotionLoads ml{motions[m].name,
                                           complex_of(lm, &engine::BodyLoads::CN),
                                           complex_of(lm, &engine::BodyLoads::CA),
                                           complex_of(lm, &engine::BodyLoads::CY),
                                           complex_of(lm, &engine::BodyLoads::Cm),
                                           complex_of(lm, &engine::BodyLoads::Cn),
                                           complex_of(lm, &engine::BodyLoads::Cl),
                                           std::nullopt};
                if (hinged >= 0) ml.Ch = engine::ComplexHingeMoment(panels, cps[m], hinged, hinge, ref);
                r.motions.push_back(ml);
              }
              if (options.keep_cp) {
                std::vector<std::complex<double>> flat;
                for (const auto& c : cps) flat.insert(flat.end(), c.begin(), c.end());
                out.motion_cp.push_back(std::move(flat));
              }
              r.gaf.assign(motions.size(), std::vector<std::complex<double>>(motions.size()));
              for (std::size_t i = 0; i < motions.size(); ++i)
                for (std::size_t j = 0; j < motions.size(); ++j)
                  r.gaf[i][j] = engine::GeneralizedForce(panels, cps[j], motions[i], ref, include);
            } catch (const engine::InputError& e) {
              r.status = "failed";
              r.message = e.what();
              r.motions.clear();
              r.gaf.clear();
              push_failed(r);
              continue;
            }
          }
          r.message = fmt::format("{}", fmt::join(notes, "; "));
          if (options.keep_cp || !options.cp_vtp.empty())
            out.cp_fields.push_back({fmt::format("Cp M={} alpha={} beta={}", mach, alpha_deg, beta_deg), f.cp});
          if (fields) {
            AddFieldArrays(*fields, case_name, case_fields);
            case_fields_of.insert(case_name);
          }
          out.cases.push_back(r);
        }
      }
      if (model && options.log)
        options.log(fmt::format("M = {}: {} cases (Cp, derivatives, loads) in {:.3f} s", mach,
                                out.cases.size() - cases_before, Seconds(cases_start)));
      if (options.on_k_done) {  // this k's rows leave the result
        RunResult done;
        done.reference_area = out.reference_area;
        done.reference_length = out.reference_length;
        auto take = [](auto& from, auto& to, std::size_t begin) {
          to.assign(std::make_move_iterator(from.begin() + static_cast<std::ptrdiff_t>(begin)),
                    std::make_move_iterator(from.end()));
          from.resize(begin);
        };
        take(out.derivatives, done.derivatives, out.derivatives.size() - 1);
        take(out.cases, done.cases, cases_before);
        take(out.cp_fields, done.cp_fields, cp_before);
        take(out.motion_cp, done.motion_cp, motion_cp_before);
        options.on_k_done(std::move(done));
      }
    }
  }
  if (!options.cp_vtp.empty()) {
    std::vector<CellArray> arrays;
    std::set<std::string> names;  // the steady Cp of a (M, α, β) repeats for every k: once
    for (const auto& f : out.cp_fields)  // failed cases' NaN rows are not drawn
      if (!(f.cp.empty() || std::isnan(f.cp.front())) && names.insert(f.name).second) arrays.push_back({f.name, &f.cp});
    for (const auto& f : motion_cp) arrays.push_back({f.name, &f.cp});
    for (const auto& f : blunt_faces) arrays.push_back({f.name, &f.cp});
    for (const auto& f : case_fields) arrays.push_back({f.name, &f.values, f.components});
    WriteVtp(surface.mesh, options.cp_vtp, arrays);
    if (options.log)
      options.log(fmt::format("wrote the Cp and panel fields of {} cases to {}", names.size(), options.cp_vtp));
    if (!options.keep_cp) out.cp_fields.clear();
  }
  return out;
}

}  // namespace hypan::batch
