#pragma once
// Panels that face the stream too steeply for the linear and the unified model (flat faces,
// spherical caps, steep shoulders): beyond the half-angle at which a cone's shock detaches at
// the free-stream Mach number there is no local cone, and no equivalent Mach number keeps such a
// panel subinclined. Their flow is a blunt body's, with a detached shock; they get the local
// modified Newtonian pressure (Lees) and carry no singularity (docs/blunt-bodies.md).
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hypan/engine/geometry/panels.h"

namespace hypan::engine {

enum class BluntFaceModel {
  kNone,               // no blunt-face panels: such a panel fails the case (superinclined)
  kModifiedNewtonian,  // Cp = Cp_max sin²θ, Cp_max behind a normal shock (Lees)
  kNewtonian,          // Cp = 2 sin²θ (Newton: the hypersonic limit of a thin shock layer)
};

// "modified-newtonian", "newtonian", "none"; throws InputError("blunt_faces") otherwise.
BluntFaceModel BluntFaceModelOf(const std::string& name);
// Its name, as BluntFaceModelOf reads it.
std::string BluntFaceModelName(BluntFaceModel model);

// 1 for the active panels whose forward-facing slope asin(-n_x) exceeds the detachment
// half-angle of a cone at `mach` (gamma); none for kNone.
std::vector<char> BluntFacePanels(const Panels& panels, std::span<const char> active, double mach, double gamma,
                                  BluntFaceModel model);

// The spherical cap a blunt face lies on, if it lies on one: the sphere fitted (least squares) to
// the vertices of the blunt-face panels, accepted when they are not coplanar and every one lies
// within kSphericalCapTolerance of it.
struct SphericalCap {
  bool found = false;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;
  std::size_t added = 0;  // panels it added to the blunt faces
};

// Vertex distance from the fitted sphere, relative to its radius, within which a vertex is on the
// cap: well above the rounding of a single-precision STL (6e-8 of a coordinate, so 6e-5 R on a
// body 1000 radii from its origin), well below the 2.5e-2 R by which the first ring of a cone
// tangent to the cap leaves it when the ring is a quarter of the radius long.
inline constexpr double kSphericalCapTolerance = 1e-4;

// Below the detachment half-angle a spherical cap's flow is still the blunt body's: it came
// through the strong part of a detached shock and expands from the stagnation point, so a tangent
// cone (an attached shock at the panel's own slope) overstates its pressure. Adds to `blunt` every
// active, upstream-facing panel whose vertices all lie on the blunt faces' sphere with its normal
// pointing away from the centre; returns the sphere and the count (docs/blunt-bodies.md).
SphericalCap ExtendOverSphericalCap(const Panels& panels, std::span<const char> active, std::vector<char>& blunt);

// The stagnation pressure coefficient the model uses at `mach`.
double NewtonianCpMax(BluntFaceModel model, double mach, double gamma);

// Newtonian pressure on a panel of outward normal n in a unit free stream v: Cp = cp_max s²
// with s = max(0, -n·v) (the shadow, s <= 0, has Cp = 0), and dCp/dv = -2 cp_max s n.
struct NewtonianPressure {
  double cp = 0;
  double slope = 0;  // dCp/ds = 2 cp_max s (0 in the shadow)
};
NewtonianPressure NewtonianCp(double cp_max, double sin_inclination);

}  // namespace hypan::engine
