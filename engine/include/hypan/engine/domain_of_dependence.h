#pragma once
// Mach-cone domain of dependence: for each receiving point, the panels lying wholly or partly in
// its upstream Mach cone (kernels/mach_cone.h is the one predicate). Two implementations with
// identical results: an Embree BVH (rtcBuildBVH) with an exact cone-versus-box traversal, and
// brute force over all panels, the test reference. Embree stays inside the .cpp.
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "hypan/engine/large_array.h"
#include "hypan/engine/panels.h"

namespace hypan::engine {

struct FreeStream {
  double mach = 2.0;
  double alpha = 0.0;  // [rad], nose-up positive
  double beta = 0.0;   // [rad], wind from starboard positive
};

// The free-stream direction V/|V| = (cos α cos β, -sin β, sin α cos β) (docs/conventions.md) and
// its derivatives in α and β, in body axes; In(axes) maps all three to other axes.
struct FlowDirection {
  Eigen::Vector3d v, dv_alpha, dv_beta;
  FlowDirection In(const Eigen::Matrix3d& axes) const { return {axes * v, axes * dv_alpha, axes * dv_beta}; }
};
FlowDirection FlowDirectionOf(double alpha, double beta);

// Axes with x' along `direction` (any length > 0): rows x' = direction/|direction|, z' along
// x' × ŷ (ẑ when direction is along ŷ), y' = z' × x', in the current coordinates. A direction in
// the plane y = 0 gives a rotation about ŷ (a half body stays on y >= 0); x̂ gives the identity.
// Rotating the panels by it (RotatedPanels) makes `direction` the compressibility axis.
Eigen::Matrix3d AxesAlong(const Eigen::Vector3d& direction);

// Rows: wind-axis unit vectors in body axes, AxesAlong the free-stream direction.
Eigen::Matrix3d WindAxes(double alpha, double beta);

enum class DodMethod { kEmbreeBvh, kBruteForce };

// Compressed rows: the panels of point i are panels[offsets[i] .. offsets[i+1]), ascending.
struct DodResult {
  std::vector<std::size_t> offsets{0};
  LargeVector<int> panels;
  std::span<const int> Of(std::size_t point) const {
    return {panels.data() + offsets[point], offsets[point + 1] - offsets[point]};
  }
};

class DomainOfDependence {
 public:
  // relative_tolerance times the mesh's bounding-box diagonal is the apex shift of every cone.
  DomainOfDependence(const Panels& panels, const FreeStream& stream,
                     DodMethod method = DodMethod::kEmbreeBvh, double relative_tolerance = 1e-10);
  ~DomainOfDependence();
  DomainOfDependence(DomainOfDependence&&) noexcept;
  DomainOfDependence& operator=(DomainOfDependence&&) noexcept;

  // Receiving points in body axes; OpenMP over points.
  DodResult Query(std::span<const Eigen::Vector3d> points) const;
  // For half-body panels: the panels whose mirror images (across y = 0) lie in each point's
  // cone, i.e. the panels in the cone of the mirrored point — the free stream must then be
  // symmetric too (beta = 0), which the constructor does not know; callers check.
  DodResult QueryMirrorImages(std::span<const Eigen::Vector3d> points) const;
  double tolerance() const;  // the apex shift [body length units]

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hypan::engine
