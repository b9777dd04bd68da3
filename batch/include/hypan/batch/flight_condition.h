#pragma once
// A job's [flow] flight condition as the engine's (a Reynolds number on the reference length, or
// an altitude of the 1976 standard atmosphere with the reference length in metres).
#include "hypan/batch/job.h"
#include "hypan/engine/viscous/surface_friction.h"

namespace hypan::batch {

// `f` must be Viscous().
engine::FlightCondition FlightConditionOf(const FlightSpec& f);

}  // namespace hypan::batch
