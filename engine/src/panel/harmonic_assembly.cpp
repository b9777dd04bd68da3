#include "hypan/engine/panel/harmonic_assembly.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "hypan/kernels/supersonic_influence_batch.h"
#include "influence_common.h"
#include "panel/influence_assembly.h"

namespace hypan::engine {

using influence::At;
using influence::kInv2Pi;
using influence::Mirror;
using kernels::Point3;

HarmonicRates HarmonicRatesOf(double mach, double k_per_length, double time_mach) {
  const double b2 = mach * mach - 1;
  const double m = time_mach > 0 ? time_mach : mach;
  if (!(m * m >= b2))
    throw InputError("time_mach",
                     fmt::format("the time terms' Mach number {} is below the wave operator's {}", m, mach));
  return {k_per_length * m * m / b2, k_per_length * m * std::sqrt(m * m - b2) / b2};
}

HarmonicInfluence AssembleHarmonicInfluence(const Panels& p, std::span<const char> active, double mach,
                                            LinearBoundaryCondition bc, double k_per_length,
                                            const kernels::HarmonicKernelOptions& kernel, DodMethod method,
                                            double time_mach, std::span<const double> panel_mach, bool receiver_mach,
                                            std::span<const char> receiver_rows) {
  if (!(k_per_length >= 0) || !std::isfinite(k_per_length))
    throw InputError("k", fmt::format("the reduced frequency must be finite and >= 0 (got {})", k_per_length));
  const influence::PanelGeometry g = influence::Prepare(p, active, mach, bc, panel_mach);
  receiver_mach = receiver_mach && !panel_mach.empty();
  if (!receiver_rows.empty() && receiver_rows.size() != p.count)
    throw InputError("receiver_rows", fmt::format("{} flags for {} panels", receiver_rows.size(), p.count));
  // Row i sees its sources at its own Mach number (receiver) or at theirs (source).
  const auto receiver_row = [&](std::size_t i) { return receiver_mach && (receiver_rows.empty() || receiver_rows[i]); };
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
  // Uninitialised (large_array.h): each row is zeroed by the thread that fills it.
  A.values.resize(nnz);
  out.tangent1.resize(nnz);
  out.tangent2.resize(nnz);
  out.potential.resize(nnz);

  // Sources in SoA form for the vectorised kernel, with each source's μ (source Mach numbers; with
  // receiver Mach numbers each thread builds its own set per M_i below).
  kernels::SourcePanelSet set(std::sqrt(mach * mach - 1));
  std::vector<double> source_mu(n);
  const bool all_receiver = receiver_mach && receiver_rows.empty();
  for (std::size_t j = 0; j < n && !all_receiver; ++j) {
    set.Add(g.frames[j], g.vertices[j][0], g.vertices[j][1], g.vertices[j][2]);
    source_mu[j] = rates[j].mu;
  }

  // Receiver Mach numbers: rows in order of M_i, so that a thread rebuilds its source set only when
  // M_i changes (a curved ring's two triangles of a quad can alternate between two values).
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (receiver_mach)
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return panel_mach[a] < panel_mach[b]; });

  std::size_t evaluations = 0, triangles = 0;
#pragma omp parallel reduction(+ : evaluations, triangles)
  {
    kernels::SourceBatchScratch scratch;
    std::vector<int> list;
    std::vector<std::size_t> slot;
    std::vector<double> psi, grad, angle, cos_theta, sin_theta;
    // Receiver Mach numbers: every source in frames at the current row's M_i (subinclined there:
    // checked above). Rebuilt when M_i changes (rows of one ring share it), once per thread.
    std::optional<kernels::SourcePanelSet> row_set;
    double row_set_b = -1;
    auto receiver_set = [&](double b) -> const kernels::SourcePanelSet& {
      if (row_set && row_set_b == b) return *row_set;
      row_set.emplace(b);
      for (std::size_t j = 0; j < n; ++j) {
        const auto& v = g.vertices[j];
        const kernels::SupersonicPanelFrame f = kernels::MakeSupersonicPanelFrame(v[0], v[1], v[2], b);
        row_set->Add(f.status == kernels::PanelInclination::kSubinclined ? f : g.frames[j], v[0], v[1], v[2]);
      }
      row_set_b = b;
      return *row_set;
    };
#pragma omp for schedule(dynamic, 16)
    for (std::size_t row = 0; row < n; ++row) {
      const std::size_t i = order[row];
      const std::size_t begin = A.offsets[i], end = A.offsets[i + 1];
      for (auto* values : {&A.values, &out.tangent1, &out.tangent2, &out.potential})
        std::fill(values->begin() + static_cast<std::ptrdiff_t>(begin),
                  values->begin() + static_cast<std::ptrdiff_t>(end), Complex{});
      if (!active[i]) {
        A.values[begin] = 1.0;  // passive row: sigma_i = 0
        continue;
      }
      const Point3 x = At(p.centroid, i);
      const auto& r = g.receivers[i];
      std::span<const int> cols(A.cols.data() + begin, end - begin);
      const bool at_receiver = receiver_row(i);
      // The phase of panel j's term at x: its angle.
      auto phase_angle = [&](std::size_t j) { return -rates[at_receiver ? i : j].lambda * (x.x - p.centroid[0][j]); };
      // Adds Ψ and ∇Ψ of panel j (or of its mirror image) at x, with the phase e^{iθ} (cos θ, sin θ),
      // to slot k.
      auto add = [&](std::size_t k, std::size_t j, bool mirror, double h_psi, const Point3& h_grad, double cos_theta,
                     double sin_theta) {
        const double ys = mirror ? -1.0 : 1.0;
        const double lambda = rates[at_receiver ? i : j].lambda;
        const Complex phase = Complex(cos_theta, sin_theta) * (-kInv2Pi);
        const Complex vx = phase * Complex(h_grad.x, -lambda * h_psi), vy = phase * (ys * h_grad.y),
                      vz = phase * h_grad.z;
        A.values[begin + k] += r[0].x() * vx + r[0].y() * vy + r[0].z() * vz;
        out.tangent1[begin + k] += r[1].x() * vx + r[1].y() * vy + r[1].z() * vz;
        out.tangent2[begin + k] += r[2].x() * vx + r[2].y() * vy + r[2].z() * vz;
        out.potential[begin + k] += phase * h_psi;
        ++evaluations;
      };
      const double b_i = at_receiver ? std::sqrt(panel_mach[i] * panel_mach[i] - 1) : 0;
      const kernels::SourcePanelSet& sources = at_receiver ? receiver_set(b_i) : set;
      for (const DodResult* d : {&pat.direct, &pat.mirrored}) {
        const bool mirror = d == &pat.mirrored;
        if (mirror && !p.mirror_y) continue;
        list.clear();
        slot.clear();
        std::size_t k = 0;
        for (int j : d->Of(i)) {
          if (!active[j]) continue;
          while (cols[k] != j) ++k;                           // cols is a superset of cone ∩ active, both ascending
          if (!mirror && j == static_cast<int>(i)) continue;  // the self term below
          list.push_back(j);
          slot.push_back(k);
        }
        psi.resize(list.size());
        grad.resize(3 * list.size());
        kernels::HarmonicSourceBatch(sources, list, mirror ? Mirror(x) : x, at_receiver ? rates[i].mu : 0,
                                     at_receiver ? nullptr : source_mu.data(), kernel, psi, grad, triangles, scratch);
        angle.resize(list.size());
        cos_theta.resize(list.size());
        sin_theta.resize(list.size());
        for (std::size_t e = 0; e < list.size(); ++e) angle[e] = phase_angle(static_cast<std::size_t>(list[e]));
        kernels::CosSinBatch(angle, cos_theta, sin_theta);
        for (std::size_t e = 0; e < list.size(); ++e)
          add(slot[e], static_cast<std::size_t>(list[e]), mirror, psi[e],
              {grad[3 * e], grad[3 * e + 1], grad[3 * e + 2]}, cos_theta[e], sin_theta[e]);
      }
      {  // the panel's own term: its outer-side limit (scalar)
        const auto self =
            static_cast<std::size_t>(std::lower_bound(cols.begin(), cols.end(), static_cast<int>(i)) - cols.begin());
        const auto& v = g.vertices[i];
        const kernels::HarmonicSourceIntegral h =
            kernels::HarmonicSourceGradient(g.frames[i], v[0], v[1], v[2], x, true, rates[i].mu, kernel);
        const double theta = phase_angle(i);
        add(self, i, false, h.psi, h.grad, std::cos(theta), std::sin(theta));
        triangles += static_cast<std::size_t>(h.triangles);
      }
    }
  }
  out.evaluations = evaluations;
  out.triangles = triangles;
  return out;
}

}  // namespace hypan::engine
