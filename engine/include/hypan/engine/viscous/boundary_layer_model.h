#pragma once
// The local boundary layer at a point of a wetted surface: its edge state from the surface
// pressure and the total pressure of the streamline there (total enthalpy kept), its Reynolds
// number at a running length, and the layer (laminar, turbulent, or by a transition Reynolds
// number). Shared by the panel bodies' friction (surface_friction.h) and the lifting surfaces'
// (lifting/lifting_surface_friction.h). docs/viscous.md.
#include <optional>

#include "hypan/engine/viscous/skin_friction.h"
#include "hypan/engine/viscous/surface_friction.h"

namespace hypan::engine {

// Throws InputError for a non-positive or non-finite Reynolds number, temperature or wall ratio.
void CheckFlightCondition(const FlightCondition& flight);

struct LocalLayer {
  BoundaryLayer layer = BoundaryLayer::kLaminar;
  BoundaryLayerEdge edge;
  double re_x = 0, x_eff = 0, pe = 0;  // Re at x_eff; pe: p_e / p∞
};

class BoundaryLayerModel {
 public:
  // `edge_total_pressure`: p0_e / p0∞ of the streamlines; `reference_length`: the length the
  // flight condition's Reynolds number is on, in the surface's length unit.
  BoundaryLayerModel(const FlightCondition& flight, double mach, double gamma, double edge_total_pressure,
                     double reference_length);
  // The layer at pressure `cp`, running length s (which decides a transition) and the effective
  // lengths of a laminar and a turbulent layer there; empty at a stagnation point or the start of
  // the layer (no shear).
  std::optional<LocalLayer> At(double cp, double s, double x_laminar, double x_turbulent) const;

 private:
  FlightCondition flight_;
  double mach_, gamma_, p0e_, re_unit_;
};

}  // namespace hypan::engine
