#include "hypan/engine/lifting/surface_correction.h"

#include <cmath>
#include <numbers>

#include "hypan/engine/gas/perfect_gas.h"
#include "hypan/engine/lifting/flat_plate.h"

namespace hypan::engine {

SideRatios ExactSurfaceRatios(const Planform& p, const LiftingSurfaceMesh& mesh, double mach, double gamma,
                              const std::vector<double>& incidence, const std::vector<double>& slope,
                              CorrectionKind kind) {
  SideRatios out;
  out.lower.assign(mesh.surface.size(), 1.0);
  out.upper.assign(mesh.surface.size(), 1.0);
  // The slopes' central differences step 1e-5 rad past the angle: keep clear of the detachment.
  const double margin = kind == CorrectionKind::kPressure ? 0.0 : 1e-4;
  for (std::size_t i = 0; i < mesh.surface.size(); ++i) {
    const StripQuad& q = mesh.surface[i];
    const double tan_sweep = p.LeadingEdgeTan(0.5 * (q.y0 + q.y1));
    const double cos_sweep = 1 / std::sqrt(1 + tan_sweep * tan_sweep);
    const bool swept = mach * cos_sweep > 1;  // a supersonic leading edge: the normal-plane flow
    const double m_plane = swept ? mach * cos_sweep : mach;
    const double limit = MaxWedgeDeflection(m_plane, gamma) - margin;
    // Linear theory's normal-plane angle is θ / cos Λ, the exact one t: the ratio is the exact
    // pressure at t over the linear one at θ / cos Λ (for the slopes with dt/dθ), which makes the
    // corrected swept two-dimensional pressure the exact one.
    auto pressure_ratio = [&](double theta, double t) {
      if (!swept) return WedgePressureRatio(m_plane, t, gamma);
      return theta == 0 ? 1.0 : WedgePressureRatio(m_plane, t, gamma) * t * cos_sweep / theta;
    };
    auto ratio = [&](double theta) {
      const double t = swept ? std::atan(std::tan(theta) / cos_sweep) : theta;
      if (t >= limit) {
        if (t * 180 / std::numbers::pi > out.detached_angle_deg) {
          out.detached_angle_deg = t * 180 / std::numbers::pi;
          out.detached_mach = m_plane;
        }
        return kind == CorrectionKind::kPressureDerivative ? 0.0 : 1.0;
      }
      if (kind == CorrectionKind::kPressure) return pressure_ratio(theta, t);
      if (kind == CorrectionKind::kPressureDerivative) {
        const double h = 1e-5;
        auto at = [&](double th) { return pressure_ratio(th, swept ? std::atan(std::tan(th) / cos_sweep) : th); };
        return (at(theta + h) - at(theta - h)) / (2 * h);
      }
      if (!swept) return WedgeSlopeRatio(m_plane, t, gamma);
      const double tan2 = std::tan(theta) * std::tan(theta);
      const double dt_dtheta = (1 + tan2) / cos_sweep / (1 + tan2 / (cos_sweep * cos_sweep));
      return WedgeSlopeRatio(m_plane, t, gamma) * cos_sweep * dt_dtheta;
    };
    out.lower[i] = ratio(slope[i] + incidence[i]);
    out.upper[i] = ratio(slope[i] - incidence[i]);
  }
  return out;
}

}  // namespace hypan::engine
