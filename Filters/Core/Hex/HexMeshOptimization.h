// Untangling and quality optimization of a hex mesh (vtkHTHexMesh: the grid mapped back
// into the shape), with the foldover-free energy of MapOptimization.h.
//
// Energy. E_eps(x) = sum_h sum_e w_he f_eps(J_he) with f_eps = mapEnergyDensity (MIPS +
// lambda times a volume term, regularized by eps; a barrier at eps = 0). For each hex
// the elements e are its 8 corner tets (the three edges at a corner, hexCorners) and its
// principal axes at the centre (the ninth determinant of the hex scaled Jacobian), so
// that positive elements are exactly a positive scaled Jacobian. J_he = E_he(x)
// E_he(r)^-1: the element's edges in the mesh against those in the reference r (the
// regular cell: the grid in the cuboid), r scaled uniformly so that its volume equals the
// mesh's. w_he: the element's share of the reference volume.
//
// Unknowns: every coordinate of every vertex that is neither fixed nor sliding; fixed
// vertices never move; sliding ones (HexSurface) move in their tangent plane and every
// trial point of the line search is put back onto the surface (project: a retraction), so
// that each step ends on the surface. The closest point of a triangulated surface has
// kinks at its edges (and the shape may have creases), so that sometimes no step along
// the surface decreases the energy: then the step is undone, the surface points stay for
// surfaceHoldSteps steps while the others move, and slide again after.
//
// Solver: Newton with the elements' Hessians projected onto the positive semidefinite
// matrices (mapEnergyDensity), a sparse Cholesky factorization per step, and a
// backtracking Armijo line search. (1) Untangling while an element is non-positive: eps
// continuation of Garanzha et al. 2021 (with D the least det J: eps_0 gives chi(D, eps_0)
// = initialChi; after each step sigma = max(1 - E_after / E_before, s), mu =
// (1 - sigma) chi(D, eps), eps = 2 sqrt(mu (mu - D)) when D < mu, else the barrier; s starts
// at minimumSigma, doubles after each full step up to 0.3, falls back after a shortened one).
// (2) With every element positive: eps = 0, no step makes an element non-positive, until
// the relative energy decrease stays below tolerance for two steps. Both share
// maxIterations. Should the result have more inverted hexes than the input (an
// untangling that did not finish), the input is returned.
#pragma once

#include "HexGrid.h"
#include "Status.h"

#include <functional>
#include <vector>

namespace ht
{
struct HexOptimizationOptions
{
  double lambda = 1.0;         // weight of the volume term
  double initialChi = 0.1;     // chi at the worst element for the first eps
  // Least relative decrease of chi at the worst element per step: it doubles after each
  // full Newton step (up to 0.3) and falls back after a shortened one.
  double minimumSigma = 0.1;
  int maxIterations = 100;     // Newton steps in all
  double tolerance = 1e-3;     // relative energy decrease at eps = 0 that ends the run
  int maxLineSearchHalvings = 30;
  // Steps the surface points stay put after no step along the surface passed the line
  // search (the interior moves meanwhile); then they slide again.
  int surfaceHoldSteps = 3;
};

struct HexOptimizationReport
{
  int hexes = 0;
  int freeVertices = 0;
  int iterations = 0;            // Newton steps taken
  int iterationsToUntangle = -1; // steps until every element was positive (-1: never; 0: it was)
  HexMeshQuality before, after;  // hexScaledJacobian over the hexes
  int nonPositiveBefore = 0, nonPositiveAfter = 0; // elements with det J <= 0
  double energyBefore = 0, energyAfter = 0;        // E_0 (infinite when an element is non-positive)
  bool restored = false;         // the result was worse than the input, which is returned
  // Times no step along the surface passed the line search and the surface points were
  // held for surfaceHoldSteps.
  int surfaceHeldSteps = 0;
  double seconds = 0;
};

// Surface points that slide: each Newton step moves them in their tangent plane, then
// project puts each back onto the surface (x in: the moved point, out: the closest point
// of the surface; normal out: the surface's normal there, any length and sign).
struct HexSurface
{
  std::vector<unsigned char> sliding; // #V: nonzero for a vertex that slides (unless fixed)
  std::function<void(Eigen::Vector3d& x, Eigen::Vector3d& normal)> project;
};

// hexes: #H by 8 (VTK_HEXAHEDRON order) with reference: #V by 3 (every hex positive in it);
// fixed: #V, nonzero for vertices that stay; points: #V by 3, in: the mesh (may be
// tangled), out: the optimized mesh. Fails on mismatched sizes, an index out of range, a
// hex that is not positive in the reference, a mesh of non-positive total volume, or
// cancellation (points then unchanged).
Status optimizeHexMesh(const Hexes& hexes, const Points& reference, const std::vector<unsigned char>& fixed,
  Points& points, HexOptimizationReport& report, const HexOptimizationOptions& options = {},
  const ProgressCallback& progress = {}, const HexSurface* surface = nullptr);
}
