// Necks of a six-patch layout: places where two different borders of one patch come within
// a few edge lengths of each other through the patch, away from the corner they share.
//
// The map sends each border of a patch onto one edge of the cuboid's face, so two vertices
// on different borders land on different edges of the face: as far apart as the patch's
// boundary between them is long (about), whatever their distance in the source. Where that
// distance is a few edges, some tet has a vertex on each border (a boundary tet spans up
// to two surface edges), and no map in the layout can make it round (fandisk, MIPS 214:
// docs/decisions.md section 35).
#pragma once

#include "PartitionMesh.h"

#include <limits>
#include <vector>

namespace ht
{
// Two boundary vertices a and b of a patch form a neck when
//   - they lie on no common border (the other patches around a and around b are disjoint;
//     a corner lies on both of its borders, so a corner and a vertex of one of its borders
//     never form a neck);
//   - their distance through the patch, the shortest path on the edges of its triangles, is
//     below widthEdges times the local edge length at a (the mean length of the surface
//     edges at a);
//   - the patch's boundary between them, the shortest path on its boundary edges, is longer
//     than stretch times that distance. Across a corner of angle theta the ratio is at most
//     1 / sin(theta / 2), so this keeps pairs beside a corner sharper than 2 asin(1/stretch)
//     out; along a neck the ratio is the stretch the map must give the tet edges across it.
// widthEdges <= 0 turns the rule off.
struct NeckRule
{
  double widthEdges = 2.0;
  double stretch = 5.0;
  bool active() const { return widthEdges > 0; }
};

struct PatchNeck
{
  int patch = -1;
  int a = -1, b = -1;  // boundary vertices of patch, on no common border
  double width = 0;    // their distance through the patch
  std::vector<int> path; // the vertices of that shortest path, a first, b last
};

// Finds necks in a labelling that may change between calls (the descent's own labels).
// labels: #F patch labels; masks: #V, bit p set when a triangle of patch p touches the
// vertex (patchVertexMasks, or the descent's running masks). Both are read at each call,
// not copied. O(V) memory for the searches' scratch.
class NeckFinder
{
public:
  NeckFinder(const PartitionMesh& mesh, const std::vector<int>& labels,
    const std::vector<unsigned char>& masks, const NeckRule& rule);

  // Whether boundary vertex a of patch has a neck partner b; neck, when given, gets the
  // nearest one (through the patch) and the path to it. False when a is not on the
  // boundary of patch.
  bool neckAt(int a, int patch, PatchNeck* neck = nullptr);

  // Every (vertex, patch) with a neck partner, each with its nearest partner.
  std::vector<PatchNeck> all();

  // The number of (vertex, patch) with a neck partner among the vertices within
  // widthEdges local edge lengths (along surface edges, any patch) of the given vertices:
  // what a move of the triangle with these vertices can change, found before and after it.
  int countNear(const int* vertices, int count);

  double localEdgeLength(int v) const { return localEdgeLength_[size_t(v)]; }

private:
  // Shortest distances from source, stopped at radius. patch >= 0: on the edges of that
  // patch's triangles; boundaryOnly: on its boundary edges; patch < 0: any surface edge.
  // touched gets every vertex given a distance (to reset it before the next search of its
  // kind), settled_ the vertices settled, in the order of distance. With target >= 0 the
  // search stops once target is settled.
  void search(int source, int patch, bool boundaryOnly, double radius,
    std::vector<double>& distance, std::vector<int>& parent, std::vector<int>& touched,
    int target = -1);
  static void reset(std::vector<double>& distance, std::vector<int>& touched);
  bool onBoundary(int v, int patch) const
  {
    const unsigned bit = 1u << patch;
    return (masks_[size_t(v)] & bit) != 0 && masks_[size_t(v)] != bit;
  }

  const PartitionMesh& mesh_;
  const std::vector<int>& labels_;
  const std::vector<unsigned char>& masks_;
  NeckRule rule_;
  std::vector<double> localEdgeLength_;
  // Scratch of the three kinds of search: through a patch, along its boundary, and the
  // neighbourhood of countNear.
  std::vector<double> patchDistance_, boundaryDistance_, nearDistance_;
  std::vector<int> patchParent_, boundaryParent_, nearParent_;
  std::vector<int> patchTouched_, boundaryTouched_, nearTouched_;
  std::vector<int> settled_;
  std::vector<std::pair<double, int>> heap_;
};

// Every neck of labels (a valid layout on mesh), one entry per (vertex, patch).
std::vector<PatchNeck> findPatchNecks(const PartitionMesh& mesh,
  const std::vector<int>& labels, const NeckRule& rule = {});
}
