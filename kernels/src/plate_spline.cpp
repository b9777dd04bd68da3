#include "hypan/kernels/plate_spline.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>

namespace hypan::kernels {
namespace {

// r² ln r² and its gradient's factor: ∂/∂x (r² ln r²) = dx (2 ln r² + 2); both → 0 as r → 0.
double Kernel(double r2) { return r2 > 0 ? r2 * std::log(r2) : 0.0; }
double GradientFactor(double r2) { return r2 > 0 ? 2 * std::log(r2) + 2 : 0.0; }

}  // namespace

std::optional<InfinitePlateSpline> InfinitePlateSpline::Fit(std::span<const double> x, std::span<const double> y,
                                                            std::span<const double> value) {
  const std::size_t n = x.size();
  if (n < 3 || y.size() != n || value.size() != n) return std::nullopt;
  InfinitePlateSpline s;
  double x0 = x[0], x1 = x[0], y0 = y[0], y1 = y[0];
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(value[i])) return std::nullopt;
    x0 = std::min(x0, x[i]), x1 = std::max(x1, x[i]), y0 = std::min(y0, y[i]), y1 = std::max(y1, y[i]);
  }
  s.cx_ = 0.5 * (x0 + x1), s.cy_ = 0.5 * (y0 + y1);
  s.scale_ = std::max(x1 - x0, y1 - y0);
  if (!(s.scale_ > 0)) return std::nullopt;
  s.x_.resize(n), s.y_.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.x_[i] = (x[i] - s.cx_) / s.scale_, s.y_[i] = (y[i] - s.cy_) / s.scale_;
  // Two points at one place, or all on one line, make the system singular: say so rather than
  // let the solve return noise.
  const double tiny = 1e-10;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (std::hypot(s.x_[i] - s.x_[j], s.y_[i] - s.y_[j]) < tiny) return std::nullopt;
  Eigen::MatrixXd p(static_cast<Eigen::Index>(n), 3);
  for (std::size_t i = 0; i < n; ++i) p.row(static_cast<Eigen::Index>(i)) << 1.0, s.x_[i], s.y_[i];
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(p);
  if (svd.singularValues()(2) < 1e-8 * svd.singularValues()(0)) return std::nullopt;

  const Eigen::Index m = static_cast<Eigen::Index>(n) + 3;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
  for (std::size_t i = 0; i < n; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    for (std::size_t j = 0; j < n; ++j) {
      const double dx = s.x_[i] - s.x_[j], dy = s.y_[i] - s.y_[j];
      a(ii, static_cast<Eigen::Index>(j)) = Kernel(dx * dx + dy * dy);
    }
    a.block(ii, static_cast<Eigen::Index>(n), 1, 3) = p.row(ii);
    a.block(static_cast<Eigen::Index>(n), ii, 3, 1) = p.row(ii).transpose();
    b(ii) = value[i];
  }
  const Eigen::VectorXd c = a.partialPivLu().solve(b);
  if (!c.allFinite()) return std::nullopt;
  s.force_.assign(c.data(), c.data() + n);
  s.a0_ = c(m - 3), s.ax_ = c(m - 2), s.ay_ = c(m - 1);
  return s;
}

double InfinitePlateSpline::Value(double x, double y) const {
  const double u = (x - cx_) / scale_, v = (y - cy_) / scale_;
  double w = a0_ + ax_ * u + ay_ * v;
  for (std::size_t i = 0; i < force_.size(); ++i) {
    const double dx = u - x_[i], dy = v - y_[i];
    w += force_[i] * Kernel(dx * dx + dy * dy);
  }
  return w;
}

std::array<double, 2> InfinitePlateSpline::Gradient(double x, double y) const {
  const double u = (x - cx_) / scale_, v = (y - cy_) / scale_;
  double gx = ax_, gy = ay_;
  for (std::size_t i = 0; i < force_.size(); ++i) {
    const double dx = u - x_[i], dy = v - y_[i], f = force_[i] * GradientFactor(dx * dx + dy * dy);
    gx += f * dx, gy += f * dy;
  }
  return {gx / scale_, gy / scale_};
}

}  // namespace hypan::kernels
