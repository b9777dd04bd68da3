#include "hypan/batch/surface_cases.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Core>

#include "hypan/batch/flight_condition.h"
#include "hypan/engine/core/errors.h"
#include "hypan/engine/core/flow_axes.h"
#include "hypan/engine/lifting/lifting_surface_friction.h"
#include "hypan/engine/lifting/planar_lifting_surface.h"
#include "hypan/engine/lifting/surface_correction.h"
#include "hypan/engine/lifting/surface_mode.h"
#include "hypan/engine/panel/loads.h"
#include "hypan/engine/panel/motion.h"
#include "hypan/engine/panel/unsteady_loads.h"
#include "hypan/engine/panel_analysis.h"

namespace hypan::batch {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The surfaces of one [[surface]] table as one planform in their common plane: span coordinate
// along ê, normal n = x̂ × ê. With count = 2 the second surface is the mirror image (span -ê, own
// normal -n).
struct SurfacePlane {
  engine::Planform planform;
  Eigen::Vector3d span_dir, normal;
  std::vector<std::string> names;
};

SurfacePlane MakePlane(const SurfaceSpec& s) {
  SurfacePlane p;
  const engine::TrapezoidPlanform t{s.root_chord, s.tip_chord, s.span, s.x_root_le, s.TanSweep()};
  if (s.count == 2) {
    p.planform = engine::MirroredWing(t);
    p.names = {s.name + "_1", s.name + "_2"};
  } else {
    p.planform = engine::SingleSurface(t);
    for (auto& st : p.planform.stations) st.y += s.root_offset;
    p.names = {s.name};
  }
  const double roll = s.roll_deg * kDeg;
  p.span_dir = {0, std::cos(roll), std::sin(roll)};
  p.normal = Eigen::Vector3d::UnitX().cross(p.span_dir);
  return p;
}

// Which surface of the table a quad belongs to (0, or 1 for the mirror image), and the sign of
// that surface's own normal along the plane's.
int SurfaceOf(const engine::StripQuad& q, int count) { return count == 2 && q.y0 + q.y1 < 0 ? 1 : 0; }
double OwnSign(int surface) { return surface == 0 ? 1.0 : -1.0; }

struct SurfaceLoads {
  engine::BodyLoads total;
  std::vector<engine::BodyLoads> per_surface;
  std::vector<double> hinge;
};

// Body-axis loads about the reference of per-quad force coefficients: `normal` (Cp_lower −
// Cp_upper) along the surface's normal, `axial` ((Cp_upper + Cp_lower) h', the sections' slopes
// facing the stream) along x̂, and `chord_force` (a force on q∞, the skin friction of both sides)
// along the chord. A deflected surface's normal is n cos δ + x̂ sin δ in its own sense (±n): its
// normal force also pushes aft; its chord turns to x̂ cos δ − (±n) sin δ.
SurfaceLoads Integrate(const SurfacePlane& p, const SurfaceSpec& s, const engine::LiftingSurfaceMesh& m,
                       const std::vector<double>& normal, const std::vector<double>& axial,
                       const engine::LoadReference& ref, const std::vector<double>& chord_force = {}) {
  SurfaceLoads out;
  out.per_surface.resize(s.count);
  out.hinge.assign(s.count, 0.0);
  std::vector<Eigen::Vector3d> force(s.count, Eigen::Vector3d::Zero()), moment(s.count, Eigen::Vector3d::Zero());
  const double delta = s.deflection_deg * kDeg;
  for (std::size_t i = 0; i < m.surface.size(); ++i) {
    const engine::StripQuad& q = m.surface[i];
    const int k = SurfaceOf(q, s.count);
    const double f = normal[i] * q.Area();
    const double x = q.CentroidX();
    const Eigen::Vector3d r = Eigen::Vector3d(x, 0, 0) + q.CentroidY() * p.span_dir;
    const double fc = chord_force.empty() ? 0.0 : chord_force[i];
    const double fx =
        f * OwnSign(k) * std::sin(delta) + (axial.empty() ? 0.0 : axial[i] * q.Area()) + fc * std::cos(delta);
    const Eigen::Vector3d fv =
        (f * std::cos(delta) - fc * OwnSign(k) * std::sin(delta)) * p.normal + fx * Eigen::Vector3d::UnitX();
    force[k] += fv;
    moment[k] += (r - ref.moment_center).cross(fv);
    // About the span axis through hinge_x: the in-plane axial force has no arm.
    out.hinge[k] += -(x - s.HingeX()) * f * OwnSign(k) / (ref.area * ref.length);
  }
  auto coefficients = [&](const Eigen::Vector3d& fo, const Eigen::Vector3d& mo) {
    engine::BodyLoads l;  // the senses of engine/panel/loads.h
    l.CA = fo.x() / ref.area, l.CY = fo.y() / ref.area, l.CN = fo.z() / ref.area;
    const double ms = 1 / (ref.area * ref.length);
    l.Cl = -mo.x() * ms, l.Cm = mo.y() * ms, l.Cn = -mo.z() * ms;
    return l;
  };
  Eigen::Vector3d ft = Eigen::Vector3d::Zero(), mt = Eigen::Vector3d::Zero();
  for (int k = 0; k < s.count; ++k) {
    out.per_surface[k] = coefficients(force[k], moment[k]);
    ft += force[k];
    mt += moment[k];
  }
  out.total = coefficients(ft, mt);
  return out;
}

engine::Airfoil AirfoilOf(const std::string& name) {
  if (name == "double-wedge") return engine::Airfoil::kDoubleWedge;
  if (name == "biconvex") return engine::Airfoil::kBiconvex;
  return engine::Airfoil::kFlat;
}

// One Mach number's linear solutions: per unit incidence of the whole plane, per unit
// deflection (each surface about its own normal), and the thickness problem (its Cp, the same on
// both sides, and the sections' slopes).
struct MachSolution {
  engine::LiftingSurfaceMesh mesh;
  std::vector<double> unit, deflection, thickness_cp, slope;
  // A cruciform's: the Cp the other wing's thickness puts on this one's quads, the same on both
  // sides (the other wing has this one's layout); empty otherwise.
  std::vector<double> induced_cp;
};

MachSolution SolveMach(const SurfacePlane& p, const SurfaceSpec& s, double mach, bool cruciform) {
  MachSolution ms;
  ms.mesh = engine::MeshPlanform(p.planform, mach, {s.chordwise_panels, s.spanwise_panels});
  const std::size_t n = ms.mesh.surface.size();
  ms.slope = engine::SectionSlopes(p.planform, ms.mesh, AirfoilOf(s.airfoil), s.thickness_ratio);
  ms.thickness_cp =
      s.thickness_ratio > 0 ? engine::SolvePlanarThickness(ms.mesh, ms.slope) : std::vector<double>(n, 0.0);
  // The other wing's points (x, s) lie at y = 0, height |s| in this wing's frame.
  if (cruciform && s.thickness_ratio > 0)
    ms.induced_cp = engine::PlanarThicknessCpOff(ms.mesh, ms.slope, ms.mesh, 0, 1);
  ms.unit = engine::SolvePlanarLifting(ms.mesh, std::vector<double>(n, 1.0)).delta_cp;
  if (s.count == 2 && s.deflection_deg != 0) {
    std::vector<double> pattern(n);
    for (std::size_t i = 0; i < n; ++i) pattern[i] = OwnSign(SurfaceOf(ms.mesh.surface[i], 2));
    ms.deflection = engine::SolvePlanarLifting(ms.mesh, pattern).delta_cp;
  } else {
    ms.deflection = ms.unit;
  }
  return ms;
}

// A mode given at points: its spline over the table's plane (engine/lifting/surface_mode.h).
struct SurfaceMode {
  std::string name;
  engine::PlaneModeSpline spline;
};

// The motions of a harmonic group at reduced frequency k (on L_ref), each one's normal
// displacement h·n per quad and linear lifting pressure per unit coordinate. A rigid field
// h = t + ω × (X − X_p) (engine::RigidFieldOf, the bodies' own) displaces the plane normally by
// h·n, with ∂(h·n)/∂x = (ω × x̂)·n; a mode by its spline's h·n and ∂/∂x. Either way the incidence is
// a = −(ik/L_ref + ∂/∂x)(h·n).
struct MotionSolution {
  std::string name;
  bool rigid = true;
  std::vector<double> w;                             // per surface quad: h·n [length]
  std::vector<std::complex<double>> incidence, dcp;  // per surface quad
};

std::vector<MotionSolution> SolveMotions(const SurfacePlane& p, const engine::LiftingSurfaceMesh& mesh, const Job& job,
                                         const std::vector<SurfaceMode>& modes, const engine::LoadReference& ref,
                                         double k) {
  const double kl = k / ref.length;
  const Eigen::Vector3d pivot{job.motion.pivot.value_or(ref.moment_center.x()), 0, 0};
  const kernels::HarmonicKernelOptions options{job.method.harmonic_tolerance, job.method.harmonic_max_level};
  std::vector<MotionSolution> out;
  auto add = [&](MotionSolution m, const std::vector<double>& dw_dx) {
    m.incidence.resize(m.w.size());
    for (std::size_t i = 0; i < m.w.size(); ++i) m.incidence[i] = std::complex<double>(-dw_dx[i], -kl * m.w[i]);
    m.dcp = engine::SolvePlanarLiftingHarmonic(mesh, kl, m.incidence, options);
    out.push_back(std::move(m));
  };
  for (const std::string& name : job.motion.rigid) {
    const engine::RigidField f = engine::RigidFieldOf(name, ref.length);
    MotionSolution m{name, true, std::vector<double>(mesh.surface.size()), {}, {}};
    for (std::size_t i = 0; i < m.w.size(); ++i) {
      const engine::StripQuad& q = mesh.surface[i];
      const Eigen::Vector3d x = Eigen::Vector3d(q.CentroidX(), 0, 0) + q.CentroidY() * p.span_dir;
      m.w[i] = (f.translation + f.rotation.cross(x - pivot)).dot(p.normal);
    }
    add(std::move(m),
        std::vector<double>(mesh.surface.size(), f.rotation.cross(Eigen::Vector3d::UnitX()).dot(p.normal)));
  }
  for (const SurfaceMode& mode : modes) {
    engine::PlaneModeField f = mode.spline.On(mesh);
    add(MotionSolution{mode.name, false, std::move(f.w), {}, {}}, f.dw_dx);
  }
  return out;
}

// The corrected normal pressure's linearization about a mean state, per surface quad (the same for
// every motion and derivative): a change δa of the incidence with linear lifting pressure δΔCp
// changes Cp_lower − Cp_upper by ratio δΔCp + gain δa. With model = "unified" each side's corrected
// pressure is R(θ) P (P its linear pressure, θ its turning angle), so ratio = (R_l + R_u)/2 and
// gain = R_l' P_l + R_u' P_u (engine/lifting/surface_correction.h; the upper side turns by −δa):
// the exact derivative of the steady loads. Linear theory: ratio 1, gain 0. Beyond a shock's
// detachment linear theory's, and `detached` is set.
struct Linearization {
  std::vector<double> ratio, gain;
};
Linearization Linearize(const engine::Planform& p, const MachSolution& ms, const std::vector<double>& incidence,
                        const std::vector<double>& mean_lift, bool corrected, double mach, double gamma,
                        bool* detached = nullptr) {
  Linearization out{std::vector<double>(ms.unit.size(), 1.0), std::vector<double>(ms.unit.size(), 0.0)};
  if (!corrected) return out;
  using engine::CorrectionKind;
  const engine::SideRatios r =
      engine::ExactSurfaceRatios(p, ms.mesh, mach, gamma, incidence, ms.slope, CorrectionKind::kPressure);
  const engine::SideRatios d =
      engine::ExactSurfaceRatios(p, ms.mesh, mach, gamma, incidence, ms.slope, CorrectionKind::kPressureDerivative);
  if (detached && r.detached_angle_deg > 0) *detached = true;
  for (std::size_t i = 0; i < out.ratio.size(); ++i) {
    out.ratio[i] = 0.5 * (r.lower[i] + r.upper[i]);
    out.gain[i] =
        d.lower[i] * (ms.thickness_cp[i] + 0.5 * mean_lift[i]) + d.upper[i] * (ms.thickness_cp[i] - 0.5 * mean_lift[i]);
  }
  return out;
}

// A change's normal pressure: its linear lifting pressure and incidence through the linearization.
template <class T>
std::vector<T> Linearized(const Linearization& lin, const std::vector<T>& dcp, const std::vector<T>& incidence) {
  std::vector<T> out(dcp.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = lin.ratio[i] * dcp[i] + lin.gain[i] * incidence[i];
  return out;
}

// Complex loads of a complex normal pressure (its real and imaginary parts integrate alike).
struct ComplexLoads {
  std::complex<double> CN, CA, CY, Cm, Cn, Cl;
  std::vector<std::complex<double>> hinge;  // per surface
};
ComplexLoads IntegrateComplex(const SurfacePlane& p, const SurfaceSpec& s, const engine::LiftingSurfaceMesh& m,
                              const std::vector<std::complex<double>>& normal, const engine::LoadReference& ref) {
  std::vector<double> re(normal.size()), im(normal.size());
  for (std::size_t i = 0; i < normal.size(); ++i) re[i] = normal[i].real(), im[i] = normal[i].imag();
  const SurfaceLoads lr = Integrate(p, s, m, re, {}, ref), li = Integrate(p, s, m, im, {}, ref);
  const engine::BodyLoads &a = lr.total, &b = li.total;
  ComplexLoads out{{a.CN, b.CN}, {a.CA, b.CA}, {a.CY, b.CY}, {a.Cm, b.Cm}, {a.Cn, b.Cn}, {a.Cl, b.Cl}, {}};
  for (std::size_t c = 0; c < lr.hinge.size(); ++c) out.hinge.emplace_back(lr.hinge[c], li.hinge[c]);
  return out;
}

// A rigid field's generalized force Q_ij = ∫ ΔCp_j (h_i·n) dS / (q S_ref L_ref), from the loads
// about the pivot: the moment for rotations (pitch: Cm; yaw: Cn; roll: Cl, in their senses), the
// force for translations (plunge: CN; side: CY).
std::complex<double> GeneralizedForce(const std::string& name, const ComplexLoads& l) {
  if (name == "pitch") return l.Cm;
  if (name == "yaw") return l.Cn;
  if (name == "roll") return l.Cl;
  if (name == "side") return l.CY;
  return l.CN;  // plunge
}

// What every Mach number and case of the job shares.
struct SurfaceRun {
  const Job& job;
  const SurfaceSpec& s;
  SurfacePlane plane;
  engine::LoadReference ref;
  bool corrected;  // model = "unified": the exact surface pressures' correction
  double delta;    // deflection [rad]
  std::optional<engine::FlightCondition> flight;  // [flow]'s, for the skin friction
  std::vector<SurfaceMode> modes;                 // [motion] modes, in the job's order
  bool cruciform = false;                         // one wing of a cruciform (count = 4)
};

// Each surface quad's incidence along the plane's normal: the free stream's and its surface's
// deflection (its own normal is ±n).
std::vector<double> PanelIncidence(const SurfaceRun& run, const MachSolution& ms, double a_free, double a_deflection) {
  std::vector<double> out(ms.unit.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = a_free + OwnSign(SurfaceOf(ms.mesh.surface[i], run.s.count)) * a_deflection;
  return out;
}

// One (Mach, k) row: the layout and solutions (into ms, motions), the static derivatives and, with
// pitch and plunge, the dynamic ones at α = β = 0.
DerivativeRow SolveRow(const SurfaceRun& run, double mach, double k, MachSolution& ms,
                       std::vector<MotionSolution>& motions) {
  const Job& job = run.job;
  DerivativeRow d;
  d.mach = mach;
  d.k = k;
  d.choices.push_back({"lifting_surface_pressure", run.corrected ? "shock-expansion-ratio" : "linear",
                       run.corrected ? "model = \"unified\": each side's linear Cp times the exact plane surface's "
                                       "(oblique shock or Prandtl-Meyer) over linear theory's at its own turning "
                                       "angle (1 as the angle -> 0)"
                                     : "model = \"linear\": linear supersonic lifting-surface theory"});
  try {
    ms = SolveMach(run.plane, run.s, mach, run.cruciform);
    // Every derivative at α = β = 0, δ = 0: the correction's linearization there (ratio 1 and gain
    // 0 on a flat plate; a thick section's sides turn by its slopes).
    const std::vector<double> zero(ms.unit.size(), 0.0);
    const Linearization lin = Linearize(run.plane.planform, ms, zero, zero, run.corrected, mach, job.flow.gamma);
    // Per unit α (β) at α = β = 0: the plane's incidence V̂·n grows by (dV̂/dα)·n α.
    const engine::FlowDirection v0 = engine::FlowDirectionOf(0, 0);
    auto static_loads = [&](const Eigen::Vector3d& dv) {
      const std::vector<double> a(ms.unit.size(), dv.dot(run.plane.normal));
      std::vector<double> dcp(ms.unit.size());
      for (std::size_t i = 0; i < dcp.size(); ++i) dcp[i] = a[i] * ms.unit[i];
      return Integrate(run.plane, run.s, ms.mesh, Linearized(lin, dcp, a), {}, run.ref).total;
    };
    const engine::BodyLoads l = static_loads(v0.dv_alpha), lb = static_loads(v0.dv_beta);
    d.CN_alpha = l.CN;
    d.Cm_alpha = l.Cm;
    d.xcp = std::abs(l.CN) > 1e-12 ? run.ref.moment_center.x() / run.ref.length - l.Cm / l.CN : 0.0;
    d.sideslip = DerivativeRow::Sideslip{lb.CY, lb.Cn, lb.Cl};
    if (!job.Unsteady()) return d;
    const double k_eval = k > 0 ? k : engine::kQuasiSteadyK;
    motions = SolveMotions(run.plane, ms.mesh, job, run.modes, run.ref, k_eval);
    auto named = [&](const char* name) {
      return std::find_if(motions.begin(), motions.end(), [&](const MotionSolution& m) { return m.name == name; });
    };
    const auto pitch = named("pitch"), plunge = named("plunge"), yaw = named("yaw"), roll = named("roll");
    auto loads = [&](const MotionSolution& m) {
      return IntegrateComplex(run.plane, run.s, ms.mesh, Linearized(lin, m.dcp, m.incidence), run.ref);
    };
    const double rf = job.motion.rate_factor;
    if (pitch != motions.end() && plunge != motions.end()) {
      const ComplexLoads lp = loads(*pitch), lz = loads(*plunge);
      const engine::PitchPlungeDerivatives pd = engine::DerivativesFromPitchPlunge(lp.CN, lp.Cm, lz.CN, lz.Cm, k_eval);
      d.dynamic = DerivativeRow::Dynamic{k_eval,
                                         rf * pd.CNq_plus_CNalphadot,
                                         rf * pd.Cmq_plus_Cmalphadot,
                                         rf * pd.CN_alphadot,
                                         rf * pd.Cm_alphadot,
                                         rf * pd.CN_q,
                                         rf * pd.Cm_q};
    }
    auto damping = [&](const MotionSolution& m) {
      const ComplexLoads l = loads(m);
      const engine::RateDamping r = engine::RateDampingOf(l.CY, l.Cn, l.Cl, k_eval);
      return DerivativeRow::Damping{rf * r.CY, rf * r.Cn, rf * r.Cl};
    };
    if (yaw != motions.end()) d.yaw_damping = damping(*yaw);
    if (roll != motions.end()) d.roll_damping = damping(*roll);
    if (k == 0) motions.clear();  // the k -> 0 derivatives only, as for bodies
  } catch (const engine::Error& e) {
    d.status = "failed";
    d.message = fmt::format("{} ([[surface]] at {})", e.what(), run.s.location);
  }
  return d;
}

// The case's steady loads. Each side's linear Cp (thickness ± half the lifting pressure) is
// corrected by the exact plane surface's over linear theory's at the side's own turning angle into
// the stream (engine/lifting/surface_correction.h); beyond a shock's detachment linear theory
// stands, said so.
void SteadyLoads(const SurfaceRun& run, const MachSolution& ms, double mach, const std::vector<double>& incidence,
                 double a_free, double a_deflection, double alpha, double beta, double xcp_row, CaseResult& r) {
  std::vector<double> normal(ms.unit.size()), axial(ms.unit.size());
  engine::SideRatios ratios{std::vector<double>(normal.size(), 1.0), std::vector<double>(normal.size(), 1.0)};
  if (run.corrected) {
    ratios = engine::ExactSurfaceRatios(run.plane.planform, ms.mesh, mach, run.job.flow.gamma, incidence, ms.slope,
                                        engine::CorrectionKind::kPressure);
    if (ratios.detached_angle_deg > 0)
      r.message = fmt::format(
          "a surface turned {:.2f} deg into the stream (at M {:.3g} in the plane the correction takes) is beyond "
          "its shock's detachment: linear theory there, without the hypersonic correction",
          ratios.detached_angle_deg, ratios.detached_mach);
  }
  std::vector<double> cp_lower(normal.size()), cp_upper(normal.size());
  for (std::size_t i = 0; i < normal.size(); ++i) {
    const double lift = a_free * ms.unit[i] + a_deflection * ms.deflection[i];
    // A cruciform's other wing adds its thickness pressure to both sides, as linear theory has it.
    const double induced = ms.induced_cp.empty() ? 0.0 : ms.induced_cp[i];
    cp_lower[i] = ratios.lower[i] * (ms.thickness_cp[i] + 0.5 * lift) + induced;
    cp_upper[i] = ratios.upper[i] * (ms.thickness_cp[i] - 0.5 * lift) + induced;
    normal[i] = cp_lower[i] - cp_upper[i];
    axial[i] = (cp_lower[i] + cp_upper[i]) * ms.slope[i];
  }
  std::vector<double> friction;
  double ca_friction = 0;
  if (run.flight) {  // each side a plate from its leading edge, turned by h' ± a (lifting_surface_friction.h)
    engine::FlightCondition flight = *run.flight;
    if (flight.reynolds_per_mach > 0) flight.reynolds_number = flight.reynolds_per_mach * mach;
    if (!(flight.reynolds_number >= engine::kMinBoundaryLayerReynolds))
      throw engine::InputError("reynolds_number",
                               fmt::format("Reynolds number {:.4g} on the reference length at M {}: below {:g}, the "
                                           "boundary layer is not thin",
                                           flight.reynolds_number, mach, engine::kMinBoundaryLayerReynolds));
    std::vector<double> theta_lower(normal.size()), theta_upper(normal.size());
    for (std::size_t i = 0; i < normal.size(); ++i)
      theta_lower[i] = ms.slope[i] + incidence[i], theta_upper[i] = ms.slope[i] - incidence[i];
    const engine::SideFriction f =
        engine::LiftingSurfaceFriction(run.plane.planform, ms.mesh, cp_lower, cp_upper, theta_lower, theta_upper,
                                       flight, mach, run.job.flow.gamma, run.ref.length);
    friction.resize(normal.size());
    for (std::size_t i = 0; i < normal.size(); ++i) friction[i] = f.lower[i] + f.upper[i];
    const std::vector<double> none(normal.size(), 0.0);
    ca_friction = Integrate(run.plane, run.s, ms.mesh, none, {}, run.ref, friction).total.CA;
  }
  const SurfaceLoads loads = Integrate(run.plane, run.s, ms.mesh, normal, axial, run.ref, friction);
  engine::BodyLoads l = loads.total;
  engine::AddWindAxisLoads(l, alpha, beta);
  r.CN = l.CN, r.CA = l.CA, r.CY = l.CY, r.CL = l.CL, r.CD = l.CD;
  r.Cm = l.Cm, r.Cn = l.Cn, r.Cl = l.Cl;
  r.CA_friction = ca_friction;
  r.CA_pressure = l.CA - ca_friction;
  r.xcp = std::abs(l.CN) > 1e-9 ? run.ref.moment_center.x() / run.ref.length - l.Cm / l.CN : xcp_row;
  for (int c = 0; c < run.s.count; ++c) {
    const engine::BodyLoads& lc = loads.per_surface[c];
    r.components.push_back({run.plane.names[c], lc.CN, lc.CA, lc.CY, lc.Cm, lc.Cn, lc.Cl, loads.hinge[c]});
  }
}

// The motions about the case's mean state (the correction linearized there), and the generalized
// forces Q_ij over the motions (GeneralizedForce).
void MotionLoads(const SurfaceRun& run, const MachSolution& ms, const std::vector<MotionSolution>& motions, double mach,
                 const std::vector<double>& incidence, double a_free, double a_deflection, CaseResult& r) {
  engine::LoadReference about_pivot = run.ref;
  about_pivot.moment_center = {run.job.motion.pivot.value_or(run.ref.moment_center.x()), 0, 0};
  std::vector<ComplexLoads> at_pivot;
  bool detached = false;
  std::vector<double> mean_lift(ms.unit.size());
  for (std::size_t i = 0; i < mean_lift.size(); ++i)
    mean_lift[i] = a_free * ms.unit[i] + a_deflection * ms.deflection[i];
  const Linearization lin =
      Linearize(run.plane.planform, ms, incidence, mean_lift, run.corrected, mach, run.job.flow.gamma, &detached);
  std::vector<std::vector<std::complex<double>>> normal;  // each motion's normal pressure
  for (const MotionSolution& m : motions) {
    const std::vector<std::complex<double>>& cp = normal.emplace_back(Linearized(lin, m.dcp, m.incidence));
    const ComplexLoads l = IntegrateComplex(run.plane, run.s, ms.mesh, cp, run.ref);
    r.motions.push_back({m.name, l.CN, l.CA, l.CY, l.Cm, l.Cn, l.Cl, std::nullopt, {}});
    for (int c = 0; c < run.s.count; ++c) r.motions.back().component_Ch.emplace_back(run.plane.names[c], l.hinge[c]);
    at_pivot.push_back(IntegrateComplex(run.plane, run.s, ms.mesh, cp, about_pivot));
  }
  if (detached && r.message.empty())
    r.message = fmt::format(
        "a surface is turned beyond its shock's detachment at M {:g}: its motion pressures are linear theory's, "
        "without the hypersonic correction",
        mach);
  // A mode's row: ∫ ΔCp_j (h_i·n) dS / (S_ref L_ref) summed over the quads (a rigid field's is the
  // same sum, taken from the loads about the pivot).
  for (const MotionSolution& mi : motions) {
    r.gaf.emplace_back();
    for (std::size_t j = 0; j < motions.size(); ++j) {
      if (mi.rigid) {
        r.gaf.back().push_back(GeneralizedForce(mi.name, at_pivot[j]));
        continue;
      }
      std::complex<double> q = 0;
      for (std::size_t i = 0; i < mi.w.size(); ++i) q += normal[j][i] * (mi.w[i] * ms.mesh.surface[i].Area());
      r.gaf.back().push_back(q / (run.ref.area * run.ref.length));
    }
  }
}

// The cases of one planar table (one or two surfaces in one plane), on the job's reference.
RunResult RunPlane(const Job& job, const SurfaceSpec& s, const engine::LoadReference& ref, SurfacePlane plane,
                   bool cruciform = false) {
  SurfaceRun run{job,          s,  std::move(plane), ref, job.method.model == "unified", s.deflection_deg * kDeg,
                 std::nullopt, {}, cruciform};
  if (job.flow.flight.Viscous()) run.flight = FlightConditionOf(job.flow.flight);
  if (job.Unsteady())
    for (const ModeSpec& m : job.motion.modes)
      run.modes.push_back(
          {m.name, engine::PlaneModeSpline(
                       m.grids.empty() ? engine::ReadPointModeFile(m.file) : engine::ReadGridMode(m.file, m.grids),
                       run.plane.planform, run.plane.span_dir, run.plane.normal, s.name)});
  RunResult out;
  out.reference_area = ref.area;
  out.reference_length = ref.length;
  for (double mach : job.flow.mach) {
    for (double k : job.flow.k) {
      if (job.flow.AnglesOf(mach, k).empty()) continue;
      MachSolution ms;
      std::vector<MotionSolution> motions;
      const DerivativeRow d = SolveRow(run, mach, k, ms, motions);
      out.derivatives.push_back(d);
      for (const auto& [alpha_deg, beta_deg] : job.flow.AnglesOf(mach, k)) {
        CaseResult r = StartCase(mach, alpha_deg, beta_deg, k, d);
        if (r.status != "ok") {
          out.cases.push_back(r);
          continue;
        }
        const double a = alpha_deg * kDeg, b = beta_deg * kDeg;
        // Incidence along the plane's normal, and a deflection's: rotating a surface by δ about its
        // span turns its normal n to n cos δ + x̂ sin δ, so its own incidence is
        // (V̂·n) cos δ + V̂_x sin δ.
        const Eigen::Vector3d v = engine::FlowDirectionOf(a, b).v;
        const double a_free = v.dot(run.plane.normal) * std::cos(run.delta), a_deflection = v.x() * std::sin(run.delta);
        try {
          const std::vector<double> incidence = PanelIncidence(run, ms, a_free, a_deflection);
          SteadyLoads(run, ms, mach, incidence, a_free, a_deflection, a, b, d.xcp, r);
          if (!motions.empty()) MotionLoads(run, ms, motions, mach, incidence, a_free, a_deflection, r);
          if (r.message.empty() && std::abs(a_free) + std::abs(a_deflection) > std::sin(15 * kDeg))
            r.message = "incidence beyond 15 deg: thin-surface theory without leading-edge separation";
          // The wind along the span skews the planform against it; the Mach cones follow x here.
          const double skew = v.dot(run.plane.span_dir);
          if (std::abs(skew) > 1e-9 && std::abs(a_free) + std::abs(a_deflection) > 1e-12)
            r.message += fmt::format(
                "{}the wind along the span ({:.2f} deg) skews the planform against it, which is not modelled (the "
                "Mach cones follow the body axis): the rolling moment of a swept surface in sideslip, of the order "
                "of the incidence times the skew, is missing",
                r.message.empty() ? "" : "; ", std::asin(std::min(std::abs(skew), 1.0)) / kDeg);
        } catch (const engine::Error& e) {
          r.status = "failed";
          r.message = e.what();
        }
        out.cases.push_back(r);
      }
    }
  }
  return out;
}

// The two planes' messages, each said once and named by its fins where they differ.
std::string JoinMessages(const std::string& a, const std::string& b, const std::string& name) {
  if (a == b) return a;
  std::string out = a.empty() ? "" : fmt::format("{0}_1 and {0}_3: {1}", name, a);
  if (!b.empty()) out += fmt::format("{0}{1}_2 and {1}_4: {2}", out.empty() ? "" : "; ", name, b);
  return out;
}

// x_cp from the loads about the moment centre, or `fallback` where there is no normal force.
double CentreOfPressure(const engine::LoadReference& ref, double CN, double Cm, double fallback) {
  return std::abs(CN) > 1e-9 ? ref.moment_center.x() / ref.length - Cm / CN : fallback;
}

// A cruciform's loads from its two perpendicular planar wings, solved apart (docs/lifting-surfaces.md,
// "Cruciform"): every load, motion and generalized force is their sum; the components interleave
// as the fins lie in roll (name_1 and name_3 in the first plane, name_2 and name_4 in the second).
RunResult CruciformOf(RunResult a, const RunResult& b, const engine::LoadReference& ref, const std::string& name) {
  auto interleave = [](auto& x, const auto& y) {
    auto out = x;
    out.clear();
    for (std::size_t i = 0; i < x.size(); ++i) out.push_back(x[i]), out.push_back(y[i]);
    x = std::move(out);
  };
  for (std::size_t i = 0; i < a.derivatives.size(); ++i) {
    DerivativeRow& x = a.derivatives[i];
    const DerivativeRow& y = b.derivatives[i];
    if (y.status != "ok") x.status = y.status;
    x.message = JoinMessages(x.message, y.message, name);
    x.CN_alpha += y.CN_alpha, x.Cm_alpha += y.Cm_alpha;
    x.xcp = CentreOfPressure(ref, x.CN_alpha, x.Cm_alpha, x.xcp);
    if (x.sideslip && y.sideslip)
      x.sideslip->CY_beta += y.sideslip->CY_beta, x.sideslip->Cn_beta += y.sideslip->Cn_beta,
          x.sideslip->Cl_beta += y.sideslip->Cl_beta;
    if (x.dynamic && y.dynamic) {
      auto& d = *x.dynamic;
      const auto& e = *y.dynamic;
      d.CNq_plus_CNalphadot += e.CNq_plus_CNalphadot, d.Cmq_plus_Cmalphadot += e.Cmq_plus_Cmalphadot;
      d.CN_alphadot += e.CN_alphadot, d.Cm_alphadot += e.Cm_alphadot, d.CN_q += e.CN_q, d.Cm_q += e.Cm_q;
    }
    if (x.yaw_damping && y.yaw_damping)
      x.yaw_damping->CY += y.yaw_damping->CY, x.yaw_damping->Cn += y.yaw_damping->Cn,
          x.yaw_damping->Cl += y.yaw_damping->Cl;
  }
  for (std::size_t i = 0; i < a.cases.size(); ++i) {
    CaseResult& x = a.cases[i];
    const CaseResult& y = b.cases[i];
    if (y.status != "ok") x.status = y.status;
    x.message = JoinMessages(x.message, y.message, name);
    x.CN += y.CN, x.CA += y.CA, x.CY += y.CY, x.CL += y.CL, x.CD += y.CD;
    x.Cm += y.Cm, x.Cn += y.Cn, x.Cl += y.Cl;
    x.CA_pressure += y.CA_pressure, x.CA_friction += y.CA_friction, x.CA_base += y.CA_base;
    x.xcp = CentreOfPressure(ref, x.CN, x.Cm, x.xcp);
    if (x.components.size() == y.components.size()) interleave(x.components, y.components);
    for (std::size_t m = 0; m < x.motions.size() && m < y.motions.size(); ++m) {
      auto& u = x.motions[m];
      const auto& v = y.motions[m];
      u.CN += v.CN, u.CA += v.CA, u.CY += v.CY, u.Cm += v.Cm, u.Cn += v.Cn, u.Cl += v.Cl;
      if (u.component_Ch.size() == v.component_Ch.size()) interleave(u.component_Ch, v.component_Ch);
    }
    for (std::size_t r = 0; r < x.gaf.size() && r < y.gaf.size(); ++r)
      for (std::size_t c = 0; c < x.gaf[r].size() && c < y.gaf[r].size(); ++c) x.gaf[r][c] += y.gaf[r][c];
  }
  AddWarnings(a, b.warnings);
  return a;
}

}  // namespace

RunResult RunSurfaceJob(const Job& job) {
  if (job.body.kind != "none" || job.surfaces.size() != 1)
    throw JobError(
        fmt::format("{}: isolated lifting surfaces need [body] kind = \"none\" and one [[surface]] table", job.path));
  const SurfaceSpec& s = job.surfaces.front();
  engine::LoadReference ref;
  ref.area = job.reference.area.value_or(s.count * s.Area());
  ref.length = job.reference.length.value_or(s.MeanAerodynamicChord());
  ref.moment_center = {job.reference.moment_center[0], job.reference.moment_center[1], job.reference.moment_center[2]};
  if (s.count != 4) return RunPlane(job, s, ref, MakePlane(s));
  // A cruciform: two planar wings, the second turned 90 deg in roll (job.cpp admits only what
  // leaves their lifting flows uncoupled: fins meeting at the axis, no deflection, no roll, no
  // modes); their thickness waves cross (MachSolution::induced_cp).
  SurfaceSpec first = s, second = s;
  first.count = second.count = 2;
  second.roll_deg = s.roll_deg + 90;
  SurfacePlane p1 = MakePlane(first), p2 = MakePlane(second);
  p1.names = {s.name + "_1", s.name + "_3"};
  p2.names = {s.name + "_2", s.name + "_4"};
  return CruciformOf(RunPlane(job, first, ref, std::move(p1), true), RunPlane(job, second, ref, std::move(p2), true),
                     ref, s.name);
}

}  // namespace hypan::batch
