#pragma once
// The steady linear supersonic panel method (paper Eqs. 5-11 at k = 0): constant-source
// triangles, linearised tangency at the centroids (a Neumann problem), the Mach-cone domain of
// dependence, the block-triangular solver, surface velocities from the influence sums and the
// selectable pressure rules. Formulation, conventions and decisions:
// docs/steady-linear.md.
//
// The matrix depends on the geometry and the Mach number only; the flow angles enter through
// four basis right-hand sides solved once, so every (alpha, beta) and their derivatives cost a
// linear combination.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hypan/engine/core/linear_conditions.h"
#include "hypan/engine/geometry/panels.h"
#include "hypan/engine/geometry/planar_quads.h"
#include "hypan/engine/panel/domain_of_dependence.h"
#include "hypan/engine/solver/block_solver.h"
#include "hypan/kernels/pressure_rules.h"

namespace hypan::engine {

// Per-panel pressure terms added to the linear solution's Cp, each panel's own (the diagonal of
// the aerodynamic influence matrix; no panel-to-panel influence): the unified model's
// rotationality correction (docs/unified-model.md). With n_i the outward normal and the local
// incidence change ε_i = -n_i·(V̂ - x̂) (steady) or n_i·(ikĥ + D_V̂h) (a motion, in the frame of the
// moving element):
//   steady   Cp_i += cp0_i + incidence_i ε_i
//   motion   Cp₁_i += incidence_i ε₁_i + ik rate_i n_i·D_V̂h
// then Cp >= -2/(γ vacuum_mach²) (the vacuum of the physical free stream; 0: the model's Mach).
// Where replaces_thickness[i] is set, cp0_i is panel i's whole zero-incidence pressure: the chain's
// own Cp of the thickness solution (V̂ = x̂) is subtracted first, so only the chain's response to
// incidence is kept on that panel. Empty vectors: no correction (replaces_thickness: none).
struct DiagonalCorrection {
  std::vector<double> cp0, incidence, rate;
  std::vector<char> replaces_thickness;
  double vacuum_mach = 0;
  bool empty() const { return incidence.empty(); }
};

struct SteadyLinearOptions {
  kernels::PressureRule pressure = kernels::PressureRule::kIsentropic;
  // Exact tangency by default: the mass-flux form amplifies the solution without bound as a
  // panel approaches Mach inclination (docs/steady-linear.md).
  LinearBoundaryCondition boundary_condition = LinearBoundaryCondition::kExactTangency;
  double gamma = 1.4;
  DodMethod dod = DodMethod::kEmbreeBvh;
  // Components without singularities or control points. A base faces the stream (superinclined
  // at every Mach number) and lies downstream of every other control point, so leaving it out
  // changes nothing upstream; its pressure is a loads option (docs/steady-linear.md).
  std::vector<std::string> passive_components{"base"};
  DiagonalCorrection correction;
  // The wave operator's Mach number per panel, as a source and in its pressure rule (the unified
  // model's local equivalent Mach numbers, docs/unified-model.md); empty: the model's Mach number
  // everywhere. The domain of dependence then follows the smallest (the widest Mach cones).
  std::vector<double> panel_mach;
  // With panel_mach: row i sees every source at PanelMach(i) (influence_mach = "receiver") instead
  // of at each source's own (AssembleSteadyInfluence). Steady only.
  bool receiver_mach = false;
  // With receiver_mach: only the rows flagged here take the receiver form, the others see each
  // source at its own Mach number (influence_mach = "mixed"); empty: every row.
  std::vector<char> receiver_rows;
  // The two triangles of each planar quad carry one source strength (planar_quads.h): off only
  // to study the triangle-by-triangle discretisation.
  bool planar_quads = true;
  // Blunt-face panels (blunt_faces.h: BluntFacePanels), 1 per panel, empty: none. They carry no
  // singularity; their pressure is Newtonian, Cp = newtonian_cp_max max(0, -n·V̂)², steady and
  // in the harmonic motions (docs/blunt-bodies.md).
  std::vector<char> newtonian;
  double newtonian_cp_max = 0;
  // Active panels facing downstream and superinclined or Mach-inclined at their Mach number (the
  // lee of a sphere or a capsule, a boat-tail steeper than the Mach angle) join the Newtonian
  // panels, in its shadow (Cp = 0 while they face away from the stream), instead of failing the
  // case. Needs newtonian_cp_max > 0 (a panel that turns into the stream at incidence takes the
  // Newtonian pressure). Off: such a panel fails the case, as the linear method alone must.
  bool newtonian_shadow = false;
  // Memory limit [bytes] of a model's influence pairs, estimated before they are stored
  // (EstimateInfluencePairs); over it the constructors throw ResourceLimitError. 0: no limit.
  double memory_limit_bytes = 0;
};

// One flow condition on the surface. Passive panels hold Cp = 0 and zero derivatives.
struct SteadySurfaceFlow {
  double alpha = 0, beta = 0;                 // [rad]
  std::vector<double> cp, cp_alpha, cp_beta;  // per panel; d/d(alpha), d/d(beta) per radian
  std::vector<Eigen::Vector3d> perturbation;  // (u, v, w) per panel: total velocity / U - x̂
  std::vector<double> source;                 // source density σ/U per panel (0 off the active panels)
  std::size_t vacuum_panels = 0;              // panels where the rule hit the vacuum limit
};

struct SteadyLinearStatistics {
  std::size_t panels = 0, active_panels = 0, nonzeros = 0, evaluations = 0;
  std::size_t quad_pairs = 0;        // planar quads whose triangles share one strength
  std::size_t newtonian_panels = 0;  // blunt-face panels with the Newtonian pressure, shadow ones included
  std::size_t shadow_panels = 0;     // of those, the downstream-facing ones (newtonian_shadow)
  BlockStatistics blocks;
};

// Whether a panel of normal x-component n_x is superinclined or Mach-inclined at `mach`, the
// models' own test (1 - M² n_x² within 1e-8 of 0 or below): no linear solution holds it.
bool SuperinclinedAt(double n_x, double mach);

// 1 for the panels carrying singularities: those outside the `passive` components.
std::vector<char> ActiveFlags(const Panels& panels, const std::vector<std::string>& passive);
// The same, and outside the options' blunt-face (Newtonian) panels.
std::vector<char> ActiveFlags(const Panels& panels, const SteadyLinearOptions& options);

// Mach number below which every panel of `active` is subinclined: min over them of 1/|n_x|
// (infinity if none faces the stream).
double AdmissibleMach(const Panels& panels, std::span<const char> active);

class SteadyLinearModel {
 public:
  // Assembles and factors. Throws InputError (M <= 1, no active panel, bad options) and
  // SuperinclinedError naming the steepest panel and the admissible Mach number. `panels` must
  // outlive the model.
  SteadyLinearModel(const Panels& panels, double mach, const SteadyLinearOptions& options = {});

  // Throws InputError("beta") for beta != 0 on a half body.
  SteadySurfaceFlow Solve(double alpha, double beta) const;
  // The flow of unit free-stream direction d.v in the model's axes, d.dv_alpha and d.dv_beta
  // giving cp_alpha and cp_beta; (alpha, beta) are only recorded. Solve(α, β) is
  // SolveDirection(FlowDirectionOf(α, β)); a model on panels in other axes (RotatedPanels by
  // `axes`) solves SolveDirection(FlowDirectionOf(α, β).In(axes)). Throws InputError("beta") for
  // a direction out of the plane y = 0 on a half body.
  SteadySurfaceFlow SolveDirection(const FlowDirection& d, double alpha, double beta) const;

  double mach() const { return mach_; }
  // The Mach number of panel i's wave operator and pressure rule (SteadyLinearOptions::panel_mach).
  double PanelMach(std::size_t i) const { return options_.panel_mach.empty() ? mach_ : options_.panel_mach[i]; }
  // The smallest active PanelMach: its Mach cones, the widest, give the domain of dependence.
  double DomainMach() const { return dod_mach_; }
  const Panels& panels() const { return *panels_; }
  const SteadyLinearOptions& options() const { return options_; }
  const std::vector<char>& active() const { return active_; }
  // 1 on the blunt-face panels (SteadyLinearOptions::newtonian), sized like the panels.
  bool Newtonian(std::size_t i) const { return !options_.newtonian.empty() && options_.newtonian[i]; }
  const SteadyLinearStatistics& statistics() const { return stats_; }
  // The strength ties (empty with options().planar_quads off), shared by the harmonic model.
  const PlanarQuads& quads() const { return quads_; }
  // Source densities (per U) of the basis problems: thickness (k = 0) and unit free-stream
  // perturbations a = V_inf/U - x̂ along x, y, z (k = 1..3); and their velocities ∇φ per panel.
  const std::array<Eigen::VectorXd, 4>& basis_sources() const { return sigma_; }
  const std::array<std::vector<Eigen::Vector3d>, 4>& basis_velocities() const { return velocity_; }

 private:
  // The constructor's steps: inputs and flags; superinclined panels named; the four basis problems
  // solved (streamed) with their velocities; the correction's zero-incidence term.
  void ValidateOptions();
  void CheckSubinclined();
  // newtonian_shadow: the downstream-facing panels superinclined at their Mach number become
  // Newtonian (options_.newtonian) and inactive.
  void MarkShadowPanels();
  void SolveBasisProblems();
  void PrepareCorrection();

  const Panels* panels_;
  double mach_, dod_mach_ = 0;
  SteadyLinearOptions options_;
  std::vector<char> active_;
  PlanarQuads quads_;
  std::array<Eigen::VectorXd, 4> sigma_;
  std::array<std::vector<Eigen::Vector3d>, 4> velocity_;  // ∇φ per panel of each basis problem
  std::vector<double> steady_cp0_;  // the correction's zero-incidence term per panel (empty: none)
  SteadyLinearStatistics stats_;
};

}  // namespace hypan::engine
