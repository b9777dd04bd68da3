#include "hypan/engine/viscous/viscous_crossflow.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "hypan/engine/core/errors.h"

namespace hypan::engine {
namespace {

// Piecewise-linear through (xs, ys), xs increasing, held at the end values outside them.
template <std::size_t N>
double HeldLinear(const std::array<double, N>& xs, const std::array<double, N>& ys, double x) {
  if (!(x > xs.front())) return ys.front();
  if (x >= xs.back()) return ys.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin());
  const double w = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
  return (1 - w) * ys[i - 1] + w * ys[i];
}

// The readings of TR R-474's figures (docs/viscous.md names where they were read).
// Fig. 1: C_dn of a circular cylinder, subcritical Reynolds number, against M_n.
constexpr std::array<double, 26> kDragMach{0.0, 0.2, 0.3, 0.35, 0.4, 0.45, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1,
                                           1.2, 1.4, 1.5, 1.6,  1.8, 2.0,  2.4, 2.8, 3.2, 3.6, 4.0, 4.4, 4.8};
constexpr std::array<double, 26> kDrag{1.20,  1.20,  1.21,  1.237, 1.271, 1.305, 1.334, 1.458, 1.552,
                                       1.515, 1.560, 1.985, 1.785, 1.676, 1.555, 1.530, 1.489, 1.440,
                                       1.403, 1.363, 1.336, 1.320, 1.305, 1.285, 1.272, 1.266};
// η C_dn of Jorgensen's bodies of fineness 10 and 12: at 0, Fig. 4's η for them (0.69) times 1.2;
// at 0.4, Fig. 6's η times Fig. 1's C_dn; 0.5 to 1.6, Fig. 5's faired curve (back-computed by
// Jorgensen from their measured normal force at 45–60°); from 1.8, Fig. 1's C_dn with η = 1
// (p. 17: beyond the range of Fig. 6 η "probably can be assumed to be unity").
constexpr std::array<double, 21> kProductMach{0.0, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4,
                                              1.6, 1.8, 2.0, 2.4, 2.8, 3.2, 3.6, 4.0, 4.4, 4.8};
constexpr std::array<double, 21> kProduct{0.828, 0.911, 1.08,  1.20,  1.33,  1.52,  1.55,  1.52,  1.63,  1.61, 1.51,
                                          1.46,  1.440, 1.403, 1.363, 1.336, 1.320, 1.305, 1.285, 1.272, 1.266};
constexpr double kReferenceEta = 0.69;  // Fig. 4's η at low M_n for those bodies
// Fig. 6: η of those bodies against M_n, to 0.8, where it has reached 1 (0.994).
constexpr std::array<double, 6> kEtaMach{0.0, 0.4, 0.5, 0.6, 0.7, 0.8};
constexpr std::array<double, 6> kEta{kReferenceEta, 0.717, 0.804, 0.815, 0.845, 1.0};
// Fig. 4: η of a finite circular cylinder at low M_n (crossflow Re 88,000) against length/diameter.
constexpr std::array<double, 12> kFineness{2, 4, 6, 8, 10, 12, 15, 20, 25, 30, 35, 40};
constexpr std::array<double, 12> kEtaLow{0.577, 0.607, 0.643, 0.668, 0.685, 0.701,
                                         0.724, 0.753, 0.775, 0.795, 0.805, 0.815};

}  // namespace

double CylinderCrossflowDrag(double crossflow_mach) { return HeldLinear(kDragMach, kDrag, crossflow_mach); }

double CrossflowForceFactor(double fineness, double crossflow_mach) {
  // How far Fig. 6's η has gone from its low-speed value to 1: the share of the length effect
  // (the flow escaping round the ends) that the faster crossflow has removed.
  const double risen = (HeldLinear(kEtaMach, kEta, crossflow_mach) - kReferenceEta) / (1 - kReferenceEta);
  const double length_effect = kDrag.front() * (HeldLinear(kFineness, kEtaLow, fineness) - kReferenceEta);
  return HeldLinear(kProductMach, kProduct, crossflow_mach) + length_effect * (1 - std::clamp(risen, 0.0, 1.0));
}

CrossflowBody MeasureCrossflowBody(const Panels& p, const std::vector<bool>& wetted) {
  auto on = [&](std::size_t i) { return wetted[static_cast<std::size_t>(p.component[i])]; };
  double x0 = INFINITY, x1 = -INFINITY;
  for (std::size_t i = 0; i < p.count; ++i)
    if (on(i))
      for (const auto* v : {&p.v0, &p.v1, &p.v2}) x0 = std::min(x0, (*v)[0][i]), x1 = std::max(x1, (*v)[0][i]);
  if (!(x1 >= x0)) throw InputError("crossflow", "the body has no wetted panels for the viscous crossflow");
  // The diameter slice by slice along x, each about its own centre line (a bent nose's axis turns),
  // the y = 0 plane on a half body.
  constexpr std::size_t kSlices = 200;
  auto slice = [&](std::size_t i) {
    const double t = x1 > x0 ? (p.centroid[0][i] - x0) / (x1 - x0) : 0.0;
    return std::min(kSlices - 1, static_cast<std::size_t>(std::max(0.0, t) * kSlices));
  };
  std::vector<double> area(kSlices, 0), radius(kSlices, 0);
  std::vector<Eigen::Vector2d> centre(kSlices, Eigen::Vector2d::Zero());
  for (std::size_t i = 0; i < p.count; ++i)
    if (on(i)) {
      area[slice(i)] += p.area[i];
      centre[slice(i)] += p.area[i] * Eigen::Vector2d(p.mirror_y ? 0.0 : p.centroid[1][i], p.centroid[2][i]);
    }
  for (std::size_t k = 0; k < kSlices; ++k)
    if (area[k] > 0) centre[k] /= area[k];
  double diameter = 0;
  for (std::size_t i = 0; i < p.count; ++i)
    if (on(i))
      for (const auto* v : {&p.v0, &p.v1, &p.v2})
        diameter = std::max(diameter, 2 * (Eigen::Vector2d((*v)[1][i], (*v)[2][i]) - centre[slice(i)]).norm());
  return {x1 - x0, diameter};
}

ViscousCrossflow ComputeViscousCrossflow(const Panels& p, const Eigen::Vector3d& flow, double mach,
                                         const CrossflowBody& body, const std::vector<bool>& wetted) {
  ViscousCrossflow c;
  c.traction.assign(p.count, Eigen::Vector3d::Zero());
  const Eigen::Vector3d v = flow.normalized();
  const Eigen::Vector3d across(0, v.y(), v.z());  // |across| = sin σ
  const double s = across.norm();
  c.incidence = std::atan2(s, v.x());
  c.crossflow_mach = mach * s;
  c.factor = CrossflowForceFactor(body.fineness(), c.crossflow_mach);
  if (!(s > 0)) return c;
  const Eigen::Vector3d along = across / s;
  // Half of |n·ĉ| A over a closed surface is its area projected on the plane normal to ĉ.
  for (std::size_t i = 0; i < p.count; ++i)
    if (wetted[static_cast<std::size_t>(p.component[i])])
      c.traction[i] = (0.5 * c.factor * s * s * std::abs(p.Normal(i).dot(along))) * along;
  return c;
}

}  // namespace hypan::engine
