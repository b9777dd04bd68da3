#pragma once
// The infinite plate spline (Harder & Desmarais, "Interpolation using surface splines", J. Aircraft
// 9(2), 1972): the deflection of an infinite plate through scattered points,
//   w(x, y) = a0 + a1 x + a2 y + Σ F_i r_i² ln r_i²,   r_i = |(x, y) − (x_i, y_i)|,
// with Σ F_i = Σ x_i F_i = Σ y_i F_i = 0 (no net force or moment on the plate). It interpolates
// the points, reproduces any linear function exactly (so a rigid motion stays rigid) and is the
// surface spline aeroelastic codes use to carry structural modes onto aerodynamic panels.
#include <array>
#include <optional>
#include <span>
#include <vector>

namespace hypan::kernels {

class InfinitePlateSpline {
 public:
  // Fits the points (x, y) with their values; nullopt when they cannot carry it: fewer than three,
  // all on one line (the linear part is then undetermined), or two at one place.
  static std::optional<InfinitePlateSpline> Fit(std::span<const double> x, std::span<const double> y,
                                                std::span<const double> value);

  double Value(double x, double y) const;
  std::array<double, 2> Gradient(double x, double y) const;  // (∂w/∂x, ∂w/∂y), the spline's own

 private:
  InfinitePlateSpline() = default;
  // Coordinates centred and scaled (by the points' extent) for the solve's conditioning.
  double cx_ = 0, cy_ = 0, scale_ = 1;
  std::vector<double> x_, y_, force_;
  double a0_ = 0, ax_ = 0, ay_ = 0;
};

}  // namespace hypan::kernels
