#include "hypan/kernels/harmonic_influence.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "hypan/kernels/point3_ops.h"

namespace hypan::kernels {
namespace {

using vec::G;
using vec::GDot;
using vec::Sub;

Point3 Mid(const Point3& u, const Point3& v) { return {0.5 * (u.x + v.x), 0.5 * (u.y + v.y), 0.5 * (u.z + v.z)}; }
Point3 Centroid(const Point3& a, const Point3& b, const Point3& c) {
  return {(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3};
}

struct SubTriangle {
  Point3 a, b, c;
  bool inside;  // holds the control point (self panel only)
  int level;
};

// Estimated max |C(R²) - linear fit| on a triangle: ½ max|C''| (Δs/2)² with Δs the spread of
// s = R² over the vertices about the centroid, and |f''(z)| <= 1/(12 + 4z) for z = μ² s >= 0
// (1/12 at 0, ~1/(4z) for large z).
double ExpansionErrorEstimate(double mu, const SubTriangle& t, const Point3& p, double B, double s_c) {
  double spread = 0, s_min = s_c;
  for (const Point3* v : {&t.a, &t.b, &t.c}) {
    const Point3 d = Sub(p, *v);
    const double s = GDot(d, d, B);
    spread = std::max(spread, std::abs(s - s_c));
    s_min = std::min(s_min, s);
  }
  const double mu2 = mu * mu, z_min = mu2 * std::max(s_min, 0.0);
  return mu2 * mu2 / (12 + 4 * z_min) * spread * spread / 8;
}

}  // namespace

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
  // Depth-first over the subdivision; the central child of a midpoint split shares its parent's
  // centroid, so the control point stays inside the "inside" chain.
  std::array<SubTriangle, 64> stack;
  int top = 0;
  stack[top++] = {a, b, c, self, 0};
  while (top > 0) {
    const SubTriangle t = stack[--top];
    const Point3 qc = Centroid(t.a, t.b, t.c);
    const Point3 dc = Sub(p, qc);
    const double s_c = GDot(dc, dc, B);
    if (mu != 0 && t.level < options.max_level && top + 4 <= static_cast<int>(stack.size()) &&
        ExpansionErrorEstimate(mu, t, p, B, s_c) > options.tolerance) {
      const Point3 ab = Mid(t.a, t.b), bc = Mid(t.b, t.c), ca = Mid(t.c, t.a);
      const int l = t.level + 1;
      stack[top++] = {t.a, ab, ca, false, l};
      stack[top++] = {ab, t.b, bc, false, l};
      stack[top++] = {ca, bc, t.c, false, l};
      stack[top++] = {ab, bc, ca, t.inside, l};
      continue;
    }
    // At μ = 0 the steady kernel itself: no R-moments, C = 1.
    const SourceMoments m = TriangleSourceMoments(f, t.a, t.b, t.c, p, self, t.inside, mu != 0);
    ++out.triangles;
    if (mu == 0) {
      out.psi += m.H1;
      out.grad = m.grad_H1;
      continue;
    }
    const CosOfRoot cr = EvaluateCosOfRoot(mu, s_c);
    const double w0 = cr.c0 - cr.c1 * s_c;
    const double w2 = cr.c2 * (m.Hm1 - s_c * m.H1);
    const Point3 gD = G(m.D, B);    // ∇H_-1 = -G D
    const Point3 gs = G(dc, B);     // ∇s_c / 2
    out.psi += w0 * m.H1 + cr.c1 * m.Hm1;
    out.grad.x += w0 * m.grad_H1.x - cr.c1 * gD.x + 2 * w2 * gs.x;
    out.grad.y += w0 * m.grad_H1.y - cr.c1 * gD.y + 2 * w2 * gs.y;
    out.grad.z += w0 * m.grad_H1.z - cr.c1 * gD.z + 2 * w2 * gs.z;
  }
  return out;
}

}  // namespace hypan::kernels
