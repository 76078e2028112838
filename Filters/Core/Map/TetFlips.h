// Topological flips of the source tet mesh that untangle the parameter-space mesh where
// moving vertices cannot: the vertex positions (source and parameter) stay, the
// connectivity changes locally.
//
// Some inverted tets of the cuboid map are combinatorial: e.g. a tet (b0,b1,p,q) with b0,
// b1 on a cuboid edge line and interior vertices p,q whose angular order around that line
// is opposite in the fans of two consecutive border edges; no positions fix that. A flip
// replaces the tets of a small cavity by another triangulation of the same cavity:
//   2-3  the two tets of an interior face -> three tets around the edge joining their apexes;
//   3-2  the three tets around an interior edge -> two tets on the triangle of its link;
//   4-4  the four tets around an interior edge -> four, through one of the two diagonals of
//        its link quadrilateral;
//   n-(2n-4), edge removal: the n tets around an interior edge (5 <= n <= maxEdgeRing) ->
//        two tets on each triangle of a triangulation of its link polygon, the best one by
//        dynamic programming (Shewchuk, "Two discrete optimization algorithms for the
//        topological improvement of tetrahedral meshes", 2002). 3-2 and 4-4 are its n = 3
//        and n = 4 cases.
// A flip is accepted only when it keeps the source mesh a valid tetrahedralization of the
// same solid, the boundary and the patch structure intact, and improves the parameter
// mesh (docs/decisions.md, "Topological flips"):
//   source   every new tet positively oriented (exact predicate). The new tets have the
//            cavity's boundary as a chain, so their signed volumes sum to the cavity's; all
//            positive, they tile it exactly, without overlap. Also every new source volume
//            is at least minSourceVolumeRatio times the smallest removed one (no slivers).
//   boundary only interior faces and edges are flipped, so no boundary triangle is removed
//            or added (the cavity's outer faces are kept).
//   masks    no new tet flat by construction (FlatElements.h, (a) and (b)); every new tet
//            keeps a vertex with mask 0; no new edge joins two boundary vertices (an
//            interior chord, which includes (c)); no new face has three vertices sharing a
//            mask bit (e).
//   map      the number of tets that are not positively oriented in parameter space
//            (exact predicate) falls among the affected tets, or stays equal with a
//            strictly larger smallest signed parameter volume (the tie-break; without it
//            fewer tets come free: docs/decisions.md, section 23).
// Both keys are monotone (a lexicographic potential over the whole mesh), so the process
// cannot cycle.
#pragma once

#include "Mesh.h"
#include "Status.h"

#include <vector>

namespace ht
{
struct FlipOptions
{
  int maxPasses = 20;   // passes over the non-positive tets; a pass without a flip ends
  int maxEdgeRing = 8;  // edge removal up to this many tets around the edge (>= 3)
  double minSourceVolumeRatio = 1e-3;
};

struct FlipReport
{
  int badBefore = 0, badAfter = 0;  // tets not positively oriented in parameter space
  int tetsBefore = 0, tetsAfter = 0;
  int flips23 = 0, flips32 = 0, flips44 = 0, edgeRemovals = 0; // edge removals: n >= 5
  int passes = 0;
  // Candidate flips refused (counted once per candidate evaluated):
  int refusedBySource = 0; // a new tet not positive, or too small, in the source
  int refusedByMasks = 0;  // flat by construction, no interior vertex, chord or (e) face
  int refusedByMap = 0;    // allowed in the source and by the masks, no better in parameter space
  double seconds = 0;
  int flips() const { return flips23 + flips32 + flips44 + edgeRemovals; }
};

// source: #V points, #T positively oriented tets (a tet that is not is never part of a
// flip); its tets are replaced in place (rows of removed tets are reused, the count may
// change). parameter: #V by 3, unchanged. masks: #V PatchMask bitmasks (bit p: the vertex
// lies on patch p; 0 inside the solid), unchanged.
// Fails on mismatched sizes or indices out of range (source is then unchanged).
Status flipToUntangle(TetMesh& source, const Points& parameter,
  const std::vector<unsigned char>& masks, FlipReport& report, const FlipOptions& options = {});

// Tets of mesh that are not positively oriented with the vertex positions of parameter.
int countNonPositiveTets(const Tets& tets, const Points& parameter);
}
