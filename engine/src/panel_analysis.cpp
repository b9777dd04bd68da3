#include "hypan/engine/panel_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "hypan/engine/core/errors.h"
#include "hypan/engine/gas/taylor_maccoll.h"
#include "hypan/engine/viscous/base_pressure.h"
#include "hypan/engine/viscous/displacement_body.h"
#include "hypan/kernels/pressure_rules.h"

namespace hypan::engine {
namespace {

// M∞ sin σ of the measured normal force the panel pressures at incidence are validated against
// (TN D-4014 at M 4.63 and 20.91 deg, 4.63 sin 20.91° = 1.652, docs/validation/crossflow.md); beyond
// it a case says so.
constexpr double kValidatedCrossflowMach = 1.66;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The solution marches along the compressibility axis: its Mach cones bound the flow's domain of
// dependence only while the stream's own Mach cone lies downstream of the axis' normal plane,
// M cos(theta) > 1 for a stream theta off the axis (a body near broadside, an axis across the stream).
void RequireSupersonicAlongAxis(const FlowDirection& in_axes, double mach) {
  const double along = mach * in_axes.v.x() / in_axes.v.norm();
  if (!(along > 1))
    throw CaseError(
        fmt::format("the free stream is not supersonic along the compressibility axis: M cos(theta) = {:.4g} "
                    "at theta = {:.4g} deg between them, so the Mach cones along that axis do not bound "
                    "its domain of dependence (docs/steady-linear.md, \"Compressibility axis\")",
                    along, std::acos(std::clamp(in_axes.v.x() / in_axes.v.norm(), -1.0, 1.0)) / kDeg));
}

std::complex<double> ComplexOf(const ComplexBodyLoads& l, double BodyLoads::*f) { return {l.re.*f, l.im.*f}; }

struct ComplexTraction {
  std::vector<Eigen::Vector3d> re, im;  // τ_w/q∞ along the surface per unit generalized coordinate
};

// Quasi-steady skin friction of a motion (the layer follows it): the change of the wall shear per
// unit generalized coordinate about the mean flow `mean`, from the motion's pressure `cp` and the
// change of each panel's relative flow, -ω × v - i k ĥ (ω = ½ Σ_c ê_c × ∂_c h the surface's local
// rotation, v the mean free-stream direction), by central differences of the steady friction. In
// body axes, like the pressure's motion loads: the shear's own rotation with the surface is not
// counted, as the pressure's Cp δn is not.
ComplexTraction MotionTraction(const PanelAnalysis& an, const FlightCondition& flight, double mach,
                               double edge_total_pressure, const SteadySurfaceFlow& mean,
                               std::span<const std::complex<double>> cp, const MotionField& motion, double k) {
  const Panels& p = an.body();
  const Eigen::Vector3d v = FlowDirectionOf(mean.alpha, mean.beta).v;
  const std::vector<bool> wetted = ForebodyComponents(p, false);
  constexpr double h = 1e-4;  // friction is smooth in Cp and direction: O(h²) ~ 1e-8 relative
  ComplexTraction out;
  for (const bool imaginary : {false, true}) {
    std::vector<double> up(mean.cp), down(mean.cp);
    std::vector<Eigen::Vector3d> flow_up(p.count), flow_down(p.count);
    for (std::size_t i = 0; i < p.count; ++i) {
      const double dcp = imaginary ? cp[i].imag() : cp[i].real();
      up[i] += h * dcp, down[i] -= h * dcp;
      Eigen::Vector3d curl = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c) curl += Eigen::Vector3d::Unit(c).cross(motion.dh[c][i]);
      const Eigen::Vector3d dv =
          imaginary ? Eigen::Vector3d(-k * motion.h_hat[i]) : Eigen::Vector3d(-0.5 * curl.cross(v));
      flow_up[i] = v + h * dv, flow_down[i] = v - h * dv;
    }
    const double gamma = an.spec().steady.gamma, length = an.reference().length;
    const SurfaceFriction fu = ComputeSurfaceFriction(p, up, an.running_lengths(), flight, mach, gamma,
                                                      edge_total_pressure, v, wetted, length, flow_up);
    const SurfaceFriction fd = ComputeSurfaceFriction(p, down, an.running_lengths(), flight, mach, gamma,
                                                      edge_total_pressure, v, wetted, length, flow_down);
    std::vector<Eigen::Vector3d>& d = imaginary ? out.im : out.re;
    d.resize(p.count);
    for (std::size_t i = 0; i < p.count; ++i) d[i] = (fu.traction[i] - fd.traction[i]) / (2 * h);
  }
  return out;
}

void AddTractionLoads(ComplexBodyLoads& l, const ComplexTraction& t, const PanelAnalysis& an) {
  AddLoads(l.re, IntegrateTractionLoads(an.body(), t.re, an.reference(), an.included_components()));
  AddLoads(l.im, IntegrateTractionLoads(an.body(), t.im, an.reference(), an.included_components()));
}

}  // namespace

PanelAnalysis::PanelAnalysis(const Panels& body, const LoadReference& reference, AnalysisSpec spec,
                             std::vector<MotionField> motions)
    : body_(&body), reference_(reference), spec_(std::move(spec)), motions_(std::move(motions)) {
  rotated_ = !spec_.axes.isIdentity(0);
  if (rotated_) axis_panels_ = RotatedPanels(body, spec_.axes);
  base_ = body.ComponentIndex("base");
  include_ = ForebodyComponents(body, spec_.base != AnalysisSpec::Base::kNone && base_ >= 0);
  if (spec_.flight) lengths_ = SurfaceRunningLengths(body);
  if (spec_.crossflow != AnalysisSpec::Crossflow::kNone)
    crossflow_body_ = MeasureCrossflowBody(body, ForebodyComponents(body, false));
  if (spec_.hinged_component >= static_cast<int>(body.component_names.size()))
    throw InputError("hinge",
                     fmt::format("hinged component {} of {}", spec_.hinged_component, body.component_names.size()));
}

MachPoint PanelAnalysis::At(double mach) const { return MachPoint(*this, mach); }

int PanelAnalysis::MotionIndex(const std::string& name) const {
  for (std::size_t i = 0; i < motions_.size(); ++i)
    if (motions_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string PanelAnalysis::WindAxisWarning(const std::vector<double>& machs) const {
  double tan_max = 0;
  for (std::size_t i = 0; i < body_->count; ++i) {
    const double nx = -body_->normal[0][i];  // sin δ of a panel facing the stream
    if (nx > 0 && nx < 1) tan_max = std::max(tan_max, nx / std::sqrt(1 - nx * nx));
  }
  const double mach = machs.empty() ? 0 : *std::max_element(machs.begin(), machs.end());
  return fmt::format(
      "compressibility_axis = \"wind\": each case is linearised about its own stream, off the body's "
      "axis; CN_alpha then changes at first order in alpha by terms of order (beta tan delta)^2 (here "
      "{:.2f} at M {}), and the unified model's local cones become tangent cones to the stream. The "
      "default axis follows the body (docs/steady-linear.md, \"Compressibility axis\")",
      std::sqrt(std::max(mach * mach - 1, 0.0)) * tan_max, mach);
}

MachPoint::MachPoint(const PanelAnalysis& analysis, double mach)
    : analysis_(&analysis), mach_(mach), unified_options_(analysis.spec().unified) {
  const AnalysisSpec& spec = analysis.spec();
  const Panels& panels = analysis.model_panels();
  base_options_ = spec.steady;
  // The blunt-face (Newtonian) panels at this Mach number: the base options of every model here.
  const BluntFaceModel blunt = spec.blunt_faces;
  const std::vector<char> body_active = ActiveFlags(panels, base_options_.passive_components);
  newtonian_ = BluntFacePanels(panels, body_active, mach, base_options_.gamma, blunt);
  const auto faces = std::count(newtonian_.begin(), newtonian_.end(), 1);
  SphericalCap cap;
  if (faces > 0 && spec.newtonian_cap) cap = ExtendOverSphericalCap(panels, body_active, newtonian_);
  const auto count = faces + static_cast<std::ptrdiff_t>(cap.added);
  if (count == 0) newtonian_.clear();
  base_options_.newtonian = newtonian_;
  // The lee of a blunt body (and any panel facing downstream beyond the Mach angle) in the same
  // model's shadow, Cp = 0, instead of failing the case.
  base_options_.newtonian_shadow = blunt != BluntFaceModel::kNone;
  if (base_options_.newtonian_shadow) base_options_.newtonian_cp_max = NewtonianCpMax(blunt, mach, base_options_.gamma);
  if (count > 0) {
    choices_.push_back({"blunt_faces", BluntFaceModelName(blunt),
                        fmt::format("{} panels face the stream beyond the cone detachment half-angle {:.1f} deg at "
                                    "M = {}: Newtonian, Cp_max = {:.4f}",
                                    faces, DetachmentAtMach(mach, base_options_.gamma).half_angle / kDeg, mach,
                                    base_options_.newtonian_cp_max)});
    if (cap.added > 0)
      choices_.back().reason += fmt::format(
          "; {} more panels on the spherical cap they lie on (radius {:.6g}, centre x = {:.6g}) down to its end: "
          "Newtonian too (spherical_cap = \"newtonian\")",
          cap.added, cap.radius, cap.centre.x());
  }
  if (spec.flight) {
    const FlightCondition& f = *spec.flight;
    const double re = f.reynolds_per_mach > 0 ? f.reynolds_per_mach * mach : f.reynolds_number;
    if (!(re >= kMinBoundaryLayerReynolds))
      throw CaseError(
          fmt::format("Reynolds number {:.4g} on the reference length at M = {}: below {:g}, the boundary "
                      "layer is not thin (rarefied or creeping flow) and its theory does not apply",
                      re, mach, kMinBoundaryLayerReynolds));
    choices_.push_back({"reynolds_number",
                        fmt::format("{:.6g}", f.reynolds_per_mach > 0 ? f.reynolds_per_mach * mach : f.reynolds_number),
                        fmt::format("on the reference length; T = {:.6g} K, T_wall/T_aw = {:.6g}, {}", f.temperature_k,
                                    f.wall_temperature_ratio,
                                    f.transition == FlightCondition::Transition::kTurbulent ? "turbulent"
                                    : f.transition == FlightCondition::Transition::kLaminar
                                        ? "laminar"
                                        : fmt::format("laminar below Re_s = {:.6g}", f.transition_reynolds))});
    double nose = 0;
    edge_total_pressure_ = SurfaceTotalPressureRatio(panels, body_active, mach, base_options_.gamma, faces > 0, &nose);
    choices_.push_back(
        {"edge_total_pressure", fmt::format("{:.6g}", edge_total_pressure_),
         faces > 0 ? std::string("the surface streamlines crossed the normal shock ahead of the blunt faces")
         : nose > 0
             ? fmt::format("the surface streamlines crossed the shock of the {:.2f} deg cone tangent at the apex",
                           nose / kDeg)
             : std::string("no panel at the apex turns the flow: isentropic")});
  }
  if (spec.crossflow != AnalysisSpec::Crossflow::kNone) {
    const CrossflowBody& x = analysis.crossflow_body_;
    choices_.push_back({"crossflow", "jorgensen",
                        fmt::format("Jorgensen's viscous crossflow eta C_dn (A_p/A_ref) sin^2(incidence) added to the "
                                    "steady loads, for a body of fineness {:.4g} (length {:.6g}, diameter {:.6g}); "
                                    "none at first order in alpha (docs/viscous.md)",
                                    x.fineness(), x.length, x.diameter)});
    if (!(x.fineness() >= 2 && x.fineness() <= 40))
      choices_.back().reason += "; outside the fineness 2-40 of Jorgensen's length factor, held at its end value";
  }
  if (spec.base == AnalysisSpec::Base::kValue) base_cp_ = spec.base_cp;
  if (spec.base == AnalysisSpec::Base::kVacuum) base_cp_ = kernels::VacuumCp(mach, base_options_.gamma);
  if (spec.base == AnalysisSpec::Base::kCorrelation && analysis.base_ >= 0) {
    const BasePressureEstimate b = CorrelatedBasePressure(mach, base_options_.gamma);
    base_cp_ = b.cp;
    choices_.push_back(
        {"base_cp", fmt::format("{:.6g}", b.cp),
         b.vacuum_bound
             ? fmt::format("Fleeman's base drag 0.25/M would put the base below vacuum above M = 8/gamma = {:.3g}: the "
                           "vacuum limit, an upper bound on the base drag (docs/viscous.md)",
                           8 / base_options_.gamma)
             : std::string("Fleeman's power-off base drag 0.25/M (turbulent, small incidence; docs/viscous.md)")});
    if (spec.flight && spec.flight->transition == FlightCondition::Transition::kLaminar)
      choices_.back().reason += "; a turbulent correlation: a laminar base flow is not modelled";
  }
  // With a displacement body the body's own model only gives the zero-incidence layer: no rate term.
  const bool displaced = spec.flight && spec.displacement == AnalysisSpec::Displacement::kEffectiveBody;
  RequireSupersonicAlongAxis(FlowDirectionOf(0, 0).In(spec.axes), mach);
  std::vector<AutomaticChoice> model_choices = BuildModel(panels, spec.harmonic && !displaced);
  f0_ = model_->SolveDirection(FlowDirectionOf(0, 0).In(spec.axes), 0, 0);
  if (displaced) {
    DisplaceBody();
    model_choices = BuildModel(displaced_model_ ? *displaced_model_ : *displaced_body_, spec.harmonic);
    f0_ = model_->SolveDirection(FlowDirectionOf(0, 0).In(spec.axes), 0, 0);
  }
  choices_.insert(choices_.end(), model_choices.begin(), model_choices.end());
  if (const std::size_t shadow = model_->statistics().shadow_panels; shadow > 0) {
    newtonian_ = model_->options().newtonian;  // the blunt faces and the shadow
    const std::string text = fmt::format(
        "{} panels face downstream beyond the Mach angle at their Mach number: Newtonian shadow (Cp = 0 while "
        "they face away from the stream)",
        shadow);
    const auto it =
        std::find_if(choices_.begin(), choices_.end(), [](const AutomaticChoice& c) { return c.key == "blunt_faces"; });
    if (it != choices_.end())
      it->reason += "; " + text;
    else
      choices_.push_back({"blunt_faces", BluntFaceModelName(blunt), text});
    // Said with the row: the shadow stands in for a lee the method cannot hold (docs/blunt-bodies.md).
    warning_ += fmt::format(
        "{}{} panels in the Newtonian shadow (Cp = 0): the lee's separated flow is not modelled, so the drag of a "
        "rounded aft end is approximate",
        warning_.empty() ? "" : "; ", shadow);
  }
  if (spec.base == AnalysisSpec::Base::kValue && analysis.base_ >= 0 &&
      base_cp_ < kernels::VacuumCp(mach, base_options_.gamma))
    warning_ += fmt::format(
        "{}base_pressure Cp = {} is below the vacuum limit {:.5f} at M = {}: no base pressure "
        "is that low",
        warning_.empty() ? "" : "; ", base_cp_, kernels::VacuumCp(mach, base_options_.gamma), mach);
  const LoadReference& ref = analysis.reference();
  // The loads' derivative along α (along_alpha) or β per radian at zero incidence.
  auto derivative = [&](bool along_alpha) {
    const std::vector<double>& dcp = along_alpha ? f0_.cp_alpha : f0_.cp_beta;
    BodyLoads l = IntegrateLoads(analysis.body(), dcp, ref, analysis.included_components());
    auto add = [&](const BodyLoads& up, const BodyLoads& down, double h, bool replace) {
      for (double BodyLoads::*c : {&BodyLoads::CN, &BodyLoads::Cm, &BodyLoads::CY, &BodyLoads::Cn, &BodyLoads::Cl})
        l.*c = (replace ? 0.0 : l.*c) + (up.*c - down.*c) / (2 * h);
    };
    const double a = along_alpha ? 1.0 : 0.0, b = 1.0 - a;
    if (spec.wind_axes) {  // the axes turn with α: the derivative of the wind-axis solutions themselves
      const double h = kWindDerivativeStep;
      // Without the crossflow, whose first-order part is zero (a difference would leave O(h) of it).
      auto attached = [&](double sign) {
        SteadyCase c = SolveInWindAxes(sign * a * h, sign * b * h, false);
        if (c.crossflow)
          for (double BodyLoads::*f : {&BodyLoads::CN, &BodyLoads::Cm, &BodyLoads::CY, &BodyLoads::Cn, &BodyLoads::Cl})
            c.loads.*f -= (*c.crossflow).*f;
        return c.loads;
      };
      add(attached(1), attached(-1), h, true);
    }
    if (spec.flight) {  // the friction's part, by a central difference (it costs one pass over the panels)
      const double h = 1e-4;
      std::vector<double> up(f0_.cp), down(f0_.cp);
      for (std::size_t i = 0; i < up.size(); ++i) up[i] += h * dcp[i], down[i] -= h * dcp[i];
      const Panels& body = analysis.body();
      const auto& inc = analysis.included_components();
      add(IntegrateTractionLoads(body, Friction(up, a * h, b * h).traction, ref, inc),
          IntegrateTractionLoads(body, Friction(down, -a * h, -b * h).traction, ref, inc), h, false);
    }
    return l;
  };
  const BodyLoads la = derivative(true);
  CN_alpha_ = la.CN;
  Cm_alpha_ = la.Cm;
  xcp_ = CentreOfPressure(ref, la.CN, la.CA, la.Cm, std::numeric_limits<double>::quiet_NaN());
  if (!analysis.body().mirror_y) {  // a half body holds no antisymmetric flow
    try {
      const BodyLoads lb = derivative(false);
      sideslip_ = SideslipDerivatives{lb.CY, lb.Cn, lb.Cl};
    } catch (const CaseError& e) {  // a wind-axis model turned by β the body cannot take: no row entry
      warning_ += fmt::format("{}no sideslip derivatives: {}", warning_.empty() ? "" : "; ", e.what());
    }
  }
}

std::vector<AutomaticChoice> MachPoint::BuildModel(const Panels& panels, bool with_rates) {
  const AnalysisSpec& spec = analysis_->spec();
  std::vector<AutomaticChoice> choices;
  unsteady_options_ = spec.unsteady;
  double solve_mach = mach_;
  SteadyLinearOptions options = base_options_;
  if (spec.model == PanelModelKind::kUnified) {
    const std::vector<char> active = ActiveFlags(panels, base_options_);
    unified_options_ = spec.unified;
    if (spec.choose_steady_euler) {
      AutomaticChoice c = ChooseSteadyEuler(SimilarityParameter(panels, active, mach_));
      unified_options_.shock_expansion = c.value == "shock-expansion";
      choices.push_back(std::move(c));
    }
    if (spec.choose_influence_mach && unified_options_.local) {
      AutomaticChoice c = ChooseInfluenceMach(AdmissibleMach(panels, active), mach_);
      unified_options_.receiver_mach = c.value == "receiver";
      choices.push_back(std::move(c));
    }
    unified_ = PrepareUnified(panels, mach_, analysis_->reference().length, base_options_, spec.unsteady,
                              unified_options_, with_rates);
    solve_mach = unified_->equivalent.mach;
    options = unified_->steady;
    unsteady_options_ = unified_->unsteady;
    warning_ = unified_->warning;
  }
  model_ = std::make_unique<SteadyLinearModel>(panels, solve_mach, options);
  return choices;
}

void MachPoint::DisplaceBody() {
  const PanelAnalysis& an = *analysis_;
  // A panel at the vacuum limit has no edge pressure for a boundary layer to grow in.
  if (f0_.vacuum_panels > 0)
    throw CaseError(
        fmt::format("displacement = \"effective-body\": {} panels are at the vacuum limit at zero "
                    "incidence, where a boundary layer's thickness is not defined; use displacement = "
                    "\"none\" at M = {}",
                    f0_.vacuum_panels, mach_));
  const std::vector<bool> wetted = ForebodyComponents(an.body(), false);
  const std::vector<double> delta =
      VertexDisplacementThickness(an.body(), f0_.cp, an.lengths_, Flight(), mach_, an.spec().steady.gamma,
                                  edge_total_pressure_, wetted, an.reference().length);
  DisplacementBodyResult d = DisplacementBody(an.body(), delta, wetted);
  if (!(d.max_shift < d.max_radius))
    throw CaseError(
        fmt::format("displacement = \"effective-body\": the displacement thickness reaches {:.4g}, more "
                    "than the body's largest radius {:.4g}: the boundary layer is not thin at M = {} and "
                    "this Reynolds number",
                    d.max_shift, d.max_radius, mach_));
  displaced_body_ = std::make_unique<const Panels>(std::move(d.panels));
  if (an.rotated_) displaced_model_ = std::make_unique<const Panels>(RotatedPanels(*displaced_body_, an.spec().axes));
  choices_.push_back({"displacement", "effective-body",
                      fmt::format("the pressures are those of the panels moved out by the zero-incidence boundary "
                                  "layer's displacement thickness, up to {:.4g} ({:.3g} % of the largest radius; "
                                  "docs/viscous.md)",
                                  d.max_shift, 100 * d.max_shift / d.max_radius)});
}

void MachPoint::Finish(const SteadyLinearModel& m, const Eigen::Matrix3d& axes, double a, double b, bool with_fields,
                       SteadyCase& c) const {
  const PanelAnalysis& an = *analysis_;
  const AnalysisSpec& spec = an.spec();
  const Panels& panels = an.body();
  const double vacuum_cp = kernels::VacuumCp(mach_, spec.steady.gamma);
  if (spec.base != AnalysisSpec::Base::kNone && an.base_ >= 0)
    for (std::size_t i = 0; i < panels.count; ++i)
      if (panels.component[i] == an.base_) c.flow.cp[i] = base_cp_;
  HoldAtStagnation(a, b, c);
  if (with_fields) c.fields = ComputePanelFields(m, c.flow, c.flow.cp, panels, axes, mach_, an.reference().area);
  c.loads = IntegrateLoads(panels, c.flow.cp, an.reference(), an.included_components());
  AddWindAxisLoads(c.loads, a, b);
  if (spec.hinged_component >= 0)
    c.Ch = HingeMoment(panels, c.flow.cp, spec.hinged_component, spec.hinge, an.reference());
  c.components = IntegrateComponentLoads(panels, c.flow.cp, an.reference());
  if (an.base_ >= 0 && an.included_components()[static_cast<std::size_t>(an.base_)])
    c.CA_base = c.components[static_cast<std::size_t>(an.base_)].CA;
  if (spec.flight) {
    SurfaceFriction f = Friction(c.flow.cp, a, b);
    if (f.unreached > 0)
      c.notes.push_back(
          fmt::format("{} wetted panels are not connected to the body's upstream points over the "
                      "mesh: no skin friction on them (a separate piece of the mesh?)",
                      f.unreached));
    BodyLoads fl = IntegrateTractionLoads(panels, f.traction, an.reference(), an.included_components());
    AddWindAxisLoads(fl, a, b);
    AddLoads(c.loads, fl);
    const std::vector<BodyLoads> fc = IntegrateComponentTractionLoads(panels, f.traction, an.reference());
    for (std::size_t k = 0; k < fc.size(); ++k) AddLoads(c.components[k], fc[k]);
    if (spec.hinged_component >= 0)
      *c.Ch += TractionHingeMoment(panels, f.traction, spec.hinged_component, spec.hinge, an.reference());
    c.friction = fl;
    if (with_fields) c.wall_shear = std::move(f);
  }
  if (spec.crossflow != AnalysisSpec::Crossflow::kNone) AddCrossflow(a, b, c);
  if (c.flow.vacuum_panels)
    c.notes.push_back(fmt::format("{} panels at the vacuum limit Cp = {:.4f}", c.flow.vacuum_panels, vacuum_cp));
  if (const Eigen::Vector3d v = FlowDirectionOf(a, b).v; mach_ * std::hypot(v.y(), v.z()) > kValidatedCrossflowMach)
    c.notes.push_back(fmt::format(
        "M sin(incidence) = {:.3g}, beyond the {} to which the panel pressures at incidence are validated: their "
        "normal force grows with Mach number where a hypersonic flow's does not (docs/reliability.md, \"Large "
        "incidence at high Mach numbers\")",
        mach_ * std::hypot(v.y(), v.z()), kValidatedCrossflowMach));
}

void MachPoint::HoldAtStagnation(double a, double b, SteadyCase& c) const {
  const PanelAnalysis& an = *analysis_;
  const double limit = NewtonianCpMax(BluntFaceModel::kModifiedNewtonian, mach_, an.spec().steady.gamma);
  std::size_t above = 0;
  double highest = limit;
  std::vector<double>& cp = c.flow.cp;
  for (std::size_t i = 0; i < cp.size(); ++i) {
    if ((!newtonian_.empty() && newtonian_[i]) || an.body().component[i] == an.base_) continue;  // set, not solved
    if (cp[i] > limit) ++above, highest = std::max(highest, cp[i]), cp[i] = limit;
  }
  if (above == 0) return;
  const Eigen::Vector3d v = FlowDirectionOf(a, b).v;
  c.notes.push_back(fmt::format(
      "{} panels above the stagnation pressure behind a normal shock, which no steady flow passes (up to Cp = {:.4g}), "
      "held at it, Cp = {:.4f}: the panel pressures are beyond their range there (M sin(incidence) = {:.3g}; "
      "docs/reliability.md)",
      above, highest, limit, mach_ * std::hypot(v.y(), v.z())));
}

void MachPoint::AddCrossflow(double a, double b, SteadyCase& c) const {
  const PanelAnalysis& an = *analysis_;
  const Panels& panels = an.body();
  const ViscousCrossflow x = ComputeViscousCrossflow(panels, FlowDirectionOf(a, b).v, mach_, an.crossflow_body_,
                                                     ForebodyComponents(panels, false));
  BodyLoads l = IntegrateTractionLoads(panels, x.traction, an.reference(), an.included_components());
  AddWindAxisLoads(l, a, b);
  AddLoads(c.loads, l);
  const std::vector<BodyLoads> per = IntegrateComponentTractionLoads(panels, x.traction, an.reference());
  for (std::size_t k = 0; k < per.size(); ++k) AddLoads(c.components[k], per[k]);
  if (an.spec().hinged_component >= 0)
    *c.Ch += TractionHingeMoment(panels, x.traction, an.spec().hinged_component, an.spec().hinge, an.reference());
  c.crossflow = l;
  // Where the crossflow analogy is stretched (docs/viscous.md, "Viscous crossflow").
  if (x.incidence > kCrossflowValidatedIncidence)
    c.notes.push_back(
        fmt::format("viscous crossflow at {:.1f} deg incidence: beyond the {:.0f} deg to which it is "
                    "validated here, where the lee vortices may turn asymmetric",
                    x.incidence / kDeg, kCrossflowValidatedIncidence / kDeg));
  if (an.spec().model == PanelModelKind::kUnified && mach_ > kCrossflowOverlapMach &&
      x.incidence > kCrossflowOverlapIncidence)
    c.notes.push_back(fmt::format(
        "viscous crossflow at M = {} and {:.1f} deg: the panel method's own windward compression grows with incidence "
        "here and overlaps the crossflow drag, so their sum overstates CN (against measurements at M 3.96 and 4.63 "
        "beyond 12 deg, up to 27 % high: docs/validation/crossflow.md)",
        mach_, x.incidence / kDeg));
  if (an.spec().flight && x.crossflow_mach < 0.4) {
    const double re =
        Flight().reynolds_number * an.crossflow_body_.diameter / an.reference().length * std::sin(x.incidence);
    if (re > kCriticalCrossflowReynolds)
      c.notes.push_back(fmt::format(
          "viscous crossflow: the crossflow Reynolds number on the diameter, {:.3g}, is above a cylinder's critical "
          "{:.0e} at crossflow Mach {:.2f}, where its drag falls below the subcritical C_dn used: the crossflow force "
          "is an upper bound",
          re, kCriticalCrossflowReynolds, x.crossflow_mach));
  }
}

FlightCondition MachPoint::Flight() const {
  FlightCondition flight = *analysis_->spec().flight;
  if (flight.reynolds_per_mach > 0) flight.reynolds_number = flight.reynolds_per_mach * mach_;
  return flight;
}

SurfaceFriction MachPoint::Friction(std::span<const double> cp, double a, double b) const {
  const PanelAnalysis& an = *analysis_;
  const Panels& panels = an.body();
  return ComputeSurfaceFriction(panels, cp, an.lengths_, Flight(), mach_, an.spec().steady.gamma, edge_total_pressure_,
                                FlowDirectionOf(a, b).v, ForebodyComponents(panels, false), an.reference().length);
}

SteadyCase MachPoint::SolveInWindAxes(double a, double b, bool with_fields) const {
  const PanelAnalysis& an = *analysis_;
  const FlowDirection flow = FlowDirectionOf(a, b);
  const Eigen::Matrix3d wind = AxesAlong(flow.v);
  const Panels wp = RotatedPanels(displaced_body_ ? *displaced_body_ : an.body(), wind);
  double solve_mach = mach_;
  SteadyLinearOptions o = base_options_;
  SteadyCase c;
  if (an.spec().model == PanelModelKind::kUnified) {
    const UnifiedSetup u =
        PrepareUnified(wp, mach_, an.reference().length, base_options_, an.spec().unsteady, unified_options_, false);
    solve_mach = u.equivalent.mach;
    o = u.steady;
    if (!u.warning.empty() && u.warning != warning_) c.notes.push_back(u.warning);
  }
  const SteadyLinearModel model(wp, solve_mach, o);
  c.flow = model.SolveDirection(flow.In(wind), a, b);
  Finish(model, wind, a, b, with_fields, c);
  return c;
}

SteadyCase MachPoint::Solve(double alpha, double beta, bool with_fields) const {
  const PanelAnalysis& an = *analysis_;
  if (an.body().mirror_y && beta != 0)
    throw InputError("beta", "a half body (mirrored across y = 0) needs a symmetric flow: beta = 0");
  if (an.spec().wind_axes && (alpha != 0 || beta != 0)) return SolveInWindAxes(alpha, beta, with_fields);
  SteadyCase c;
  const FlowDirection in_axes = FlowDirectionOf(alpha, beta).In(an.spec().axes);
  RequireSupersonicAlongAxis(in_axes, mach_);
  c.flow = model_->SolveDirection(in_axes, alpha, beta);
  Finish(*model_, an.spec().axes, alpha, beta, with_fields, c);
  return c;
}

std::unique_ptr<UnsteadyLinearModel> MachPoint::HarmonicModel(double k) const {
  auto u = std::make_unique<UnsteadyLinearModel>(*model_, k, analysis_->reference().length, unsteady_options_);
  u->AddMotions(analysis_->motions());
  return u;
}

HarmonicPoint MachPoint::Harmonic(double k) const {
  const PanelAnalysis& an = *analysis_;
  HarmonicPoint h;
  h.analysis_ = analysis_;
  h.k_ = k;
  if (an.spec().flight) h.viscous_ = HarmonicPoint::Viscous{Flight(), mach_, edge_total_pressure_};
  if (k > 0) h.model_ = HarmonicModel(k);
  const int pitch = an.MotionIndex("pitch"), plunge = an.MotionIndex("plunge"), yaw = an.MotionIndex("yaw"),
            roll = an.MotionIndex("roll");
  if ((pitch >= 0 && plunge >= 0) || yaw >= 0 || roll >= 0) {
    std::unique_ptr<UnsteadyLinearModel> quasi;
    const UnsteadyLinearModel& dm = k > 0 ? *h.model_ : *(quasi = HarmonicModel(kQuasiSteadyK));
    h.k_eval_ = dm.k();
    // A motion's loads about the zero-incidence flow, with its quasi-steady friction.
    auto loads_of = [&](int m) {
      const std::vector<std::complex<double>> cp = dm.Pressure(f0_, m).cp;
      ComplexBodyLoads l = IntegrateComplexLoads(an.body(), cp, an.reference(), an.included_components());
      if (h.viscous_)
        AddTractionLoads(l,
                         MotionTraction(an, Flight(), mach_, edge_total_pressure_, f0_, cp,
                                        an.motions()[static_cast<std::size_t>(m)], h.k_eval_),
                         an);
      return l;
    };
    if (pitch >= 0 && plunge >= 0) {
      const ComplexBodyLoads lp = loads_of(pitch), lz = loads_of(plunge);
      h.dynamic_ = DerivativesFromPitchPlunge(ComplexOf(lp, &BodyLoads::CN), ComplexOf(lp, &BodyLoads::Cm),
                                              ComplexOf(lz, &BodyLoads::CN), ComplexOf(lz, &BodyLoads::Cm), h.k_eval_);
    }
    auto damping = [&](int m) {
      const ComplexBodyLoads l = loads_of(m);
      return RateDampingOf(ComplexOf(l, &BodyLoads::CY), ComplexOf(l, &BodyLoads::Cn), ComplexOf(l, &BodyLoads::Cl),
                           h.k_eval_);
    };
    if (yaw >= 0) h.yaw_damping_ = damping(yaw);
    if (roll >= 0) h.roll_damping_ = damping(roll);
  }
  if (h.model_ && h.model_->statistics().max_phase_per_panel > kMaxPhasePerPanel)
    h.warning_ = fmt::format(
        "k = {}: the phase changes by up to {:.2f} rad across a panel (λ Δx); below {} the mesh "
        "resolves the pressure wave (refine axially)",
        k, h.model_->statistics().max_phase_per_panel, kMaxPhasePerPanel);
  return h;
}

MotionCaseLoads HarmonicPoint::Loads(const SteadyCase& c) const {
  if (!model_) throw InputError("k", "motion loads need k > 0");
  const PanelAnalysis& an = *analysis_;
  const auto& motions = an.motions();
  const auto& inc = an.included_components();
  const AnalysisSpec& spec = an.spec();
  MotionCaseLoads out;
  for (std::size_t m = 0; m < motions.size(); ++m) out.cp.push_back(model_->Pressure(c.flow, m).cp);
  std::vector<ComplexTraction> shear;  // with a flight condition, per motion
  if (viscous_)
    for (std::size_t m = 0; m < motions.size(); ++m)
      shear.push_back(MotionTraction(an, viscous_->flight, viscous_->mach, viscous_->edge_total_pressure, c.flow,
                                     out.cp[m], motions[m], k_));
  for (std::size_t m = 0; m < motions.size(); ++m) {
    out.loads.push_back(IntegrateComplexLoads(an.body(), out.cp[m], an.reference(), inc));
    if (!shear.empty()) AddTractionLoads(out.loads.back(), shear[m], an);
    std::optional<std::complex<double>> ch;
    if (spec.hinged_component >= 0) {
      ch = ComplexHingeMoment(an.body(), out.cp[m], spec.hinged_component, spec.hinge, an.reference());
      if (!shear.empty())
        *ch += std::complex<double>(
            TractionHingeMoment(an.body(), shear[m].re, spec.hinged_component, spec.hinge, an.reference()),
            TractionHingeMoment(an.body(), shear[m].im, spec.hinged_component, spec.hinge, an.reference()));
    }
    out.Ch.push_back(ch);
  }
  out.gaf.assign(motions.size(), std::vector<std::complex<double>>(motions.size()));
  for (std::size_t i = 0; i < motions.size(); ++i)
    for (std::size_t j = 0; j < motions.size(); ++j) {
      out.gaf[i][j] = GeneralizedForce(an.body(), out.cp[j], motions[i], an.reference(), inc);
      if (!shear.empty())
        out.gaf[i][j] +=
            std::complex<double>(TractionGeneralizedForce(an.body(), shear[j].re, motions[i], an.reference(), inc),
                                 TractionGeneralizedForce(an.body(), shear[j].im, motions[i], an.reference(), inc));
    }
  return out;
}

}  // namespace hypan::engine
