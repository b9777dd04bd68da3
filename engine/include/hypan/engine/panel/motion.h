#pragma once
// Motions of the surface for the harmonic problem: a displacement field per unit generalized
// coordinate, h(X) e^{iωt}, sampled at the control points (docs/unsteady-linear.md).
//   h_hat = h / L_ref                      (the displacement over the reference length)
//   dh[c] = (ê_c·∇) h  (rigid motions: the exact 3-D derivative; modes: the linear interpolant
//           of the vertex values on each panel along the tangential part of ê_c, plus n_c times
//           the rotation of the normal δn = -Σ_t t (n·D_t h), so a rigid mode is exact)
// Rigid motions (body axes, docs/conventions.md):
//   pitch  θ: nose-up rotation about the y-parallel axis through (pivot_x, 0, 0), h = θ ŷ × (X - X_p)
//   plunge ζ: translation h = ζ L_ref ẑ (up)
//   yaw    ψ: nose-right rotation about the z-parallel axis through the pivot, h = -ψ ẑ × (X - X_p)
//   side   η: translation h = η L_ref ŷ (starboard)
#include <array>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hypan/engine/geometry/panels.h"
#include "hypan/engine/geometry/surface_mesh.h"

namespace hypan::engine {

struct MotionField {
  std::string name;
  std::vector<Eigen::Vector3d> h_hat;              // per panel
  std::array<std::vector<Eigen::Vector3d>, 3> dh;  // per panel, along x̂, ŷ, ẑ
  bool symmetric = true;                           // mirror-symmetric about y = 0: admissible on a half body
};

// The rigid motions per unit coordinate, h = t + ω × (X − X_p), X_p = (pivot, 0, 0)
// (docs/unsteady-linear.md): pitch θ nose-up ω = ŷ; plunge ζ = Z/L_ref, t = L_ref ẑ; yaw ψ
// nose-right ω = −ẑ; side η = Y/L_ref, t = L_ref ŷ; roll φ right-wing-down ω = −x̂. The one
// definition of their senses, for bodies and lifting surfaces.
struct RigidField {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero(), rotation = Eigen::Vector3d::Zero();
  bool symmetric = true;  // about y = 0 (pitch, plunge)
};
inline const std::vector<std::string>& RigidMotionNames() {
  static const std::vector<std::string> names{"pitch", "plunge", "yaw", "side", "roll"};
  return names;
}
// Throws InputError("motion") for a name not in RigidMotionNames().
RigidField RigidFieldOf(const std::string& name, double ref_length);
// Its field on the panels.
MotionField RigidMotion(const Panels& panels, const std::string& name, double pivot_x, double ref_length);

MotionField PitchMotion(const Panels& panels, double pivot_x, double ref_length);
MotionField PlungeMotion(const Panels& panels, double ref_length);
MotionField YawMotion(const Panels& panels, double pivot_x, double ref_length);
MotionField SideMotion(const Panels& panels, double ref_length);
MotionField RollMotion(const Panels& panels, double ref_length);

// An elastic (or any) mode from displacements at the mesh vertices, in mesh length units per
// unit generalized coordinate. `panels` must be MakePanels(mesh). Throws InputError("mode") if
// the counts differ or a value is not finite.
MotionField VertexMotion(const SurfaceMesh& mesh, const Panels& panels, const std::string& name,
                         const std::vector<Eigen::Vector3d>& displacement, double ref_length);

// Mode files: CSV rows "vertex, dx, dy, dz" (0-based vertex index, a header line allowed, every
// vertex once), or a Nastran punch/f06-style eigenvector table ("GRID_ID T1 T2 T3 ..." with grid
// ids 1-based matching the vertex order). Throws InputError naming the file and line.
std::vector<Eigen::Vector3d> ReadModeFile(const std::string& path, std::size_t vertices);
// The rows of a mode file in either form above, ids as written (`nastran`: the table was a
// Nastran one, its ids grid ids), in the file's order; `what` names the id in messages. Throws
// InputError naming the file and line for a malformed row; duplicates are the caller's to refuse.
struct ModeRow {
  long id = 0;
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
  int line = 0;
};
struct ModeTable {
  bool nastran = false;
  std::vector<ModeRow> rows;
};
ModeTable ReadModeTable(const std::string& path, const char* what);

// The mode file opened for reading; throws InputError("mode") naming it when it is missing, not a
// regular file (a device would be read forever) or unreadable.
std::ifstream OpenModeFile(const std::string& path);

}  // namespace hypan::engine
