// The infinite plate spline (kernels/plate_spline.h): interpolation, exactness for linear
// functions, its derivatives against differences, and the point sets it must refuse.
#include "hypan/kernels/plate_spline.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace hypan::kernels {
namespace {

struct Points {
  std::vector<double> x, y, w;
};
// A scattered set over [0, 2] × [−1, 1] (a fixed pseudo-random walk: no structure to lean on).
template <class F>
Points Scattered(int n, F f) {
  Points p;
  double u = 0.3, v = 0.7;
  for (int i = 0; i < n; ++i) {
    u = std::fmod(u + 0.618034, 1.0), v = std::fmod(v + 0.754878 + 0.1 * u, 1.0);
    p.x.push_back(2 * u), p.y.push_back(2 * v - 1), p.w.push_back(f(2 * u, 2 * v - 1));
  }
  return p;
}

TEST(InfinitePlateSpline, ReproducesALinearFieldEverywhere) {
  // A rigid motion's normal displacement is linear in the plane: the spline must carry it exactly,
  // in value and slope, inside the points and beyond them.
  auto linear = [](double x, double y) { return 0.3 - 1.7 * x + 0.4 * y; };
  const Points p = Scattered(40, linear);
  const auto s = InfinitePlateSpline::Fit(p.x, p.y, p.w);
  ASSERT_TRUE(s);
  for (double x : {-1.0, 0.13, 1.0, 2.9})
    for (double y : {-2.0, 0.0, 0.77}) {
      EXPECT_NEAR(s->Value(x, y), linear(x, y), 1e-10);
      EXPECT_NEAR(s->Gradient(x, y)[0], -1.7, 1e-10);
      EXPECT_NEAR(s->Gradient(x, y)[1], 0.4, 1e-10);
    }
}

TEST(InfinitePlateSpline, InterpolatesAndItsDerivativesAreItsOwn) {
  auto bend = [](double x, double y) { return y * y * (1 + 0.2 * x) + std::sin(x); };
  const Points p = Scattered(60, bend);
  const auto s = InfinitePlateSpline::Fit(p.x, p.y, p.w);
  ASSERT_TRUE(s);
  for (std::size_t i = 0; i < p.x.size(); ++i) EXPECT_NEAR(s->Value(p.x[i], p.y[i]), p.w[i], 1e-9);
  // Central differences of the spline itself (its derivative is analytic; at a point itself the
  // kernel's r² ln r² is C¹, so take points off and on the nodes).
  const double h = 1e-5;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0.5, 0.1}, {1.3, -0.6}, {p.x[7], p.y[7]}}) {
    EXPECT_NEAR(s->Gradient(x, y)[0], (s->Value(x + h, y) - s->Value(x - h, y)) / (2 * h), 1e-6);
    EXPECT_NEAR(s->Gradient(x, y)[1], (s->Value(x, y + h) - s->Value(x, y - h)) / (2 * h), 1e-6);
  }
  // And it converges to the field it samples.
  const Points dense = Scattered(400, bend);
  const auto d = InfinitePlateSpline::Fit(dense.x, dense.y, dense.w);
  ASSERT_TRUE(d);
  const double coarse_error = std::abs(s->Value(1.0, 0.2) - bend(1.0, 0.2));
  const double dense_error = std::abs(d->Value(1.0, 0.2) - bend(1.0, 0.2));
  EXPECT_LT(dense_error, 0.2 * coarse_error + 1e-12);
  EXPECT_LT(dense_error, 1e-3);
}

TEST(InfinitePlateSpline, RefusesPointsThatCannotCarryIt) {
  const std::vector<double> two{0, 1}, w2{0, 1};
  EXPECT_FALSE(InfinitePlateSpline::Fit(two, two, w2));  // too few
  const std::vector<double> x{0, 1, 2, 3}, y{0, 0.5, 1, 1.5}, w{1, 2, 3, 4};
  EXPECT_FALSE(InfinitePlateSpline::Fit(x, y, w));  // on one line (a beam model)
  const std::vector<double> xc{0, 1, 1, 0}, yc{0, 0, 1, 0}, wc{0, 1, 2, 3};
  EXPECT_FALSE(InfinitePlateSpline::Fit(xc, yc, wc));  // two at one place
  const std::vector<double> xn{0, 1, 0}, yn{0, 0, 1}, wn{0, NAN, 1};
  EXPECT_FALSE(InfinitePlateSpline::Fit(xn, yn, wn));  // not finite
  const std::vector<double> wok{0, 1, 1};
  EXPECT_TRUE(InfinitePlateSpline::Fit(xn, yn, wok));  // three points: a plane
}

}  // namespace
}  // namespace hypan::kernels
