#include "hypan/engine/panel/unsteady_loads.h"

#include <fmt/format.h>

#include "hypan/engine/core/errors.h"

namespace hypan::engine {
namespace {

void Split(std::span<const std::complex<double>> cp, std::vector<double>& re, std::vector<double>& im) {
  re.resize(cp.size());
  im.resize(cp.size());
  for (std::size_t i = 0; i < cp.size(); ++i) {
    re[i] = cp[i].real();
    im[i] = cp[i].imag();
  }
}

}  // namespace

ComplexBodyLoads IntegrateComplexLoads(const Panels& p, std::span<const std::complex<double>> cp,
                                       const LoadReference& ref, const std::vector<bool>& include) {
  std::vector<double> re, im;
  Split(cp, re, im);
  return {IntegrateLoads(p, re, ref, include), IntegrateLoads(p, im, ref, include)};
}

std::complex<double> ComplexHingeMoment(const Panels& p, std::span<const std::complex<double>> cp, int component,
                                        const Eigen::Vector3d& hinge, const LoadReference& ref) {
  std::vector<double> re, im;
  Split(cp, re, im);
  return {HingeMoment(p, re, component, hinge, ref), HingeMoment(p, im, component, hinge, ref)};
}

std::complex<double> GeneralizedForce(const Panels& p, std::span<const std::complex<double>> cp,
                                      const MotionField& mode_i, const LoadReference& ref,
                                      const std::vector<bool>& include) {
  if (cp.size() != p.count || mode_i.h_hat.size() != p.count)
    throw InputError(
        "cp", fmt::format("{} pressures and {} mode values for {} panels", cp.size(), mode_i.h_hat.size(), p.count));
  std::complex<double> q = 0;
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!include.empty() && !include[static_cast<std::size_t>(p.component[i])]) continue;
    q -= cp[i] * (p.area[i] * p.Normal(i).dot(mode_i.h_hat[i]));
  }
  if (p.mirror_y) q *= 2.0;
  return q / ref.area;
}

double TractionGeneralizedForce(const Panels& p, std::span<const Eigen::Vector3d> traction, const MotionField& mode_i,
                                const LoadReference& ref, const std::vector<bool>& include) {
  if (traction.size() != p.count || mode_i.h_hat.size() != p.count)
    throw InputError("traction", fmt::format("{} tractions and {} mode values for {} panels", traction.size(),
                                             mode_i.h_hat.size(), p.count));
  double q = 0;
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!include.empty() && !include[static_cast<std::size_t>(p.component[i])]) continue;
    q += p.area[i] * traction[i].dot(mode_i.h_hat[i]);
  }
  if (p.mirror_y) q *= 2.0;
  return q / ref.area;
}

std::vector<std::vector<double>> LoadWeights(const Panels& p, const LoadReference& ref,
                                             const std::vector<bool>& include) {
  // F = -Σ cp A n, M = Σ (c - ref) × F_i; a half body doubles fx, fz and my and drops the rest.
  const double fs = 1.0 / ref.area, ms = 1.0 / (ref.area * ref.length), two = p.mirror_y ? 2.0 : 1.0,
               keep = p.mirror_y ? 0.0 : 1.0;
  std::vector<std::vector<double>> g(6, std::vector<double>(p.count, 0.0));
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!include.empty() && !include[static_cast<std::size_t>(p.component[i])]) continue;
    const Eigen::Vector3d f = -p.area[i] * p.Normal(i);  // per unit Cp
    const Eigen::Vector3d mo = (p.Centroid(i) - ref.moment_center).cross(f);
    g[0][i] = two * f.z() * fs;
    g[1][i] = two * f.x() * fs;
    g[2][i] = keep * f.y() * fs;
    g[3][i] = two * mo.y() * ms;
    g[4][i] = -keep * mo.z() * ms;
    g[5][i] = -keep * mo.x() * ms;
  }
  return g;
}

std::vector<double> HingeMomentWeights(const Panels& p, int component, const Eigen::Vector3d& hinge,
                                       const LoadReference& ref) {
  if (component < 0 || component >= static_cast<int>(p.component_names.size()))
    throw InputError("component", fmt::format("no component {} for the hinge moment", component));
  std::vector<double> g(p.count, 0.0);
  const double scale = (p.mirror_y ? 2.0 : 1.0) / (ref.area * ref.length);
  for (std::size_t i = 0; i < p.count; ++i)
    if (p.component[i] == component) g[i] = scale * (p.Centroid(i) - hinge).cross(-p.area[i] * p.Normal(i)).y();
  return g;
}

std::vector<double> GeneralizedForceWeights(const Panels& p, const MotionField& mode_i, const LoadReference& ref,
                                            const std::vector<bool>& include) {
  if (mode_i.h_hat.size() != p.count) throw InputError("mode", "the mode does not match the panels");
  std::vector<double> g(p.count, 0.0);
  const double scale = (p.mirror_y ? 2.0 : 1.0) / ref.area;
  for (std::size_t i = 0; i < p.count; ++i)
    if (include.empty() || include[static_cast<std::size_t>(p.component[i])])
      g[i] = -scale * p.area[i] * p.Normal(i).dot(mode_i.h_hat[i]);
  return g;
}

RateDamping RateDampingOf(std::complex<double> cy, std::complex<double> cn, std::complex<double> cl, double k) {
  if (!(k > 0)) throw InputError("k", "damping derivatives need a reduced frequency k > 0");
  return {cy.imag() / k, cn.imag() / k, cl.imag() / k};
}

PitchPlungeDerivatives DerivativesFromPitchPlunge(std::complex<double> cn_pitch, std::complex<double> cm_pitch,
                                                  std::complex<double> cn_plunge, std::complex<double> cm_plunge,
                                                  double k) {
  if (!(k > 0)) throw InputError("k", "dynamic derivatives need a reduced frequency k > 0");
  PitchPlungeDerivatives d;
  d.CN_alpha = cn_pitch.real();
  d.Cm_alpha = cm_pitch.real();
  d.CNq_plus_CNalphadot = cn_pitch.imag() / k;
  d.Cmq_plus_Cmalphadot = cm_pitch.imag() / k;
  d.CN_alphadot = cn_plunge.real() / (k * k);
  d.Cm_alphadot = cm_plunge.real() / (k * k);
  d.CN_q = d.CNq_plus_CNalphadot - d.CN_alphadot;
  d.Cm_q = d.Cmq_plus_Cmalphadot - d.Cm_alphadot;
  return d;
}

}  // namespace hypan::engine
