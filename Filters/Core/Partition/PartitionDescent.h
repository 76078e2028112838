// Lowers the energy of a valid cube layout by single-triangle moves that keep it valid.
#pragma once

#include "PartitionMesh.h"

#include <vector>

namespace ht
{
// labels: #F patch labels forming a valid cube layout on mesh (checkCubeLayout passes).
// Repeatedly moves one triangle to the patch of one of its edge neighbours when that
// lowers the energy of costs and the layout stays valid. A move of triangle t from patch a
// to patch b is made only when
//   - t meets the rest of a, and t meets b, each in a single arc of its boundary that
//     contains an edge and is not the whole boundary, so both patches stay disks;
//   - afterwards no vertex of t meets more than three patches or two opposite ones;
//   - each of the eight corner combinations still occurs at exactly one vertex.
// Together these keep every rule of checkCubeLayout. A locked triangle (costs.locked >= 0)
// only moves onto its locked label, and never away from it. Each move lowers the energy, so this ends; at most maxMoves moves are made.
// Returns the number of moves. O(moves * valence^2) after an O(F) start.
int descendValidLayout(const PartitionMesh& mesh, const PartitionCosts& costs,
  std::vector<int>& labels, int maxMoves);
}
