#include "hypan/kernels/pressure_rules.h"

#include <cmath>

#include <gtest/gtest.h>

namespace hypan::kernels {
namespace {

TEST(PressureRules, RulesAgreeToTheirOrder) {
  const double M = 3, g = 1.4;
  for (double e : {1e-2, 1e-3}) {
    const double u = -0.7 * e, v = 1.3 * e, w = -0.4 * e;
    const double lin = PressureCoefficient(PressureRule::kLinear, u, v, w, M, g).cp;
    const double sb = PressureCoefficient(PressureRule::kSlenderBody, u, v, w, M, g).cp;
    const double so = PressureCoefficient(PressureRule::kSecondOrder, u, v, w, M, g).cp;
    const double is = PressureCoefficient(PressureRule::kIsentropic, u, v, w, M, g).cp;
    EXPECT_NEAR(lin, 2 * 0.7 * e, 1e-15);
    EXPECT_NEAR(sb, lin - (v * v + w * w), 1e-15);
    EXPECT_NEAR(so, lin - ((1 - M * M) * u * u + v * v + w * w), 1e-15);
    EXPECT_LT(std::abs(is - so), 10 * e * e * e);  // isentropic = second order + O(e^3)
  }
}

TEST(PressureRules, IsentropicIsExactForAUniformSpeedChange) {
  // Speed V = 1.1 U along the stream: p/p_inf = (T/T_inf)^(g/(g-1)) with T/T_inf from energy.
  const double M = 2, g = 1.4, ratio = 1.1;
  const double t = 1 + 0.5 * (g - 1) * M * M * (1 - ratio * ratio);
  const double expect = 2 / (g * M * M) * (std::pow(t, g / (g - 1)) - 1);
  EXPECT_NEAR(PressureCoefficient(PressureRule::kIsentropic, ratio - 1, 0, 0, M, g).cp, expect, 1e-15);
  EXPECT_EQ(PressureCoefficient(PressureRule::kIsentropic, 0, 0, 0, M, g).cp, 0.0);
}

TEST(PressureRules, VacuumLimitIsEnforcedAndFlagged) {
  const double M = 10, g = 1.4;
  for (auto rule : {PressureRule::kLinear, PressureRule::kSlenderBody, PressureRule::kSecondOrder,
                    PressureRule::kIsentropic}) {
    const PressureValue p = PressureCoefficient(rule, 0.05, 0.5, 0.0, M, g);  // strong expansion
    EXPECT_TRUE(p.vacuum_limited);
    EXPECT_DOUBLE_EQ(p.cp, VacuumCp(M, g));
    EXPECT_FALSE(PressureCoefficient(rule, -0.01, 0.0, 0.0, M, g).vacuum_limited);
  }
  EXPECT_TRUE(PressureCoefficient(PressureRule::kLinear, std::nan(""), 0, 0, M, g).vacuum_limited);
}

}  // namespace
}  // namespace hypan::kernels

namespace hypan::kernels {
namespace {

// ∂Cp/∂φ_t: the isentropic rule's derivative of (2/γM²)([1 + (γ-1)/2 M²(1 - |V|² - 2φ_t)]^{γ/(γ-1)} - 1)
// by central differences; the second-order rule matches it to first order in u; vacuum gives 0.
TEST(PressureRules, TimeDerivativeMatchesTheUnsteadyBernoulliEquation) {
  const double M = 2.5, g = 1.4;
  for (double u : {-0.05, 0.0, 0.03}) {
    const double v = 0.04, w = -0.02, h = 1e-6;
    auto cp = [&](double phit) {
      const double base = 1 + 0.5 * (g - 1) * M * M * (1 - ((1 + u) * (1 + u) + v * v + w * w) - 2 * phit);
      return 2 / (g * M * M) * (std::pow(base, g / (g - 1)) - 1);
    };
    const double fd = (cp(h) - cp(-h)) / (2 * h);
    EXPECT_NEAR(PressureCoefficientGradient(PressureRule::kIsentropic, u, v, w, M, g).d_t, fd, 1e-8);
    EXPECT_NEAR(PressureCoefficientGradient(PressureRule::kSecondOrder, u, 0, 0, M, g).d_t,
                PressureCoefficientGradient(PressureRule::kIsentropic, u, 0, 0, M, g).d_t, 20 * u * u + 1e-12);
  }
  EXPECT_EQ(PressureCoefficientGradient(PressureRule::kLinear, 0.1, 0, 0, M, g).d_t, -2.0);
  EXPECT_EQ(PressureCoefficientGradient(PressureRule::kIsentropic, 2.0, 0, 0, M, g).d_t, 0.0);  // vacuum
}

}  // namespace
}  // namespace hypan::kernels
