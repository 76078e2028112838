#include "PartitionMesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace ht
{
Status buildPartitionMesh(const SurfaceMesh& surface, PartitionMesh& mesh)
{
  mesh = PartitionMesh();
  mesh.surface = &surface;
  const Triangles& triangles = surface.triangles;
  const int triangleCount = int(triangles.rows());
  const int vertexCount = int(surface.points.rows());
  mesh.triangleCount = triangleCount;
  mesh.vertexCount = vertexCount;
  for (int t = 0; t < triangleCount; ++t)
    for (int c = 0; c < 3; ++c)
      if (triangles(t, c) < 0 || triangles(t, c) >= vertexCount)
        return Status::failure("triangle " + std::to_string(t) + " refers to vertex " +
          std::to_string(triangles(t, c)) + " of " + std::to_string(vertexCount));

  const int halfEdges = 3 * triangleCount;
  for (int h = 0; h < halfEdges; ++h)
    if (mesh.start(h) == mesh.end(h))
      return Status::failure("triangle " + std::to_string(h / 3) + " repeats a vertex");
  mesh.vertexStart.assign(size_t(vertexCount) + 1, 0);
  for (int h = 0; h < halfEdges; ++h)
    ++mesh.vertexStart[size_t(mesh.start(h)) + 1];
  for (int v = 0; v < vertexCount; ++v)
    mesh.vertexStart[v + 1] += mesh.vertexStart[v];
  mesh.vertexHalfEdges.resize(size_t(halfEdges));
  {
    std::vector<int> fill(mesh.vertexStart.begin(), mesh.vertexStart.end() - 1);
    for (int h = 0; h < halfEdges; ++h)
      mesh.vertexHalfEdges[fill[mesh.start(h)]++] = h;
  }

  // The twin of a -> b is the one half-edge b -> a; each edge must be used exactly once in
  // each direction.
  mesh.twin.assign(size_t(halfEdges), -1);
  auto uses = [&mesh](int from, int to, int& found) {
    int count = 0;
    for (int k = mesh.vertexStart[from]; k < mesh.vertexStart[from + 1]; ++k)
      if (mesh.end(mesh.vertexHalfEdges[k]) == to)
      {
        ++count;
        found = mesh.vertexHalfEdges[k];
      }
    return count;
  };
  for (int h = 0; h < halfEdges; ++h)
  {
    const int a = mesh.start(h), b = mesh.end(h);
    int same = -1, other = -1;
    const int forward = uses(a, b, same), backward = uses(b, a, other);
    if (forward == 1 && backward == 1)
    {
      mesh.twin[h] = other;
      continue;
    }
    const std::string edge =
      "(" + std::to_string(std::min(a, b)) + ", " + std::to_string(std::max(a, b)) + ")";
    if (forward + backward == 2)
      return Status::failure(
        "the surface is not consistently oriented at edge " + edge);
    return Status::failure("the surface is not a closed edge-manifold: edge " + edge +
      " is used by " + std::to_string(forward + backward) + " triangle(s)");
  }

  // One fan per vertex: turning around v from one outgoing half-edge must visit all of
  // its triangles.
  for (int v = 0; v < vertexCount; ++v)
  {
    const int first = mesh.vertexStart[v], count = mesh.vertexStart[v + 1] - first;
    if (count == 0)
      continue;
    const int h = mesh.vertexHalfEdges[first];
    int steps = 0;
    int out = h;
    do
    {
      // The half-edge into v in the same triangle, then across to the next triangle.
      const int in = 3 * (out / 3) + (out % 3 + 2) % 3;
      out = mesh.twin[in];
      ++steps;
    } while (out != h && steps <= count);
    if (steps != count)
      return Status::failure("the surface is not a manifold at vertex " + std::to_string(v) +
        ": its triangles form more than one fan");
  }

  mesh.normal.resize(triangleCount, 3);
  mesh.area.resize(size_t(triangleCount));
  mesh.halfEdgeLength.resize(size_t(halfEdges));
  double lengthSum = 0;
  for (int t = 0; t < triangleCount; ++t)
  {
    const Eigen::RowVector3d a = surface.points.row(triangles(t, 0));
    const Eigen::RowVector3d b = surface.points.row(triangles(t, 1));
    const Eigen::RowVector3d c = surface.points.row(triangles(t, 2));
    const Eigen::RowVector3d n = (b - a).cross(c - a);
    const double norm = n.norm();
    mesh.area[t] = 0.5 * norm;
    mesh.totalArea += mesh.area[t];
    mesh.normal.row(t) = norm > 0 ? Eigen::RowVector3d(n / norm) : Eigen::RowVector3d::Zero();
    mesh.halfEdgeLength[3 * t + 0] = (b - a).norm();
    mesh.halfEdgeLength[3 * t + 1] = (c - b).norm();
    mesh.halfEdgeLength[3 * t + 2] = (a - c).norm();
    for (int i = 0; i < 3; ++i)
      lengthSum += mesh.halfEdgeLength[3 * t + i];
  }
  mesh.meanEdgeLength = halfEdges > 0 ? lengthSum / halfEdges : 0;
  if (!std::isfinite(mesh.totalArea))
    return Status::failure("the surface has non-finite point coordinates");
  return Status::success();
}

Eigen::RowVector3d patchDirection(const Eigen::Matrix3d& frame, int patch)
{
  return (patch % 2 == 0 ? 1.0 : -1.0) * frame.row(patch / 2);
}

PartitionCosts partitionCosts(const PartitionMesh& mesh, const Eigen::Matrix3d& frame,
  double smoothness, const std::vector<int>& locked)
{
  PartitionCosts costs;
  const int triangleCount = mesh.triangleCount;
  costs.locked = locked.empty() ? std::vector<int>(size_t(triangleCount), -1) : locked;
  // Larger than any labelling's fidelity cost, so a lock always outweighs the rest.
  const double lockPenalty = 4 * mesh.totalArea + 1;
  costs.labelCost.resize(size_t(PatchCount) * triangleCount);
  std::array<Eigen::RowVector3d, PatchCount> direction;
  for (int p = 0; p < PatchCount; ++p)
    direction[p] = patchDirection(frame, p);
  for (int t = 0; t < triangleCount; ++t)
    for (int p = 0; p < PatchCount; ++p)
    {
      double cost = mesh.area[t] * (1 - mesh.normal.row(t).dot(direction[p]));
      if (costs.locked[t] >= 0 && costs.locked[t] != p)
        cost += lockPenalty;
      costs.labelCost[size_t(PatchCount) * t + p] = cost;
    }
  costs.edgeWeight.resize(mesh.halfEdgeLength.size());
  const double scale = std::max(smoothness, 0.0) * mesh.meanEdgeLength;
  for (size_t h = 0; h < costs.edgeWeight.size(); ++h)
    costs.edgeWeight[h] = scale * mesh.halfEdgeLength[h];
  return costs;
}

double labellingEnergy(const PartitionMesh& mesh, const PartitionCosts& costs,
  const std::vector<int>& labels)
{
  double energy = 0;
  for (int t = 0; t < mesh.triangleCount; ++t)
  {
    energy += costs.labelCost[size_t(PatchCount) * t + labels[t]];
    for (int i = 0; i < 3; ++i)
    {
      const int h = 3 * t + i;
      if (h < mesh.twin[h] && labels[mesh.across(h)] != labels[t])
        energy += costs.edgeWeight[h];
    }
  }
  return energy;
}

std::vector<int> patchCountsAroundVertices(const PartitionMesh& mesh,
  const std::vector<int>& labels)
{
  std::vector<int> count(size_t(PatchCount) * mesh.vertexCount, 0);
  for (int t = 0; t < mesh.triangleCount; ++t)
    for (int c = 0; c < 3; ++c)
      ++count[size_t(PatchCount) * mesh.vertex(t, c) + labels[t]];
  return count;
}
}
