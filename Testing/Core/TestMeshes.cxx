#include "TestMeshes.h"

#include "MapQuality.h"
#include "ObjText.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/stat.h>
#include <vector>

namespace ht::testing
{
TetMesh unitCubeTets(int n)
{
  TetMesh mesh;
  const int m = n + 1;
  mesh.points.resize(m * m * m, 3);
  auto id = [m](int i, int j, int k) { return i + m * (j + m * k); };
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        mesh.points.row(id(i, j, k)) << double(i) / n, double(j) / n, double(k) / n;
  // The six tets of the Freudenthal split share the diagonal (0,0,0)-(1,1,1); each follows
  // one monotone path through the cube's corners.
  static const int paths[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 },
    { 2, 0, 1 }, { 2, 1, 0 } };
  mesh.tets.resize(6 * n * n * n, 4);
  int t = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& path : paths)
        {
          std::array<int, 3> c = { i, j, k };
          std::array<int, 4> v;
          v[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s)
          {
            ++c[path[s]];
            v[s + 1] = id(c[0], c[1], c[2]);
          }
          const Eigen::RowVector3d a = mesh.points.row(v[0]);
          const Eigen::RowVector3d e1 = mesh.points.row(v[1]) - a;
          const Eigen::RowVector3d e2 = mesh.points.row(v[2]) - a;
          const Eigen::RowVector3d e3 = mesh.points.row(v[3]) - a;
          if (e1.dot(e2.cross(e3)) < 0)
            std::swap(v[2], v[3]);
          mesh.tets.row(t++) << v[0], v[1], v[2], v[3];
        }
  return mesh;
}

SurfaceMesh icosphere(int subdivisions)
{
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::RowVector3d> v = { { -1, p, 0 }, { 1, p, 0 }, { -1, -p, 0 }, { 1, -p, 0 },
    { 0, -1, p }, { 0, 1, p }, { 0, -1, -p }, { 0, 1, -p }, { p, 0, -1 }, { p, 0, 1 },
    { -p, 0, -1 }, { -p, 0, 1 } };
  std::vector<std::array<int, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 },
    { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 },
    { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (auto& x : v)
    x.normalize();
  for (int s = 0; s < subdivisions; ++s)
  {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end())
        return it->second;
      v.push_back((v[a] + v[b]).normalized());
      midpoint[key] = int(v.size()) - 1;
      return int(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& t : f)
    {
      const int a = mid(t[0], t[1]), b = mid(t[1], t[2]), c = mid(t[2], t[0]);
      next.push_back({ t[0], a, c });
      next.push_back({ t[1], b, a });
      next.push_back({ t[2], c, b });
      next.push_back({ a, b, c });
    }
    f.swap(next);
  }
  SurfaceMesh mesh;
  mesh.points.resize(Eigen::Index(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i)
    mesh.points.row(Eigen::Index(i)) = v[i];
  mesh.triangles.resize(Eigen::Index(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i)
    mesh.triangles.row(Eigen::Index(i)) << f[i][0], f[i][1], f[i][2];
  return mesh;
}

SurfaceMesh boxSurface(double sx, double sy, double sz, int n)
{
  std::vector<Eigen::RowVector3d> points;
  std::map<std::array<long, 3>, int> index;
  std::vector<std::array<int, 3>> triangles;
  const Eigen::RowVector3d size(sx, sy, sz);
  auto vertex = [&](const std::array<long, 3>& grid) {
    auto it = index.find(grid);
    if (it != index.end())
      return it->second;
    Eigen::RowVector3d x;
    for (int d = 0; d < 3; ++d)
      x[d] = size[d] * double(grid[d]) / n;
    points.push_back(x);
    index[grid] = int(points.size()) - 1;
    return int(points.size()) - 1;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
    {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
          std::array<int, 4> q;
          const int di[4] = { 0, 1, 1, 0 }, dj[4] = { 0, 0, 1, 1 };
          for (int c = 0; c < 4; ++c)
          {
            std::array<long, 3> g;
            g[axis] = side * n;
            g[a] = i + di[c];
            g[b] = j + dj[c];
            q[c] = vertex(g);
          }
          // (a, b, axis) is right-handed, so counter-clockwise in (a, b) faces +axis.
          if (side == 1)
          {
            triangles.push_back({ q[0], q[1], q[2] });
            triangles.push_back({ q[0], q[2], q[3] });
          }
          else
          {
            triangles.push_back({ q[0], q[2], q[1] });
            triangles.push_back({ q[0], q[3], q[2] });
          }
        }
    }
  SurfaceMesh mesh;
  mesh.points.resize(Eigen::Index(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i)
    mesh.points.row(Eigen::Index(i)) = points[i];
  mesh.triangles.resize(Eigen::Index(triangles.size()), 3);
  for (size_t i = 0; i < triangles.size(); ++i)
    mesh.triangles.row(Eigen::Index(i)) << triangles[i][0], triangles[i][1], triangles[i][2];
  return mesh;
}

SurfaceMesh readObj(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  SurfaceMesh mesh;
  ObjTextReport report;
  if (!in || !parseObjText(text.str(), mesh, report))
    return {};
  return mesh;
}

std::string sharedMesh(const std::string& file)
{
  const std::string path = std::string(HT_SHARED_DATA_DIR) + "/" + file;
  struct stat info;
  return stat(path.c_str(), &info) == 0 ? path : std::string();
}
std::vector<unsigned char> cubeFaceMasks(const TetMesh& mesh)
{
  std::vector<unsigned char> masks(size_t(mesh.points.rows()), 0);
  for (Eigen::Index i = 0; i < mesh.points.rows(); ++i)
    for (int d = 0; d < 3; ++d)
    {
      if (mesh.points(i, d) == 1.0)
        masks[size_t(i)] |= 1u << (2 * d);
      if (mesh.points(i, d) == 0.0)
        masks[size_t(i)] |= 1u << (2 * d + 1);
    }
  return masks;
}

Eigen::Index vertexAt(const TetMesh& mesh, double x, double y, double z)
{
  for (Eigen::Index i = 0; i < mesh.points.rows(); ++i)
    if ((mesh.points.row(i) - Eigen::RowVector3d(x, y, z)).norm() < 1e-12)
      return i;
  return -1;
}

double totalVolume(const TetMesh& mesh)
{
  double sum = 0;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
  {
    Eigen::Matrix3d e;
    for (int k = 0; k < 3; ++k)
      e.col(k) = (mesh.points.row(mesh.tets(t, k + 1)) - mesh.points.row(mesh.tets(t, 0))).transpose();
    sum += e.determinant() / 6.0;
  }
  return sum;
}

BumpedCube::BumpedCube()
{
  mesh = unitCubeTets(5);
  masks = cubeFaceMasks(mesh);
  // A cube tet with three vertices inside the bottom face (bottom only): (x, y, z) and p.
  for (Eigen::Index t = 0; t < mesh.tets.rows() && p < 0; ++t)
  {
    std::vector<int> bottom, other;
    for (int k = 0; k < 4; ++k)
    {
      const int v = mesh.tets(t, k);
      (masks[size_t(v)] == (1u << Bottom) ? bottom : other).push_back(v);
    }
    if (bottom.size() != 3)
      continue;
    // Ordered so that (x, y, z, p) is positive.
    x = bottom[0], y = bottom[1], z = bottom[2], p = other[0];
    if (orientation(x, y, z, p) < 0)
      std::swap(x, y);
  }
  const Eigen::RowVector3d X = mesh.points.row(x), Y = mesh.points.row(y), Z = mesh.points.row(z);
  const Eigen::RowVector3d c = (X + Y + Z) / 3.0, d = (X + Y) / 2.0 - c; // towards edge (x, y)
  const Eigen::RowVector3d down(0, 0, -0.1);
  const Eigen::RowVector3d M = c + 4.0 * d + down;          // out past the edge (x, y)
  const Eigen::RowVector3d E = 0.5 * M + 0.5 * (c + 0.9 * d); // inside the tet (x, y, z, m)
  m = int(mesh.points.rows());
  e = m + 1;
  mesh.points.conservativeResize(m + 2, 3);
  mesh.points.row(m) = M;
  mesh.points.row(e) = E;
  const Eigen::Index first = mesh.tets.rows();
  mesh.tets.conservativeResize(first + 4, 4);
  // (x,y,z,m) is negative ((x,y,z) faces down, m lies below): its positive parts at e.
  mesh.tets.row(first) << y, x, m, e;
  mesh.tets.row(first + 1) << z, y, m, e;
  mesh.tets.row(first + 2) << x, z, m, e;
  mesh.tets.row(first + 3) << x, y, z, e;
  for (Eigen::Index t = first; t < first + 4; ++t)
    if (orientation(mesh.tets(t, 0), mesh.tets(t, 1), mesh.tets(t, 2), mesh.tets(t, 3)) < 0)
      std::swap(mesh.tets(t, 0), mesh.tets(t, 1));
  masks.push_back((unsigned char)(1u << Bottom));
  masks.push_back(0);
  parameter = mesh.points;
  parameter.row(m) = c;
  parameter.row(e) = c + Eigen::RowVector3d(0, 0, 0.02);
  // Where the segment e-p crosses the bottom plane, in barycentric coordinates of
  // (x, y, z): some negative one means the 2-3 flip's tets are not all positive.
  const Eigen::RowVector3d P = mesh.points.row(p);
  const Eigen::RowVector3d cross = E + (P - E) * (-E[2] / (P[2] - E[2]));
  Eigen::Matrix2d A;
  A << X[0] - Z[0], Y[0] - Z[0], X[1] - Z[1], Y[1] - Z[1];
  const Eigen::Vector2d l = A.inverse() * Eigen::Vector2d(cross[0] - Z[0], cross[1] - Z[1]);
  segmentMissesTriangle = l[0] < 0 || l[1] < 0 || l[0] + l[1] > 1;
}

int BumpedCube::orientation(int a, int b, int c, int d) const
{
  return orientation3d(&mesh.points(a, 0), &mesh.points(b, 0), &mesh.points(c, 0), &mesh.points(d, 0));
}
}
