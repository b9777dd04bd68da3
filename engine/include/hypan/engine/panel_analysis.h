#pragma once
// The analysis of one paneled body, the one home of the panel pipeline: a PanelAnalysis holds the
// body, its load reference, a typed specification and the motions; At(mach) assembles and factors
// the steady model there (a MachPoint, which solves any number of (α, β) cases and gives the
// static derivatives); a MachPoint's Harmonic(k) assembles the harmonic model with every motion
// (dynamic derivatives, per-case motion loads and generalized forces). The batch layer turns jobs
// into specifications and these results into rows; the Python module, tests and benchmarks call
// the same API. Conventions: docs/conventions.md; methods: docs/steady-linear.md,
// docs/unsteady-linear.md, docs/unified-model.md, docs/blunt-bodies.md.
#include <complex>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hypan/engine/geometry/panels.h"
#include "hypan/engine/hypersonic/blunt_faces.h"
#include "hypan/engine/hypersonic/method_defaults.h"
#include "hypan/engine/hypersonic/unified_model.h"
#include "hypan/engine/panel/loads.h"
#include "hypan/engine/panel/motion.h"
#include "hypan/engine/panel/steady_linear.h"
#include "hypan/engine/panel/surface_fields.h"
#include "hypan/engine/panel/unsteady_linear.h"
#include "hypan/engine/panel/unsteady_loads.h"
#include "hypan/engine/viscous/surface_friction.h"
#include "hypan/engine/viscous/viscous_crossflow.h"

namespace hypan::engine {

enum class PanelModelKind { kLinear, kUnified };

// Everything that decides how a body is analysed, resolved from strings by the caller.
struct AnalysisSpec {
  PanelModelKind model = PanelModelKind::kUnified;
  // Pressure rule, boundary condition, γ, planar quads, memory limit (the blunt faces and the
  // unified correction are set per Mach number).
  SteadyLinearOptions steady;
  UnsteadyLinearOptions unsteady;  // the harmonic kernel's tolerance and depth
  bool harmonic = false;           // harmonic cases will be asked for: the unified model's rate term too
  UnifiedOptions unified;
  // "auto": the steady Euler form from the similarity parameter, the influence Mach numbers from
  // the admissible Mach number, per Mach number (method_defaults.h); off: `unified` as given.
  bool choose_steady_euler = true, choose_influence_mach = true;
  BluntFaceModel blunt_faces = BluntFaceModel::kModifiedNewtonian;
  // The rest of a spherical cap a blunt face lies on takes the blunt-face model too
  // (ExtendOverSphericalCap); false: only the panels beyond the detachment half-angle.
  bool newtonian_cap = true;
  // The compressibility axes (rows: the model's axes in body coordinates), or each case's own
  // wind axes (solved at zero incidence there, a model per case).
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  bool wind_axes = false;
  // The loads of the component "base" at this Cp (vacuum: the vacuum limit -2/(γM²); correlation:
  // CorrelatedBasePressure at each Mach number, viscous/base_pressure.h); none: forebody loads.
  enum class Base { kNone, kVacuum, kValue, kCorrelation } base = Base::kNone;
  double base_cp = 0;
  // A flight condition: skin friction on every wetted (non-base) panel, in the steady loads and
  // static derivatives (docs/viscous.md); none: inviscid.
  std::optional<FlightCondition> flight;
  // With a flight condition: the pressures of the displacement body (the panels moved out by the
  // zero-incidence layer's δ*, viscous/displacement_body.h), one viscous–inviscid pass; loads and
  // friction stay on the panels themselves. kNone: the panels as given.
  enum class Displacement { kNone, kEffectiveBody } displacement = Displacement::kNone;
  // Jorgensen's viscous crossflow on the wetted panels in the steady loads (viscous/
  // viscous_crossflow.h; nothing at first order in α, so no derivative changes); kNone: none.
  enum class Crossflow { kNone, kJorgensen } crossflow = Crossflow::kNone;
  // The hinge moment of this component (-1: none) about the y-parallel axis through `hinge`.
  int hinged_component = -1;
  Eigen::Vector3d hinge = Eigen::Vector3d::Zero();
};

// The k -> 0 limit of the damping derivatives is evaluated at this k (their O(k^2) change is
// ~1e-6 relative there, far below the discretisation error; docs/unsteady-linear.md).
inline constexpr double kQuasiSteadyK = 1e-3;

// Wind axes: the static derivatives are central differences of the wind-axis solutions at ±this α
// [rad] (0.5°; CN is odd in α, so the error is O(h²) ~ 1e-4 relative).
inline constexpr double kWindDerivativeStep = 0.5 * 3.14159265358979323846 / 180.0;

// A phase change above this across one panel (λ Δx) leaves fewer than ~10 panels per pressure
// wavelength: Harmonic() warns.
inline constexpr double kMaxPhasePerPanel = 0.6;

class MachPoint;

class PanelAnalysis {
 public:
  // `body` (body axes) must outlive the analysis and its points. Throws InputError for a hinged
  // component or motion that does not fit the panels.
  PanelAnalysis(const Panels& body, const LoadReference& reference, AnalysisSpec spec,
                std::vector<MotionField> motions = {});
  // Its points refer to it: it stays where it was built.
  PanelAnalysis(const PanelAnalysis&) = delete;
  PanelAnalysis& operator=(const PanelAnalysis&) = delete;

  // Assembles and factors at `mach`; throws CaseError (superinclined, detached, not converged),
  // InputError and ResourceLimitError.
  MachPoint At(double mach) const;

  const Panels& body() const { return *body_; }
  const Panels& model_panels() const { return rotated_ ? axis_panels_ : *body_; }  // in spec().axes
  const LoadReference& reference() const { return reference_; }
  const AnalysisSpec& spec() const { return spec_; }
  const std::vector<MotionField>& motions() const { return motions_; }
  const std::vector<bool>& included_components() const { return include_; }  // in the loads
  const RunningLengths& running_lengths() const { return lengths_; }         // with spec().flight
  int MotionIndex(const std::string& name) const;                            // -1: none
  // Wind axes are an option for comparisons: why, with β tan δ_max at the highest of `machs`.
  std::string WindAxisWarning(const std::vector<double>& machs) const;

 private:
  const Panels* body_;
  LoadReference reference_;
  AnalysisSpec spec_;
  std::vector<MotionField> motions_;
  bool rotated_ = false;
  Panels axis_panels_;
  std::vector<bool> include_;
  int base_ = -1;
  RunningLengths lengths_;
  CrossflowBody crossflow_body_;  // with spec().crossflow
  friend class MachPoint;
};

// Per radian of sideslip β at zero incidence, about the moment centre.
struct SideslipDerivatives {
  double CY_beta = 0, Cn_beta = 0, Cl_beta = 0;
};

// One (α, β) at a Mach number.
struct SteadyCase {
  SteadySurfaceFlow flow;  // Cp with the base pressure applied
  BodyLoads loads;         // body and wind axes: pressure, base and friction
  double CA_base = 0;      // the base's part of loads.CA (0 without a base pressure)
  std::optional<BodyLoads> friction;          // with a flight condition: the friction's part of loads
  std::optional<BodyLoads> crossflow;         // with crossflow: the viscous crossflow's part of loads
  std::optional<SurfaceFriction> wall_shear;  // with a flight condition and with_fields
  std::optional<double> Ch;
  std::vector<BodyLoads> components;  // per component of the panels, with their friction
  std::vector<std::string> notes;     // e.g. panels at the vacuum limit, a wind-axis model's warning
  std::optional<PanelFields> fields;  // with_fields
};

// Per unit generalized coordinate of each motion, about a case's mean flow.
struct MotionCaseLoads {
  std::vector<ComplexBodyLoads> loads;                  // per motion
  std::vector<std::optional<std::complex<double>>> Ch;  // per motion, with a hinged component
  std::vector<std::vector<std::complex<double>>> gaf;   // Q_ij: row i the mode doing work, column j the pressure
  std::vector<std::vector<std::complex<double>>> cp;    // per motion, per panel
};

class HarmonicPoint {
 public:
  double k() const { return k_; }
  // With pitch and plunge among the motions: their derivatives at α = β = 0 (k = 0: the k -> 0
  // limit, evaluated at kQuasiSteadyK); rates per q L_ref / V.
  const std::optional<PitchPlungeDerivatives>& dynamic() const { return dynamic_; }
  // With yaw (roll) among the motions: its damping at α = β = 0, as dynamic()'s.
  const std::optional<RateDamping>& yaw_damping() const { return yaw_damping_; }
  const std::optional<RateDamping>& roll_damping() const { return roll_damping_; }
  double k_eval() const { return k_eval_; }
  // k > 0: the harmonic model (nullptr at k = 0, where only the derivatives exist).
  const UnsteadyLinearModel* model() const { return model_.get(); }
  const std::string& warning() const { return warning_; }  // mesh too coarse for the wave (or empty)
  // Every motion's loads about `c`'s mean flow (k > 0 only), with a flight condition their
  // quasi-steady skin friction too. Throws InputError.
  MotionCaseLoads Loads(const SteadyCase& c) const;

 private:
  friend class MachPoint;
  // With a flight condition: the friction's state at the point's Mach number (MotionTraction).
  struct Viscous {
    FlightCondition flight;
    double mach = 0, edge_total_pressure = 1;
  };
  const PanelAnalysis* analysis_ = nullptr;
  std::optional<Viscous> viscous_;
  double k_ = 0, k_eval_ = 0;
  std::unique_ptr<UnsteadyLinearModel> model_;
  std::optional<PitchPlungeDerivatives> dynamic_;
  std::optional<RateDamping> yaw_damping_, roll_damping_;
  std::string warning_;
};

class MachPoint {
 public:
  MachPoint(const PanelAnalysis& analysis, double mach);

  double mach() const { return mach_; }
  // The automatic choices made at this Mach number (steady Euler form, influence Mach numbers,
  // blunt faces), with their reasons.
  const std::vector<AutomaticChoice>& choices() const { return choices_; }
  // The unified model's equivalent Mach number, margin and panel counts (empty for linear).
  const std::optional<UnifiedSetup>& unified() const { return unified_; }
  const std::string& warning() const { return warning_; }            // the unified set-up's (or empty)
  // The Newtonian panels: blunt faces and the shadow (SteadyLinearOptions::newtonian_shadow); empty: none.
  const std::vector<char>& newtonian() const { return newtonian_; }
  // Per radian about the moment centre; xcp from the apex over L_ref.
  double CN_alpha() const { return CN_alpha_; }
  double Cm_alpha() const { return Cm_alpha_; }
  double xcp() const { return xcp_; }
  // Full bodies: per radian of β at zero incidence (empty on a half body).
  const std::optional<SideslipDerivatives>& sideslip() const { return sideslip_; }
  const SteadyLinearModel& model() const { return *model_; }
  const SteadySurfaceFlow& zero_incidence() const { return f0_; }

  // Throws InputError (β ≠ 0 on a half body), CaseError (a wind-axis model), NumericalError.
  SteadyCase Solve(double alpha, double beta, bool with_fields = false) const;
  // The harmonic model at k (k > 0) with every motion and, with pitch and plunge, the dynamic
  // derivatives. Throws std::runtime_error subclasses (a motion, numerical, superinclined).
  HarmonicPoint Harmonic(double k) const;

 private:
  // The flow of (a, b) on its own wind axes (the model lives only in the call).
  SteadyCase SolveInWindAxes(double a, double b, bool with_fields) const;
  void Finish(const SteadyLinearModel& m, const Eigen::Matrix3d& axes, double a, double b, bool with_fields,
              SteadyCase& c) const;
  SurfaceFriction Friction(std::span<const double> cp, double a, double b) const;
  void AddCrossflow(double a, double b, SteadyCase& c) const;  // its loads into c, with notes
  // Holds a solved panel's Cp at the normal shock's stagnation pressure where it exceeds it, with a note.
  void HoldAtStagnation(double a, double b, SteadyCase& c) const;
  FlightCondition Flight() const;  // the spec's, its Reynolds number at this Mach number
  std::unique_ptr<UnsteadyLinearModel> HarmonicModel(double k) const;
  // The steady model (and the unified set-up, with its rate term if `with_rates`) on `panels` in the
  // model's axes (the body's own or its displacement body); returns its automatic choices.
  std::vector<AutomaticChoice> BuildModel(const Panels& panels, bool with_rates);
  void DisplaceBody();  // the displacement body of f0_'s boundary layer, its choice recorded

  const PanelAnalysis* analysis_;
  double mach_;
  std::vector<AutomaticChoice> choices_;
  std::optional<UnifiedSetup> unified_;
  std::string warning_;
  std::vector<char> newtonian_;
  SteadyLinearOptions base_options_;  // with the blunt faces: the options of every model here
  UnifiedOptions unified_options_;    // resolved
  UnsteadyLinearOptions unsteady_options_;
  std::unique_ptr<SteadyLinearModel> model_;
  // The displacement body in body axes and, when spec().axes turn, in the model's axes (heap: the
  // model refers to them and the point moves).
  std::unique_ptr<const Panels> displaced_body_, displaced_model_;
  SteadySurfaceFlow f0_;
  double CN_alpha_ = 0, Cm_alpha_ = 0, xcp_ = 0;
  std::optional<SideslipDerivatives> sideslip_;
  double edge_total_pressure_ = 1;  // p0_e/p0∞ of the surface streamlines, with a flight condition
  double base_cp_ = 0;              // on the component "base" when the spec loads it
};

}  // namespace hypan::engine
