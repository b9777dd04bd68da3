// The vectorised source-gradient batch equals the scalar kernel (itself checked against the
// quadrature-verified H1) pair by pair, on fully-inside, clipped, outside and near-sonic pairs:
// to 1e-12 relative to the size of the terms that ∇H1 sums (where they cancel, both carry the
// same absolute round-off).
#include "hypan/kernels/supersonic_influence_batch.h"

#include "hypan/kernels/harmonic_influence.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace hypan::kernels {
namespace {

struct Case {
  SourcePanelSet set;
  std::vector<int> idx;
  std::vector<double> term_scale;  // size of the terms summed into ∇H1: round-off is relative to it
  std::vector<double> potential_scale;  // the same for H1
  std::vector<SupersonicPanelFrame> frames;
  std::vector<std::array<Point3, 3>> triangles;
};

// J (Σ|F1_i| (|Ge1| + |Ge2|) + |hH3| B/√q): the terms of ∇H1 before they cancel.
double TermScale(const SupersonicPanelFrame& f, const Point3& a, const Point3& b, const Point3& c, const Point3& p) {
  const LocalPosition loc = ToLocal(f, a, b, c, p);
  const LocalTriangleIntegrals li = IntegrateLocalTriangle(loc.v, loc.h);
  const double B2 = f.B * f.B;
  const double g1 = std::hypot(f.e1.x, B2 * f.e1.y, B2 * f.e1.z), g2 = std::hypot(f.e2.x, B2 * f.e2.y, B2 * f.e2.z);
  double s = std::abs(li.hH3) * f.B / std::sqrt(f.q);
  for (double F : li.F1) s += std::abs(F) * (g1 + g2);
  return f.J * s;
}

// J (Σ|a_i F1_i| + |h hH3|): the terms of H1 (and so of Ψ) before they cancel.
double PotentialScale(const SupersonicPanelFrame& f, const Point3& a, const Point3& b, const Point3& c,
                      const Point3& p) {
  const LocalPosition loc = ToLocal(f, a, b, c, p);
  const LocalTriangleIntegrals li = IntegrateLocalTriangle(loc.v, loc.h, true);
  double s = std::abs(loc.h * li.hH3);
  for (int i = 0; i < 3; ++i) s += std::abs(li.a[i] * li.F1[i]);
  return f.J * s;
}

// Random subinclined triangles upstream of P = (0, 0, 0) at distances that put some fully in
// its cone, some across its Mach cone and some outside; with `straddle`, triangles about P itself,
// whose vertices also lie downstream (in the downstream nappe, where R² > 0 outside the DoD), as
// a mesh's neighbours of a control point do.
Case RandomCase(double M, unsigned seed, int n, bool near_sonic_edges, bool straddle = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  const double B = std::sqrt(M * M - 1);
  Case c{SourcePanelSet(B), {}, {}, {}, {}, {}};
  while (static_cast<int>(c.set.size()) < n) {
    const Point3 o = straddle ? Point3{0.3 * U(rng), 0.3 * U(rng) / B, 0.3 * U(rng) / B}
                              : Point3{-3 - 2 * U(rng), 1.2 * U(rng) / B * 3, 1.2 * U(rng) / B * 3};
    Point3 a{o.x + 0.3 * U(rng), o.y + 0.3 * U(rng), o.z + 0.3 * U(rng)};
    Point3 b{o.x + 0.3 * U(rng), o.y + 0.3 * U(rng), o.z + 0.3 * U(rng)};
    Point3 d{o.x + 0.3 * U(rng), o.y + 0.3 * U(rng), o.z + 0.3 * U(rng)};
    if (near_sonic_edges) {  // edge a-b along a Mach line of the panel plane, nearly
      b = {a.x + 0.3 * B, a.y + 0.3 * (1 + 1e-9 * U(rng)), a.z};
    }
    const SupersonicPanelFrame f = MakeSupersonicPanelFrame(a, b, d, B);
    if (f.status != PanelInclination::kSubinclined) continue;
    c.idx.push_back(static_cast<int>(c.set.size()));
    c.set.Add(f, a, b, d);
    c.frames.push_back(f);
    c.triangles.push_back({a, b, d});
    c.term_scale.push_back(TermScale(f, a, b, d, {0, 0, 0}));
    c.potential_scale.push_back(PotentialScale(f, a, b, d, {0, 0, 0}));
  }
  return c;
}

// The pairs whose triangle P's Mach cone cuts: some vertices inside it, some not.
std::size_t CountClipped(const Case& c, const Point3& p) {
  std::size_t n = 0;
  for (const int j : c.idx) {
    const auto& t = c.triangles[static_cast<std::size_t>(j)];
    const LocalPosition loc = ToLocal(c.frames[static_cast<std::size_t>(j)], t[0], t[1], t[2], p);
    bool in = false, out = false;
    for (const LocalPoint2& q : loc.v) {
      const bool inside = q.xi < 0 && q.xi * q.xi - q.eta * q.eta - loc.h * loc.h > 0;
      in = in || inside;
      out = out || !inside;
    }
    n += in && out ? 1 : 0;
  }
  return n;
}

TEST(SourceGradientBatch, EqualsTheScalarKernelPairByPair) {
  std::size_t vector_pairs = 0, total = 0, scalar_generic = 0, clipped_generic = 0;
  double worst = 0;
  for (double M : {1.2, 2.0, 6.0, 20.0})
    for (int family : {0, 1, 2}) {
      const bool near_sonic = family == 1;
      Case c = RandomCase(M, 7 + static_cast<unsigned>(M), 700, near_sonic, family == 2);
      std::vector<double> simd(3 * c.idx.size()), ref(3 * c.idx.size());
      SourceBatchScratch scratch;
      const Point3 p{0, 0, 0};
      const std::size_t scalar = SourceGradientBatch(c.set, c.idx, p, simd, scratch);
      SourceGradientBatchScalar(c.set, c.idx, p, ref);
      for (std::size_t k = 0; k < c.idx.size(); ++k) {
        const double norm = c.term_scale[k];
        for (int e = 0; e < 3; ++e) {
          const double d = std::abs(simd[3 * k + e] - ref[3 * k + e]);
          worst = std::max(worst, norm > 0 ? d / norm : d);
          ASSERT_LE(d, 1e-12 * norm) << "M " << M << " pair " << k << " component " << e << ": " << simd[3 * k + e]
                                     << " vs " << ref[3 * k + e];
        }
      }
      vector_pairs += c.idx.size() - scalar;
      total += c.idx.size();
      if (!near_sonic) {
        scalar_generic += scalar;
        clipped_generic += CountClipped(c, p);
      }
    }
  RecordProperty("worst_relative_difference", std::to_string(worst));
  std::printf("%zu of %zu pairs that the cone clips (no near-sonic edges) left to the scalar kernel\n", scalar_generic,
              clipped_generic);
  // The clipped pairs have their own lane kernel: only round-off cases reach the scalar one.
  EXPECT_GT(clipped_generic, 200u);
  EXPECT_LE(scalar_generic, clipped_generic / 50);
  std::printf("worst relative difference %.3g, %zu of %zu pairs vectorised\n", worst, vector_pairs, total);
  // Both paths are exercised.
  EXPECT_GT(vector_pairs, total / 5);
  EXPECT_LT(vector_pairs, total);
}

TEST(HarmonicSourceBatch, EqualsTheScalarKernelPairByPair) {
  std::size_t vector_pairs = 0, total = 0, scalar_generic = 0, clipped_generic = 0;
  std::size_t split_generic = 0, scalar_split_generic = 0;
  double worst = 0;
  for (double M : {1.2, 2.0, 6.0, 20.0})
    for (int family : {0, 1, 2})
      for (double mu : {0.0, 0.02, 0.1, 0.25}) {
        const bool near_sonic = family == 1;
        Case c = RandomCase(M, 11 + static_cast<unsigned>(M), 500, near_sonic, family == 2);
        std::vector<double> mu_of(c.idx.size());  // per source: as the source-Mach assembly passes them
        for (std::size_t k = 0; k < mu_of.size(); ++k) mu_of[k] = mu * (0.5 + static_cast<double>(k % 7) / 6);
        for (const double* per_source :
             {static_cast<const double*>(nullptr), static_cast<const double*>(mu_of.data())}) {
          const std::size_t n = c.idx.size();
          std::vector<double> psi(n), grad(3 * n), psi_ref(n), grad_ref(3 * n);
          SourceBatchScratch scratch;
          const Point3 p{0, 0, 0};
          std::size_t triangles = 0;
          const HarmonicKernelOptions options;
          const std::size_t scalar =
              HarmonicSourceBatch(c.set, c.idx, p, mu, per_source, options, psi, grad, triangles, scratch);
          HarmonicSourceBatchScalar(c.set, c.idx, p, mu, per_source, options, psi_ref, grad_ref);
          // The same sub-triangles as the scalar kernel's, also where the lanes take a split pair.
          std::size_t ref_triangles = 0, split = 0;
          for (std::size_t k = 0; k < n; ++k) {
            const auto j = static_cast<std::size_t>(c.idx[k]);
            const auto& t = c.triangles[j];
            const int nt = HarmonicSourceGradient(c.frames[j], t[0], t[1], t[2], p, false,
                                                  per_source ? per_source[j] : mu, options)
                               .triangles;
            ref_triangles += static_cast<std::size_t>(nt);
            split += nt > 1 ? 1 : 0;
          }
          EXPECT_EQ(triangles, ref_triangles);
          if (!near_sonic) {
            split_generic += split;
            scalar_split_generic += mu > 0 ? scalar : 0;
          }
          for (std::size_t k = 0; k < n; ++k) {
            const double gnorm = c.term_scale[k] + std::abs(grad_ref[3 * k]) + std::abs(grad_ref[3 * k + 1]) +
                                 std::abs(grad_ref[3 * k + 2]);
            for (int e = 0; e < 3; ++e) {
              const double d = std::abs(grad[3 * k + e] - grad_ref[3 * k + e]);
              worst = std::max(worst, gnorm > 0 ? d / gnorm : d);
              ASSERT_LE(d, 1e-11 * gnorm) << "M " << M << " mu " << mu << " pair " << k << " component " << e << ": "
                                          << grad[3 * k + e] << " vs " << grad_ref[3 * k + e];
            }
            const double pnorm = std::abs(psi_ref[k]) + c.potential_scale[k];
            ASSERT_LE(std::abs(psi[k] - psi_ref[k]), 1e-11 * pnorm)
                << "M " << M << " mu " << mu << " pair " << k << ": " << psi[k] << " vs " << psi_ref[k];
          }
          vector_pairs += n - scalar;
          total += n;
          if (mu == 0 && !near_sonic && per_source == nullptr) {  // nothing to subdivide
            scalar_generic += scalar;
            clipped_generic += CountClipped(c, p);
          }
        }
      }
  std::printf("worst relative difference %.3g, %zu of %zu pairs vectorised\n", worst, vector_pairs, total);
  std::printf("%zu of %zu pairs that the cone clips (mu 0, no near-sonic edges) left to the scalar kernel\n",
              scalar_generic, clipped_generic);
  // The moments leave edges with |b| < 1e-2 to the scalar kernel (inside or clipped; a few per cent of
  // these random triangles): the clipped pairs themselves are vectorised.
  EXPECT_GT(clipped_generic, 200u);
  EXPECT_LE(scalar_generic, clipped_generic / 10);
  // Split pairs run their sub-triangles over the lanes: at μ > 0 without near-sonic edges, far
  // fewer pairs reach the scalar kernel than are split.
  std::printf("%zu pairs split (no near-sonic edges), %zu pairs at mu > 0 left to the scalar kernel\n", split_generic,
              scalar_split_generic);
  EXPECT_GT(split_generic, 1000u);
  EXPECT_LE(scalar_split_generic, split_generic / 4);
  // Both paths are exercised (these random triangles are large for their distance, so many need
  // subdivision at the larger μ; the assembly's pairs are mostly vectorised).
  EXPECT_GT(vector_pairs, total / 10);
  EXPECT_LT(vector_pairs, total);
}

// The harmonic assembly's phase factors over SIMD lanes against libm's, at the angles it meets
// (|λ Δx| up to a few radians) and beyond; the odd length leaves a remainder lane.
TEST(CosSinBatch, EqualsTheScalarFunctions) {
  std::vector<double> angle;
  for (int k = -1001; k <= 1001; ++k) angle.push_back(0.0123 * k + 1e-3 * std::sin(k));
  std::vector<double> c(angle.size()), s(angle.size());
  CosSinBatch(angle, c, s);
  for (std::size_t k = 0; k < angle.size(); ++k) {
    EXPECT_NEAR(c[k], std::cos(angle[k]), 4e-16) << angle[k];
    EXPECT_NEAR(s[k], std::sin(angle[k]), 4e-16) << angle[k];
  }
}

}  // namespace
}  // namespace hypan::kernels
