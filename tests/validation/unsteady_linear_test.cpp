// The harmonic linear panel method (engine/panel/unsteady_linear.h) against its references: the steady
// method at k -> 0 (assembly, pitch = dCp/dα, plunge = incidence, pitch - plunge = steady
// rotation solved independently), linearity in k and amplitude, the slender-body (apparent
// mass) cone, piston theory at M 10, generalized forces of rigid modes, vertex modes, and
// convergence in panel size and kernel tolerance. docs/unsteady-linear.md.
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "hypan/engine/cone/cone_linear.h"
#include "hypan/engine/core/errors.h"
#include "hypan/engine/geometry/bodies.h"
#include "hypan/engine/geometry/panels.h"
#include "hypan/engine/panel/harmonic_assembly.h"
#include "hypan/engine/panel/loads.h"
#include "hypan/engine/panel/motion.h"
#include "hypan/engine/panel/steady_linear.h"
#include "hypan/engine/panel/unsteady_linear.h"
#include "hypan/engine/panel/unsteady_loads.h"
#include "hypan/engine/solver/block_solver.h"
#include "hypan/kernels/pressure_rules.h"
#include "panel/influence_assembly.h"
#include "support/test_bodies.h"

namespace hypan::engine {
namespace {

using kernels::PressureRule;
constexpr double kDeg = std::numbers::pi / 180.0;
const std::complex<double> kI(0, 1);

SurfaceMesh ConeMesh(double half_angle_deg, int axial, int circumferential, bool half = false) {
  return MakeBody(testing_support::Cone(half_angle_deg, axial, circumferential, half));
}

SteadyLinearOptions Options(PressureRule rule) {
  SteadyLinearOptions o;
  o.pressure = rule;
  return o;
}

LoadReference ConeReference(double half_angle_deg, double pivot) {
  LoadReference ref;
  const double rb = std::tan(half_angle_deg * kDeg);
  ref.area = std::numbers::pi * rb * rb;
  ref.length = 1.0;
  ref.moment_center = {pivot, 0, 0};
  return ref;
}

double MaxAbs(std::span<const Complex> v) {
  double m = 0;
  for (const Complex& c : v) m = std::max(m, std::abs(c));
  return m;
}

TEST(UnsteadyLinear, ZeroFrequencyAssemblyIsTheSteadyOne) {
  const Panels p = MakePanels(ConeMesh(10, 10, 16, true));
  std::vector<char> active(p.count, 1);
  for (std::size_t i = 0; i < p.count; ++i) active[i] = p.component_names[p.component[i]] != "base";
  for (double M : {1.5, 3.0}) {
    const auto bc = LinearBoundaryCondition::kExactTangency;
    const InfluenceMatrices s = AssembleSteadyInfluence(p, active, M, bc);
    const HarmonicInfluence h = AssembleHarmonicInfluence(p, active, M, bc, 0.0);
    ASSERT_EQ(h.normalwash.cols.size(), s.normalwash.cols.size());
    double scale = 0, err = 0;
    for (std::size_t e = 0; e < h.normalwash.cols.size(); ++e) {
      ASSERT_EQ(h.normalwash.cols[e], s.normalwash.cols[e]);
      scale = std::max(scale, std::abs(s.normalwash.values[e]));
      err = std::max({err, std::abs(h.normalwash.values[e] - s.normalwash.values[e]),
                      std::abs(h.tangent1[e] - s.tangent1[e]), std::abs(h.tangent2[e] - s.tangent2[e])});
    }
    std::printf("  M %.1f: harmonic(k = 0) vs steady assembly: max diff %.2e of %.2e\n", M, err, scale);
    EXPECT_LT(err, 1e-12 * scale);
  }
}

// (A(k) - A(0))/k is the same at k = 1e-3 and 2e-3 to O(k): the matrix is linear in small k.
TEST(UnsteadyLinear, MatrixIsLinearInSmallK) {
  const Panels p = MakePanels(ConeMesh(10, 8, 12, true));
  std::vector<char> active(p.count, 1);
  for (std::size_t i = 0; i < p.count; ++i) active[i] = p.component_names[p.component[i]] != "base";
  const auto bc = LinearBoundaryCondition::kExactTangency;
  const HarmonicInfluence a0 = AssembleHarmonicInfluence(p, active, 2.0, bc, 0.0);
  const HarmonicInfluence a1 = AssembleHarmonicInfluence(p, active, 2.0, bc, 1e-3);
  const HarmonicInfluence a2 = AssembleHarmonicInfluence(p, active, 2.0, bc, 2e-3);
  double scale = 0, err = 0;
  for (std::size_t e = 0; e < a0.normalwash.cols.size(); ++e) {
    const Complex d1 = (a1.normalwash.values[e] - a0.normalwash.values[e]) / 1e-3,
                  d2 = (a2.normalwash.values[e] - a0.normalwash.values[e]) / 2e-3;
    scale = std::max(scale, std::abs(d1));
    err = std::max(err, std::abs(d1 - d2));
  }
  std::printf("  dA/dk at 1e-3 vs 2e-3: max diff %.2e of %.2e\n", err, scale);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(err, 5e-3 * scale);
}

TEST(UnsteadyLinear, PitchAtZeroFrequencyIsTheSteadyAlphaDerivative) {
  const SurfaceMesh mesh = ConeMesh(10, 12, 16);
  const Panels p = MakePanels(mesh);
  for (PressureRule rule : {PressureRule::kIsentropic, PressureRule::kSlenderBody}) {
    const SteadyLinearModel steady(p, 2.0, Options(rule));
    UnsteadyLinearModel model(steady, 0.0, 1.0);
    const std::size_t pitch = model.AddMotion(PitchMotion(p, 0.4, 1.0));
    const std::size_t yaw = model.AddMotion(YawMotion(p, 0.4, 1.0));
    for (double alpha : {0.0, 6.0}) {
      for (double beta : {0.0, 3.0}) {
        const SteadySurfaceFlow f = steady.Solve(alpha * kDeg, beta * kDeg);
        const UnsteadySurfaceFlow u = model.Pressure(f, pitch);
        const UnsteadySurfaceFlow v = model.Pressure(f, yaw);
        double scale = 0, err = 0, err_yaw = 0;
        for (std::size_t i = 0; i < p.count; ++i) {
          scale = std::max(scale, std::abs(f.cp_alpha[i]));
          err = std::max(err, std::abs(u.cp[i] - f.cp_alpha[i]));
          // At α = β = 0 a nose-right yaw ψ is a sideslip β = -ψ.
          err_yaw = std::max(err_yaw, std::abs(v.cp[i] + f.cp_beta[i]));
        }
        EXPECT_LT(err, 1e-10 * scale) << alpha << " " << beta;
        if (alpha == 0 && beta == 0) {
          EXPECT_LT(err_yaw, 1e-10 * scale);
        }
      }
    }
  }
}

// Loads per unit pitch and plunge of a cone (half body, pivot h, base area, length 1).
struct ConeDynamics {
  ComplexBodyLoads pitch, plunge;
  PitchPlungeDerivatives d;
};
ConeDynamics ConeMotions(const Panels& p, double delta, double mach, double h, double k, PressureRule rule,
                         double tolerance = 1e-4) {
  const SteadyLinearModel steady(p, mach, Options(rule));
  UnsteadyLinearOptions o;
  o.kernel.tolerance = tolerance;
  UnsteadyLinearModel model(steady, k, 1.0, o);
  const std::size_t ip = model.AddMotion(PitchMotion(p, h, 1.0)), iz = model.AddMotion(PlungeMotion(p, 1.0));
  const SteadySurfaceFlow f = steady.Solve(0, 0);
  const LoadReference ref = ConeReference(delta, h);
  const std::vector<bool> fore = ForebodyComponents(p, false);
  ConeDynamics c;
  c.pitch = IntegrateComplexLoads(p, model.Pressure(f, ip).cp, ref, fore);
  c.plunge = IntegrateComplexLoads(p, model.Pressure(f, iz).cp, ref, fore);
  c.d = DerivativesFromPitchPlunge({c.pitch.re.CN, c.pitch.im.CN}, {c.pitch.re.Cm, c.pitch.im.Cm},
                                   {c.plunge.re.CN, c.plunge.im.CN}, {c.plunge.re.Cm, c.plunge.im.Cm}, k);
  return c;
}

// Pitch minus plunge (normalised to the same incidence) is a rotation at constant incidence:
// as k -> 0, (pitch - plunge)/(ik) must be the steady rotation problem q L/V = 1, solved here
// directly from the steady matrices: w·(∇φ + a_q) = 0 with a_q = -ĥ_pitch, and the pressure
// ∇Cp·(∇φ + a_q) + ∂Cp/∂φ_t (ĥ_pitch·V̂) (the body point's speed change, docs/unsteady-linear.md).
TEST(UnsteadyLinear, PitchMinusPlungeIsTheSteadyRotation) {
  const Panels p = MakePanels(ConeMesh(8, 12, 16, true));
  const double M = 2.0, h = 0.3, k = 1e-4;
  const SteadyLinearModel steady(p, M, Options(PressureRule::kIsentropic));
  UnsteadyLinearModel model(steady, k, 1.0);
  const MotionField pitch = PitchMotion(p, h, 1.0);
  const std::size_t ip = model.AddMotion(pitch), iz = model.AddMotion(PlungeMotion(p, 1.0));
  const SteadySurfaceFlow f = steady.Solve(0, 0);
  const UnsteadySurfaceFlow up = model.Pressure(f, ip), uz = model.Pressure(f, iz);
  // Plunge ζ = i/k is the incidence change -ikζ = 1 of a unit pitch.
  std::vector<Complex> q(p.count);
  for (std::size_t i = 0; i < p.count; ++i) q[i] = (up.cp[i] - uz.cp[i] * (kI / k)) / (kI * k);

  // The steady rotation, independently.
  const std::vector<char>& active = steady.active();
  const InfluenceMatrices m = AssembleSteadyInfluence(p, active, M, LinearBoundaryCondition::kExactTangency);
  BlockTriangularSolver solver;
  solver.Factor(TieRows(m.normalwash, steady.quads()));  // the planar quads' shared strengths
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(p.count));
  for (std::size_t i = 0; i < p.count; ++i)
    if (active[i]) rhs[static_cast<Eigen::Index>(i)] = p.Normal(i).dot(pitch.h_hat[i]);
  Eigen::VectorXd tied = rhs;
  TieRightHandSides(tied, steady.quads());
  const Eigen::VectorXd sigma = solver.Solve(tied);
  double scale = 0, err = 0;
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!active[i]) continue;
    double s1 = 0, s2 = 0;
    const auto cols = m.normalwash.ColsOf(i);
    for (std::size_t e = 0; e < cols.size(); ++e) {
      s1 += m.tangent1[m.normalwash.offsets[i] + e] * sigma[cols[e]];
      s2 += m.tangent2[m.normalwash.offsets[i] + e] * sigma[cols[e]];
    }
    Eigen::Matrix3d a;
    a.row(0) = p.Normal(i).transpose();
    a.row(1) << p.tangent1[0][i], p.tangent1[1][i], p.tangent1[2][i];
    a.row(2) << p.tangent2[0][i], p.tangent2[1][i], p.tangent2[2][i];
    const Eigen::Vector3d grad = a.inverse() * Eigen::Vector3d(rhs[static_cast<Eigen::Index>(i)], s1, s2);
    const Eigen::Vector3d v = grad - pitch.h_hat[i];
    const Eigen::Vector3d& v0 = f.perturbation[i];
    const auto g = kernels::PressureCoefficientGradient(PressureRule::kIsentropic, v0.x(), v0.y(), v0.z(), M, 1.4);
    const double cpq = g.d_u * v.x() + g.d_v * v.y() + g.d_w * v.z() + g.d_t * pitch.h_hat[i].x();
    scale = std::max(scale, std::abs(cpq));
    err = std::max(err, std::abs(q[i] - cpq));
  }
  std::printf("  (pitch - plunge)/ik vs steady rotation: max diff %.2e of %.2e (k = %g)\n", err, scale, k);
  EXPECT_LT(err, 1e-3 * scale);  // O(k) plus round-off amplified by 1/k^2
}

TEST(UnsteadyLinear, ResultsAreLinearInAmplitude) {
  const Panels p = MakePanels(ConeMesh(8, 8, 12, true));
  const SteadyLinearModel steady(p, 2.5);
  UnsteadyLinearModel model(steady, 0.7, 1.0);
  MotionField big = PitchMotion(p, 0.2, 1.0);
  for (auto& v : big.h_hat) v *= 2.5;
  for (auto& d : big.dh)
    for (auto& v : d) v *= 2.5;
  const std::size_t a = model.AddMotion(PitchMotion(p, 0.2, 1.0)), b = model.AddMotion(big);
  const SteadySurfaceFlow f = steady.Solve(3 * kDeg, 0);
  const UnsteadySurfaceFlow ua = model.Pressure(f, a), ub = model.Pressure(f, b);
  for (std::size_t i = 0; i < p.count; ++i) EXPECT_NEAR(std::abs(ub.cp[i] - 2.5 * ua.cp[i]), 0.0, 1e-12);
}

// Slender-body (apparent-mass) theory is the βδ -> 0 limit of linear theory; the linear
// method's departures from it on a 3° cone grow like (βδ)² ln(1/βδ) (as the closed-form
// steady CN_α's do), so a least-squares line through M = 1.5 .. 3 must extrapolate to the
// slender-body values at βδ = 0.
TEST(UnsteadyLinear, SlenderConeDerivativesTendToSlenderBodyTheory) {
  const double delta = 3.0, h = 0.0, k = 0.02;
  const Panels p = MakePanels(ConeMesh(delta, 24, 32, true));
  const double sb[5] = {2.0, 2 * (4.0 / 3 - h), -2 * (1 - h) * (1 - h), 2.0 / 3, -2 * (0.25 - h / 3)};
  const char* names[5] = {"CN_alpha", "CNq+CNalphadot", "Cmq+Cmalphadot", "CN_alphadot", "Cm_alphadot"};
  double sx = 0, sxx = 0, sy[5] = {}, sxy[5] = {};
  int n = 0;
  for (double M : {1.5, 2.0, 2.5, 3.0}) {
    const ConeDynamics c = ConeMotions(p, delta, M, h, k, PressureRule::kSlenderBody);
    const double bd = std::sqrt(M * M - 1) * std::tan(delta * kDeg), x = bd * bd * std::log(1 / bd);
    const double v[5] = {c.d.CN_alpha, c.d.CNq_plus_CNalphadot, c.d.Cmq_plus_Cmalphadot, c.d.CN_alphadot,
                         c.d.Cm_alphadot};
    std::printf("  M %.1f (βδ %.3f):", M, bd);
    for (int j = 0; j < 5; ++j) {
      const double dev = 1 - v[j] / sb[j];
      std::printf(" %s %.4f (%.1f%%)", names[j], v[j], 100 * dev);
      sy[j] += dev;
      sxy[j] += x * dev;
    }
    std::printf("\n");
    sx += x;
    sxx += x * x;
    ++n;
  }
  for (int j = 0; j < 5; ++j) {
    const double slope = (n * sxy[j] - sx * sy[j]) / (n * sxx - sx * sx);
    const double intercept = (sy[j] - slope * sx) / n;
    std::printf("  %s: departure = %.4f + %.2f (βδ)² ln(1/βδ)\n", names[j], intercept, slope);
    // 3 %: the spread of the four points about the line; measured intercepts -1.1, -0.8, -1.7,
    // +2.6 (CN_α̇) and +1.1 % on this 24 x 32 mesh.
    EXPECT_LT(std::abs(intercept), 0.03) << names[j];
  }
}

// At high Mach number and frequency the response is local: piston theory, Cp = (2/M) v_n with
// v_n the normal velocity of the surface relative to the stream (ik n·ĥ + n·D_V̂ h). On a body
// of revolution "local" needs the pressure wave short against the radius r (k M r/L >> 1);
// the departure must shrink as k grows (M 10, 3° cone, linear rule, panels away from the apex).
TEST(UnsteadyLinear, PistonTheoryAtHighMachAndFrequency) {
  const Panels p = MakePanels(ConeMesh(3, 40, 24, true));
  const double M = 10;
  const SteadyLinearModel steady(p, M, Options(PressureRule::kLinear));
  const MotionField pitch = PitchMotion(p, 0.5, 1.0);
  const SteadySurfaceFlow f = steady.Solve(0, 0);
  double previous = 1e9;
  for (double k : {2.0, 5.0, 10.0, 20.0}) {
    UnsteadyLinearModel model(steady, k, 1.0);
    const UnsteadySurfaceFlow u = model.Pressure(f, model.AddMotion(pitch));
    double sum = 0, worst = 0;
    int counted = 0;
    for (std::size_t i = 0; i < p.count; ++i) {
      if (!steady.active()[i] || p.Centroid(i).x() < 0.3) continue;
      const Eigen::Vector3d n = p.Normal(i);
      const Complex piston = 2.0 / M * (kI * k * n.dot(pitch.h_hat[i]) + n.dot(pitch.dh[0][i]));
      const double e = std::abs(u.cp[i] - piston) / std::abs(piston);
      sum += e;
      worst = std::max(worst, e);
      ++counted;
    }
    std::printf("  piston theory, M %g, k %4.1f (k M r_base = %.1f): %d panels, mean |ΔCp|/|Cp| %.3f, worst %.3f\n", M, k,
                k * M * std::tan(3 * kDeg), counted, sum / counted, worst);
    EXPECT_LT(sum / counted, previous);
    previous = sum / counted;
    // k = 20 puts half a radian of phase on a panel: resolution, not the method, limits it there.
    if (k == 20.0) {
      EXPECT_LT(sum / counted, 0.08);
    }
  }
}

TEST(UnsteadyLinear, RigidModeGeneralizedForcesAreTheLoadsAndVertexModesAreExact) {
  const SurfaceMesh mesh = ConeMesh(8, 10, 16, true);
  const Panels p = MakePanels(mesh);
  const double h = 0.4, k = 0.5;
  const SteadyLinearModel steady(p, 2.0);
  UnsteadyLinearModel model(steady, k, 1.0);
  const MotionField pitch = PitchMotion(p, h, 1.0), plunge = PlungeMotion(p, 1.0);
  // The same pitch as vertex displacements.
  std::vector<Eigen::Vector3d> u(mesh.vertices.size());
  for (std::size_t v = 0; v < u.size(); ++v) u[v] = Eigen::Vector3d::UnitY().cross(mesh.vertices[v] - Eigen::Vector3d(h, 0, 0));
  const MotionField vertex = VertexMotion(mesh, p, "pitch-from-vertices", u, 1.0);
  const std::size_t ip = model.AddMotion(pitch), iz = model.AddMotion(plunge), iv = model.AddMotion(vertex);
  const SteadySurfaceFlow f = steady.Solve(2 * kDeg, 0);
  const UnsteadySurfaceFlow cp_p = model.Pressure(f, ip), cp_z = model.Pressure(f, iz), cp_v = model.Pressure(f, iv);
  const double scale = MaxAbs(cp_p.cp);
  for (std::size_t i = 0; i < p.count; ++i) EXPECT_NEAR(std::abs(cp_v.cp[i] - cp_p.cp[i]), 0.0, 1e-12 * scale);
  const LoadReference ref = ConeReference(8, h);
  const std::vector<bool> fore = ForebodyComponents(p, false);
  const ComplexBodyLoads lp = IntegrateComplexLoads(p, cp_p.cp, ref, fore), lz = IntegrateComplexLoads(p, cp_z.cp, ref, fore);
  // Q_ij: work of mode j's pressure in mode i: pitch row -> Cm, plunge row -> CN.
  const Complex q_pp = GeneralizedForce(p, cp_p.cp, pitch, ref, fore), q_zp = GeneralizedForce(p, cp_p.cp, plunge, ref, fore);
  const Complex q_pz = GeneralizedForce(p, cp_z.cp, pitch, ref, fore), q_zz = GeneralizedForce(p, cp_z.cp, plunge, ref, fore);
  EXPECT_NEAR(std::abs(q_pp - Complex(lp.re.Cm, lp.im.Cm)), 0.0, 1e-12 * std::abs(q_pp));
  EXPECT_NEAR(std::abs(q_zp - Complex(lp.re.CN, lp.im.CN)), 0.0, 1e-12 * std::abs(q_zp));
  EXPECT_NEAR(std::abs(q_pz - Complex(lz.re.Cm, lz.im.Cm)), 0.0, 1e-12 * std::abs(q_pz));
  EXPECT_NEAR(std::abs(q_zz - Complex(lz.re.CN, lz.im.CN)), 0.0, 1e-12 * std::abs(q_zz));
}

// Motions added together (one solve, one pass over the influence, in groups of four) give each
// motion's Cp as adding them one at a time does, on a body with planar quads (tied rows).
TEST(UnsteadyLinear, MotionsAddedTogetherEqualMotionsAddedOneByOne) {
  const Panels p = MakePanels(MakeBody(testing_support::BentNose(2.0, 0.6, 1.5, 3.0, 14, 12, false)));
  const SteadyLinearModel steady(p, 2.2);
  ASSERT_FALSE(steady.quads().empty());
  const std::vector<MotionField> motions{PitchMotion(p, 0.4, 1.0), PlungeMotion(p, 1.0), YawMotion(p, 0.4, 1.0),
                                         PitchMotion(p, 2.0, 1.0), PlungeMotion(p, 2.0)};
  UnsteadyLinearModel together(steady, 0.8, 3.5), alone(steady, 0.8, 3.5);
  alone.AddMotion(motions[0]);  // an index offset for `together` to keep
  const std::size_t first = together.AddMotion(motions[0]) + 1;
  ASSERT_EQ(together.AddMotions(std::span(motions).subspan(1)), first);
  const SteadySurfaceFlow f = steady.Solve(3 * kDeg, 0);
  for (std::size_t m = 1; m < motions.size(); ++m) {
    const UnsteadySurfaceFlow a = alone.Pressure(f, alone.AddMotion(motions[m]));
    const UnsteadySurfaceFlow t = together.Pressure(f, first + m - 1);
    const double scale = MaxAbs(a.cp);
    for (std::size_t i = 0; i < p.count; ++i) EXPECT_NEAR(std::abs(t.cp[i] - a.cp[i]), 0.0, 1e-13 * scale) << m;
  }
}

// The adjoint functionals give every motion's loads, hinge moment and generalized forces as
// the direct solve does, on full and half bodies at incidence (the "further mode" path).
TEST(UnsteadyLinear, AdjointFunctionalsEqualTheDirectSolution) {
  for (const bool half : {false, true}) {
    const SurfaceMesh mesh = MakeBody(testing_support::BentNose(2.0, 0.6, 1.5, 3.0, 14, 12, half));
    const Panels p = MakePanels(mesh);
    const SteadyLinearModel steady(p, 2.2);
    UnsteadyLinearModel model(steady, 0.8, 3.5);
    LoadReference ref;
    ref.area = 0.28;
    ref.length = 3.5;
    ref.moment_center = {1.7, 0, 0};
    const std::vector<bool> fore = ForebodyComponents(p, false);
    std::vector<MotionField> motions{PitchMotion(p, 1.2, 3.5), PlungeMotion(p, 3.5)};
    if (!half) motions.push_back(YawMotion(p, 1.2, 3.5));
    std::vector<Eigen::Vector3d> bend(mesh.vertices.size());
    for (std::size_t v = 0; v < bend.size(); ++v) bend[v] = {0, 0, 0.1 * std::pow(mesh.vertices[v].x() / 3.5, 2)};
    motions.push_back(VertexMotion(mesh, p, "bend", bend, 3.5));
    const int nose = static_cast<int>(std::find(p.component_names.begin(), p.component_names.end(), "nose") -
                                      p.component_names.begin());
    const Eigen::Vector3d hinge{2.0, 0, 0};
    std::vector<std::vector<double>> w = LoadWeights(p, ref, fore);
    w.push_back(HingeMomentWeights(p, nose, hinge, ref));
    for (const auto& m : motions) w.push_back(GeneralizedForceWeights(p, m, ref, fore));
    const SteadySurfaceFlow f = steady.Solve(4 * kDeg, half ? 0.0 : 2 * kDeg);
    const PressureFunctionals fun = model.Functionals(f, w);
    for (const auto& m : motions) {
      const std::vector<Complex> fast = fun.Evaluate(m);
      const UnsteadySurfaceFlow u = model.Pressure(f, model.AddMotion(m));
      const ComplexBodyLoads l = IntegrateComplexLoads(p, u.cp, ref, fore);
      std::vector<Complex> direct{{l.re.CN, l.im.CN}, {l.re.CA, l.im.CA}, {l.re.CY, l.im.CY},
                                  {l.re.Cm, l.im.Cm}, {l.re.Cn, l.im.Cn}, {l.re.Cl, l.im.Cl}};
      direct.push_back(ComplexHingeMoment(p, u.cp, nose, hinge, ref));
      for (const auto& mi : motions) direct.push_back(GeneralizedForce(p, u.cp, mi, ref, fore));
      ASSERT_EQ(fast.size(), direct.size());
      double scale = 0;
      for (const Complex& c : direct) scale = std::max(scale, std::abs(c));
      for (std::size_t o = 0; o < fast.size(); ++o)
        EXPECT_NEAR(std::abs(fast[o] - direct[o]), 0.0, 1e-10 * scale) << m.name << " output " << o << " half " << half;
    }
  }
}

// First-order convergence in panel size, and convergence in the kernel tolerance (the expansion's
// remainder): M 1.5, k 1, where λ = kM²/β² = 1.8 per length.
TEST(UnsteadyLinear, ConvergesInPanelSizeAndKernelTolerance) {
  const double delta = 10, M = 1.5, h = 0.5, k = 1.0;
  std::printf("  10° cone, M %.1f, k %.1f, pivot %.1f L:\n", M, k, h);
  Complex prev_n, prev_m;
  double d_prev = 0;
  int step = 0;
  for (int na : {12, 24, 48}) {
    const Panels p = MakePanels(ConeMesh(delta, na, 4 * na / 3, true));
    const ConeDynamics c = ConeMotions(p, delta, M, h, k, PressureRule::kIsentropic);
    const Complex cn(c.pitch.re.CN, c.pitch.im.CN), cm(c.pitch.re.Cm, c.pitch.im.Cm);
    const double d = step ? std::abs(cn - prev_n) + std::abs(cm - prev_m) : 0;
    std::printf("    %2d x %2d: CN/θ %.4f%+.4fi  Cm/θ %.4f%+.4fi  change %.4f\n", na, 4 * na / 3, cn.real(), cn.imag(),
                cm.real(), cm.imag(), d);
    if (step == 2) {
      EXPECT_LT(d, 0.7 * d_prev);  // first order: halves
    }
    d_prev = d;
    prev_n = cn;
    prev_m = cm;
    ++step;
  }
  // Kernel tolerance at M 1.2, k 2 (μ = kM/β² = 5.5 per length) on coarse panels.
  const Panels p = MakePanels(ConeMesh(delta, 12, 16, true));
  Complex ref_n;
  double last = 1e9;
  for (double tol : {1e-6, 1e-1, 1e-2, 1e-3, 1e-4}) {
    const ConeDynamics c = ConeMotions(p, delta, 1.2, h, 2.0, PressureRule::kIsentropic, tol);
    const Complex cn(c.pitch.re.CN, c.pitch.im.CN);
    if (tol == 1e-6) {
      ref_n = cn;
      continue;
    }
    const double e = std::abs(cn - ref_n) / std::abs(ref_n);
    std::printf("    M 1.2, k 2, kernel tolerance %.0e: CN/θ %.6f%+.6fi, relative change from 1e-6: %.2e\n", tol,
                cn.real(), cn.imag(), e);
    // The tolerance bounds each sub-triangle's remainder; summed over a body the loads move
    // by 1-1.6x it (measured).
    EXPECT_LT(e, 2 * tol);
    EXPECT_LT(e, last);
    last = e;
  }
}

}  // namespace
}  // namespace hypan::engine
