// Block-triangular solver for the supersonic influence matrix: on the real Mach-cone pattern of a
// paneled body it must agree with dense LU, its blocks must be exactly the strongly connected
// components in a forward-substitution order, and the kept analysis must survive new values.
#include "hypan/engine/solver/block_solver.h"
#include "support/test_matrices.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <iostream>
#include <numeric>
#include <random>
#include <span>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "hypan/engine/core/errors.h"
#include "hypan/engine/geometry/bodies.h"
#include "support/test_bodies.h"

namespace hypan::engine {
namespace {

constexpr double kDeg = M_PI / 180.0;

using testing_support::HashValue;

void FillValues(SparseRows& a, std::uint64_t seed) {
  const std::size_t missing = testing_support::FillDiagonallyDominant(a, seed);
  ASSERT_EQ(missing, a.n) << "row " << missing << " lacks its diagonal";
}

SparseRows BodyPattern(double mach, double alpha_deg) {
  BodySpec s = hypan::testing_support::OgiveCylinder(3, 1, 5);
  s.axial_panels = 30;
  s.circumferential_panels = 16;
  const Panels p = MakePanels(MakeBody(s));
  std::vector<Eigen::Vector3d> centroids;
  for (std::size_t i = 0; i < p.count; ++i) centroids.push_back(p.Centroid(i));
  const DomainOfDependence dod(p, FreeStream{mach, alpha_deg * kDeg, 0.0});
  return PatternFromDod(dod.Query(centroids), p.count);
}

Eigen::MatrixXd RandomRhs(std::size_t n, int m, std::uint64_t seed) {
  Eigen::MatrixXd b(static_cast<Eigen::Index>(n), m);
  for (Eigen::Index i = 0; i < b.rows(); ++i)
    for (int k = 0; k < m; ++k) b(i, k) = HashValue(static_cast<std::size_t>(i), static_cast<std::size_t>(k), seed);
  return b;
}

double RelativeError(const Eigen::MatrixXd& x, const Eigen::MatrixXd& reference) {
  return (x - reference).norm() / reference.norm();
}

// Reachability inside block b only, along A's pattern (forward) or its transpose (reverse).
std::size_t ReachableInBlock(const BlockTriangularSolver& s, const SparseRows& a, std::size_t b, bool reverse) {
  const auto members = s.Block(b);
  std::vector<std::vector<int>> adjacency(a.n);
  for (const int r : members)
    for (const int c : a.ColsOf(static_cast<std::size_t>(r)))
      if (s.BlockOf(static_cast<std::size_t>(c)) == b) adjacency[reverse ? c : r].push_back(reverse ? r : c);
  std::vector<char> seen(a.n, 0);
  std::vector<int> todo{members.front()};
  seen[members.front()] = 1;
  std::size_t count = 1;
  while (!todo.empty()) {
    const int v = todo.back();
    todo.pop_back();
    for (const int w : adjacency[v])
      if (!seen[w]) seen[w] = 1, ++count, todo.push_back(w);
  }
  return count;
}

// The blocks are the SCCs in a forward-substitution order: every entry points to the same or an
// earlier block (so the block graph is acyclic), and every block is strongly connected.
void ExpectStronglyConnectedComponentsInOrder(const BlockTriangularSolver& s, const SparseRows& a) {
  std::size_t total = 0;
  for (std::size_t b = 0; b < s.num_blocks(); ++b) {
    const auto members = s.Block(b);
    ASSERT_FALSE(members.empty());
    EXPECT_TRUE(std::is_sorted(members.begin(), members.end()));
    total += members.size();
    for (const int r : members) {
      ASSERT_EQ(s.BlockOf(static_cast<std::size_t>(r)), b);
      for (const int c : a.ColsOf(static_cast<std::size_t>(r)))
        ASSERT_LE(s.BlockOf(static_cast<std::size_t>(c)), b) << "row " << r << " column " << c;
    }
    if (members.size() > 1) {
      EXPECT_EQ(ReachableInBlock(s, a, b, false), members.size()) << "block " << b;
      EXPECT_EQ(ReachableInBlock(s, a, b, true), members.size()) << "block " << b;
    }
  }
  EXPECT_EQ(total, a.n);
}

void PrintStatistics(const std::string& label, const BlockStatistics& st) {
  std::cout << "[ blocks   ] " << label << ": N " << st.n << ", nnz " << st.nonzeros << " ("
            << 100.0 * static_cast<double>(st.nonzeros) / (static_cast<double>(st.n) * static_cast<double>(st.n))
            << " %), blocks " << st.blocks << ", singletons " << st.singleton_blocks << ", largest "
            << st.largest_block << ", sum n_b^2 " << st.sum_block_size_squared << ", min rcond " << st.min_rcond
            << "\n";
}

struct Flow {
  double mach;
  double alpha_deg;
};

class BlockSolverDod : public ::testing::TestWithParam<Flow> {};

TEST_P(BlockSolverDod, MatchesDenseLuForOneAndSevenRightHandSides) {
  const Flow f = GetParam();
  SparseRows a = BodyPattern(f.mach, f.alpha_deg);
  FillValues(a, 7);
  BlockTriangularSolver solver;
  solver.Factor(a);
  ExpectStronglyConnectedComponentsInOrder(solver, a);
  std::ostringstream label;
  label << "M " << f.mach << " alpha " << f.alpha_deg;
  PrintStatistics(label.str(), solver.statistics());
  EXPECT_GT(solver.num_blocks(), 1u);

  const Eigen::VectorXd b1 = RandomRhs(a.n, 1, 3).col(0);
  EXPECT_LT(RelativeError(solver.Solve(b1), SolveDense(a, b1)), 1e-10);
  const Eigen::MatrixXd b7 = RandomRhs(a.n, 7, 5);
  const Eigen::MatrixXd x7 = solver.Solve(b7);
  EXPECT_LT(RelativeError(x7, SolveDense(a, b7)), 1e-10);
  EXPECT_LT((ToDense(a) * x7 - b7).norm() / b7.norm(), 1e-12);  // the residual too
  // The transposed (adjoint) solve.
  const Eigen::MatrixXd dense_t = ToDense(a).transpose();
  const Eigen::MatrixXd y7 = solver.SolveTransposed(b7);
  EXPECT_LT(RelativeError(y7, Eigen::PartialPivLU<Eigen::MatrixXd>(dense_t).solve(b7)), 1e-10);
  EXPECT_LT((dense_t * y7 - b7).norm() / b7.norm(), 1e-12);
}

// The complex instantiation (the harmonic method's): a complex matrix on the same pattern,
// Solve and SolveTransposed (plain transpose, no conjugation) against dense complex LU.
TEST_P(BlockSolverDod, ComplexMatchesDenseLuBothWays) {
  const Flow f = GetParam();
  SparseRows re = BodyPattern(f.mach, f.alpha_deg), im = re;
  FillValues(re, 11);
  FillValues(im, 13);
  SparseRowsT<std::complex<double>> a;
  a.n = re.n;
  a.offsets = re.offsets;
  a.cols = re.cols;
  for (std::size_t e = 0; e < re.values.size(); ++e) a.values.push_back({re.values[e], 0.5 * im.values[e]});
  BlockTriangularSolverT<std::complex<double>> solver;
  solver.Factor(a);
  Eigen::MatrixXcd dense = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(a.n), static_cast<Eigen::Index>(a.n));
  for (std::size_t i = 0; i < a.n; ++i)
    for (std::size_t e = a.offsets[i]; e < a.offsets[i + 1]; ++e) dense(static_cast<Eigen::Index>(i), a.cols[e]) = a.values[e];
  const Eigen::MatrixXcd b = RandomRhs(a.n, 3, 5).cast<std::complex<double>>() +
                             std::complex<double>(0, 1) * RandomRhs(a.n, 3, 7).cast<std::complex<double>>();
  const Eigen::MatrixXcd x = solver.Solve(b), y = solver.SolveTransposed(b);
  EXPECT_LT((dense * x - b).norm() / b.norm(), 1e-12);
  EXPECT_LT((dense.transpose() * y - b).norm() / b.norm(), 1e-12);
  const Eigen::VectorXcd x1 = solver.Solve(Eigen::VectorXcd(b.col(0)));
  EXPECT_LT((x1 - x.col(0)).norm() / x.col(0).norm(), 1e-14);
}

INSTANTIATE_TEST_SUITE_P(BlockSolver, BlockSolverDod,
                         ::testing::Values(Flow{1.5, 0}, Flow{1.5, 10}, Flow{2, 0}, Flow{2, 10}, Flow{6, 0},
                                           Flow{6, 10}),
                         [](const auto& info) {
                           // (ostringstream: GCC 12 warns falsely (-Wrestrict) on the + chain here)
                           std::ostringstream name;
                           name << "M" << static_cast<int>(info.param.mach * 10) << "_alpha"
                                << static_cast<int>(info.param.alpha_deg);
                           return name.str();
                         });

TEST(BlockSolver, BodyAtMach2SplitsIntoManySmallBlocks) {
  SparseRows a = BodyPattern(2.0, 0.0);
  FillValues(a, 1);
  BlockTriangularSolver solver;
  solver.Factor(a);
  const BlockStatistics& st = solver.statistics();
  PrintStatistics("M 2 alpha 0 (decomposition)", st);
  ExpectStronglyConnectedComponentsInOrder(solver, a);
  EXPECT_GT(st.blocks, a.n / 20);
  EXPECT_LT(st.largest_block * 10, a.n);  // much smaller than N
  // The block LUs cost a small fraction of one dense LU.
  EXPECT_LT(st.sum_block_size_cubed, 1e-3 * std::pow(static_cast<double>(a.n), 3));
}

SparseRows FromDense(const Eigen::MatrixXd& d) {
  SparseRows a;
  a.n = static_cast<std::size_t>(d.rows());
  for (Eigen::Index i = 0; i < d.rows(); ++i) {
    for (Eigen::Index j = 0; j < d.cols(); ++j)
      if (d(i, j) != 0) a.cols.push_back(static_cast<int>(j)), a.values.push_back(d(i, j));
    a.offsets.push_back(a.cols.size());
  }
  return a;
}

TEST(BlockSolver, LowerTriangularGivesSingletonBlocks) {
  // Also under a symmetric permutation, which Tarjan must undo.
  const int n = 60;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd lower = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < i; ++j)
      if (u(rng) > 0) lower(i, j) = u(rng);
    lower(i, i) = 2 + u(rng);
  }
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  Eigen::MatrixXd shuffled(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) shuffled(perm[i], perm[j]) = lower(i, j);
  for (const Eigen::MatrixXd& d : {lower, shuffled}) {
    const SparseRows a = FromDense(d);
    BlockTriangularSolver solver;
    solver.Factor(a);
    EXPECT_EQ(solver.statistics().blocks, static_cast<std::size_t>(n));
    EXPECT_EQ(solver.statistics().largest_block, 1u);
    ExpectStronglyConnectedComponentsInOrder(solver, a);
    const Eigen::MatrixXd b = RandomRhs(n, 3, 2);
    EXPECT_LT(RelativeError(solver.Solve(b), SolveDense(a, b)), 1e-12);
  }
}

TEST(BlockSolver, DensePatternGivesOneBlock) {
  const int n = 40;
  Eigen::MatrixXd d = Eigen::MatrixXd::Random(n, n);
  d.diagonal().array() += 5.0;
  const SparseRows a = FromDense(d);
  BlockTriangularSolver solver;
  solver.Factor(a);
  EXPECT_EQ(solver.statistics().blocks, 1u);
  EXPECT_EQ(solver.statistics().largest_block, static_cast<std::size_t>(n));
  const Eigen::VectorXd b = RandomRhs(n, 1, 9).col(0);
  EXPECT_LT(RelativeError(solver.Solve(b), d.partialPivLu().solve(b)), 1e-12);
}

// Expects Factor to throw NumericalError whose message names the block and its size.
void ExpectSingularBlock(const SparseRows& a, std::size_t block, std::size_t size) {
  BlockTriangularSolver solver;
  try {
    solver.Factor(a);
    ADD_FAILURE() << "no NumericalError";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("block " + std::to_string(block) + " "), std::string::npos) << what;
    EXPECT_NE(what.find("size " + std::to_string(size)), std::string::npos) << what;
  }
  EXPECT_FALSE(solver.factored());
  EXPECT_THROW(solver.Solve(Eigen::VectorXd(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(a.n)))), NumericalError);
}

TEST(BlockSolver, SingularDiagonalBlockThrowsNamingIt) {
  SparseRows a = BodyPattern(2.0, 0.0);
  FillValues(a, 2);
  BlockTriangularSolver analysis;
  analysis.Analyze(a);
  std::size_t big = 0, single = 0;
  for (std::size_t b = 0; b < analysis.num_blocks(); ++b) {
    if (analysis.Block(b).size() > analysis.Block(big).size()) big = b;
    if (analysis.Block(b).size() == 1) single = b;
  }
  ASSERT_GT(analysis.Block(big).size(), 1u);
  ASSERT_EQ(analysis.Block(single).size(), 1u);
  // A block of several unknowns with one row zero inside the block: rank-deficient.
  SparseRows twin = a;
  const auto members = analysis.Block(big);
  for (std::size_t e = twin.offsets[members[0]]; e < twin.offsets[members[0] + 1]; ++e)
    if (analysis.BlockOf(twin.cols[e]) == big) twin.values[e] = 0;
  ExpectSingularBlock(twin, big, members.size());
  SparseRows zero_pivot = a;
  const auto s = static_cast<std::size_t>(analysis.Block(single).front());
  for (std::size_t e = zero_pivot.offsets[s]; e < zero_pivot.offsets[s + 1]; ++e)
    if (static_cast<std::size_t>(zero_pivot.cols[e]) == s) zero_pivot.values[e] = 0;
  ExpectSingularBlock(zero_pivot, single, 1);
}

TEST(BlockSolver, RefactorWithNewValuesReusesTheAnalysis) {
  SparseRows a = BodyPattern(3.0, 5.0);
  FillValues(a, 11);
  BlockTriangularSolver solver;
  solver.Factor(a);
  const std::size_t blocks = solver.num_blocks();
  const Eigen::MatrixXd b = RandomRhs(a.n, 2, 13);
  EXPECT_LT(RelativeError(solver.Solve(b), SolveDense(a, b)), 1e-10);
  FillValues(a, 12);  // same pattern, new values
  solver.Factor(a);
  EXPECT_EQ(solver.statistics().analyses, 1u);
  EXPECT_EQ(solver.num_blocks(), blocks);
  EXPECT_LT(RelativeError(solver.Solve(b), SolveDense(a, b)), 1e-10);
  SparseRows other = BodyPattern(6.0, 0.0);  // a new pattern: analysed afresh
  FillValues(other, 1);
  solver.Factor(other);
  EXPECT_EQ(solver.statistics().analyses, 2u);
  const Eigen::VectorXd b1 = RandomRhs(other.n, 1, 4).col(0);
  EXPECT_LT(RelativeError(solver.Solve(b1), SolveDense(other, b1)), 1e-10);
}

// The streamed solve (the steady model's: no matrix stored whole, each chunk of blocks filled by
// the caller, factored, solved and dropped) gives the factored solve's answer and statistics for
// any chunk size, reports every row once, in solve order, after its chunk is solved, and names a
// singular block or a row outside the analysed blocks.
TEST(BlockSolver, StreamedSolveEqualsTheFactoredOne) {
  SparseRows a = BodyPattern(3.0, 5.0);
  FillValues(a, 11);
  BlockTriangularSolver factored;
  factored.Factor(a);
  const Eigen::MatrixXd b = RandomRhs(a.n, 4, 21);
  const Eigen::MatrixXd reference = factored.Solve(b);
  SparseRows pattern = a;
  pattern.values = {};
  // The caller's fill: the rows of a stored matrix.
  const auto fill_from = [](const SparseRows& m) {
    return [&m](BlockTriangularSolver::RowChunk& c) {
      for (const int r : c.rows) {
        for (std::size_t e = m.offsets[r]; e < m.offsets[r + 1]; ++e) {
          c.cols.push_back(m.cols[e]);
          c.values.push_back(m.values[e]);
        }
        c.offsets.push_back(c.cols.size());
      }
    };
  };
  for (const std::size_t chunk_entries : {std::size_t{1}, std::size_t{700}, std::size_t{1} << 30}) {
    BlockTriangularSolver streamed;
    streamed.AnalyzeOrder(pattern);
    std::vector<int> reported;
    std::size_t chunks = 0;
    const auto solved = [&](std::span<const int> rows, const BlockTriangularSolver::RowMatrix& x) {
      ++chunks;
      for (const int r : rows) {
        EXPECT_LT((x.row(r) - reference.row(r)).norm(), 1e-12 * reference.norm()) << "row " << r;
        reported.push_back(r);
      }
    };
    const Eigen::MatrixXd x = streamed.SolveStreamed(b, chunk_entries, fill_from(a), solved);
    EXPECT_LT(RelativeError(x, reference), 1e-13) << chunk_entries;
    EXPECT_EQ(streamed.statistics().blocks, factored.statistics().blocks);
    EXPECT_EQ(streamed.statistics().nonzeros, factored.statistics().nonzeros);
    EXPECT_DOUBLE_EQ(streamed.statistics().min_rcond, factored.statistics().min_rcond);
    EXPECT_EQ(reported.size(), a.n);
    std::vector<int> members;
    for (std::size_t blk = 0; blk < factored.num_blocks(); ++blk)
      for (const int r : factored.Block(blk)) members.push_back(r);
    EXPECT_EQ(reported, members);  // solve order
    EXPECT_EQ(chunks == factored.num_blocks(), chunk_entries == 1) << chunks;
    EXPECT_EQ(chunks == 1, chunk_entries == std::size_t{1} << 30) << chunks;
  }

  // A singular block is named as Factor names it.
  BlockTriangularSolver analysis;
  analysis.Analyze(a);
  std::size_t big = 0;
  for (std::size_t blk = 0; blk < analysis.num_blocks(); ++blk)
    if (analysis.Block(blk).size() > analysis.Block(big).size()) big = blk;
  ASSERT_GT(analysis.Block(big).size(), 1u);
  SparseRows twin = a;
  const int first = analysis.Block(big)[0];
  for (std::size_t e = twin.offsets[first]; e < twin.offsets[first + 1]; ++e)
    if (analysis.BlockOf(twin.cols[e]) == big) twin.values[e] = 0;
  const auto ignore = [](std::span<const int>, const BlockTriangularSolver::RowMatrix&) {};
  BlockTriangularSolver streamed;
  streamed.AnalyzeOrder(pattern);
  try {
    streamed.SolveStreamed(b, 1000, fill_from(twin), ignore);
    ADD_FAILURE() << "no NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("block " + std::to_string(big) + " "), std::string::npos) << e.what();
  }
  // A row that reaches a later block is not the analysed pattern's.
  const auto wrong = [&](BlockTriangularSolver::RowChunk& c) {
    for ([[maybe_unused]] const int r : c.rows) {  // one entry per row
      c.cols.push_back(static_cast<int>(streamed.Block(streamed.num_blocks() - 1).front()));
      c.values.push_back(1.0);
      c.offsets.push_back(c.cols.size());
    }
  };
  EXPECT_THROW(streamed.SolveStreamed(b, 1000, wrong, ignore), NumericalError);
  EXPECT_THROW(BlockTriangularSolver().SolveStreamed(b, 1000, fill_from(a), ignore), NumericalError);  // no analysis
}

TEST(BlockSolver, RejectsMalformedInput) {
  SparseRows a;
  a.n = 2;
  a.offsets = {0, 2, 3};
  a.cols = {1, 0, 1};  // row 0 not ascending
  a.values = {1, 2, 3};
  BlockTriangularSolver solver;
  EXPECT_THROW(solver.Factor(a), InputError);
  a.cols = {0, 1, 2};  // column out of range
  EXPECT_THROW(solver.Factor(a), InputError);
  a.cols = {0, 1, 1};
  a.values = {2, 1, 3};
  solver.Factor(a);
  EXPECT_THROW(solver.Solve(Eigen::VectorXd(Eigen::VectorXd::Zero(3))), InputError);
  EXPECT_NEAR(solver.Solve(Eigen::VectorXd(Eigen::Vector2d(4, 3)))(0), 1.5, 1e-15);  // x1 = 1, x0 = (4 - 1) / 2
}

}  // namespace
}  // namespace hypan::engine
