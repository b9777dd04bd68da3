// A blunt body against the same sharp body: a 10-deg cone of length 2 (40 x 32 panels, half body)
// and the same cone with a spherical cap of radius 0.1, one steady unified case at M 6 end to end
// (the blunt-face panels and the rest of their spherical cap found, the unified set-up, assembly,
// factorisation, one solve and the loads). The target (docs/blunt-bodies.md): the blunt body costs
// no more than the sharp one.
#include <benchmark/benchmark.h>

#include "hypan/engine/geometry/bodies.h"
#include "hypan/engine/geometry/panels.h"
#include "hypan/engine/hypersonic/blunt_faces.h"
#include "hypan/engine/hypersonic/unified_model.h"
#include "hypan/engine/panel/loads.h"
#include "hypan/engine/panel/steady_linear.h"
#include "support/test_bodies.h"

namespace {

using namespace hypan::engine;

// Arg: 0 sharp cone, 1 sphere-capped cone.
void BM_BluntVersusSharpCone(benchmark::State& state) {
  const Panels p =
      MakePanels(MakeBody(hypan::testing_support::CappedCone(10, 2.0, state.range(0) ? 0.1 : 0.0, 40, 32, true)));
  const LoadReference ref{0.6, 2.0, Eigen::Vector3d::Zero()};
  const auto include = ForebodyComponents(p, false);
  const double mach = 6.0;
  std::size_t newtonian = 0;
  for (auto _ : state) {
    SteadyLinearOptions base;
    const std::vector<char> active = ActiveFlags(p, base);
    base.newtonian = BluntFacePanels(p, active, mach, 1.4, BluntFaceModel::kModifiedNewtonian);
    ExtendOverSphericalCap(p, active, base.newtonian);  // the default spherical_cap = "newtonian"
    base.newtonian_cp_max = NewtonianCpMax(BluntFaceModel::kModifiedNewtonian, mach, 1.4);
    const UnifiedSetup u = PrepareUnified(p, mach, 2.0, base, {}, {}, false);
    const SteadyLinearModel model(p, u.equivalent.mach, u.steady);
    newtonian = model.statistics().newtonian_panels;
    const SteadySurfaceFlow f = model.Solve(0.07, 0.0);
    benchmark::DoNotOptimize(IntegrateLoads(p, f.cp, ref, include));
  }
  state.counters["panels"] = static_cast<double>(p.count);
  state.counters["newtonian"] = static_cast<double>(newtonian);
}
BENCHMARK(BM_BluntVersusSharpCone)->ArgName("blunt")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
