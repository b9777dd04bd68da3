#pragma once
// Planar quadrilateral panels: the two triangles of a planar quad carry one source strength
// (docs/steady-linear.md, "Planar quadrilaterals").
//
// Why: with independent constant strengths, the jump of strength across a quad's diagonal
// radiates along the Mach wedge of that edge. A diagonal of slope near the Mach angle (which a
// stretched axial spacing always passes through somewhere) puts the downstream control points
// on a near-singular edge term, and the solution behind it is spoiled: on the CKEM
// ogive-cylinder at M 3.9 (48 panels round) a uniform afterbody spacing with sonic diagonals
// gives CN 9 % and Cm 63 % below the spacings on either side (docs/steady-linear.md). With one strength per quad the
// diagonal's terms cancel exactly and only the quad's own edges (along and across the stream)
// remain.
//
// The tied system keeps the triangle unknowns: for each pair (a, b), a < b, row a holds the
// area-weighted mean of the two triangles' equations (collocation averaged over the quad) and
// row b the tie σ_b - σ_a = 0; in every row the partner's column is merged into the lead's
// (exact, since σ_a = σ_b), so row a does not depend on b and the diagonal blocks stay small.
// Velocities and pressures are still evaluated at each triangle's own centroid.
#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "hypan/engine/geometry/panels.h"
#include "hypan/engine/solver/block_solver.h"

namespace hypan::engine {

struct PlanarQuads {
  std::vector<int> partner;         // panel i's other triangle, or -1
  std::vector<double> lead_weight;  // area fraction of panel i in its pair (1 when unpaired)
  std::size_t pairs = 0;
  bool empty() const { return pairs == 0; }
  // The pair's lead (the smaller index), or i itself.
  int Lead(std::size_t i) const {
    const int j = partner.empty() ? -1 : partner[i];
    return j >= 0 && j < static_cast<int>(i) ? j : static_cast<int>(i);
  }
};

// Pairs each active triangle with its neighbour across its longest edge when that edge is the
// neighbour's longest too (the quad's diagonal), both are active, of one component, and their
// normals agree within `angle_tolerance` [rad] (the quad is planar). Fan and isolated triangles
// stay single; so does every triangle of a curved mesh whose quads are not planar.
PlanarQuads FindPlanarQuads(const Panels& panels, std::span<const char> active, double angle_tolerance = 1e-9);

// The tied matrix of `a` (n x n, any pattern containing each diagonal). Empty ties: a copy.
template <class Scalar>
SparseRowsT<Scalar> TieRows(const SparseRowsT<Scalar>& a, const PlanarQuads& quads);

// The tied pattern of `a` as a graph for BlockTriangularSolver::AnalyzeOrder, never stored: a
// lead's row holds both triangles' columns mapped to their leads (repeats left in), a tie row its
// lead and itself, any other row its columns mapped to their leads.
struct TiedPatternGraph {
  const SparseRows& a;
  const PlanarQuads& quads;
  std::size_t n = a.n;

  std::size_t Degree(int v) const {
    const int j = Partner(v);
    if (j >= 0 && j < v) return 2;
    return Length(v) + (j >= 0 ? Length(j) : 0);
  }
  int Edge(int v, std::size_t k) const {
    const int j = Partner(v);
    if (j >= 0 && j < v) return k == 0 ? j : v;
    const std::size_t own = Length(v);
    const int c = k < own ? a.cols[a.offsets[v] + k] : a.cols[a.offsets[j] + (k - own)];
    return quads.Lead(static_cast<std::size_t>(c));
  }

 private:
  int Partner(int v) const { return quads.partner.empty() ? -1 : quads.partner[v]; }
  std::size_t Length(int v) const { return a.offsets[v + 1] - a.offsets[v]; }
};

// The tied matrix one row at a time, from untied rows that `row_of(r)` returns as (columns,
// values), columns ascending: TieRows, and the steady model's streamed solve, which holds only a
// chunk's rows (both through AppendTiedRows, engine/src/geometry/tied_rows.h). One per thread:
// it keeps a dense accumulator.
template <class Scalar>
class RowTie {
 public:
  RowTie(const PlanarQuads& quads, std::size_t n) : quads_(quads), acc_(n, Scalar(0)), seen_(n, 0) {}

  // The number of entries of tied row i.
  template <class RowOf>
  std::size_t Length(std::size_t i, RowOf&& row_of) {
    if (IsTie(i)) return 2;
    const int j = quads_.partner.empty() ? -1 : quads_.partner[i];
    touched_.clear();
    Gather<false>(row_of(i), 1.0);
    if (j >= 0) Gather<false>(row_of(static_cast<std::size_t>(j)), 1.0);
    for (int c : touched_) seen_[static_cast<std::size_t>(c)] = 0;
    return touched_.size();
  }

  // Writes tied row i's Length(i, row_of) entries to cols and values.
  template <class RowOf>
  void Write(std::size_t i, RowOf&& row_of, int* cols, Scalar* values) {
    if (IsTie(i)) {  // the tie σ_i - σ_j = 0
      cols[0] = quads_.partner[i];
      cols[1] = static_cast<int>(i);
      values[0] = Scalar(-1);
      values[1] = Scalar(1);
      return;
    }
    Collect(i, row_of);
    for (std::size_t e = 0; e < touched_.size(); ++e) {
      const auto c = static_cast<std::size_t>(touched_[e]);
      cols[e] = touched_[e];
      values[e] = acc_[c];
      Clear(c);
    }
  }

 private:
  bool IsTie(std::size_t i) const {
    const int j = quads_.partner.empty() ? -1 : quads_.partner[i];
    return j >= 0 && j < static_cast<int>(i);
  }
  // Row i's entries, and its partner's, summed by lead column into acc_ (weighted by area), and
  // the lead columns touched, ascending, in touched_. The leads of an ascending row are ascending
  // wherever each quad's triangles are numbered next to each other (meshes from MakePanels), so
  // the two rows' runs are merged, and sorted only where they are not.
  template <class RowOf>
  void Collect(std::size_t i, RowOf& row_of) {
    const int j = quads_.partner.empty() ? -1 : quads_.partner[i];
    touched_.clear();
    Gather(row_of(i), j < 0 ? 1.0 : quads_.lead_weight[i]);
    const auto own = static_cast<std::ptrdiff_t>(touched_.size());
    if (j >= 0) Gather(row_of(static_cast<std::size_t>(j)), quads_.lead_weight[static_cast<std::size_t>(j)]);
    const auto mid = touched_.begin() + own;
    if (std::is_sorted(touched_.begin(), mid) && std::is_sorted(mid, touched_.end())) {
      if (mid == touched_.end()) return;
      merged_.resize(touched_.size());
      std::merge(touched_.begin(), mid, mid, touched_.end(), merged_.begin());
      touched_.swap(merged_);
    } else {
      std::sort(touched_.begin(), touched_.end());
    }
  }
  // A dense accumulator by (lead) column and the columns a row touched: merging needs no sort of
  // the entries, only of the touched columns.
  template <bool kValues = true, class Row>
  void Gather(const Row& row, double w) {
    const auto& [cols, vals] = row;
    for (std::size_t e = 0; e < cols.size(); ++e) {
      const auto c = static_cast<std::size_t>(quads_.Lead(static_cast<std::size_t>(cols[e])));
      if (!seen_[c]) {
        seen_[c] = 1;
        touched_.push_back(static_cast<int>(c));
      }
      if constexpr (kValues) acc_[c] += w * vals[e];
    }
  }
  void Clear(std::size_t c) {
    acc_[c] = Scalar(0);
    seen_[c] = 0;
  }

  const PlanarQuads& quads_;
  std::vector<Scalar> acc_;
  std::vector<char> seen_;
  std::vector<int> touched_, merged_;
};

// Right-hand sides of the tied system, in place: row a gets the pair's area-weighted mean, row b 0.
template <class Matrix>
void TieRightHandSides(Matrix& rhs, const PlanarQuads& quads) {
  if (quads.empty()) return;
  for (std::size_t i = 0; i < quads.partner.size(); ++i) {
    const int j = quads.partner[i];
    if (j <= static_cast<int>(i)) continue;  // unpaired, or handled from the lead
    const auto a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(j);
    rhs.row(a) = quads.lead_weight[i] * rhs.row(a) + quads.lead_weight[static_cast<std::size_t>(j)] * rhs.row(b);
    rhs.row(b).setZero();
  }
}

// Adjoint of the tie: given z with Tᵀ z = y for the tied matrix T, returns in place the
// sensitivities to the untied right-hand sides (Rᵀ z, R the mean/zero map of TieRightHandSides).
template <class Matrix>
void UntieAdjoint(Matrix& z, const PlanarQuads& quads) {
  if (quads.empty()) return;
  for (std::size_t i = 0; i < quads.partner.size(); ++i) {
    const int j = quads.partner[i];
    if (j <= static_cast<int>(i)) continue;
    const auto a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(j);
    z.row(b) = quads.lead_weight[static_cast<std::size_t>(j)] * z.row(a);
    z.row(a) *= quads.lead_weight[i];
  }
}

}  // namespace hypan::engine
