#include "hypan/engine/lifting/flat_plate.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hypan/engine/core/errors.h"
#include "hypan/engine/gas/perfect_gas.h"

namespace hypan::engine {
namespace {

// Below this turning angle the exact pressures lose their digits to the subtraction p/p∞ − 1;
// their ratio to linear theory is then 1 to within the angle.
constexpr double kSmallAngle = 1e-7;

}  // namespace

double ExactWedgePressure(double mach, double theta, double gamma) {
  if (theta == 0) return 0;
  const double q = 0.5 * gamma * mach * mach;  // dynamic pressure over p∞
  if (theta > 0) {
    const double wave = WedgeWeakShockAngle(mach, theta, gamma);
    if (!std::isfinite(wave))
      throw CaseError(
          fmt::format("a surface turned {:.3f} deg into the stream detaches its shock at M = {:g} "
                      "(beyond {:.3f} deg): outside the attached-shock range of the lifting-surface "
                      "correction",
                      theta * 180 / std::numbers::pi, mach, MaxWedgeDeflection(mach, gamma) * 180 / std::numbers::pi));
    return (SolveObliqueShock(mach, wave, gamma).pressure_ratio - 1) / q;
  }
  const double m_lee = MachFromPrandtlMeyer(PrandtlMeyerAngle(mach, gamma) - theta, gamma);
  if (!std::isfinite(m_lee)) return -1 / q;  // expanded to the vacuum
  return (IsentropicPressureRatio(m_lee, gamma) / IsentropicPressureRatio(mach, gamma) - 1) / q;
}

double WedgePressureRatio(double mach, double theta, double gamma) {
  if (std::abs(theta) < kSmallAngle) return 1;
  return ExactWedgePressure(mach, theta, gamma) / (2 * theta / std::sqrt(mach * mach - 1));
}

double WedgeSlopeRatio(double mach, double theta, double gamma) {
  constexpr double h = 1e-5;
  const double slope =
      (ExactWedgePressure(mach, theta + h, gamma) - ExactWedgePressure(mach, theta - h, gamma)) / (2 * h);
  return slope / (2 / std::sqrt(mach * mach - 1));
}

double ShockExpansionPlateLift(double mach, double a, double gamma) {
  const double t = std::abs(a);
  return std::copysign(ExactWedgePressure(mach, t, gamma) - ExactWedgePressure(mach, -t, gamma), a);
}

double PlateLiftRatio(double mach, double a, double gamma) {
  if (std::abs(a) < kSmallAngle) return 1;
  return ShockExpansionPlateLift(mach, a, gamma) / (4 * a / std::sqrt(mach * mach - 1));
}

}  // namespace hypan::engine
