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

HarmonicRates HarmonicRatesOf(double mach, double k_per_length, double time_mach) {
  const double b2 = mach * mach - 1;
  const double m = time_mach > 0 ? time_mach : mach;
  if (!(m * m >= b2))
    throw InputError("time_mach", fmt::format("the time terms' Mach number {} is below the wave operator's {}", m, mach));
  return {k_per_length * m * m / b2, k_per_length * m * std::sqrt(m * m - b2) / b2};
}

HarmonicInfluence AssembleHarmonicInfluence(const Panels& p, std::span<const char> active, double mach,
                                            LinearBoundaryCondition bc, double k_per_length,
                                            const kernels::HarmonicKernelOptions& kernel, DodMethod method,
                                            double time_mach, std::span<const double> panel_mach, bool receiver_mach) {
  if (!(k_per_length >= 0) || !std::isfinite(k_per_length))
    throw InputError("k", fmt::format("the reduced frequency must be finite and >= 0 (got {})", k_per_length));
  const influence::PanelGeometry g = influence::Prepare(p, active, mach, bc, panel_mach);
  receiver_mach = receiver_mach && !panel_mach.empty();
  if (receiver_mach) {  // the harmonic kernel has no superinclined form: every source subinclined at every M_i
    double largest = 0, admissible = INFINITY;
    for (std::size_t i = 0; i < p.count; ++i)
      if (active[i]) {
        largest = std::max(largest, panel_mach[i]);
        admissible = std::min(admissible, 1.0 / std::max(std::abs(p.normal[0][i]), 1e-300));
      }
    if (!(largest < admissible))
      throw SuperinclinedError(fmt::format("receiver Mach numbers up to {} make panels superinclined (admissible below "
                                           "M = {:.4f}); the harmonic kernel has no superinclined form: use "
                                           "influence_mach = \"source\"",
                                           largest, admissible),
                               admissible);
  }
  InfluencePattern pat = BuildInfluencePattern(p, active, mach, method);
  const std::size_t n = p.count;
  std::vector<HarmonicRates> rates(n);  // per panel (per source; per control point with receiver_mach)
  for (std::size_t j = 0; j < n; ++j)
    rates[j] = HarmonicRatesOf(panel_mach.empty() ? mach : panel_mach[j], k_per_length, time_mach);

  HarmonicInfluence out;
  SparseRowsT<Complex>& A = out.normalwash;
  A.n = n;
  A.offsets = std::move(pat.rows.offsets);
  A.cols = std::move(pat.rows.cols);
  const std::size_t nnz = A.cols.size();
  A.values.assign(nnz, Complex{});
  out.tangent1.assign(nnz, Complex{});
  out.tangent2.assign(nnz, Complex{});
  out.potential.assign(nnz, Complex{});

  std::size_t evaluations = 0, triangles = 0;
#pragma omp parallel for schedule(dynamic, 16) reduction(+ : evaluations, triangles)
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t begin = A.offsets[i], end = A.offsets[i + 1];
    if (!active[i]) {
      A.values[begin] = 1.0;  // passive row: sigma_i = 0
      continue;
    }
    const Point3 x = At(p.centroid, i);
    const auto& r = g.receivers[i];
    std::span<const int> cols(A.cols.data() + begin, end - begin);
    // Receiver Mach numbers: every source seen through the wave operator at M_i, in a frame built
    // for it (subinclined: checked above).
    const double b_i = receiver_mach ? std::sqrt(panel_mach[i] * panel_mach[i] - 1) : 0;
    auto frame_of = [&](std::size_t j) {
      if (!receiver_mach || j == i) return g.frames[j];
      const auto& v = g.vertices[j];
      const kernels::SupersonicPanelFrame f = kernels::MakeSupersonicPanelFrame(v[0], v[1], v[2], b_i);
      return f.status == kernels::PanelInclination::kSubinclined ? f : g.frames[j];
    };
    // Adds panel j's (or its mirror image's) influence at x to slot k.
    auto add = [&](std::size_t k, std::size_t j, bool mirror) {
      const auto& v = g.vertices[j];
      const Point3 at = mirror ? Mirror(x) : x;
      const bool self = !mirror && j == i;
      const HarmonicRates& rate = rates[receiver_mach ? i : j];
      const double lambda = rate.lambda;
      const kernels::HarmonicSourceIntegral h =
          kernels::HarmonicSourceGradient(frame_of(j), v[0], v[1], v[2], at, self, rate.mu, kernel);
      const double ys = mirror ? -1.0 : 1.0;
      const Complex phase = std::polar(1.0, -lambda * (x.x - p.centroid[0][j])) * (-kInv2Pi);
      const Complex vx = phase * Complex(h.grad.x, -lambda * h.psi), vy = phase * (ys * h.grad.y),
                    vz = phase * h.grad.z;
      A.values[begin + k] += r[0].x() * vx + r[0].y() * vy + r[0].z() * vz;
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

}  // namespace hypan::engine
