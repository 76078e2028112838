// Foldover-free repair of the parameter-space positions of the cuboid map: the elliptic
// untangling of Garanzha, Kaporin, Kudryavtseva, Protais, Ray and Sokolov 2021
// ("Foldover-free maps in 50 lines of code"), written here from the paper's idea.
//
// Unknowns. Coordinate k of vertex i is fixed when its patch mask has a patch of axis k
// (front/back: k = 0, left/right: k = 1, top/bottom: k = 2), at scales[k] on front/left/top
// and at 0 on back/right/bottom; all other coordinates are free. So patch vertices slide
// within their face plane, border vertices along their cuboid edge line, corners stay.
// Fixed coordinates are set to exactly these values and never change.
//
// Energy. E_eps(x) = sum_t w_t f_eps(J_t), over the tets of the working region (below),
//   f_eps(J) = (tr(J^T J) / 3) / chi(det J, eps)^(2/3) + lambda (det J^2 + 1) / chi(det J, eps),
//   chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2,
// w_t = source volume of t divided by the working region's total. chi is a smooth positive
// stand-in for det J, so E_eps is finite on tangled maps too; as eps -> 0 it becomes the
// barrier MIPS-plus-volume energy of the untangled map (3D MIPS / 3 and a volume term,
// both minimal at a rotation).
//
// Reference shape. J_t maps the source tet, scaled uniformly by
// s = (scales[0] scales[1] scales[2] / source volume)^(1/3), onto the parameter tet. For
// the cuboid map s = 1 (the scales multiply to the solid's volume), and in general s makes
// the mean det J one, which is where the volume term is minimal. The ideal tet is thus the
// source tet itself: the repair keeps the harmonic map's similarity to the solid rather
// than making tets regular.
//
// Iterations (the paper's schedule). With D = min_t det J_t over the region:
//   eps_0 from chi(D_0, eps_0) = initialChi (when D_0 < initialChi; else eps_0 = minEpsilon);
//   per outer iteration: minimize E_eps by L-BFGS (Armijo backtracking line search);
//   sigma = max(1 - E_after / E_before, 0.1), mu = (1 - sigma) chi(D, eps),
//   eps = 2 sqrt(mu (mu - D)) when D < mu (that makes chi(D, eps) = mu), else minEpsilon.
// It stops as soon as the exact orientation predicate finds no tet of the region
// inverted or flat, after polishIterations further outer iterations that keep it so.
//
// Working region. Only vertices within regionRings vertex rings of the tangled tets are
// unknowns (-1: all vertices); the energy runs over the tets that touch them, so the rest
// of the map is left exactly as it was. When the inverted count has not dropped for
// stallIterations outer iterations the region grows by doubling its rings, up to the
// whole mesh.
//
// Flat by construction (FlatElements.h). Such tets have det J = 0 for every choice of the
// free coordinates; they are left out of the energy and of the inverted count and are
// reported in excludedFlat. Split them first with splitFlatByConstruction.
#pragma once

#include "Mesh.h"
#include "Status.h"

#include <vector>

namespace ht
{
struct UntangleOptions
{
  int maxOuterIterations = 300; // eps updates per stage
  int maxInnerIterations = 10;  // L-BFGS iterations per eps
  int history = 8;              // L-BFGS correction pairs
  double lambda = 1.0;          // weight of the volume term
  double initialEpsilon = 1.0;  // the least first eps
  double initialChi = 0.1;      // chi at the worst element for the first eps
  double minimumSigma = 0.1;    // least relative decrease of chi at the worst element per eps
  double boundaryWeight = 1.0;  // weight of the boundary triangle terms; 0: tets only
  bool holdBoundaryInVolume = false; // stage 2 keeps an unfolded boundary where it is
  double minEpsilon = 1e-10;
  int regionRings = -1;         // rings around the tangles optimized; -1: every vertex
  int stallIterations = 5;      // outer iterations without progress before growing
  int maxStalledIterations = 20; // outer iterations without progress before giving up
  double refinementEpsilon = 0.1; // the least first eps after a refinement (untangleWithRefinement)
  int refinementRings = 1;      // refine the stuck tets and the tets this many vertex rings around
  int maxRefinedTets = 200;     // no refinement when more tets than this are stuck
  int polishIterations = 0;     // outer iterations after the map is untangled
  int threads = 0;              // energy/gradient threads; 0: hardware concurrency
};

struct UntangleReport
{
  int tets = 0;
  int excludedFlat = 0;     // tets flat by construction, left out
  int degenerateSource = 0; // source tets of zero volume, left out
  int invertedBefore = 0, invertedAfter = 0; // exact predicate, excluded tets not counted
  int flatBefore = 0, flatAfter = 0;         // image volume exactly 0, excluded tets not counted
  int foldedBoundaryBefore = 0, foldedBoundaryAfter = 0; // boundary triangles folded in their face
  int unlabelledBoundaryTriangles = 0; // boundary triangles without exactly one common patch bit
  double minJacobianBefore = 0, minJacobianAfter = 0;
  double mipsMeanBefore = 0, mipsMeanAfter = 0, mipsMaxBefore = 0, mipsMaxAfter = 0; // see MapQuality
  int freeVertices = 0;   // vertices of the final working region
  int freeVariables = 0;  // free coordinates among them
  int regionTets = 0;     // tets in the final energy
  int regionGrowths = 0;
  int outerIterations = 0, innerIterations = 0, energyEvaluations = 0;
  double finalEpsilon = 0;
  bool untangled = false; // invertedAfter == 0 && flatAfter == 0
  int refinements = 0;    // untangleWithRefinement: rounds of refinement
  int refinedTets = 0;    // tets whose edges were split
  int addedVertices = 0;
  double seconds = 0;
};

// source: #V points, #T positively oriented tets; masks: #V patch masks (Mesh.h);
// scales: c0, c1, c2 > 0 of the cuboid map; parameter: #V by 3, in: the map to repair
// (e.g. CuboidMap::parameter), out: the repaired map. When the map cannot be untangled
// within maxOuterIterations the result has the fewest inverted tets seen and
// report.untangled is false; that is not a failure. Fails (parameter unchanged) on
// mismatched sizes, a vertex on two opposite patches, non-positive scales, or
// cancellation through progress.
Status untangleParameterization(const TetMesh& source, const std::vector<unsigned char>& masks,
  const Eigen::Vector3d& scales, Points& parameter, UntangleReport& report,
  const UntangleOptions& options = {}, const ProgressCallback& progress = {});

// untangleParameterization, then, while tets stay tangled (or boundary triangles folded)
// and at most maxRefinements times: every edge of those tets is split (refineTets in
// FlatElements.h: the map is unchanged, new vertices are appended, old indices kept) and
// the refined map is untangled again from eps = refinementEpsilon. The added freedom
// resolves configurations that no position of the original vertices can untangle, e.g.
// interior vertices whose order around a cuboid edge line is forced to twist.
// mesh, masks, boundaryTriangles, patchOfTriangle and vertexIds (optional, new vertices
// get -1) are updated as for splitFlatByConstruction; parameter grows with the mesh.
// The report's "before" values are those of the input, the "after" values those of the
// result; iterations, evaluations and seconds add up over all rounds.
Status untangleWithRefinement(TetMesh& mesh, std::vector<unsigned char>& masks,
  Triangles& boundaryTriangles, std::vector<int>& patchOfTriangle, const Eigen::Vector3d& scales,
  Points& parameter, UntangleReport& report, int maxRefinements = 3,
  std::vector<int>* vertexIds = nullptr, const UntangleOptions& options = {},
  const ProgressCallback& progress = {});
}
