// The repair of the cuboid map (docs/decisions.md, sections 17 and 25):
//   1. the boundary is made one to one onto the cuboid's surface (BoundaryEmbedding.h):
//      borders monotone along the cuboid edges, each patch one to one onto its face;
//      1b. the boundary's own map is optimized there, alone (MapOptimization.h,
//      surfaceOnly: its triangles' barrier energy, borders sliding along the edges);
//   2. the interior follows the boundary's changes harmonically;
//   3. the whole map is optimized by a foldover-free energy, boundary vertices sliding in
//      their faces (MapOptimization.h): folds and squeeze go together;
//   4. where tets stay inverted (no positions of these vertices untangle them), the mesh
//      is flipped there (TetFlips.h) and step 3 runs again, while each round leaves fewer;
//      the flips are tried on a copy at each step of 3 that makes no progress, and step 3
//      ends there when they would clear every tet left (flipsEndStalls);
//   4b. where some stay, the region around them is optimized alone, the rest held;
//   5. where tets still stay non-positive (no positions exist for the connectivity there),
//      the mesh is refined around them (FlatElements.h, refineTets: every edge of them and
//      of their neighbours split at its midpoint, the map unchanged) and step 3 runs again,
//      while each round leaves fewer;
//      where some still stay, a last run optimizes the rest of the map around them
//      (MapOptimizationOptions::polishTangled).
// When it succeeds every tet is positively oriented and, the boundary being one to one
// onto the cuboid's surface, the map is one to one onto the cuboid.
#pragma once

#include "BoundaryEmbedding.h"
#include "FlatElements.h"
#include "MapOptimization.h"
#include "MapQuality.h"
#include "TetFlips.h"

namespace ht
{
struct BijectivityOptions
{
  // Optimize the boundary's map alone on the cuboid's faces (MapOptimizationOptions::
  // surfaceOnly) after the embedding, before the interior follows (step 1b).
  bool optimizeBoundaryFirst = true;
  MapOptimizationOptions optimization;
  // Topological flips valid in both spaces where the optimization leaves tets inverted,
  // each round followed by the optimization again, as long as each round leaves fewer
  // non-positive tets than the one before, at most flipRounds rounds; 0 keeps the mesh.
  // (docs/decisions.md section 23: why not more rounds.)
  FlipOptions flips;
  int flipRounds = 2;
  // Try the flips on a copy whenever the untangling's count of non-positive tets stops
  // falling, and end the untangling there when they clear every tet left
  // (MapOptimizationOptions::stuckCheck).
  bool flipsEndStalls = true;
  // Local refinement where tets stay non-positive after the flips: every edge of those
  // tets and of the tets within refineRings rings of them (sharing a vertex, ring by ring)
  // is split at its midpoint (refineTets: the piecewise linear map is unchanged and the
  // new vertices are free), then the optimization runs again. A round is kept when it
  // leaves fewer non-positive tets than before it; otherwise it is undone and the rounds
  // end. At most refineRounds rounds; 0 keeps the vertices (the mesh then keeps its size).
  int refineRounds = 3;
  int refineRings = 1;
  // Local untangling where tets stay non-positive after the flips, before any refinement:
  // the tets within localRings rings of them (then twice, three times as many rings, at
  // most localRounds regions) are optimized on their own, the rest of the map held
  // (MapOptimizationOptions::held), eps from the region's own worst tet. A region is kept
  // when the whole map has fewer non-positive tets after it; the stuck tets of a whole
  // map's untangling are pressed flat where the rest has long converged (a fold of the
  // fan around a cuboid edge on fandisk turned), and a fresh continuation of the region
  // alone can undo that. 0 rounds: off.
  int localRounds = 3;
  int localRings = 3;
  // Refuse, before anything is optimized, a mesh whose estimated peak memory with the
  // optimized map exceeds the memory available (MemoryEstimate.h).
  bool checkMemory = true;
};

struct BijectivityReport
{
  BoundaryEmbeddingReport boundary;
  MapOptimizationReport boundaryOptimization; // step 1b (surfaceOnly); iterations 0 when off
  double boundaryOptimizationSeconds = 0;
  MapOptimizationReport optimization; // all rounds: iterations summed, the last "after"
  double boundarySeconds = 0; // step 1
  double followSeconds = 0;   // step 2 (three solves)
  double optimizeSeconds = 0; // every round of step 3
  int flips = 0;              // flips applied (TetFlips.h)
  // Flips tried on a copy where the untangling stalled (flipsEndStalls), and untanglings
  // ended there because they cleared every tet left.
  int flipChecks = 0, flipCheckStops = 0;
  double flipSeconds = 0;
  bool tetsChanged = false;   // the repaired map lives on other tets: mesh.tets changed
  // Local untangling (step 4b): regions optimized alone, kept, tried; their seconds.
  int localRounds = 0, localRoundsTried = 0;
  int localTets = 0;          // tets in the regions kept
  double localSeconds = 0;
  // Refinement (step 5), counted over the rounds kept:
  int nonPositiveBeforeRefinement = 0; // non-positive tets left by the flips (0: not needed)
  int refineRounds = 0;       // rounds kept
  int refineRoundsTried = 0;  // rounds run, the undone one included
  int refinedTets = 0;        // tets chosen for refinement (the stuck ones and their rings)
  int refinedVertices = 0;    // vertices added: newVertexParents.size()
  double refineSeconds = 0;   // the splits alone (their optimizations are in optimizeSeconds)
  // The repaired map lives on a refined mesh: mesh.points, masks and parameter have
  // inputVertices + refinedVertices rows, the input's vertices first and unchanged in
  // the source. Vertex inputVertices + k lies at the average of newVertexParents[k] in the
  // input's mesh (FlatElements.h, interpolateAtNewVertices).
  bool pointsChanged = false;
  int inputVertices = 0;
  std::vector<VertexParents> newVertexParents;
  MapQuality qualityBefore, qualityAfter; // the input map's and the result's
  int invertedBefore = 0, invertedAfter = 0; // exact predicate; flat-by-construction excluded
  int flatBefore = 0, flatAfter = 0; // exactly flat, or positive below MapQuality::flatThreshold
  int outsideBefore = 0, outsideAfter = 0;   // vertices outside the closed cuboid
  double meanMipsBefore = 0, meanMipsAfter = 0, maxMipsBefore = 0, maxMipsAfter = 0;
  double minJacobianBefore = 0, minJacobianAfter = 0;
  // The repaired map replaced the input: it had fewer inverted, flat and outside, or as
  // many and a lower optimization energy.
  bool kept = false;
  bool bijective = false; // invertedAfter == 0 && flatAfter == 0 && outsideAfter == 0 && boundary.foldedAfter == 0
  std::string note;       // why the map could not be optimized (empty when it was)
  double seconds = 0;
};

// Vertices with a coordinate outside [0, scales[k]].
int countOutsideCuboid(const Points& parameter, const Eigen::Vector3d& scales);

// mesh: #V points, #T positively oriented tets; masks: #V patch masks (Mesh.h); scales:
// c0, c1, c2 > 0; parameter: #V by 3, the map, repaired in place. All three grow when the
// repair refines the mesh (report.pointsChanged).
// A map that stays tangled is not a failure: report.bijective is false. The repaired
// positions replace parameter only when report.kept; otherwise parameter is unchanged.
// Fails on malformed input, a layout the boundary stage cannot work with, a mesh too
// large for the memory available (checkMemory), or cancellation.
// mesh.tets may change: where no position untangles a tet the mesh is flipped (same
// vertices, same boundary; report.tetsChanged) and then refined (vertices appended, the
// boundary triangles split with each part on its parent's patch, fixed coordinates of the
// new vertices exact; report.pointsChanged), and the repaired map is piecewise linear on
// the new tets. A repair that is not kept leaves mesh, masks and parameter as they were.
Status repairBijectivity(TetMesh& mesh, std::vector<unsigned char>& masks,
  const Eigen::Vector3d& scales, Points& parameter, BijectivityReport& report,
  const BijectivityOptions& options = {}, const ProgressCallback& progress = {});
}
