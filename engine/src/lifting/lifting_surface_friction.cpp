#include "hypan/engine/lifting/lifting_surface_friction.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "hypan/engine/gas/perfect_gas.h"
#include "hypan/engine/viscous/boundary_layer_model.h"
#include "hypan/engine/viscous/skin_friction.h"

namespace hypan::engine {
namespace {

// The planform's leading edge x at span position y (linear between stations).
double LeadingEdgeX(const Planform& p, double y) {
  const auto& s = p.stations;
  if (y <= s.front().y) return s.front().x_le;
  for (std::size_t i = 1; i < s.size(); ++i)
    if (y <= s[i].y) {
      const double t = (y - s[i - 1].y) / (s[i].y - s[i - 1].y);
      return s[i - 1].x_le + t * (s[i].x_le - s[i - 1].x_le);
    }
  return s.back().x_le;
}

}  // namespace

double LeadingEdgeTotalPressureRatio(double mach, double theta, double gamma) {
  if (!(theta > 0)) return 1;                                // an expansion (or no turn): isentropic
  const double free = IsentropicPressureRatio(mach, gamma);  // p∞/p0∞
  const double wave = WedgeWeakShockAngle(mach, theta, gamma);
  if (!std::isfinite(wave))  // detached: the normal shock ahead of the edge
    return (1 + 0.5 * gamma * mach * mach * StagnationPressureCoefficient(mach, gamma)) * free;
  const ObliqueShock s = SolveObliqueShock(mach, wave, gamma);
  return s.pressure_ratio * free / IsentropicPressureRatio(s.downstream_mach, gamma);
}

SideFriction LiftingSurfaceFriction(const Planform& p, const LiftingSurfaceMesh& mesh,
                                    const std::vector<double>& cp_lower, const std::vector<double>& cp_upper,
                                    const std::vector<double>& theta_lower, const std::vector<double>& theta_upper,
                                    const FlightCondition& flight, double mach, double gamma, double reference_length) {
  CheckFlightCondition(flight);
  const std::size_t n = mesh.surface.size();
  SideFriction out{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  // The chordwise integral of τ_w over the quad: 2 q_e (θ(x1) − θ(x0)) by the momentum integral
  // of a plate whose edge state is the quad's, the layer chosen at the quad's mid-chord.
  auto side = [&](double cp, double theta, double x0, double x1, double width) {
    const BoundaryLayerModel model(flight, mach, gamma, LeadingEdgeTotalPressureRatio(mach, theta, gamma),
                                   reference_length);
    const double s_mid = 0.5 * (x0 + x1);
    auto momentum = [&](double x) {
      if (!(x > 0)) return 0.0;
      const std::optional<LocalLayer> mid = model.At(cp, s_mid, x, x);
      if (!mid) return 0.0;
      return FlatPlateMomentumThickness(mid->layer, mid->edge, mid->re_x) * x;
    };
    const std::optional<LocalLayer> l = model.At(cp, s_mid, s_mid, s_mid);
    if (!l) return 0.0;
    const double qe = l->pe * l->edge.mach * l->edge.mach / (mach * mach);  // q_e / q∞ = (p_e/p∞)(M_e/M)²
    return 2 * qe * (momentum(x1) - momentum(x0)) * width;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const StripQuad& q = mesh.surface[i];
    const double y = 0.5 * (q.y0 + q.y1), x_le = LeadingEdgeX(p, y);
    const double x0 = std::max(0.5 * (q.xa0 + q.xa1) - x_le, 0.0), x1 = std::max(0.5 * (q.xb0 + q.xb1) - x_le, 0.0);
    const double width = q.y1 - q.y0;
    out.lower[i] = side(cp_lower[i], theta_lower[i], x0, x1, width);
    out.upper[i] = side(cp_upper[i], theta_upper[i], x0, x1, width);
  }
  return out;
}

}  // namespace hypan::engine
