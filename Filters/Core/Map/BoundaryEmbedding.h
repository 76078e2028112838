// A one-to-one map of the boundary onto the cuboid's surface, made from the harmonic
// map's boundary positions with as few changes as possible: the first stage of the
// bijectivity repair (Bijectivity.h).
//
// The cuboid map fixes coordinate k of a vertex on a patch of axis k (CuboidMap.h), so a
// patch vertex keeps two free coordinates (its position in the face), a vertex on a patch
// border keeps one (its position along the cuboid edge) and a corner none. The harmonic
// solve leaves those free coordinates to the natural boundary condition, and nothing
// makes them one to one: on the real meshes hundreds of boundary triangles fold inside
// their face (docs/decisions.md, section 17).
//
//   1. Borders. Each of the 12 patch borders is a path of boundary edges between two
//      corners. Where its free coordinate is not strictly monotone from 0 to the scale
//      (or leaves that range), it becomes the mean of its isotonic regression (clamped
//      to the range) and the arc-length parameterization of the path in the solid:
//      strictly monotone, and close to the harmonic values where those were nearly so.
//   2. Faces. In a face whose triangles are not all positively oriented (exact
//      predicate, against the face's outward normal), the vertices around the folded
//      triangles are re-embedded by Floater's mean-value (convex combination) map with
//      the rest of the face held: first one ring of vertices around the folds, then two,
//      four, ..., until every triangle of the face is positive. The last round is the
//      whole patch with its border on the face rectangle, where the convex-combination
//      theorem (Tutte, Floater 2003) guarantees a one-to-one map for a disk patch
//      without chords along one side (those are split beforehand: FlatElements.h (d)).
//
// The result maps every patch one to one onto its face and the boundary one to one onto
// the cuboid's surface; the whole map is then optimized from it (MapOptimization.h, with
// the boundary sliding in its faces).
#pragma once

#include "Mesh.h"
#include "Status.h"

#include <vector>

namespace ht
{
struct BoundaryEmbeddingReport
{
  int boundaryTriangles = 0;
  int foldedBefore = 0, foldedAfter = 0; // boundary triangles not positive in their face
  int bordersRepaired = 0;               // of the 12 patch borders
  int facesRepaired = 0;                 // of the 6 faces
  int movedVertices = 0;                 // boundary vertices whose position changed
  int largestRings = 0;                  // rings of the last face re-embedding (-1: whole patch)
  double maxMove = 0;                    // largest change of a boundary position
};

// mesh: the source tet mesh (positively oriented tets); masks: #V patch masks (after
// splitFlatByConstruction); scales: c0 c1 c2 > 0; parameter: #V by 3 map positions,
// changed in place (boundary vertices only; fixed coordinates are set exactly).
// Fails on a layout the stages cannot work with (a border that is not a simple path
// between two corners, a boundary triangle without exactly one common patch), leaving
// parameter unchanged.
Status embedBoundaryBijectively(const TetMesh& mesh, const std::vector<unsigned char>& masks,
  const Eigen::Vector3d& scales, Points& parameter, BoundaryEmbeddingReport& report);

// Boundary triangles that are not positively oriented in their face plane (exact
// predicate); -1 when a triangle has no single common patch.
int countFoldedBoundaryTriangles(const TetMesh& mesh, const std::vector<unsigned char>& masks,
  const Points& parameter);
}
