#include "hypan/engine/panel/steady_linear.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "geometry/tied_rows.h"
#include "hypan/engine/core/errors.h"
#include "hypan/engine/hypersonic/blunt_faces.h"
#include "panel/influence_assembly.h"

namespace hypan::engine {
namespace {

// Below this 1 - M^2 n_x^2 a panel counts as Mach-inclined: its local map is singular.
constexpr double kMinInclinationMargin = 1e-8;

// Pattern entries per chunk of the streamed solve: three value arrays and the tied copy, about
// 64 MB; large enough that a chunk's rows keep both threads busy.
constexpr std::size_t kStreamedChunkEntries = std::size_t{1} << 21;

// The streamed basis solve's chunk: it assembles each untied row once (the row itself, or a tie's
// lead with its partner), ties the chunk's rows for the solver and, once they are solved, gives the
// untied rows' tangential influence sums.
class StreamedChunk {
 public:
  StreamedChunk(const SteadyInfluenceRows& influence, const PlanarQuads& quads)
      : influence_(influence), quads_(quads), at_(influence.pattern().n, 0) {}

  // The chunk's tied rows; returns the kernel calls made.
  std::size_t Fill(BlockTriangularSolver::RowChunk& chunk) {
    const SparseRows& pattern = influence_.pattern();
    untied_.clear();
    starts_.clear();
    std::size_t entries = 0;
    const auto take = [&](int r) {
      untied_.push_back(r);
      starts_.push_back(entries);
      at_[static_cast<std::size_t>(r)] = entries;
      entries += pattern.ColsOf(static_cast<std::size_t>(r)).size();
    };
    for (const int r : chunk.rows) {
      if (quads_.Lead(static_cast<std::size_t>(r)) != r) continue;  // a tie row: its lead's chunk has it
      take(r);
      if (!quads_.empty() && quads_.partner[static_cast<std::size_t>(r)] >= 0)
        take(quads_.partner[static_cast<std::size_t>(r)]);
    }
    normalwash_.resize(entries);
    tangent1_.resize(entries);
    tangent2_.resize(entries);
    const std::size_t evaluations =
        influence_.Assemble(untied_, starts_, normalwash_.data(), tangent1_.data(), tangent2_.data());
    const auto row_of = [&](std::size_t r) {
      const auto cols = pattern.ColsOf(r);
      return std::pair{cols, std::span<const double>(normalwash_.data() + at_[r], cols.size())};
    };
    AppendTiedRows<double>(quads_, pattern.n, chunk.rows, row_of, chunk.cols, chunk.values, chunk.offsets);
    return evaluations;
  }

  std::span<const int> untied() const { return untied_; }

  // Σ_j t1_ij σ_j and Σ_j t2_ij σ_j of untied row i of this chunk for the four basis problems,
  // from x (row j: σ_j; a tie's partner has its lead's strength, which is solved by now).
  std::pair<Eigen::Vector4d, Eigen::Vector4d> TangentialSums(std::size_t i,
                                                             const BlockTriangularSolver::RowMatrix& x) const {
    const auto cols = influence_.pattern().ColsOf(i);
    const std::size_t base = at_[i];
    Eigen::Vector4d s1 = Eigen::Vector4d::Zero(), s2 = Eigen::Vector4d::Zero();
    for (std::size_t e = 0; e < cols.size(); ++e) {
      const auto sj = x.row(quads_.Lead(static_cast<std::size_t>(cols[e])));
      for (int c = 0; c < 4; ++c) {
        s1[c] += tangent1_[base + e] * sj(c);
        s2[c] += tangent2_[base + e] * sj(c);
      }
    }
    return {s1, s2};
  }

 private:
  const SteadyInfluenceRows& influence_;
  const PlanarQuads& quads_;
  std::vector<int> untied_;
  std::vector<std::size_t> starts_, at_;  // by untied row: its first entry in the chunk's arrays
  LargeVector<double> normalwash_, tangent1_, tangent2_;
};

}  // namespace

std::vector<char> ActiveFlags(const Panels& p, const std::vector<std::string>& passive) {
  std::vector<char> active(p.count, 1);
  for (std::size_t i = 0; i < p.count; ++i) {
    const std::string& name = p.component_names.at(static_cast<std::size_t>(p.component[i]));
    if (std::find(passive.begin(), passive.end(), name) != passive.end()) active[i] = 0;
  }
  return active;
}

std::vector<char> ActiveFlags(const Panels& p, const SteadyLinearOptions& options) {
  std::vector<char> active = ActiveFlags(p, options.passive_components);
  if (!options.newtonian.empty())
    for (std::size_t i = 0; i < p.count; ++i)
      if (options.newtonian[i]) active[i] = 0;
  return active;
}

double AdmissibleMach(const Panels& p, std::span<const char> active) {
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.count; ++i)
    if (active[i] && p.normal[0][i] != 0) m = std::min(m, 1.0 / std::abs(p.normal[0][i]));
  return m;
}

SteadyLinearModel::SteadyLinearModel(const Panels& panels, double mach, const SteadyLinearOptions& options)
    : panels_(&panels), mach_(mach), options_(options) {
  ValidateOptions();
  CheckSubinclined();
  if (options_.memory_limit_bytes > 0)
    CheckInfluenceMemory(EstimateInfluencePairs(*panels_, active_, dod_mach_, options_.dod), kSteadyBytesPerPair,
                         options_.memory_limit_bytes, "steady model");
  SolveBasisProblems();
  PrepareCorrection();
}

void SteadyLinearModel::ValidateOptions() {
  const Panels& p = *panels_;
  const SteadyLinearOptions& options = options_;
  const std::size_t n = p.count;
  if (!std::isfinite(mach_) || mach_ <= 1)
    throw InputError("mach", fmt::format("the linear supersonic method needs M > 1 (got {})", mach_));
  if (!(options.gamma > 1)) throw InputError("gamma", "gamma must be > 1");
  {
    const DiagonalCorrection& c = options.correction;
    if (!c.empty() && (c.cp0.size() != n || c.incidence.size() != n || (!c.rate.empty() && c.rate.size() != n) ||
                       (!c.replaces_thickness.empty() && c.replaces_thickness.size() != n)))
      throw InputError("correction",
                       fmt::format("a diagonal correction for {} panels on {} panels", c.incidence.size(), n));
  }
  if (!options.newtonian.empty() && options.newtonian.size() != p.count)
    throw InputError("newtonian", fmt::format("{} blunt-face flags for {} panels", options.newtonian.size(), p.count));
  if (!options.newtonian.empty() && !(options.newtonian_cp_max > 0 && std::isfinite(options.newtonian_cp_max)))
    throw InputError("newtonian", "blunt-face panels need a stagnation pressure coefficient > 0");
  active_ = ActiveFlags(p, options);
  stats_.newtonian_panels = static_cast<std::size_t>(std::count(options.newtonian.begin(), options.newtonian.end(), 1));
  stats_.panels = n;
  stats_.active_panels = static_cast<std::size_t>(std::count(active_.begin(), active_.end(), 1));
  if (stats_.active_panels == 0 && stats_.newtonian_panels == 0)
    throw InputError("mesh", "no panel carries singularities (all are passive)");
}

bool SuperinclinedAt(double n_x, double mach) { return 1 - mach * mach * n_x * n_x <= kMinInclinationMargin; }

void SteadyLinearModel::MarkShadowPanels() {
  const Panels& p = *panels_;
  const std::size_t n = p.count;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!active_[i] || !(p.normal[0][i] > 0) || !SuperinclinedAt(p.normal[0][i], PanelMach(i))) continue;
    if (options_.newtonian.empty()) options_.newtonian.assign(n, 0);
    options_.newtonian[i] = 1;
    active_[i] = 0;
    ++count;
  }
  if (count == 0) return;
  if (!(options_.newtonian_cp_max > 0 && std::isfinite(options_.newtonian_cp_max)))
    throw InputError("newtonian", "Newtonian shadow panels need a stagnation pressure coefficient > 0");
  stats_.shadow_panels = count;
  stats_.newtonian_panels += count;
  stats_.active_panels -= count;
}

void SteadyLinearModel::CheckSubinclined() {
  const Panels& p = *panels_;
  const SteadyLinearOptions& options = options_;
  const std::size_t n = p.count;
  // Superinclination: report the steepest active panel and where the geometry becomes admissible.
  if (!options.panel_mach.empty() && options.panel_mach.size() != n)
    throw InputError("panel_mach", fmt::format("{} Mach numbers for {} panels", options.panel_mach.size(), n));
  if (options.newtonian_shadow) MarkShadowPanels();
  dod_mach_ = mach_;  // the widest cone of the sources: the domain of dependence
  for (std::size_t i = 0; i < options.panel_mach.size(); ++i)
    if (active_[i]) {
      if (!(options.panel_mach[i] > 1) || !std::isfinite(options.panel_mach[i]))
        throw InputError("panel_mach", fmt::format("panel {}: Mach number {} is not > 1", i, options.panel_mach[i]));
      dod_mach_ = std::min(dod_mach_, options.panel_mach[i]);
    }
  std::size_t bad = 0, worst = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (!active_[i]) continue;
    if (SuperinclinedAt(p.normal[0][i], PanelMach(i))) {
      ++bad;
      if (worst == n || std::abs(p.normal[0][i]) > std::abs(p.normal[0][worst])) worst = i;
    }
  }
  if (bad) {
    const Eigen::Vector3d c = p.Centroid(worst);
    const double admissible = AdmissibleMach(p, active_);
    // What a user can do about it depends on which way the panel faces.
    const std::string hint =
        p.normal[0][worst] > 0
            ? "; it faces downstream: a base must be the component 'base' (an STL solid named base, or the "
              "rear-facing end of a closed mesh), and blunt_faces = \"modified-newtonian\" (the default) takes "
              "such a panel as Newtonian shadow"
        : options.newtonian.empty() ? "; the unified model (the default) and blunt_faces = \"modified-newtonian\" "
                                      "(the default) admit it"
                                    : "; the unified model (the default) admits it";
    throw SuperinclinedError(
        fmt::format("{} of {} panels are superinclined or Mach-inclined at M = {} (their normal makes "
                    "less than the Mach angle with the plane normal to the stream); the steepest is "
                    "panel {} of component '{}' at ({:.4g}, {:.4g}, {:.4g}), n_x = {:.4f}; the linear "
                    "model admits this geometry only below M = {:.4f}{}",
                    bad, stats_.active_panels, mach_, worst, p.component_names[p.component[worst]], c.x(), c.y(), c.z(),
                    p.normal[0][worst], admissible, hint),
        admissible);
  }
}

void SteadyLinearModel::SolveBasisProblems() {
  const Panels& p = *panels_;
  const SteadyLinearOptions& options = options_;
  const std::size_t n = p.count;
  const SteadyInfluenceRows influence(p, active_, dod_mach_, options.boundary_condition, options.dod,
                                      options.panel_mach, options.receiver_mach, options.receiver_rows);
  stats_.nonzeros = influence.pattern().Nonzeros();
  if (options.planar_quads) quads_ = FindPlanarQuads(p, active_);
  stats_.quad_pairs = quads_.pairs;
  BlockTriangularSolver solver;
  if (quads_.empty())
    solver.AnalyzeOrder(influence.pattern());
  else
    solver.AnalyzeOrder(TiedPatternGraph{influence.pattern(), quads_});  // the tied pattern, never stored

  // Tangency w·(∇φ + a) = -n_x for a = V_inf/U - x̂: four basis right-hand sides (thickness,
  // then unit a along x, y, z).
  const auto N = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(N, 4);
  std::vector<Eigen::Vector3d> w(n, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    if (!active_[i]) continue;
    const auto r = static_cast<Eigen::Index>(i);
    w[i] = TangencyVector(options.boundary_condition, p.Normal(i), PanelMach(i));
    rhs(r, 0) = -p.normal[0][i];
    rhs(r, 1) = -w[i].x();
    rhs(r, 2) = -w[i].y();
    rhs(r, 3) = -w[i].z();
  }
  Eigen::MatrixXd tied = rhs;  // rhs itself stays each control point's own normal component
  TieRightHandSides(tied, quads_);
  for (int k = 0; k < 4; ++k) velocity_[k].assign(n, Eigen::Vector3d::Zero());

  // The solve streams: a chunk of blocks' rows is assembled, tied, solved and its velocities
  // taken, then dropped, so memory grows with the pattern (4 bytes a pair, 5 on a half body), not
  // with the values. Velocity at a control point: tangential components from the influence sums,
  // the w component from the boundary condition; solve [w; t1; t2] ∇φ = [...].
  StreamedChunk chunk_state(influence, quads_);
  const auto fill = [&](BlockTriangularSolver::RowChunk& chunk) { stats_.evaluations += chunk_state.Fill(chunk); };
  const auto solved = [&](std::span<const int>, const BlockTriangularSolver::RowMatrix& x) {
    const std::span<const int> rows = chunk_state.untied();
#pragma omp parallel for schedule(dynamic, 64)
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const auto i = static_cast<std::size_t>(rows[k]);
      if (!active_[i]) continue;
      Eigen::Matrix3d a;
      a.row(0) = w[i].transpose();
      a.row(1) << p.tangent1[0][i], p.tangent1[1][i], p.tangent1[2][i];
      a.row(2) << p.tangent2[0][i], p.tangent2[1][i], p.tangent2[2][i];
      const Eigen::Matrix3d inv = a.inverse();
      const auto [s1, s2] = chunk_state.TangentialSums(i, x);
      for (int c = 0; c < 4; ++c)
        velocity_[c][i] = inv * Eigen::Vector3d(rhs(static_cast<Eigen::Index>(i), c), s1[c], s2[c]);
    }
  };
  const Eigen::MatrixXd sigma = solver.SolveStreamed(tied, kStreamedChunkEntries, fill, solved);
  stats_.blocks = solver.statistics();
  for (int k = 0; k < 4; ++k) sigma_[k] = sigma.col(k);
}

void SteadyLinearModel::PrepareCorrection() {
  const Panels& p = *panels_;
  const SteadyLinearOptions& options = options_;
  const std::size_t n = p.count;
  // The correction's zero-incidence term, once: where it replaces the thickness pressure, less the
  // chain's own Cp of the thickness solution (DiagonalCorrection).
  const DiagonalCorrection& c = options.correction;
  if (!c.empty()) {
    steady_cp0_ = c.cp0;
    for (std::size_t i = 0; i < n; ++i)
      if (active_[i] && !c.replaces_thickness.empty() && c.replaces_thickness[i]) {
        const Eigen::Vector3d& v0 = velocity_[0][i];
        steady_cp0_[i] -=
            kernels::PressureCoefficientGradient(options.pressure, v0.x(), v0.y(), v0.z(), PanelMach(i), options.gamma)
                .value.cp;
      }
  }
}

SteadySurfaceFlow SteadyLinearModel::Solve(double alpha, double beta) const {
  if (!std::isfinite(alpha) || !std::isfinite(beta)) throw InputError("alpha", "flow angles must be finite");
  if (panels_->mirror_y && beta != 0)
    throw InputError("beta", "a half body (mirrored across y = 0) needs a symmetric flow: beta = 0");
  return SolveDirection(FlowDirectionOf(alpha, beta), alpha, beta);
}

SteadySurfaceFlow SteadyLinearModel::SolveDirection(const FlowDirection& d, double alpha, double beta) const {
  const Panels& p = *panels_;
  if (!d.v.allFinite() || !d.dv_alpha.allFinite() || !d.dv_beta.allFinite())
    throw InputError("alpha", "flow directions must be finite");
  if (p.mirror_y && std::abs(d.v.y()) > 1e-12)
    throw InputError("beta", "a half body (mirrored across y = 0) needs a symmetric flow: beta = 0");
  // a = V_inf/U - x̂ and its derivatives.
  const Eigen::Vector3d a = d.v - Eigen::Vector3d::UnitX();
  const Eigen::Vector3d& a_alpha = d.dv_alpha;
  const Eigen::Vector3d& a_beta = d.dv_beta;

  SteadySurfaceFlow f;
  f.alpha = alpha;
  f.beta = beta;
  const std::size_t n = p.count;
  f.cp.assign(n, 0.0);
  f.cp_alpha.assign(n, 0.0);
  f.cp_beta.assign(n, 0.0);
  f.perturbation.assign(n, Eigen::Vector3d::Zero());
  f.source.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (Newtonian(i)) {  // the local blunt-face pressure; the free stream as its perturbation
      const Eigen::Vector3d nrm = p.Normal(i);
      const NewtonianPressure np = NewtonianCp(options_.newtonian_cp_max, -nrm.dot(d.v));
      f.cp[i] = np.cp;
      f.cp_alpha[i] = -np.slope * nrm.dot(d.dv_alpha);
      f.cp_beta[i] = -np.slope * nrm.dot(d.dv_beta);
      f.perturbation[i] = a;
      continue;
    }
    if (!active_[i]) continue;
    const Eigen::Vector3d v =
        velocity_[0][i] + a.x() * velocity_[1][i] + a.y() * velocity_[2][i] + a.z() * velocity_[3][i] + a;
    auto rate = [&](const Eigen::Vector3d& da) {
      return Eigen::Vector3d(da.x() * velocity_[1][i] + da.y() * velocity_[2][i] + da.z() * velocity_[3][i] + da);
    };
    const kernels::PressureGradient g =
        kernels::PressureCoefficientGradient(options_.pressure, v.x(), v.y(), v.z(), PanelMach(i), options_.gamma);
    const Eigen::Vector3d dcp{g.d_u, g.d_v, g.d_w};
    f.cp[i] = g.value.cp;
    f.cp_alpha[i] = dcp.dot(rate(a_alpha));
    f.cp_beta[i] = dcp.dot(rate(a_beta));
    f.perturbation[i] = v;
    const auto r = static_cast<Eigen::Index>(i);
    f.source[i] = sigma_[0][r] + a.x() * sigma_[1][r] + a.y() * sigma_[2][r] + a.z() * sigma_[3][r];
    bool vacuum = g.value.vacuum_limited;
    const DiagonalCorrection& c = options_.correction;
    if (!c.empty()) {
      const Eigen::Vector3d nrm = p.Normal(i);
      f.cp[i] += steady_cp0_[i] - c.incidence[i] * nrm.dot(a);
      f.cp_alpha[i] -= c.incidence[i] * nrm.dot(a_alpha);
      f.cp_beta[i] -= c.incidence[i] * nrm.dot(a_beta);
    }
    if (c.vacuum_mach > 0 && !(f.cp[i] > kernels::VacuumCp(c.vacuum_mach, options_.gamma))) {
      f.cp[i] = kernels::VacuumCp(c.vacuum_mach, options_.gamma);
      f.cp_alpha[i] = f.cp_beta[i] = 0;
      vacuum = true;
    }
    f.vacuum_panels += vacuum;
  }
  return f;
}

}  // namespace hypan::engine
