// Elements that the cuboid map makes flat or folded whatever the harmonic solve gives,
// found from the patch masks alone, and their removal by splitting before the solve.
//
// The map fixes coordinate k of every vertex on a patch of axis k (front/back: u, left/
// right: v, top/bottom: w; see CuboidMap.h). Masks: #V bitmasks, bit p set when the vertex
// lies on patch p (Patch in Mesh.h). These configurations are flat by construction:
//   (a) all four vertices of a tet share a mask bit p: the image tet lies in p's face plane;
//   (b) three vertices of a tet share mask bits of two different axes (e.g. all three on
//       front and left): they map onto one edge line of the cuboid, so every tet
//       containing their triangle is flat.
// And these force a fold (an inverted tet, or a vertex leaving the cuboid):
//   (c) an interior edge whose two vertices share a mask bit p: the edge lies in p's face
//       plane, but the tets around it must turn a full circle around it, and only a
//       half-space of that plane lies inside the cuboid;
//   (d) a boundary edge inside one patch P (both its boundary triangles are labelled P)
//       whose vertices share mask bits of two axes: a chord of P lying on P's border line,
//       with triangles of P on both sides but room on one side only;
//   (e) an interior triangle whose three vertices share a mask bit, all of whose edges are
//       boundary edges (otherwise (c) applies): the two tets on its sides must lie on one
//       side of the face plane.
// Every (a) and (b) tet has an edge of kind (c) or (d) or a face of kind (e) except in
// degenerate layouts, so splitting those removes (a) and (b) too.
#pragma once

#include "Mesh.h"
#include "Status.h"

#include <array>
#include <vector>

namespace ht
{
// Where a vertex added by a split lies in the mesh before it: at the average of these
// vertices (2: an edge's midpoint, 3: a face's centroid, 4: a tet's; unused entries -1).
// They can be vertices added before it (always of smaller index).
using VertexParents = std::array<int, 4>;

enum class FlatKind : int
{
  None = 0,
  AllOnOnePatch = 1, // (a) above
  ThreeOnBorder = 2  // (b) above, and not (a)
};

// The bits of the axes a mask fixes: bit k set when the mask has patch 2k or 2k+1.
inline unsigned axesOfMask(unsigned mask)
{
  return ((mask & 0x03u) ? 1u : 0u) | ((mask & 0x0cu) ? 2u : 0u) | ((mask & 0x30u) ? 4u : 0u);
}

// Whether a triangle with these vertex masks maps onto a line: the masks share bits of
// two or more axes.
bool isFlatTriangleByConstruction(unsigned char a, unsigned char b, unsigned char c);

// The configuration of tet (v0,v1,v2,v3); indices must lie in masks.
FlatKind flatKind(const int* tet, const std::vector<unsigned char>& masks);

struct FlatElementCounts
{
  int allOnOnePatch = 0; // (a) tets
  int threeOnBorder = 0; // (b) tets that are not also (a)
  int total() const { return allOnOnePatch + threeOnBorder; }
};

// Counts of (a) and (b) over all tets. tets: #T by 4, indices into masks (#V).
FlatElementCounts countFlatByConstruction(const Tets& tets, const std::vector<unsigned char>& masks);

struct ForcedFoldCounts
{
  int interiorEdges = 0; // (c)
  int borderChords = 0;  // (d)
  int interiorFaces = 0; // (e)
  // Interior edges joining two boundary vertices that share no patch (not forced folds;
  // split when FlatElementOptions::splitInteriorChords is set, not in total()).
  int interiorChords = 0;
  int total() const { return interiorEdges + borderChords + interiorFaces; }
};

// Counts of (c), (d), (e). boundaryTriangles: #F by 3 with tet-mesh vertex indices (e.g.
// extractBoundary(mesh).surface.triangles); patchOfTriangle: #F Patch labels. Indices
// are assumed valid (splitFlatByConstruction checks them).
ForcedFoldCounts countForcedFolds(const Tets& tets, const std::vector<unsigned char>& masks,
  const Triangles& boundaryTriangles, const std::vector<int>& patchOfTriangle);

struct FlatElementOptions
{
  int maxPasses = 10; // detect-and-split passes
  // Also split every interior edge joining two boundary vertices (an interior chord) at
  // its midpoint, a new interior vertex. Afterwards every tet has a vertex inside the
  // solid (but for tets whose six edges all lie on the boundary), so a repair that holds
  // the boundary can move every tet (Bijectivity.h). How many vertices it adds:
  // docs/decisions.md, section 17.
  bool splitInteriorChords = true;
};

struct FlatElementReport
{
  FlatElementCounts before;      // (a), (b) in the input
  ForcedFoldCounts foldsBefore;  // (c), (d), (e) in the input
  int interiorEdgeSplits = 0;    // (c): edge 1 -> 2, every tet around it 1 -> 2
  int interiorChordSplits = 0;   // interior chords (splitInteriorChords), split as (c)
  int borderChordSplits = 0;     // (d): the same, and its two boundary triangles 1 -> 2
  int interiorFaceSplits = 0;    // (e), or an interior (b) face: the two tets 2 -> 6
  int boundaryFaceSplits = 0;    // a boundary (b) face left: triangle 1 -> 3, tet 1 -> 3
  int centroidSplits = 0;        // an (a) tet left: 1 -> 4 at its centroid
  int newVertices = 0;
  int passes = 0;                // passes that split something
  int remaining = 0;             // (a) to (e) left: 0 unless maxPasses was reached
  int nonPositiveTets = 0;       // new tets whose source orientation is not positive (rounding)
};

// Splits every element of kinds (a) to (e), in passes until none is left. Each pass
// splits, in this order and each tet at most once:
//   (c) edges at their midpoint, new vertex mask 0;
//   (d) chords at their midpoint, new vertex on the boundary with only the bit of P;
//   (e) faces, and interior faces of kind (b), at their centroid, new vertex mask 0;
//   boundary faces of kind (b) at their centroid, new vertex with only the bit of the
//   triangle's label, the boundary triangle 1 -> 3;
//   (a) tets at their centroid, new vertex mask 0.
// A split can make a new element of these kinds (a chord's midpoint lies on P, so an
// interior edge from it to another vertex of P is of kind (c)); a later pass splits it.
// All new vertices lie on the split simplex, so every split preserves volume and the
// positive orientation of the parts (up to rounding, counted in nonPositiveTets).
//
// In/out, all consistently renumbered:
//   mesh              #V by 3 points, #T by 4 positively oriented tets. New vertices are
//                     appended after the old ones (old indices are unchanged); a split tet
//                     keeps its row for its first part, the other parts are appended.
//   masks             #V patch masks, extended for the new vertices.
//   boundaryTriangles #F by 3 outward boundary triangles with tet-mesh vertex indices;
//                     a split triangle keeps its row and orientation, its other parts are
//                     appended.
//   patchOfTriangle   #F Patch labels of boundaryTriangles, extended likewise.
//   vertexIds         optional per-vertex integers the caller keeps (e.g. the
//                     SurfacePointId of tetrahedralize): #V on input, new vertices get -1.
// Fails on inconsistent sizes or indices, a vertex with two opposite patch bits, or a
// boundary face or edge missing from boundaryTriangles; the arguments are then unchanged.
Status splitFlatByConstruction(TetMesh& mesh, std::vector<unsigned char>& masks,
  Triangles& boundaryTriangles, std::vector<int>& patchOfTriangle, FlatElementReport& report,
  std::vector<int>* vertexIds = nullptr, const FlatElementOptions& options = {});

// Splits every edge of the given tets at its midpoint: a refinement for places where the
// untangling stays stuck. New vertices get the mask of where their edge
// lies: 0 inside the solid, the bit of P inside patch P, both bits on a border between two
// patches. When parameter (#V by 3) is given, each new vertex gets the midpoint of its
// edge's parameter positions, so the piecewise linear map is unchanged and gains freedom.
// The other arguments and the renumbering are as for splitFlatByConstruction; newVertices
// (optional) receives the number of vertices added, parents (optional) where each lies
// (one entry per new vertex, in order: edge midpoints, and the centroids of the splits of
// kinds (c) to (e) that the midpoints can make, see splitFlatByConstruction).
Status refineTets(TetMesh& mesh, std::vector<unsigned char>& masks, Triangles& boundaryTriangles,
  std::vector<int>& patchOfTriangle, const std::vector<int>& tets, Points* parameter = nullptr,
  std::vector<int>* vertexIds = nullptr, int* newVertices = nullptr,
  std::vector<VertexParents>* parents = nullptr);

// Per-vertex values (#V rows, any columns) extended to the vertices a split added (parents:
// one entry each, in order): each new row the average of its parents' rows. This is the
// piecewise linear interpolation of the values on the mesh before the split.
Eigen::MatrixXd interpolateAtNewVertices(
  const Eigen::MatrixXd& values, const std::vector<VertexParents>& parents);
}
