#include "hypan/engine/viscous/boundary_layer_model.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "hypan/engine/core/errors.h"
#include "hypan/engine/gas/perfect_gas.h"

namespace hypan::engine {

void CheckFlightCondition(const FlightCondition& flight) {
  if (!(flight.reynolds_number > 0) || !std::isfinite(flight.reynolds_number))
    throw InputError("reynolds_number", fmt::format("Reynolds number {} (must be > 0)", flight.reynolds_number));
  if (!(flight.temperature_k > 0) || !std::isfinite(flight.temperature_k))
    throw InputError("temperature_k", fmt::format("free-stream temperature {} K (must be > 0)", flight.temperature_k));
  if (!(flight.wall_temperature_ratio > 0) || !std::isfinite(flight.wall_temperature_ratio))
    throw InputError("wall_temperature_ratio",
                     fmt::format("wall temperature ratio {} (must be > 0)", flight.wall_temperature_ratio));
}

BoundaryLayerModel::BoundaryLayerModel(const FlightCondition& flight, double mach, double gamma,
                                       double edge_total_pressure, double reference_length)
    : flight_(flight),
      mach_(mach),
      gamma_(gamma),
      p0e_(edge_total_pressure / IsentropicPressureRatio(mach, gamma)),  // p0_e / p∞
      re_unit_(flight.reynolds_number / reference_length) {}             // per length unit

std::optional<LocalLayer> BoundaryLayerModel::At(double cp, double s, double x_laminar, double x_turbulent) const {
  const double m2 = mach_ * mach_, h = 0.5 * (gamma_ - 1);
  LocalLayer l;
  l.pe = std::max(1 + 0.5 * gamma_ * m2 * cp, 1e-12);
  const double me = MachFromIsentropicPressureRatio(l.pe / p0e_, gamma_);
  if (!(me > 0)) return std::nullopt;
  const double te = (1 + h * m2) / (1 + h * me * me);                 // T_e / T∞, total enthalpy kept
  const double mass_flux = l.pe / te * (me / mach_) * std::sqrt(te);  // ρ_e u_e / (ρ∞ u∞)
  const double re_factor = re_unit_ * mass_flux / SutherlandRatio(te * flight_.temperature_k, flight_.temperature_k);
  const bool turbulent =
      flight_.transition == FlightCondition::Transition::kTurbulent ||
      (flight_.transition == FlightCondition::Transition::kReynolds && re_factor * s >= flight_.transition_reynolds);
  l.layer = turbulent ? BoundaryLayer::kTurbulent : BoundaryLayer::kLaminar;
  l.x_eff = turbulent ? x_turbulent : x_laminar;
  l.re_x = re_factor * l.x_eff;
  if (!(l.re_x > 0)) return std::nullopt;
  l.edge = {me, te * flight_.temperature_k,
            flight_.wall_temperature_ratio * AdiabaticWallRatio(l.layer, me, gamma_) * te * flight_.temperature_k,
            gamma_};
  return l;
}

}  // namespace hypan::engine
