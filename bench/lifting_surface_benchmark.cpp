// Isolated lifting surfaces (engine/lifting/planar_lifting_surface.h): one aspect-ratio-2
// rectangular wing at M 2 (tip diaphragms), chordwise = spanwise = n per side, end to end per Mach
// number (layout, diaphragm solve, edge potentials): steady, and harmonic at k = 0.5 per chord (the
// harmonic kernel's Ψ with its subdivision). Measured side by side in one run; docs/lifting-surfaces.md.
#include <complex>
#include <vector>

#include <benchmark/benchmark.h>

#include "hypan/engine/lifting/planar_lifting_surface.h"

namespace {

using namespace hypan::engine;

// Args: n (quads per chord and per semi-span), harmonic (0/1).
void BM_PlanarWing(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool harmonic = state.range(1) != 0;
  const Planform wing = MirroredWing({1, 1, 1, 0, 0});
  std::size_t surface = 0, diaphragm = 0;
  for (auto _ : state) {
    const LiftingSurfaceMesh m = MeshPlanform(wing, 2.0, {n, n});
    surface = m.surface.size();
    diaphragm = m.diaphragm.size();
    if (harmonic)
      benchmark::DoNotOptimize(SolvePlanarLiftingHarmonic(m, 0.5, std::vector<std::complex<double>>(surface, 1.0)));
    else
      benchmark::DoNotOptimize(SolvePlanarLifting(m, std::vector<double>(surface, 1.0)));
  }
  state.counters["surface_quads"] = static_cast<double>(surface);
  state.counters["diaphragm_quads"] = static_cast<double>(diaphragm);
}
BENCHMARK(BM_PlanarWing)
    ->ArgNames({"n", "harmonic"})
    ->Args({16, 0})
    ->Args({16, 1})
    ->Args({32, 0})
    ->Args({32, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
