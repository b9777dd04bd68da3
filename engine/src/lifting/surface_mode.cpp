#include "hypan/engine/lifting/surface_mode.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

#include <fmt/format.h>

#include "hypan/engine/core/errors.h"
#include "hypan/engine/geometry/mesh_io.h"
#include "hypan/engine/panel/motion.h"

namespace hypan::engine {

PointMode ReadPointModeFile(const std::string& path) {
  std::ifstream in = OpenModeFile(path);
  PointMode mode;
  mode.file = path;
  std::string line;
  int line_no = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::string text = line;
    for (char& ch : text)
      if (ch == ',') ch = ' ';
    std::istringstream ss(text);
    std::vector<double> v;
    std::string tok;
    bool numeric = true;
    while (ss >> tok) {
      char* end = nullptr;
      const double d = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0') {
        numeric = false;
        break;
      }
      v.push_back(d);
    }
    if (!numeric) {
      if (mode.point.empty() && !header_seen) {  // a header such as "x,y,z,dx,dy,dz"
        header_seen = true;
        continue;
      }
      throw InputError("mode",
                       fmt::format("{}:{}: expected numbers x, y, z, dx, dy, dz, got '{}'", path, line_no, tok));
    }
    if (v.size() != 6)
      throw InputError("mode",
                       fmt::format("{}:{}: a lifting surface's mode gives x, y, z, dx, dy, dz per point ({} numbers "
                                   "here; a body's vertex mode file has 4)",
                                   path, line_no, v.size()));
    const Eigen::Vector3d x{v[0], v[1], v[2]}, u{v[3], v[4], v[5]};
    if (!x.allFinite() || !u.allFinite())
      throw InputError("mode", fmt::format("{}:{}: a coordinate or displacement is not finite", path, line_no));
    if (mode.point.size() == kMaxModePoints)
      throw InputError("mode", fmt::format("{}:{}: more than {} points (the spline's system is dense): give a "
                                           "coarser set of the structure's points",
                                           path, line_no, kMaxModePoints));
    mode.point.push_back(x), mode.displacement.push_back(u), mode.line.push_back(line_no);
  }
  if (mode.point.size() < 3)
    throw InputError("mode", fmt::format("{}: {} points; a surface spline needs at least three, not on one line", path,
                                         mode.point.size()));
  return mode;
}

PointMode ReadGridMode(const std::string& file, const std::string& grids) {
  const std::vector<NastranGrid> points = ReadNastranGrids(grids);
  const ModeTable table = ReadModeTable(file, "grid id");
  std::unordered_map<long, const ModeRow*> by_id;
  for (const ModeRow& row : table.rows)
    if (!by_id.emplace(row.id, &row).second)
      throw InputError(
          "mode", fmt::format("{}:{}: grid {} given twice (one eigenvector table per file)", file, row.line, row.id));
  if (points.size() > kMaxModePoints)
    throw InputError("mode", fmt::format("{}: {} GRID cards, more than {} (the spline's system is dense): give a "
                                         "file of fewer of the surface's grids",
                                         grids, points.size(), kMaxModePoints));
  PointMode mode;
  mode.file = file;
  for (const NastranGrid& g : points) {
    const auto it = by_id.find(static_cast<long>(g.id));
    if (it == by_id.end())
      throw InputError("mode", fmt::format("{}:{}: GRID {} has no displacement in {} (every GRID of the file is a "
                                           "point of the surface's spline: give a file of this surface's grids)",
                                           grids, g.line, g.id, file));
    mode.point.push_back(g.x), mode.displacement.push_back(it->second->displacement);
    mode.line.push_back(it->second->line);
  }
  if (mode.point.size() < 3)
    throw InputError("mode", fmt::format("{}: {} GRID cards; a surface spline needs at least three, not on one line",
                                         grids, mode.point.size()));
  return mode;
}

namespace {

// The fit, with the points that make it impossible named (the kernel only says that it is).
kernels::InfinitePlateSpline Fit(const PointMode& mode, const Planform& planform, const Eigen::Vector3d& span_dir,
                                 const Eigen::Vector3d& normal, const std::string& surface) {
  const std::size_t n = mode.point.size();
  std::vector<double> x(n), s(n), w(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = mode.point[i].x(), s[i] = mode.point[i].dot(span_dir), w[i] = mode.displacement[i].dot(normal);
  const auto [x_lo, x_hi] = std::minmax_element(x.begin(), x.end());
  const auto [s_lo, s_hi] = std::minmax_element(s.begin(), s.end());
  const double size = std::max(*x_hi - *x_lo, *s_hi - *s_lo);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (std::hypot(x[i] - x[j], s[i] - s[j]) <= 1e-10 * size)
        throw InputError("mode", fmt::format("{}:{}: this point and line {}'s are at one place in the plane of "
                                             "[[surface]] '{}' (a surface spline carries one displacement there)",
                                             mode.file, mode.line[j], mode.line[i], surface));
  const double margin = 0.1 * (*s_hi - *s_lo);
  for (const double y : {planform.stations.front().y, planform.stations.back().y})
    if (y < *s_lo - margin || y > *s_hi + margin)
      throw InputError("mode", fmt::format("{}: the points reach span positions {:.4g} to {:.4g} in the plane of "
                                           "[[surface]] '{}', but its planform reaches {:.4g}: the spline would "
                                           "extrapolate over it (give points on every surface, both halves of a "
                                           "wing)",
                                           mode.file, *s_lo, *s_hi, surface, y));
  auto spline = kernels::InfinitePlateSpline::Fit(x, s, w);
  if (!spline)
    throw InputError("mode", fmt::format("{}: the points lie on one line in the plane of [[surface]] '{}' (a beam "
                                         "model?): a surface spline needs points across the chord too, e.g. the "
                                         "beam's nodes carried rigidly to the leading and trailing edges",
                                         mode.file, surface));
  return *spline;
}

}  // namespace

namespace {

// Distance in the plane from (x, s) to the planform's polygon (0 on it).
double DistanceTo(const Planform& p, double x, double s) {
  const auto& st = p.stations;
  if (s >= st.front().y && s <= st.back().y) {
    const PlanformStation e = p.At(s);
    if (x >= e.x_le && x <= e.x_te) return 0;
  }
  std::vector<std::array<double, 2>> ring;  // leading edge root to tip, trailing edge back
  for (const PlanformStation& v : st) ring.push_back({v.x_le, v.y});
  for (auto v = st.rbegin(); v != st.rend(); ++v) ring.push_back({v->x_te, v->y});
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const auto& a = ring[i];
    const auto& b = ring[(i + 1) % ring.size()];
    const double ex = b[0] - a[0], es = b[1] - a[1], len2 = ex * ex + es * es;
    const double t = len2 > 0 ? std::clamp(((x - a[0]) * ex + (s - a[1]) * es) / len2, 0.0, 1.0) : 0.0;
    d = std::min(d, std::hypot(x - a[0] - t * ex, s - a[1] - t * es));
  }
  return d;
}

}  // namespace

std::vector<PointMode> SplitModeByPlanform(const PointMode& mode, const std::vector<Planform>& planforms,
                                           const Eigen::Vector3d& span_dir, const std::vector<std::string>& names) {
  std::vector<PointMode> out(planforms.size());
  for (PointMode& m : out) m.file = mode.file;
  for (std::size_t i = 0; i < mode.point.size(); ++i) {
    const double x = mode.point[i].x(), s = mode.point[i].dot(span_dir);
    std::size_t best = 0;
    for (std::size_t k = 1; k < planforms.size(); ++k)
      if (DistanceTo(planforms[k], x, s) < DistanceTo(planforms[best], x, s)) best = k;
    out[best].point.push_back(mode.point[i]);
    out[best].displacement.push_back(mode.displacement[i]);
    out[best].line.push_back(mode.line[i]);
  }
  for (std::size_t k = 0; k < out.size(); ++k)
    if (out[k].point.size() < 3)
      throw InputError("mode", fmt::format("{}: {} of its points lie nearest [[surface]] '{}', which needs at least "
                                           "three of its own (each surface is splined to its own points, as a "
                                           "structural model's SPLINE cards do)",
                                           mode.file, out[k].point.size(), names[k]));
  return out;
}

PlaneModeSpline::PlaneModeSpline(const PointMode& mode, const Planform& planform, const Eigen::Vector3d& span_dir,
                                 const Eigen::Vector3d& normal, const std::string& surface)
    : spline_(Fit(mode, planform, span_dir, normal, surface)) {}

PlaneModeField PlaneModeSpline::On(const LiftingSurfaceMesh& mesh) const {
  PlaneModeField out;
  out.w.resize(mesh.surface.size()), out.dw_dx.resize(mesh.surface.size());
  for (std::size_t i = 0; i < mesh.surface.size(); ++i) {
    const double xc = mesh.surface[i].CentroidX(), yc = mesh.surface[i].CentroidY();
    out.w[i] = spline_.Value(xc, yc), out.dw_dx[i] = spline_.Gradient(xc, yc)[0];
  }
  return out;
}

}  // namespace hypan::engine
