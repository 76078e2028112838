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

// Index of the vertex at (x, y, z) (within 1e-12), or -1.
Eigen::Index vertexAt(const TetMesh& mesh, double x, double y, double z);

// Sum of the signed volumes of the tets.
double totalVolume(const TetMesh& mesh);

// Path of a mesh in the shared data folder, or "" when the folder is absent.
std::string sharedMesh(const std::string& file);
}
