#pragma once
// Shared pieces of the kernels' quadrature oracles (tests/unit/supersonic_influence_test.cpp,
// tests/unit/harmonic_influence_test.cpp): small vector helpers, tanh-sinh and Gauss-Legendre
// quadrature, the panel sliced in Euclidean in-plane coordinates, and random test panels.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "hypan/kernels/mach_cone.h"

namespace hypan::kernels::oracle {

inline constexpr double kPi = std::numbers::pi;

inline Point3 Add(const Point3& u, const Point3& v) { return {u.x + v.x, u.y + v.y, u.z + v.z}; }
inline Point3 Sub(const Point3& u, const Point3& v) { return {u.x - v.x, u.y - v.y, u.z - v.z}; }
inline Point3 Mul(double s, const Point3& u) { return {s * u.x, s * u.y, s * u.z}; }
inline double Dot(const Point3& u, const Point3& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
inline Point3 Cross(const Point3& u, const Point3& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
inline Point3 Unit(const Point3& u) { return Mul(1 / std::sqrt(Dot(u, u)), u); }
inline double GDot(const Point3& u, const Point3& v, double B) { return u.x * v.x - B * B * (u.y * v.y + u.z * v.z); }

// ---------------------------------------------------------------------------------- quadrature
// Tanh-sinh on [lo, hi], refined by halving the step until two levels agree to rel_tol (or to
// abs_tol, for pieces whose value is round-off noise against the whole integral).
inline int g_unconverged = 0;  // intervals where TanhSinh hit its last level (checked by the tests)
inline double TanhSinh(const std::function<double(double)>& f, double lo, double hi, double rel_tol, double abs_tol) {
  const double c = 0.5 * (lo + hi), r = 0.5 * (hi - lo);
  if (!(r > 0)) return 0;
  auto pair_sum = [&](double t) {
    const double u = 0.5 * kPi * std::sinh(t);
    const double ch = std::cosh(u);
    const double w = r * 0.5 * kPi * std::cosh(t) / (ch * ch);
    const double delta = r * 2 / (std::exp(2 * u) + 1);  // distance from the end, no cancellation
    double s = 0;
    if (lo + delta > lo && lo + delta < hi) s += f(lo + delta);
    if (hi - delta < hi && hi - delta > lo) s += f(hi - delta);
    return w * s;
  };
  constexpr double kTmax = 4.0;
  double step = 0.5, sum = r * 0.5 * kPi * f(c);
  for (double t = step; t <= kTmax; t += step) sum += pair_sum(t);
  double prev = sum * step, last_diff = 0;
  for (int level = 1; level <= 12; ++level) {
    step *= 0.5;
    for (double t = step; t <= kTmax; t += 2 * step) sum += pair_sum(t);
    const double cur = sum * step;
    last_diff = cur - prev;
    if (level >= 3 && std::abs(cur - prev) <= std::max(rel_tol * std::abs(cur), abs_tol)) return cur;
    prev = cur;
  }
  // Out of levels: count it unless the last correction is still below 100 abs_tol (pieces with a
  // kink the breakpoints missed converge algebraically; at 1e-14 of the panel scale that is moot).
  if (std::abs(last_diff) > 100 * abs_tol) ++g_unconverged;
  return prev;
}

// Every test that uses the oracle requires all its tanh-sinh intervals to have converged.
struct OracleConverged {
  OracleConverged() { g_unconverged = 0; }
  ~OracleConverged() { EXPECT_EQ(g_unconverged, 0) << "oracle quadrature did not converge"; }
};

// Gauss-Legendre nodes/weights on [-1, 1] (Newton on P_n).
struct GaussRule {
  std::vector<double> x, w;
};
inline GaussRule Legendre(int n) {
  GaussRule g{std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < n; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    g.x[i] = x;
    g.w[i] = 2 / ((1 - x * x) * dp * dp);
  }
  return g;
}
inline double CompositeGauss(const std::function<double(double)>& f, double lo, double hi, int pieces) {
  static const GaussRule g = Legendre(20);
  double sum = 0;
  const double hw = 0.5 * (hi - lo) / pieces;
  for (int p = 0; p < pieces; ++p) {
    const double c = lo + (2 * p + 1) * hw;
    for (size_t i = 0; i < g.x.size(); ++i) sum += g.w[i] * f(c + hw * g.x[i]);
  }
  return sum * hw;
}

// The panel in Euclidean in-plane coordinates about P's foot o: u along e_u (the in-plane
// projection of x̂, any in-plane unit if there is none), v along e_v = n × e_u; P = o + he n.
// Both oracles slice it at constant v.
struct SlicedPanel {
  Point3 n, eu, ev, o;
  double he;
  double u[3], v[3];
  // The triangle's chord on the slice v = vv: false if the slice misses it.
  bool Chord(double vv, double& ua, double& ub) const {
    ua = 1e300, ub = -1e300;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      if ((v[i] - vv) * (v[j] - vv) > 0 || v[i] == v[j]) continue;
      const double uu = u[i] + (vv - v[i]) * (u[j] - u[i]) / (v[j] - v[i]);
      ua = std::min(ua, uu);
      ub = std::max(ub, uu);
    }
    return ub > ua;
  }
};

inline SlicedPanel SlicePanel(const Point3& a, const Point3& b, const Point3& c, const Point3& p) {
  SlicedPanel s;
  s.n = Unit(Cross(Sub(b, a), Sub(c, a)));
  const Point3 eu = Sub({1, 0, 0}, Mul(s.n.x, s.n));
  s.eu = Dot(eu, eu) > 1e-20 ? Unit(eu) : Unit(Cross(s.n, {0, 0, 1}));
  s.ev = Cross(s.n, s.eu);
  s.he = Dot(s.n, Sub(p, a));
  s.o = Sub(p, Mul(s.he, s.n));
  const Point3 vs[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    s.u[i] = Dot(Sub(vs[i], s.o), s.eu);
    s.v[i] = Dot(Sub(vs[i], s.o), s.ev);
  }
  return s;
}

// Tanh-sinh over the slices between the sorted breakpoints, within the panel's v range; pieces
// below 1e-16 × (v range) × abs_scale count as converged.
inline double IntegrateSlices(std::vector<double> br, const double v[3], const std::function<double(double)>& slice,
                              double rel_tol, double abs_scale) {
  const double vmin = std::min({v[0], v[1], v[2]}), vmax = std::max({v[0], v[1], v[2]});
  std::sort(br.begin(), br.end());
  double total = 0;
  for (size_t k = 0; k + 1 < br.size(); ++k) {
    const double lo = std::max(br[k], vmin), hi = std::min(br[k + 1], vmax);
    if (hi > lo) total += TanhSinh(slice, lo, hi, rel_tol, 1e-16 * (vmax - vmin) * abs_scale);
  }
  return total;
}

// ---------------------------------------------------------------------------------- slice oracle
// ∫∫_{panel ∩ cone} f(Q) dS / R by slices; f == nullptr: f = 1 with the exact inner integral.
// For smooth f the inner integral uses u = u- - w, w = Δ sinh²ρ (du / R = 2 dρ / √qa, smooth in
// ρ) and composite Gauss-Legendre.
inline double OracleIntegral(const Point3& a, const Point3& b, const Point3& c, const Point3& p, double B,
                             double rel_tol, const std::function<double(const Point3&)>* f) {
  const SlicedPanel sp = SlicePanel(a, b, c, p);
  const Point3 &n = sp.n, &eu = sp.eu, &ev = sp.ev, &o = sp.o;
  const double he = sp.he;
  const double* v = sp.v;
  const Point3 vs[3] = {a, b, c};
  const double qa = GDot(eu, eu, B);
  auto slice = [&](double vv) {
    double ua, ub;
    if (!sp.Chord(vv, ua, ub)) return 0.0;
    const Point3 w = Sub(Mul(vv, ev), Mul(he, n));  // Q - P = u e_u + w
    const double qb = 2 * GDot(eu, w, B), qc = GDot(w, w, B);
    const double sq = std::sqrt(std::max(qb * qb - 4 * qa * qc, 0.0));
    const double um = qb > 0 ? (-qb - sq) / (2 * qa) : 2 * qc / (-qb + sq);
    const double delta = sq / qa;
    const double hi = std::min(ub, um);
    if (!(hi > ua)) return 0.0;
    const double w1 = um - ua, w2 = um - hi;
    if (f == nullptr)
      return 2 / std::sqrt(qa) *
             std::log((std::sqrt(w1) + std::sqrt(w1 + delta)) / (std::sqrt(w2) + std::sqrt(w2 + delta)));
    const double r1 = std::asinh(std::sqrt(w1 / delta)), r2 = std::asinh(std::sqrt(w2 / delta));
    auto g = [&](double rho) {
      const double sh = std::sinh(rho), uu = um - delta * sh * sh;
      return (*f)(Add(Add(o, Mul(uu, eu)), Mul(vv, ev)));
    };
    return 2 / std::sqrt(qa) * CompositeGauss(g, r2, r1, 24);
  };
  std::vector<double> br = {v[0], v[1], v[2], 0.0};
  for (int i = 0; i < 3; ++i) {  // edge points on the cone surface
    const Point3 d0 = Sub(vs[i], p), e = Sub(vs[(i + 1) % 3], vs[i]);
    const double A = GDot(e, e, B), Bq = 2 * GDot(d0, e, B), C = GDot(d0, d0, B);
    double ts[2] = {-1, -1};
    if (std::abs(A) > 1e-3 * Dot(e, e)) {
      // Re-centre at the stationary point t0 of R^2(t): R^2 = A (t - t0)^2 + R^2(t0), with
      // R^2(t0) evaluated directly (small and accurate when the edge passes near P, where the
      // discriminant form cancels).
      const double t0 = -Bq / (2 * A);
      const Point3 dc = Add(d0, Mul(t0, e));
      const double half = -GDot(dc, dc, B) / A;
      if (half >= 0) {
        ts[0] = t0 - std::sqrt(half);
        ts[1] = t0 + std::sqrt(half);
      }
    } else {
      // Edge close to a Mach-cone generator: the stable quadratic formula (one root near -C/Bq).
      const double disc = Bq * Bq - 4 * A * C;
      if (disc < 0) continue;
      const double tq = -0.5 * (Bq + std::copysign(std::sqrt(disc), Bq));
      ts[0] = A != 0 ? tq / A : -1.0;
      ts[1] = tq != 0 ? C / tq : -1.0;
    }
    for (double t : ts) {
      if (t > 0 && t < 1) br.push_back(Dot(Sub(Add(vs[i], Mul(t, e)), o), ev));
    }
  }
  // The slice integral is O(1/√qa); 1e-16 of (range × that) is below round-off of the total.
  return IntegrateSlices(br, v, slice, rel_tol, 1 / std::sqrt(qa));
}

inline double OracleH1(const Point3& a, const Point3& b, const Point3& c, const Point3& p, double B,
                       double rel_tol = 1e-14) {
  return OracleIntegral(a, b, c, p, B, rel_tol, nullptr);
}

struct Case {
  Point3 a, b, c, p;
  double B;
};

inline double MachB(double M) { return std::sqrt(M * M - 1); }
inline constexpr double kMachs[] = {1.2, 2.0, 6.0, 20.0};

// A random subinclined panel of streamwise size ~1 and cross-stream size ~1/B (the cone's).
struct PanelGen {
  std::mt19937_64 rng{20261213};
  double U(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  Case Panel(double B) {
    const double M = std::sqrt(1 + B * B);
    for (;;) {
      const double nx = U(-0.9, 0.9) / M, phi = U(0, 2 * kPi), s = std::sqrt(1 - nx * nx);
      const Point3 n{nx, s * std::cos(phi), s * std::sin(phi)};
      const Point3 eu = Unit(Sub({1, 0, 0}, Mul(nx, n))), ev = Cross(n, eu);
      const Point3 o{U(-1, 1), U(-1, 1) / B, U(-1, 1) / B};
      Point3 v[3];
      for (auto& vi : v) vi = Add(o, Add(Mul(U(-1, 1), eu), Mul(1.5 * U(-1, 1) / B, ev)));
      const Point3 cr = Cross(Sub(v[1], v[0]), Sub(v[2], v[0]));
      // Reject slivers (area small against the squared longest side, in cone-scaled units).
      auto scaled = [&](const Point3& d) { return Point3{d.x, B * d.y, B * d.z}; };
      const Point3 crs = Cross(scaled(Sub(v[1], v[0])), scaled(Sub(v[2], v[0])));
      double lmax = 0;
      for (int i = 0; i < 3; ++i) {
        const Point3 e = scaled(Sub(v[(i + 1) % 3], v[i]));
        lmax = std::max(lmax, Dot(e, e));
      }
      if (std::sqrt(Dot(crs, crs)) < 0.1 * lmax || Dot(cr, cr) == 0) continue;
      return {v[0], v[1], v[2], {0, 0, 0}, B};
    }
  }
  Point3 Normal(const Case& k) { return Unit(Cross(Sub(k.b, k.a), Sub(k.c, k.a))); }
  // A point of the panel plane: barycentric (w0, w1, 1 - w0 - w1).
  Point3 InPlane(const Case& k, double w0, double w1) {
    return Add(Add(Mul(w0, k.a), Mul(w1, k.b)), Mul(1 - w0 - w1, k.c));
  }
};

inline int VerticesInCone(const Case& k) {
  const MachCone cone = MachCone::Upstream(k.p, k.B, 0);
  return PointInCone(cone, k.a) + PointInCone(cone, k.b) + PointInCone(cone, k.c);
}

// Relative error, or absolute where the reference is below 1e-4 (typical H1 here is 1e-2 .. 1).
inline double Err(double value, double ref) { return std::abs(value - ref) / std::max(std::abs(ref), 1e-4); }

struct Stat {
  const char* name;
  int cases = 0;
  double max_err = 0;
  void Add(double e) {
    ++cases;
    max_err = std::max(max_err, e);
  }
  void Print() const { std::printf("  %-40s cases %4d  max err %.2e\n", name, cases, max_err); }
};

}  // namespace hypan::kernels::oracle
