#pragma once
// Direct solver for the supersonic influence matrix, exploiting the Mach-cone domain of
// dependence: A_ij != 0 only if panel j lies (partly) in the upstream cone of point i, so the
// matrix is block lower-triangular once permuted. The strongly connected components of the graph
// i -> j (A_ij != 0) are the diagonal blocks; each gets a dense LU and the system is solved by
// block forward substitution. The symbolic analysis (components, their order) depends only on
// the pattern and is reused when the values change; the factorization is reused for any number
// of right-hand sides (design/method.md section 5).
#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "hypan/engine/domain_of_dependence.h"
#include "hypan/engine/large_array.h"

namespace hypan::engine {

// A square matrix in compressed rows: row i holds the entries cols/values[offsets[i] ..
// offsets[i+1]), column indices strictly ascending. Explicit zeros are structural nonzeros.
struct SparseRows {
  std::size_t n = 0;
  std::vector<std::size_t> offsets{0};
  LargeVector<int> cols;
  LargeVector<double> values;

  std::size_t Nonzeros() const { return cols.size(); }
  std::span<const int> ColsOf(std::size_t row) const {
    return {cols.data() + offsets[row], offsets[row + 1] - offsets[row]};
  }
  std::span<const double> ValuesOf(std::size_t row) const {
    return {values.data() + offsets[row], offsets[row + 1] - offsets[row]};
  }
};

// The DoD pattern of n receiving points over n panels (point i belongs to panel i), values 0.
SparseRows PatternFromDod(const DodResult& dod, std::size_t n);
// Throws InputError("matrix") unless offsets, column order and range, and sizes are consistent.
void ValidateSparseRows(const SparseRows& a);
Eigen::MatrixXd ToDense(const SparseRows& a);
// The reference: PartialPivLU of the full dense matrix.
Eigen::VectorXd SolveDense(const SparseRows& a, const Eigen::VectorXd& rhs);
Eigen::MatrixXd SolveDense(const SparseRows& a, const Eigen::MatrixXd& rhs);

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

class BlockTriangularSolver {
 public:
  // Blocks whose LU reciprocal-condition estimate falls below min_rcond are treated as singular.
  explicit BlockTriangularSolver(double min_rcond = 1e-14) : min_rcond_(min_rcond) {}

  // Symbolic analysis only: components (iterative Tarjan), their dependency order, the block
  // of every unknown and its position in it.
  void Analyze(const SparseRows& pattern);
  // Numeric factorization; analyses first unless the pattern equals the analysed one.
  // A singular diagonal block throws NumericalError naming the block and its size.
  void Factor(const SparseRows& a);

  Eigen::VectorXd Solve(const Eigen::VectorXd& rhs) const;
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& rhs) const;  // N x m, m right-hand sides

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
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  bool SamePattern(const SparseRows& a) const;
  void OrderComponents(const SparseRows& pattern);
  void IndexCouplings(const SparseRows& pattern);
  void FactorBlock(const SparseRows& a, std::size_t b);
  void GatherCouplings(const SparseRows& a);
  void SubtractCouplings(std::size_t position, RowMatrix& x) const;
  void SolveInPlace(RowMatrix& x) const;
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
  LargeVector<double> coupling_values_;  // numeric
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXd>> lu_;  // per block; unused for singletons
  std::vector<double> pivot_;                              // singleton blocks: the diagonal entry
  std::vector<double> rcond_;
  BlockStatistics stats_;
};

}  // namespace hypan::engine
