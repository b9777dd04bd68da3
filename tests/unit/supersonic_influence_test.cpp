// Supersonic panel influence integrals (kernels/supersonic_influence.h) against a brute-force
// quadrature oracle that shares no formula with the kernel.
//
// H1 oracle: in physical coordinates, with a Euclidean in-plane basis (e_u along the in-plane
// projection of x̂, e_v = n × e_u), the panel is sliced at constant v. On each slice
// R^2 = qa u^2 + qb u + qc with qa = e_uᵀGe_u > 0, so the slice is a timelike line that meets the
// upstream nappe on u <= u-, the smaller root. With w = u- - u, R^2 = qa w (w + Δ), and the inner
// integral ∫ du / R = (2/√qa) ln(√w + √(w + Δ)) is exact (differentiate it). The outer integral
// over v is tanh-sinh quadrature between breakpoints (vertex v's, v's where edges cross the cone,
// and v = 0, the slice through the hyperbola's apex), which handles the sqrt/log end
// behaviour there to round-off.
//
// F1 oracle: Gauss-Legendre along the DoD part of each local edge, after s = r ± u^2 at a root r
// of R^2, which removes the inverse-square-root end singularity exactly.
#include "hypan/kernels/supersonic_influence.h"
#include "hypan/kernels/superinclined_influence.h"

#include <gtest/gtest.h>

#include "support/influence_oracle.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

namespace hypan::kernels {
namespace {

using namespace oracle;


// ---------------------------------------------------------------------------------- F1 oracle
// ∫ ds / R over the DoD part of the local edge d1 -> d2 (P's projection at the origin, height h).
double OracleF1(const LocalPoint2& d1, const LocalPoint2& d2, double h, int pieces = 16) {
  const double L = std::hypot(d2.xi - d1.xi, d2.eta - d1.eta);
  const double tx = (d2.xi - d1.xi) / L, ty = (d2.eta - d1.eta) / L;
  const double A = tx * tx - ty * ty, Bq = 2 * (d1.xi * tx - d1.eta * ty), C = d1.xi * d1.xi - d1.eta * d1.eta - h * h;
  auto R2 = [&](double s) { return (A * s + Bq) * s + C; };
  std::vector<double> pts = {0, L};
  std::vector<bool> root = {false, false};
  if (A != 0) {
    const double disc = Bq * Bq - 4 * A * C;
    if (disc >= 0) {
      const double t = -0.5 * (Bq + std::copysign(std::sqrt(disc), Bq));
      for (double r : {t / A, C / t}) {
        if (r > 0 && r < L) {
          pts.push_back(r);
          root.push_back(true);
        }
      }
    }
  } else if (Bq != 0 && -C / Bq > 0 && -C / Bq < L) {
    pts.push_back(-C / Bq);
    root.push_back(true);
  }
  std::vector<int> idx(pts.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  std::sort(idx.begin(), idx.end(), [&](int i, int j) { return pts[i] < pts[j]; });
  // ∫ from root r over a length len (direction dir = +-1): s = r + dir u^2, R^2 = dir (s - r) p(s)
  // with p(s) = A s + Bq + A r (polynomial division), so ds / R = 2 du / sqrt(dir p).
  auto from_root = [&](double r, double len, double dir) {
    auto f = [&](double uu) {
      const double s = r + dir * uu * uu;
      return 2 / std::sqrt(std::max(dir * (A * s + Bq + A * r), 1e-300));
    };
    return CompositeGauss(f, 0, std::sqrt(len), pieces);
  };
  double total = 0;
  for (size_t k = 0; k + 1 < idx.size(); ++k) {
    const double lo = pts[idx[k]], hi = pts[idx[k + 1]];
    if (!(hi > lo)) continue;
    const double mid = 0.5 * (lo + hi);
    if (!(d1.xi + mid * tx < 0 && R2(mid) > 0)) continue;
    const bool rl = root[idx[k]], rh = root[idx[k + 1]];
    if (rl && rh) {
      total += from_root(lo, mid - lo, 1) + from_root(hi, hi - mid, -1);
    } else if (rl) {
      total += from_root(lo, hi - lo, 1);
    } else if (rh) {
      total += from_root(hi, hi - lo, -1);
    } else {
      total += CompositeGauss([&](double s) { return 1 / std::sqrt(R2(s)); }, lo, hi, pieces);
    }
  }
  return total;
}

// ---------------------------------------------------------------------------------- cases

// ---------------------------------------------------------------------------------- oracle tests
TEST(SupersonicInfluenceOracle, MatchesClosedFormsAndConverges) {
  const OracleConverged converged;
  // Flat plate z = 0: ξ = x - xP, η = B (y - yP), h = B zP, J = 1/B.
  for (double M : kMachs) {
    const double B = MachB(M);
    // Apex at P, edges inside the Mach lines (|η| <= k|ξ|): H1 = 2 asin(k) X / B.
    const double X = 0.7, kk = 0.6;
    const double h1 = OracleH1({-X, kk * X / B, 0}, {-X, -kk * X / B, 0}, {0, 0, 0}, {0, 0, 0}, B);
    EXPECT_NEAR(h1, 2 * std::asin(kk) * X / B, 1e-13 * X / B) << M;
    // Big triangle containing the whole cone cut at ξ = -X: H1 = π (X - |h|) / B.
    for (double zp : {0.0, 0.05 / B, -0.3 / B, 1e-9}) {
      const Point3 a{-X, 3 * X / B, 0}, b{-X, -3 * X / B, 0}, c{0.4, 0, 0}, p{0, 0.01 / B, zp};
      const double expect = kPi * (X - B * std::abs(zp)) / B;
      EXPECT_NEAR(OracleH1(a, b, c, p, B), expect, 1e-13 * X / B) << M << " " << zp;
    }
  }
  // Self-convergence on random straddling panels: tolerance 1e-8 vs 1e-14 differ only by the
  // looser tolerance, 1e-11 vs 1e-14 by < 1e-12.
  PanelGen gen;
  double worst = 0;
  for (int i = 0; i < 20; ++i) {
    const double B = MachB(kMachs[i % 4]);
    Case k = gen.Panel(B);
    k.p = Add(gen.InPlane(k, gen.U(0, 1), gen.U(0, 0.5)), Point3{gen.U(0, 1), 0, 0});
    k.p = Add(k.p, Mul(gen.U(-0.3, 0.3) / B, gen.Normal(k)));
    const double fine = OracleH1(k.a, k.b, k.c, k.p, B, 1e-14);
    const double mid = OracleH1(k.a, k.b, k.c, k.p, B, 1e-11);
    worst = std::max(worst, Err(mid, fine));
  }
  EXPECT_LT(worst, 1e-12);
  std::printf("  oracle self-convergence (1e-11 vs 1e-14 tolerance): %.2e\n", worst);
}

// ---------------------------------------------------------------------------------- H1 sweep
TEST(SupersonicInfluence, H1MatchesOracleOnRandomPanels) {
  const OracleConverged converged;
  PanelGen gen;
  Stat all3{"fully inside (3 vertices in cone)"}, two{"straddling, 2 vertices in"},
      one{"straddling, 1 vertex in"}, zero_in{"0 vertices in, nonzero (edge/axis)"},
      axis{"axis pierces panel, no vertex in"}, plane{"P in panel plane (h = 0 up to round-off)"},
      near{"P just above/below plane (|h_e| = 1e-9..1e-6)"}, far{"P well off the plane"};
  Stat per_mach[4] = {{"  ... of which M = 1.2"}, {"  ... of which M = 2"}, {"  ... of which M = 6"},
                      {"  ... of which M = 20"}};
  int outside = 0, outside_bad = 0;
  int supersonic_edges = 0, subsonic_edges = 0;
  for (int i = 0; i < 1600; ++i) {
    const double B = MachB(kMachs[i % 4]);
    Case k = gen.Panel(B);
    const Point3 n = gen.Normal(k);
    const int mode = (i / 4) % 4;
    Point3 in_plane = gen.InPlane(k, gen.U(-0.2, 1.2), gen.U(-0.2, 1.2));
    double he = 0;
    if (mode == 0) he = gen.U(-0.5, 0.5) / B;                                   // generic
    if (mode == 1) he = 0;                                                      // in the plane
    if (mode == 2) he = std::copysign(std::pow(10.0, gen.U(-9, -6)), gen.U(-1, 1));  // just off
    if (mode == 3) he = gen.U(-0.05, 0.05) / B;                                 // close
    // Shift downstream within the plane (along x̂'s in-plane projection) so mode 1 stays in it.
    const Point3 down = Unit(Sub({1, 0, 0}, Mul(n.x, n)));
    k.p = Add(Add(in_plane, Mul(gen.U(-0.3, 1.5), down)), Mul(he, n));
    const SupersonicInfluence r = SupersonicTriangleInfluence(k.a, k.b, k.c, k.p, B);
    ASSERT_EQ(r.status, PanelInclination::kSubinclined);
    const double ref = OracleH1(k.a, k.b, k.c, k.p, B);
    const double e = Err(r.H1, ref);
    const int nin = VerticesInCone(k);
    const MachCone cone = MachCone::Upstream(k.p, B, 0);
    if (!TriangleIntersectsCone(cone, k.a, k.b, k.c)) {
      ++outside;
      if (r.H1 != 0.0 || ref != 0.0) ++outside_bad;
      continue;
    }
    // Edge-type coverage (of the edges that are in the DoD).
    const SupersonicPanelFrame f = MakeSupersonicPanelFrame(k.a, k.b, k.c, B);
    const LocalTriangleIntegrals li = IntegrateLocalTriangle(ToLocal(f, k.a, k.b, k.c, k.p).v,
                                                             ToLocal(f, k.a, k.b, k.c, k.p).h);
    for (int j = 0; j < 3; ++j) {
      if (li.F1[j] > 0) (li.b[j] > 0 ? supersonic_edges : subsonic_edges)++;
    }
    per_mach[i % 4].Add(e);
    if (nin == 3) all3.Add(e);
    if (nin == 2) two.Add(e);
    if (nin == 1) one.Add(e);
    if (nin == 0) zero_in.Add(e);
    if (nin == 0 && AxisPiercesTriangle(cone, k.a, k.b, k.c)) axis.Add(e);
    if (mode == 1) plane.Add(e);
    if (mode == 2) near.Add(e);
    if (mode == 0 || mode == 3) far.Add(e);
    EXPECT_LT(e, 1e-8) << "case " << i << " nin " << nin << " mode " << mode << " H1 " << r.H1 << " ref " << ref;
  }
  std::printf("  H1 vs oracle (relative; absolute below 1e-4):\n");
  for (const Stat* s : {&all3, &two, &one, &zero_in, &axis, &plane, &near, &far}) s->Print();
  for (const Stat& s : per_mach) s.Print();
  std::printf("  outside the cone: %d cases, %d not exactly zero\n", outside, outside_bad);
  std::printf("  DoD edges: %d supersonic, %d subsonic\n", supersonic_edges, subsonic_edges);
  EXPECT_EQ(outside_bad, 0);
  EXPECT_GE(outside, 20);
  for (const Stat* s : {&all3, &two, &one, &zero_in, &plane, &near}) EXPECT_GE(s->cases, 20) << s->name;
  EXPECT_GE(axis.cases, 5);
  EXPECT_GE(supersonic_edges, 50);
  EXPECT_GE(subsonic_edges, 50);
}

// Control points on the panel itself (self-influence): centroid, edge midpoints, vertices, where
// h = 0 up to round-off and P's projection lies on an edge line (a_i = 0) or at a vertex; also
// 1e-12 above and 1e-9 below those points.
TEST(SupersonicInfluence, PointsOnThePanelMatchOracle) {
  const OracleConverged converged;
  PanelGen gen;
  Stat st{"P on the panel (centroid/edge midpoints/vertices)"};
  for (int i = 0; i < 60; ++i) {
    const double B = MachB(kMachs[i % 4]);
    Case k = gen.Panel(B);
    const Point3 pts[7] = {gen.InPlane(k, 1.0 / 3, 1.0 / 3), gen.InPlane(k, 0.5, 0.5), gen.InPlane(k, 0, 0.5),
                           gen.InPlane(k, 0.5, 0), k.a, k.b, k.c};
    const Point3 n = gen.Normal(k);
    for (const Point3& p0 : pts) {
      const double off = (i % 3 == 0) ? 0.0 : (i % 3 == 1 ? 1e-12 : -1e-9);  // on, just above, just below
      const Point3 p = Add(p0, Mul(off, n));
      const double ref = OracleH1(k.a, k.b, k.c, p, B);
      const double e = Err(SupersonicTriangleInfluence(k.a, k.b, k.c, p, B).H1, ref);
      st.Add(e);
      EXPECT_LT(e, 1e-8) << i << " point " << (&p0 - pts) << " H1 " << SupersonicTriangleInfluence(k.a, k.b, k.c, p, B).H1
                         << " ref " << ref;
    }
  }
  st.Print();
}

// Edges within |b| < 1e-6 of sonic: direction e1 + (1 + ε) e2 in the plane (local (1, 1 + ε)).
TEST(SupersonicInfluence, NearSonicEdgesMatchOracle) {
  const OracleConverged converged;
  PanelGen gen;
  Stat h1{"near-sonic edge: H1 vs oracle"}, f1{"near-sonic edge: F1 vs edge quadrature"};
  double bmax = 0;
  int tries = 0;
  while (h1.cases < 40 && ++tries < 4000) {
    const double B = MachB(kMachs[tries % 4]);
    Case k = gen.Panel(B);
    const SupersonicPanelFrame f0 = MakeSupersonicPanelFrame(k.a, k.b, k.c, B);
    const double eps = tries % 5 == 0 ? 0.0 : gen.U(-1e-6, 1e-6);
    const Point3 dir = Add(f0.e1, Mul(1 + eps, f0.e2));
    const double len = gen.U(0.3, 1.0) / std::sqrt(Dot(dir, dir));
    k.b = Add(k.a, Mul((tries % 2 ? 1 : -1) * len, dir));
    const SupersonicPanelFrame f = MakeSupersonicPanelFrame(k.a, k.b, k.c, B);
    if (f.status != PanelInclination::kSubinclined) continue;
    k.p = Add(gen.InPlane(k, gen.U(0, 1), gen.U(0, 1)), Point3{gen.U(0, 1.0), 0, 0});
    k.p = Add(k.p, Mul(gen.U(-0.2, 0.2) / B, f.n));
    const LocalPosition loc = ToLocal(f, k.a, k.b, k.c, k.p);
    const LocalTriangleIntegrals li = IntegrateLocalTriangle(loc.v, loc.h);
    if (!(std::abs(li.b[0]) < 1e-6 && li.F1[0] > 0)) continue;
    bmax = std::max(bmax, std::abs(li.b[0]));
    const double ref = OracleH1(k.a, k.b, k.c, k.p, B);
    const SupersonicInfluence r = SupersonicTriangleInfluence(k.a, k.b, k.c, k.p, B);
    h1.Add(Err(r.H1, ref));
    f1.Add(Err(li.F1[0], OracleF1(loc.v[0], loc.v[1], loc.h)));
  }
  h1.Print();
  f1.Print();
  std::printf("  max |b| of the near-sonic edges: %.1e\n", bmax);
  EXPECT_GE(h1.cases, 40);
  EXPECT_LT(h1.max_err, 1e-8);
  EXPECT_LT(f1.max_err, 1e-8);
}

// ---------------------------------------------------------------------------------- F1 and hH3
// F1 per edge against edge quadrature; then hH3 from the identity H1 = Σ a F1 + h hH3 with H1 and
// F1 both taken from the oracles (so it checks the kernel's hH3, not its own bookkeeping).
TEST(SupersonicInfluence, EdgeIntegralsAndDivergenceIdentity) {
  const OracleConverged converged;
  PanelGen gen;
  Stat sup{"F1, supersonic edges (b > 0)"}, sub{"F1, subsonic edges (b < 0)"},
      ident{"hH3 = (H1 - sum a F1)/h, all from oracles"};
  for (int i = 0; i < 120; ++i) {
    const double B = MachB(kMachs[i % 4]);
    Case k = gen.Panel(B);
    const SupersonicPanelFrame f = MakeSupersonicPanelFrame(k.a, k.b, k.c, B);
    k.p = Add(gen.InPlane(k, gen.U(-0.2, 1.2), gen.U(-0.2, 1.2)), Point3{gen.U(0, 1.5), 0, 0});
    k.p = Add(k.p, Mul(gen.U(0.02, 0.5) * (i % 2 ? 1 : -1) / B, f.n));
    const LocalPosition loc = ToLocal(f, k.a, k.b, k.c, k.p);
    const LocalTriangleIntegrals li = IntegrateLocalTriangle(loc.v, loc.h);
    double sum_aF = 0;
    for (int j = 0; j < 3; ++j) {
      const double ref = OracleF1(loc.v[j], loc.v[(j + 1) % 3], loc.h);
      EXPECT_LT(Err(li.F1[j], ref), 1e-9) << i << " edge " << j << " b " << li.b[j];
      if (ref > 0) (li.b[j] > 0 ? sup : sub).Add(Err(li.F1[j], ref));
      sum_aF += li.a[j] * ref;
    }
    const double H1_loc = OracleH1(k.a, k.b, k.c, k.p, B) / f.J;
    if (H1_loc == 0) continue;
    const double hH3_ref = (H1_loc - sum_aF) / loc.h;
    const double e = std::abs(li.hH3 - hH3_ref) / std::max(std::abs(hH3_ref), 1.0);
    ident.Add(e);
    EXPECT_LT(e, 1e-8) << i << " hH3 " << li.hH3 << " ref " << hH3_ref;
  }
  sup.Print();
  sub.Print();
  ident.Print();
  EXPECT_GE(sup.cases, 30);
  EXPECT_GE(sub.cases, 30);
  EXPECT_GE(ident.cases, 50);
}

// dH1/dδ along ConormalStep = hH3 / q, by 4-point central differences of the oracle H1.
TEST(SupersonicInfluence, DoubletIsHeightDerivativeOfOracleH1) {
  const OracleConverged converged;
  PanelGen gen;
  Stat fd{"hH3/q vs central differences of oracle H1"};
  for (int i = 0; fd.cases < 40 && i < 400; ++i) {
    const double B = MachB(kMachs[i % 4]);
    Case k = gen.Panel(B);
    const SupersonicPanelFrame f = MakeSupersonicPanelFrame(k.a, k.b, k.c, B);
    k.p = Add(gen.InPlane(k, gen.U(-0.2, 1.2), gen.U(-0.2, 1.2)), Point3{gen.U(0, 1.5), 0, 0});
    k.p = Add(k.p, Mul(gen.U(0.05, 0.5) * (i % 2 ? 1 : -1) / B, f.n));
    const SupersonicInfluence r = SupersonicTriangleInfluence(k.a, k.b, k.c, k.p, B);
    if (r.H1 == 0) continue;
    const Point3 step = ConormalStep(f);
    // Step small against the height (H1 is analytic in h away from h = 0; with 2e-3 |h_e| the
    // truncation error still reached 1e-6, with 1e-4 |h_e| it is ~1e-11) and skip stencils that
    // cross a vertex's Mach cone (H1 is only C^1 there).
    const double d = 1e-4 * std::abs(Dot(f.n, Sub(k.p, k.a)));
    bool near_vertex = false;
    for (const Point3& v : {k.a, k.b, k.c}) {
      const MachCone c0 = MachCone::Upstream(Add(k.p, Mul(-2 * d, step)), B, 0);
      const MachCone c1 = MachCone::Upstream(Add(k.p, Mul(2 * d, step)), B, 0);
      near_vertex = near_vertex || PointInCone(c0, v) != PointInCone(c1, v);
    }
    if (near_vertex) continue;
    auto H = [&](double t) { return OracleH1(k.a, k.b, k.c, Add(k.p, Mul(t, step)), B); };
    const double deriv = (8 * (H(d) - H(-d)) - (H(2 * d) - H(-2 * d))) / (12 * d);
    const double e = std::abs(r.hH3 / r.q - deriv) / std::max(std::abs(deriv), 1.0);
    fd.Add(e);
    EXPECT_LT(e, 1e-7) << i << " hH3/q " << r.hH3 / r.q << " fd " << deriv;
  }
  fd.Print();
  EXPECT_GE(fd.cases, 40);
}

// Just above / below the panel interior hH3 -> -π sign(h) (jump -2π); beside the panel it -> 0;
// H1 is continuous through the plane. Also the exact big-triangle case hH3 = -π sign(h).
TEST(SupersonicInfluence, DoubletJumpAcrossPanel) {
  PanelGen gen;
  int inside = 0, beside = 0;
  double worst_jump = 0, worst_h1 = 0;
  for (int i = 0; i < 200; ++i) {
    const double B = MachB(kMachs[i % 4]);
    Case k = gen.Panel(B);
    const SupersonicPanelFrame f = MakeSupersonicPanelFrame(k.a, k.b, k.c, B);
    const double w0 = gen.U(-0.3, 1.1), w1 = gen.U(-0.3, 1.1);
    const bool in = w0 > 0.02 && w1 > 0.02 && 1 - w0 - w1 > 0.02;
    const bool out = w0 < -0.02 || w1 < -0.02 || 1 - w0 - w1 < -0.02;
    if (!in && !out) continue;
    const Point3 o = gen.InPlane(k, w0, w1);
    // Step along the conormal: h -> -h with the local projection fixed, so H1 must be even.
    const Point3 dh = Mul(1e-13, ConormalStep(f));
    const SupersonicInfluence up = SupersonicTriangleInfluence(k.a, k.b, k.c, Add(o, dh), B);
    const SupersonicInfluence dn = SupersonicTriangleInfluence(k.a, k.b, k.c, Sub(o, dh), B);
    const double expect_up = in ? -kPi : 0.0;
    worst_jump = std::max({worst_jump, std::abs(up.hH3 - expect_up), std::abs(dn.hH3 + expect_up)});
    worst_h1 = std::max(worst_h1, Err(up.H1, dn.H1));
    (in ? inside : beside)++;
  }
  std::printf("  jump: %d inside, %d beside; max |hH3 - limit| %.2e, max |H1(+)-H1(-)| %.2e\n", inside, beside,
              worst_jump, worst_h1);
  EXPECT_LT(worst_jump, 1e-6);
  EXPECT_LT(worst_h1, 1e-8);
  EXPECT_GE(inside, 20);
  EXPECT_GE(beside, 20);
  for (double M : kMachs) {
    const double B = MachB(M), X = 0.7;
    const Point3 a{-X, 3 * X / B, 0}, b{-X, -3 * X / B, 0}, c{0.4, 0, 0};
    for (double zp : {0.2 / B, 1e-12, -1e-12, -0.4 / B}) {
      const SupersonicInfluence r = SupersonicTriangleInfluence(a, b, c, {0, 0.01 / B, zp}, B);
      EXPECT_NEAR(r.hH3, -kPi * (zp > 0 ? 1 : -1), 1e-12) << M << " " << zp;
      EXPECT_NEAR(r.H1, kPi * (X - B * std::abs(zp)) / B, 1e-13 * X / B) << M << " " << zp;
    }
    // Exactly in the plane: hH3 is defined as 0 (the mean of the one-sided limits).
    EXPECT_EQ(SupersonicTriangleInfluence(a, b, c, {0, 0.01 / B, 0}, B).hH3, 0.0);
  }
}

// Mirror y -> -y (same vertex order): H1 unchanged, hH3 changes sign (the normal flips relative
// to P). Cyclic vertex order: both unchanged; reversed order: hH3 changes sign.
TEST(SupersonicInfluence, SymmetryAndVertexOrder) {
  PanelGen gen;
  auto mirror = [](const Point3& u) { return Point3{u.x, -u.y, u.z}; };
  double worst = 0;
  for (int i = 0; i < 100; ++i) {
    const double B = MachB(kMachs[i % 4]);
    Case k = gen.Panel(B);
    k.p = Add(gen.InPlane(k, gen.U(-0.2, 1.2), gen.U(-0.2, 1.2)), Point3{gen.U(0, 1.5), 0, 0});
    k.p = Add(k.p, Mul(gen.U(-0.3, 0.3) / B, gen.Normal(k)));
    const SupersonicInfluence r = SupersonicTriangleInfluence(k.a, k.b, k.c, k.p, B);
    const SupersonicInfluence m =
        SupersonicTriangleInfluence(mirror(k.a), mirror(k.b), mirror(k.c), mirror(k.p), B);
    const SupersonicInfluence cyc = SupersonicTriangleInfluence(k.b, k.c, k.a, k.p, B);
    const SupersonicInfluence rev = SupersonicTriangleInfluence(k.a, k.c, k.b, k.p, B);
    // The local routine accepts either orientation: clockwise input gives the same integrals,
    // with the per-edge data following the edges.
    const SupersonicPanelFrame f = MakeSupersonicPanelFrame(k.a, k.b, k.c, B);
    const LocalPosition loc = ToLocal(f, k.a, k.b, k.c, k.p);
    const LocalTriangleIntegrals ccw = IntegrateLocalTriangle(loc.v, loc.h);
    const LocalTriangleIntegrals cw = IntegrateLocalTriangle({loc.v[1], loc.v[0], loc.v[2]}, loc.h);
    worst = std::max({worst, Err(cw.H1, ccw.H1), std::abs(cw.hH3 - ccw.hH3), Err(cw.F1[0], ccw.F1[0]),
                      Err(cw.F1[1], ccw.F1[2]), Err(cw.F1[2], ccw.F1[1]), std::abs(cw.a[1] - ccw.a[2])});
    worst = std::max({worst, Err(m.H1, r.H1), Err(cyc.H1, r.H1), Err(rev.H1, r.H1),
                      std::abs(m.hH3 + r.hH3), std::abs(cyc.hH3 - r.hH3), std::abs(rev.hH3 + r.hH3)});
  }
  EXPECT_LT(worst, 1e-12);
}

// Plate z = 0 with a supersonic leading edge; P moves downstream at fixed height. At t* the cone
// first touches the edge's interior (tangency); H1 is exactly 0 before it, continuous through
// it, and grows linearly after it (the gradient jumps), matching the oracle on both sides.
TEST(SupersonicInfluence, ContinuousAcrossSupersonicEdgeMachWave) {
  const OracleConverged converged;
  for (double M : kMachs) {
    const double B = MachB(M), zp = 0.2 / B;
    const Point3 a{0, -1 / B, 0}, c{0.3, 1 / B, 0}, d{1.5, 0, 0};
    // First contact: t* = min_s x(s) + B sqrt(y(s)^2 + zp^2) on edge a-c, x = 0.3 s, B y = 2s - 1.
    const double w = -0.15 * 0.2 / std::sqrt(1 - 0.15 * 0.15);  // stationary point, w = 2s - 1
    const double s = 0.5 * (1 + w), tstar = 0.3 * s + std::sqrt(w * w + 0.04);
    auto H1 = [&](double t) { return SupersonicTriangleInfluence(a, c, d, {t, 0, zp}, B).H1; };
    EXPECT_EQ(H1(tstar - 1e-9), 0.0) << M;
    const double r4 = H1(tstar + 1e-4) / 1e-4, r6 = H1(tstar + 1e-6) / 1e-6;
    EXPECT_GT(r6, 0) << M;
    EXPECT_NEAR(r4 / r6, 1, 0.02) << M;
    EXPECT_LT(H1(tstar + 1e-9), 1e-8 / B) << M;
    for (double dt : {1e-6, 1e-3, 1e-1}) {
      const double ref = OracleH1(a, c, d, {tstar + dt, 0, zp}, B);
      EXPECT_NEAR(H1(tstar + dt), ref, 1e-10 / B + 1e-8 * ref) << M << " " << dt;
    }
  }
}

// Panels close to Mach-inclined (q = 1 - M^2 n_x^2 in [1e-6, 1e-2]): the local map is stretched
// by 1/sqrt(q), the oracle's slices run nearly along a cone generator.
TEST(SupersonicInfluence, NearlyMachInclinedPanelsMatchOracle) {
  const OracleConverged converged;
  PanelGen gen;
  Stat st{"near Mach-inclined panels (q in 1e-6..1e-2)"};
  for (int i = 0; i < 80; ++i) {
    const double B = MachB(kMachs[i % 4]), M = std::sqrt(1 + B * B);
    const double q = std::pow(10.0, gen.U(-6, -2));
    const double nx = std::copysign(std::sqrt((1 - q) / (M * M)), gen.U(-1, 1)), phi = gen.U(0, 2 * kPi);
    const double sn = std::sqrt(1 - nx * nx);
    const Point3 n{nx, sn * std::cos(phi), sn * std::sin(phi)};
    const Point3 eu = Unit(Sub({1, 0, 0}, Mul(nx, n))), ev = Cross(n, eu);
    Point3 v[3];
    for (auto& vi : v) vi = Add(Mul(gen.U(-1, 1), eu), Mul(1.5 * gen.U(-1, 1) / B, ev));
    if (Dot(Cross(Sub(v[1], v[0]), Sub(v[2], v[0])), n) < 0) std::swap(v[1], v[2]);
    const Point3 p = Add(Add(Mul(gen.U(-0.5, 1.5), eu), Mul(gen.U(-1, 1) / B, ev)), Mul(gen.U(-0.3, 0.3) / B, n));
    const SupersonicInfluence r = SupersonicTriangleInfluence(v[0], v[1], v[2], p, B);
    ASSERT_EQ(r.status, PanelInclination::kSubinclined) << r.q;
    const double ref = OracleH1(v[0], v[1], v[2], p, B);
    st.Add(Err(r.H1, ref));
  }
  st.Print();
  EXPECT_LT(st.max_err, 1e-8);
}

TEST(SupersonicInfluence, ClassifiesInclinationAndFrame) {
  const double B = MachB(2);  // Mach angle 30 deg: n_x^2 = 1/M^2 = 1/4 is Mach-inclined
  auto panel = [&](double nx) {
    const double s = std::sqrt(1 - nx * nx);
    const Point3 n{nx, 0, s}, t1{0, 1, 0}, t2 = Cross(t1, n);
    return SupersonicTriangleInfluence({0, 0, 0}, t1, t2, {5, 0, 0}, B);
  };
  EXPECT_EQ(panel(0.3).status, PanelInclination::kSubinclined);
  EXPECT_EQ(panel(0.7).status, PanelInclination::kSuperinclined);
  EXPECT_TRUE(std::isnan(panel(0.7).H1));
  EXPECT_EQ(panel(0.5).status, PanelInclination::kMachInclined);
  EXPECT_EQ(SupersonicTriangleInfluence({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {5, 0, 0}, B).status,
            PanelInclination::kDegenerate);
  // The local basis is G-orthonormal, so R^2 = ξ^2 - η^2 - h^2 holds exactly.
  PanelGen gen;
  for (int i = 0; i < 40; ++i) {
    const double Bi = MachB(kMachs[i % 4]);
    Case k = gen.Panel(Bi);
    const SupersonicPanelFrame f = MakeSupersonicPanelFrame(k.a, k.b, k.c, Bi);
    EXPECT_NEAR(GDot(f.e1, f.e1, Bi), 1, 1e-12);
    EXPECT_NEAR(GDot(f.e2, f.e2, Bi), -1, 1e-12);
    EXPECT_NEAR(GDot(f.e1, f.e2, Bi), 0, 1e-12);
    EXPECT_GT(f.e1.x, 0);
    const Point3 p = Add(k.a, Point3{gen.U(0.1, 1), gen.U(-0.1, 0.1), gen.U(-0.1, 0.1)});
    const LocalPosition loc = ToLocal(f, k.a, k.b, k.c, p);
    const Point3 d = Sub(k.b, p);
    const double r2 = loc.v[1].xi * loc.v[1].xi - loc.v[1].eta * loc.v[1].eta - loc.h * loc.h;
    EXPECT_NEAR(r2, GDot(d, d, Bi), 1e-12 * (1 + Dot(d, d) * Bi * Bi));
  }
}


// ------------------------------------------------------------------ superinclined panels
// Oracle for a superinclined (spacelike) plane: slices at constant v along the Euclidean in-plane
// unit e_u. On a slice R^2 = qa u^2 + qb u + qc with qa < 0, positive between its roots r1 < r2,
// and ∫ du / R = asin((2u - r1 - r2)/(r2 - r1)) / √-qa exactly (used in its atan2 form). The outer integral over v is
// tanh-sinh between the vertices' v, the edges' cone crossings and the v-extremes of the cone's
// elliptic section (where the slice discriminant, quadratic in v, vanishes).
double OracleH1Superinclined(const Point3& a, const Point3& b, const Point3& c, const Point3& p, double B) {
  const SlicedPanel sp = SlicePanel(a, b, c, p);
  const Point3 &n = sp.n, &eu = sp.eu, &ev = sp.ev, &o = sp.o;
  const double he = sp.he;
  const double* v = sp.v;
  const Point3 vs[3] = {a, b, c};
  const double qa = GDot(eu, eu, B);  // < 0
  auto coeffs = [&](double vv, double& qb, double& qc) {
    const Point3 w = Sub(Mul(vv, ev), Mul(he, n));  // Q - P = u e_u + w
    qb = 2 * GDot(eu, w, B);
    qc = GDot(w, w, B);
  };
  auto slice = [&](double vv) {
    double ua, ub;
    if (!sp.Chord(vv, ua, ub)) return 0.0;
    double qb, qc;
    coeffs(vv, qb, qc);
    const double disc = qb * qb - 4 * qa * qc;
    if (!(disc > 0)) return 0.0;
    const double sq = std::sqrt(disc);
    const double r1 = (-qb + sq) / (2 * qa), r2 = (-qb - sq) / (2 * qa);  // qa < 0: r1 < r2
    const double lo = std::max(ua, r1), hi = std::min(ub, r2);
    if (!(hi > lo)) return 0.0;
    const Point3 mid = Add(Mul(0.5 * (lo + hi), eu), Mul(vv, ev));  // Q - o
    if (!(p.x - (o.x + mid.x) > 0)) return 0.0;  // downstream nappe
    // asin((2u - r1 - r2)/(r2 - r1)) in the atan2 form, which keeps its digits near ±1.
    auto F = [&](double uu) {
      return std::atan2(2 * uu - r1 - r2, 2 * std::sqrt(std::max((uu - r1) * (r2 - uu), 0.0)));
    };
    return (F(hi) - F(lo)) / std::sqrt(-qa);
  };
  std::vector<double> br = {v[0], v[1], v[2]};
  {  // v-extremes of the ellipse: disc(v) = k2 v^2 + k1 v + k0
    double qb, qc, d[3];
    for (int k = 0; k < 3; ++k) {
      coeffs(k - 1.0, qb, qc);
      d[k] = qb * qb - 4 * qa * qc;
    }
    const double k2 = 0.5 * (d[2] + d[0]) - d[1], k1 = 0.5 * (d[2] - d[0]), k0 = d[1];
    const double dd = k1 * k1 - 4 * k2 * k0;
    if (k2 != 0 && dd >= 0) {
      br.push_back((-k1 - std::sqrt(dd)) / (2 * k2));
      br.push_back((-k1 + std::sqrt(dd)) / (2 * k2));
    }
  }
  for (int i = 0; i < 3; ++i) {  // edge points on the cone surface
    const Point3 d0 = Sub(vs[i], p), e = Sub(vs[(i + 1) % 3], vs[i]);
    const double A = GDot(e, e, B), Bq = 2 * GDot(d0, e, B), C = GDot(d0, d0, B);
    const double disc = Bq * Bq - 4 * A * C;
    if (A == 0 || disc < 0) continue;
    for (double sgn : {-1.0, 1.0}) {
      const double t = (-Bq + sgn * std::sqrt(disc)) / (2 * A);
      if (t > 0 && t < 1) br.push_back(Dot(Sub(Add(vs[i], Mul(t, e)), o), ev));
    }
  }
  const double total = IntegrateSlices(br, v, slice, 1e-14, 1 / std::sqrt(-qa));
  return total;
}

// Random superinclined triangles (normals within ~25° of the stream) upstream of P, from fully
// covering the cone's section to straddling it and missing it.
struct SuperCase {
  Point3 a, b, c, p;
  double B;
};
std::vector<SuperCase> SuperinclinedCases(int count) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<SuperCase> cases;
  while (static_cast<int>(cases.size()) < count) {
    const double M = 1.5 + 8 * std::abs(U(rng)), B = std::sqrt(M * M - 1);
    const double size = 0.2 + 2 * std::abs(U(rng));
    // A plane x = x0 + sy y + sz z with small slopes (normal near the stream).
    const double sy = 0.3 * U(rng), sz = 0.3 * U(rng), x0 = -1 - std::abs(U(rng));
    auto on = [&](double y, double z) { return Point3{x0 + sy * y + sz * z, y, z}; };
    SuperCase k{on(size * U(rng), size * U(rng)), on(size * U(rng), size * U(rng)), on(size * U(rng), size * U(rng)),
                {0.3 * U(rng), 0.3 * U(rng), 0.3 * U(rng)}, B};
    const Point3 cr = Cross(Sub(k.b, k.a), Sub(k.c, k.a));
    const Point3 n = Unit(cr);
    if (std::sqrt(Dot(cr, cr)) < 0.05 * size * size) continue;   // not too thin
    if (1 - M * M * n.x * n.x > -0.05) continue;                  // clearly superinclined
    cases.push_back(k);
  }
  return cases;
}

TEST(SuperinclinedInfluence, H1MatchesTheSliceOracle) {
  const OracleConverged converged;
  double worst = 0;
  int nonzero = 0;
  for (const auto& k : SuperinclinedCases(400)) {
    const SuperinclinedInfluence s = SuperinclinedTriangleInfluence(k.a, k.b, k.c, k.p, k.B);
    ASSERT_TRUE(s.valid);
    const double ref = OracleH1Superinclined(k.a, k.b, k.c, k.p, k.B);
    const double scale = 1.0 / k.B;  // H1 ~ (area / B) / distance
    worst = std::max(worst, std::abs(s.H1 - ref) / scale);
    nonzero += ref != 0;
    ASSERT_NEAR(s.H1, ref, 1e-13 * scale) << k.a.x << " " << k.B;  // measured 4.4e-15
  }
  std::printf("  superinclined H1 vs oracle: worst %.2e (relative to 1/B), %d of 400 nonzero\n", worst, nonzero);
  EXPECT_GT(nonzero, 200);
}

TEST(SuperinclinedInfluence, FullSectionGivesTheClosedForm) {
  // A triangle that contains the whole section of the cone by the plane x = x0 (a disk of radius
  // (xP - x0)/B around P's foot).
  const double B = 2.0, x0 = -1.0;
  const Point3 a{x0, -10, -10}, b{x0, 10, -10}, c{x0, 0, 20}, p{0, 0, 0};
  const SuperinclinedInfluence s = SuperinclinedTriangleInfluence(a, b, c, p, B);
  ASSERT_TRUE(s.valid);
  // Direct: ∫∫_{disk r <= (xP - x0)/B} dy dz / sqrt((xP-x0)^2 - B^2 r^2) = 2π (xP - x0) / B^2.
  EXPECT_NEAR(s.H1, 2 * kPi * (p.x - x0) / (B * B), 1e-13);
  // Moving P downstream by d grows the section: dH1/dx = 2π / B^2; sideways it is flat.
  EXPECT_NEAR(s.grad.x, 2 * kPi / (B * B), 1e-12);
  EXPECT_NEAR(s.grad.y, 0.0, 1e-12);
  EXPECT_NEAR(s.grad.z, 0.0, 1e-12);
  // Upstream of the plane the integral vanishes.
  EXPECT_EQ(SuperinclinedTriangleInfluence(a, b, c, {-2, 0, 0}, B).H1, 0.0);
}

TEST(SuperinclinedInfluence, GradientMatchesCentralDifferences) {
  double worst = 0;
  for (const auto& k : SuperinclinedCases(300)) {
    const SuperinclinedInfluence s = SuperinclinedTriangleInfluence(k.a, k.b, k.c, k.p, k.B);
    const double h = 1e-6, an[3] = {s.grad.x, s.grad.y, s.grad.z};
    double err = 0, scale = 1e-3;
    for (int e = 0; e < 3; ++e) {
      Point3 pp = k.p, pm = k.p;
      (&pp.x)[e] += h;
      (&pm.x)[e] -= h;
      const double fd = (SuperinclinedTriangleInfluence(k.a, k.b, k.c, pp, k.B).H1 -
                         SuperinclinedTriangleInfluence(k.a, k.b, k.c, pm, k.B).H1) / (2 * h);
      err = std::max(err, std::abs(fd - an[e]));
      scale = std::max(scale, std::abs(an[e]));
    }
    worst = std::max(worst, err / scale);
  }
  std::printf("  superinclined gradient vs central differences: worst %.2e\n", worst);
  EXPECT_LT(worst, 2e-6);  // measured 1.1e-7: truncation and round-off of h = 1e-6
}

TEST(SuperinclinedInfluence, SubinclinedPanelsAreNotEvaluated) {
  EXPECT_FALSE(SuperinclinedTriangleInfluence({0, 0, 0}, {1, 0.3, 0}, {1, -0.3, 0}, {3, 0, 0}, 2.0).valid);
}
}  // namespace
}  // namespace hypan::kernels

namespace hypan::kernels {
namespace {

// ∇_P H1 (edge form) against central differences of H1, which the oracle above verifies:
// random subinclined triangles and points at M 1.2-4, including points beside and near the plane.
TEST(SourceGradient, MatchesCentralDifferencesOfH1) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  int checked = 0;
  double worst = 0;
  for (int t = 0; t < 1500; ++t) {
    const double M = 1.2 + 2.8 * std::abs(U(rng)), B = std::sqrt(M * M - 1);
    const Point3 a{U(rng), U(rng), U(rng)}, b{U(rng), U(rng), U(rng)}, c{U(rng), U(rng), U(rng)};
    const Point3 p{3 + U(rng), 0.3 * U(rng), 0.3 * U(rng)};
    const SupersonicPanelFrame f = MakeSupersonicPanelFrame(a, b, c, B);
    if (f.status != PanelInclination::kSubinclined || f.q < 0.05) continue;
    const SupersonicSourceGradient g = SourceGradient(f, a, b, c, p);
    const double h = 1e-6;
    const double an[3] = {g.grad.x, g.grad.y, g.grad.z};
    double scale = 1e-3, err = 0;
    for (int k = 0; k < 3; ++k) {
      Point3 pp = p, pm = p;
      (&pp.x)[k] += h;
      (&pm.x)[k] -= h;
      const double fd = (SupersonicTriangleInfluence(a, b, c, pp, B).H1 - SupersonicTriangleInfluence(a, b, c, pm, B).H1) / (2 * h);
      err = std::max(err, std::abs(fd - an[k]));
      scale = std::max(scale, std::abs(an[k]));
    }
    worst = std::max(worst, err / scale);
    ++checked;
  }
  EXPECT_GT(checked, 500);
  // Central differences at h = 1e-6 carry ~1e-9 truncation and round-off; a point within h of
  // a Mach wave of a vertex (where ∇H1 is singular) costs more: measured worst 2.3e-6.
  EXPECT_LT(worst, 2e-5);
}

TEST(SourceGradient, OneSidedLimitsOnThePanelJumpByTheSourceDensity) {
  // Conormal derivative of H1 just above minus just below a control point: hH3 jumps by -2π.
  const double B = 2.0;
  const Point3 a{0, 0, 0}, b{1, 0.3, 0.05}, c{1, -0.3, -0.02};
  const SupersonicPanelFrame f = MakeSupersonicPanelFrame(a, b, c, B);
  ASSERT_EQ(f.status, PanelInclination::kSubinclined);
  const Point3 centroid{2.0 / 3, 0.0, 0.01};
  const auto up = SourceGradient(f, a, b, c, centroid, +1), down = SourceGradient(f, a, b, c, centroid, -1);
  const Point3 cn{-B * B * f.n.x, f.n.y, f.n.z};  // the conormal
  const double jump = cn.x * (up.grad.x - down.grad.x) + cn.y * (up.grad.y - down.grad.y) + cn.z * (up.grad.z - down.grad.z);
  EXPECT_NEAR(jump, -2 * std::numbers::pi, 1e-12);
  // Tangential components are continuous across the sheet.
  const Point3 off{centroid.x + 1e-9 * f.n.x, centroid.y + 1e-9 * f.n.y, centroid.z + 1e-9 * f.n.z};
  const auto near = SourceGradient(f, a, b, c, off);
  EXPECT_NEAR(near.hH3, up.hH3, 1e-6);
  EXPECT_NEAR(near.grad.x, up.grad.x, 1e-6);
  EXPECT_NEAR(near.grad.y, up.grad.y, 1e-6);
}

}  // namespace
}  // namespace hypan::kernels
