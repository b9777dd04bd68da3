#pragma once
// The exact two-dimensional surface pressures of shock-expansion theory in a perfect gas: a plane
// surface turned into the stream carries the attached oblique shock's pressure, one turned away
// the Prandtl–Meyer expansion's; a flat plate at incidence has one of each, with no wave
// interaction on it. The lifting surfaces' local hypersonic correction (docs/lifting-surfaces.md)
// divides them by linear theory's Cp = 2θ/β.
namespace hypan::engine {

// Cp of a plane surface turned by θ [rad] into the stream (θ > 0: oblique shock; θ < 0:
// expansion, the vacuum limit −2/(γM²) beyond ν_max; 0 at θ = 0). Throws CaseError when θ exceeds
// the wedge shock's detachment angle at this Mach number.
double ExactWedgePressure(double mach, double theta, double gamma);

// ExactWedgePressure / (2θ/β): 1 in the limit θ -> 0 (linear theory is the small-angle limit of
// the exact surface pressure at every supersonic Mach number).
double WedgePressureRatio(double mach, double theta, double gamma);

// dCp/dθ of ExactWedgePressure (central difference, step 1e-5 rad) over linear theory's 2/β: the
// factor of a small harmonic change of the turning angle about θ (1 at θ = 0). Throws CaseError
// where θ + 1e-5 is beyond the detachment.
double WedgeSlopeRatio(double mach, double theta, double gamma);

// The flat plate at incidence a [rad]: ΔCp = Cp_windward − Cp_leeward (odd in a), and its ratio to
// linear theory's 4a/β (1 as a -> 0). Throws CaseError beyond the shock's detachment.
double ShockExpansionPlateLift(double mach, double a, double gamma);
double PlateLiftRatio(double mach, double a, double gamma);

}  // namespace hypan::engine
