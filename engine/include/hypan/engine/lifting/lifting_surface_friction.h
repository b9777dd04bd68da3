#pragma once
// Skin friction on both sides of a thin lifting surface from a flight condition
// (docs/lifting-surfaces.md, "Skin friction"). Each side of each strip is a flat plate from its own
// leading edge: running length x − x_le(y) along the chord, the edge state from that side's
// (corrected) pressure and the total pressure behind the leading edge's shock at the side's
// turning angle θ (oblique shock for θ > 0, a normal shock beyond its detachment, none for an
// expansion), the layer by engine/viscous/boundary_layer_model.h. The shear acts along the chord.
#include <vector>

#include "hypan/engine/lifting/planar_lifting_surface.h"
#include "hypan/engine/viscous/surface_friction.h"

namespace hypan::engine {

// Per surface quad: ∫ τ_w dA / q∞ over the quad on each side (a force along the chord, downstream).
struct SideFriction {
  std::vector<double> lower, upper;
};

// p0 behind the leading edge of a side turned by θ into the stream, over p0∞.
double LeadingEdgeTotalPressureRatio(double mach, double theta, double gamma);

// `cp_*`: each side's pressure; `theta_*`: its turning angle [rad]; `reference_length`: the length
// of the flight condition's Reynolds number, in the planform's unit. Throws InputError for a bad
// flight condition.
SideFriction LiftingSurfaceFriction(const Planform& p, const LiftingSurfaceMesh& mesh,
                                    const std::vector<double>& cp_lower, const std::vector<double>& cp_upper,
                                    const std::vector<double>& theta_lower, const std::vector<double>& theta_upper,
                                    const FlightCondition& flight, double mach, double gamma, double reference_length);

}  // namespace hypan::engine
