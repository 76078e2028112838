#include "BoundarySurface.h"

#include <algorithm>
#include <array>

namespace ht
{
BoundarySurface extractBoundary(const TetMesh& mesh, int* nonManifoldFaces)
{
  // The face opposite vertex k, ordered so that it is outward for a positive tet.
  static const int faceOf[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
  struct Face
  {
    std::array<int, 3> sorted;
    int tet;
    int local;
  };
  std::vector<Face> faces;
  faces.reserve(size_t(mesh.tets.rows()) * 4);
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    for (int k = 0; k < 4; ++k)
    {
      Face f;
      for (int c = 0; c < 3; ++c)
        f.sorted[c] = mesh.tets(t, faceOf[k][c]);
      std::sort(f.sorted.begin(), f.sorted.end());
      f.tet = int(t);
      f.local = k;
      faces.push_back(f);
    }
  std::sort(faces.begin(), faces.end(),
    [](const Face& a, const Face& b) { return a.sorted < b.sorted; });

  BoundarySurface result;
  result.surface.points = mesh.points;
  std::vector<std::array<int, 3>> triangles;
  int nonManifold = 0;
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].sorted == faces[i].sorted)
      ++j;
    if (j - i == 1)
    {
      const Face& f = faces[i];
      triangles.push_back({ mesh.tets(f.tet, faceOf[f.local][0]),
        mesh.tets(f.tet, faceOf[f.local][1]), mesh.tets(f.tet, faceOf[f.local][2]) });
      result.tetOfTriangle.push_back(f.tet);
    }
    else if (j - i > 2)
      ++nonManifold;
    i = j;
  }
  result.surface.triangles.resize(Eigen::Index(triangles.size()), 3);
  for (size_t i = 0; i < triangles.size(); ++i)
    result.surface.triangles.row(Eigen::Index(i)) << triangles[i][0], triangles[i][1],
      triangles[i][2];
  if (nonManifoldFaces)
    *nonManifoldFaces = nonManifold;
  return result;
}
}
