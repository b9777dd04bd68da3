// The cost of skin friction: one steady unified case of a 3-caliber ogive + 7 calibers (50 x 32
// panels, half body) at M 6, α = 4°, end to end (the analysis with its running lengths, the
// Mach point with its static derivatives, one solve and its loads), inviscid and with a turbulent
// flight condition, with the displacement body too (a second steady model on the moved panels), and
// with friction and the viscous crossflow.
// The target (issue 19; docs/viscous.md): the viscous pass adds < 20 %.
#include <benchmark/benchmark.h>

#include "hypan/engine/geometry/bodies.h"
#include "hypan/engine/geometry/panels.h"
#include "hypan/engine/panel_analysis.h"
#include "support/test_bodies.h"

namespace {

using namespace hypan::engine;

// Arg: 0 inviscid, 1 with skin friction (Re = 2e7 on the length, turbulent), 2 with friction and
// displacement = "effective-body", 3 with friction and crossflow = "jorgensen".
void BM_FrictionVersusInviscid(benchmark::State& state) {
  const Panels p = MakePanels(MakeBody(hypan::testing_support::OgiveCylinder(3.0, 1.0, 7.0, 50, 32, true)));
  const LoadReference ref{0.785398, 10.0, Eigen::Vector3d::Zero()};
  AnalysisSpec spec;
  if (state.range(0)) spec.flight = FlightCondition{2e7};
  if (state.range(0) == 2) spec.displacement = AnalysisSpec::Displacement::kEffectiveBody;
  if (state.range(0) == 3) spec.crossflow = AnalysisSpec::Crossflow::kJorgensen;  // friction and crossflow
  for (auto _ : state) {
    const PanelAnalysis analysis(p, ref, spec);
    const MachPoint point = analysis.At(6.0);
    const SteadyCase c = point.Solve(4 * 3.14159265358979 / 180, 0);
    benchmark::DoNotOptimize(c.loads.CA);
  }
  state.counters["panels"] = static_cast<double>(p.count);
}
BENCHMARK(BM_FrictionVersusInviscid)
    ->ArgName("friction")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
