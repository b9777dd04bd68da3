// The harmonic linear panel method on the 4,032-panel tangent-ogive-cylinder of the steady
// benchmark: one (M, k) case (harmonic assembly, factorization, pitch and plunge solves,
// pressures and loads; the steady model it linearises about is built outside the timing) and
// one more mode on an existing factorization.
#include <benchmark/benchmark.h>

#include "hypan/engine/geometry/bodies.h"
#include "hypan/engine/geometry/panels.h"
#include "hypan/engine/panel/loads.h"
#include "hypan/engine/panel/steady_linear.h"
#include "hypan/engine/panel/unsteady_linear.h"
#include "hypan/engine/panel/unsteady_loads.h"
#include "support/test_bodies.h"

namespace {

using namespace hypan::engine;

Panels Ogive() { return MakePanels(MakeBody(hypan::testing_support::BenchmarkOgiveCylinder())); }

// Args: Mach x 10, k x 100.
void BM_UnsteadyCase(benchmark::State& state) {
  const Panels p = Ogive();
  const double mach = state.range(0) / 10.0, k = state.range(1) / 100.0;
  const SteadyLinearModel steady(p, mach);
  const SteadySurfaceFlow f = steady.Solve(0, 0);
  LoadReference ref;
  ref.length = 10.0;
  const auto include = ForebodyComponents(p, false);
  const std::vector<MotionField> motions{PitchMotion(p, 5.0, 10.0), PlungeMotion(p, 10.0)};
  std::size_t triangles = 0, pairs = 0;
  for (auto _ : state) {
    UnsteadyLinearModel model(steady, k, 10.0);
    const std::size_t first = model.AddMotions(motions);  // as the analysis API does
    for (std::size_t i = first; i < first + motions.size(); ++i)
      benchmark::DoNotOptimize(IntegrateComplexLoads(p, model.Pressure(f, i).cp, ref, include));
    triangles = model.statistics().triangles;
    pairs = model.statistics().pairs;
  }
  state.counters["panels"] = static_cast<double>(p.count);
  state.counters["pairs"] = static_cast<double>(pairs);
  state.counters["subtriangles_per_pair"] = static_cast<double>(triangles) / static_cast<double>(pairs);
}
BENCHMARK(BM_UnsteadyCase)
    ->ArgNames({"Mx10", "kx100"})
    ->Args({30, 50})
    ->Args({15, 100})
    ->Args({15, 200})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_UnsteadyFurtherMode(benchmark::State& state) {
  const Panels p = Ogive();
  const SteadyLinearModel steady(p, 3.0);
  const SteadySurfaceFlow f = steady.Solve(0, 0);
  UnsteadyLinearModel model(steady, 0.5, 10.0);
  const MotionField pitch = PitchMotion(p, 5.0, 10.0);
  LoadReference ref;
  const auto include = ForebodyComponents(p, false);
  for (auto _ : state) {
    const std::size_t i = model.AddMotion(pitch);
    benchmark::DoNotOptimize(IntegrateComplexLoads(p, model.Pressure(f, i).cp, ref, include));
  }
  state.counters["panels"] = static_cast<double>(p.count);
}
BENCHMARK(BM_UnsteadyFurtherMode)->Unit(benchmark::kMillisecond);

// The M 3, k 0.5 model with the weights of the six loads and of three modes' generalized forces.
struct FunctionalSetup {
  Panels p = Ogive();
  SteadyLinearModel steady{p, 3.0};
  SteadySurfaceFlow f = steady.Solve(0, 0);
  UnsteadyLinearModel model{steady, 0.5, 10.0};
  std::vector<MotionField> modes{PitchMotion(p, 5.0, 10.0), PlungeMotion(p, 10.0), PitchMotion(p, 2.0, 10.0)};
  std::vector<std::vector<double>> weights;
  FunctionalSetup() {
    LoadReference ref;
    ref.length = 10.0;
    const auto include = ForebodyComponents(p, false);
    weights = LoadWeights(p, ref, include);
    for (const MotionField& m : modes) weights.push_back(GeneralizedForceWeights(p, m, ref, include));
  }
};

// A further mode through the adjoint functionals: its six loads and its generalized forces on
// three modes (the functionals prepared once, outside the timing).
void BM_UnsteadyFurtherModeLoads(benchmark::State& state) {
  const FunctionalSetup s;
  const PressureFunctionals fun = s.model.Functionals(s.f, s.weights);
  for (auto _ : state) benchmark::DoNotOptimize(fun.Evaluate(s.modes.back()));
  state.counters["panels"] = static_cast<double>(s.p.count);
  state.counters["functionals"] = static_cast<double>(fun.size());
}
BENCHMARK(BM_UnsteadyFurtherModeLoads)->Unit(benchmark::kMicrosecond);

// Preparing those nine functionals (one pass over the pairs and one transposed solve).
void BM_UnsteadyFunctionals(benchmark::State& state) {
  const FunctionalSetup s;
  for (auto _ : state) benchmark::DoNotOptimize(s.model.Functionals(s.f, s.weights));
}
BENCHMARK(BM_UnsteadyFunctionals)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
