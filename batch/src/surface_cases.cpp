#include "hypan/batch/surface_cases.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Core>

#include "hypan/engine/core/errors.h"
#include "hypan/engine/core/flow_axes.h"
#include "hypan/engine/gas/perfect_gas.h"
#include "hypan/engine/lifting/flat_plate.h"
#include "hypan/engine/lifting/planar_lifting_surface.h"
#include "hypan/engine/panel/loads.h"

namespace hypan::batch {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The surfaces of one [[surface]] table as one planform in their common plane: span coordinate
// along ê, normal n = x̂ × ê. With count = 2 the second surface is the mirror image (span -ê, own
// normal -n).
struct SurfacePlane {
  engine::Planform planform;
  Eigen::Vector3d span_dir, normal;
  std::vector<std::string> names;
};

SurfacePlane MakePlane(const SurfaceSpec& s) {
  SurfacePlane p;
  const engine::TrapezoidPlanform t{s.root_chord, s.tip_chord, s.span, s.x_root_le, s.TanSweep()};
  if (s.count == 2) {
    p.planform = engine::MirroredWing(t);
    p.names = {s.name + "_1", s.name + "_2"};
  } else {
    p.planform = engine::SingleSurface(t);
    for (auto& st : p.planform.stations) st.y += s.root_offset;
    p.names = {s.name};
  }
  const double roll = s.roll_deg * kDeg;
  p.span_dir = {0, std::cos(roll), std::sin(roll)};
  p.normal = Eigen::Vector3d::UnitX().cross(p.span_dir);
  return p;
}

// Which surface of the table a quad belongs to (0, or 1 for the mirror image), and the sign of
// that surface's own normal along the plane's.
int SurfaceOf(const engine::StripQuad& q, int count) { return count == 2 && q.y0 + q.y1 < 0 ? 1 : 0; }
double OwnSign(int surface) { return surface == 0 ? 1.0 : -1.0; }

struct SurfaceLoads {
  engine::BodyLoads total;
  std::vector<engine::BodyLoads> per_surface;
  std::vector<double> hinge;
};

// Body-axis loads about the reference of per-quad force coefficients: `normal` (Cp_lower −
// Cp_upper) along the plane's normal and `axial` ((Cp_upper + Cp_lower) h', the sections' slopes
// facing the stream) along x̂.
SurfaceLoads Integrate(const SurfacePlane& p, const SurfaceSpec& s, const engine::LiftingSurfaceMesh& m,
                       const std::vector<double>& normal, const std::vector<double>& axial,
                       const engine::LoadReference& ref) {
  SurfaceLoads out;
  out.per_surface.resize(s.count);
  out.hinge.assign(s.count, 0.0);
  std::vector<Eigen::Vector3d> force(s.count, Eigen::Vector3d::Zero()), moment(s.count, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < m.surface.size(); ++i) {
    const engine::StripQuad& q = m.surface[i];
    const int k = SurfaceOf(q, s.count);
    const double f = normal[i] * q.Area();
    const double x = q.CentroidX();
    const Eigen::Vector3d r = Eigen::Vector3d(x, 0, 0) + q.CentroidY() * p.span_dir;
    const Eigen::Vector3d fv = f * p.normal + (axial.empty() ? 0.0 : axial[i] * q.Area()) * Eigen::Vector3d::UnitX();
    force[k] += fv;
    moment[k] += (r - ref.moment_center).cross(fv);
    // About the span axis through hinge_x: the in-plane axial force has no arm.
    out.hinge[k] += -(x - s.HingeX()) * f * OwnSign(k) / (ref.area * ref.length);
  }
  auto coefficients = [&](const Eigen::Vector3d& fo, const Eigen::Vector3d& mo) {
    engine::BodyLoads l;  // the senses of engine/panel/loads.h
    l.CA = fo.x() / ref.area, l.CY = fo.y() / ref.area, l.CN = fo.z() / ref.area;
    const double ms = 1 / (ref.area * ref.length);
    l.Cl = -mo.x() * ms, l.Cm = mo.y() * ms, l.Cn = -mo.z() * ms;
    return l;
  };
  Eigen::Vector3d ft = Eigen::Vector3d::Zero(), mt = Eigen::Vector3d::Zero();
  for (int k = 0; k < s.count; ++k) {
    out.per_surface[k] = coefficients(force[k], moment[k]);
    ft += force[k];
    mt += moment[k];
  }
  out.total = coefficients(ft, mt);
  return out;
}

engine::Airfoil AirfoilOf(const std::string& name) {
  if (name == "double-wedge") return engine::Airfoil::kDoubleWedge;
  if (name == "biconvex") return engine::Airfoil::kBiconvex;
  return engine::Airfoil::kFlat;
}

// One Mach number's linear solutions: per unit incidence of the whole plane, per unit
// deflection (each surface about its own normal), and the thickness problem (its Cp, the same on
// both sides, and the sections' slopes).
struct MachSolution {
  engine::LiftingSurfaceMesh mesh;
  std::vector<double> unit, deflection, thickness_cp, slope;
};

MachSolution SolveMach(const SurfacePlane& p, const SurfaceSpec& s, double mach) {
  MachSolution ms;
  ms.mesh = engine::MeshPlanform(p.planform, mach, {s.chordwise_panels, s.spanwise_panels});
  const std::size_t n = ms.mesh.surface.size();
  ms.slope = engine::SectionSlopes(p.planform, ms.mesh, AirfoilOf(s.airfoil), s.thickness_ratio);
  ms.thickness_cp =
      s.thickness_ratio > 0 ? engine::SolvePlanarThickness(ms.mesh, ms.slope) : std::vector<double>(n, 0.0);
  ms.unit = engine::SolvePlanarLifting(ms.mesh, std::vector<double>(n, 1.0)).delta_cp;
  if (s.count == 2 && s.deflection_deg != 0) {
    std::vector<double> pattern(n);
    for (std::size_t i = 0; i < n; ++i) pattern[i] = OwnSign(SurfaceOf(ms.mesh.surface[i], 2));
    ms.deflection = engine::SolvePlanarLifting(ms.mesh, pattern).delta_cp;
  } else {
    ms.deflection = ms.unit;
  }
  return ms;
}

}  // namespace

RunResult RunSurfaceJob(const Job& job) {
  if (job.body.kind != "none" || job.surfaces.size() != 1)
    throw JobError(
        fmt::format("{}: isolated lifting surfaces need [body] kind = \"none\" and one [[surface]] table", job.path));
  const SurfaceSpec& s = job.surfaces.front();
  const SurfacePlane plane = MakePlane(s);
  RunResult out;
  engine::LoadReference ref;
  ref.area = job.reference.area.value_or(s.count * s.Area());
  ref.length = job.reference.length.value_or(s.MeanAerodynamicChord());
  ref.moment_center = {job.reference.moment_center[0], job.reference.moment_center[1], job.reference.moment_center[2]};
  out.reference_area = ref.area;
  out.reference_length = ref.length;
  const bool corrected = job.method.model == "unified";
  const double delta = s.deflection_deg * kDeg;
  for (double mach : job.flow.mach) {
    for (double k : job.flow.k) {
      if (job.flow.AnglesOf(mach, k).empty()) continue;
      DerivativeRow d;
      d.mach = mach;
      d.k = k;
      d.choices.push_back({"lifting_surface_pressure", corrected ? "shock-expansion-ratio" : "linear",
                           corrected ? "model = \"unified\": each side's linear Cp times the exact plane surface's "
                                       "(oblique shock or Prandtl-Meyer) over linear theory's at its own turning "
                                       "angle (1 as the angle -> 0)"
                                     : "model = \"linear\": linear supersonic lifting-surface theory"});
      MachSolution ms;
      try {
        ms = SolveMach(plane, s, mach);
        // Per unit α at α = β = 0: the plane's incidence V̂·n grows by n_z α.
        std::vector<double> per_alpha(ms.unit.size());
        for (std::size_t i = 0; i < per_alpha.size(); ++i) per_alpha[i] = plane.normal.z() * ms.unit[i];
        const engine::BodyLoads l = Integrate(plane, s, ms.mesh, per_alpha, {}, ref).total;
        d.CN_alpha = l.CN;
        d.Cm_alpha = l.Cm;
        d.xcp = std::abs(l.CN) > 1e-12 ? ref.moment_center.x() / ref.length - l.Cm / l.CN : 0.0;
      } catch (const engine::Error& e) {
        d.status = "failed";
        d.message = fmt::format("{} ([[surface]] at {})", e.what(), s.location);
      }
      out.derivatives.push_back(d);
      for (const auto& [alpha_deg, beta_deg] : job.flow.AnglesOf(mach, k)) {
        CaseResult r = StartCase(mach, alpha_deg, beta_deg, k, d);
        if (r.status != "ok") {
          out.cases.push_back(r);
          continue;
        }
        const double a = alpha_deg * kDeg, b = beta_deg * kDeg;
        // Incidence along the plane's normal, and a deflection's: rotating a surface by δ about its
        // span turns its normal n to n cos δ + x̂ sin δ, so its own incidence is
        // (V̂·n) cos δ + V̂_x sin δ.
        const Eigen::Vector3d v = engine::FlowDirectionOf(a, b).v;
        const double a_free = v.dot(plane.normal) * std::cos(delta), a_deflection = v.x() * std::sin(delta);
        try {
          // Each side's linear Cp (thickness ± half the lifting pressure), corrected by the exact
          // plane surface's over linear theory's at the side's own turning angle into the stream
          // (lower h' + a, upper h' − a); beyond a shock's detachment linear theory stands, said so.
          std::vector<double> normal(ms.unit.size()), axial(ms.unit.size());
          for (std::size_t i = 0; i < normal.size(); ++i) {
            const int c = SurfaceOf(ms.mesh.surface[i], s.count);
            const double incidence = a_free + OwnSign(c) * a_deflection;  // along the plane's normal
            const double lift = a_free * ms.unit[i] + a_deflection * ms.deflection[i];
            double lower = ms.thickness_cp[i] + 0.5 * lift, upper = ms.thickness_cp[i] - 0.5 * lift;
            if (corrected) {
              auto ratio = [&](double theta) {
                if (theta < engine::MaxWedgeDeflection(mach, job.flow.gamma))
                  return engine::WedgePressureRatio(mach, theta, job.flow.gamma);
                r.message = fmt::format(
                    "a surface turned {:.2f} deg into the stream is beyond its shock's "
                    "detachment at M {:g}: linear theory there, without the hypersonic correction",
                    theta / kDeg, mach);
                return 1.0;
              };
              lower *= ratio(ms.slope[i] + incidence);
              upper *= ratio(ms.slope[i] - incidence);
            }
            normal[i] = lower - upper;
            axial[i] = (lower + upper) * ms.slope[i];
          }
          const SurfaceLoads loads = Integrate(plane, s, ms.mesh, normal, axial, ref);
          engine::BodyLoads l = loads.total;
          engine::AddWindAxisLoads(l, a, b);
          r.CN = l.CN, r.CA = l.CA, r.CY = l.CY, r.CL = l.CL, r.CD = l.CD;
          r.Cm = l.Cm, r.Cn = l.Cn, r.Cl = l.Cl;
          r.CA_pressure = l.CA;
          r.xcp = std::abs(l.CN) > 1e-9 ? ref.moment_center.x() / ref.length - l.Cm / l.CN : d.xcp;
          for (int c = 0; c < s.count; ++c) {
            const engine::BodyLoads& lc = loads.per_surface[c];
            r.components.push_back({plane.names[c], lc.CN, lc.CA, lc.CY, lc.Cm, lc.Cn, lc.Cl, loads.hinge[c]});
          }
          if (r.message.empty() && std::abs(a_free) + std::abs(a_deflection) > std::sin(15 * kDeg))
            r.message = "incidence beyond 15 deg: thin-surface theory without leading-edge separation";
        } catch (const engine::Error& e) {
          r.status = "failed";
          r.message = e.what();
        }
        out.cases.push_back(r);
      }
    }
  }
  return out;
}

}  // namespace hypan::batch
