#pragma once
// Small vector operations on Point3 for the kernels' implementation files, and the Minkowski-like
// products of linearised supersonic flow, G = diag(1, -B^2, -B^2) in wind axes (R^2 = dᵀ G d).
#include "hypan/kernels/mach_cone.h"

namespace hypan::kernels::vec {

inline double Dot(const Point3& u, const Point3& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
inline Point3 Sub(const Point3& u, const Point3& v) { return {u.x - v.x, u.y - v.y, u.z - v.z}; }
inline Point3 Cross(const Point3& u, const Point3& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
inline Point3 Scale(double s, const Point3& u) { return {s * u.x, s * u.y, s * u.z}; }
inline Point3 G(const Point3& u, double B) { return {u.x, -B * B * u.y, -B * B * u.z}; }
// uᵀ G v.
inline double GDot(const Point3& u, const Point3& v, double B) { return u.x * v.x - B * B * (u.y * v.y + u.z * v.z); }

}  // namespace hypan::kernels::vec
