#pragma once
// Steady linear supersonic influence integrals of a flat triangular panel on a point P: the
// constant-source integral H1 and the doublet integral hH3 (docs/influence.md; derived and verified
// against a quadrature oracle in tests/unit/supersonic_influence_test.cpp).
//
// Physical wind axes (x along the free stream), B = sqrt(M^2 - 1). The integration region is the
// part of the panel inside the upstream Mach cone of P, the same set as PointInCone with
// tolerance 0 (mach_cone.h):  xi = P.x - Q.x >= 0  and  xi^2 >= B^2 |(Q - P)_yz|^2.
//
//   H1(P)  = ∫∫_{panel ∩ cone} dS / R,   R^2 = (xP - xQ)^2 - B^2 ((yP - yQ)^2 + (zP - zQ)^2),
//            dS the physical area element.
//   hH3(P) = ∂H1_loc/∂h, the finite part of ∫∫ h R^-3 dξ dη in local coordinates (below);
//            dimensionless, odd in h, with one-sided limits -π·sign(h) just above/below the panel
//            interior (a jump of -2π) and 0 beside it.
//
// Local coordinates (subinclined panel, q = 1 - M^2 n_x^2 > 0): with G = diag(1, -B^2, -B^2),
// e1 (downstream) and e2 span the panel plane with e1ᵀGe1 = 1, e2ᵀGe2 = -1, e1ᵀGe2 = 0;
// ξ = e1ᵀG(Q - P), η = -e2ᵀG(Q - P) and h = B n·(P - a)/sqrt(q). Then R^2 = ξ^2 - η^2 - h^2
// exactly (the local R is the physical R), upstream is ξ < 0, dS = J dξ dη with
// J = 1/(B sqrt(q)), so H1 = J·H1_loc. Moving P by δ along ConormalStep(frame) raises its
// Euclidean height n·(P - a) by δ and leaves ξ, η of every panel point unchanged, so
//   dH1/dδ = hH3 / q.
//
// Control points on the panel itself: H1 is continuous there, but hH3 takes the one-sided value
// for the sign of the computed h (round-off decides when P is "exactly" on the panel), so offset
// P to the side wanted, or use IntegrateLocalTriangle with h chosen.
//
// Only subinclined panels are computed; superinclined (q < 0), Mach-inclined (|q| tiny) and
// degenerate (zero-area) panels are reported by status, with NaN values.
#include <array>

#include "hypan/kernels/mach_cone.h"

namespace hypan::kernels {

enum class PanelInclination { kSubinclined, kSuperinclined, kMachInclined, kDegenerate };

// |q| at or below this counts as Mach-inclined: J = 1/(B sqrt q) and the local map blow up there.
inline constexpr double kMachInclinedTolerance = 1e-12;

struct LocalPoint2 {
  double xi, eta;
};

// Integrals over a triangle in local coordinates: vertices relative to P's local projection
// (ξ = η = 0), P at height h. Edge i runs from v[i] to v[(i + 1) % 3]; either orientation.
struct LocalTriangleIntegrals {
  double H1 = 0;              // ∫∫_{DoD} dξ dη / R
  double hH3 = 0;             // ∂H1/∂h; 0 at h == 0 exactly (the mean of the one-sided limits)
  std::array<double, 3> F1{};  // ∫ ds / R over the DoD part of edge i (local arc length)
  std::array<double, 3> a{};   // signed distance to edge i's line, > 0 when P's projection is inside
  std::array<double, 3> b{};   // edge parameter ν_ξ^2 - ν_η^2: > 0 supersonic, < 0 subsonic edge
  std::array<LocalPoint2, 3> nu{};  // outward unit normal of edge i in (ξ, η)
  // With r_moments only (the harmonic kernel's expansion, harmonic_influence.h):
  std::array<double, 3> Fm1{};  // ∫ R ds over the DoD part of edge i
  double Hm1 = 0;               // ∫∫_{DoD} R dξ dη = (Σ a_i Fm1_i - h^2 H1) / 3
};
// Satisfies the identity H1 = Σ a_i F1_i + h·hH3 of the panel integrals by construction.
// In-plane derivatives: translating the triangle by δ along a unit in-plane direction e (P and
// its cone fixed) changes H1 by δ Σ_i (ν_i·e) F1_i — the cone is fixed, so only the edges move,
// and 1/R is integrable along them.
// With r_moments also the R-moments Fm1 and Hm1 (the first moments follow from them:
// ∫∫ ξ/R = Σ ν_ξ Fm1 and ∫∫ η/R = -Σ ν_η Fm1, since ∂R/∂ξ = ξ/R, ∂R/∂η = -η/R and R = 0 on the
// cone).
LocalTriangleIntegrals IntegrateLocalTriangle(const std::array<LocalPoint2, 3>& v, double h, bool r_moments = false);

struct SupersonicPanelFrame {
  PanelInclination status = PanelInclination::kDegenerate;
  Point3 n{0, 0, 0}, e1{0, 0, 0}, e2{0, 0, 0};  // unit normal ((b-a)×(c-a)), local basis
  double q = 0, J = 0, B = 0;
};
SupersonicPanelFrame MakeSupersonicPanelFrame(const Point3& a, const Point3& b, const Point3& c, double B);

struct LocalPosition {
  std::array<LocalPoint2, 3> v;  // the panel's vertices (a, b, c) relative to P
  double h;                      // P's local height
};
LocalPosition ToLocal(const SupersonicPanelFrame& f, const Point3& a, const Point3& b, const Point3& c,
                      const Point3& p);

// (1/q)(-B^2 n_x, n_y, n_z): the direction G^-1 n, G-orthogonal to the panel, scaled so that
// n·step = 1.
Point3 ConormalStep(const SupersonicPanelFrame& f);

struct SupersonicInfluence {
  PanelInclination status = PanelInclination::kDegenerate;
  double H1 = 0;   // physical ∫∫ dS / R
  double hH3 = 0;  // local doublet integral (dimensionless)
  double q = 0;    // 1 - M^2 n_x^2
};
SupersonicInfluence SupersonicTriangleInfluence(const Point3& a, const Point3& b, const Point3& c, const Point3& p,
                                                double B);

// The gradient of H1 with respect to the receiving point P, in physical axes (the velocity
// influence of a unit source density is -∇H1/2π). Moving P moves every vertex by the opposite
// local displacement, so with A = Σ ν_i F1_i (the translation derivative above)
//   ∇_P H1 = J [-A_ξ G e1 + A_η G e2 + hH3 (B/√q) n],   G = diag(1, -B^2, -B^2).
// `side`: 0 evaluates hH3 at P as given; +1 / -1 put P on the panel (h = 0) and take the
// one-sided limit above / below it (P's projection must be inside the panel: a control point).
struct SupersonicSourceGradient {
  PanelInclination status = PanelInclination::kDegenerate;
  Point3 grad{0, 0, 0};  // ∇_P H1
  double hH3 = 0;
};
SupersonicSourceGradient SourceGradient(const SupersonicPanelFrame& frame, const Point3& a, const Point3& b,
                                        const Point3& c, const Point3& p, int side = 0);

// The gradient formula above from the local integrals of P's position and the hH3 to use.
Point3 SourceGradientFromEdges(const SupersonicPanelFrame& frame, const LocalTriangleIntegrals& li, double hH3);

}  // namespace hypan::kernels
