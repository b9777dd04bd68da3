#include "hypan/batch/panel_cases.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <set>
#include <tuple>

#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hypan/batch/flight_condition.h"
#include "hypan/batch/mesh_output.h"
#include "hypan/engine/core/errors.h"
#include "hypan/engine/geometry/bodies.h"
#include "hypan/engine/geometry/panels.h"
#include "hypan/engine/hypersonic/blunt_faces.h"
#include "hypan/engine/hypersonic/method_defaults.h"
#include "hypan/engine/panel_analysis.h"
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

std::vector<engine::MotionField> JobMotions(const Job& job, const engine::SurfaceMesh& mesh,
                                            const engine::Panels& panels, const engine::LoadReference& ref) {
  std::vector<engine::MotionField> out;
  const double pivot = job.motion.pivot.value_or(ref.moment_center.x());
  for (const std::string& r : job.motion.rigid) out.push_back(engine::RigidMotion(panels, r, pivot, ref.length));
  for (const ModeSpec& m : job.motion.modes)
    out.push_back(engine::VertexMotion(mesh, panels, m.name, engine::ReadModeFile(m.file, mesh.vertices.size()),
                                       ref.length));
  return out;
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
  o.receiver_mach = m.influence_mach == "receiver" || m.influence_mach == "mixed";
  o.mixed_mach = m.influence_mach == "mixed";
  return o;
}

// The job's [method] as the engine's typed specification; the compressibility axis "auto" is
// resolved from the body and recorded in `choices`.
engine::AnalysisSpec SpecOf(const Job& job, const engine::Panels& panels,
                            std::vector<DerivativeRow::MethodChoice>& choices) {
  const MethodSpec& m = job.method;
  engine::AnalysisSpec spec;
  spec.model = m.model == "unified" ? engine::PanelModelKind::kUnified : engine::PanelModelKind::kLinear;
  spec.steady.pressure = RuleOf(m.pressure);
  spec.steady.gamma = job.flow.gamma;
  spec.steady.planar_quads = m.planar_quads;
  spec.steady.boundary_condition = BoundaryConditionOf(m.boundary_condition);
  spec.steady.memory_limit_bytes = MemoryLimitBytes(m);
  spec.unsteady.kernel.tolerance = m.harmonic_tolerance;
  spec.unsteady.kernel.max_level = m.harmonic_max_level;
  spec.harmonic = job.Unsteady();
  spec.unified = UnifiedOptionsOf(m);
  spec.choose_steady_euler = m.steady_euler == "auto";
  spec.choose_influence_mach = m.influence_mach == "auto";
  spec.blunt_faces = engine::BluntFaceModelOf(m.blunt_faces);
  spec.newtonian_cap = m.spherical_cap == "newtonian";
  // The compressibility axis (docs/steady-linear.md): the model solves on the panels in axes
  // along it, the free stream and its derivatives mapped there; Cp is a scalar, so the loads
  // integrate on the body panels.
  spec.wind_axes = m.compressibility_axis == "wind";
  if (m.compressibility_axis == "auto") {
    Eigen::Vector3d axis;
    const engine::AutomaticChoice c = engine::ChooseCompressibilityAxis(job.body, job.Unsteady(), axis);
    spec.axes = engine::AxesAlong(axis);
    choices.push_back({c.key, c.value, c.reason});
  } else if (m.compressibility_axis == "vector") {
    const auto& d = m.compressibility_direction;
    spec.axes = engine::AxesAlong({d[0], d[1], d[2]});
  } else if (m.compressibility_axis == "nose" && job.body.kind == "bent-nose") {
    const double dn = job.body.nose_deflection_deg * kDeg;  // nose-up: the apex moves to +z
    spec.axes = engine::AxesAlong({std::cos(dn), 0, -std::sin(dn)});
  }
  BasePressure base = m.base_pressure;
  if (base == BasePressure::kAuto) {
    base = job.flow.flight.Viscous() ? BasePressure::kCorrelation : BasePressure::kNone;
    if (base == BasePressure::kCorrelation && panels.ComponentIndex("base") >= 0)
      choices.push_back({"base_pressure", "correlation",
                         "a flight condition is given: the base carries the correlated base pressure, "
                         "its drag in CA_base (docs/viscous.md)"});
  }
  // An open base (or a mesh with no component 'base') has no panels to carry a base pressure: asked
  // for, it is refused; by default (a flight condition) it is said, never silently dropped.
  if (base != BasePressure::kNone && panels.ComponentIndex("base") < 0) {
    if (m.base_pressure != BasePressure::kAuto)
      throw engine::InputError("base_pressure",
                               "[method] base_pressure needs a base, and this body has none (base = \"open\", or an "
                               "imported mesh without a component 'base'): close it (base = \"closed\") or leave "
                               "base_pressure out");
    choices.push_back({"base_pressure", "none",
                       "a flight condition is given, but the body has no base (base = \"open\", or an imported mesh "
                       "without a component 'base'): no base pressure, CA_base = 0 (docs/viscous.md)"});
    base = BasePressure::kNone;
  }
  if (base == BasePressure::kVacuum) spec.base = engine::AnalysisSpec::Base::kVacuum;
  if (base == BasePressure::kValue) spec.base = engine::AnalysisSpec::Base::kValue;
  if (base == BasePressure::kCorrelation) spec.base = engine::AnalysisSpec::Base::kCorrelation;
  spec.base_cp = m.base_cp;
  if (m.displacement == "effective-body") spec.displacement = engine::AnalysisSpec::Displacement::kEffectiveBody;
  if (job.flow.flight.Viscous()) spec.flight = FlightConditionOf(job.flow.flight);
  if (m.crossflow == "jorgensen" || (m.crossflow == "auto" && spec.flight))
    spec.crossflow = engine::AnalysisSpec::Crossflow::kJorgensen;
  // The bent nose's hinge moment: the nose about the y-parallel axis through the hinge station.
  if (job.body.kind == "bent-nose") {
    spec.hinged_component = panels.ComponentIndex("nose");
    spec.hinge = {job.body.hinge_x >= 0 ? job.body.hinge_x : job.body.nose_length, 0, 0};
  }
  return spec;
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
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

std::complex<double> ComplexOf(const engine::ComplexBodyLoads& l, double engine::BodyLoads::*f) {
  return {l.re.*f, l.im.*f};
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

// What the steps of one run share.
struct PanelRun {
  const Job& job;
  const PanelRunOptions& options;
  const engine::SurfaceMesh& mesh;
  const engine::PanelAnalysis& analysis;
  RunResult& out;
  std::vector<CpField> motion_cp;        // harmonic panel Cp for the .vtp (not in /cp: one row per case there)
  std::vector<CpField> blunt_faces;      // per Mach number with blunt-face panels: 1 on them, for the .vtp
  std::vector<VtpArray> case_fields;     // each steady case's panel fields (velocity, σ, rule Cps, ...), for the .vtp
  std::set<std::string> case_fields_of;  // the cases in case_fields (each (M, α, β) repeats for every k)
};

// The steady model at `mach` and its derivatives row; no point where the Mach number fails.
std::optional<engine::MachPoint> StartMach(PanelRun& run, double mach, DerivativeRow& row) {
  const auto start = std::chrono::steady_clock::now();
  std::optional<engine::MachPoint> point;
  try {
    point.emplace(run.analysis.At(mach));
  } catch (const engine::CaseError& e) {  // superinclined, detached, not converged: this Mach number fails
    row.status = "failed";
    row.message = fmt::format("{}: mach = {}: {}", run.job.flow.mach_location, mach, e.what());
    return std::nullopt;
  }
  for (const auto& c : point->choices()) row.choices.push_back({c.key, c.value, c.reason});
  if (const auto& u = point->unified())
    row.unified = DerivativeRow::Unified{u->equivalent.mach, u->margin, static_cast<double>(u->corrected_panels),
                                         static_cast<double>(u->clamped_panels)};
  row.message = point->warning();
  row.CN_alpha = point->CN_alpha();
  row.Cm_alpha = point->Cm_alpha();
  if (const auto& s = point->sideslip()) row.sideslip = DerivativeRow::Sideslip{s->CY_beta, s->Cn_beta, s->Cl_beta};
  row.xcp = point->xcp();
  if (!run.options.cp_vtp.empty() && !point->newtonian().empty())  // which panels are Newtonian, to see
    run.blunt_faces.push_back({fmt::format("Newtonian M={}", mach),
                               std::vector<double>(point->newtonian().begin(), point->newtonian().end())});
  if (run.options.log) {
    const auto& st = point->model().statistics();
    run.options.log(fmt::format(
        "M = {}{}: {} panels ({} active, {} planar quads), {} influence pairs, {} blocks (largest {}), "
        "assembled and factored in {:.3f} s",
        mach,
        row.unified
            ? fmt::format(" (unified: M_e = {:.4f}, margin {:.3f}, {} corrected panels)", row.unified->mach_equivalent,
                          row.unified->superinclination_margin, row.unified->corrected_panels)
            : "",
        st.panels, st.active_panels, st.quad_pairs, st.nonzeros, st.blocks.blocks, st.blocks.largest_block,
        Seconds(start)));
  }
  return point;
}

// The harmonic point at k (k > 0, or the k -> 0 derivatives) into row `d`; none where it fails.
std::optional<engine::HarmonicPoint> StartHarmonic(PanelRun& run, const engine::MachPoint& point, double k,
                                                   DerivativeRow& d) {
  const auto start = std::chrono::steady_clock::now();
  try {
    engine::HarmonicPoint h = point.Harmonic(k);
    const double rf = run.job.motion.rate_factor;
    if (const auto& pd = h.dynamic()) {
      d.dynamic =
          DerivativeRow::Dynamic{h.k_eval(),           rf * pd->CNq_plus_CNalphadot, rf * pd->Cmq_plus_Cmalphadot,
                                 rf * pd->CN_alphadot, rf * pd->Cm_alphadot,         rf * pd->CN_q,
                                 rf * pd->Cm_q};
    }
    auto damping = [&](const engine::RateDamping& r) {
      return DerivativeRow::Damping{rf * r.CY, rf * r.Cn, rf * r.Cl};
    };
    if (h.yaw_damping()) d.yaw_damping = damping(*h.yaw_damping());
    if (h.roll_damping()) d.roll_damping = damping(*h.roll_damping());
    if (const engine::UnsteadyLinearModel* um = h.model()) {
      if (!h.warning().empty()) d.message += fmt::format("{}{}", d.message.empty() ? "" : "; ", h.warning());
      const auto& us = um->statistics();
      if (run.options.log)
        run.options.log(
            fmt::format("M = {}, k = {}: harmonic system of {} pairs ({} sub-triangles), {} motions, "
                        "assembled, factored and solved in {:.3f} s; max phase per panel {:.3f}",
                        point.mach(), k, us.pairs, us.triangles, run.analysis.motions().size(), Seconds(start),
                        us.max_phase_per_panel));
    }
    return h;
  } catch (const std::runtime_error& e) {  // input (a motion), numerical, superinclined (receiver Mach numbers)
    d.status = "failed";
    d.message = fmt::format("k = {}: {}", k, e.what());
    return std::nullopt;
  }
}

// The motion loads of case `r` about its mean flow `c` at harmonic point `h`.
void AddMotionLoads(PanelRun& run, const engine::HarmonicPoint& h, const engine::SteadyCase& c, CaseResult& r) {
  const engine::MotionCaseLoads ml = h.Loads(c);
  const auto& motions = run.analysis.motions();
  if (!run.options.cp_vtp.empty()) {  // in-phase and out-of-phase panel Cp of each motion
    for (std::size_t m = 0; m < motions.size(); ++m) {
      const std::string tail =
          fmt::format("{} M={} k={} alpha={} beta={}", motions[m].name, r.mach, r.k, r.alpha_deg, r.beta_deg);
      CpField re{"Cp_re " + tail, {}}, im{"Cp_im " + tail, {}};
      for (const std::complex<double>& v : ml.cp[m]) {
        re.cp.push_back(v.real());
        im.cp.push_back(v.imag());
      }
      run.motion_cp.push_back(std::move(re));
      run.motion_cp.push_back(std::move(im));
    }
  }
  for (std::size_t m = 0; m < motions.size(); ++m) {
    const engine::ComplexBodyLoads& l = ml.loads[m];
    r.motions.push_back({motions[m].name,
                         ComplexOf(l, &engine::BodyLoads::CN),
                         ComplexOf(l, &engine::BodyLoads::CA),
                         ComplexOf(l, &engine::BodyLoads::CY),
                         ComplexOf(l, &engine::BodyLoads::Cm),
                         ComplexOf(l, &engine::BodyLoads::Cn),
                         ComplexOf(l, &engine::BodyLoads::Cl),
                         ml.Ch[m],
                         {}});
  }
  if (run.options.keep_cp) {
    std::vector<std::complex<double>> flat;
    for (const auto& v : ml.cp) flat.insert(flat.end(), v.begin(), v.end());
    run.out.motion_cp.push_back(std::move(flat));
  }
  r.gaf = ml.gaf;
}

// One case: its row (and kept Cp rows) appended to the run's result, failed with its reason.
void RunCase(PanelRun& run, const engine::MachPoint* point, const engine::HarmonicPoint* harmonic,
             const DerivativeRow& d, double alpha_deg, double beta_deg) {
  RunResult& out = run.out;
  const std::size_t n = run.analysis.body().count;
  const double mach = d.mach, k = d.k;
  // A failed case keeps its rows of kept Cp (NaN; /cp and /cp_motions), so that row i of a group
  // is always its case i.
  const std::size_t cp_rows = out.cp_fields.size(), motion_rows = out.motion_cp.size();
  auto push_failed = [&](CaseResult& failed, const std::string& why) {
    failed.status = "failed";
    failed.message = why;
    failed.motions.clear();
    failed.gaf.clear();
    if (run.options.keep_cp) {
      out.cp_fields.resize(cp_rows);
      out.cp_fields.push_back(
          {fmt::format("failed M={} alpha={} beta={}", mach, alpha_deg, beta_deg), std::vector<double>(n, kNaN)});
      out.motion_cp.resize(motion_rows);
      if (harmonic && harmonic->model())
        out.motion_cp.emplace_back(run.analysis.motions().size() * n, std::complex<double>(kNaN, kNaN));
    }
    out.cases.push_back(failed);
  };
  CaseResult r = StartCase(mach, alpha_deg, beta_deg, k, d);
  if (r.status != "ok") return push_failed(r, r.message);
  const std::string case_name = fmt::format("M={} alpha={} beta={}", mach, alpha_deg, beta_deg);
  engine::SteadyCase c;
  try {
    c = point->Solve(alpha_deg * kDeg, beta_deg * kDeg,
                     !run.options.cp_vtp.empty() && !run.case_fields_of.contains(case_name));  // once per (M, α, β)
  } catch (const std::exception& e) {  // input, superinclined (wind axes), detached, numerical
    return push_failed(r, e.what());
  }
  const engine::BodyLoads& l = c.loads;
  if (!std::isfinite(l.CN + l.CA + l.CY + l.Cm + l.Cn + l.Cl))  // never NaN output: say so
    return push_failed(r, "non-finite loads (a degenerate or Mach-inclined panel?); please report the job");
  std::tie(r.CN, r.CA, r.CY, r.CL, r.CD, r.Cm, r.Cn, r.Cl) = std::tie(l.CN, l.CA, l.CY, l.CL, l.CD, l.Cm, l.Cn, l.Cl);
  r.CA_base = c.CA_base;
  r.CA_friction = c.friction ? c.friction->CA : 0.0;
  r.CA_pressure = r.CA - r.CA_base - r.CA_friction;
  if (c.crossflow) r.CN_crossflow = c.crossflow->CN, r.Cm_crossflow = c.crossflow->Cm;
  const engine::LoadReference& ref = run.analysis.reference();
  // At zero normal force the centre of pressure is the derivatives' (its limit).
  r.xcp = engine::CentreOfPressure(ref, l.CN, l.CA, l.Cm, d.xcp);
  r.Ch = c.Ch;
  const auto& names = run.analysis.body().component_names;
  for (std::size_t i = 0; i < c.components.size(); ++i) {
    if (!run.analysis.included_components()[i]) continue;
    const engine::BodyLoads& lc = c.components[i];
    r.components.push_back({names[i], lc.CN, lc.CA, lc.CY, lc.Cm, lc.Cn, lc.Cl, std::nullopt});
  }
  std::vector<std::string> notes;
  if (!d.message.empty()) notes.push_back(d.message);
  notes.insert(notes.end(), c.notes.begin(), c.notes.end());
  if (harmonic && harmonic->model()) {
    try {
      AddMotionLoads(run, *harmonic, c, r);
      if (c.crossflow && (alpha_deg != 0 || beta_deg != 0))
        notes.push_back(
            "the motion loads leave out the viscous crossflow's change with incidence (they are the attached flow's "
            "and the friction's; docs/viscous.md)");
    } catch (const engine::InputError& e) {
      return push_failed(r, e.what());
    }
  }
  r.message = fmt::format("{}", fmt::join(notes, "; "));
  if (run.options.keep_cp || !run.options.cp_vtp.empty()) out.cp_fields.push_back({"Cp " + case_name, c.flow.cp});
  if (c.fields) {
    AddFieldArrays(*c.fields, case_name, run.case_fields);
    run.case_fields_of.insert(case_name);
  }
  out.cases.push_back(r);
}

// The rows of the (Mach, k) just finished, from `cases_before` etc. on, handed to on_k_done.
void HandOver(PanelRun& run, std::size_t cases_before, std::size_t cp_before, std::size_t motion_cp_before) {
  RunResult& out = run.out;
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
  run.options.on_k_done(std::move(done));
}

// Every case's Cp and fields, the motions' Cp and the Newtonian flags in one .vtp.
void WriteCpVtp(PanelRun& run) {
  std::vector<CellArray> arrays;
  std::set<std::string> names;             // the steady Cp of a (M, α, β) repeats for every k: once
  for (const auto& f : run.out.cp_fields)  // failed cases' NaN rows are not drawn
    if (!(f.cp.empty() || std::isnan(f.cp.front())) && names.insert(f.name).second) arrays.push_back({f.name, &f.cp});
  std::error_code ec;
  if (names.empty() && std::filesystem::exists(run.options.cp_vtp, ec)) {  // nothing to replace it with
    run.out.warnings.push_back(
        fmt::format("every case failed: {} (an earlier run's panel file) is left as it was", run.options.cp_vtp));
    return;
  }
  for (const auto& f : run.motion_cp) arrays.push_back({f.name, &f.cp});
  for (const auto& f : run.blunt_faces) arrays.push_back({f.name, &f.cp});
  for (const auto& f : run.case_fields) arrays.push_back({f.name, &f.values, f.components});
  WriteVtp(run.mesh, run.options.cp_vtp, arrays);
  if (run.options.log)
    run.options.log(fmt::format("wrote the Cp and panel fields of {} cases to {}", names.size(), run.options.cp_vtp));
  if (!run.options.keep_cp) run.out.cp_fields.clear();
}

}  // namespace

std::unique_ptr<JobAnalysis> MakeJobAnalysis(const Job& job) {
  if (IsConeModel(job.method.model))
    throw JobError(fmt::format("{}: model '{}' is not a panel model", job.path, job.method.model));
  if (!HasBodyPanels(job))
    throw JobError(
        fmt::format("{}: [body] kind = \"none\" has no body to analyse (isolated lifting surfaces run "
                    "with `hypan run`)",
                    job.path));
  auto a = std::make_unique<JobAnalysis>();
  a->surface = engine::MakeBodySurface(job.body);
  a->panels = engine::MakePanels(a->surface.mesh);
  a->reference = PanelReference(job, &a->surface.mesh);
  engine::AnalysisSpec spec = SpecOf(job, a->panels, a->choices);
  a->analysis = std::make_unique<engine::PanelAnalysis>(
      a->panels, a->reference, std::move(spec),
      job.Unsteady() ? JobMotions(job, a->surface.mesh, a->panels, a->reference) : std::vector<engine::MotionField>{});
  return a;
}

RunResult RunPanelJob(const Job& job, const PanelRunOptions& options) {
  const std::unique_ptr<JobAnalysis> ja = MakeJobAnalysis(job);
  const engine::PanelAnalysis& analysis = *ja->analysis;
  RunResult out;
  out.warnings = ja->surface.warnings;
  out.reference_area = ja->reference.area;
  out.reference_length = ja->reference.length;
  const std::vector<DerivativeRow::MethodChoice>& job_choices = ja->choices;
  if (analysis.spec().wind_axes) out.warnings.push_back(analysis.WindAxisWarning(job.flow.mach));
  PanelRun run{job, options, ja->surface.mesh, analysis, out, {}, {}, {}, {}};

  for (double mach : job.flow.mach) {
    if (std::none_of(job.flow.k.begin(), job.flow.k.end(),
                     [&](double k) { return !job.flow.AnglesOf(mach, k).empty(); }))
      continue;  // an explicit case list without this Mach number
    DerivativeRow steady_row;
    steady_row.mach = mach;
    steady_row.choices = job_choices;
    const std::optional<engine::MachPoint> point = StartMach(run, mach, steady_row);
    for (double k : job.flow.k) {
      if (job.flow.AnglesOf(mach, k).empty()) continue;
      DerivativeRow d = steady_row;
      d.k = k;
      std::optional<engine::HarmonicPoint> harmonic;
      if (point && job.Unsteady()) harmonic = StartHarmonic(run, *point, k, d);
      out.derivatives.push_back(d);
      const auto cases_start = std::chrono::steady_clock::now();
      const std::size_t cases_before = out.cases.size(), cp_before = out.cp_fields.size(),
                        motion_cp_before = out.motion_cp.size();
      for (const auto& [alpha_deg, beta_deg] : job.flow.AnglesOf(mach, k))
        RunCase(run, point ? &*point : nullptr, harmonic ? &*harmonic : nullptr, d, alpha_deg, beta_deg);
      if (point && options.log)
        options.log(fmt::format("M = {}: {} cases (Cp, derivatives, loads) in {:.3f} s", mach,
                                out.cases.size() - cases_before, Seconds(cases_start)));
      if (options.on_k_done) HandOver(run, cases_before, cp_before, motion_cp_before);
    }
  }
  if (!options.cp_vtp.empty()) WriteCpVtp(run);
  return out;
}

}  // namespace hypan::batch
