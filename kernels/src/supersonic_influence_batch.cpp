// Compiled with -fno-math-errno -fno-trapping-math -fopenmp-simd (kernels/CMakeLists.txt) so that
// GCC calls libmvec's vector atan2, log1p, cos and sin; IEEE semantics otherwise.
#include <math.h>

extern "C" {
__attribute__((simd("notinbranch"), const)) double atan2(double, double) noexcept;
__attribute__((simd("notinbranch"), const)) double log1p(double) noexcept;
__attribute__((simd("notinbranch"), const)) double cos(double) noexcept;
__attribute__((simd("notinbranch"), const)) double sin(double) noexcept;
}

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "harmonic_subdivision.h"
#include "hypan/kernels/point3_ops.h"
#include "hypan/kernels/supersonic_influence_batch.h"

namespace hypan::kernels {

void SourcePanelSet::Add(const SupersonicPanelFrame& f, const Point3& a, const Point3& b, const Point3& c) {
  frames_.push_back(f);
  a_.push_back(a);
  b_.push_back(b);
  c_.push_back(c);
  const Point3 g1 = vec::G(f.e1, f.B), g2 = vec::G(f.e2, f.B);  // each frame's own B
  ax_.push_back(a.x), ay_.push_back(a.y), az_.push_back(a.z);
  bx_.push_back(b.x), by_.push_back(b.y), bz_.push_back(b.z);
  cx_.push_back(c.x), cy_.push_back(c.y), cz_.push_back(c.z);
  g1x_.push_back(g1.x), g1y_.push_back(g1.y), g1z_.push_back(g1.z);
  g2x_.push_back(g2.x), g2y_.push_back(g2.y), g2z_.push_back(g2.z);
  nx_.push_back(f.n.x), ny_.push_back(f.n.y), nz_.push_back(f.n.z);
  J_.push_back(f.J);
  hs_.push_back(f.status == PanelInclination::kSubinclined ? f.B / std::sqrt(f.q) : 0.0);
  e1x_.push_back(f.e1.x), e1y_.push_back(f.e1.y), e1z_.push_back(f.e1.z);
  e2x_.push_back(f.e2.x), e2y_.push_back(f.e2.y), e2z_.push_back(f.e2.z);
  B_of_.push_back(f.B);
  inv_q_.push_back(f.status == PanelInclination::kSubinclined ? 1 / f.q : 0.0);
}

// Raw pointers to a set's arrays, for the lane loops (gathers by index).
struct SourcePanelArrays {
  explicit SourcePanelArrays(const SourcePanelSet& S)
      : ax(S.ax_.data()),
        ay(S.ay_.data()),
        az(S.az_.data()),
        bx(S.bx_.data()),
        by(S.by_.data()),
        bz(S.bz_.data()),
        cx(S.cx_.data()),
        cy(S.cy_.data()),
        cz(S.cz_.data()),
        g1x(S.g1x_.data()),
        g1y(S.g1y_.data()),
        g1z(S.g1z_.data()),
        g2x(S.g2x_.data()),
        g2y(S.g2y_.data()),
        g2z(S.g2z_.data()),
        e1x(S.e1x_.data()),
        e1y(S.e1y_.data()),
        e1z(S.e1z_.data()),
        e2x(S.e2x_.data()),
        e2y(S.e2y_.data()),
        e2z(S.e2z_.data()),
        nx(S.nx_.data()),
        ny(S.ny_.data()),
        nz(S.nz_.data()),
        J(S.J_.data()),
        hs(S.hs_.data()),
        B(S.B_of_.data()),
        inv_q(S.inv_q_.data()) {}
  const double *ax, *ay, *az, *bx, *by, *bz, *cx, *cy, *cz, *g1x, *g1y, *g1z, *g2x, *g2y, *g2z;
  const double *e1x, *e1y, *e1z, *e2x, *e2y, *e2z, *nx, *ny, *nz, *J, *hs, *B, *inv_q;
};

namespace {

constexpr std::size_t kChunk = 128;
constexpr std::size_t kSubStride = 16;  // doubles per sub-triangle in SourceBatchScratch::sub

// One source's vertices in P's local frame (ξ = Ge1·(Q - P), η = -Ge2·(Q - P)), its h, the
// vertices' R², and whether the triangle lies strictly inside P's upstream cone (with a margin: no
// clipping anywhere on it; then R = √R² at the vertices, else 1 as a harmless placeholder).
struct LaneTriangle {
  double x0, y0, x1, y1, x2, y2, h, r0, r1, r2, R0, R1, R2, area2, s;
  bool inside;
};
// The same for a triangle (a, b, c) in source j's plane and frame (a sub-triangle of it).
inline __attribute__((always_inline)) LaneTriangle LocalTriangleAt(const SourcePanelArrays& v, int j, double ax,
                                                                   double ay, double az, double bx, double by,
                                                                   double bz, double cx, double cy, double cz,
                                                                   double px, double py, double pz) {
  LaneTriangle t;
  const double dax = ax - px, day = ay - py, daz = az - pz;
  const double dbx = bx - px, dby = by - py, dbz = bz - pz;
  const double dcx = cx - px, dcy = cy - py, dcz = cz - pz;
  t.x0 = v.g1x[j] * dax + v.g1y[j] * day + v.g1z[j] * daz, t.y0 = -(v.g2x[j] * dax + v.g2y[j] * day + v.g2z[j] * daz);
  t.x1 = v.g1x[j] * dbx + v.g1y[j] * dby + v.g1z[j] * dbz, t.y1 = -(v.g2x[j] * dbx + v.g2y[j] * dby + v.g2z[j] * dbz);
  t.x2 = v.g1x[j] * dcx + v.g1y[j] * dcy + v.g1z[j] * dcz, t.y2 = -(v.g2x[j] * dcx + v.g2y[j] * dcy + v.g2z[j] * dcz);
  t.h = -v.hs[j] * (v.nx[j] * dax + v.ny[j] * day + v.nz[j] * daz);
  t.r0 = t.x0 * t.x0 - t.y0 * t.y0 - t.h * t.h;
  t.r1 = t.x1 * t.x1 - t.y1 * t.y1 - t.h * t.h;
  t.r2 = t.x2 * t.x2 - t.y2 * t.y2 - t.h * t.h;
  t.inside = t.x0 < 0 && t.x1 < 0 && t.x2 < 0 && t.r0 > 1e-10 * t.x0 * t.x0 && t.r1 > 1e-10 * t.x1 * t.x1 &&
             t.r2 > 1e-10 * t.x2 * t.x2;
  t.R0 = std::sqrt(t.inside ? t.r0 : 1.0), t.R1 = std::sqrt(t.inside ? t.r1 : 1.0),
  t.R2 = std::sqrt(t.inside ? t.r2 : 1.0);
  t.area2 = (t.x1 - t.x0) * (t.y2 - t.y0) - (t.y1 - t.y0) * (t.x2 - t.x0);
  t.s = t.area2 < 0 ? -1.0 : 1.0;
  return t;
}
inline __attribute__((always_inline)) LaneTriangle LocalTriangle(const SourcePanelArrays& v, int j, double px,
                                                                 double py, double pz) {
  return LocalTriangleAt(v, j, v.ax[j], v.ay[j], v.az[j], v.bx[j], v.by[j], v.bz[j], v.cx[j], v.cy[j], v.cz[j], px, py,
                         pz);
}

// One edge (x1, y1) -> (x2, y2) of a triangle with orientation s (+1 counter-clockwise), both
// ends strictly inside the cone (R1, R2 > 0): adds ν F1 to (ax, ay) and the edge's hH3 angle
// term; flags `bad` where the closed forms do not apply. Branch-free: every function is called
// on every lane and the result selected (a call under an `if` is never vectorised).
// The formulas are those of supersonic_influence.cpp (EdgeF1, EdgeAngleChange), with the traversal
// direction folded into s.
// With moments (the harmonic kernel) it also adds a F1 and a Fm1 (for H1 and H_-1) and ν Fm1
// (for D), Fm1 = ∫ R ds = ([l R] + g² F1) / (2b), flagging near-sonic edges (|b| below the
// scalar kernel's kMomentQuadratureMaxB, where that form cancels and the scalar one integrates).
constexpr double kMomentClosedFormMinB = 1e-2;

template <bool kMoments>
inline __attribute__((always_inline)) void Edge(double x1, double y1, double R1, double x2, double y2, double R2,
                                                double h, double s, double& ax, double& ay, double& angle, int& bad,
                                                double& aF1, double& aFm1, double& nxFm1, double& nyFm1) {
  const double dx = x2 - x1, dy = y2 - y1;
  const double L = std::sqrt(dx * dx + dy * dy);
  const double inv = 1.0 / (L > 0 ? L : 1.0);
  const double tx = dx * inv, ty = dy * inv;
  const double nx = s * ty, ny = -s * tx;  // outward unit normal
  const double a = nx * x1 + ny * y1;
  const double b = nx * nx - ny * ny;
  const double l1 = ny * x1 + nx * y1, l2 = ny * x2 + nx * y2;
  const double N0 = l2 * R1 - l1 * R2;
  const double N = s * N0;
  const double D = b * R1 * R2 + l1 * l2;
  const double Dsafe = D != 0 ? D : 1.0;
  const double T = N / Dsafe, z = b * T * T;
  const double series = T * (1 + z * (-1.0 / 3 + z * (1.0 / 5 + z * (-1.0 / 7 + z * (1.0 / 9 - z / 11)))));
  const double sb = std::sqrt(std::abs(b));
  const double sbsafe = sb > 0 ? sb : 1.0;
  const double at = atan2(sb * N, D) / sbsafe;  // b > 0
  const bool use_atanh = D > 0 && z > -0.25;
  const double xa = sb * T;
  const double num = std::abs(l2) + sb * R2, den = std::abs(l1) + sb * R1;
  const double den_safe = den > 0 ? den : 1.0;
  double arg = use_atanh ? 2 * xa / (1 - xa) : (num - den) / den_safe;
  arg = b < 0 ? arg : 0.0;
  const double lg = log1p(arg);
  const double sign_l = (l1 + l2) < 0 ? -1.0 : 1.0;
  const double lval = use_atanh ? 0.5 * lg / sbsafe : -s * sign_l * lg / sbsafe;
  const bool use_series = D > 0 && std::abs(z) < 1e-3;
  const double F1 = use_series ? series : (b > 0 ? at : lval);
  const bool invalid = !(L > 0) || (b == 0 && !(D > 0)) || (b < 0 && !use_atanh && !(num > 0 && den > 0)) ||
                       !(std::abs(F1) < 1e300) || (kMoments && !(std::abs(b) >= kMomentClosedFormMinB));
  bad |= invalid ? 1 : 0;
  ax += nx * F1;
  ay += ny * F1;
  const double th = atan2(h * a * N0, a * a * R1 * R2 + h * h * l1 * l2);
  angle += (h != 0 && a != 0) ? s * th : 0.0;
  if constexpr (kMoments) {
    const double bsafe = std::abs(b) >= kMomentClosedFormMinB ? b : 1.0;
    const double Fm1 = (s * (l2 * R2 - l1 * R1) + (a * a - b * h * h) * F1) / (2 * bsafe);
    aF1 += a * F1;
    aFm1 += a * Fm1;
    nxFm1 += nx * Fm1;
    nyFm1 += ny * Fm1;
  }
}

// Below this |b| the scalar kernel finds an edge's cone crossings from the polynomial in s; the
// lanes leave those edges to it (kLFormMinB in supersonic_influence.cpp).
constexpr double kClippedEdgeMinB = 1e-3;

// One edge of a triangle that P's Mach cone clips, as Edge<false> above: the DoD part of the edge
// is one interval (the cone's upstream nappe is convex), bounded by vertices or by the edge's
// crossings of the cone, where R = 0 and l = ±g (IntegrateEdge in supersonic_influence.cpp). The
// crossings are l1 + s b u = ±g (u: distance from (x1, y1)); of the three pieces they cut [0, L]
// into, the one whose midpoint is in the DoD is integrated. r1, r2: the vertices' R². Flags `bad`
// where the scalar kernel must decide: near-sonic edges, or more than one piece found (round-off).
template <bool kMoments>
inline __attribute__((always_inline)) void ClippedEdge(double x1, double y1, double r1, double x2, double y2, double r2,
                                                       double h, double s, double& ax, double& ay, double& angle,
                                                       double& bad, double& touched, double& aF1, double& aFm1,
                                                       double& nxFm1, double& nyFm1) {
  // Conditions are carried as 0/1 doubles (I): a select of one boolean on another, which && and
  // || produce here, keeps GCC from vectorising the loop.
  auto I = [](bool c) { return c ? 1.0 : 0.0; };
  const double dx = x2 - x1, dy = y2 - y1;
  const double L = std::sqrt(dx * dx + dy * dy);
  const double inv = 1.0 / (L > 0 ? L : 1.0);
  const double tx = dx * inv, ty = dy * inv;
  const double nx = s * ty, ny = -s * tx;
  const double a = nx * x1 + ny * y1;
  const double b = nx * nx - ny * ny;
  const double l1v = ny * x1 + nx * y1, l2v = ny * x2 + nx * y2;
  const double g2 = a * a - b * h * h;
  const double g = std::sqrt(g2 > 0 ? g2 : 0.0);
  const double lform = I(std::abs(b) >= kClippedEdgeMinB);
  const double slope = lform > 0 ? s * b : 1.0;  // dl/du
  const double ua = (-g - l1v) / slope, ub = (g - l1v) / slope;
  const double lo = g2 >= 0 ? (ua < ub ? ua : ub) : L, hi = g2 >= 0 ? (ua < ub ? ub : ua) : L;
  const double c_lo = lo < 0 ? 0.0 : (lo > L ? L : lo), c_hi = hi < 0 ? 0.0 : (hi > L ? L : hi);
  const double bsafe = lform > 0 ? b : 1.0;
  auto in_dod = [&](double u0, double u1) {
    const double m = 0.5 * (u0 + u1), l = l1v + s * b * m;
    return I(u1 > u0) * I(x1 + m * tx < 0) * I((g2 - l * l) / bsafe > 0);
  };
  const double p0 = in_dod(0.0, c_lo), p1 = in_dod(c_lo, c_hi), p2 = in_dod(c_hi, L), pieces = p0 + p1 + p2;
  const double one = I(pieces == 1.0);
  const double u_s = p0 > 0 ? 0.0 : (p1 > 0 ? c_lo : c_hi), u_e = p0 > 0 ? c_lo : (p1 > 0 ? c_hi : L);
  // An end strictly inside (0, L) is a crossing; else the vertex at 0 or L.
  const double root1 = I(u_s > 0) * I(u_s < L), root2 = I(u_e > 0) * I(u_e < L);
  const double lr1 = l1v + s * b * u_s, lr2 = l1v + s * b * u_e;
  const double e1l = root1 > 0 ? std::copysign(g, lr1) : (u_s > 0 ? l2v : l1v);
  const double e2l = root2 > 0 ? std::copysign(g, lr2) : (u_e > 0 ? l2v : l1v);
  const double rs = u_s > 0 ? r2 : r1, re = u_e > 0 ? r2 : r1;
  const double e1R = root1 > 0 ? 0.0 : std::sqrt(rs > 0 ? rs : 0.0);
  const double e2R = root2 > 0 ? 0.0 : std::sqrt(re > 0 ? re : 0.0);
  const double N0 = e2l * e1R - e1l * e2R;
  const double N = s * N0;
  const double D = b * e1R * e2R + e1l * e2l;
  const double Dsafe = D != 0 ? D : 1.0;
  const double T = N / Dsafe, z = b * T * T;
  const double series = T * (1 + z * (-1.0 / 3 + z * (1.0 / 5 + z * (-1.0 / 7 + z * (1.0 / 9 - z / 11)))));
  const double sb = std::sqrt(std::abs(b));
  const double sbsafe = sb > 0 ? sb : 1.0;
  const double wedge = root1 * root2 * I(b > 0);    // both ends on the cone: a Mach wedge, π/√b
  const double at_any = atan2(sb * N, D) / sbsafe;  // every call on every lane, then selected
  const double at = wedge > 0 ? std::numbers::pi / sbsafe : at_any;
  const double use_atanh = I(D > 0) * I(z > -0.25);
  const double xa = sb * T;
  const double num = std::abs(e2l) + sb * e2R, den = std::abs(e1l) + sb * e1R;
  const double den_safe = den > 0 ? den : 1.0;
  double arg = use_atanh > 0 ? 2 * xa / (1 - xa) : (num - den) / den_safe;
  arg = b < 0 ? arg : 0.0;
  const double lg = log1p(arg);
  const double sign_l = (e1l + e2l) < 0 ? -1.0 : 1.0;
  const double lval = use_atanh > 0 ? 0.5 * lg / sbsafe : -s * sign_l * lg / sbsafe;
  const double use_series = (1 - wedge) * I(D > 0) * I(std::abs(z) < 1e-3);
  const double F1raw = use_series > 0 ? series : (b > 0 ? at : lval);
  const double log_form_bad = I(b < 0) * (1 - use_atanh) * (1 - I(num > 0) * I(den > 0));
  const double near_sonic = kMoments ? I(!(std::abs(b) >= kMomentClosedFormMinB)) : 0.0;
  // An edge with no piece in the DoD adds nothing, whatever its forms would give.
  const double invalid = std::max(
      std::max(I(!(L > 0)), 1 - lform),
      std::max(I(pieces > 1.5), one * std::max(std::max(near_sonic, log_form_bad), I(!(std::abs(F1raw) < 1e300)))));
  bad = std::max(bad, invalid);
  touched = std::max(touched, one);
  const double F1 = one > 0 ? F1raw : 0.0;
  ax += nx * F1;
  ay += ny * F1;
  // The edge angle's change (EdgeAngleChange): one atan2 where an end is off the cone; both on it,
  // each end's angle is ±π/2 by the sign of its y = sign(a) h l.
  const double sg = a < 0 ? -h : h;
  auto on_cone = [](double y) { return y == 0 ? 0.0 : (y < 0 ? -std::numbers::pi / 2 : std::numbers::pi / 2); };
  const double th_any = atan2(h * a * N0, a * a * e1R * e2R + h * h * e1l * e2l);
  const double th = root1 * root2 > 0 ? on_cone(sg * e2l) - on_cone(sg * e1l) : th_any;
  angle += one * I(h != 0) * I(a != 0) > 0 ? s * th : 0.0;
  if constexpr (kMoments) {  // as Edge<true>; a crossing has R = 0
    const double bm = std::abs(b) >= kMomentClosedFormMinB ? b : 1.0;
    const double Fm1 = one > 0 ? (s * (e2l * e2R - e1l * e1R) + g2 * F1) / (2 * bm) : 0.0;
    aF1 += a * F1;
    aFm1 += a * Fm1;
    nxFm1 += nx * Fm1;
    nyFm1 += ny * Fm1;
  }
}

}  // namespace

std::size_t SourceGradientBatch(const SourcePanelSet& set, std::span<const int> idx, const Point3& p,
                                std::span<double> grad, SourceBatchScratch& scratch) {
  const SourcePanelSet& S = set;
  const SourcePanelArrays v(S);
  const double *g1x = v.g1x, *g1y = v.g1y, *g1z = v.g1z, *g2x = v.g2x, *g2y = v.g2y, *g2z = v.g2z;
  const double *nx = v.nx, *ny = v.ny, *nz = v.nz, *Jv = v.J, *hsv = v.hs;
  const double px = p.x, py = p.y, pz = p.z;
  const int* id = idx.data();
  double* out = grad.data();
  // Per chunk: each lane's state (0 done, 1 clipped by the cone, 2 for the scalar kernel), the
  // clipped lanes' positions, flags and sources, and their gradients.
  scratch.fallback.assign(3 * kChunk, 0);
  scratch.buf.assign(4 * kChunk, 0.0);
  int* bad = scratch.fallback.data();
  int* clipped = bad + kChunk;
  int* clipped_source = clipped + kChunk;
  double* clipped_grad = scratch.buf.data();  // three per lane, then the lanes' flags
  double* clipped_bad = clipped_grad + 3 * kChunk;
  std::size_t scalar = 0;
  for (std::size_t start = 0; start < idx.size(); start += kChunk) {
    const std::size_t m = std::min(kChunk, idx.size() - start);
#pragma omp simd
    for (std::size_t k = 0; k < m; ++k) {
      const int j = id[start + k];
      const LaneTriangle T = LocalTriangle(v, j, px, py, pz);
      const double x0 = T.x0, y0 = T.y0, x1 = T.x1, y1 = T.y1, x2 = T.x2, y2 = T.y2, h = T.h;
      const double R0 = T.R0, R1 = T.R1, R2 = T.R2, s = T.s;
      const bool inside = T.inside;
      const double area2 = T.area2;
      int flag = 0;
      double Ax = 0, Ay = 0, angle = 0, unused = 0;
      Edge<false>(x0, y0, R0, x1, y1, R1, h, s, Ax, Ay, angle, flag, unused, unused, unused, unused);
      Edge<false>(x1, y1, R1, x2, y2, R2, h, s, Ax, Ay, angle, flag, unused, unused, unused, unused);
      Edge<false>(x2, y2, R2, x0, y0, R0, h, s, Ax, Ay, angle, flag, unused, unused, unused, unused);
      const double hH3 = -angle, J = Jv[j], hn = hH3 * hsv[j];
      out[3 * (start + k)] = J * (-Ax * g1x[j] + Ay * g2x[j] + hn * nx[j]);
      out[3 * (start + k) + 1] = J * (-Ax * g1y[j] + Ay * g2y[j] + hn * ny[j]);
      out[3 * (start + k) + 2] = J * (-Ax * g1z[j] + Ay * g2z[j] + hn * nz[j]);
      bad[k] = area2 == 0 ? 2 : (!inside ? 1 : (flag ? 2 : 0));
    }
    // The lanes the cone clips, again over SIMD lanes with the crossings found (ClippedEdge).
    std::size_t nc = 0;
    for (std::size_t k = 0; k < m; ++k)
      if (bad[k] == 1) {
        clipped_source[nc] = id[start + k];
        clipped[nc++] = static_cast<int>(k);
      }
#pragma omp simd
    for (std::size_t c = 0; c < nc; ++c) {
      const int j = clipped_source[c];
      const LaneTriangle T = LocalTriangle(v, j, px, py, pz);
      double flag = 0, Ax = 0, Ay = 0, angle = 0;  // all double: the loop vectorises in one mode
      double u = 0;                                // no moments
      ClippedEdge<false>(T.x0, T.y0, T.r0, T.x1, T.y1, T.r1, T.h, T.s, Ax, Ay, angle, flag, u, u, u, u, u);
      ClippedEdge<false>(T.x1, T.y1, T.r1, T.x2, T.y2, T.r2, T.h, T.s, Ax, Ay, angle, flag, u, u, u, u, u);
      ClippedEdge<false>(T.x2, T.y2, T.r2, T.x0, T.y0, T.r0, T.h, T.s, Ax, Ay, angle, flag, u, u, u, u, u);
      const double hH3 = T.h != 0 ? -angle : 0.0, J = Jv[j], hn = hH3 * hsv[j];
      clipped_grad[3 * c] = J * (-Ax * g1x[j] + Ay * g2x[j] + hn * nx[j]);
      clipped_grad[3 * c + 1] = J * (-Ax * g1y[j] + Ay * g2y[j] + hn * ny[j]);
      clipped_grad[3 * c + 2] = J * (-Ax * g1z[j] + Ay * g2z[j] + hn * nz[j]);
      clipped_bad[c] = flag;
    }
    for (std::size_t c = 0; c < nc; ++c) {
      const std::size_t k = static_cast<std::size_t>(clipped[c]);
      bad[k] = clipped_bad[c] != 0 ? 2 : 0;
      for (int e = 0; e < 3; ++e) out[3 * (start + k) + e] = clipped_grad[3 * c + e];
    }
    for (std::size_t k = 0; k < m; ++k) {
      if (!bad[k]) continue;
      const int j = id[start + k];
      const SupersonicSourceGradient g = SourceGradient(S.frames_[j], S.a_[j], S.b_[j], S.c_[j], p);
      out[3 * (start + k)] = g.grad.x;
      out[3 * (start + k) + 1] = g.grad.y;
      out[3 * (start + k) + 2] = g.grad.z;
      ++scalar;
    }
  }
  return scalar;
}

void SourceGradientBatchScalar(const SourcePanelSet& set, std::span<const int> idx, const Point3& p,
                               std::span<double> grad) {
  const SourcePanelSet& S = set;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const int j = idx[k];
    const SupersonicSourceGradient g = SourceGradient(S.frames_[j], S.a_[j], S.b_[j], S.c_[j], p);
    grad[3 * k] = g.grad.x;
    grad[3 * k + 1] = g.grad.y;
    grad[3 * k + 2] = g.grad.z;
  }
}

// The sums of a triangle's edge terms with moments (Edge<true>, ClippedEdge<true>).
struct MomentSums {
  double Ax = 0, Ay = 0, angle = 0, aF1 = 0, aFm1 = 0, nxFm1 = 0, nyFm1 = 0;
  double touched = 1;  // 0: no edge has a part in the DoD (ClippedEdge), and the pair adds nothing
};

// One pair's harmonic Ψ and ∇Ψ from its edge sums: the local moments (TriangleSourceMoments), the
// frame's scale J and C(μ² R²) linearised about the centroid Q_c (HarmonicSourceGradient),
// (qx, qy, qz) = P - Q_c. Returns 1 where the lanes cannot take the pair (the linear fit's error
// above tolerance with `may_split`: it is split; or R² < 0 at the centroid with |z| >= 1/2, where C
// is a cosh), else 0.
inline __attribute__((always_inline)) double HarmonicFromSums(const SourcePanelArrays& v, int j, const LaneTriangle& T,
                                                              const MomentSums& e, double qx, double qy, double qz,
                                                              double mu_j, double tol, bool may_split, double& psi,
                                                              double& gx, double& gy, double& gz) {
  constexpr int kTerms = kCosOfRootTerms;
  constexpr const std::array<double, kTerms>& t = kCosOfRootSeries;
  const double B = v.B[j], B2 = B * B, h = T.h;
  const double hH3 = -e.angle, J = v.J[j], hn = hH3 * v.hs[j];
  const double H1 = e.aF1 + h * hH3;
  const double Hm1 = (e.aFm1 - h * h * H1) / 3;
  const double m_xi = e.nxFm1, m_eta = -e.nyFm1;
  const double gHx = J * (-e.Ax * v.g1x[j] + e.Ay * v.g2x[j] + hn * v.nx[j]);
  const double gHy = J * (-e.Ax * v.g1y[j] + e.Ay * v.g2y[j] + hn * v.ny[j]);
  const double gHz = J * (-e.Ax * v.g1z[j] + e.Ay * v.g2z[j] + hn * v.nz[j]);
  const double hsafe = v.hs[j] > 0 ? v.hs[j] : 1.0;
  const double hnD = -h / hsafe * H1, iq = v.inv_q[j];  // n·(Q - P) H1; ConormalStep = (-B² n_x, n_y, n_z)/q
  const double Dx = J * (m_xi * v.e1x[j] + m_eta * v.e2x[j] - hnD * B2 * v.nx[j] * iq);
  const double Dy = J * (m_xi * v.e1y[j] + m_eta * v.e2y[j] + hnD * v.ny[j] * iq);
  const double Dz = J * (m_xi * v.e1z[j] + m_eta * v.e2z[j] + hnD * v.nz[j] * iq);
  // C at the centroid (P - Q_c = (qx, qy, qz)), and the estimate of the linear fit's error
  // (HarmonicSourceGradient).
  const double s_c = qx * qx - B2 * (qy * qy + qz * qz);
  const double spread = std::max(std::max(std::abs(T.r0 - s_c), std::abs(T.r1 - s_c)), std::abs(T.r2 - s_c));
  const double s_min = std::min(std::min(s_c, T.r0), std::min(T.r1, T.r2));
  const double mu2 = mu_j * mu_j, z = mu2 * s_c, z_min = mu2 * std::max(s_min, 0.0);
  const double estimate = mu2 * mu2 / (12 + 4 * z_min) * spread * spread / 8;
  double f = t[kTerms - 1], f1 = (kTerms - 1) * t[kTerms - 1], f2 = (kTerms - 1) * (kTerms - 2) * t[kTerms - 1];
#pragma GCC unroll 16
  for (int n = kTerms - 2; n >= 0; --n) {  // unrolled whole, so that the lane loop vectorises
    f = f * z + t[n];
    f1 = n >= 1 ? f1 * z + n * t[n] : f1;
    f2 = n >= 2 ? f2 * z + n * (n - 1) * t[n] : f2;
  }
  // Beyond the series (z >= 1/2) C = cos r, C' = -sin r / (2r), C'' = (sin r - r cos r) / (4r³),
  // r = √z (EvaluateCosOfRoot), by libmvec's cos and sin on every lane, then selected. z <= -1/2
  // (cosh) is left to the scalar kernel.
  const bool trig = z >= 0.5;
  // sin r as cos(r - π/2): GCC would fuse cos and sin of one argument into a sincos that does not
  // vectorise (the absolute error, ~1e-16, is the round-off of r itself).
  const double r = std::sqrt(trig ? z : 1.0), cr = cos(r), sr = cos(r - std::numbers::pi / 2);
  f = trig ? cr : f;
  f1 = trig ? -sr / (2 * r) : f1;
  f2 = trig ? (sr - r * cr) / (4 * r * r * r) : f2;
  const double c0 = f, c1 = mu2 * f1, c2 = mu2 * mu2 * f2;
  const double Hs = J * H1, Hms = J * Hm1;
  const double w0 = c0 - c1 * s_c, w2 = c2 * (Hms - s_c * Hs);
  psi = w0 * Hs + c1 * Hms;
  // ∇H_-1 = -G D, ∇s_c / 2 = G (P - Q_c), G = diag(1, -B², -B²)
  gx = w0 * gHx - c1 * Dx + 2 * w2 * qx;
  gy = w0 * gHy + c1 * B2 * Dy - 2 * w2 * B2 * qy;
  gz = w0 * gHz + c1 * B2 * Dz - 2 * w2 * B2 * qz;
  const double split = mu_j != 0 && may_split && estimate > tol ? 1.0 : 0.0;
  return std::max(split, z > -0.5 || e.touched == 0 ? 0.0 : 1.0);
}

std::size_t HarmonicSourceBatch(const SourcePanelSet& set, std::span<const int> idx, const Point3& p, double mu,
                                const double* mu_of_source, const HarmonicKernelOptions& options, std::span<double> psi,
                                std::span<double> grad, std::size_t& triangles, SourceBatchScratch& scratch) {
  const SourcePanelSet& S = set;
  const SourcePanelArrays v(S);
  const double* hsv = v.hs;
  const double px = p.x, py = p.y, pz = p.z;
  const double tol = options.tolerance;
  const bool may_split = options.max_level > 0;
  const int* id = idx.data();
  // Per chunk: each lane's μ (loaded before the lane loop, which then vectorises), whether it needs
  // more than the first pass and whether the cone cuts it; the clipped lanes' positions, sources,
  // μ, results (Ψ, ∇Ψ) and flags; each split pair's lane and sub-triangles.
  scratch.fallback.assign(7 * kChunk, 0);
  scratch.buf.assign(7 * kChunk, mu);
  std::vector<double>& sub = scratch.sub;  // per sub-triangle: a, b, c, μ, then Ψ, ∇Ψ and its flag
  std::vector<int>& sub_source = scratch.sub_index;
  int* bad = scratch.fallback.data();
  int* clipped = bad + kChunk;
  int* clipped_source = clipped + kChunk;
  int* cut = clipped_source + kChunk;
  int* split_pair = cut + kChunk;  // three per split pair: its lane, first sub-triangle, count
  double* mu_lane = scratch.buf.data();
  double* clipped_mu = mu_lane + kChunk;
  double* clipped_out = clipped_mu + kChunk;  // four per lane
  double* clipped_bad = clipped_out + 4 * kChunk;
  std::size_t scalar = 0;
  for (std::size_t start = 0; start < idx.size(); start += kChunk) {
    const std::size_t m = std::min(kChunk, idx.size() - start);
    if (mu_of_source)
      for (std::size_t k = 0; k < m; ++k) mu_lane[k] = mu_of_source[id[start + k]];
#pragma omp simd
    for (std::size_t k = 0; k < m; ++k) {
      const int j = id[start + k];
      const LaneTriangle T = LocalTriangle(v, j, px, py, pz);
      int flag = T.inside && T.area2 != 0 && hsv[j] > 0 ? 0 : 1;
      MomentSums e;
      Edge<true>(T.x0, T.y0, T.R0, T.x1, T.y1, T.R1, T.h, T.s, e.Ax, e.Ay, e.angle, flag, e.aF1, e.aFm1, e.nxFm1,
                 e.nyFm1);
      Edge<true>(T.x1, T.y1, T.R1, T.x2, T.y2, T.R2, T.h, T.s, e.Ax, e.Ay, e.angle, flag, e.aF1, e.aFm1, e.nxFm1,
                 e.nyFm1);
      Edge<true>(T.x2, T.y2, T.R2, T.x0, T.y0, T.R0, T.h, T.s, e.Ax, e.Ay, e.angle, flag, e.aF1, e.aFm1, e.nxFm1,
                 e.nyFm1);
      const double more =
          HarmonicFromSums(v, j, T, e, px - (v.ax[j] + v.bx[j] + v.cx[j]) / 3, py - (v.ay[j] + v.by[j] + v.cy[j]) / 3,
                           pz - (v.az[j] + v.bz[j] + v.cz[j]) / 3, mu_lane[k], tol, may_split, psi[start + k],
                           grad[3 * (start + k)], grad[3 * (start + k) + 1], grad[3 * (start + k) + 2]);
      flag |= more > 0 ? 1 : 0;
      bad[k] = flag;
      cut[k] = T.inside ? 0 : 1;  // one condition per select: the loop keeps double-sized lanes
    }
    // The lanes the cone clips, again over SIMD lanes with the crossings found (ClippedEdge).
    std::size_t nc = 0;
    for (std::size_t k = 0; k < m; ++k)
      if (bad[k] && cut[k]) {
        clipped_source[nc] = id[start + k];
        clipped_mu[nc] = mu_lane[k];
        clipped[nc++] = static_cast<int>(k);
      }
#pragma omp simd
    for (std::size_t c = 0; c < nc; ++c) {
      const int j = clipped_source[c];
      const LaneTriangle T = LocalTriangle(v, j, px, py, pz);
      double flag = T.area2 != 0 ? 0.0 : 1.0;
      flag = hsv[j] > 0 ? flag : 1.0;
      MomentSums e;
      e.touched = 0;
      ClippedEdge<true>(T.x0, T.y0, T.r0, T.x1, T.y1, T.r1, T.h, T.s, e.Ax, e.Ay, e.angle, flag, e.touched, e.aF1,
                        e.aFm1, e.nxFm1, e.nyFm1);
      ClippedEdge<true>(T.x1, T.y1, T.r1, T.x2, T.y2, T.r2, T.h, T.s, e.Ax, e.Ay, e.angle, flag, e.touched, e.aF1,
                        e.aFm1, e.nxFm1, e.nyFm1);
      ClippedEdge<true>(T.x2, T.y2, T.r2, T.x0, T.y0, T.r0, T.h, T.s, e.Ax, e.Ay, e.angle, flag, e.touched, e.aF1,
                        e.aFm1, e.nxFm1, e.nyFm1);
      e.angle = T.h != 0 ? e.angle : 0.0;
      const double more =
          HarmonicFromSums(v, j, T, e, px - (v.ax[j] + v.bx[j] + v.cx[j]) / 3, py - (v.ay[j] + v.by[j] + v.cy[j]) / 3,
                           pz - (v.az[j] + v.bz[j] + v.cz[j]) / 3, clipped_mu[c], tol, may_split, clipped_out[4 * c],
                           clipped_out[4 * c + 1], clipped_out[4 * c + 2], clipped_out[4 * c + 3]);
      clipped_bad[c] = std::max(flag, more);
    }
    for (std::size_t c = 0; c < nc; ++c) {
      const std::size_t k = static_cast<std::size_t>(clipped[c]);
      bad[k] = clipped_bad[c] != 0 ? 2 : 0;
      psi[start + k] = clipped_out[4 * c];
      for (int d = 0; d < 3; ++d) grad[3 * (start + k) + d] = clipped_out[4 * c + 1 + d];
    }
    triangles += m;
    auto scalar_pair = [&](std::size_t k) {
      const int j = id[start + k];
      const HarmonicSourceIntegral r = HarmonicSourceGradient(S.frames_[j], S.a_[j], S.b_[j], S.c_[j], p, false,
                                                              mu_of_source ? mu_of_source[j] : mu, options);
      psi[start + k] = r.psi;
      grad[3 * (start + k)] = r.grad.x;
      grad[3 * (start + k) + 1] = r.grad.y;
      grad[3 * (start + k) + 2] = r.grad.z;
      triangles += static_cast<std::size_t>(r.triangles) - 1;
      ++scalar;
    };
    // Pairs that the error estimate splits: their sub-triangles, the scalar kernel's in its order
    // (detail::ForEachHarmonicSubTriangle), run over SIMD lanes and summed back per pair.
    std::size_t nsplit = 0, nsub = 0;
    sub.clear();
    sub_source.clear();
    for (std::size_t k = 0; k < m; ++k) {
      if (!bad[k]) continue;
      const int j = id[start + k];
      const double mu_j = mu_of_source ? mu_of_source[j] : mu;
      if (may_split && mu_j != 0 && hsv[j] > 0) {
        const std::size_t first = nsub;
        detail::ForEachHarmonicSubTriangle(S.a_[j], S.b_[j], S.c_[j], p, v.B[j], false, mu_j, options,
                                           [&](const detail::SubTriangle& t, const Point3&, double) {
                                             sub.insert(sub.end(), {t.a.x, t.a.y, t.a.z, t.b.x, t.b.y, t.b.z, t.c.x,
                                                                    t.c.y, t.c.z, mu_j, 0, 0, 0, 0, 0, 0});
                                             sub_source.push_back(j);
                                             ++nsub;
                                           });
        if (nsub - first > 1) {
          split_pair[3 * nsplit] = static_cast<int>(k);
          split_pair[3 * nsplit + 1] = static_cast<int>(first);
          split_pair[3 * nsplit++ + 2] = static_cast<int>(nsub - first);
          continue;
        }
        nsub = first;  // not split: the lane pass failed it for another reason
        sub.resize(kSubStride * first);
        sub_source.resize(first);
      }
      scalar_pair(k);
    }
    double* w = sub.data();
    const int* ws = sub_source.data();
    // The clipped pass's sums, written out again: GCC 12 no longer vectorises either loop when
    // they come from one inline helper (measured with -fopt-info-vec).
#pragma omp simd
    for (std::size_t q = 0; q < nsub; ++q) {
      const int j = ws[q];
      const double* t = w + kSubStride * q;
      const LaneTriangle T = LocalTriangleAt(v, j, t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7], t[8], px, py, pz);
      double flag = T.area2 != 0 ? 0.0 : 1.0;
      MomentSums e;
      e.touched = 0;
      ClippedEdge<true>(T.x0, T.y0, T.r0, T.x1, T.y1, T.r1, T.h, T.s, e.Ax, e.Ay, e.angle, flag, e.touched, e.aF1,
                        e.aFm1, e.nxFm1, e.nyFm1);
      ClippedEdge<true>(T.x1, T.y1, T.r1, T.x2, T.y2, T.r2, T.h, T.s, e.Ax, e.Ay, e.angle, flag, e.touched, e.aF1,
                        e.aFm1, e.nxFm1, e.nyFm1);
      ClippedEdge<true>(T.x2, T.y2, T.r2, T.x0, T.y0, T.r0, T.h, T.s, e.Ax, e.Ay, e.angle, flag, e.touched, e.aF1,
                        e.aFm1, e.nxFm1, e.nyFm1);
      e.angle = T.h != 0 ? e.angle : 0.0;
      double out_psi, out_x, out_y, out_z;
      const double more =
          HarmonicFromSums(v, j, T, e, px - (t[0] + t[3] + t[6]) / 3, py - (t[1] + t[4] + t[7]) / 3,
                           pz - (t[2] + t[5] + t[8]) / 3, t[9], tol, false, out_psi, out_x, out_y, out_z);
      w[kSubStride * q + 10] = out_psi;
      w[kSubStride * q + 11] = out_x;
      w[kSubStride * q + 12] = out_y;
      w[kSubStride * q + 13] = out_z;
      w[kSubStride * q + 14] = std::max(flag, more);
    }
    for (std::size_t n = 0; n < nsplit; ++n) {
      const std::size_t k = static_cast<std::size_t>(split_pair[3 * n]);
      const std::size_t first = static_cast<std::size_t>(split_pair[3 * n + 1]);
      const std::size_t count = static_cast<std::size_t>(split_pair[3 * n + 2]);
      double sum[4] = {0, 0, 0, 0};
      bool ok = true;
      for (std::size_t q = first; q < first + count; ++q) {
        ok = ok && w[kSubStride * q + 14] == 0;
        for (int d = 0; d < 4; ++d) sum[d] += w[kSubStride * q + 10 + d];
      }
      if (!ok) {  // a sub-triangle the lanes cannot take (near-sonic edge, far from the series' range)
        scalar_pair(k);
        continue;
      }
      psi[start + k] = sum[0];
      for (int d = 0; d < 3; ++d) grad[3 * (start + k) + d] = sum[1 + d];
      triangles += count - 1;
    }
  }
  return scalar;
}

void HarmonicSourceBatchScalar(const SourcePanelSet& set, std::span<const int> idx, const Point3& p, double mu,
                               const double* mu_of_source, const HarmonicKernelOptions& options, std::span<double> psi,
                               std::span<double> grad) {
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const int j = idx[k];
    const HarmonicSourceIntegral r = HarmonicSourceGradient(set.frames_[j], set.a_[j], set.b_[j], set.c_[j], p, false,
                                                            mu_of_source ? mu_of_source[j] : mu, options);
    psi[k] = r.psi;
    grad[3 * k] = r.grad.x;
    grad[3 * k + 1] = r.grad.y;
    grad[3 * k + 2] = r.grad.z;
  }
}

void CosSinBatch(std::span<const double> angle, std::span<double> c, std::span<double> s) {
  const std::size_t m = angle.size();
  const double* a = angle.data();
  double *co = c.data(), *si = s.data();
#pragma omp simd
  for (std::size_t k = 0; k < m; ++k) {
    co[k] = cos(a[k]);
    si[k] = sin(a[k]);
  }
}

}  // namespace hypan::kernels
