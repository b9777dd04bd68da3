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

// The diaphragm beside an end station at y_end: `bands` bands outward whose widths grow as k^2
// (the clustering mirrored; the first about as wide as the end strip), until the Mach envelope
// reaches x_end, the last trailing edge (beyond it nothing reaches a surface when the trailing
// edges are supersonic). `envelope(y)` is the Mach envelope of the leading edges; `dir` is +1
// beyond the last station, -1 before the first.
template <class Envelope>
void AddSideDiaphragm(const Envelope& envelope, double B, double y_end, double x_end, double width, int dir,
                      int chordwise, int max_bands, std::vector<StripQuad>& out) {
  const double x_m0 = envelope(y_end);
  const double reach = (x_end - x_m0) / B;  // envelope slope is B beyond every station
  if (!(reach > 0)) return;
  const int bands = static_cast<int>(std::clamp(std::ceil(std::sqrt(reach / width) - 1e-9), 1.0, double(max_bands)));
  for (int k = 0; k < bands; ++k) {
    const double d0 = reach * k * k / (bands * bands), d1 = reach * (k + 1.0) * (k + 1.0) / (bands * bands);
    const double xm0 = x_m0 + B * d0, xm1 = k + 1 == bands ? x_end : x_m0 + B * d1;
    if (dir > 0)
      AddChordwiseRun(y_end + d0, y_end + d1, xm0, xm1, x_end, x_end, chordwise, Cluster::kNone, out);
    else
      AddChordwiseRun(y_end - d1, y_end - d0, xm1, xm0, x_end, x_end, chordwise, Cluster::kNone, out);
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

// A planform's stations increase in span with non-negative chords; its trailing edge is supersonic.
void CheckPlanform(const Planform& p, double mach, double B) {
  const auto& s = p.stations;
  if (s.size() < 2) throw InputError("planform", "a planform needs at least two stations");
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const double dy = s[k + 1].y - s[k].y;
    if (!(dy > 0) || !(s[k].x_te >= s[k].x_le) || !(s[k + 1].x_te >= s[k + 1].x_le) ||
        !(s[k].x_te - s[k].x_le + s[k + 1].x_te - s[k + 1].x_le > 0))
      throw InputError("planform", "planform stations must increase in span with non-negative chords");
    const double te_slope = std::abs(s[k + 1].x_te - s[k].x_te) / dy;
    if (te_slope >= B)
      throw InputError("planform",
                       fmt::format("the trailing edge between span stations {:g} and {:g} is subsonic at M = {:g} "
                                   "(tan of its sweep {:.4f} >= sqrt(M^2 - 1) = {:.4f}): its wake reaches back onto "
                                   "the surface, which is not modelled yet",
                                   s[k].y, s[k + 1].y, mach, te_slope, B));
  }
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
  const bool wakes = std::any_of(m.wake_from_x.begin(), m.wake_from_x.end(), [](double x) { return !std::isnan(x); });
  if (nd > 0 && wakes) {
    // A wake carries its trailing edge's φ along the stream, φ(x) = φ(x_te) e^{-ik(x - x_te)}
    // (no pressure jump: φ_t + U φ_x = 0); with the basis's phase e^{-iλx} the row of a wake
    // centroid c is Ψ(c) - Ψ(te) e^{i(λ - k)(x_c - x_te)}: complex.
    Eigen::MatrixXcd psi_dd(nd, nd);
    Eigen::VectorXcd rhs(nd);
#pragma omp parallel for schedule(dynamic, 4)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(nd); ++i) {
      const double x = m.diaphragm[i].CentroidX(), y = m.diaphragm[i].CentroidY();
      const bool wake = m.IsWake(i);
      const C carry = wake ? std::polar(1.0, (lambda - k) * (x - m.wake_from_x[i])) : C(0);
      auto psi = [&](const StripQuad& q) {
        const double at_c = QuadPsi(q, x, y, B, mu, options);
        return wake ? C(at_c) - carry * QuadPsi(q, m.wake_from_x[i], y, B, mu, options) : C(at_c);
      };
      for (std::size_t j = 0; j < nd; ++j) psi_dd(i, j) = psi(m.diaphragm[j]);
      C r = 0;
      for (std::size_t j = 0; j < ns; ++j) r -= a_s[j] * psi(m.surface[j]);
      rhs(i) = r;
    }
    const Eigen::VectorXcd sol = psi_dd.partialPivLu().solve(rhs);
    for (std::size_t i = 0; i < nd; ++i) a_d[i] = sol(i);
  } else if (nd > 0) {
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
  const double B = std::sqrt(mach * mach - 1);
  CheckPlanform(p, mach, B);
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
  const auto envelope = [&](double y) { return MachEnvelope(p, B, y); };
  AddSideDiaphragm(envelope, B, s.front().y, s.front().x_te, first_width, -1, options.chordwise, 2 * options.spanwise,
                   m.diaphragm);
  AddSideDiaphragm(envelope, B, s.back().y, s.back().x_te, last_width, +1, options.chordwise, 2 * options.spanwise,
                   m.diaphragm);
  if (m.diaphragm.size() > kMaxDiaphragmQuads)
    throw InputError("planform", fmt::format("{} diaphragm quads, more than {}: the dense diaphragm system would not "
                                             "fit; use fewer chordwise or spanwise panels",
                                             m.diaphragm.size(), kMaxDiaphragmQuads));
  return m;
}

namespace {

// The planforms' extent: the largest of their coordinates and chords, for tolerances.
double ExtentOf(const std::vector<Planform>& pieces) {
  double scale = 0;
  for (const Planform& p : pieces)
    for (const PlanformStation& v : p.stations) scale = std::max({scale, std::abs(v.y), v.x_te - v.x_le});
  return scale;
}

bool Covers(const Planform& p, double y, double tol) {
  return y > p.stations.front().y - tol && y < p.stations.back().y + tol;
}

}  // namespace

void CheckPlanformsApart(const std::vector<Planform>& pieces) {
  const double tol = 1e-9 * ExtentOf(pieces);
  // Edges are straight between stations, so two planforms that are apart at every station of
  // either (and at the ends of their common span) are apart between.
  std::vector<double> ys;
  for (const Planform& p : pieces)
    for (const PlanformStation& v : p.stations) ys.push_back(v.y);
  for (double y : ys)
    for (std::size_t a = 0; a < pieces.size(); ++a)
      for (std::size_t b = a + 1; b < pieces.size(); ++b) {
        const Planform &pa = pieces[a], &pb = pieces[b];
        const double lo = std::max(pa.stations.front().y, pb.stations.front().y);
        const double hi = std::min(pa.stations.back().y, pb.stations.back().y);
        if (!(hi > lo + tol)) continue;  // no common span
        const double at = std::clamp(y, lo, hi);
        const PlanformStation ea = At(pa, at), eb = At(pb, at);
        if (ea.x_te > eb.x_le + tol && eb.x_te > ea.x_le + tol)
          throw InputError("planform",
                           fmt::format("planforms {} and {} overlap at span position {:g}", a + 1, b + 1, at));
      }
}

LiftingSurfaceMesh MeshPlanforms(const std::vector<Planform>& pieces, double mach,
                                 const std::vector<LiftingMeshOptions>& options) {
  if (pieces.empty() || options.size() != pieces.size())
    throw InputError("planform", "one panel layout per planform, at least one planform");
  if (pieces.size() == 1) return MeshPlanform(pieces.front(), mach, options.front());
  if (!(mach > 1)) throw InputError("mach", fmt::format("a supersonic lifting surface needs M > 1, got {}", mach));
  int chordwise = 1, spanwise = 1;
  for (const LiftingMeshOptions& o : options) {
    if (o.chordwise < 1 || o.spanwise < 1)
      throw InputError("planform", "chordwise and spanwise panel counts must be at least 1");
    chordwise = std::max(chordwise, o.chordwise), spanwise = std::max(spanwise, o.spanwise);
  }
  const double B = std::sqrt(mach * mach - 1);
  double x_end = -std::numeric_limits<double>::infinity();
  for (const Planform& p : pieces) {
    CheckPlanform(p, mach, B);
    for (const PlanformStation& v : p.stations) x_end = std::max(x_end, v.x_te);
  }
  CheckPlanformsApart(pieces);
  const double tol = 1e-9 * ExtentOf(pieces);
  // The runs off the planforms (diaphragm, wakes) take quads as the finest planform's chord does:
  // n per longest chord, at least one, and no more than a chord's along a strip (away from the
  // edges w varies slowly there).
  double chord = 0, x_start = std::numeric_limits<double>::infinity();
  for (const Planform& p : pieces)
    for (const PlanformStation& v : p.stations)
      chord = std::max(chord, v.x_te - v.x_le), x_start = std::min(x_start, v.x_le);
  auto quads_along = [&](double length) {
    return std::clamp(static_cast<int>(std::ceil(chordwise * length / chord - 1e-9)), 1, 4 * chordwise);
  };
  auto covers = [&](const Planform& p, double y) { return Covers(p, y, tol); };
  // Spanwise: every planform's own strips (clustered toward its free side edges), merged.
  std::vector<double> ys;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const auto& s = pieces[k].stations;
    const int n = options[k].spanwise;
    for (std::size_t j = 0; j + 1 < s.size(); ++j)
      for (int i = 0; i <= n; ++i) ys.push_back(SpanStation(s[j].y, s[j + 1].y, i, n, j == 0, j + 2 == s.size()));
  }
  // Beside a side edge that another planform's span reaches past, the diaphragm's strips grow
  // outward from the edge's end strip as they would beside an isolated planform (AddSideDiaphragm),
  // where φ beside the edge goes like the square root of the distance.
  const double y_min = *std::min_element(ys.begin(), ys.end()), y_max = *std::max_element(ys.begin(), ys.end());
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const auto& s = pieces[k].stations;
    const int n = options[k].spanwise;
    for (const int dir : {-1, +1}) {
      const PlanformStation& end = dir < 0 ? s.front() : s.back();
      const double width = dir < 0
                               ? SpanStation(s[0].y, s[1].y, 1, n, true, s.size() == 2) - s[0].y
                               : s.back().y - SpanStation(s[s.size() - 2].y, s.back().y, n - 1, n, s.size() == 2, true);
      const double reach = (end.x_te - MachEnvelope(pieces[k], B, end.y)) / B;
      if (!(reach > 0) || !(width > 0)) continue;
      const int bands = static_cast<int>(std::clamp(std::ceil(std::sqrt(reach / width) - 1e-9), 1.0, 2.0 * n));
      for (int b = 1; b <= bands; ++b) {
        const double y = end.y + dir * reach * b * b / (bands * bands);
        if (y > y_min + tol && y < y_max - tol) ys.push_back(y);
      }
    }
  }
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end(), [&](double a, double b) { return b - a < tol; }), ys.end());
  const auto envelope = [&](double y) {
    double x = std::numeric_limits<double>::infinity();
    for (const Planform& p : pieces) x = std::min(x, MachEnvelope(p, B, y));
    return x;
  };
  LiftingSurfaceMesh m;
  m.B = B;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto add_free = [&](double y0, double y1, double xa0, double xa1, double xb0, double xb1, Cluster c,
                      const Planform* wake_of) {
    if (!(xb0 - xa0 > tol || xb1 - xa1 > tol)) return;
    const std::size_t first = m.diaphragm.size();
    AddChordwiseRun(y0, y1, xa0, xa1, std::max(xa0, xb0), std::max(xa1, xb1),
                    std::min(chordwise, quads_along(0.5 * std::max(0.0, xb0 - xa0) + 0.5 * std::max(0.0, xb1 - xa1))),
                    c, m.diaphragm);
    for (std::size_t i = first; i < m.diaphragm.size(); ++i)
      m.wake_from_x.push_back(wake_of ? At(*wake_of, m.diaphragm[i].CentroidY()).x_te : nan);
  };
  for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
    const double y0 = ys[j], y1 = ys[j + 1], ym = 0.5 * (y0 + y1);
    std::vector<std::size_t> over;  // the planforms over this strip, front to back
    for (std::size_t k = 0; k < pieces.size(); ++k)
      if (covers(pieces[k], ym)) over.push_back(k);
    std::sort(over.begin(), over.end(),
              [&](std::size_t a, std::size_t b) { return At(pieces[a], ym).x_le < At(pieces[b], ym).x_le; });
    double xm0 = std::min(envelope(y0), x_end), xm1 = std::min(envelope(y1), x_end);
    if (over.empty()) {  // a gap between planforms' spans
      add_free(y0, y1, xm0, xm1, x_end, x_end, Cluster::kNone, nullptr);
      continue;
    }
    for (std::size_t n = 0; n < over.size(); ++n) {
      const Planform& p = pieces[over[n]];
      const PlanformStation e0 = At(p, y0), e1 = At(p, y1);
      // Its own leading edge is subsonic where its own Mach envelope lies ahead of it.
      const bool subsonic_le = e0.x_le - MachEnvelope(p, B, y0) > tol || e1.x_le - MachEnvelope(p, B, y1) > tol;
      if (n == 0)
        add_free(y0, y1, std::min(xm0, e0.x_le), std::min(xm1, e1.x_le), e0.x_le, e1.x_le,
                 subsonic_le ? Cluster::kBoth : Cluster::kNone, nullptr);
      AddChordwiseRun(y0, y1, e0.x_le, e1.x_le, e0.x_te, e1.x_te, options[over[n]].chordwise,
                      subsonic_le ? Cluster::kStart : Cluster::kNone, m.surface);
      m.surface_piece.resize(m.surface.size(), static_cast<int>(over[n]));
      // Its wake, to the next planform's leading edge or the last trailing edge.
      double xb0 = x_end, xb1 = x_end;
      if (n + 1 < over.size()) xb0 = At(pieces[over[n + 1]], y0).x_le, xb1 = At(pieces[over[n + 1]], y1).x_le;
      add_free(y0, y1, e0.x_te, e1.x_te, xb0, xb1, Cluster::kNone, &p);
    }
  }
  const double first_width = ys[1] - ys[0], last_width = ys.back() - ys[ys.size() - 2];
  // The side bands run the whole length: twice a chord's quads at most.
  const int side_quads = std::min(2 * chordwise, quads_along(x_end - x_start));
  AddSideDiaphragm(envelope, B, ys.front(), x_end, first_width, -1, side_quads, 2 * spanwise, m.diaphragm);
  AddSideDiaphragm(envelope, B, ys.back(), x_end, last_width, +1, side_quads, 2 * spanwise, m.diaphragm);
  m.wake_from_x.resize(m.diaphragm.size(), nan);
  if (m.diaphragm.size() > kMaxDiaphragmQuads)
    throw InputError("planform", fmt::format("{} diaphragm and wake quads, more than {}: the dense system would not "
                                             "fit; use fewer chordwise or spanwise panels",
                                             m.diaphragm.size(), kMaxDiaphragmQuads));
  return m;
}

LiftingSurfaceMesh MeshPlanforms(const std::vector<Planform>& pieces, double mach, const LiftingMeshOptions& options) {
  return MeshPlanforms(pieces, mach, std::vector<LiftingMeshOptions>(pieces.size(), options));
}

LiftingSurfaceMesh PieceMesh(const LiftingSurfaceMesh& mesh, int piece) {
  LiftingSurfaceMesh out;
  out.B = mesh.B;
  for (std::size_t i = 0; i < mesh.surface.size(); ++i)
    if (mesh.PieceOf(i) == piece) out.surface.push_back(mesh.surface[i]);
  return out;
}

std::vector<PlanarLiftingSolution> SolvePlanarLifting(const LiftingSurfaceMesh& m,
                                                      const std::vector<std::vector<double>>& incidences) {
  const std::size_t nd = m.diaphragm.size(), ns = m.surface.size(), nr = incidences.size();
  for (const std::vector<double>& incidence : incidences)
    if (incidence.size() != ns)
      throw InputError("incidence", fmt::format("{} incidences for {} surface quads", incidence.size(), ns));
  std::vector<PlanarLiftingSolution> out(nr);
  Eigen::MatrixXd a_d = Eigen::MatrixXd::Zero(nd, nr);
  if (nd > 0) {
    // φ = 0 at each diaphragm centroid, φ = φ(trailing edge) at each wake centroid:
    // A_dd a_d = -A_ds a_s.
    Eigen::MatrixXd a_dd(nd, nd);
    Eigen::MatrixXd rhs(nd, nr);
#pragma omp parallel for schedule(dynamic, 4)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(nd); ++i) {
      const double x = m.diaphragm[i].CentroidX(), y = m.diaphragm[i].CentroidY();
      const bool wake = m.IsWake(i);
      auto h1 = [&](const StripQuad& q) {
        return QuadH1(q, x, y, m.B) - (wake ? QuadH1(q, m.wake_from_x[i], y, m.B) : 0);
      };
      for (std::size_t j = 0; j < nd; ++j) a_dd(i, j) = h1(m.diaphragm[j]);
      std::vector<double> r(nr, 0.0);
      for (std::size_t j = 0; j < ns; ++j) {
        const double h = h1(m.surface[j]);
        for (std::size_t c = 0; c < nr; ++c) r[c] -= incidences[c][j] * h;
      }
      for (std::size_t c = 0; c < nr; ++c) rhs(i, c) = r[c];
    }
    a_d = a_dd.partialPivLu().solve(rhs);
  }
  // φ/U at the edge mid-points of every solution at once: each point's influences taken once.
  auto potentials = [&](double x, double y) {
    std::vector<double> h_s(ns), h_d(nd);
    for (std::size_t j = 0; j < ns; ++j) h_s[j] = QuadH1(m.surface[j], x, y, m.B);
    for (std::size_t j = 0; j < nd; ++j) h_d[j] = QuadH1(m.diaphragm[j], x, y, m.B);
    Eigen::VectorXd phi(nr);
    for (std::size_t c = 0; c < nr; ++c) {
      double sum = 0;
      for (std::size_t j = 0; j < ns; ++j) sum += incidences[c][j] * h_s[j];
      for (std::size_t j = 0; j < nd; ++j) sum += a_d(j, c) * h_d[j];
      phi(c) = sum / std::numbers::pi;
    }
    return phi;
  };
  std::vector<Eigen::VectorXd> at_a, at_b;
  EdgeValues(m, potentials, at_a, at_b);
  for (std::size_t c = 0; c < nr; ++c) {
    PlanarLiftingSolution& o = out[c];
    o.diaphragm_upwash.resize(nd);
    for (std::size_t i = 0; i < nd; ++i) o.diaphragm_upwash[i] = a_d(i, c);
    std::vector<double> phi_a(ns), phi_b(ns);
    for (std::size_t i = 0; i < ns; ++i) phi_a[i] = at_a[i](c), phi_b[i] = at_b[i](c);
    o.delta_cp = MidlineDerivative(m, phi_a, phi_b);
    for (std::size_t i = 0; i < ns; ++i) {
      const StripQuad& q = m.surface[i];
      o.delta_cp[i] *= 4;  // ΔCp = 4 φ_x / U
      const double area = q.Area();
      o.lift_area += o.delta_cp[i] * area;
      o.lift_moment_x += o.delta_cp[i] * area * q.CentroidX();
    }
  }
  return out;
}

PlanarLiftingSolution SolvePlanarLifting(const LiftingSurfaceMesh& m, const std::vector<double>& incidence) {
  return std::move(SolvePlanarLifting(m, std::vector<std::vector<double>>{incidence}).front());
}

}  // namespace hypan::engine
