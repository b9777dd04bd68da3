#pragma once
// Constant-source influence of a *superinclined* flat triangle (its normal makes less than the
// Mach angle with the stream, q = 1 - M^2 n_x^2 < 0) on a point: H1 = ∫∫ dS/R over the part of the
// triangle inside the point's upstream Mach cone, and ∇_P H1.
//
// The plane is spacelike (G = diag(1, -B^2, -B^2) is negative definite on it), so it cuts one
// nappe of P's cone in an ellipse. In coordinates (ξ, η) orthonormal for -G on the plane, and the
// G-unit timelike normal m̂ = G^-1 n / sqrt(-q/B^2), with t = m̂ᵀG(P - a):
//   R^2 = t^2 - ξ^2 - η^2,  the cone's section is the disk ρ <= |t| (upstream if t m̂_x > 0),
//   dS = J' dξ dη with J' = |e1 × e2|.
// Splitting the triangle about P's projection O and integrating in polar coordinates, each edge
// (signed distance a from O, tangential coordinate s, c^2 = t^2 - a^2) contributes
//   E = |t| [atan(s/a)] - [sign(a) |t| atan(|t| s / (|a| w)) - a asin(s/c)]_{in-disk part},
//   w = sqrt(c^2 - s^2),
// F1 = [asin(s/c)] over the in-disk part, and ∂E/∂t = sign(t)([atan(s/a)] - sign(a)[atan(|t| s/(|a| w))]).
// Derivation: docs/influence.md. Verified against a slice quadrature (tests/unit/
// supersonic_influence_test.cpp). The linear panel method does not use these panels (it refuses
// them with the admissible Mach number); they are here for completeness of the kernel and for
// the transformed (unified) problems.
#include "hypan/kernels/mach_cone.h"

namespace hypan::kernels {

struct SuperinclinedInfluence {
  bool valid = false;    // false: the panel is not superinclined (or degenerate)
  double H1 = 0;         // physical ∫∫ dS / R
  Point3 grad{0, 0, 0};  // ∇_P H1
};

SuperinclinedInfluence SuperinclinedTriangleInfluence(const Point3& a, const Point3& b, const Point3& c,
                                                      const Point3& p, double B);

}  // namespace hypan::kernels
