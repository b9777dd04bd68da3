// Supersonic influence kernels: the scalar H1/hH3 of a triangle on a point, per evaluation, and
// the source-velocity kernel ∇H1 batched (SIMD) against scalar on real domain-of-dependence lists.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "hypan/engine/bodies.h"
#include "hypan/engine/domain_of_dependence.h"
#include "hypan/engine/panels.h"
#include "hypan/kernels/supersonic_influence.h"
#include "hypan/kernels/supersonic_influence_batch.h"
#include "support/test_bodies.h"

namespace {

using hypan::kernels::Point3;

void BM_SupersonicInfluenceScalar(benchmark::State& state) {
  const double mach = static_cast<double>(state.range(0)), B = std::sqrt(mach * mach - 1);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  struct Case {
    Point3 a, b, c, p;
  };
  std::vector<Case> cases(1024);
  for (auto& k : cases) {
    // Panels near the plane z = 0 (subinclined), receiving points downstream of them.
    k.a = {u(rng), u(rng), 0.05 * u(rng)};
    k.b = {k.a.x + 0.3 + 0.2 * u(rng), k.a.y + 0.2 * u(rng), 0.05 * u(rng)};
    k.c = {k.a.x + 0.1 * u(rng), k.a.y + 0.3 + 0.1 * u(rng), 0.05 * u(rng)};
    k.p = {k.a.x + 1.0 + 0.5 * u(rng), k.a.y + 0.5 * u(rng) / B, 0.2 * u(rng) / B};
  }
  std::size_t i = 0;
  double sum = 0;
  for (auto _ : state) {
    const Case& k = cases[i++ & 1023];
    sum += hypan::kernels::SupersonicTriangleInfluence(k.a, k.b, k.c, k.p, B).H1;
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SupersonicInfluenceScalar)->Arg(2)->Arg(6);

}  // namespace

// Velocity influence ∇H1 of the panels of an ogive-cylinder on the rear control points (their
// real domain-of-dependence lists), vectorised batch (simd:1) against the scalar kernel per pair
// (simd:0), in the same run: items/s are kernel evaluations.
void BM_SourceGradientBatch(benchmark::State& state) {
  using namespace hypan::engine;
  const bool simd = state.range(0) != 0;
  const double mach = static_cast<double>(state.range(1)), B = std::sqrt(mach * mach - 1);
  BodySpec s = hypan::testing_support::OgiveCylinder(3.0, 1.0, 7.0);
  s.axial_panels = 63;
  s.circumferential_panels = 32;
  s.closed_base = false;
  const Panels p = MakePanels(MakeBody(s));
  hypan::kernels::SourcePanelSet set(B);
  for (std::size_t j = 0; j < p.count; ++j) {
    const Point3 a{p.v0[0][j], p.v0[1][j], p.v0[2][j]}, b{p.v1[0][j], p.v1[1][j], p.v1[2][j]},
        c{p.v2[0][j], p.v2[1][j], p.v2[2][j]};
    set.Add(hypan::kernels::MakeSupersonicPanelFrame(a, b, c, B), a, b, c);
  }
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = p.count - 64; i < p.count; ++i) points.push_back(p.Centroid(i));
  const DodResult dod = DomainOfDependence(p, FreeStream{mach, 0, 0}).Query(points);
  std::vector<std::vector<int>> lists(points.size());
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int j : dod.Of(i))
      if (j != static_cast<int>(p.count - 64 + i)) lists[i].push_back(j);
    pairs += lists[i].size();
  }
  hypan::kernels::SourceBatchScratch scratch;
  std::vector<double> grad(3 * p.count);
  std::size_t fallback = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point3 x{points[i].x(), points[i].y(), points[i].z()};
      if (simd)
        fallback += hypan::kernels::SourceGradientBatch(set, lists[i], x, grad, scratch);
      else
        hypan::kernels::SourceGradientBatchScalar(set, lists[i], x, grad);
      benchmark::DoNotOptimize(grad.data());
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * pairs));
  if (simd) state.counters["scalar_fraction"] = static_cast<double>(fallback) / (state.iterations() * pairs);
}
BENCHMARK(BM_SourceGradientBatch)->ArgNames({"simd", "mach"})->ArgsProduct({{0, 1}, {2, 3}})->Unit(benchmark::kMillisecond);
