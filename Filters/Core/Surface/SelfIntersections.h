// Pairs of triangles of a surface that cross each other.
#pragma once

#include "Mesh.h"

namespace ht
{
struct SelfIntersectionReport
{
  long long pairs = 0;     // pairs of triangles that meet beyond what they share
  int firstTriangle = -1;  // one pair, for messages (-1 when none)
  int secondTriangle = -1;
};

// Two triangles intersect when their closed sets meet anywhere but in the vertices and the
// edge they share: crossing, touching (a corner on the other triangle), overlapping in a
// common plane, or folded flat onto each other across a shared edge (exact orientation
// predicates). Each of these makes TetGen fail or crash. Triangles should be
// non-degenerate (zero-area ones are refused before this check).
// Candidate pairs come from a uniform grid over the triangles' bounding boxes.
SelfIntersectionReport findSelfIntersections(const SurfaceMesh& surface);
}
