// What the six-patch partition needs to know about a closed triangle surface: half-edge
// adjacency, the triangles around each vertex, per-triangle geometry, and the labelling
// energy (fidelity to the patch directions plus border length).
//
// Half-edge convention: half-edge h = 3 t + i runs from corner i to corner (i + 1) % 3 of
// triangle t; twin[h] runs the other way along the same edge in the neighbouring triangle.
#pragma once

#include "Mesh.h"
#include "Status.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace ht
{
struct PartitionMesh
{
  const SurfaceMesh* surface = nullptr;
  int triangleCount = 0;
  int vertexCount = 0;              // surface.points.rows(), unreferenced points included
  std::vector<int> twin;            // #3F
  std::vector<int> vertexStart;     // #V + 1, CSR offsets into vertexHalfEdges
  std::vector<int> vertexHalfEdges; // #3F: the half-edges leaving each vertex, one per
                                    // triangle around it (h / 3), in no particular order
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> normal; // #F unit, 0 if degenerate
  std::vector<double> area;           // #F
  std::vector<double> halfEdgeLength; // #3F
  double meanEdgeLength = 0;
  double totalArea = 0;

  int vertex(int t, int corner) const { return surface->triangles(t, corner); }
  int start(int h) const { return vertex(h / 3, h % 3); }
  int end(int h) const { return vertex(h / 3, (h % 3 + 1) % 3); }
  int across(int h) const { return twin[h] / 3; } // the triangle on the other side of h
  // The half-edge of the same triangle that ends where h starts.
  static int previous(int h) { return 3 * (h / 3) + (h % 3 + 2) % 3; }
};

// Fills mesh from surface, which must outlive it. Fails (naming the first offending edge or
// vertex) unless the surface is a closed, consistently oriented manifold: every edge used by
// exactly two triangles once in each direction, and the triangles around each referenced
// vertex forming a single fan. O(F * valence).
Status buildPartitionMesh(const SurfaceMesh& surface, PartitionMesh& mesh);

// Unit direction of a patch in a frame (rows +u, +v, +w): front +u, back -u, left +v, ...
Eigen::RowVector3d patchDirection(const Eigen::Matrix3d& frame, int patch);

// The link test of adding a triangle to a patch: its boundary, walked as vertex 0, edge 0,
// vertex 1, edge 1, vertex 2, edge 2, has in[k] set where it meets the patch. True when
// that contact is one arc that contains an edge and is not the whole boundary (the patch
// then stays a disk).
inline bool meetsInOneArc(const std::array<bool, 6>& in)
{
  int edges = 0, members = 0, runs = 0;
  for (int k = 0; k < 6; ++k)
  {
    edges += k % 2 == 1 && in[size_t(k)];
    members += in[size_t(k)];
    runs += in[size_t(k)] && !in[size_t((k + 5) % 6)];
  }
  return edges > 0 && members < 6 && runs == 1;
}

// The labelling energy E = sum_t cost(t, label_t) + sum over border edges of edgeWeight.
//   labelCost[6 t + p]: the cost of giving triangle t label p: its fidelity cost
//                       area_t (1 - n_t . d_p), plus 4 * total area + 1 (more than any
//                       labelling's whole fidelity cost) when t is locked to another label;
//   edgeWeight[h]:      the cost of edge h being a border between two patches (the same
//                       for h and twin[h]): smoothness * meanEdgeLength * |h|.
// With smoothness 1 a border edge costs about as much as two triangles labelled against
// their normal.
struct PartitionCosts
{
  std::vector<double> labelCost;  // #6F
  std::vector<double> edgeWeight; // #3F
  std::vector<int> locked;        // #F, -1 free, else the label triangle t must keep
};

// locked: empty, or #F labels (-1 free, 0..5 fixed).
PartitionCosts partitionCosts(const PartitionMesh& mesh, const Eigen::Matrix3d& frame,
  double smoothness, const std::vector<int>& locked);

double labellingEnergy(const PartitionMesh& mesh, const PartitionCosts& costs,
  const std::vector<int>& labels);

// Per-vertex patch counts: count[6 v + p] is the number of triangles of patch p around v.
std::vector<int> patchCountsAroundVertices(const PartitionMesh& mesh,
  const std::vector<int>& labels);
}
