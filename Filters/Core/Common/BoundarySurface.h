// The boundary triangles of a tet mesh.
#pragma once

#include "Mesh.h"

#include <vector>

namespace ht
{
struct BoundarySurface
{
  // points: all #V points of the tet mesh (interior ones are simply unreferenced), so
  // boundary vertex indices equal tet-mesh vertex indices. triangles: #F by 3, oriented
  // outward for a positively oriented tet mesh.
  SurfaceMesh surface;
  std::vector<int> tetOfTriangle; // #F: the tet each boundary triangle belongs to
};

// Faces used by exactly one tet. Faces used by more than two tets make the mesh
// non-manifold; they are counted in nonManifoldFaces (if given) and left out.
BoundarySurface extractBoundary(const TetMesh& mesh, int* nonManifoldFaces = nullptr);
}
