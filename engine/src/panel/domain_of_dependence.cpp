#include "hypan/engine/panel/domain_of_dependence.h"

#include <atomic>
#include <exception>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include "hypan/engine/core/errors.h"
#include "hypan/kernels/mach_cone.h"

namespace hypan::engine {
namespace {

using kernels::MachCone;
using kernels::Point3;

// BVH nodes built by Embree's callbacks in its thread-local memory (owned by the RTCBVH).
struct Node {
  bool leaf;
  unsigned first = 0, count_below = 0;  // this subtree's panels: dfs_prims[first, first + count_below)
};
struct InnerNode : Node {
  unsigned count = 0;
  Node* child[4] = {nullptr, nullptr, nullptr, nullptr};
  Point3 lo[4], hi[4];
};
struct LeafNode : Node {
  unsigned count = 0;
  unsigned prim[4];
};
constexpr unsigned kMaxLeafSize = 4;
constexpr unsigned kMaxDepth = 64;
constexpr int kStackSize = 3 * kMaxDepth + 2;  // a 4-wide tree pushes at most 3 per level

void* CreateInner(RTCThreadLocalAllocator alloc, unsigned, void*) {
  void* mem = rtcThreadLocalAlloc(alloc, sizeof(InnerNode), 16);
  auto* n = new (mem) InnerNode();
  n->leaf = false;
  return n;
}
void SetChildren(void* node, void** children, unsigned count, void*) {
  auto* n = static_cast<InnerNode*>(node);
  n->count = count;
  for (unsigned i = 0; i < count; ++i) n->child[i] = static_cast<Node*>(children[i]);
}
void SetBounds(void* node, const RTCBounds** bounds, unsigned count, void*) {
  auto* n = static_cast<InnerNode*>(node);
  for (unsigned i = 0; i < count; ++i) {
    n->lo[i] = {bounds[i]->lower_x, bounds[i]->lower_y, bounds[i]->lower_z};
    n->hi[i] = {bounds[i]->upper_x, bounds[i]->upper_y, bounds[i]->upper_z};
  }
}
void* CreateLeaf(RTCThreadLocalAllocator alloc, const RTCBuildPrimitive* prims, size_t count, void*) {
  void* mem = rtcThreadLocalAlloc(alloc, sizeof(LeafNode), 16);
  auto* n = new (mem) LeafNode();
  n->leaf = true;
  n->count = static_cast<unsigned>(count);
  for (size_t i = 0; i < count; ++i) n->prim[i] = prims[i].primID;
  return n;
}

float Down(double v) { return std::nextafter(static_cast<float>(v), -std::numeric_limits<float>::infinity()); }
float Up(double v) { return std::nextafter(static_cast<float>(v), std::numeric_limits<float>::infinity()); }

}  // namespace

struct DomainOfDependence::Impl {
  DodMethod method;
  double B = 0, tol = 0;
  Eigen::Matrix3d wind;
  std::vector<Point3> a, b, c;      // triangle vertices in wind axes
  std::vector<Point3> lo, hi;       // their boxes (double)
  std::vector<unsigned> dfs_prims;  // panels in depth-first leaf order
  RTCDevice device = nullptr;
  RTCBVH bvh = nullptr;
  Node* root = nullptr;

  ~Impl() {
    if (bvh) rtcReleaseBVH(bvh);
    if (device) rtcReleaseDevice(device);
  }

  bool Hit(const MachCone& cone, unsigned i) const {
    return kernels::BoxIntersectsCone(cone, lo[i], hi[i]) && kernels::TriangleIntersectsCone(cone, a[i], b[i], c[i]);
  }

  void BuildBvh() {
    device = rtcNewDevice("threads=1");
    if (!device) throw NumericalError("Embree: rtcNewDevice failed");
    bvh = rtcNewBVH(device);
    std::vector<RTCBuildPrimitive> prims(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      // Float boxes rounded outward, so Embree's single precision never loses a panel.
      prims[i] = {Down(lo[i].x), Down(lo[i].y), Down(lo[i].z), 0u,
                  Up(hi[i].x),   Up(hi[i].y),   Up(hi[i].z),   static_cast<unsigned>(i)};
    }
    RTCBuildArguments args = rtcDefaultBuildArguments();
    args.byteSize = sizeof(args);
    args.buildQuality = RTC_BUILD_QUALITY_MEDIUM;
    args.maxBranchingFactor = 4;
    args.maxLeafSize = kMaxLeafSize;
    args.maxDepth = kMaxDepth;
    args.bvh = bvh;
    args.primitives = prims.data();
    args.primitiveCount = prims.size();
    args.primitiveArrayCapacity = prims.size();
    args.createNode = CreateInner;
    args.setNodeChildren = SetChildren;
    args.setNodeBounds = SetBounds;
    args.createLeaf = CreateLeaf;
    root = static_cast<Node*>(rtcBuildBVH(&args));
    if (!root)
      throw NumericalError(fmt::format("Embree: rtcBuildBVH failed ({})", static_cast<int>(rtcGetDeviceError(device))));
    dfs_prims.clear();
    dfs_prims.reserve(a.size());
    NumberSubtrees(root);
  }

  // Lists the panels in depth-first leaf order, so every subtree owns one contiguous range.
  void NumberSubtrees(Node* n) {
    n->first = static_cast<unsigned>(dfs_prims.size());
    if (n->leaf) {
      const auto* l = static_cast<const LeafNode*>(n);
      dfs_prims.insert(dfs_prims.end(), l->prim, l->prim + l->count);
    } else {
      auto* in = static_cast<InnerNode*>(n);
      for (unsigned k = 0; k < in->count; ++k) NumberSubtrees(in->child[k]);
    }
    n->count_below = static_cast<unsigned>(dfs_prims.size()) - n->first;
  }

  // Traverses the BVH. A box wholly inside the (convex) cone takes its whole subtree — one
  // contiguous range of dfs_prims — without further tests. Hits are marked in a bitmap so that
  // the result comes out in ascending panel order without sorting.
  void QueryBvh(const MachCone& cone, std::vector<std::uint64_t>& marks, std::vector<int>& out) const {
    auto mark = [&](unsigned prim) { marks[prim >> 6] |= std::uint64_t{1} << (prim & 63); };
    const Node* stack[kStackSize];
    int top = 0;
    stack[top++] = root;
    while (top > 0) {
      const Node* n = stack[--top];
      if (n->leaf) {
        const auto* l = static_cast<const LeafNode*>(n);
        for (unsigned k = 0; k < l->count; ++k)
          if (Hit(cone, l->prim[k])) mark(l->prim[k]);
        continue;
      }
      const auto* in = static_cast<const InnerNode*>(n);
      for (unsigned k = 0; k < in->count; ++k) {
        if (!kernels::BoxIntersectsCone(cone, in->lo[k], in->hi[k])) continue;
        if (BoxInsideCone(cone, in->lo[k], in->hi[k])) {  // the whole subtree, no more tests
          const Node* c = in->child[k];
          for (unsigned i = c->first; i < c->first + c->count_below; ++i) mark(dfs_prims[i]);
        } else {
          stack[top++] = in->child[k];
        }
      }
    }
    for (std::size_t w = 0; w < marks.size(); ++w) {
      for (std::uint64_t bits = marks[w]; bits; bits &= bits - 1)
        out.push_back(static_cast<int>(w * 64 + static_cast<unsigned>(__builtin_ctzll(bits))));
      marks[w] = 0;
    }
  }

  // The convex cone contains the box iff it contains the corner that is farthest from the axis
  // at the downstream face (smallest xi, largest rho).
  static bool BoxInsideCone(const MachCone& cone, const Point3& lo, const Point3& hi) {
    const double xi = cone.apex.x - hi.x;
    if (xi < 0) return false;
    const double dy = std::max(std::abs(lo.y - cone.apex.y), std::abs(hi.y - cone.apex.y));
    const double dz = std::max(std::abs(lo.z - cone.apex.z), std::abs(hi.z - cone.apex.z));
    return xi * xi >= cone.B * cone.B * (dy * dy + dz * dz);
  }

  void QueryBrute(const MachCone& cone, std::vector<int>& out) const {
    for (unsigned i = 0; i < a.size(); ++i)
      if (Hit(cone, i)) out.push_back(static_cast<int>(i));
  }
};

DomainOfDependence::DomainOfDependence(const Panels& p, const FreeStream& fs, DodMethod method,
                                       double relative_tolerance)
    : impl_(std::make_unique<Impl>()) {
  if (!(fs.mach > 1.0)) throw InputError("mach", fmt::format("Mach-cone queries need M > 1 (got {})", fs.mach));
  Impl& s = *impl_;
  s.method = method;
  s.B = std::sqrt(fs.mach * fs.mach - 1.0);
  s.wind = WindAxes(fs.alpha, fs.beta);
  const std::size_t n = p.count;
  s.a.resize(n);
  s.b.resize(n);
  s.c.resize(n);
  s.lo.resize(n);
  s.hi.resize(n);
  Eigen::Vector3d bmin = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), bmax = -bmin;
  auto wind = [&](const Eigen::Vector3d& v) {
    const Eigen::Vector3d w = s.wind * v;
    return Point3{w.x(), w.y(), w.z()};
  };
  for (std::size_t i = 0; i < n; ++i) {
    s.a[i] = wind(p.Vertex(i, 0));
    s.b[i] = wind(p.Vertex(i, 1));
    s.c[i] = wind(p.Vertex(i, 2));
    s.lo[i] = {std::min({s.a[i].x, s.b[i].x, s.c[i].x}), std::min({s.a[i].y, s.b[i].y, s.c[i].y}),
               std::min({s.a[i].z, s.b[i].z, s.c[i].z})};
    s.hi[i] = {std::max({s.a[i].x, s.b[i].x, s.c[i].x}), std::max({s.a[i].y, s.b[i].y, s.c[i].y}),
               std::max({s.a[i].z, s.b[i].z, s.c[i].z})};
    for (int k = 0; k < 3; ++k) {
      bmin = bmin.cwiseMin(p.Vertex(i, k));
      bmax = bmax.cwiseMax(p.Vertex(i, k));
    }
  }
  s.tol = n ? relative_tolerance * (bmax - bmin).norm() : 0.0;
  if (method == DodMethod::kEmbreeBvh && n > 0) s.BuildBvh();
}

DomainOfDependence::~DomainOfDependence() = default;
DomainOfDependence::DomainOfDependence(DomainOfDependence&&) noexcept = default;
DomainOfDependence& DomainOfDependence::operator=(DomainOfDependence&&) noexcept = default;

double DomainOfDependence::tolerance() const { return impl_->tol; }

DodResult DomainOfDependence::Query(std::span<const Eigen::Vector3d> points) const {
  const Impl& s = *impl_;
  std::vector<std::vector<int>> per_point(points.size());
  // An exception may not leave an OpenMP region (std::terminate): the first one (an allocation
  // failure on a problem too large) is kept and rethrown after it.
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
#pragma omp parallel
  {
    std::vector<std::uint64_t> marks;
    try {
      marks.assign((s.a.size() + 63) / 64, 0);  // per-thread hit bitmap
    } catch (...) {
#pragma omp critical(hypan_dod_failure)
      if (!failure) failure = std::current_exception();
      failed = true;
    }
#pragma omp for schedule(dynamic, 16)
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (s.a.empty() || failed) continue;
      try {
        const Eigen::Vector3d w = s.wind * points[i];
        const MachCone cone = MachCone::Upstream({w.x(), w.y(), w.z()}, s.B, s.tol);
        if (s.method == DodMethod::kEmbreeBvh)
          s.QueryBvh(cone, marks, per_point[i]);
        else
          s.QueryBrute(cone, per_point[i]);
      } catch (...) {
#pragma omp critical(hypan_dod_failure)
        if (!failure) failure = std::current_exception();
        failed = true;
      }
    }
  }
  if (failure) std::rethrow_exception(failure);
  // The lists side by side, copied (and freed) in parallel: the points' offsets first.
  DodResult r;
  r.offsets.resize(points.size() + 1);
  for (std::size_t i = 0; i < points.size(); ++i) r.offsets[i + 1] = r.offsets[i] + per_point[i].size();
  r.panels.resize(r.offsets.back());  // uninitialised (large_array.h): every entry is copied below
  const auto count = static_cast<std::ptrdiff_t>(points.size());
#pragma omp parallel for schedule(dynamic, 64)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    auto& v = per_point[static_cast<std::size_t>(i)];
    std::copy(v.begin(), v.end(),
              r.panels.begin() + static_cast<std::ptrdiff_t>(r.offsets[static_cast<std::size_t>(i)]));
    std::vector<int>().swap(v);
  }
  return r;
}

DodResult DomainOfDependence::QueryMirrorImages(std::span<const Eigen::Vector3d> points) const {
  std::vector<Eigen::Vector3d> mirrored(points.begin(), points.end());
  for (auto& p : mirrored) p.y() = -p.y();
  return Query(mirrored);
}

}  // namespace hypan::engine
