// Planar quadrilaterals: which triangles are paired, and the tied system against the reduced
// system written out densely (one unknown per quad, the quad's equations area-averaged), with its
// adjoint. engine/geometry/planar_quads.h.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "hypan/engine/geometry/bodies.h"
#include "hypan/engine/geometry/panels.h"
#include "hypan/engine/geometry/planar_quads.h"
#include "hypan/engine/panel/steady_linear.h"
#include "hypan/engine/solver/block_solver.h"
#include "support/test_bodies.h"
#include "support/test_matrices.h"

namespace hypan::engine {
namespace {

SurfaceMesh Ogive(int axial, int circumferential) {
  BodySpec s = testing_support::OgiveCylinder(3.0, 1.0, 4.0);
  s.axial_panels = axial;
  s.circumferential_panels = circumferential;
  return MakeBody(s);
}

TEST(PlanarQuads, PairsEveryQuadOfABodyOfRevolution) {
  const Panels p = MakePanels(Ogive(20, 16));
  const std::vector<char> active = ActiveFlags(p, {"base"});
  const auto n_active = static_cast<std::size_t>(std::count(active.begin(), active.end(), 1));
  const PlanarQuads q = FindPlanarQuads(p, active);
  EXPECT_EQ(q.pairs, (n_active - 16) / 2);  // all but the apex fan's 16 triangles
  std::size_t single = 0;
  for (std::size_t i = 0; i < p.count; ++i) {
    const int j = q.partner[i];
    if (j < 0) {
      single += active[i];
      continue;
    }
    const auto jj = static_cast<std::size_t>(j);
    EXPECT_EQ(q.partner[jj], static_cast<int>(i));
    EXPECT_TRUE(active[jj]);
    EXPECT_LT(p.Normal(i).cross(p.Normal(jj)).norm(), 1e-9);
    EXPECT_NEAR(q.lead_weight[i] + q.lead_weight[jj], 1.0, 1e-15);
    EXPECT_EQ(q.Lead(i), std::min(static_cast<int>(i), j));
  }
  EXPECT_EQ(single, 16u);
}

TEST(PlanarQuads, ShearedBentNoseQuadsArePairedToo) {
  const Panels p = MakePanels(MakeBody(testing_support::BentNose(7.0, 1.75, 10.0, 4.0, 40, 24)));
  const std::vector<char> active = ActiveFlags(p, {"base"});
  const auto n_active = static_cast<std::size_t>(std::count(active.begin(), active.end(), 1));
  EXPECT_EQ(FindPlanarQuads(p, active).pairs, (n_active - 24) / 2);
}

TEST(PlanarQuads, LeavesNonPlanarQuadsSingle) {
  SurfaceMesh mesh = Ogive(20, 16);
  const Panels flat = MakePanels(mesh);
  const std::vector<char> active = ActiveFlags(flat, {"base"});
  const std::size_t all = FindPlanarQuads(flat, active).pairs;
  // Push one interior vertex of the curved nose outward: its four quads are no longer planar,
  // and no other neighbour of their triangles is coplanar on the ogive.
  std::size_t k = 0;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (mesh.vertices[v].x() > 1.0 && mesh.vertices[v].x() < 2.0 && mesh.vertices[v].z() > 0.1) {
      k = v;
      break;
    }
  ASSERT_GT(k, 0u);
  mesh.vertices[k].y() *= 1.02;
  mesh.vertices[k].z() *= 1.02;
  const Panels bumped = MakePanels(mesh);
  EXPECT_EQ(FindPlanarQuads(bumped, active).pairs, all - 4);
  EXPECT_EQ(FindPlanarQuads(bumped, active, 0.1).pairs, all);  // a loose tolerance takes them back
}

// A 7 x 7 system with pairs (1, 2) and (3, 6): the tied solve equals the reduced dense system.
TEST(PlanarQuads, TiedSolveIsTheAveragedReducedSystem) {
  const std::size_t n = 7;
  SparseRows a;
  a.n = n;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j <= i; ++j) a.cols.push_back(static_cast<int>(j));  // lower triangle
    if (i == 1 || i == 3) a.cols.push_back(static_cast<int>(i + (i == 1 ? 1 : 3)));  // partner coupling
    a.offsets.push_back(a.cols.size());
  }
  a.values.assign(a.cols.size(), 0.0);
  ASSERT_EQ(testing_support::FillDiagonallyDominant(a, 11), n);
  PlanarQuads q;
  q.partner = {-1, 2, 1, 6, -1, -1, 3};
  q.lead_weight = {1, 0.3, 0.7, 0.6, 1, 1, 0.4};
  q.pairs = 2;

  BlockTriangularSolver solver;
  solver.Factor(TieRows(a, q));
  Eigen::MatrixXd rhs(n, 2);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 2; ++c) rhs(static_cast<Eigen::Index>(i), c) = testing_support::HashValue(i, 100 + c, 5);
  Eigen::MatrixXd tied = rhs;
  TieRightHandSides(tied, q);
  const Eigen::MatrixXd sigma = solver.Solve(tied);

  // Reduced unknowns {0, (1,2), (3,6), 4, 5}: P maps them to the 7 strengths, R averages rows.
  const Eigen::MatrixXd A = ToDense(a);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(n, 5), R = Eigen::MatrixXd::Zero(5, n);
  const int unknown[7] = {0, 1, 1, 2, 3, 4, 2};
  for (std::size_t i = 0; i < n; ++i) {
    P(static_cast<Eigen::Index>(i), unknown[i]) = 1;
    R(unknown[i], static_cast<Eigen::Index>(i)) = q.lead_weight[i];
  }
  const Eigen::MatrixXd reduced = (R * A * P).partialPivLu().solve(R * rhs);
  EXPECT_LT((sigma - P * reduced).norm(), 1e-12 * reduced.norm());

  // Adjoint: for a functional y·σ, the untied sensitivities u give u·rhs = y·σ.
  Eigen::MatrixXd y(n, 1);
  for (std::size_t i = 0; i < n; ++i) y(static_cast<Eigen::Index>(i), 0) = testing_support::HashValue(i, 7, 9);
  Eigen::MatrixXd u = solver.SolveTransposed(y);
  UntieAdjoint(u, q);
  for (int c = 0; c < 2; ++c) EXPECT_NEAR(u.col(0).dot(rhs.col(c)), y.col(0).dot(sigma.col(c)), 1e-12);
}

// The tied rows entry by entry against the definition written out densely, on a pattern of a few
// thousand rows (the rows are tied in parallel) with pairs of adjacent triangles (their leads keep
// a row's columns ascending) and of scattered ones (they do not).
TEST(PlanarQuads, TiedRowsAreTheWeightedSumsByLeadColumn) {
  const std::size_t n = 3000;
  SparseRows a;
  a.n = n;
  for (std::size_t i = 0; i < n; ++i) {
    // Banded: most rows see no scattered pair.
    for (std::size_t j = i > 400 ? i - 400 : 0; j < std::min(n, i + 50); ++j)
      if (j == i || testing_support::HashValue(i, j, 3) > 0.2) a.cols.push_back(static_cast<int>(j));
    a.offsets.push_back(a.cols.size());
  }
  a.values.resize(a.cols.size());
  for (std::size_t e = 0; e < a.cols.size(); ++e) a.values[e] = testing_support::HashValue(e, 1, 2);
  PlanarQuads q;
  q.partner.assign(n, -1);
  q.lead_weight.assign(n, 1.0);
  const auto pair = [&](int i, int j, double w) {
    q.partner[static_cast<std::size_t>(i)] = j;
    q.partner[static_cast<std::size_t>(j)] = i;
    q.lead_weight[static_cast<std::size_t>(i)] = w;
    q.lead_weight[static_cast<std::size_t>(j)] = 1 - w;
    ++q.pairs;
  };
  for (int i = 0; i + 1 < 2000; i += 2) pair(i, i + 1, 0.25 + 0.5 * testing_support::HashValue(i, 0, 4));
  for (int i = 2000; i < 2500; ++i) pair(i, i + 500, 0.4);
  const SparseRows t = TieRows(a, q);
  ASSERT_EQ(t.offsets.size(), n + 1);
  const Eigen::MatrixXd A = ToDense(a);
  for (std::size_t i = 0; i < n; ++i) {
    const int j = q.partner[i];
    std::vector<int> cols;
    std::vector<double> values;
    if (j >= 0 && j < static_cast<int>(i)) {
      cols = {j, static_cast<int>(i)};
      values = {-1.0, 1.0};
    } else {
      Eigen::RowVectorXd row = q.lead_weight[i] * A.row(static_cast<Eigen::Index>(i));
      if (j >= 0) row += q.lead_weight[static_cast<std::size_t>(j)] * A.row(j);
      Eigen::RowVectorXd merged = Eigen::RowVectorXd::Zero(static_cast<Eigen::Index>(n));
      std::vector<char> present(n, 0);
      for (std::size_t r : {i, static_cast<std::size_t>(j >= 0 ? j : static_cast<int>(i))})
        for (const int c : a.ColsOf(r)) present[static_cast<std::size_t>(q.Lead(static_cast<std::size_t>(c)))] = 1;
      for (std::size_t c = 0; c < n; ++c) merged(q.Lead(c)) += row(static_cast<Eigen::Index>(c));
      for (std::size_t c = 0; c < n; ++c)
        if (present[c]) {
          cols.push_back(static_cast<int>(c));
          values.push_back(merged(static_cast<Eigen::Index>(c)));
        }
    }
    const auto tc = t.ColsOf(i);
    const auto tv = t.ValuesOf(i);
    ASSERT_EQ(std::vector<int>(tc.begin(), tc.end()), cols) << "row " << i;
    for (std::size_t e = 0; e < cols.size(); ++e) EXPECT_NEAR(tv[e], values[e], 1e-14) << "row " << i;
  }
}

TEST(PlanarQuads, NoPairsLeaveTheSystemAlone) {
  SparseRows a;
  a.n = 2;
  a.cols = {0, 0, 1};
  a.offsets = {0, 1, 3};
  a.values = {2.0, 0.5, 3.0};
  const PlanarQuads none;
  const SparseRows t = TieRows(a, none);
  EXPECT_EQ(std::vector<int>(t.cols.begin(), t.cols.end()), std::vector<int>(a.cols.begin(), a.cols.end()));
  EXPECT_EQ(std::vector<double>(t.values.begin(), t.values.end()), std::vector<double>(a.values.begin(), a.values.end()));
}

}  // namespace
}  // namespace hypan::engine
