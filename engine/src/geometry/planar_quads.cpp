#include "hypan/engine/geometry/planar_quads.h"

#include <algorithm>
#include <array>
#include <complex>
#include <numeric>

#include "geometry/tied_rows.h"

namespace hypan::engine {
namespace {

// The edges k of panel i (from vertex k to k + 1), longest first.
std::array<int, 3> EdgesByLength(const Panels& p, std::size_t i) {
  std::array<double, 3> length{};
  for (int k = 0; k < 3; ++k)
    length[static_cast<std::size_t>(k)] = (p.Vertex(i, (k + 1) % 3) - p.Vertex(i, k)).squaredNorm();
  std::array<int, 3> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return length[static_cast<std::size_t>(a)] > length[static_cast<std::size_t>(b)];
  });
  return order;
}

}  // namespace

PlanarQuads FindPlanarQuads(const Panels& p, std::span<const char> active, double angle_tolerance) {
  PlanarQuads q;
  const std::size_t n = p.count;
  q.partner.assign(n, -1);
  q.lead_weight.assign(n, 1.0);
  auto pairable = [&](std::size_t i, int j) {
    if (j < 0 || q.partner[i] >= 0) return false;
    const auto jj = static_cast<std::size_t>(j);
    return active[i] && active[jj] && q.partner[jj] < 0 && p.component[i] == p.component[jj] &&
           p.Normal(i).cross(p.Normal(jj)).norm() <= angle_tolerance && p.Normal(i).dot(p.Normal(jj)) > 0;
  };
  auto pair = [&](std::size_t i, std::size_t j) {
    q.partner[i] = static_cast<int>(j);
    q.partner[j] = static_cast<int>(i);
    const double total = p.area[i] + p.area[j];
    q.lead_weight[i] = p.area[i] / total;
    q.lead_weight[j] = p.area[j] / total;
    ++q.pairs;
  };
  // First the quads' diagonals: an edge that is both triangles' longest. Along a cylinder the
  // neighbours across the other edges are coplanar too, so coplanarity alone is ambiguous there.
  std::vector<int> across(n, -1);
  for (std::size_t i = 0; i < n; ++i) across[i] = p.neighbours[i][static_cast<std::size_t>(EdgesByLength(p, i)[0])];
  for (std::size_t i = 0; i < n; ++i) {
    const int j = across[i];
    if (j > static_cast<int>(i) && across[static_cast<std::size_t>(j)] == static_cast<int>(i) && pairable(i, j))
      pair(i, static_cast<std::size_t>(j));
  }
  // Then sheared quads, whose diagonal need not be the longest edge: any coplanar free neighbour,
  // longest shared edge first.
  for (std::size_t i = 0; i < n; ++i)
    for (int k : EdgesByLength(p, i)) {
      const int j = p.neighbours[i][static_cast<std::size_t>(k)];
      if (pairable(i, j)) {
        pair(i, static_cast<std::size_t>(j));
        break;
      }
    }
  return q;
}

template <class Scalar>
SparseRowsT<Scalar> TieRows(const SparseRowsT<Scalar>& a, const PlanarQuads& quads) {
  if (quads.empty()) return a;
  SparseRowsT<Scalar> out;
  out.n = a.n;
  std::vector<int> rows(a.n);
  std::iota(rows.begin(), rows.end(), 0);
  const auto row_of = [&](std::size_t r) { return std::pair{a.ColsOf(r), a.ValuesOf(r)}; };
  AppendTiedRows<Scalar>(quads, a.n, rows, row_of, out.cols, out.values, out.offsets);
  return out;
}

template SparseRowsT<double> TieRows(const SparseRowsT<double>&, const PlanarQuads&);
template SparseRowsT<std::complex<double>> TieRows(const SparseRowsT<std::complex<double>>&, const PlanarQuads&);

}  // namespace hypan::engine
