// The linear lifting and thickness problems on a planform layout (planform_layout.cpp lays it
// out): the source sheet's potentials, the diaphragm's and wakes' system, the edge potentials.
#include "hypan/engine/lifting/planar_lifting_surface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "hypan/engine/core/errors.h"
#include "hypan/kernels/supersonic_influence.h"

namespace hypan::engine {
namespace {

using kernels::Point3;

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
    const PlanformStation e = p.At(0.5 * (q.y0 + q.y1));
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
