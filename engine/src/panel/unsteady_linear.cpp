#include "hypan/engine/panel/unsteady_linear.h"

#include "hypan/engine/hypersonic/blunt_faces.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "hypan/engine/core/errors.h"
#include "hypan/kernels/pressure_rules.h"
#include "panel/influence_assembly.h"

namespace hypan::engine {

// With the unified model's vacuum limit at M∞ a mean panel at vacuum has no first-order pressure
// (its steady derivatives are zero too).
bool UnsteadyLinearModel::MeanAtVacuum(const SteadySurfaceFlow& mean, std::size_t i) const {
  const DiagonalCorrection& c = steady_options_.correction;
  return c.vacuum_mach > 0 && !(mean.cp[i] > kernels::VacuumCp(c.vacuum_mach, steady_options_.gamma));
}

double UnsteadyLinearModel::NewtonianSlope(const SteadySurfaceFlow& mean, std::size_t i) const {
  // The mean flow keeps the free stream V̂ - x̂ as a blunt-face panel's perturbation.
  const double s = -steady_->panels().Normal(i).dot(mean.perturbation[i] + Eigen::Vector3d::UnitX());
  return NewtonianCp(steady_options_.newtonian_cp_max, s).slope;
}

UnsteadyLinearModel::UnsteadyLinearModel(const SteadyLinearModel& steady, double k, double ref_length,
                                         const UnsteadyLinearOptions& options)
    : steady_(&steady), k_(k), ref_length_(ref_length), active_(steady.active()) {
  if (!std::isfinite(k) || k < 0) throw InputError("k", fmt::format("the reduced frequency must be >= 0 (got {})", k));
  if (!(ref_length > 0) || !std::isfinite(ref_length))
    throw InputError("reference.length", fmt::format("the reference length must be > 0 (got {})", ref_length));
  steady_options_ = steady.options();
  if (steady_options_.boundary_condition == LinearBoundaryCondition::kMassFlux)
    throw InputError("boundary_condition",
                     "the harmonic method supports exact tangency and radial velocity; the mass-flux form "
                     "would need the unsteady density term");
  const Panels& p = steady.panels();
  if (steady_options_.memory_limit_bytes > 0)  // beside the steady model, which holds its own share
    CheckInfluenceMemory(static_cast<double>(steady.statistics().nonzeros), kSteadyBytesPerPair + kHarmonicBytesPerPair,
                         steady_options_.memory_limit_bytes, "harmonic model");
  influence_ =
      AssembleHarmonicInfluence(p, active_, steady.DomainMach(), steady_options_.boundary_condition, k / ref_length,
                                options.kernel, steady_options_.dod, options.time_mach, steady_options_.panel_mach,
                                steady_options_.receiver_mach, steady_options_.receiver_rows);
  // Factored, only the pattern of the normalwash is needed from here on; with planar quads its
  // values go before the factorisation, which reads the tied copy (the peak memory).
  const auto drop_values = [&] {
    influence_.normalwash.values = {};
    influence_.normalwash.values.shrink_to_fit();
  };
  if (steady.quads().empty()) {
    solver_.Factor(influence_.normalwash);
    drop_values();
  } else {
    const SparseRowsT<Complex> tied = TieRows(influence_.normalwash, steady.quads());  // shared strengths
    drop_values();
    solver_.Factor(tied);
  }
  stats_.pairs = influence_.evaluations;
  stats_.triangles = influence_.triangles;
  stats_.blocks = solver_.statistics();

  double lambda = 0;
  for (std::size_t i = 0; i < p.count; ++i)
    if (active_[i])
      lambda = std::max(lambda, HarmonicRatesOf(steady.PanelMach(i), k / ref_length, options.time_mach).lambda);
  w_.assign(p.count, Eigen::Vector3d::Zero());
  inverse_frames_.assign(p.count, Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!active_[i]) continue;
    w_[i] = TangencyVector(steady_options_.boundary_condition, p.Normal(i), steady.PanelMach(i));
    Eigen::Matrix3d a;
    a.row(0) = w_[i].transpose();
    a.row(1) << p.tangent1[0][i], p.tangent1[1][i], p.tangent1[2][i];
    a.row(2) << p.tangent2[0][i], p.tangent2[1][i], p.tangent2[2][i];
    inverse_frames_[i] = a.inverse();
    const double x0 = p.v0[0][i], x1 = p.v1[0][i], x2 = p.v2[0][i];
    stats_.max_phase_per_panel =
        std::max(stats_.max_phase_per_panel, lambda * (std::max({x0, x1, x2}) - std::min({x0, x1, x2})));
  }
}

std::size_t UnsteadyLinearModel::AddMotion(const MotionField& m) { return AddMotions({&m, 1}); }

std::size_t UnsteadyLinearModel::AddMotions(std::span<const MotionField> motions) {
  const Panels& p = steady_->panels();
  for (const MotionField& m : motions) {
    if (m.h_hat.size() != p.count || m.dh[0].size() != p.count || m.dh[1].size() != p.count ||
        m.dh[2].size() != p.count)
      throw InputError("motion", fmt::format("motion '{}' does not match the {} panels", m.name, p.count));
    if (p.mirror_y && !m.symmetric)
      throw InputError("motion", fmt::format("motion '{}' is not symmetric about y = 0, and the mesh is a half body "
                                             "(mirrored): use the full body",
                                             m.name));
  }
  const std::size_t first = motions_.size();
  // Motions in groups of up to kGroup: one solve and one pass over the influence per group, each
  // row's sums for every column in fixed-size arrays.
  constexpr std::size_t kGroup = 4;
  for (std::size_t g0 = 0; g0 < motions.size(); g0 += kGroup) {
    const std::span<const MotionField> group = motions.subspan(g0, std::min(kGroup, motions.size() - g0));
    AddMotionGroup<kGroup>(group);
  }
  return first;
}

template <std::size_t kGroup>
void UnsteadyLinearModel::AddMotionGroup(std::span<const MotionField> group) {
  const Panels& p = steady_->panels();
  const std::size_t n = p.count, columns = 4 * group.size();
  const auto N = static_cast<Eigen::Index>(n);
  // Right-hand sides w·∇φ₁ = ik w·ĥ (basis 0) and w·D_c h (bases 1..3), four columns per motion.
  Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(N, static_cast<Eigen::Index>(columns));
  for (std::size_t q = 0; q < group.size(); ++q) {
    const MotionField& m = group[q];
    const auto c0 = static_cast<Eigen::Index>(4 * q);
    for (std::size_t i = 0; i < n; ++i) {
      if (!active_[i]) continue;
      const auto r = static_cast<Eigen::Index>(i);
      rhs(r, c0) = Complex(0, k_ * w_[i].dot(m.h_hat[i]));
      for (int c = 0; c < 3; ++c) rhs(r, c0 + c + 1) = w_[i].dot(m.dh[c][i]);
    }
  }
  Eigen::MatrixXcd tied = rhs;  // rhs itself stays each control point's own normal component
  TieRightHandSides(tied, steady_->quads());
  // Row-major: a source's strengths in every column are one contiguous run for the sums below.
  using RowMajor = Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const RowMajor sol = solver_.Solve(tied);

  std::vector<Basis> bases(group.size());
  for (Basis& b : bases)
    for (int c = 0; c < 4; ++c) {
      b.phi[c].assign(n, Complex{});
      b.grad[c].assign(n, Eigen::Vector3cd::Zero());
    }
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t i = 0; i < n; ++i) {
    if (!active_[i]) continue;
    std::array<Complex, 4 * kGroup> phi{}, s1{}, s2{};
    const SparseRowsT<Complex>& A = influence_.normalwash;
    for (std::size_t e = A.offsets[i]; e < A.offsets[i + 1]; ++e) {
      const Complex* sigma = sol.data() + static_cast<std::size_t>(A.cols[e]) * columns;
      const Complex t1 = influence_.tangent1[e], t2 = influence_.tangent2[e], ph = influence_.potential[e];
      for (std::size_t c = 0; c < columns; ++c) {
        phi[c] += ph * sigma[c];
        s1[c] += t1 * sigma[c];
        s2[c] += t2 * sigma[c];
      }
    }
    const auto r = static_cast<Eigen::Index>(i);
    const Eigen::Matrix3cd inverse = inverse_frames_[i].cast<Complex>();
    for (std::size_t q = 0; q < group.size(); ++q)
      for (std::size_t c = 0; c < 4; ++c) {
        const std::size_t col = 4 * q + c;
        bases[q].phi[c][i] = phi[col];
        bases[q].grad[c][i] = inverse * Eigen::Vector3cd(rhs(r, static_cast<Eigen::Index>(col)), s1[col], s2[col]);
      }
  }
  for (std::size_t q = 0; q < group.size(); ++q) {
    motions_.push_back(group[q]);
    bases_.push_back(std::move(bases[q]));
  }
}

void UnsteadyLinearModel::Velocity(std::size_t motion, double alpha, double beta, std::vector<Complex>& phi,
                                   std::vector<Eigen::Vector3cd>& grad) const {
  const Basis& b = bases_.at(motion);
  const Eigen::Vector3d V = FlowDirectionOf(alpha, beta).v;
  const std::size_t n = steady_->panels().count;
  phi.assign(n, Complex{});
  grad.assign(n, Eigen::Vector3cd::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    phi[i] = b.phi[0][i] + V.x() * b.phi[1][i] + V.y() * b.phi[2][i] + V.z() * b.phi[3][i];
    grad[i] = b.grad[0][i] + V.x() * b.grad[1][i] + V.y() * b.grad[2][i] + V.z() * b.grad[3][i];
  }
}

UnsteadySurfaceFlow UnsteadyLinearModel::Pressure(const SteadySurfaceFlow& mean, std::size_t motion) const {
  const MotionField& m = motions_.at(motion);
  std::vector<Complex> phi;
  std::vector<Eigen::Vector3cd> grad;
  Velocity(motion, mean.alpha, mean.beta, phi, grad);
  const Eigen::Vector3d V = FlowDirectionOf(mean.alpha, mean.beta).v;
  const double gamma = steady_options_.gamma;
  const auto rule = steady_options_.pressure;
  const Complex time_factor(0, k_ / ref_length_);
  const DiagonalCorrection& corr = steady_options_.correction;
  UnsteadySurfaceFlow out;
  const std::size_t n = steady_->panels().count;
  out.cp.assign(n, Complex{});
  for (std::size_t i = 0; i < n; ++i) {
    if (steady_->Newtonian(i)) {  // Cp₁ = dCp/ds ε₁, ε₁ = n·(ikĥ + D_V̂h) the motion's incidence change
      const Eigen::Vector3d nrm = steady_->panels().Normal(i);
      const Eigen::Vector3d dh = V.x() * m.dh[0][i] + V.y() * m.dh[1][i] + V.z() * m.dh[2][i];
      out.cp[i] = NewtonianSlope(mean, i) * (Complex(0, k_ * nrm.dot(m.h_hat[i])) + nrm.dot(dh));
      continue;
    }
    if (!active_[i] || MeanAtVacuum(mean, i)) continue;
    const Eigen::Vector3d& v0 = mean.perturbation[i];
    const Eigen::Vector3d dh = V.x() * m.dh[0][i] + V.y() * m.dh[1][i] + V.z() * m.dh[2][i];
    // Velocity relative to the moving element, and the time term at the moving point (the
    // free-stream potential V̂·X changes there by ik ĥ·V̂).
    const Eigen::Vector3cd v1 = grad[i] - dh.cast<Complex>() - Complex(0, k_) * m.h_hat[i].cast<Complex>();
    const kernels::PressureGradient g =
        kernels::PressureCoefficientGradient(rule, v0.x(), v0.y(), v0.z(), steady_->PanelMach(i), gamma);
    const double dt = g.d_t;
    out.cp[i] = g.d_u * v1.x() + g.d_v * v1.y() + g.d_w * v1.z() +
                dt * (time_factor * phi[i] + Complex(0, k_) * m.h_hat[i].dot(V));
    if (!corr.empty()) {
      const Eigen::Vector3d nrm = steady_->panels().Normal(i);
      const double nd = nrm.dot(dh);
      out.cp[i] += corr.incidence[i] * (Complex(0, k_ * nrm.dot(m.h_hat[i])) + nd);
      if (!corr.rate.empty()) out.cp[i] += Complex(0, k_ * corr.rate[i] * nd);
    }
  }
  return out;
}

PressureFunctionals UnsteadyLinearModel::Functionals(const SteadySurfaceFlow& mean,
                                                     const std::vector<std::vector<double>>& weights) const {
  const Panels& p = steady_->panels();
  const std::size_t n = p.count, m = weights.size();
  for (const auto& g : weights)
    if (g.size() != n) throw InputError("weights", fmt::format("{} weights for {} panels", g.size(), n));
  const double gamma = steady_options_.gamma;
  const auto rule = steady_options_.pressure;
  PressureFunctionals out;
  out.k_ = k_;
  out.V_ = FlowDirectionOf(mean.alpha, mean.beta).v;
  out.w_ = w_;
  out.u_.assign(m, std::vector<Complex>(n));
  out.q_.assign(m, std::vector<Eigen::Vector3d>(n, Eigen::Vector3d::Zero()));
  out.f_.assign(m, std::vector<Complex>(n));
  // Per panel: Cp₁ = p·(r, s1, s2) + iκ d φ + a·a₁ + ik d ĥ·V̂, with p = Mᵀ a (M the inverse
  // frame), s1, s2, φ the influence sums of σ; the sums' coefficients c go into y = Σ cᵀ T.
  const Complex ikappa(0, k_ / ref_length_);
  std::vector<Complex> c1(n * m), c2(n * m), c3(n * m);
  const DiagonalCorrection& corr = steady_options_.correction;
  if (!corr.empty() || !steady_options_.newtonian.empty()) {
    out.n_.assign(n, Eigen::Vector3d::Zero());
    out.ci_.assign(m, std::vector<double>(n));
    out.cr_.assign(m, std::vector<Complex>(n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (steady_->Newtonian(i)) {  // an incidence term only (Pressure)
      out.n_[i] = p.Normal(i);
      for (std::size_t f = 0; f < m; ++f) out.ci_[f][i] = weights[f][i] * NewtonianSlope(mean, i);
      continue;
    }
    if (!active_[i] || MeanAtVacuum(mean, i)) continue;  // no first-order pressure (Pressure)
    if (!corr.empty()) {
      out.n_[i] = p.Normal(i);
      for (std::size_t f = 0; f < m; ++f) {
        out.ci_[f][i] = weights[f][i] * corr.incidence[i];
        if (!corr.rate.empty()) out.cr_[f][i] = Complex(0, k_ * weights[f][i] * corr.rate[i]);
      }
    }
    const Eigen::Vector3d& v0 = mean.perturbation[i];
    const kernels::PressureGradient g =
        kernels::PressureCoefficientGradient(rule, v0.x(), v0.y(), v0.z(), steady_->PanelMach(i), gamma);
    const double dt = g.d_t;
    const Eigen::Vector3d a{g.d_u, g.d_v, g.d_w};
    const Eigen::Vector3d pv = inverse_frames_[i].transpose() * a;
    for (std::size_t f = 0; f < m; ++f) {
      const double gi = weights[f][i];
      out.u_[f][i] = gi * pv[0];
      out.q_[f][i] = gi * a;
      out.f_[f][i] = Complex(0, k_) * (gi * dt);
      c1[i * m + f] = gi * pv[1];
      c2[i * m + f] = gi * pv[2];
      c3[i * m + f] = ikappa * (gi * dt);
    }
  }
  // y_j = Σ_{pairs (i, j)} c1_i T1_ij + c2_i T2_ij + c3_i Φ_ij, per thread, then summed.
  std::vector<Complex> y(n * m);
#pragma omp parallel
  {
    std::vector<Complex> local(n * m);
#pragma omp for schedule(dynamic, 64) nowait
    for (std::size_t i = 0; i < n; ++i) {
      if (!active_[i]) continue;
      const SparseRowsT<Complex>& A = influence_.normalwash;
      for (std::size_t e = A.offsets[i]; e < A.offsets[i + 1]; ++e) {
        const std::size_t j = static_cast<std::size_t>(A.cols[e]);
        const Complex t1 = influence_.tangent1[e], t2 = influence_.tangent2[e], ph = influence_.potential[e];
        for (std::size_t f = 0; f < m; ++f)
          local[j * m + f] += c1[i * m + f] * t1 + c2[i * m + f] * t2 + c3[i * m + f] * ph;
      }
    }
#pragma omp critical
    for (std::size_t e = 0; e < n * m; ++e) y[e] += local[e];
  }
  // Aᵀ z = y (the plain transpose): the adjoint solutions.
  const auto N = static_cast<Eigen::Index>(n), M = static_cast<Eigen::Index>(m);
  Eigen::MatrixXcd b(N, M);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t f = 0; f < m; ++f) b(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(f)) = y[j * m + f];
  Eigen::MatrixXcd z = solver_.SolveTransposed(b);
  UntieAdjoint(z, steady_->quads());
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t f = 0; f < m; ++f) out.u_[f][j] += z(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(f));
  return out;
}

std::vector<Complex> PressureFunctionals::Evaluate(const MotionField& m) const {
  const std::size_t n = w_.size();
  if (m.h_hat.size() != n || m.dh[0].size() != n)
    throw InputError("motion", fmt::format("motion '{}' does not match the {} panels", m.name, n));
  std::vector<Complex> out(u_.size());
  const Complex ik(0, k_);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d dh = V_.x() * m.dh[0][i] + V_.y() * m.dh[1][i] + V_.z() * m.dh[2][i];
    const Complex r = ik * w_[i].dot(m.h_hat[i]) + w_[i].dot(dh);  // zero on passive panels (w = 0)
    const Eigen::Vector3cd a1 = -ik * m.h_hat[i].cast<Complex>() - dh.cast<Complex>();
    const double hv = m.h_hat[i].dot(V_);
    for (std::size_t f = 0; f < u_.size(); ++f)
      out[f] += u_[f][i] * r + q_[f][i].cast<Complex>().dot(a1) + f_[f][i] * hv;
    if (!n_.empty()) {
      const double nd = n_[i].dot(dh);
      const Complex eps = ik * n_[i].dot(m.h_hat[i]) + nd;
      for (std::size_t f = 0; f < u_.size(); ++f) out[f] += ci_[f][i] * eps + cr_[f][i] * nd;
    }
  }
  return out;
}

}  // namespace hypan::engine
