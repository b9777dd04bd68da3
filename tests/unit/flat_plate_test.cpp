// The exact two-dimensional flat plate (engine/lifting/flat_plate.h), against an independent
// evaluation (scipy: brentq on the θ-β-M relation and on ν(M), values below) that agrees with
// NACA Report 1135's chart, p2/p1 = 1.7066 at M 2, θ = 10°.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hypan/engine/core/errors.h"
#include "hypan/engine/lifting/flat_plate.h"
#include "hypan/engine/lifting/lifting_surface_friction.h"

namespace hypan::engine {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

TEST(FlatPlate, ShockExpansionLiftAgainstAnIndependentEvaluation) {
  struct Case {
    double mach, a_deg, delta_cp;
  };
  for (const Case& c :
       {Case{2, 10, 0.41378924}, Case{10, 5, 0.039518096}, Case{3, 2, 0.049457123}, Case{5, 10, 0.15972512}}) {
    EXPECT_NEAR(ShockExpansionPlateLift(c.mach, c.a_deg * kDeg, 1.4) / c.delta_cp, 1, 1e-6) << c.mach;
    EXPECT_NEAR(ShockExpansionPlateLift(c.mach, -c.a_deg * kDeg, 1.4) / c.delta_cp, -1, 1e-6) << c.mach;
  }
}

TEST(FlatPlate, LinearTheoryIsTheSmallIncidenceLimit) {
  for (double mach : {1.5, 3.0, 10.0, 20.0}) {
    EXPECT_NEAR(PlateLiftRatio(mach, 1e-4, 1.4), 1, 1e-3) << mach;
    EXPECT_EQ(PlateLiftRatio(mach, 0, 1.4), 1);
    EXPECT_GT(PlateLiftRatio(mach, 0.1, 1.4), 1) << mach;  // the shock side grows faster than linear
  }
  EXPECT_EQ(ShockExpansionPlateLift(3, 0, 1.4), 0);
}

TEST(FlatPlate, SlopeRatioIsTheDerivativeOfTheExactPressure) {
  for (double mach : {2.0, 10.0}) {
    EXPECT_NEAR(WedgeSlopeRatio(mach, 0, 1.4), 1, 1e-6) << mach;
    const double t = 4 * kDeg, beta = std::sqrt(mach * mach - 1);
    auto central = [&](double d) {
      return (ExactWedgePressure(mach, t + d, 1.4) - ExactWedgePressure(mach, t - d, 1.4)) / (2 * d);
    };
    const double fd = (4 * central(5e-4) - central(1e-3)) / 3;  // Richardson: O(d⁴), about 1e-12
    EXPECT_NEAR(WedgeSlopeRatio(mach, t, 1.4) / (fd / (2 / beta)), 1, 1e-7) << mach;
  }
  EXPECT_GT(WedgeSlopeRatio(10, 4 * kDeg, 1.4), WedgeSlopeRatio(10, -4 * kDeg, 1.4));  // compression stiffens
}

TEST(FlatPlate, DetachedShockIsACaseError) {
  EXPECT_THROW(ShockExpansionPlateLift(1.2, 5 * kDeg, 1.4), CaseError);  // detaches beyond 3.94°
  EXPECT_NO_THROW(ShockExpansionPlateLift(1.2, 3.5 * kDeg, 1.4));
}

// The total pressure behind a leading edge turned by θ (the skin friction's edge entropy): the
// weak oblique shock's p02/p01 at the normal Mach number M sin β, independently (scipy: brentq on
// the θ-β-M relation, then the normal-shock ratio; β = 39.3139° at M 2, 10°, NACA Report 1135's
// chart 39.31°); isentropic for an expansion; the normal shock's beyond detachment.
TEST(FlatPlate, LeadingEdgeTotalPressureAgainstAnIndependentEvaluation) {
  struct Case {
    double mach, theta_deg, ratio;
  };
  for (const Case& c : {Case{2, 10, 0.984644023}, Case{6, 8, 0.885287737}, Case{20, 5, 0.501354392}})
    EXPECT_NEAR(LeadingEdgeTotalPressureRatio(c.mach, c.theta_deg * kDeg, 1.4) / c.ratio, 1, 1e-7) << c.mach;
  EXPECT_EQ(LeadingEdgeTotalPressureRatio(3, -5 * kDeg, 1.4), 1);
  EXPECT_EQ(LeadingEdgeTotalPressureRatio(3, 0, 1.4), 1);
  EXPECT_NEAR(LeadingEdgeTotalPressureRatio(1.2, 10 * kDeg, 1.4), 0.992798398, 1e-8);  // detached: normal shock
}

}  // namespace
}  // namespace hypan::engine
