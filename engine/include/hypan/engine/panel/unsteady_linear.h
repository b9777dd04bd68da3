#pragma once
// The harmonic linear supersonic panel method (paper Eqs. 11, 17, 18 with λ = 1): for a reduced
// frequency k = ωL_ref/V and motions h(X) e^{iωt}, complex source densities in the phase-carrying
// basis of harmonic_assembly.h, the linearised tangency condition and the complex pressure
// linearised about the steady solution. Formulation and conventions: docs/unsteady-linear.md.
//
// Everything is written relative to each moving surface element (the body-attached frame for
// rigid motions), so that a pitch or a plunge at k -> 0 is exactly a change of incidence:
//   relative free stream   a₁ = -ik ĥ - D_V̂ h    (element velocity; rotation of the stream
//                                                  relative to the element, D_V̂ = V̂·∇)
//   tangency               w·(∇φ₁ + a₁) = 0
//   pressure               Cp₁ = ∇_v Cp(v₀)·(∇φ₁ + a₁) + ∂Cp/∂φ_t(v₀)·ik(φ₁/L_ref + ĥ·V̂)
// the last term being the time derivative at the moving point (the free-stream potential V̂·X
// changes there by ik ĥ·V̂). At k = 0 a pitch θ gives θ times the steady dCp/dα, and a plunge
// normalised to α = -ikζ the same.
#include <complex>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hypan/engine/panel/harmonic_assembly.h"
#include "hypan/engine/panel/motion.h"
#include "hypan/engine/panel/steady_linear.h"
#include "hypan/engine/solver/block_solver.h"

namespace hypan::engine {

struct UnsteadyLinearOptions {
  kernels::HarmonicKernelOptions kernel;
  // Mach number of the time terms (AssembleHarmonicInfluence); 0: the steady model's. The
  // unified model solves at M_e and keeps M∞ here (docs/equivalent-mach.md).
  double time_mach = 0;
};

struct UnsteadyStatistics {
  std::size_t pairs = 0, triangles = 0;  // kernel evaluations and sub-triangles integrated
  BlockStatistics blocks;
  // Largest λ Δx over the active panels (Δx: the panel's streamwise extent, λ = kM²/β² per unit
  // length): the phase change across a panel. The receiving mesh resolves the pressure wave only
  // if this stays well below 2π/10 ≈ 0.6 (docs/unsteady-linear.md).
  double max_phase_per_panel = 0;
};

// One motion's complex surface pressure about a mean flow.
struct UnsteadySurfaceFlow {
  std::vector<Complex> cp;  // per panel, per unit generalized coordinate; passive panels 0
};

// Linear functionals L = Σ_i g_i Cp₁_i of the complex pressure about one mean flow (loads,
// hinge moments, rows of the generalized forces), through their adjoint solutions: once
// prepared, each motion costs O(N) per functional instead of a solve and a velocity
// reconstruction over every influence pair (docs/unsteady-linear.md, "Further modes").
class PressureFunctionals {
 public:
  std::size_t size() const { return u_.size(); }
  // The functionals of one motion: equal to Σ_i g_i Pressure(mean, motion).cp[i].
  std::vector<Complex> Evaluate(const MotionField& motion) const;

 private:
  friend class UnsteadyLinearModel;
  double k_ = 0;
  Eigen::Vector3d V_ = Eigen::Vector3d::UnitX();
  std::vector<Eigen::Vector3d> w_;               // tangency vectors (passive panels zero)
  std::vector<std::vector<Complex>> u_;          // coefficient of the tangency right-hand side r_i
  std::vector<std::vector<Eigen::Vector3d>> q_;  // g_i ∇_v Cp_i: coefficient of a₁_i
  std::vector<std::vector<Complex>> f_;          // g_i ∂Cp/∂φ_t ik: coefficient of ĥ_i·V̂
  // The diagonal correction (SteadyLinearOptions::correction), when there is one: n_i, and
  // g_i incidence_i, g_i ik rate_i (coefficients of n_i·(ikĥ + D_V̂h) and n_i·D_V̂h).
  std::vector<Eigen::Vector3d> n_;
  std::vector<std::vector<double>> ci_;
  std::vector<std::vector<Complex>> cr_;
};

class UnsteadyLinearModel {
 public:
  // Assembles and factors the harmonic system of `steady`'s panels and Mach number at reduced
  // frequency k (on ref_length). `steady` must outlive the model. Throws InputError for k < 0,
  // ref_length <= 0, or the mass-flux boundary condition (its unsteady density term is not
  // implemented), NumericalError for a singular block.
  UnsteadyLinearModel(const SteadyLinearModel& steady, double k, double ref_length,
                      const UnsteadyLinearOptions& options = {});

  // Solves the motion's basis problems (the ik ĥ term and D h along x̂, ŷ, ẑ); returns its index.
  // Throws InputError for an antisymmetric motion on a half body.
  std::size_t AddMotion(const MotionField& motion);
  // The same for several motions in one solve and one pass over the influence (each motion's
  // result as AddMotion's to round-off); returns the first one's index, the others follow.
  std::size_t AddMotions(std::span<const MotionField> motions);

  // The motion's complex Cp about the steady flow `mean` (Solve of the steady model).
  UnsteadySurfaceFlow Pressure(const SteadySurfaceFlow& mean, std::size_t motion) const;

  // Prepares the functionals with weights g (one vector of panel weights each) about `mean`:
  // one transposed (adjoint) solve for all of them.
  PressureFunctionals Functionals(const SteadySurfaceFlow& mean, const std::vector<std::vector<double>>& weights) const;

  double k() const { return k_; }
  const UnsteadyStatistics& statistics() const { return stats_; }
  const std::vector<MotionField>& motions() const { return motions_; }
  // φ₁ and ∇φ₁ of a motion at (alpha, beta) (per panel), for tests and diagnostics.
  void Velocity(std::size_t motion, double alpha, double beta, std::vector<Complex>& phi,
                std::vector<Eigen::Vector3cd>& grad) const;

 private:
  struct Basis {  // the four basis problems of one motion
    std::array<std::vector<Complex>, 4> phi;
    std::array<std::vector<Eigen::Vector3cd>, 4> grad;
  };

  // dCp/ds of blunt-face panel i about the mean flow (Newtonian: 2 Cp_max s, 0 in the shadow).
  double NewtonianSlope(const SteadySurfaceFlow& mean, std::size_t i) const;
  bool MeanAtVacuum(const SteadySurfaceFlow& mean, std::size_t panel) const;
  // AddMotions for at most kGroup motions.
  template <std::size_t kGroup>
  void AddMotionGroup(std::span<const MotionField> group);

  const SteadyLinearModel* steady_;
  double k_, ref_length_;
  std::vector<char> active_;
  HarmonicInfluence influence_;
  BlockTriangularSolverT<Complex> solver_;
  std::vector<Eigen::Vector3d> w_;               // tangency vectors per panel
  std::vector<Eigen::Matrix3d> inverse_frames_;  // [w; t1; t2]^-1 per panel
  std::vector<MotionField> motions_;
  std::vector<Basis> bases_;
  UnsteadyStatistics stats_;
  SteadyLinearOptions steady_options_;
};

}  // namespace hypan::engine
