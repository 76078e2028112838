// Whether a six-patch labelling of a closed surface has the layout of a cube's faces,
// so that each patch can be mapped onto one face of the cuboid.
#pragma once

#include "Mesh.h"

#include <array>
#include <string>
#include <vector>

namespace ht
{
// The rules of checkCubeLayout below, in the order they are checked.
enum CubeLayoutRule : int
{
  RuleLabels = 0,          // 1. one label 0..5 per triangle
  RuleClosedManifold,      // 2. closed, consistently oriented edge-manifold
  RuleSixPatches,          // 3. all six patches present
  RuleConnected,           // 4. each patch one edge-connected region
  RuleDisks,               // 5. each patch a topological disk
  RuleThreePatchesAtMost,  // 6. no vertex meets more than three patches
  RuleOppositesApart,      // 7. opposite patches share no vertex
  RuleFourNeighbours,      // 8. each patch borders its four non-opposite patches
  RuleEightCorners,        // 9. 8 corners, one per {front|back} x {left|right} x {top|bottom}
  CubeLayoutRuleCount
};

// A short identifier of a rule ("labels", "closed_manifold", "six_patches", "connected",
// "disks", "three_patches_at_most", "opposites_apart", "four_neighbours", "eight_corners"),
// used in field data and report.json; "" outside the range.
const char* cubeLayoutRuleName(int rule);

// Statistics of a labelling and the verdict. Arrays are indexed by Patch. The statistics
// are filled whenever the input is well formed (rules 1 and 2 below pass), even when a
// later rule fails, so a caller can show what is wrong.
struct CubeLayoutReport
{
  bool valid = false;
  std::string failedRule; // one line naming the first failed rule and where; empty when valid
  // Whether each rule (CubeLayoutRule) holds. Rules 3 to 9 are all evaluated once rules 1
  // and 2 pass, so several can be false; when rule 1 or 2 fails, the rules after it are
  // false (not evaluated). Rules 4 and 5 are flagged over the patches present (a missing
  // patch breaks rule 3, and rule 8 for its neighbours). valid is the conjunction of all.
  std::array<bool, CubeLayoutRuleCount> rulePassed{};
  std::array<int, 6> triangleCount{};
  std::array<double, 6> area{};
  std::array<int, 6> components{};    // edge-connected components per patch
  std::array<int, 6> boundaryLoops{}; // boundary loops per patch
  int corners = 0;                    // vertices where three patches meet
  int oppositeContactVertices = 0;    // vertices touched by two opposite patches
  int borderEdges = 0;                // edges between two different patches
};

// surface: points #V by 3 (points no triangle references, e.g. interior tet vertices,
// are ignored); triangles #F by 3, a closed surface with consistent orientation.
// patchOfTriangle: #F labels, Patch values 0..5.
//
// The rules, checked in this order; the report names the first that fails:
//   1. one label per triangle, each in 0..5 (and triangle indices within the points);
//   2. the surface is a closed, consistently oriented edge-manifold (every edge used by
//      exactly two triangles, once in each direction);
//   3. all six patches are present;
//   4. each patch is one edge-connected region;
//   5. each patch is a topological disk: V - E + F = 1 for its triangles and exactly one
//      boundary loop;
//   6. no vertex meets more than three patches;
//   7. opposite patches (oppositePatch) share no vertex;
//   8. each patch shares edges with each of the four non-opposite patches;
//   9. there are exactly 8 corners (vertices where three patches meet), one for each of
//      the combinations {front|back} x {left|right} x {top|bottom}.
// Rule 6 comes before 7 because a vertex meeting four patches always includes an opposite
// pair, and "four patches meet here" says more about it.
// O(F log F) time, O(F + V) memory.
CubeLayoutReport checkCubeLayout(const SurfaceMesh& surface,
  const std::vector<int>& patchOfTriangle);

// The same check with the edge pairing already known, which skips rule 2 and the
// O(F log F) sort: twin is #3F, half-edge h = 3 t + i runs from corner i to corner
// (i + 1) % 3 of triangle t and twin[h] is the half-edge running the other way along the
// same edge (as built by buildPartitionMesh). twin must come from a closed, consistently
// oriented edge-manifold; it is not checked. O(F + V).
CubeLayoutReport checkCubeLayout(const SurfaceMesh& surface, const std::vector<int>& twin,
  const std::vector<int>& patchOfTriangle);

// #V bitmasks: bit p is set when the vertex belongs to a triangle of patch p; 0 for
// vertices no triangle references. Labels outside 0..5 and out-of-range vertex indices
// are skipped (checkCubeLayout reports them).
std::vector<unsigned char> patchVertexMasks(const SurfaceMesh& surface,
  const std::vector<int>& patchOfTriangle);
}
