// Lowers the energy of a valid cube layout by single-triangle moves that keep it valid.
#pragma once

#include "PartitionMesh.h"
#include "PartitionNecks.h"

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
// With an active neck rule, a move is also refused when it adds to the necks
// (PartitionNecks.h) found within the rule's width of the triangle (NeckFinder::countNear
// before and after it); that costs a few local searches per move tried.
// Returns the number of moves. O(moves * valence^2) after an O(F) start.
int descendValidLayout(const PartitionMesh& mesh, const PartitionCosts& costs,
  std::vector<int>& labels, int maxMoves, const NeckRule& necks = NeckRule{ 0.0, 0.0 });

struct NeckRepair
{
  int necksBefore = 0;    // (vertex, patch) pairs with a neck partner, before
  int necksAfter = 0;     // and after the repair (equal to before when it was undone)
  int trianglesMoved = 0; // triangles whose label changed
  bool undone = false;    // the repair did not lower the necks and labels were restored
};

// Widens the necks of a valid layout: for at most maxRounds rounds, every triangle of
// another patch that touches the shortest path of a neck (through its patch) joins that
// patch, cheapest first, where the layout stays valid (the moves of descendValidLayout,
// regardless of energy), until no neck is left or a round moves nothing. Then the energy
// is lowered by descendValidLayout with the neck rule, so the descent smooths the widened
// borders without narrowing them again. If the necks are not fewer at the end, labels are
// restored. A layout without necks is left as it is (one O(F) scan). Locked triangles
// never leave their label.
NeckRepair widenNecks(const PartitionMesh& mesh, const PartitionCosts& costs,
  std::vector<int>& labels, const NeckRule& rule, int maxRounds, int maxMoves);
}
