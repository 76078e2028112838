// Meshes for the core tests, made here so each test says what it runs on.
#pragma once

#include "Mesh.h"

#include <string>
#include <vector>

namespace ht::testing
{
// [0,1]^3 split into n^3 cubes of 6 positively oriented tets each (Freudenthal split).
TetMesh unitCubeTets(int n);

// Patch masks of unitCubeTets' vertices: bit 2d on the face x_d = 1, bit 2d+1 on x_d = 0
// (front/back, left/right, top/bottom as the cuboid map's patches).
std::vector<unsigned char> cubeFaceMasks(const TetMesh& mesh);

// Subdivided icosahedron of radius 1 (outward oriented), 10*4^s+2 vertices.
SurfaceMesh icosphere(int subdivisions);

// Box surface [0,sx]x[0,sy]x[0,sz], each face an n x n grid, outward oriented.
SurfaceMesh boxSurface(double sx, double sy, double sz, int n);

// Reads "v" and "f" lines of an OBJ file (faces are fan-triangulated, 1-based,
// "a/b/c" indices take a). Returns an empty mesh when the file cannot be read.
SurfaceMesh readObj(const std::string& path);

// A cube with a bump glued below its bottom face: a tet (x, y, z, m) under the bottom
// triangle (x, y, z), split at an interior vertex e into (x,y,m,e), (y,z,m,e), (z,x,m,e)
// and (x,y,z,e); its three outer triangles join the bottom patch. The triangle (x, y, z)
// is then interior with its three vertices on the bottom patch and its three edges on the
// boundary (FlatElements.h, kind (e)). No positions exist for this connectivity: in the
// cuboid the triangle lies in the bottom face plane, e must lie above the bump's triangles
// (in that plane) and so above it, and so must p, the apex of the cube's tet on it; one of
// (x,y,z,e) and (x,y,z,p) is non-positive wherever the vertices go. The only flip that
// removes the triangle, 2-3 on it, is invalid in the source: the bump leans out past the
// edge (x, y), so the segment from e to p misses the triangle. The map given: the identity
// on the cube, m at the triangle's centroid in the bottom face, e just above it (so
// (x,y,z,e) is inverted).
// Built by the constructor; scales (1, 1, 1), masks as cubeFaceMasks for the cube's vertices.
struct BumpedCube
{
  TetMesh mesh;
  std::vector<unsigned char> masks;
  Eigen::Vector3d scales{ 1.0, 1.0, 1.0 };
  Points parameter;
  int x = -1, y = -1, z = -1, p = -1, m = -1, e = -1;
  bool segmentMissesTriangle = false; // the 2-3 flip on (x, y, z) is invalid in the source
  BumpedCube();
  int orientation(int a, int b, int c, int d) const; // orientation3d of the source points
};

// Index of the vertex at (x, y, z) (within 1e-12), or -1.
Eigen::Index vertexAt(const TetMesh& mesh, double x, double y, double z);

// Sum of the signed volumes of the tets.
double totalVolume(const TetMesh& mesh);

// Path of a mesh in the shared data folder, or "" when the folder is absent.
std::string sharedMesh(const std::string& file);
}
