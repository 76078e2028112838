// As-rigid-as-possible surface deformation with soft positional constraints
// (Sorkine & Alexa 2007, "As-Rigid-As-Possible Surface Modeling").
//
// Used after the direct transfer has moved every vertex of an interior surface to a
// target position that carries artifacts: the result stays close to the targets while
// each vertex's one-ring stays as close as possible to a rotated copy of its rest shape.
//
// Energy minimised over the positions x (#V by 3) and one rotation R_i per vertex:
//
//   E(x, R) = sum_i sum_{j in N(i)} w_ij |(x_i - x_j) - R_i (p_i - p_j)|^2
//           + lambda * sum_i |x_i - t_i|^2
//
//   p       rest positions (#V by 3), the surface given to arapPrecompute
//   t       constraint targets (#V by 3), given to arapSolve
//   N(i)    the vertices sharing an edge with i; every edge appears twice, once from
//           each end, so each end's rotation sees it
//   w_ij    cotangent weight 1/2 (cot a_ij + cot b_ij), summed over the triangles of the
//           edge; see "Weights" below
//   lambda  positionalWeight * mean(L_ii), with L the weighted graph Laplacian
//           (L_ii = sum_j w_ij, L_ij = -w_ij: positive semi-definite convention)
//
// Weights. Cotangent weights are negative across edges opposite obtuse angles summing to
// more than pi, and a negative weight makes the quadratic in x indefinite, so the global
// step would no longer be a minimiser and the energy could grow. Every edge weight is
// therefore clamped from below to arapMinimumWeight (weights are dimensionless, so an
// absolute floor is scale-free). A triangle whose area is zero to rounding contributes 0
// to its edges instead of an infinite cotangent. ArapPrecomputed::clampedEdgeCount says
// how many edges were clamped.
//
// Positional weight. Cotangent weights do not change under uniform scaling and both
// terms of E scale with length^2, so the minimiser is scale-invariant for any fixed
// lambda. Multiplying by the mean Laplacian diagonal makes positionalWeight relative to
// the typical stiffness of a vertex's edges, so one value behaves alike on meshes of
// different connectivity: positionalWeight = 1 means a vertex's spring to its target is
// as stiff as the sum of its edge weights on an average vertex. Large values (1e8) pin
// the result to the targets; small values (1e-3) let rigidity dominate.
//
// Iterations alternate a local step (each R_i is the best rotation for its one-ring: from
// the SVD of the weighted covariance S_i = sum_j w_ij (p_i - p_j)(x_i - x_j)^T with the
// reflection fix, see bestFitRotation) and a global step, the exact minimiser of E over x
// for those rotations:
//
//   (2 L + lambda I) x = b,   b_i = sum_j w_ij (R_i + R_j)(p_i - p_j) + lambda t_i
//
// (the 2 is because each edge is counted from both ends). The matrix does not depend on
// the rotations or the targets, so it is factored once in arapPrecompute. Neither step can
// raise E, so the energy never increases. lambda > 0 makes the matrix positive definite
// even for several connected components or vertices used by no triangle (those vertices
// have no edges and simply land on their targets).
#pragma once

#include "Mesh.h"
#include "Status.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace ht
{
// Floor applied to every cotangent edge weight (see "Weights" above).
constexpr double arapMinimumWeight = 1e-8;

struct ArapOptions
{
  // Relative weight of the positional term; lambda = positionalWeight * mean(L_ii).
  // Must be finite and > 0.
  double positionalWeight = 1.0;
  // Local/global iterations run by arapSolve; >= 0 (0 returns the initial positions).
  int iterations = 5;
};

// The factored global system (a fill-reducing permutation and Eigen's SimplicialLDLT),
// kept opaque so that solver headers and HT_HAVE_CHOLMOD do not leak into this header.
struct ArapFactorization;

// Everything arapSolve needs that depends on the rest surface only. Copies share the
// (read-only) factorization, and arapSolve only reads it, so one precomputation can serve
// several solves, also concurrently. Directed edges of vertex i occupy [ringStart[i], ringStart[i+1]) of the ring* arrays,
// neighbours in increasing order.
struct ArapPrecomputed
{
  ArapOptions options;
  Points rest;                    // #V by 3 rest positions p
  std::vector<int> ringStart;     // #V+1 offsets into the ring arrays
  std::vector<int> ringNeighbor;  // #E directed edges: the neighbour j of each (i,j)
  std::vector<double> ringWeight; // #E clamped cotangent weights w_ij (= w_ji)
  Points restLaplacian;           // #V by 3, sum_j w_ij (p_i - p_j) = (L p)_i
  double lambda = 0.0;            // absolute positional weight (see the top of this file)
  double meanLaplacianDiagonal = 0.0;
  int clampedEdgeCount = 0;       // undirected edges whose weight was raised to the floor
  std::shared_ptr<const ArapFactorization> factorization; // of 2 L + lambda I
};

// Checks the surface (non-empty, finite coordinates, triangle indices in range) and the
// options, computes the cotangent weights and one-rings and factors 2 L + lambda I.
// rest: #V by 3 points and #F by 3 triangles; orientation does not matter.
Status arapPrecompute(const SurfaceMesh& rest, const ArapOptions& options, ArapPrecomputed& out);

struct ArapResult
{
  Points positions; // #V by 3 deformed positions after options.iterations iterations
  // options.iterations + 1 entries: entry 0 is E of `initial`, entry k is E after
  // iteration k. Each entry is min over the rotations of E(x_k, R), i.e. the energy of
  // the positions themselves with their best-fitting rotations, so the entries are
  // comparable with arapEnergy and never increase (up to rounding).
  std::vector<double> energyPerIteration;
  // #V rigidity energy of each vertex's one-ring at the end,
  // sum_j w_ij |(x_i - x_j) - R_i (p_i - p_j)|^2 with the best R_i. Its sum plus the
  // positional term is the last entry of energyPerIteration.
  Eigen::VectorXd vertexEnergy;
};

// Runs pre.options.iterations local/global iterations starting from `initial`.
// constraintTargets: #V by 3 targets t; initial: #V by 3 starting positions (often the
// targets themselves). Both must be finite. progress is called before each iteration and
// once more with fraction 1 at the end; returning false cancels (out is then empty).
Status arapSolve(const ArapPrecomputed& pre, const Points& constraintTargets, const Points& initial,
  ArapResult& out, const ProgressCallback& progress = {});

// E(positions, R) with the best rotations for `positions`, the quantity recorded in
// ArapResult::energyPerIteration. Returns NaN when pre is not a successful
// precomputation or the row counts differ from pre.rest.
double arapEnergy(const ArapPrecomputed& pre, const Points& positions, const Points& targets);

// The rotation R (det R = +1) maximising trace(R * covariance), i.e. minimising
// sum_j w_j |d_j - R e_j|^2 for covariance = sum_j w_j e_j d_j^T (rest e, deformed d).
// With covariance = U S V^T it is V U^T, the column of the smallest singular value
// flipped when that would be a reflection. Computed with Horn's quaternion method, which
// gives the same rotation several times faster, and with the SVD itself when the optimum
// is (nearly) not unique: rank-one covariances, or a reflection with sigma2 ~ sigma3; then
// it is one of the optimal rotations. A zero covariance gives the identity.
Eigen::Matrix3d bestFitRotation(const Eigen::Matrix3d& covariance);
}
