#pragma once
// Direct solver for the supersonic influence matrix, exploiting the Mach-cone domain of
// dependence: A_ij != 0 only if panel j lies (partly) in the upstream cone of point i, so the
// matrix is block lower-triangular once permuted. The strongly connected components of the graph
// i -> j (A_ij != 0) are the diagonal blocks; each gets a dense LU and the system is solved by
// block forward substitution. The symbolic analysis (components, their order) depends only on
// the pattern and is reused when the values change; the factorization is reused for any number
// of right-hand sides (docs/solver.md). Real (steady) and complex (harmonic) values;
// transposed solves for adjoint problems.
#include <algorithm>
#include <complex>
#include <cstddef>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "hypan/engine/core/large_array.h"
#include "hypan/engine/panel/domain_of_dependence.h"

namespace hypan::engine {

// A square matrix in compressed rows: row i holds the entries cols/values[offsets[i] ..
// offsets[i+1]), column indices strictly ascending. Explicit zeros are structural nonzeros.
// Real (steady) or complex (harmonic) values.
template <class Scalar>
struct SparseRowsT {
  std::size_t n = 0;
  std::vector<std::size_t> offsets{0};
  LargeVector<int> cols;
  LargeVector<Scalar> values;

  std::size_t Nonzeros() const { return cols.size(); }
  std::span<const int> ColsOf(std::size_t row) const {
    return {cols.data() + offsets[row], offsets[row + 1] - offsets[row]};
  }
  std::span<const Scalar> ValuesOf(std::size_t row) const {
    return {values.data() + offsets[row], offsets[row + 1] - offsets[row]};
  }
};
using SparseRows = SparseRowsT<double>;

// The DoD pattern of n receiving points over n panels (point i belongs to panel i), values 0.
SparseRows PatternFromDod(const DodResult& dod, std::size_t n);
// Throws InputError("matrix") unless offsets, column order and range, and sizes are consistent
// (values empty: a pattern, which Analyze and AnalyzeOrder accept).
template <class Scalar>
void ValidateSparseRows(const SparseRowsT<Scalar>& a);
Eigen::MatrixXd ToDense(const SparseRows& a);
// The reference: PartialPivLU of the full dense matrix.
Eigen::VectorXd SolveDense(const SparseRows& a, const Eigen::VectorXd& rhs);
Eigen::MatrixXd SolveDense(const SparseRows& a, const Eigen::MatrixXd& rhs);

namespace detail {

// Tarjan's strongly connected components of the graph v -> g.Edge(v, k), k < g.Degree(v), with
// an explicit call stack (a mesh can chain 100k panels, far past any thread's stack). Components
// are numbered in completion order: Tarjan completes a component only after every component it
// reaches, so the numbering is already a dependency order for forward substitution.
template <class Graph>
std::vector<int> TarjanComponents(const Graph& g, int& count) {
  const int n = static_cast<int>(g.n);
  std::vector<int> index(g.n, -1), low(g.n, 0), comp(g.n, -1), stack;
  std::vector<std::pair<int, std::size_t>> call;  // node, next edge to follow
  int next_index = 0;
  count = 0;
  const auto visit = [&](int v) {
    index[v] = low[v] = next_index++;
    stack.push_back(v);
    call.emplace_back(v, 0);
  };
  for (int root = 0; root < n; ++root) {
    if (index[root] >= 0) continue;
    visit(root);
    while (!call.empty()) {
      // Follow v's edges up to the first unvisited node (the inner loop runs over most edges).
      const int v = call.back().first;
      const std::size_t degree = g.Degree(v);
      std::size_t k = call.back().second;
      int descend = -1;
      while (k < degree) {
        const int w = g.Edge(v, k++);
        if (index[w] < 0) {
          descend = w;
          break;
        }
        if (comp[w] < 0) low[v] = std::min(low[v], index[w]);  // visited, not yet assigned: on the stack
      }
      call.back().second = k;
      if (descend >= 0) {
        visit(descend);
        continue;
      }
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[v]);
      if (low[v] != index[v]) continue;
      int w = -1;
      do {
        w = stack.back();
        stack.pop_back();
        comp[w] = count;
      } while (w != v);
      ++count;
    }
  }
  return comp;
}

// A stored pattern as such a graph.
template <class Scalar>
struct RowsGraph {
  const SparseRowsT<Scalar>& a;
  std::size_t n = a.n;
  std::size_t Degree(int v) const { return a.offsets[v + 1] - a.offsets[v]; }
  int Edge(int v, std::size_t k) const { return a.cols[a.offsets[v] + k]; }
};

}  // namespace detail

struct BlockStatistics {
  std::size_t n = 0;
  std::size_t nonzeros = 0;
  std::size_t blocks = 0;
  std::size_t largest_block = 0;
  std::size_t singleton_blocks = 0;
  double sum_block_size_squared = 0;  // storage of the block LUs
  double sum_block_size_cubed = 0;    // ~3/2 x the flops of the block LUs
  double min_rcond = 0;               // smallest reciprocal-condition estimate over the blocks
  std::size_t worst_block = 0;        // the block with min_rcond
  std::size_t analyses = 0;           // symbolic analyses performed by this solver so far
};

template <class Scalar>
class BlockTriangularSolverT {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  // Blocks whose LU reciprocal-condition estimate falls below min_rcond are treated as singular.
  explicit BlockTriangularSolverT(double min_rcond = 1e-14) : min_rcond_(min_rcond) {}

  // Symbolic analysis only: components (iterative Tarjan), their dependency order, the block
  // of every unknown and its position in it.
  void Analyze(const SparseRowsT<Scalar>& pattern);
  // Numeric factorization; analyses first unless the pattern equals the analysed one.
  // A singular diagonal block throws NumericalError naming the block and its size.
  void Factor(const SparseRowsT<Scalar>& a);

  // The symbolic analysis without the index of the couplings or a copy of the pattern, for
  // SolveStreamed, whose matrix is never stored whole.
  void AnalyzeOrder(const SparseRowsT<Scalar>& pattern);
  // The same for a pattern given as a graph, which need not be stored (the steady model's tied
  // pattern): g.n rows, row v's columns g.Edge(v, k) for k < g.Degree(v), in any order, repeats
  // allowed, each in [0, n). SolveStreamed's chunks then count Degree(v) entries for row v.
  template <class Graph>
  void AnalyzeOrder(const Graph& g) {
    factored_ = false;
    pattern_cols_ = {};  // SamePattern fails: a later Factor analyses afresh
    run_cols_ = {};
    run_begin_ = {};
    pattern_offsets_.assign(1, 0);
    for (std::size_t v = 0; v < g.n; ++v)
      pattern_offsets_.push_back(pattern_offsets_.back() + g.Degree(static_cast<int>(v)));
    int count = 0;
    std::vector<int> comp = detail::TarjanComponents(g, count);
    OrderComponents(std::move(comp), count);
    UpdateStatistics();
    ++stats_.analyses;
  }

  // A run of consecutive blocks' rows, in solve order, for the caller to fill: rows[k]'s entries
  // are cols/values[offsets[k] .. offsets[k + 1]), the analysed pattern's row (ascending).
  struct RowChunk {
    std::span<const int> rows;
    std::vector<std::size_t> offsets;
    LargeVector<int> cols;
    LargeVector<Scalar> values;
  };
  using RowMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // Solves A X = rhs in one forward sweep after AnalyzeOrder, factoring each diagonal block as it
  // comes and keeping none: blocks are taken in chunks of about `chunk_entries` entries;
  // `fill(chunk)` gives their rows, and `solved(rows, x)` follows each chunk, when x holds the
  // solution of those rows and of every earlier one. Throws NumericalError for a singular block
  // (as Factor) or a filled row outside the analysed pattern's blocks.
  template <class Fill, class Solved>
  Matrix SolveStreamed(const Matrix& rhs, std::size_t chunk_entries, Fill&& fill, Solved&& solved) {
    CheckAnalysed(rhs.rows());
    RowMatrix x = rhs;
    stats_.min_rcond = std::numeric_limits<double>::infinity();
    rcond_.assign(num_blocks(), 0.0);
    RowChunk chunk;
    for (std::size_t b0 = 0, b1 = 0; b0 < num_blocks(); b0 = b1) {
      for (std::size_t entries = 0; b1 < num_blocks() && (b1 == b0 || entries < chunk_entries); ++b1)
        for (const int r : Block(b1)) entries += pattern_offsets_[r + 1] - pattern_offsets_[r];
      const std::size_t first = block_offsets_[b0];
      chunk.rows = {members_.data() + first, block_offsets_[b1] - first};
      chunk.offsets.assign(1, 0);
      chunk.cols.clear();
      chunk.values.clear();
      fill(chunk);
      CheckChunk(chunk);
      for (std::size_t b = b0; b < b1; ++b) SolveBlockStreamed(b, chunk, first, x);
      solved(chunk.rows, static_cast<const RowMatrix&>(x));
    }
    return x;
  }

  Vector Solve(const Vector& rhs) const;
  Matrix Solve(const Matrix& rhs) const;  // N x m, m right-hand sides
  // Solves Aᵀ x = rhs (the plain transpose, also for complex A): the blocks in reverse order,
  // each coupling scattered upstream (adjoint problems: one solve per output functional).
  Matrix SolveTransposed(const Matrix& rhs) const;

  bool factored() const { return factored_; }
  const BlockStatistics& statistics() const { return stats_; }
  // Blocks in solve order: block b depends only on blocks 0 .. b.
  std::size_t num_blocks() const { return block_offsets_.size() - 1; }
  std::span<const int> Block(std::size_t b) const {
    return {members_.data() + block_offsets_[b], block_offsets_[b + 1] - block_offsets_[b]};
  }
  std::size_t BlockOf(std::size_t unknown) const { return static_cast<std::size_t>(block_of_[unknown]); }
  std::span<const double> block_rcond() const { return rcond_; }

 private:
  bool SamePattern(const SparseRowsT<Scalar>& a) const;
  void OrderComponents(std::vector<int> components, int count);
  void IndexCouplings(const SparseRowsT<Scalar>& pattern);
  void FactorBlock(const SparseRowsT<Scalar>& a, std::size_t b);
  void GatherCouplings(const SparseRowsT<Scalar>& a);
  void SubtractCouplings(std::size_t position, RowMatrix& x) const;
  void SolveInPlace(RowMatrix& x) const;
  void SolveTransposedInPlace(RowMatrix& x) const;
  void CheckRhs(Eigen::Index rows) const;
  void CheckAnalysed(Eigen::Index rows) const;
  void CheckChunk(const RowChunk& chunk) const;
  void SolveBlockStreamed(std::size_t b, const RowChunk& chunk, std::size_t first, RowMatrix& x);
  void CheckBlock(std::size_t b) const;
  void UpdateStatistics();

  double min_rcond_;
  bool factored_ = false;
  // Symbolic analysis.
  std::vector<std::size_t> pattern_offsets_;
  LargeVector<int> pattern_cols_;
  std::vector<std::size_t> block_offsets_{0};
  std::vector<int> members_;   // unknowns, grouped by block, ascending within a block
  std::vector<int> block_of_;  // unknown -> block
  std::vector<int> local_;     // unknown -> position in its block
  // Couplings to earlier blocks, row by row in members_ order, as runs of consecutive columns:
  // run k starts at column run_cols_[k] and holds coupling_values_[run_begin_[k] ..
  // run_begin_[k+1]); the row at members_[p] owns runs row_runs_[p] .. row_runs_[p+1].
  std::vector<std::size_t> row_runs_;
  LargeVector<int> run_cols_;
  LargeVector<std::size_t> run_begin_;
  LargeVector<Scalar> coupling_values_;          // numeric
  std::vector<Eigen::PartialPivLU<Matrix>> lu_;  // per block; unused for singletons
  std::vector<Scalar> pivot_;                    // singleton blocks: the diagonal entry
  std::vector<double> rcond_;
  BlockStatistics stats_;
};

using BlockTriangularSolver = BlockTriangularSolverT<double>;
extern template class BlockTriangularSolverT<double>;
extern template class BlockTriangularSolverT<std::complex<double>>;

}  // namespace hypan::engine
