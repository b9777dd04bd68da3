// The unified model's overhead over the linear one, side by side on the 4,032-panel tangent-ogive-
// cylinder of the steady benchmark at M 3 (where both apply): one steady case end to end (the
// unified one includes PrepareUnified: the Euler cone table at M∞ and the chain's cones), the
// preparation alone without and with the rate term (reference cones), and one harmonic (M, k)
// case with pitch and plunge. And the CKEM body at M 6, where only the unified model applies.
#include <benchmark/benchmark.h>

#include "hypan/engine/geometry/bodies.h"
#include "hypan/engine/geometry/panels.h"
#include "hypan/engine/hypersonic/unified_model.h"
#include "hypan/engine/panel/loads.h"
#include "hypan/engine/panel/motion.h"
#include "hypan/engine/panel/steady_linear.h"
#include "hypan/engine/panel/unsteady_linear.h"
#include "hypan/engine/panel/unsteady_loads.h"
#include "support/test_bodies.h"

namespace {

using namespace hypan::engine;

Panels Ogive() { return MakePanels(MakeBody(hypan::testing_support::BenchmarkOgiveCylinder())); }

// Arg: 0 linear, 1 unified, 2 unified with receiver Mach numbers (influence_mach = "receiver").
void BM_UnifiedSteadyCase(benchmark::State& state) {
  const Panels p = Ogive();
  const LoadReference ref{0.785, 10.0, Eigen::Vector3d::Zero()};
  const auto include = ForebodyComponents(p, false);
  for (auto _ : state) {
    double mach = 3.0;
    SteadyLinearOptions o;
    if (state.range(0)) {
      UnifiedOptions uo;
      uo.receiver_mach = state.range(0) == 2;
      const UnifiedSetup u = PrepareUnified(p, 3.0, 10.0, {}, {}, uo, false);
      mach = u.equivalent.mach;
      o = u.steady;
    }
    const SteadyLinearModel model(p, mach, o);
    const SteadySurfaceFlow f = model.Solve(0.035, 0.0);
    benchmark::DoNotOptimize(IntegrateLoads(p, f.cp, ref, include));
    benchmark::DoNotOptimize(IntegrateLoads(p, f.cp_alpha, ref, include));
  }
  state.counters["panels"] = static_cast<double>(p.count);
}
BENCHMARK(BM_UnifiedSteadyCase)->ArgName("unified")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()->UseRealTime();

// Arg: with the rate term.
void BM_UnifiedPrepare(benchmark::State& state) {
  const Panels p = Ogive();
  for (auto _ : state) benchmark::DoNotOptimize(PrepareUnified(p, 3.0, 10.0, {}, {}, {}, state.range(0) != 0));
}
BENCHMARK(BM_UnifiedPrepare)->ArgName("rates")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()->UseRealTime();

// Arg: 0 linear, 1 unified, 2 unified with receiver Mach numbers (the default where no panel is
// superinclined at M∞, as here). Steady model, harmonic model at k = 0.5, pitch and plunge loads.
void BM_UnifiedHarmonicCase(benchmark::State& state) {
  const Panels p = Ogive();
  const LoadReference ref{0.785, 10.0, Eigen::Vector3d::Zero()};
  const auto include = ForebodyComponents(p, false);
  const std::vector<MotionField> motions{PitchMotion(p, 5.0, 10.0), PlungeMotion(p, 10.0)};
  for (auto _ : state) {
    double mach = 3.0;
    SteadyLinearOptions o;
    UnsteadyLinearOptions uo;
    if (state.range(0)) {
      UnifiedOptions uni;
      uni.receiver_mach = state.range(0) == 2;
      const UnifiedSetup u = PrepareUnified(p, 3.0, 10.0, {}, {}, uni, true);
      mach = u.equivalent.mach;
      o = u.steady;
      uo = u.unsteady;
    }
    const SteadyLinearModel steady(p, mach, o);
    const SteadySurfaceFlow f = steady.Solve(0, 0);
    UnsteadyLinearModel model(steady, 0.5, 10.0, uo);
    const std::size_t first = model.AddMotions(motions);  // as the analysis API does
    for (std::size_t i = first; i < first + motions.size(); ++i)
      benchmark::DoNotOptimize(IntegrateComplexLoads(p, model.Pressure(f, i).cp, ref, include));
  }
}
BENCHMARK(BM_UnifiedHarmonicCase)->ArgName("unified")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()->UseRealTime();

// The CKEM body (jobs/ckem-bent-nose.toml: 5,806 half-body panels) at M 6, one steady case.
void BM_UnifiedCkemCase(benchmark::State& state) {
  const Panels p = MakePanels(MakeBody(hypan::testing_support::BentNose(7.0, 1.75, 33.25, 2.0, 120, 48, true)));
  const LoadReference ref{2.405, 40.25, Eigen::Vector3d::Zero()};
  const auto include = ForebodyComponents(p, false);
  for (auto _ : state) {
    const UnifiedSetup u = PrepareUnified(p, 6.0, 40.25, {}, {}, {}, false);
    const SteadyLinearModel model(p, u.equivalent.mach, u.steady);
    const SteadySurfaceFlow f = model.Solve(0.0, 0.0);
    benchmark::DoNotOptimize(IntegrateLoads(p, f.cp, ref, include));
  }
  state.counters["panels"] = static_cast<double>(p.count);
}
BENCHMARK(BM_UnifiedCkemCase)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(3);

}  // namespace

namespace {
// One reference cone of the rate term (24 x 32 half body at M_e 2.1, 12 deg).
void BM_UnifiedReferenceCone(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(ReferenceConeDamping(2.1, 12 * 3.14159265358979 / 180, {}, {}, 24, 32));
}
BENCHMARK(BM_UnifiedReferenceCone)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
}  // namespace
