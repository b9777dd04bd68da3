#include "hypan/batch/flight_condition.h"

#include "hypan/engine/gas/standard_atmosphere.h"

namespace hypan::batch {

engine::FlightCondition FlightConditionOf(const FlightSpec& f) {
  engine::FlightCondition c;
  if (f.altitude_m) {
    const engine::AtmosphereState a = engine::StandardAtmosphere(*f.altitude_m);
    c.reynolds_per_mach = a.density_kg_m3 * a.speed_of_sound_m_s * f.reference_length_m.value_or(0) / a.viscosity_pa_s;
    c.temperature_k = a.temperature_k;
  } else {
    c.reynolds_number = f.reynolds_number.value_or(0);
    c.temperature_k = f.temperature_k.value_or(kDefaultTemperatureK);
  }
  c.wall_temperature_ratio = f.wall_temperature_ratio;
  c.transition = f.transition == "laminar"    ? engine::FlightCondition::Transition::kLaminar
                 : f.transition == "reynolds" ? engine::FlightCondition::Transition::kReynolds
                                              : engine::FlightCondition::Transition::kTurbulent;
  c.transition_reynolds = f.transition_reynolds;
  return c;
}

}  // namespace hypan::batch
