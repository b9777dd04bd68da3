#include "hypan/kernels/harmonic_influence.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "harmonic_subdivision.h"
#include "hypan/kernels/point3_ops.h"

namespace hypan::kernels {

using vec::G;

CosOfRoot EvaluateCosOfRoot(double mu, double s) {
  const double mu2 = mu * mu, z = mu2 * s;
  double f, f1, f2;
  if (std::abs(z) < 0.5) {
    constexpr int kTerms = kCosOfRootTerms;
    constexpr const std::array<double, kTerms>& t = kCosOfRootSeries;
    f = f1 = f2 = 0;
    for (int n = kTerms - 1; n >= 0; --n) f = f * z + t[n];
    for (int n = kTerms - 1; n >= 1; --n) f1 = f1 * z + n * t[n];
    for (int n = kTerms - 1; n >= 2; --n) f2 = f2 * z + n * (n - 1) * t[n];
  } else if (z > 0) {
    const double r = std::sqrt(z);
    f = std::cos(r);
    f1 = -std::sin(r) / (2 * r);
    f2 = (std::sin(r) - r * std::cos(r)) / (4 * r * r * r);
  } else {
    const double r = std::sqrt(-z);
    f = std::cosh(r);
    f1 = -std::sinh(r) / (2 * r);
    f2 = (r * std::cosh(r) - std::sinh(r)) / (4 * r * r * r);
  }
  return {f, mu2 * f1, mu2 * mu2 * f2};
}

SourceMoments TriangleSourceMoments(const SupersonicPanelFrame& f, const Point3& a, const Point3& b, const Point3& c,
                                    const Point3& p, bool coplanar, bool inside, bool r_moments) {
  SourceMoments m;
  LocalPosition loc = ToLocal(f, a, b, c, p);
  if (coplanar) loc.h = 0;
  const LocalTriangleIntegrals li = IntegrateLocalTriangle(loc.v, loc.h, r_moments);
  const double hH3 = coplanar ? (inside ? -std::numbers::pi : 0.0) : li.hH3;
  m.grad_H1 = SourceGradientFromEdges(f, li, hH3);
  m.H1 = f.J * li.H1;
  m.Hm1 = f.J * li.Hm1;
  // Q - P = ξ e1 + η e2 + (n·(Q - P)) c, c = ConormalStep; ∫∫ξ/R = Σ ν_ξ Fm1, ∫∫η/R = -Σ ν_η Fm1.
  double m_xi = 0, m_eta = 0;
  for (int i = 0; i < 3; ++i) {
    if (li.Fm1[i] == 0) continue;
    m_xi += li.nu[i].xi * li.Fm1[i];
    m_eta -= li.nu[i].eta * li.Fm1[i];
  }
  const double normal_offset = -loc.h * std::sqrt(f.q) / f.B;  // n·(Q - P)
  const Point3 cs = ConormalStep(f);
  const double hn = normal_offset * li.H1;
  m.D = {f.J * (m_xi * f.e1.x + m_eta * f.e2.x + hn * cs.x), f.J * (m_xi * f.e1.y + m_eta * f.e2.y + hn * cs.y),
         f.J * (m_xi * f.e1.z + m_eta * f.e2.z + hn * cs.z)};
  return m;
}

HarmonicSourceIntegral HarmonicSourceGradient(const SupersonicPanelFrame& f, const Point3& a, const Point3& b,
                                              const Point3& c, const Point3& p, bool self, double mu,
                                              const HarmonicKernelOptions& options) {
  HarmonicSourceIntegral out;
  out.status = f.status;
  if (f.status != PanelInclination::kSubinclined) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.psi = nan;
    out.grad = {nan, nan, nan};
    return out;
  }
  const double B = f.B;
  detail::ForEachHarmonicSubTriangle(
      a, b, c, p, B, self, mu, options, [&](const detail::SubTriangle& t, const Point3& dc, double s_c) {
        // At μ = 0 the steady kernel itself: no R-moments, C = 1.
        const SourceMoments m = TriangleSourceMoments(f, t.a, t.b, t.c, p, self, t.inside, mu != 0);
        ++out.triangles;
        if (mu == 0) {
          out.psi += m.H1;
          out.grad = m.grad_H1;
          return;
        }
        const CosOfRoot cr = EvaluateCosOfRoot(mu, s_c);
        const double w0 = cr.c0 - cr.c1 * s_c;
        const double w2 = cr.c2 * (m.Hm1 - s_c * m.H1);
        const Point3 gD = G(m.D, B);  // ∇H_-1 = -G D
        const Point3 gs = G(dc, B);   // ∇s_c / 2
        out.psi += w0 * m.H1 + cr.c1 * m.Hm1;
        out.grad.x += w0 * m.grad_H1.x - cr.c1 * gD.x + 2 * w2 * gs.x;
        out.grad.y += w0 * m.grad_H1.y - cr.c1 * gD.y + 2 * w2 * gs.y;
        out.grad.z += w0 * m.grad_H1.z - cr.c1 * gD.z + 2 * w2 * gs.z;
      });
  return out;
}

}  // namespace hypan::kernels
