// The bijectivity repair of the cuboid map (docs/decisions.md, "Bijectivity repair"):
//   1. the boundary is made one to one onto the cuboid's surface (BoundaryEmbedding.h):
//      borders monotone along the cuboid edges, each patch one to one onto its face;
//   2. the interior is untangled against the held boundary: vertex by vertex
//      (LocalUntangle.h), then, where that stays stuck, by Garanzha et al.'s elliptic
//      untangling of the neighbourhood (Untangle.h), then vertex by vertex again.
// When both succeed every tet is positively oriented (exact predicate) and, the boundary
// being one to one onto the cuboid's surface, every vertex lies in the closed cuboid.
#pragma once

#include "BoundaryEmbedding.h"
#include "LocalUntangle.h"
#include "MapOptimization.h"
#include "MapQuality.h"
#include "TetFlips.h"
#include "Untangle.h"

namespace ht
{
struct BijectivityOptions
{
  // After the boundary embedding, the whole map is optimized (MapOptimization.h) in place
  // of the single moves, clusters and flips below.
  bool optimize = true;
  MapOptimizationOptions optimization;
  bool followBoundary = true; // move the interior with the boundary's changes (harmonically)
  // In the local untangling, boundary vertices slide in their faces (one on a cuboid
  // edge slides along it; corners stay); off: the boundary embedding is final.
  bool slideBoundary = true;
  LocalUntangleOptions local;
  int localRounds = 3; // local untanglings in a row, while each leaves fewer tangled tets
  // Rings the local untanglings after the first may grow (the first: local.maxRings).
  // 0 took armadillo's repair at 95k from 10.9 to 7.7 s with the same counts everywhere.
  int laterMaxRings = 0;
  ClusterUntangleOptions cluster; // then clusters of tangled tets moved together
  int clusterRounds = 2;
  // Then topological flips of the mesh valid in both spaces (TetFlips.h), each round
  // followed by the moves again; 0 keeps the mesh as it is.
  FlipOptions flips;
  int flipRounds = 2;
  // The elliptic untangling (Untangle.h) where the local one stays stuck. Off: from the
  // local result on bunny it ran 40 outer iterations (52 s) and ended with more tangled
  // tets than it started with (510 vs 263), so its best was the input.
  bool globalFallback = false;
  UntangleOptions untangle = defaultInteriorUntangleOptions();
  static UntangleOptions defaultInteriorUntangleOptions();
};

struct BijectivityReport
{
  BoundaryEmbeddingReport boundary;
  LocalUntangleReport local; // vertex by vertex (both rounds)
  UntangleReport interior;   // the elliptic untangling, when it ran
  MapOptimizationReport optimization; // when options.optimize
  double optimizeSeconds = 0;
  MapQuality qualityBefore, qualityAfter; // the input map's and the result's
  double boundarySeconds = 0; // the boundary embedding (decisions section 17, step 2)
  double followSeconds = 0;   // the interior following the boundary (three solves)
  double localSeconds = 0;    // every round of single moves
  double clusterSeconds = 0;
  int clustersSolved = 0;
  int flips = 0;              // flips applied (TetFlips.h)
  double flipSeconds = 0;
  bool tetsChanged = false;   // the repaired map lives on flipped tets: mesh.tets changed
  int invertedBefore = 0, invertedAfter = 0; // exact predicate; flat-by-construction excluded
  int flatBefore = 0, flatAfter = 0; // exactly flat, or positive below MapQuality::flatThreshold
  int outsideBefore = 0, outsideAfter = 0;   // vertices outside the closed cuboid
  double meanMipsBefore = 0, meanMipsAfter = 0, maxMipsBefore = 0, maxMipsAfter = 0;
  double minJacobianBefore = 0, minJacobianAfter = 0;
  // The repaired map replaced the input: it had fewer inverted, flat and outside, or as
  // many and a lower optimization energy.
  bool kept = false;
  bool bijective = false; // invertedAfter == 0 && flatAfter == 0 && outsideAfter == 0
  double seconds = 0;
};

// Vertices with a coordinate outside [0, scales[k]].
int countOutsideCuboid(const Points& parameter, const Eigen::Vector3d& scales);

// mesh, masks, scales as for untangleParameterization; parameter is repaired in place.
// A map that stays tangled is not a failure: report.bijective is false. The repaired
// positions replace parameter only when they have fewer inverted tets plus vertices
// outside the cuboid than the input (report.kept); otherwise parameter is unchanged. Fails on malformed input, a layout
// the boundary stage cannot work with, or cancellation.
// mesh.tets may change: where no position untangles a tet the mesh is flipped (same
// vertices, same boundary; report.tetsChanged), and the repaired map is piecewise linear
// on the new tets. A repair that is not kept leaves mesh as it was.
Status repairBijectivity(TetMesh& mesh, const std::vector<unsigned char>& masks,
  const Eigen::Vector3d& scales, Points& parameter, BijectivityReport& report,
  const BijectivityOptions& options = {}, const ProgressCallback& progress = {});
}
