#pragma once
// Harmonic (frequency-domain) influence of the source panels on the control points, in the
// steady domain-of-dependence pattern (docs/unsteady-linear.md). Panel j carries the source
// density σ_j exp(-iλ(x_Q - x_j)) (x_j: its centroid), so the phase of the kernel
// cos(μR)/R exp(-iλ(x_P - x_Q)) leaves the panel integral, and
//   φ_ij = -(1/2π) e^{-iλ(x_i - x_j)} Ψ_j(P_i),   ∇φ_ij = -(1/2π) e^{-iλ(x_i - x_j)} (∇Ψ_j - iλ x̂ Ψ_j),
// with Ψ = ∫∫ cos(μR)/R dS from kernels/harmonic_influence.h, λ = k M²/β², μ = k M/β² (k per
// unit length of the mesh). At k = 0 this is the steady assembly. The pattern, and so the block
// structure, is the steady one: BlockTriangularSolverT<Complex> solves it.
#include <complex>
#include <cstddef>
#include <span>

#include "hypan/engine/block_solver.h"
#include "hypan/engine/cone_linear.h"
#include "hypan/engine/domain_of_dependence.h"
#include "hypan/engine/large_array.h"
#include "hypan/engine/panels.h"
#include "hypan/kernels/harmonic_influence.h"

namespace hypan::engine {

using Complex = std::complex<double>;

struct HarmonicInfluence {
  // w_i·v_ij per unit σ_j in the steady pattern (BuildInfluencePattern); passive rows hold 1 on
  // the diagonal. t1_i·v_ij, t2_i·v_ij and φ_ij in the same pattern.
  SparseRowsT<Complex> normalwash;
  LargeVector<Complex> tangent1, tangent2, potential;
  std::size_t evaluations = 0;  // (panel, point) pairs
  std::size_t triangles = 0;    // sub-triangles integrated over all pairs
};

// `k_per_length`: the reduced frequency over the reference length, ω/V in mesh units.
HarmonicInfluence AssembleHarmonicInfluence(const Panels& panels, std::span<const char> active, double mach,
                                            LinearBoundaryCondition bc, double k_per_length,
                                            const kernels::HarmonicKernelOptions& kernel = {},
                                            DodMethod method = DodMethod::kEmbreeBvh);

}  // namespace hypan::engine
