#pragma once
// Modes of lifting surfaces given at points (a structural model's grid points and their
// displacements per unit generalized coordinate), carried onto the surface quads by the infinite
// plate spline (kernels/plate_spline.h) of the displacement normal to the surface's plane
// (docs/lifting-surfaces.md, "Modes"). Only the normal displacement w = h·n moves a thin surface
// at first order; its incidence is a = −(ik/L + ∂/∂x) w, as for the rigid motions.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hypan/engine/lifting/planar_lifting_surface.h"
#include "hypan/kernels/plate_spline.h"

namespace hypan::engine {

struct PointMode {
  std::string file;
  std::vector<Eigen::Vector3d> point, displacement;  // body axes, mesh length units
  std::vector<int> line;                             // the file's line of each point
};

// Rows "x, y, z, dx, dy, dz" (commas or blanks; '#' comments; one header line allowed). Throws
// InputError("mode") naming the file and line for anything else, fewer than three points or more
// than kMaxModePoints.
inline constexpr std::size_t kMaxModePoints = 5000;  // the spline's dense system (200 MB)
PointMode ReadPointModeFile(const std::string& path);

// A structural model's mode: the points are the GRID cards of the Nastran bulk-data file `grids`
// (engine::ReadNastranGrids, basic system), each one's displacement the row of its grid id in the
// table `file` (a Nastran punch/f06 eigenvector table or CSV rows "grid, dx, dy, dz";
// engine::ReadModeTable); ids in the table that are not in `grids` (other parts of the model) are
// skipped. Throws InputError naming the file and line for a GRID without a displacement, a grid
// given twice, or fewer than three or more than kMaxModePoints points.
PointMode ReadGridMode(const std::string& file, const std::string& grids);

// A mode given over several planforms of one plane (tandem surfaces) split into each one's points,
// as a structural model splines each surface to its own grids: a point belongs to the planform
// nearest it in the plane (x, X·span_dir), the one it lies on if any. Throws InputError("mode")
// naming the file and `names[k]` when a planform gets fewer than three points.
std::vector<PointMode> SplitModeByPlanform(const PointMode& mode, const std::vector<Planform>& planforms,
                                           const Eigen::Vector3d& span_dir, const std::vector<std::string>& names);

// The spline of a mode's normal displacement over one plane of surfaces (points projected onto
// it: chordwise x, span coordinate X·span_dir), fitted once and evaluated on each Mach number's
// layout.
struct PlaneModeField {
  std::vector<double> w, dw_dx;  // per surface quad, at its centroid: h·n and ∂(h·n)/∂x
};
class PlaneModeSpline {
 public:
  // Throws InputError("mode") naming the file when the points cannot carry a spline (two at one
  // place in the plane, all on one line: a beam model needs points across the chord too) or do not
  // reach across the planform's span (the spline would extrapolate over a surface; chordwise it
  // may, as a wing box's spars seldom reach the edges). `surface` names the plane in messages.
  PlaneModeSpline(const PointMode& mode, const Planform& planform, const Eigen::Vector3d& span_dir,
                  const Eigen::Vector3d& normal, const std::string& surface);
  PlaneModeField On(const LiftingSurfaceMesh& mesh) const;

 private:
  kernels::InfinitePlateSpline spline_;
};

}  // namespace hypan::engine
