#include "hypan/engine/hypersonic/blunt_faces.h"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

#include <fmt/format.h>

#include "hypan/engine/core/errors.h"
#include "hypan/engine/gas/perfect_gas.h"
#include "hypan/engine/gas/taylor_maccoll.h"

namespace hypan::engine {

BluntFaceModel BluntFaceModelOf(const std::string& name) {
  if (name == "modified-newtonian") return BluntFaceModel::kModifiedNewtonian;
  if (name == "newtonian") return BluntFaceModel::kNewtonian;
  if (name == "none") return BluntFaceModel::kNone;
  throw InputError("blunt_faces", fmt::format("unknown blunt_faces '{}' (modified-newtonian, newtonian, none)", name));
}

std::string BluntFaceModelName(BluntFaceModel model) {
  switch (model) {
    case BluntFaceModel::kModifiedNewtonian:
      return "modified-newtonian";
    case BluntFaceModel::kNewtonian:
      return "newtonian";
    case BluntFaceModel::kNone:
      break;
  }
  return "none";
}

std::vector<char> BluntFacePanels(const Panels& p, std::span<const char> active, double mach, double gamma,
                                  BluntFaceModel model) {
  std::vector<char> out(p.count, 0);
  if (model == BluntFaceModel::kNone) return out;
  const double limit = std::sin(DetachmentAtMach(mach, gamma).half_angle);
  for (std::size_t i = 0; i < p.count; ++i)
    if (active[i] && -p.normal[0][i] > limit) out[i] = 1;
  return out;
}

namespace {

// The sphere |x - c|² = R² through `points` in the least-squares sense of its algebraic form
// |x|² = 2 c·x + (R² - |c|²), linear in (c, R² - |c|²); not found where the points do not fix one
// (coplanar, collinear, too few).
SphericalCap FitSphere(const std::vector<Eigen::Vector3d>& points) {
  SphericalCap cap;
  if (points.size() < 4) return cap;
  // Fitted about the points' mean: a cap far from the origin stays well conditioned.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& x : points) mean += x;
  mean /= static_cast<double>(points.size());
  Eigen::MatrixXd a(points.size(), 4);
  Eigen::VectorXd b(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d x = points[i] - mean;
    a.row(i) << 2 * x.transpose(), 1.0;
    b(i) = x.squaredNorm();
  }
  // Scale-free rank test: a plane or a circle leaves the column of ones dependent on the others.
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  qr.setThreshold(1e-10);
  if (qr.rank() < 4) return cap;
  const Eigen::Vector4d u = qr.solve(b);
  const double r2 = u(3) + u.head<3>().squaredNorm();
  if (!(r2 > 0)) return cap;
  cap.centre = mean + u.head<3>();
  cap.radius = std::sqrt(r2);
  cap.found = true;
  return cap;
}

bool OnSphere(const SphericalCap& cap, const Eigen::Vector3d& x) {
  return std::abs((x - cap.centre).norm() - cap.radius) <= kSphericalCapTolerance * cap.radius;
}

}  // namespace

SphericalCap ExtendOverSphericalCap(const Panels& p, std::span<const char> active, std::vector<char>& blunt) {
  if (blunt.size() != p.count) return {};
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!blunt[i]) continue;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d v = p.Vertex(i, k);
      points.push_back(v);
      if (p.mirror_y) points.emplace_back(v.x(), -v.y(), v.z());  // the implied half fixes the centre at y = 0
    }
  }
  SphericalCap cap = FitSphere(points);
  if (!cap.found || !std::all_of(points.begin(), points.end(), [&](const auto& x) { return OnSphere(cap, x); }))
    return SphericalCap{};
  for (std::size_t i = 0; i < p.count; ++i) {
    if (blunt[i] || !active[i] || !(p.normal[0][i] < 0)) continue;
    if (!OnSphere(cap, p.Vertex(i, 0)) || !OnSphere(cap, p.Vertex(i, 1)) || !OnSphere(cap, p.Vertex(i, 2))) continue;
    if (!(p.Normal(i).dot(p.Centroid(i) - cap.centre) > 0)) continue;  // convex: the normal points away from the centre
    blunt[i] = 1;
    ++cap.added;
  }
  return cap;
}

double NewtonianCpMax(BluntFaceModel model, double mach, double gamma) {
  return model == BluntFaceModel::kNewtonian ? 2.0 : StagnationPressureCoefficient(mach, gamma);
}

NewtonianPressure NewtonianCp(double cp_max, double s) {
  if (!(s > 0)) return {};
  return {cp_max * s * s, 2 * cp_max * s};
}

}  // namespace hypan::engine
