#include "hypan/engine/lifting/planar_lifting_surface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "hypan/engine/core/errors.h"
#include "hypan/kernels/supersonic_influence.h"

namespace hypan::engine {
namespace {

using kernels::Point3;

double Lerp(double a, double b, double t) { return a + t * (b - a); }

// Leading and trailing edges at y, inside [y_first, y_last].
PlanformStation At(const Planform& p, double y) {
  const auto& s = p.stations;
  std::size_t k = 0;
  while (k + 2 < s.size() && y > s[k + 1].y) ++k;
  const double t = (y - s[k].y) / (s[k + 1].y - s[k].y);
  return {y, Lerp(s[k].x_le, s[k + 1].x_le, t), Lerp(s[k].x_te, s[k + 1].x_te, t)};
}

// The most upstream disturbed x at span position y: the downstream Mach cones of the leading
// edge, whose minimum over a straight segment is at an end or at the point abreast of y.
double MachEnvelope(const Planform& p, double B, double y) {
  double x = std::numeric_limits<double>::infinity();
  for (const PlanformStation& v : p.stations) x = std::min(x, v.x_le + B * std::abs(y - v.y));
  if (y >= p.stations.front().y && y <= p.stations.back().y) x = std::min(x, At(p, y).x_le);
  return x;
}

// How a chordwise run spaces its quads: evenly, or clustered (cosine) toward the ends where
// the solution is singular like the inverse square root of the distance (a subsonic leading edge
// seen from the surface or from the diaphragm ahead of it).
enum class Cluster { kNone, kStart, kEnd, kBoth };

double ChordFraction(int i, int n, Cluster c) {
  const double u = static_cast<double>(i) / n, pi = std::numbers::pi;
  switch (c) {
    case Cluster::kStart:
      return 1 - std::cos(0.5 * pi * u);
    case Cluster::kEnd:
      return std::sin(0.5 * pi * u);
    case Cluster::kBoth:
      return 0.5 * (1 - std::cos(pi * u));
    default:
      return u;
  }
}

// Quads of the band [y0, y1] between x = xa(y) and xb(y) (straight between the ends).
void AddChordwiseRun(double y0, double y1, double xa0, double xa1, double xb0, double xb1, int n, Cluster c,
                     std::vector<StripQuad>& out) {
  for (int i = 0; i < n; ++i) {
    const double f0 = ChordFraction(i, n, c), f1 = ChordFraction(i + 1, n, c);
    out.push_back({y0, y1, Lerp(xa0, xb0, f0), Lerp(xa1, xb1, f0), Lerp(xa0, xb0, f1), Lerp(xa1, xb1, f1)});
  }
}

// Span positions across [y0, y1] for n strips, clustered (cosine) toward a free side edge where
// the lifting pressure goes like the square root of the distance from it.
double SpanStation(double y0, double y1, int j, int n, bool free0, bool free1) {
  const double u = static_cast<double>(j) / n, pi = std::numbers::pi;
  double f = u;
  if (free0 && free1)
    f = 0.5 * (1 - std::cos(pi * u));
  else if (free1)
    f = std::sin(0.5 * pi * u);
  else if (free0)
    f = 1 - std::cos(0.5 * pi * u);
  return Lerp(y0, y1, f);
}

// The diaphragm beside an end station: `bands` bands outward whose widths grow as k^2 (the
// clustering mirrored; the first about as wide as the end strip), until the Mach envelope reaches
// the end's trailing edge (beyond it nothing reaches the surface when the trailing edge is
// supersonic). `dir` is +1 beyond the last station, -1 before the first.
void AddSideDiaphragm(const Planform& p, double B, const PlanformStation& end, double width, int dir, int chordwise,
                      int max_bands, std::vector<StripQuad>& out) {
  const double x_end = end.x_te, x_m0 = MachEnvelope(p, B, end.y);
  const double reach = (x_end - x_m0) / B;  // envelope slope is B beyond every station
  if (!(reach > 0)) return;
  const int bands = static_cast<int>(std::clamp(std::ceil(std::sqrt(reach / width) - 1e-9), 1.0, double(max_bands)));
  for (int k = 0; k < bands; ++k) {
    const double d0 = reach * k * k / (bands * bands), d1 = reach * (k + 1.0) * (k + 1.0) / (bands * bands);
    const double xm0 = x_m0 + B * d0, xm1 = k + 1 == bands ? x_end : x_m0 + B * d1;
    if (dir > 0)
      AddChordwiseRun(end.y + d0, end.y + d1, xm0, xm1, x_end, x_end, chordwise, Cluster::kNone, out);
    else
      AddChordwiseRun(end.y - d1, end.y - d0, xm1, xm0, x_end, x_end, chordwise, Cluster::kNone, out);
  }
}

// Calls f(a, b, c, p) for the quad's two triangles (a0 b0 b1, a0 b1 a1; a zero-area one left
// out) with P at height pz above the plane, unless P's upstream Mach cone cannot reach the quad
// (quick reject).
template <class F>
void ForEachTriangle(const StripQuad& q, double px, double py, double B, F&& f, double pz = 0) {
  if (std::min(q.xa0, q.xa1) >= px) return;
  const double dy = std::max({q.y0 - py, 0.0, py - q.y1});
  if (px - std::min(q.xa0, q.xa1) < B * std::hypot(dy, pz)) return;
  const Point3 a0{q.xa0, q.y0, 0}, b0{q.xb0, q.y0, 0}, b1{q.xb1, q.y1, 0}, a1{q.xa1, q.y1, 0}, p{px, py, pz};
  const double tiny = 1e-13 * (q.y1 - q.y0) * (q.y1 - q.y0);
  for (const auto& [a, b, c] : {std::array{a0, b0, b1}, std::array{a0, b1, a1}}) {
    const double twice_area = std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    if (twice_area > tiny) f(a, b, c, p);
  }
}

// H1 = ∫∫ dS/R of the quad's part in P's upstream Mach cone (P at height pz above the plane).
double QuadH1(const StripQuad& q, double px, double py, double B, double pz = 0) {
  double h1 = 0;
  ForEachTriangle(
      q, px, py, B,
      [&](const Point3& a, const Point3& b, const Point3& c, const Point3& p) {
        h1 += kernels::SupersonicTriangleInfluence(a, b, c, p, B).H1;
      },
      pz);
  return h1;
}

// Ψ = ∫∫ cos(μR)/R dS of the quad's part in P's upstream Mach cone (P in the plane); H1 at μ = 0.
double QuadPsi(const StripQuad& q, double px, double py, double B, double mu,
               const kernels::HarmonicKernelOptions& options) {
  // A point on the quad's own boundary (an edge mid-point) would be a vertex of the kernel's
  // sub-triangles, where its R-moments are 0/0: that quad is integrated whole. R is at most the
  // quad's size there, so the expansion's remainder ½C''(R² − s_c)² stays small.
  const bool touching = py >= q.y0 && py <= q.y1 && px <= std::max(q.xb0, q.xb1) + 1e-12 * (q.y1 - q.y0);
  kernels::HarmonicKernelOptions use = options;
  if (touching) use.max_level = 0;
  double psi = 0;
  ForEachTriangle(q, px, py, B, [&](const Point3& a, const Point3& b, const Point3& c, const Point3& p) {
    const kernels::SupersonicPanelFrame f = kernels::MakeSupersonicPanelFrame(a, b, c, B);
    psi += kernels::HarmonicSourceGradient(f, a, b, c, p, false, mu, use).psi;
  });
  return psi;
}

// φ/U at (x, y, z ≥ 0), z = 0+ on the plane, from the incidences a = -w/U of both sets of quads
// (the upper side's source sheet: the same integral off the plane).
double Potential(const LiftingSurfaceMesh& m, const std::vector<double>& a_surface,
                 const std::vector<double>& a_diaphragm, double x, double y, double z = 0) {
  double sum = 0;
  for (std::size_t j = 0; j < m.surface.size(); ++j) sum += a_surface[j] * QuadH1(m.surface[j], x, y, m.B, z);
  for (std::size_t j = 0; j < m.diaphragm.size(); ++j) sum += a_diaphragm[j] * QuadH1(m.diaphragm[j], x, y, m.B, z);
  return sum / std::numbers::pi;
}

// Whether quad i's upstream edge is quad i - 1's downstream one (the chordwise run of a strip).
bool ContinuesRun(const LiftingSurfaceMesh& m, std::size_t i) {
  if (i == 0) return false;
  const StripQuad &p = m.surface[i - 1], &q = m.surface[i];
  return p.y0 == q.y0 && p.y1 == q.y1 && p.xb0 == q.xa0 && p.xb1 == q.xa1;
}

// f(x, y) at the mid-points of every surface quad's upstream (a) and downstream (b) edges, each
// point once: a quad that continues its strip's run takes its predecessor's downstream value.
template <class T, class F>
void EdgeValues(const LiftingSurfaceMesh& m, const F& f, std::vector<T>& at_a, std::vector<T>& at_b) {
  const std::size_t ns = m.surface.size();
  at_a.assign(ns, T{});
  at_b.assign(ns, T{});
#pragma omp parallel for schedule(dynamic, 4)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(ns); ++i) {
    const StripQuad& q = m.surface[i];
    const double ym = 0.5 * (q.y0 + q.y1);
    if (!ContinuesRun(m, i)) at_a[i] = f(0.5 * (q.xa0 + q.xa1), ym);
    at_b[i] = f(0.5 * (q.xb0 + q.xb1), ym);
  }
  for (std::size_t i = 1; i < ns; ++i)
    if (ContinuesRun(m, i)) at_a[i] = at_b[i - 1];
}

// φ/U at the mid-points of every surface quad's upstream (a) and downstream (b) edges.
void EdgePotentials(const LiftingSurfaceMesh& m, const std::vector<double>& a_surface,
                    const std::vector<double>& a_diaphragm, std::vector<double>& phi_a, std::vector<double>& phi_b) {
  EdgeValues(
      m, [&](double x, double y) { return Potential(m, a_surface, a_diaphragm, x, y); }, phi_a, phi_b);
}

// φ_x/U of each surface quad along its mid-line from its edge potentials.
std::vector<double> MidlineDerivative(const LiftingSurfaceMesh& m, const std::vector<double>& phi_a,
                                      const std::vector<double>& phi_b) {
  std::vector<double> out(m.surface.size(), 0.0);
  for (std::size_t i = 0; i < m.surface.size(); ++i) {
    const StripQuad& q = m.surface[i];
    const double dx = 0.5 * ((q.xb0 + q.xb1) - (q.xa0 + q.xa1));
    out[i] = dx > 0 ? (phi_b[i] - phi_a[i]) / dx : 0.0;
  }
  return out;
}

double HalfThickness(Airfoil airfoil, double tau, double xbar) {
  switch (airfoil) {
    case Airfoil::kDoubleWedge:
      return tau * std::min(xbar, 1 - xbar);
    case Airfoil::kBiconvex:
      return 2 * tau * xbar * (1 - xbar);
    default:
      return 0;
  }
}

}  // namespace

std::vector<std::complex<double>> SolvePlanarLiftingHarmonic(const LiftingSurfaceMesh& m, double k,
                                                             const std::vector<std::complex<double>>& incidence,
                                                             const kernels::HarmonicKernelOptions& options) {
  using C = std::complex<double>;
  if (incidence.size() != m.surface.size())
    throw InputError("incidence",
                     fmt::format("{} incidences for {} surface quads", incidence.size(), m.surface.size()));
  const double B = m.B, mach2 = B * B + 1;
  const double lambda = k * mach2 / (B * B), mu = k * std::sqrt(mach2) / (B * B);
  const std::size_t nd = m.diaphragm.size(), ns = m.surface.size();
  // Basis amplitudes: a(Q) = ã e^{-iλ x_Q} on each quad, ã from its centroid value.
  std::vector<C> a_s(ns), a_d(nd, 0.0);
  for (std::size_t j = 0; j < ns; ++j) a_s[j] = incidence[j] * std::polar(1.0, lambda * m.surface[j].CentroidX());
  if (nd > 0) {
    Eigen::MatrixXd psi_dd(nd, nd);
    Eigen::MatrixXd rhs(nd, 2);
#pragma omp parallel for schedule(dynamic, 4)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(nd); ++i) {
      const double x = m.diaphragm[i].CentroidX(), y = m.diaphragm[i].CentroidY();
      for (std::size_t j = 0; j < nd; ++j) psi_dd(i, j) = QuadPsi(m.diaphragm[j], x, y, B, mu, options);
      C r = 0;
      for (std::size_t j = 0; j < ns; ++j) r -= a_s[j] * QuadPsi(m.surface[j], x, y, B, mu, options);
      rhs(i, 0) = r.real();
      rhs(i, 1) = r.imag();
    }
    const Eigen::MatrixXd sol = psi_dd.partialPivLu().solve(rhs);
    for (std::size_t i = 0; i < nd; ++i) a_d[i] = C(sol(i, 0), sol(i, 1));
  }
  auto potential = [&](double x, double y) {  // φ/U
    C sum = 0;
    for (std::size_t j = 0; j < ns; ++j) sum += a_s[j] * QuadPsi(m.surface[j], x, y, B, mu, options);
    for (std::size_t j = 0; j < nd; ++j) sum += a_d[j] * QuadPsi(m.diaphragm[j], x, y, B, mu, options);
    return sum * std::polar(1.0, -lambda * x) / std::numbers::pi;
  };
  std::vector<C> phi_a, phi_b, out(ns);
  EdgeValues(m, potential, phi_a, phi_b);
#pragma omp parallel for schedule(dynamic, 4)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(ns); ++i) {
    const StripQuad& q = m.surface[i];
    const double ym = 0.5 * (q.y0 + q.y1), xa = 0.5 * (q.xa0 + q.xa1), xb = 0.5 * (q.xb0 + q.xb1);
    if (!(xb > xa)) continue;
    // φ_x's mean exactly from the ends; φ's mean by two-point Gauss along the mid-line (φ turns by
    // λΔx across the quad; the quad's centre, on its diagonal, is a point the kernel cannot take).
    const C pa = phi_a[i], pb = phi_b[i];
    C mean = 0.5 * (pa + pb);
    if (k != 0) {
      const double xm = 0.5 * (xa + xb), g = 0.5 * (xb - xa) / std::sqrt(3.0);
      mean = 0.5 * (potential(xm - g, ym) + potential(xm + g, ym));
    }
    out[i] = 4.0 * ((pb - pa) / (xb - xa) + C(0, k) * mean);
  }
  return out;
}

std::vector<double> PlanarThicknessCpOff(const LiftingSurfaceMesh& m, const std::vector<double>& slope,
                                         const LiftingSurfaceMesh& target, double span_y, double span_z) {
  if (slope.size() != m.surface.size())
    throw InputError("slope", fmt::format("{} slopes for {} surface quads", slope.size(), m.surface.size()));
  std::vector<double> a(slope.size());
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = -slope[i];
  const std::vector<double> none(m.diaphragm.size(), 0.0);
  std::vector<double> phi_a, phi_b;
  EdgeValues(
      target, [&](double x, double s) { return Potential(m, a, none, x, s * span_y, std::abs(s * span_z)); }, phi_a,
      phi_b);
  std::vector<double> cp = MidlineDerivative(target, phi_a, phi_b);
  for (double& c : cp) c *= -2;
  return cp;
}

std::vector<double> SolvePlanarThickness(const LiftingSurfaceMesh& m, const std::vector<double>& slope) {
  if (slope.size() != m.surface.size())
    throw InputError("slope", fmt::format("{} slopes for {} surface quads", slope.size(), m.surface.size()));
  std::vector<double> a(slope.size());
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = -slope[i];  // incidence a = -w/U, w = U h'
  std::vector<double> phi_a, phi_b;
  EdgePotentials(m, a, std::vector<double>(m.diaphragm.size(), 0.0), phi_a, phi_b);
  std::vector<double> cp = MidlineDerivative(m, phi_a, phi_b);
  for (double& c : cp) c *= -2;  // Cp = -2 φ_x / U
  return cp;
}

std::vector<double> SectionSlopes(const Planform& p, const LiftingSurfaceMesh& m, Airfoil airfoil,
                                  double thickness_ratio) {
  std::vector<double> out(m.surface.size(), 0.0);
  if (airfoil == Airfoil::kFlat || thickness_ratio == 0) return out;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const StripQuad& q = m.surface[i];
    const PlanformStation e = At(p, 0.5 * (q.y0 + q.y1));
    const double c = e.x_te - e.x_le;
    if (!(c > 0)) continue;
    const double xa = 0.5 * (q.xa0 + q.xa1), xb = 0.5 * (q.xb0 + q.xb1);
    if (!(xb > xa)) continue;
    const double ha = c * HalfThickness(airfoil, thickness_ratio, (xa - e.x_le) / c);
    const double hb = c * HalfThickness(airfoil, thickness_ratio, (xb - e.x_le) / c);
    out[i] = (hb - ha) / (xb - xa);
  }
  return out;
}

double Planform::LeadingEdgeTan(double y) const {
  const auto& s = stations;
  std::size_t k = 0;
  while (k + 2 < s.size() && y > s[k + 1].y) ++k;
  return std::abs(s[k + 1].x_le - s[k].x_le) / (s[k + 1].y - s[k].y);
}

double Planform::Area() const {
  double s = 0;
  for (std::size_t k = 0; k + 1 < stations.size(); ++k)
    s += 0.5 * (stations[k + 1].y - stations[k].y) *
         ((stations[k].x_te - stations[k].x_le) + (stations[k + 1].x_te - stations[k + 1].x_le));
  return s;
}

Planform SingleSurface(const TrapezoidPlanform& t) {
  const double x_tip = t.x_root_le + t.span * t.tan_sweep_le;
  return {{{0, t.x_root_le, t.x_root_le + t.root_chord}, {t.span, x_tip, x_tip + t.tip_chord}}};
}

Planform MirroredWing(const TrapezoidPlanform& t) {
  const Planform half = SingleSurface(t);
  const PlanformStation tip = half.stations[1];
  return {{{-tip.y, tip.x_le, tip.x_te}, half.stations[0], tip}};
}

double StripQuad::CentroidX() const {
  // Polygon (a0, b0, b1, a1) by the shoelace moments.
  const double xs[4] = {xa0, xb0, xb1, xa1}, ys[4] = {y0, y0, y1, y1};
  double a2 = 0, cx = 0;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    const double c = xs[i] * ys[j] - xs[j] * ys[i];
    a2 += c;
    cx += (xs[i] + xs[j]) * c;
  }
  return cx / (3 * a2);
}

double StripQuad::CentroidY() const {
  const double l0 = xb0 - xa0, l1 = xb1 - xa1;
  return y0 + (y1 - y0) * (l0 + 2 * l1) / (3 * (l0 + l1));
}

LiftingSurfaceMesh MeshPlanform(const Planform& p, double mach, const LiftingMeshOptions& options) {
  if (!(mach > 1)) throw InputError("mach", fmt::format("a supersonic lifting surface needs M > 1, got {}", mach));
  if (options.chordwise < 1 || options.spanwise < 1)
    throw InputError("planform", "chordwise and spanwise panel counts must be at least 1");
  const auto& s = p.stations;
  if (s.size() < 2) throw InputError("planform", "a planform needs at least two stations");
  const double B = std::sqrt(mach * mach - 1);
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const double dy = s[k + 1].y - s[k].y;
    if (!(dy > 0) || !(s[k].x_te >= s[k].x_le) || !(s[k + 1].x_te >= s[k + 1].x_le) ||
        !(s[k].x_te - s[k].x_le + s[k + 1].x_te - s[k + 1].x_le > 0))
      throw InputError("planform", "planform stations must increase in span with non-negative chords");
    const double te_slope = std::abs(s[k + 1].x_te - s[k].x_te) / dy;
    if (te_slope >= B)
      throw InputError("planform",
                       fmt::format("the trailing edge between span stations {:g} and {:g} is subsonic at M = {:g} "
                                   "(tan of its sweep {:.4f} >= sqrt(M^2 - 1) = {:.4f}); the wake that such an edge "
                                   "needs is not modelled yet",
                                   s[k].y, s[k + 1].y, mach, te_slope, B));
  }
  LiftingSurfaceMesh m;
  m.B = B;
  const double chord_scale = std::max(s.front().x_te - s.front().x_le, s.back().x_te - s.back().x_le);
  double first_width = 0, last_width = 0;
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const int n = options.spanwise;
    const bool free0 = k == 0, free1 = k + 2 == s.size();
    for (int j = 0; j < n; ++j) {
      const double y0 = SpanStation(s[k].y, s[k + 1].y, j, n, free0, free1);
      const double y1 = SpanStation(s[k].y, s[k + 1].y, j + 1, n, free0, free1);
      if (free0 && j == 0) first_width = y1 - y0;
      if (free1 && j == n - 1) last_width = y1 - y0;
      const PlanformStation e0 = At(p, y0), e1 = At(p, y1);
      const double xm0 = std::min(MachEnvelope(p, B, y0), e0.x_le), xm1 = std::min(MachEnvelope(p, B, y1), e1.x_le);
      const bool subsonic_le = e0.x_le - xm0 > 1e-9 * chord_scale || e1.x_le - xm1 > 1e-9 * chord_scale;
      AddChordwiseRun(y0, y1, e0.x_le, e1.x_le, e0.x_te, e1.x_te, options.chordwise,
                      subsonic_le ? Cluster::kStart : Cluster::kNone, m.surface);
      if (subsonic_le)
        AddChordwiseRun(y0, y1, xm0, xm1, e0.x_le, e1.x_le, options.chordwise, Cluster::kBoth, m.diaphragm);
    }
  }
  AddSideDiaphragm(p, B, s.front(), first_width, -1, options.chordwise, 2 * options.spanwise, m.diaphragm);
  AddSideDiaphragm(p, B, s.back(), last_width, +1, options.chordwise, 2 * options.spanwise, m.diaphragm);
  if (m.diaphragm.size() > kMaxDiaphragmQuads)
    throw InputError("planform", fmt::format("{} diaphragm quads, more than {}: the dense diaphragm system would not "
                                             "fit; use fewer chordwise or spanwise panels",
                                             m.diaphragm.size(), kMaxDiaphragmQuads));
  return m;
}

PlanarLiftingSolution SolvePlanarLifting(const LiftingSurfaceMesh& m, const std::vector<double>& incidence) {
  if (incidence.size() != m.surface.size())
    throw InputError("incidence",
                     fmt::format("{} incidences for {} surface quads", incidence.size(), m.surface.size()));
  PlanarLiftingSolution out;
  const std::size_t nd = m.diaphragm.size(), ns = m.surface.size();
  out.diaphragm_upwash.assign(nd, 0.0);
  if (nd > 0) {
    // φ = 0 at each diaphragm centroid: A_dd a_d = -A_ds a_s.
    Eigen::MatrixXd a_dd(nd, nd);
    Eigen::VectorXd rhs(nd);
#pragma omp parallel for schedule(dynamic, 4)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(nd); ++i) {
      const double x = m.diaphragm[i].CentroidX(), y = m.diaphragm[i].CentroidY();
      for (std::size_t j = 0; j < nd; ++j) a_dd(i, j) = QuadH1(m.diaphragm[j], x, y, m.B);
      double r = 0;
      for (std::size_t j = 0; j < ns; ++j) r -= incidence[j] * QuadH1(m.surface[j], x, y, m.B);
      rhs(i) = r;
    }
    const Eigen::VectorXd a_d = a_dd.partialPivLu().solve(rhs);
    for (std::size_t i = 0; i < nd; ++i) out.diaphragm_upwash[i] = a_d(i);
  }
  std::vector<double> phi_a, phi_b;
  EdgePotentials(m, incidence, out.diaphragm_upwash, phi_a, phi_b);
  out.delta_cp = MidlineDerivative(m, phi_a, phi_b);
  for (std::size_t i = 0; i < ns; ++i) {
    const StripQuad& q = m.surface[i];
    out.delta_cp[i] *= 4;  // ΔCp = 4 φ_x / U
    const double area = q.Area();
    out.lift_area += out.delta_cp[i] * area;
    out.lift_moment_x += out.delta_cp[i] * area * q.CentroidX();
  }
  return out;
}

}  // namespace hypan::engine
