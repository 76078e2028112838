// Mesh containers shared by the VTK-free core.
//
// Conventions used throughout the core:
//   Points    #V by 3, one row per vertex (row-major, so a VTK float64 point array
//             maps onto it without reordering).
//   Tets      #T by 4 vertex indices; a tet (a,b,c,d) is positively oriented when
//             (b-a) . ((c-a) x (d-a)) > 0.
//   Triangles #F by 3 vertex indices; a closed surface is outward oriented when its
//             signed volume is positive.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace ht
{
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Tets = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct TetMesh
{
  Points points;
  Tets tets;
};

struct SurfaceMesh
{
  Points points;
  Triangles triangles;
};

// The six boundary patches, in the order of the "PatchId" array.
enum Patch : int
{
  Front = 0,
  Back = 1,
  Left = 2,
  Right = 3,
  Top = 4,
  Bottom = 5,
  PatchCount = 6
};

// The patch on the opposite side of the cuboid (front <-> back, ...).
inline int oppositePatch(int patch)
{
  return patch ^ 1;
}

// Human-readable patch name ("front", ...), "invalid" for out-of-range values.
const char* patchName(int patch);

// The tets within `rings` rings of `seeds` (a ring: every tet sharing a vertex with the
// ones so far), the seeds included, sorted.
std::vector<int> tetsWithinRings(const TetMesh& mesh, std::vector<int> seeds, int rings);

// #V flags for a local solve on `region` (tets): 1 for every vertex of a tet outside it,
// 0 for the others, so that only the region's inside vertices move.
std::vector<char> heldOutside(const TetMesh& mesh, const std::vector<int>& region);
}
