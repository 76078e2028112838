// The bijectivity repair of the cuboid map (docs/decisions.md, "Bijectivity repair"):
//   1. the boundary is made one to one onto the cuboid's surface (BoundaryEmbedding.h):
//      borders monotone along the cuboid edges, each patch one to one onto its face;
//   2. the interior is untangled against the held boundary (Untangle.h: Garanzha et al.'s
//      elliptic untangling, the tangled regions first, grown when stuck).
// When both succeed every tet is positively oriented (exact predicate) and, the boundary
// being one to one onto the cuboid's surface, every vertex lies in the closed cuboid.
#pragma once

#include "BoundaryEmbedding.h"
#include "MapQuality.h"
#include "Untangle.h"

namespace ht
{
struct BijectivityOptions
{
  UntangleOptions untangle = defaultInteriorUntangleOptions();
  static UntangleOptions defaultInteriorUntangleOptions();
};

struct BijectivityReport
{
  BoundaryEmbeddingReport boundary;
  UntangleReport interior;
  int invertedBefore = 0, invertedAfter = 0; // exact predicate; flat-by-construction excluded
  int flatBefore = 0, flatAfter = 0;
  int outsideBefore = 0, outsideAfter = 0;   // vertices outside the closed cuboid
  double meanMipsBefore = 0, meanMipsAfter = 0, maxMipsBefore = 0, maxMipsAfter = 0;
  double minJacobianBefore = 0, minJacobianAfter = 0;
  bool bijective = false; // invertedAfter == 0 && flatAfter == 0 && outsideAfter == 0
  double seconds = 0;
};

// Vertices with a coordinate outside [0, scales[k]].
int countOutsideCuboid(const Points& parameter, const Eigen::Vector3d& scales);

// mesh, masks, scales as for untangleParameterization; parameter is repaired in place.
// A map that stays tangled is not a failure: report.bijective is false and the result
// has the fewest inverted tets the interior stage saw. Fails on malformed input, a layout
// the boundary stage cannot work with, or cancellation.
Status repairBijectivity(const TetMesh& mesh, const std::vector<unsigned char>& masks,
  const Eigen::Vector3d& scales, Points& parameter, BijectivityReport& report,
  const BijectivityOptions& options = {}, const ProgressCallback& progress = {});
}
