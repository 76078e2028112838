// Cache-friendly renumbering of a tet mesh: vertices along a Morton (Z-order) curve of
// their positions, tets by their first vertex in that order. TetGen's numbering scatters
// neighbouring vertices and tets across memory; in this order the stiffness rows, the
// AMG hierarchy and the gathers of the assembly touch nearby memory (what it saves:
// docs/decisions.md, section 20, and BENCHMARKS.md, "Morton order").
#pragma once

#include "Mesh.h"

#include <vector>

namespace ht
{
// order[k] = the old index of new vertex k: vertices sorted by the Morton code of their
// position quantized to 21 bits per axis in the bounding box (ties by index).
std::vector<int> mortonOrder(const Points& points);

// The mesh renumbered by order (as from mortonOrder): points[k] = old points[order[k]],
// tets with new vertex indices, in increasing order of their smallest new vertex (stable:
// equal keys keep TetGen's order). newIndex[old] = new.
TetMesh renumberedMesh(const TetMesh& mesh, const std::vector<int>& order, std::vector<int>& newIndex);
}
