// Jorgensen's viscous crossflow: the figure readings' limits, and the force over a cone-cylinder's
// panels against its planform's exact area and centroid (full and half bodies, pitch and sideslip).
#include "hypan/engine/viscous/viscous_crossflow.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "hypan/engine/geometry/bodies.h"
#include "hypan/engine/panel/loads.h"
#include "support/test_bodies.h"

namespace hypan::engine {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(ViscousCrossflow, TheCylinderDragTableHoldsItsEnds) {
  EXPECT_DOUBLE_EQ(CylinderCrossflowDrag(0.0), 1.2);  // TR R-474 p. 15: C_dn = 1.2 at low M_n
  EXPECT_DOUBLE_EQ(CylinderCrossflowDrag(1.0), 1.985);
  EXPECT_DOUBLE_EQ(CylinderCrossflowDrag(12.0), CylinderCrossflowDrag(4.8));
  EXPECT_DOUBLE_EQ(CylinderCrossflowDrag(std::numeric_limits<double>::quiet_NaN()), 1.2);
}

TEST(ViscousCrossflow, TheLengthMattersAtLowCrossflowMachAndNotOnceItIsFast) {
  // At M_n = 0 the product is Fig. 4's η of the body's own length times C_dn = 1.2.
  EXPECT_NEAR(CrossflowForceFactor(2, 0), 1.2 * 0.577, 1e-12);
  EXPECT_NEAR(CrossflowForceFactor(10, 0), 1.2 * 0.685, 1e-12);
  EXPECT_LT(CrossflowForceFactor(3, 0.3), CrossflowForceFactor(20, 0.3));  // longer bodies lose less at their ends
  // From M_n = 0.8, where Fig. 6's η has reached 1, every body has Jorgensen's product.
  for (double mn : {0.8, 1.0, 2.0, 6.0}) EXPECT_DOUBLE_EQ(CrossflowForceFactor(3, mn), CrossflowForceFactor(30, mn));
  EXPECT_NEAR(CrossflowForceFactor(3, 1.2), 1.61, 1e-12);  // Fig. 5
}

BodySpec ConeCylinder(double nose, double d, double cylinder, int axial, int around, bool half) {
  BodySpec s = hypan::testing_support::OgiveCylinder(nose, d, cylinder, axial, around, half);
  s.kind = "cone-cylinder";
  return s;
}

struct Exact {
  double area, centroid;  // planform (side view) area and its centroid's x
};
// A cone-cylinder: the nose's triangle and the cylinder's rectangle.
Exact ConeCylinderPlanform(double nose, double d, double cylinder) {
  const double a1 = 0.5 * nose * d, a2 = d * cylinder;
  return {a1 + a2, (a1 * 2 * nose / 3 + a2 * (nose + 0.5 * cylinder)) / (a1 + a2)};
}

TEST(ViscousCrossflow, ThePanelsCarryTheForceOfThePlanformAtItsCentroid) {
  const double nose = 3, d = 1, cylinder = 5, sigma = 10 * kDeg;
  const Exact e = ConeCylinderPlanform(nose, d, cylinder);
  const LoadReference ref{1.0, 1.0, Eigen::Vector3d::Zero()};
  for (bool half : {false, true}) {
    const Panels p = MakePanels(MakeBody(ConeCylinder(nose, d, cylinder, 80, 64, half)));
    const std::vector<bool> wetted = ForebodyComponents(p, false);
    const CrossflowBody body = MeasureCrossflowBody(p, wetted);
    EXPECT_NEAR(body.length, nose + cylinder, 1e-12);
    EXPECT_NEAR(body.diameter, d, 1e-9);
    const double mach = 3;
    const ViscousCrossflow x = ComputeViscousCrossflow(p, {std::cos(sigma), 0, std::sin(sigma)}, mach, body, wetted);
    EXPECT_NEAR(x.crossflow_mach, mach * std::sin(sigma), 1e-12);
    EXPECT_DOUBLE_EQ(x.factor, CrossflowForceFactor(8, mach * std::sin(sigma)));
    const BodyLoads l = IntegrateTractionLoads(p, x.traction, ref, wetted);
    const double want = x.factor * std::sin(sigma) * std::sin(sigma) * e.area;
    // 64 flat sides: the projected width is between cos(pi/64) and 1 of the diameter (0.12 %).
    EXPECT_NEAR(l.CN / want, 1.0, 2e-3) << "half " << half;
    EXPECT_NEAR(-l.Cm / l.CN, e.centroid, 2e-3 * e.centroid);  // nose-down about the tip
    EXPECT_NEAR(l.CA, 0.0, 1e-12);
    EXPECT_NEAR(l.CY, 0.0, 1e-12);
    // Negative incidence: the force turns with the crossflow.
    const ViscousCrossflow down =
        ComputeViscousCrossflow(p, {std::cos(sigma), 0, -std::sin(sigma)}, mach, body, wetted);
    EXPECT_NEAR(IntegrateTractionLoads(p, down.traction, ref, wetted).CN, -l.CN, 1e-12);
    if (half) continue;  // a half body holds no sideslip
    const ViscousCrossflow side = ComputeViscousCrossflow(p, {std::cos(sigma), std::sin(sigma), 0}, mach, body, wetted);
    const BodyLoads s = IntegrateTractionLoads(p, side.traction, ref, wetted);
    EXPECT_NEAR(s.CY / want, 1.0, 2e-3);
    EXPECT_NEAR(s.CN, 0.0, 1e-12);
  }
}

TEST(ViscousCrossflow, NothingAlongTheAxis) {
  const Panels p = MakePanels(MakeBody(ConeCylinder(3, 1, 5, 20, 16, false)));
  const std::vector<bool> wetted = ForebodyComponents(p, false);
  const ViscousCrossflow x = ComputeViscousCrossflow(p, {1, 0, 0}, 5, MeasureCrossflowBody(p, wetted), wetted);
  for (const Eigen::Vector3d& t : x.traction) EXPECT_EQ(t.norm(), 0.0);
  EXPECT_EQ(x.incidence, 0.0);
}

}  // namespace
}  // namespace hypan::engine
