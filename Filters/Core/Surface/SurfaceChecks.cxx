#include "SurfaceChecks.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace ht
{
namespace
{
int findRoot(std::vector<int>& parent, int x)
{
  while (parent[size_t(x)] != x)
  {
    parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
    x = parent[size_t(x)];
  }
  return x;
}
}

SurfaceTopology measureSurfaceTopology(const SurfaceMesh& surface)
{
  SurfaceTopology topo;
  const Eigen::Index nf = surface.triangles.rows();
  topo.triangles = int(nf);
  std::vector<char> used(size_t(surface.points.rows()), 0);
  struct Edge
  {
    int a, b, triangle;
  };
  std::vector<Edge> edges;
  edges.reserve(size_t(nf) * 3);
  for (Eigen::Index f = 0; f < nf; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = surface.triangles(f, c), b = surface.triangles(f, (c + 1) % 3);
      used[size_t(a)] = 1;
      edges.push_back({ std::min(a, b), std::max(a, b), int(f) });
    }
    const Eigen::Vector3d p = surface.points.row(surface.triangles(f, 0));
    const Eigen::Vector3d q = surface.points.row(surface.triangles(f, 1));
    const Eigen::Vector3d r = surface.points.row(surface.triangles(f, 2));
    const double area2 = (q - p).cross(r - p).norm();
    const double scale = std::max({ (q - p).squaredNorm(), (r - p).squaredNorm(), (r - q).squaredNorm() });
    topo.degenerateTriangles += !(area2 > 1e-14 * scale);
    topo.signedVolume += p.dot(q.cross(r)) / 6.0;
  }
  topo.vertices = int(std::count(used.begin(), used.end(), 1));
  std::sort(edges.begin(), edges.end(),
    [](const Edge& x, const Edge& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  std::vector<int> parent(static_cast<size_t>(nf));
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t i = 0; i < edges.size();)
  {
    size_t j = i + 1;
    while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b)
      ++j;
    ++topo.edges;
    if (j - i == 1)
      ++topo.boundaryEdges;
    else if (j - i > 2)
      ++topo.nonManifoldEdges;
    for (size_t k = i + 1; k < j; ++k)
      parent[size_t(findRoot(parent, edges[k].triangle))] = findRoot(parent, edges[i].triangle);
    i = j;
  }
  for (Eigen::Index f = 0; f < nf; ++f)
    topo.components += findRoot(parent, int(f)) == int(f);
  topo.eulerCharacteristic = topo.vertices - topo.edges + topo.triangles;
  return topo;
}

Status checkFiniteCoordinates(const Points& points)
{
  if (points.allFinite())
    return Status::success();
  Eigen::Index first = -1, bad = 0;
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    if (!points.row(i).allFinite())
    {
      first = first < 0 ? i : first;
      ++bad;
    }
  int axis = 0;
  while (std::isfinite(points(first, axis)))
    ++axis;
  std::ostringstream value;
  value << "xyz"[axis] << " = " << points(first, axis);
  if (bad == 1)
    return Status::failure("point " + std::to_string(first) + " has a NaN or infinite coordinate (" +
      value.str() + ")");
  return Status::failure(std::to_string(bad) + " points have NaN or infinite coordinates, the first point " +
    std::to_string(first) + " (" + value.str() + ")");
}
}
