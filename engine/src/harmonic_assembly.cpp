#include "hypan/engine/harmonic_assembly.h"

#include <algorithm>
#include <cmath>

#include "hypan/engine/influence_assembly.h"
#include "influence_common.h"

namespace hypan::engine {

using influence::At;
using influence::kInv2Pi;
using influence::Mirror;
using kernels::Point3;

HarmonicInfluence AssembleHarmonicInfluence(const Panels& p, std::span<const char> active, double mach,
                                            LinearBoundaryCondition bc, double k_per_length,
                                            const kernels::HarmonicKernelOptions& kernel, DodMethod method) {
  if (!(k_per_length >= 0) || !std::isfinite(k_per_length))
    throw InputError("k", fmt::format("the reduced frequency must be finite and >= 0 (got {})", k_per_length));
  const influence::PanelGeometry g = influence::Prepare(p, active, mach, bc);
  InfluencePattern pat = BuildInfluencePattern(p, active, mach, method);
  const std::size_t n = p.count;
  const double b2 = mach * mach - 1;
  const double lambda = k_per_length * mach * mach / b2, mu = k_per_length * mach / b2;

  HarmonicInfluence out;
  out.n = n;
  out.offsets = std::move(pat.rows.offsets);
  out.cols = std::move(pat.rows.cols);
  const std::size_t nnz = out.cols.size();
  out.normalwash.assign(nnz, Complex{});
  out.tangent1.assign(nnz, Complex{});
  out.tangent2.assign(nnz, Complex{});
  out.potential.assign(nnz, Complex{});

  std::size_t evaluations = 0, triangles = 0;
#pragma omp parallel for schedule(dynamic, 16) reduction(+ : evaluations, triangles)
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t begin = out.offsets[i], end = out.offsets[i + 1];
    if (!active[i]) {
      out.normalwash[begin] = 1.0;  // passive row: sigma_i = 0
      continue;
    }
    const Point3 x = At(p.centroid, i);
    const auto& r = g.receivers[i];
    std::span<const int> cols(out.cols.data() + begin, end - begin);
    // Adds panel j's (or its mirror image's) influence at x to slot k.
    auto add = [&](std::size_t k, std::size_t j, bool mirror) {
      const auto& v = g.vertices[j];
      const Point3 at = mirror ? Mirror(x) : x;
      const bool self = !mirror && j == i;
      const kernels::HarmonicSourceIntegral h =
          kernels::HarmonicSourceGradient(g.frames[j], v[0], v[1], v[2], at, self, mu, kernel);
      const double ys = mirror ? -1.0 : 1.0;
      const Complex phase = std::polar(1.0, -lambda * (x.x - p.centroid[0][j])) * (-kInv2Pi);
      const Complex vx = phase * Complex(h.grad.x, -lambda * h.psi), vy = phase * (ys * h.grad.y),
                    vz = phase * h.grad.z;
      out.normalwash[begin + k] += r[0].x() * vx + r[0].y() * vy + r[0].z() * vz;
      out.tangent1[begin + k] += r[1].x() * vx + r[1].y() * vy + r[1].z() * vz;
      out.tangent2[begin + k] += r[2].x() * vx + r[2].y() * vy + r[2].z() * vz;
      out.potential[begin + k] += phase * h.psi;
      ++evaluations;
      triangles += static_cast<std::size_t>(h.triangles);
    };
    for (const DodResult* d : {&pat.direct, &pat.mirrored}) {
      const bool mirror = d == &pat.mirrored;
      if (mirror && !p.mirror_y) continue;
      std::size_t k = 0;
      for (int j : d->Of(i)) {
        if (!active[j]) continue;
        while (cols[k] != j) ++k;  // cols is a superset of cone ∩ active, both ascending
        if (!mirror && j == static_cast<int>(i)) continue;  // the self term below
        add(k, static_cast<std::size_t>(j), mirror);
      }
    }
    const auto self = static_cast<std::size_t>(std::lower_bound(cols.begin(), cols.end(), static_cast<int>(i)) -
                                               cols.begin());
    add(self, i, false);
  }
  out.evaluations = evaluations;
  out.triangles = triangles;
  return out;
}

SparseRows RealEquivalent(const HarmonicInfluence& h) {
  SparseRows a;
  a.n = 2 * h.n;
  a.cols.reserve(4 * h.cols.size());
  a.values.reserve(4 * h.cols.size());
  for (std::size_t i = 0; i < h.n; ++i) {
    const std::size_t begin = h.offsets[i], end = h.offsets[i + 1];
    for (int part = 0; part < 2; ++part) {  // row 2i: Re of the equation, row 2i + 1: Im
      for (std::size_t e = begin; e < end; ++e) {
        const Complex c = h.normalwash[e];
        const int j = h.cols[e];
        a.cols.push_back(2 * j);
        a.values.push_back(part == 0 ? c.real() : c.imag());
        a.cols.push_back(2 * j + 1);
        a.values.push_back(part == 0 ? -c.imag() : c.real());
      }
      a.offsets.push_back(a.cols.size());
    }
  }
  return a;
}

}  // namespace hypan::engine
