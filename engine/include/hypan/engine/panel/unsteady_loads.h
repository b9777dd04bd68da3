#pragma once
// Loads of complex (harmonic) pressures, generalized aerodynamic forces and the dynamic
// derivatives of pitch and plunge (docs/unsteady-linear.md, conventions: docs/conventions.md).
#include <complex>
#include <span>
#include <vector>

#include "hypan/engine/geometry/panels.h"
#include "hypan/engine/panel/loads.h"
#include "hypan/engine/panel/motion.h"

namespace hypan::engine {

// Body-axis loads of the in-phase (re) and out-of-phase (im) parts.
struct ComplexBodyLoads {
  BodyLoads re, im;
};
ComplexBodyLoads IntegrateComplexLoads(const Panels& panels, std::span<const std::complex<double>> cp,
                                       const LoadReference& ref, const std::vector<bool>& include = {});
std::complex<double> ComplexHingeMoment(const Panels& panels, std::span<const std::complex<double>> cp, int component,
                                        const Eigen::Vector3d& hinge, const LoadReference& ref);

// Q_ij = -(1/S_ref) Σ_p Cp_p^(j) A_p n_p·ĥ_i(x_p) (ĥ = h/L_ref): the work of mode j's pressure
// in mode i's displacement on q∞ S_ref L_ref. For the rigid modes it is a load coefficient:
// pitch -> Cm about the pivot, plunge -> CN. A half body counts its image (symmetric modes).
std::complex<double> GeneralizedForce(const Panels& panels, std::span<const std::complex<double>> cp,
                                      const MotionField& mode_i, const LoadReference& ref,
                                      const std::vector<bool>& include = {});

// The same work of a wall shear (τ_w/q∞ per panel, along the surface): (1/S_ref) Σ_p A_p t_p·ĥ_i(x_p).
double TractionGeneralizedForce(const Panels& panels, std::span<const Eigen::Vector3d> traction,
                                const MotionField& mode_i, const LoadReference& ref,
                                const std::vector<bool>& include = {});

// The weights g of the loads as Σ_i g_i Cp_i (for UnsteadyLinearModel::Functionals): the six
// body-axis coefficients in the order CN, CA, CY, Cm, Cn, Cl (IntegrateLoads's sums, the mirror
// image of a half body included), a component's hinge moment (HingeMoment's), and a mode's
// generalized force (GeneralizedForce's).
std::vector<std::vector<double>> LoadWeights(const Panels& panels, const LoadReference& ref,
                                             const std::vector<bool>& include = {});
std::vector<double> HingeMomentWeights(const Panels& panels, int component, const Eigen::Vector3d& hinge,
                                       const LoadReference& ref);
std::vector<double> GeneralizedForceWeights(const Panels& panels, const MotionField& mode_i, const LoadReference& ref,
                                            const std::vector<bool>& include = {});

// From the loads per unit pitch θ (about the pivot) and per unit plunge ζ = Z/L_ref at reduced
// frequency k > 0 (rates per q L_ref / V):
//   C/θ = C_α - k² C_q̇ + ik (C_q + C_α̇),   C/ζ = -ik (C_α + ik C_α̇),
// so C_q + C_α̇ = Im(C/θ)/k, C_α̇ = Re(C/ζ)/k², C_q = (C_q + C_α̇) - C_α̇.
struct PitchPlungeDerivatives {
  double CN_alpha = 0, Cm_alpha = 0;  // in-phase pitch (at this k: C_α - k² C_q̇)
  double CNq_plus_CNalphadot = 0, Cmq_plus_Cmalphadot = 0;
  double CN_alphadot = 0, Cm_alphadot = 0, CN_q = 0, Cm_q = 0;
};
PitchPlungeDerivatives DerivativesFromPitchPlunge(std::complex<double> cn_pitch, std::complex<double> cm_pitch,
                                                  std::complex<double> cn_plunge, std::complex<double> cm_plunge,
                                                  double k);

// The lateral damping of a rotation oscillating at reduced frequency k > 0, Im(C)/k per unit
// rate (rates per r L_ref / V, p L_ref / V): yaw ψ (nose-right, so β = −ψ and β̇ = −r) gives
// C_r − C_β̇; roll φ (right-wing-down) gives C_p.
struct RateDamping {
  double CY = 0, Cn = 0, Cl = 0;
};
RateDamping RateDampingOf(std::complex<double> cy, std::complex<double> cn, std::complex<double> cl, double k);

}  // namespace hypan::engine
