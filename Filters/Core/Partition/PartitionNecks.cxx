#include "PartitionNecks.h"

#include "CubeLayout.h"

#include <algorithm>
#include <functional>

namespace ht
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();
}

NeckFinder::NeckFinder(const PartitionMesh& mesh, const std::vector<int>& labels,
  const std::vector<unsigned char>& masks, const NeckRule& rule)
  : mesh_(mesh)
  , labels_(labels)
  , masks_(masks)
  , rule_(rule)
  , localEdgeLength_(size_t(mesh.vertexCount), 0.0)
{
  // Each edge of a closed surface has one half-edge leaving each of its ends.
  std::vector<int> edges(size_t(mesh.vertexCount), 0);
  for (int h = 0; h < 3 * mesh.triangleCount; ++h)
  {
    localEdgeLength_[size_t(mesh.start(h))] += mesh.halfEdgeLength[size_t(h)];
    ++edges[size_t(mesh.start(h))];
  }
  for (int v = 0; v < mesh.vertexCount; ++v)
    localEdgeLength_[size_t(v)] /= std::max(edges[size_t(v)], 1);
  for (auto* distance : { &patchDistance_, &boundaryDistance_, &nearDistance_ })
    distance->assign(size_t(mesh.vertexCount), Infinity);
  for (auto* parent : { &patchParent_, &boundaryParent_, &nearParent_ })
    parent->assign(size_t(mesh.vertexCount), -1);
}

void NeckFinder::reset(std::vector<double>& distance, std::vector<int>& touched)
{
  for (const int v : touched)
    distance[size_t(v)] = Infinity;
  touched.clear();
}

void NeckFinder::search(int source, int patch, bool boundaryOnly, double radius,
  std::vector<double>& distance, std::vector<int>& parent, std::vector<int>& touched,
  int target)
{
  reset(distance, touched);
  settled_.clear();
  auto relax = [&](int from, int to, double length) {
    const double d = distance[size_t(from)] + length;
    if (d < radius && d < distance[size_t(to)])
    {
      if (distance[size_t(to)] == Infinity)
        touched.push_back(to);
      distance[size_t(to)] = d;
      parent[size_t(to)] = from;
      heap_.emplace_back(d, to);
      std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
    }
  };
  heap_.clear();
  distance[size_t(source)] = 0;
  parent[size_t(source)] = -1;
  touched.push_back(source);
  heap_.emplace_back(0.0, source);
  while (!heap_.empty())
  {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    const auto [d, u] = heap_.back();
    heap_.pop_back();
    if (d > distance[size_t(u)])
      continue;
    settled_.push_back(u);
    if (u == target)
      break;
    for (int k = mesh_.vertexStart[size_t(u)]; k < mesh_.vertexStart[size_t(u) + 1]; ++k)
    {
      // The triangle of h holds the edges u -> end(h) (h) and start(g) -> u (g).
      const int h = mesh_.vertexHalfEdges[size_t(k)];
      const int g = PartitionMesh::previous(h);
      const int t = h / 3;
      if (patch >= 0 && labels_[size_t(t)] != patch)
        continue;
      const bool hOnBoundary = labels_[size_t(mesh_.across(h))] != labels_[size_t(t)];
      const bool gOnBoundary = labels_[size_t(mesh_.across(g))] != labels_[size_t(t)];
      if (!boundaryOnly || hOnBoundary)
        relax(u, mesh_.end(h), mesh_.halfEdgeLength[size_t(h)]);
      if (!boundaryOnly || gOnBoundary)
        relax(u, mesh_.start(g), mesh_.halfEdgeLength[size_t(g)]);
    }
  }
  heap_.clear();
}

bool NeckFinder::neckAt(int a, int patch, PatchNeck* neck)
{
  if (!rule_.active() || !onBoundary(a, patch))
    return false;
  const unsigned self = 1u << patch;
  const unsigned bordersOfA = masks_[size_t(a)] & ~self;
  const double radius = rule_.widthEdges * localEdgeLength_[size_t(a)];
  search(a, patch, false, radius, patchDistance_, patchParent_, patchTouched_);
  // In the order of distance, so the first partner is the nearest.
  const std::vector<int> byDistance = settled_;
  for (const int b : byDistance)
  {
    if (!onBoundary(b, patch) || (masks_[size_t(b)] & ~self & bordersOfA) != 0)
      continue;
    const double width = patchDistance_[size_t(b)];
    search(a, patch, true, rule_.stretch * width, boundaryDistance_, boundaryParent_,
      boundaryTouched_, b);
    if (boundaryDistance_[size_t(b)] < Infinity)
      continue; // beside the corner the two borders share
    if (neck)
    {
      neck->patch = patch;
      neck->a = a;
      neck->b = b;
      neck->width = width;
      neck->path.clear();
      for (int v = b; v >= 0; v = patchParent_[size_t(v)])
        neck->path.push_back(v);
      std::reverse(neck->path.begin(), neck->path.end());
    }
    return true;
  }
  return false;
}

std::vector<PatchNeck> NeckFinder::all()
{
  std::vector<PatchNeck> necks;
  if (!rule_.active())
    return necks;
  for (int v = 0; v < mesh_.vertexCount; ++v)
    for (int p = 0; p < PatchCount; ++p)
    {
      PatchNeck neck;
      if (neckAt(v, p, &neck))
        necks.push_back(std::move(neck));
    }
  return necks;
}

int NeckFinder::countNear(const int* vertices, int count)
{
  if (!rule_.active())
    return 0;
  // The union of the neighbourhoods, each vertex once.
  std::vector<int> near;
  for (int i = 0; i < count; ++i)
  {
    search(vertices[i], -1, false, rule_.widthEdges * localEdgeLength_[size_t(vertices[i])],
      nearDistance_, nearParent_, nearTouched_);
    near.insert(near.end(), settled_.begin(), settled_.end());
  }
  std::sort(near.begin(), near.end());
  near.erase(std::unique(near.begin(), near.end()), near.end());
  int necks = 0;
  for (const int v : near)
    for (int p = 0; p < PatchCount; ++p)
      necks += neckAt(v, p);
  return necks;
}

std::vector<PatchNeck> findPatchNecks(const PartitionMesh& mesh,
  const std::vector<int>& labels, const NeckRule& rule)
{
  const std::vector<unsigned char> masks = patchVertexMasks(*mesh.surface, labels);
  NeckFinder finder(mesh, labels, masks, rule);
  return finder.all();
}
}
