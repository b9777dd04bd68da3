#include "hypan/engine/viscous/surface_friction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <queue>

#include <fmt/format.h>

#include "hypan/engine/core/errors.h"
#include "hypan/engine/gas/perfect_gas.h"
#include "hypan/engine/gas/taylor_maccoll.h"
#include "hypan/engine/geometry/planar_quads.h"
#include "hypan/engine/viscous/boundary_layer_model.h"
#include "hypan/engine/viscous/skin_friction.h"
#include "vertex_graph.h"

namespace hypan::engine {
namespace {

// ∫ r^e ds along a straight edge of length l with r linear from ra to rb.
double RadialMoment(double ra, double rb, double l, double e) {
  if (std::abs(rb - ra) < 1e-12 * std::max(ra, rb)) return l * std::pow(0.5 * (ra + rb), e);
  return l * (std::pow(rb, e + 1) - std::pow(ra, e + 1)) / ((e + 1) * (rb - ra));
}

constexpr double kLaminarExponent = 2.0, kTurbulentExponent = 1.25;  // 1 + m

}  // namespace

RunningLengths SurfaceRunningLengths(const Panels& panels) {
  const VertexGraph g = BuildVertexGraph(panels);
  const std::size_t n = g.points.size();
  RunningLengths out;
  if (n == 0) return out;
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  for (const auto& v : g.points) x_min = std::min(x_min, v.x()), x_max = std::max(x_max, v.x());
  const double tol = 1e-9 * std::max(x_max - x_min, 1e-300);
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();
  std::vector<double> s(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  int sources = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (g.points[v].x() <= x_min + tol) {
      s[v] = 0;
      queue.push({0.0, static_cast<int>(v)});
      axis_point += g.points[v];
      ++sources;
    }
  axis_point /= sources;
  std::vector<int> order;  // vertices in order of distance: parents before children
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > s[v]) continue;
    order.push_back(v);
    for (const int w : g.neighbours[v]) {
      const double dw = d + (g.points[w] - g.points[v]).norm();
      if (dw < s[w]) s[w] = dw, parent[w] = v, queue.push({dw, w});
    }
  }
  auto radius = [&](int v) { return std::hypot(g.points[v].y() - axis_point.y(), g.points[v].z() - axis_point.z()); };
  const double r_tiny = 1e-12 * std::max(x_max - x_min, 1e-300);
  std::vector<double> lam(n, 0), turb(n, 0), i_lam(n, 0), i_turb(n, 0);
  for (const int v : order) {
    if (parent[v] < 0) continue;
    const int u = parent[v];
    const double ra = radius(u), rb = radius(v), l = s[v] - s[u];
    i_lam[v] = i_lam[u] + RadialMoment(ra, rb, l, kLaminarExponent);
    i_turb[v] = i_turb[u] + RadialMoment(ra, rb, l, kTurbulentExponent);
    // On the axis itself (a plate's centre line) the ratio is 0/0: the running length.
    lam[v] = rb > r_tiny ? i_lam[v] / std::pow(rb, kLaminarExponent) : s[v];
    turb[v] = rb > r_tiny ? i_turb[v] / std::pow(rb, kTurbulentExponent) : s[v];
  }
  out.vertex_s = s, out.vertex_laminar = lam, out.vertex_turbulent = turb;
  out.s.resize(panels.count), out.laminar.resize(panels.count), out.turbulent.resize(panels.count);
  for (std::size_t i = 0; i < panels.count; ++i) {
    double a = 0, b = 0, c = 0;
    for (const int v : g.corners[i]) {
      // A vertex no path reaches (a separate piece of the mesh) keeps the panel out: s = inf.
      a += s[v] / 3, b += lam[v] / 3, c += turb[v] / 3;
    }
    out.s[i] = a, out.laminar[i] = b, out.turbulent[i] = c;
  }
  return out;
}

namespace {

double DisplacementOf(const LocalLayer& l) {
  return ShapeFactor(l.layer, l.edge) * FlatPlateMomentumThickness(l.layer, l.edge, l.re_x) * l.x_eff;
}

}  // namespace

SurfaceFriction ComputeSurfaceFriction(const Panels& p, std::span<const double> cp, const RunningLengths& lengths,
                                       const FlightCondition& flight, double mach, double gamma,
                                       double edge_total_pressure, const Eigen::Vector3d& flow,
                                       const std::vector<bool>& wetted, double reference_length,
                                       std::span<const Eigen::Vector3d> panel_flow) {
  CheckFlightCondition(flight);
  if (!panel_flow.empty() && panel_flow.size() != p.count)
    throw InputError("flow", fmt::format("{} flow directions for {} panels", panel_flow.size(), p.count));
  if (cp.size() != p.count || lengths.s.size() != p.count)
    throw InputError("cp",
                     fmt::format("{} pressures and {} lengths for {} panels", cp.size(), lengths.s.size(), p.count));
  SurfaceFriction f;
  f.tau.assign(p.count, 0.0);
  f.traction.assign(p.count, Eigen::Vector3d::Zero());
  f.turbulent.assign(p.count, 0);
  f.edge_mach.assign(p.count, 0.0);
  f.reynolds.assign(p.count, 0.0);
  f.displacement.assign(p.count, 0.0);
  const BoundaryLayerModel model(flight, mach, gamma, edge_total_pressure, reference_length);
  const Eigen::Vector3d v = flow.normalized();
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!wetted[static_cast<std::size_t>(p.component[i])]) continue;
    if (!std::isfinite(lengths.s[i])) {
      ++f.unreached;
      continue;
    }
    const std::optional<LocalLayer> l = model.At(cp[i], lengths.s[i], lengths.laminar[i], lengths.turbulent[i]);
    if (!l) continue;
    const double me = l->edge.mach;
    const double tau =
        FlatPlateCf(l->layer, l->edge, l->re_x) * l->pe * me * me / (mach * mach);  // ρ_e u_e² = γ p_e M_e²
    const Eigen::Vector3d n = p.Normal(i);
    const Eigen::Vector3d vi = panel_flow.empty() ? v : panel_flow[i].normalized();
    const Eigen::Vector3d t = vi - vi.dot(n) * n;
    const double tn = t.norm();
    f.tau[i] = tau;
    f.turbulent[i] = l->layer == BoundaryLayer::kTurbulent;
    f.edge_mach[i] = me;
    f.reynolds[i] = l->re_x;
    f.displacement[i] = DisplacementOf(*l);
    if (tn > 1e-12) f.traction[i] = tau / tn * t;
  }
  return f;
}

std::vector<double> VertexDisplacementThickness(const Panels& p, std::span<const double> cp,
                                                const RunningLengths& lengths, const FlightCondition& flight,
                                                double mach, double gamma, double edge_total_pressure,
                                                const std::vector<bool>& wetted, double reference_length) {
  CheckFlightCondition(flight);
  const VertexGraph g = BuildVertexGraph(p);
  const std::size_t n = g.points.size();
  if (cp.size() != p.count || lengths.vertex_s.size() != n)
    throw InputError("cp", fmt::format("{} pressures and {} vertex lengths for {} panels, {} vertices", cp.size(),
                                       lengths.vertex_s.size(), p.count, n));
  // Each vertex's Cp: its wetted faces' weighted by their angle there, a planar quad one face (its
  // triangles' area-weighted mean), so that a quad's vertices see the same faces.
  const PlanarQuads quads = FindPlanarQuads(p, std::vector<char>(p.count, 1));
  std::vector<double> sum(n, 0), weight(n, 0), out(n, 0);
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!wetted[static_cast<std::size_t>(p.component[i])]) continue;
    const int j = quads.partner[i];
    const double face_cp = j < 0 ? cp[i] : (p.area[i] * cp[i] + p.area[j] * cp[j]) / (p.area[i] + p.area[j]);
    for (int k = 0; k < 3; ++k) {
      const double angle = CornerAngle(g, i, k);
      sum[g.corners[i][k]] += angle * face_cp;
      weight[g.corners[i][k]] += angle;
    }
  }
  const BoundaryLayerModel model(flight, mach, gamma, edge_total_pressure, reference_length);
  for (std::size_t v = 0; v < n; ++v) {
    if (!(weight[v] > 0) || !std::isfinite(lengths.vertex_s[v])) continue;
    const std::optional<LocalLayer> l =
        model.At(sum[v] / weight[v], lengths.vertex_s[v], lengths.vertex_laminar[v], lengths.vertex_turbulent[v]);
    if (l) out[v] = DisplacementOf(*l);
  }
  // The layer does not follow changes of its edge state shorter than its own thickness: each
  // vertex takes the mean over the vertices with a layer within a distance of its δ* over the mesh
  // edges (where panels are smaller than the layer, e.g. clustered at a junction, the panel
  // pressures' jitter would otherwise tilt the displacement surface).
  std::vector<double> smooth(out);
  std::vector<char> seen(n, 0);
  for (std::size_t v = 0; v < n; ++v) {
    if (!(out[v] > 0)) continue;
    double total = 0;
    int count = 0;
    for (const NearVertex u : VerticesWithin(g, static_cast<int>(v), out[v], p.mirror_y, seen))
      if (out[u.vertex] > 0) total += out[u.vertex], ++count;
    smooth[v] = total / count;
  }
  return smooth;
}

double SurfaceTotalPressureRatio(const Panels& p, const std::vector<char>& active, double mach, double gamma,
                                 bool blunt_faces, double* nose_half_angle) {
  if (nose_half_angle) *nose_half_angle = 0;
  const double free_ratio = IsentropicPressureRatio(mach, gamma);  // p∞/p0∞
  const auto normal_shock = [&] {
    return (1 + 0.5 * gamma * mach * mach * StagnationPressureCoefficient(mach, gamma)) * free_ratio;
  };
  if (blunt_faces) return normal_shock();
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  for (std::size_t i = 0; i < p.count; ++i)
    for (int k = 0; k < 3; ++k)
      x_min = std::min(x_min, p.Vertex(i, k).x()), x_max = std::max(x_max, p.Vertex(i, k).x());
  const double tol = 1e-9 * std::max(x_max - x_min, 1e-300);
  double sum = 0;
  int count = 0;
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!active.empty() && !active[i]) continue;
    bool at_nose = false;
    for (int k = 0; k < 3; ++k) at_nose = at_nose || p.Vertex(i, k).x() <= x_min + tol;
    if (!at_nose) continue;
    sum += std::asin(std::clamp(-p.normal[0][i], 0.0, 1.0));
    ++count;
  }
  const double delta = count > 0 ? sum / count : 0;
  if (delta < 1e-6) return 1;
  if (nose_half_angle) *nose_half_angle = delta;
  try {
    const ZeroIncidenceCone c = SolveTaylorMaccoll(mach, delta, gamma);
    return c.pc_over_pinf / IsentropicPressureRatio(c.surface_mach, gamma) * free_ratio;
  } catch (const DetachedShockError&) {
    return normal_shock();
  } catch (const InputError&) {  // a shock too weak to solve (Mn² - 1 < 1e-9): no entropy rise
    return 1;
  }
}

}  // namespace hypan::engine
