#pragma once
// Harmonic (oscillatory) supersonic source influence of a flat triangle: the real integral
//   Ψ(P) = ∫∫_{panel ∩ cone} cos(μR)/R dS,   μ = k M / β²  (k on the length unit, R physical),
// and its gradient ∇_P Ψ (finite part). The complex kernel of the frequency-domain equation
// (paper Eq. 17) is cos(μR)/R · exp(-iλ(x_P - x_Q)), λ = k M²/β²; the
// panel method carries the phase exp(iλ x_Q) in its source basis (docs/unsteady-linear.md), so
// only Ψ is integrated here.
//
// Expansion (docs/unsteady-linear.md): C(s) = cos(μ√s) is entire in s = R², so on a triangle
// with centroid Q_c, s_c = R²(P - Q_c),
//   C(R²) ≈ C(s_c) + C'(s_c)(R² - s_c)
//   Ψ ≈ (C - C' s_c) H1 + C' H_-1,     H_-1 = ∫∫ R dS,
//   ∇Ψ = (C - C' s_c) ∇H1 + C' ∇H_-1 + C'' ∇s_c (H_-1 - s_c H1),
// with ∇H_-1 = -G D, D = ∫∫ (Q - P)/R dS, ∇s_c = 2 G (P - Q_c), G = diag(1, -B², -B²): every
// term from the edge integrals ∫ ds/R and ∫ R ds (supersonic_influence.h). The remainder is
// ½ C''(R² - s_c)²; a triangle whose estimate of it exceeds `tolerance` is split at its edge
// midpoints (for integration only) up to `max_level` times. At μ = 0 the result is the steady
// H1 and ∇H1 exactly (the same operations, C = 1, C' = C'' = 0).
#include <array>

#include "hypan/kernels/supersonic_influence.h"

namespace hypan::kernels {

struct HarmonicKernelOptions {
  double tolerance = 1e-4;  // estimated |error| of C over a (sub)triangle: relative error of Ψ
  int max_level = 4;        // at most 4^max_level sub-triangles per panel and point
};

// f(z) = cos(√z) = Σ t_n z^n, t_n = (-1)^n / (2n)!, for |z| < 1/2: 12 terms leave < 1e-22.
inline constexpr int kCosOfRootTerms = 12;
inline constexpr std::array<double, kCosOfRootTerms> kCosOfRootSeries = [] {
  std::array<double, kCosOfRootTerms> c{};
  c[0] = 1;
  for (int n = 1; n < kCosOfRootTerms; ++n) c[n] = -c[n - 1] / ((2.0 * n - 1) * (2.0 * n));
  return c;
}();

// C(s), C'(s), C''(s) of C(s) = cos(μ√s) (cosh(μ√-s) for s < 0), by series near s = 0.
struct CosOfRoot {
  double c0, c1, c2;
};
CosOfRoot EvaluateCosOfRoot(double mu, double s);

// Moments of one triangle at P: H1, ∇H1 (as SourceGradient), and with r_moments H_-1 and D
// (physical; zero without).
// `coplanar`: P lies in the triangle's plane (h = 0), and `inside` then selects the one-sided
// outer limit hH3 = -π (P interior to this triangle) or 0 (P beside it).
struct SourceMoments {
  double H1 = 0, Hm1 = 0;
  Point3 grad_H1{0, 0, 0};
  Point3 D{0, 0, 0};
};
SourceMoments TriangleSourceMoments(const SupersonicPanelFrame& frame, const Point3& a, const Point3& b,
                                    const Point3& c, const Point3& p, bool coplanar, bool inside,
                                    bool r_moments = true);

struct HarmonicSourceIntegral {
  PanelInclination status = PanelInclination::kDegenerate;
  double psi = 0;
  Point3 grad{0, 0, 0};  // ∇_P Ψ
  int triangles = 0;     // sub-triangles integrated
};
// `self`: P is this panel's own centroid (its control point), outer side (as SourceGradient with
// side = +1). Non-subinclined panels return their status and NaN.
HarmonicSourceIntegral HarmonicSourceGradient(const SupersonicPanelFrame& frame, const Point3& a, const Point3& b,
                                              const Point3& c, const Point3& p, bool self, double mu,
                                              const HarmonicKernelOptions& options = {});

}  // namespace hypan::kernels
