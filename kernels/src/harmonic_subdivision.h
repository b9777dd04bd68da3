#pragma once
// The sub-triangles over which the harmonic source kernel integrates a panel at P (private to
// the kernels): the panel itself or, where the estimated error of C(R²)'s linear fit exceeds the
// tolerance, its midpoint splits, depth first, up to options.max_level. The scalar kernel
// (HarmonicSourceGradient) and the lane kernel's subdivided pairs (HarmonicSourceBatch) both
// take them from here, in the same order.
#include <algorithm>
#include <array>
#include <cmath>

#include "hypan/kernels/harmonic_influence.h"
#include "hypan/kernels/point3_ops.h"

namespace hypan::kernels::detail {

inline Point3 Mid(const Point3& u, const Point3& v) { return {0.5 * (u.x + v.x), 0.5 * (u.y + v.y), 0.5 * (u.z + v.z)}; }
inline Point3 Centroid(const Point3& a, const Point3& b, const Point3& c) {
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
inline double ExpansionErrorEstimate(double mu, const SubTriangle& t, const Point3& p, double B, double s_c) {
  double spread = 0, s_min = s_c;
  for (const Point3* v : {&t.a, &t.b, &t.c}) {
    const Point3 d = vec::Sub(p, *v);
    const double s = vec::GDot(d, d, B);
    spread = std::max(spread, std::abs(s - s_c));
    s_min = std::min(s_min, s);
  }
  const double mu2 = mu * mu, z_min = mu2 * std::max(s_min, 0.0);
  return mu2 * mu2 / (12 + 4 * z_min) * spread * spread / 8;
}

// Calls leaf(sub_triangle, dc, s_c) for each sub-triangle integrated, with dc = P - its centroid
// and s_c = R²(dc); the central child of a split shares its parent's centroid, so the control
// point stays inside the "inside" chain.
template <class Leaf>
void ForEachHarmonicSubTriangle(const Point3& a, const Point3& b, const Point3& c, const Point3& p, double B, bool self,
                                double mu, const HarmonicKernelOptions& options, Leaf&& leaf) {
  std::array<SubTriangle, 64> stack;
  int top = 0;
  stack[top++] = {a, b, c, self, 0};
  while (top > 0) {
    const SubTriangle t = stack[--top];
    const Point3 dc = vec::Sub(p, Centroid(t.a, t.b, t.c));
    const double s_c = vec::GDot(dc, dc, B);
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
    leaf(t, dc, s_c);
  }
}

}  // namespace hypan::kernels::detail
