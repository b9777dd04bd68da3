#include "hypan/engine/unsteady_linear.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "hypan/engine/errors.h"
#include "hypan/engine/influence_assembly.h"
#include "hypan/kernels/pressure_rules.h"

namespace hypan::engine {

Eigen::Vector3d FreeStreamDirection(double alpha, double beta) {
  return {std::cos(alpha) * std::cos(beta), -std::sin(beta), std::sin(alpha) * std::cos(beta)};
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
  const double mach = steady.mach();
  influence_ = AssembleHarmonicInfluence(p, active_, mach, steady_options_.boundary_condition, k / ref_length,
                                         options.kernel, steady_options_.dod);
  solver_.Factor(RealEquivalent(influence_));
  stats_.pairs = influence_.evaluations;
  stats_.triangles = influence_.triangles;
  stats_.blocks = solver_.statistics();

  const double lambda = k / ref_length * mach * mach / (mach * mach - 1);
  w_.assign(p.count, Eigen::Vector3d::Zero());
  inverse_frames_.assign(p.count, Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!active_[i]) continue;
    w_[i] = TangencyVector(steady_options_.boundary_condition, p.Normal(i), mach);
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

std::size_t UnsteadyLinearModel::AddMotion(const MotionField& m) {
  const Panels& p = steady_->panels();
  if (m.h_hat.size() != p.count || m.dh[0].size() != p.count || m.dh[1].size() != p.count ||
      m.dh[2].size() != p.count)
    throw InputError("motion", fmt::format("motion '{}' does not match the {} panels", m.name, p.count));
  if (p.mirror_y && !m.symmetric)
    throw InputError("motion", fmt::format("motion '{}' is not symmetric about y = 0, and the mesh is a half body "
                                           "(mirrored): use the full body",
                                           m.name));
  const std::size_t n = p.count;
  const auto N = static_cast<Eigen::Index>(n);
  // Right-hand sides w·∇φ₁ = ik w·ĥ (basis 0) and w·D_c h (bases 1..3), as real pairs.
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(2 * N, 4);
  for (std::size_t i = 0; i < n; ++i) {
    if (!active_[i]) continue;
    const auto r = static_cast<Eigen::Index>(2 * i);
    rhs(r + 1, 0) = k_ * w_[i].dot(m.h_hat[i]);
    for (int c = 0; c < 3; ++c) rhs(r, c + 1) = w_[i].dot(m.dh[c][i]);
  }
  const Eigen::MatrixXd sol = solver_.Solve(rhs);

  Basis b;
  for (int c = 0; c < 4; ++c) {
    b.phi[c].assign(n, Complex{});
    b.grad[c].assign(n, Eigen::Vector3cd::Zero());
  }
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t i = 0; i < n; ++i) {
    if (!active_[i]) continue;
    std::array<Complex, 4> phi{}, s1{}, s2{};
    for (std::size_t e = influence_.offsets[i]; e < influence_.offsets[i + 1]; ++e) {
      const auto j = static_cast<Eigen::Index>(influence_.cols[e]);
      for (int c = 0; c < 4; ++c) {
        const Complex sigma(sol(2 * j, c), sol(2 * j + 1, c));
        phi[c] += influence_.potential[e] * sigma;
        s1[c] += influence_.tangent1[e] * sigma;
        s2[c] += influence_.tangent2[e] * sigma;
      }
    }
    const auto r = static_cast<Eigen::Index>(2 * i);
    for (int c = 0; c < 4; ++c) {
      const Complex normal(rhs(r, c), rhs(r + 1, c));
      b.phi[c][i] = phi[c];
      b.grad[c][i] = inverse_frames_[i].cast<Complex>() * Eigen::Vector3cd(normal, s1[c], s2[c]);
    }
  }
  motions_.push_back(m);
  bases_.push_back(std::move(b));
  return motions_.size() - 1;
}

void UnsteadyLinearModel::Velocity(std::size_t motion, double alpha, double beta, std::vector<Complex>& phi,
                                   std::vector<Eigen::Vector3cd>& grad) const {
  const Basis& b = bases_.at(motion);
  const Eigen::Vector3d V = FreeStreamDirection(alpha, beta);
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
  const Eigen::Vector3d V = FreeStreamDirection(mean.alpha, mean.beta);
  const double mach = steady_->mach(), gamma = steady_options_.gamma;
  const auto rule = steady_options_.pressure;
  const Complex time_factor(0, k_ / ref_length_);
  UnsteadySurfaceFlow out;
  const std::size_t n = steady_->panels().count;
  out.cp.assign(n, Complex{});
  for (std::size_t i = 0; i < n; ++i) {
    if (!active_[i]) continue;
    const Eigen::Vector3d& v0 = mean.perturbation[i];
    const Eigen::Vector3d dh = V.x() * m.dh[0][i] + V.y() * m.dh[1][i] + V.z() * m.dh[2][i];
    // Velocity relative to the moving element, and the time term at the moving point (the
    // free-stream potential V̂·X changes there by ik ĥ·V̂).
    const Eigen::Vector3cd v1 = grad[i] - dh.cast<Complex>() - Complex(0, k_) * m.h_hat[i].cast<Complex>();
    const kernels::PressureGradient g =
        kernels::PressureCoefficientGradient(rule, v0.x(), v0.y(), v0.z(), mach, gamma);
    const double dt = kernels::PressureTimeDerivative(rule, v0.x(), v0.y(), v0.z(), mach, gamma);
    out.cp[i] = g.d_u * v1.x() + g.d_v * v1.y() + g.d_w * v1.z() +
                dt * (time_factor * phi[i] + Complex(0, k_) * m.h_hat[i].dot(V));
  }
  return out;
}

}  // namespace hypan::engine
