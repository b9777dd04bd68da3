#pragma once
// Batched, vectorised evaluation of the source-velocity influence ∇_P H1 (supersonic_influence.h)
// of many panels on one point — the inner loop of the steady assembly.
//
// A pair whose three vertices lie strictly inside P's upstream Mach cone (then the whole
// triangle does: the cone is convex) needs no clipping, and its edge integrals reduce to
// closed forms without case analysis: that path runs over SIMD lanes (one atan2 and one log1p
// per edge for F1, one atan2 per edge for hH3, selected by the edge type). Every other pair —
// clipped by the cone, vertices on a Mach line, degenerate local edges — falls back to the scalar
// SourceGradient. The two agree to ~1e-14 relative (tests/unit/supersonic_influence_batch_test.cpp).
#include <cstddef>
#include <span>
#include <vector>

#include "hypan/kernels/harmonic_influence.h"
#include "hypan/kernels/supersonic_influence.h"

namespace hypan::kernels {

// Panels in structure-of-arrays form with their supersonic frames, for gathers by index.
class SourcePanelSet {
 public:
  explicit SourcePanelSet(double B) : B_(B) {}
  // Appends a panel; its index is the number of panels added before. Only subinclined frames
  // may be evaluated.
  void Add(const SupersonicPanelFrame& frame, const Point3& a, const Point3& b, const Point3& c);
  std::size_t size() const { return frames_.size(); }
  double B() const { return B_; }

 private:
  friend std::size_t SourceGradientBatch(const SourcePanelSet&, std::span<const int>, const Point3&,
                                         std::span<double>, struct SourceBatchScratch&);
  friend void SourceGradientBatchScalar(const SourcePanelSet&, std::span<const int>, const Point3&,
                                        std::span<double>);
  friend std::size_t HarmonicSourceBatch(const SourcePanelSet&, std::span<const int>, const Point3&, double,
                                         const double*, const HarmonicKernelOptions&, std::span<double>,
                                         std::span<double>, std::size_t&, struct SourceBatchScratch&);
  friend void HarmonicSourceBatchScalar(const SourcePanelSet&, std::span<const int>, const Point3&, double,
                                        const double*, const HarmonicKernelOptions&, std::span<double>,
                                        std::span<double>);
  friend struct SourcePanelArrays;  // the kernels' raw view of the arrays below
  double B_;
  std::vector<SupersonicPanelFrame> frames_;
  std::vector<Point3> a_, b_, c_;
  // SoA copies: vertices, G e1, G e2, n, J, B/sqrt(q).
  std::vector<double> ax_, ay_, az_, bx_, by_, bz_, cx_, cy_, cz_;
  std::vector<double> g1x_, g1y_, g1z_, g2x_, g2y_, g2z_, nx_, ny_, nz_, J_, hs_;
  // For the harmonic moments: e1, e2, each frame's B and 1/q.
  std::vector<double> e1x_, e1y_, e1z_, e2x_, e2y_, e2z_, B_of_, inv_q_;
};

// Reusable work arrays (one per thread).
struct SourceBatchScratch {
  std::vector<double> buf;
  std::vector<int> fallback;
  std::vector<double> sub;     // the harmonic kernel's sub-triangles of split pairs, and their results
  std::vector<int> sub_index;  // their sources, and which pair's sub-triangles run where
};

// ∇_P H1 of panels idx[k] at p into grad[3k .. 3k+2] (x, y, z). P must not lie on any of the
// panels (the assembly evaluates a panel's own control point with the scalar one-sided limit).
// Returns the number of pairs that took the scalar path.
std::size_t SourceGradientBatch(const SourcePanelSet& set, std::span<const int> idx, const Point3& p,
                                std::span<double> grad, SourceBatchScratch& scratch);

// The same with the scalar SourceGradient for every pair: the reference, and the benchmark's
// baseline.
void SourceGradientBatchScalar(const SourcePanelSet& set, std::span<const int> idx, const Point3& p,
                               std::span<double> grad);

// The harmonic kernel (harmonic_influence.h: Ψ and ∇Ψ) of panels idx[k] at p into psi[k] and
// grad[3k .. 3k+2], with μ = mu_of_source[idx[k]] (or `mu` where that is null). Vectorised where
// the steady batch is and one triangle suffices (no subdivision by `options`, |μ²s_c| < 1/2 for
// the series of C, no near-sonic edge |b| < 1e-2 for ∫R ds); every other pair takes the scalar
// HarmonicSourceGradient. P must not lie on any of the panels. Adds the sub-triangles integrated
// to `triangles`; returns the number of pairs that took the scalar path.
std::size_t HarmonicSourceBatch(const SourcePanelSet& set, std::span<const int> idx, const Point3& p, double mu,
                                const double* mu_of_source, const HarmonicKernelOptions& options, std::span<double> psi,
                                std::span<double> grad, std::size_t& triangles, SourceBatchScratch& scratch);

// The same with the scalar HarmonicSourceGradient for every pair: the reference.
void HarmonicSourceBatchScalar(const SourcePanelSet& set, std::span<const int> idx, const Point3& p, double mu,
                               const double* mu_of_source, const HarmonicKernelOptions& options, std::span<double> psi,
                               std::span<double> grad);

// cos and sin of angle[k] into c[k] and s[k], over SIMD lanes (libmvec: within 4 ulp): the
// harmonic assembly's phase factors, one per pair. c and s hold at least angle.size() elements.
void CosSinBatch(std::span<const double> angle, std::span<double> c, std::span<double> s);

}  // namespace hypan::kernels
