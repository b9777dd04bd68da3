#pragma once
// Viscous crossflow: the normal force a body of revolution gains at incidence when the flow
// crossing it sideways at V sin σ separates on its lee, as behind a circular cylinder in a
// cross-wind (Allen and Perkins's crossflow analogy in Jorgensen's form, L. H. Jorgensen, NASA TR
// R-474, 1977, eq. 2.12): ΔC_N = η C_dn (A_p/A_ref) sin²σ, acting at the planform's centroid.
// It adds to the panel method's attached-flow pressures. Tables, sources, the decisions on η and
// the range: docs/viscous.md, "Viscous crossflow".
#include <span>
#include <vector>

#include <Eigen/Core>

#include "hypan/engine/geometry/panels.h"

namespace hypan::engine {

// The incidence [rad] up to which the crossflow sum is validated in this project (measured normal
// force to about 21 deg, docs/validation/crossflow.md); beyond it a case says so.
inline constexpr double kCrossflowValidatedIncidence = 20.0 * 3.14159265358979323846 / 180;
// Beyond these Mach number and incidence [rad] a case says that the unified model's nonlinear
// windward pressures and C_dn overlap: where the validation against TN D-4014 found the sum high
// (M 3.96 and 4.63 from 12 deg; within 10 % at M 1.5-2.96; docs/validation/crossflow.md).
inline constexpr double kCrossflowOverlapMach = 3.5;
inline constexpr double kCrossflowOverlapIncidence = 10.0 * 3.14159265358979323846 / 180;
// A circular cylinder's critical crossflow Reynolds number on its diameter, about 2e5 at low
// crossflow Mach number (TR R-474 Fig. 2): above it, and below M_n 0.4, C_dn drops to 0.15–0.3.
inline constexpr double kCriticalCrossflowReynolds = 2e5;

// A long circular cylinder's crossflow drag coefficient below the critical Reynolds number, at
// crossflow Mach number M_n = M∞ sin σ (TR R-474 Fig. 1); held beyond M_n = 4.8.
double CylinderCrossflowDrag(double crossflow_mach);

// η C_dn of a body of fineness `fineness` (length over largest diameter) at M_n: Jorgensen's
// product for his bodies of fineness 10 to 12 (Figs. 5 and 6), plus Fig. 4's change of η with
// length at low M_n, fading as Fig. 6's η rises to 1 by M_n = 0.8.
double CrossflowForceFactor(double fineness, double crossflow_mach);

// The body as the crossflow sees it: its wetted panels' length along x and largest diameter about
// their own centre line (the y = 0 plane for a half body).
struct CrossflowBody {
  double length = 0, diameter = 0;
  double fineness() const { return length / diameter; }
};
CrossflowBody MeasureCrossflowBody(const Panels& panels, const std::vector<bool>& wetted);

struct ViscousCrossflow {
  // Force per unit area over q∞ per panel (0 off the wetted panels): along the crossflow, in
  // proportion to the panel's area projected on the plane normal to it, so that the panels together
  // carry η C_dn sin²σ A_p, distributed as the planform's area (2 r dx on a body of revolution).
  std::vector<Eigen::Vector3d> traction;
  double crossflow_mach = 0;  // M∞ sin σ
  double factor = 0;          // η C_dn
  double incidence = 0;       // σ [rad], between the flow and the x axis
};

// `flow`: the free-stream direction in the panels' axes (x along the body). Zero traction at
// σ = 0; the force grows as sin²σ, so it has no first-order part (the static and rate
// derivatives at zero incidence do not change).
ViscousCrossflow ComputeViscousCrossflow(const Panels& panels, const Eigen::Vector3d& flow, double mach,
                                         const CrossflowBody& body, const std::vector<bool>& wetted);

}  // namespace hypan::engine
