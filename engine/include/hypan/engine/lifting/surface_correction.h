#pragma once
// The lifting surfaces' hypersonic correction (docs/lifting-surfaces.md, "Hypersonic correction"):
// each side's linear Cp times the exact plane surface's pressure over linear theory's at that
// side's own turning angle into the stream (lower h' + a, upper h' − a). Where a quad's leading
// edge is supersonic (M cos Λ > 1) the ratio is taken in the plane normal to it, with the normal
// Mach number M cos Λ and the normal angle atan(tan θ / cos Λ): there the flow between the edge
// and the Mach cones of the planform's corners is the swept two-dimensional one, whose exact
// pressure is cos²Λ times the normal-plane flow's, and linear theory's is the same ratio of the
// normal-plane linear one. Elsewhere (a subsonic edge) the streamwise Mach number and angle.
#include <vector>

#include "hypan/engine/lifting/planar_lifting_surface.h"

namespace hypan::engine {

// kPressure: the ratio R of the pressures (the steady correction); kSlope: of their slopes dCp/dθ
// (a small change about the mean state in two dimensions); kPressureDerivative: dR/dθ at the
// side's own angle θ (0 where the side is beyond its shock's detachment), so that a change δθ of
// a side whose linear pressure is P changes the corrected one by R δP + (dR/dθ) P δθ — the
// corrected pressure's exact linearization, also where P is three-dimensional.
enum class CorrectionKind { kPressure, kSlope, kPressureDerivative };

struct SideRatios {
  std::vector<double> lower, upper;  // per surface quad
  // A side turned beyond its shock's detachment keeps linear theory (ratio 1): the largest such
  // turning angle [deg] (in the plane it was taken in) and its Mach number; 0 when none.
  double detached_angle_deg = 0, detached_mach = 0;
};

// `incidence`: each quad's local incidence a (along the plane's normal) [rad]; `slope`: its
// section's h' (0 for a flat surface).
SideRatios ExactSurfaceRatios(const Planform& p, const LiftingSurfaceMesh& mesh, double mach, double gamma,
                              const std::vector<double>& incidence, const std::vector<double>& slope,
                              CorrectionKind kind);

}  // namespace hypan::engine
