// Isolated lifting surfaces (engine/lifting/planar_lifting_surface.h): one aspect-ratio-2
// rectangular wing at M 2 (tip diaphragms), chordwise = spanwise = n per side, end to end per Mach
// number (layout, diaphragm solve, edge potentials): steady, and harmonic at k = 0.5 per chord (the
// harmonic kernel's Ψ with its subdivision). Measured side by side in one run; docs/lifting-surfaces.md.
#include <complex>
#include <vector>

#include <benchmark/benchmark.h>

#include "hypan/engine/lifting/planar_lifting_surface.h"
#include "hypan/engine/lifting/surface_mode.h"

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

// A cruciform's thickness waves (PlanarThicknessCpOff, the other wing's sources at this wing's
// edge points off their plane) against the wing's own thickness problem (SolvePlanarThickness):
// the same sums, so about the same cost. Arg: n.
void BM_CruciformThickness(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool crossing = state.range(1) != 0;
  const Planform wing = MirroredWing({1, 1, 1, 0, 0});
  const LiftingSurfaceMesh m = MeshPlanform(wing, 2.0, {n, n});
  const std::vector<double> slope = SectionSlopes(wing, m, Airfoil::kDoubleWedge, 0.05);
  for (auto _ : state) {
    if (crossing)
      benchmark::DoNotOptimize(PlanarThicknessCpOff(m, slope, m, 0, 1));
    else
      benchmark::DoNotOptimize(SolvePlanarThickness(m, slope));
  }
}
BENCHMARK(BM_CruciformThickness)
    ->ArgNames({"n", "crossing"})
    ->Args({16, 0})
    ->Args({16, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// A mode given at points (engine/lifting/surface_mode.h): the plate spline's fit (a dense solve
// of the points) and its value and slope at a 16 x 16 wing's quads. Arg: the points.
void BM_SurfaceModeSpline(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  PointMode mode;
  mode.file = "bench";
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      const double x = double(i) / (side - 1), y = -1 + 2.0 * j / (side - 1);
      mode.point.emplace_back(x, y, 0.0), mode.displacement.emplace_back(0.0, 0.0, y * y * (1 + 0.1 * x));
      mode.line.push_back(static_cast<int>(mode.point.size()));
    }
  const Planform wing = MirroredWing({1, 1, 1, 0, 0});
  const LiftingSurfaceMesh m = MeshPlanform(wing, 2.0, {16, 16});
  for (auto _ : state) {
    const PlaneModeSpline spline(mode, wing, {0, 1, 0}, {0, 0, 1}, "bench");
    benchmark::DoNotOptimize(spline.On(m));
  }
  state.counters["points"] = static_cast<double>(mode.point.size());
}
BENCHMARK(BM_SurfaceModeSpline)
    ->ArgNames({"side"})
    ->Arg(10)
    ->Arg(30)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Tandem surfaces (MeshPlanforms: a canard ahead of a tail with the canard's wake, M 2, n quads per
// chord and semi-span): the tandem job's incidence patterns (each table's unit incidence and a
// deflected canard's) solved on one factorization, each evaluation point's influences taken once
// (SolvePlanarLifting of several patterns), against one solve per pattern. Args: n, together (0/1).
void BM_TandemPatterns(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool together = state.range(1) != 0;
  const LiftingSurfaceMesh m =
      MeshPlanforms({MirroredWing({0.5, 0.2, 0.35, 0, 0.3 / 0.35}), MirroredWing({0.8, 0.4, 0.6, 1.2, 0.4 / 0.6})}, 2.0,
                    LiftingMeshOptions{n, n});
  std::vector<std::vector<double>> patterns(3, std::vector<double>(m.surface.size(), 0.0));
  for (std::size_t i = 0; i < m.surface.size(); ++i) {
    patterns[m.PieceOf(i)][i] = 1;
    if (m.PieceOf(i) == 0) patterns[2][i] = m.surface[i].CentroidY() > 0 ? 1 : -1;
  }
  for (auto _ : state) {
    if (together) {
      benchmark::DoNotOptimize(SolvePlanarLifting(m, patterns));
    } else {
      for (const std::vector<double>& p : patterns) benchmark::DoNotOptimize(SolvePlanarLifting(m, p));
    }
  }
  std::size_t wakes = 0;
  for (std::size_t i = 0; i < m.diaphragm.size(); ++i) wakes += m.IsWake(i);
  state.counters["surface_quads"] = static_cast<double>(m.surface.size());
  state.counters["diaphragm_quads"] = static_cast<double>(m.diaphragm.size());
  state.counters["wake_quads"] = static_cast<double>(wakes);
}
BENCHMARK(BM_TandemPatterns)
    ->ArgNames({"n", "together"})
    ->Args({12, 0})
    ->Args({12, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
