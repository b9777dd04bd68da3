#include "hypan/kernels/superinclined_influence.h"

#include <cmath>

#include "hypan/kernels/point3_ops.h"

namespace hypan::kernels {
namespace {

using vec::Cross;
using vec::Dot;
using vec::G;
using vec::Scale;
using vec::Sub;

}  // namespace

SuperinclinedInfluence SuperinclinedTriangleInfluence(const Point3& a, const Point3& b, const Point3& c,
                                                      const Point3& p, double B) {
  SuperinclinedInfluence out;
  const Point3 cr = Cross(Sub(b, a), Sub(c, a));
  const double area2 = std::sqrt(Dot(cr, cr));
  if (!(area2 > 0)) return out;
  const Point3 n = Scale(1 / area2, cr);
  const double q = 1 - (1 + B * B) * n.x * n.x;
  if (!(q < -1e-12)) return out;
  out.valid = true;
  // Frame: m̂ (timelike, G-unit), e2 ∝ n × x̂ and e1 ∝ e2 × n in the plane, -G-orthonormal.
  const Point3 Ginv_n{n.x, -n.y / (B * B), -n.z / (B * B)};
  const Point3 m = Scale(1 / std::sqrt(-q / (B * B)), Ginv_n);
  Point3 v0{0, n.z, -n.y};
  if (Dot(v0, v0) < 1e-24) v0 = {0, 1, 0};  // n along the stream: any cross-stream direction
  const Point3 u0 = Cross(v0, n);
  const Point3 e1 = Scale(1 / std::sqrt(-Dot(u0, G(u0, B))), u0);
  const Point3 e2 = Scale(1 / std::sqrt(-Dot(v0, G(v0, B))), v0);
  const Point3 Ge1 = G(e1, B), Ge2 = G(e2, B), Gm = G(m, B);
  const Point3 cre = Cross(e1, e2);
  const double Jp = std::sqrt(Dot(cre, cre));
  const double t = Dot(Gm, Sub(p, a));
  if (!(t * m.x > 0)) return out;  // the cone's upstream nappe does not reach the plane
  const double at = std::abs(t), st = t > 0 ? 1.0 : -1.0;

  // Vertices relative to O in (ξ, η); orientation made counter-clockwise.
  const Point3* vs[3] = {&a, &b, &c};
  double xi[3], eta[3], R[3];
  bool inside[3];
  for (int k = 0; k < 3; ++k) {
    const Point3 d = Sub(*vs[k], p);
    xi[k] = -Dot(Ge1, d);
    eta[k] = -Dot(Ge2, d);
    // R^2 straight from the G-product (as in the subinclined kernel): accurate near the section's
    // edge, where asin(s/c) would lose half the digits.
    const double r2 = Dot(d, G(d, B));
    inside[k] = r2 > 0;
    R[k] = inside[k] ? std::sqrt(r2) : 0.0;
  }
  const double orient = (xi[1] - xi[0]) * (eta[2] - eta[0]) - (eta[1] - eta[0]) * (xi[2] - xi[0]);
  const double s_or = orient < 0 ? -1.0 : 1.0;
  double H1 = 0, dH1_dt = 0, A_xi = 0, A_eta = 0;
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3;
    const double dx = xi[k1] - xi[k], dy = eta[k1] - eta[k], L = std::hypot(dx, dy);
    const double tx = dx / L, ty = dy / L;
    const double nx = s_or * ty, ny = -s_or * tx;  // outward normal
    const double ad = nx * xi[k] + ny * eta[k];     // signed distance of O from the edge line
    // Tangential coordinate s from the foot of the perpendicular, along the counter-clockwise
    // direction: the boundary passes every edge with s ascending (a clockwise input's edge is
    // traversed backwards).
    const double s1 = s_or * (tx * xi[k] + ty * eta[k]), s2 = s1 + s_or * L;
    const int lo_v = s2 >= s1 ? k : k1, hi_v = s2 >= s1 ? k1 : k;
    const double lo_s = std::min(s1, s2), hi_s = std::max(s1, s2);
    const double c2 = t * t - ad * ad;
    double F1 = 0, K = 0, Kt = 0;
    if (c2 > 0) {
      // In-disk part of the edge: its ends are vertices inside the section (w = R there) or
      // points on the section's edge (s = ±c, w = 0).
      const double cc = std::sqrt(c2);
      const double slo = inside[lo_v] ? lo_s : -cc, wlo = inside[lo_v] ? R[lo_v] : 0.0;
      const double shi = inside[hi_v] ? hi_s : cc, whi = inside[hi_v] ? R[hi_v] : 0.0;
      if (shi > slo && !(hi_s < -cc) && !(lo_s > cc)) {
        auto th = [&](double s, double w) { return std::atan2(at * s, std::abs(ad) * w); };
        F1 = std::atan2(shi, whi) - std::atan2(slo, wlo);  // [asin(s/c)]
        const double sa = ad < 0 ? -1.0 : 1.0;
        Kt = sa * (th(shi, whi) - th(slo, wlo));
        K = at * Kt - ad * F1;
      }
    }
    if (ad != 0) {
      const double dpsi = std::atan(hi_s / ad) - std::atan(lo_s / ad);
      H1 += at * dpsi - K;
      dH1_dt += st * (dpsi - Kt);
    }
    A_xi += nx * F1;
    A_eta += ny * F1;
  }
  out.H1 = Jp * H1;
  out.grad = {Jp * (A_xi * Ge1.x + A_eta * Ge2.x + dH1_dt * Gm.x), Jp * (A_xi * Ge1.y + A_eta * Ge2.y + dH1_dt * Gm.y),
              Jp * (A_xi * Ge1.z + A_eta * Ge2.z + dH1_dt * Gm.z)};
  return out;
}

}  // namespace hypan::kernels
