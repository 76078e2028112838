#include "SurfacePreparation.h"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <tuple>
#include <map>
#include <numeric>
#include <queue>

namespace ht
{
namespace
{
struct EdgeUse
{
  int a, b;     // directed as in the triangle
  int triangle;
};

// Groups the directed edges of all triangles by undirected edge.
std::vector<std::vector<EdgeUse>> edgeUses(const SurfaceMesh& s)
{
  std::map<std::pair<int, int>, std::vector<EdgeUse>> byEdge;
  for (Eigen::Index f = 0; f < s.triangles.rows(); ++f)
    for (int k = 0; k < 3; ++k)
    {
      const int a = s.triangles(f, k), b = s.triangles(f, (k + 1) % 3);
      byEdge[std::minmax(a, b)].push_back({ a, b, int(f) });
    }
  std::vector<std::vector<EdgeUse>> result;
  result.reserve(byEdge.size());
  for (auto& entry : byEdge)
    result.push_back(std::move(entry.second));
  return result;
}

int findRoot(std::vector<int>& parent, int x)
{
  while (parent[size_t(x)] != x)
    x = parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
  return x;
}

// Keeps the triangles of the largest edge-connected component (by area).
int keepLargestComponent(SurfaceMesh& s, std::vector<int>& originalOfTriangle)
{
  const int nf = int(s.triangles.rows());
  std::vector<int> parent(static_cast<size_t>(nf));
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& uses : edgeUses(s))
    for (size_t k = 1; k < uses.size(); ++k)
      parent[size_t(findRoot(parent, uses[k].triangle))] = findRoot(parent, uses[0].triangle);
  std::map<int, double> area;
  for (int f = 0; f < nf; ++f)
  {
    const Eigen::Vector3d p = s.points.row(s.triangles(f, 0)), q = s.points.row(s.triangles(f, 1)),
                          r = s.points.row(s.triangles(f, 2));
    area[findRoot(parent, f)] += (q - p).cross(r - p).norm();
  }
  if (area.size() <= 1)
    return 0;
  const int keep = std::max_element(area.begin(), area.end(),
    [](const auto& x, const auto& y) { return x.second < y.second; })->first;
  Triangles kept(nf, 3);
  std::vector<int> origin;
  int count = 0;
  for (int f = 0; f < nf; ++f)
    if (findRoot(parent, f) == keep)
    {
      kept.row(count++) = s.triangles.row(f);
      origin.push_back(originalOfTriangle[size_t(f)]);
    }
  s.triangles = kept.topRows(count);
  originalOfTriangle = origin;
  return int(area.size()) - 1;
}

// Flips triangles so that every edge is used once in each direction. Returns the number
// flipped, or -1 when the surface is not orientable.
int orientConsistently(SurfaceMesh& s)
{
  const int nf = int(s.triangles.rows());
  std::vector<std::vector<std::pair<int, bool>>> neighbours(static_cast<size_t>(nf)); // (g, same direction)
  for (const auto& uses : edgeUses(s))
    if (uses.size() == 2)
    {
      const bool same = uses[0].a == uses[1].a;
      neighbours[size_t(uses[0].triangle)].push_back({ uses[1].triangle, same });
      neighbours[size_t(uses[1].triangle)].push_back({ uses[0].triangle, same });
    }
  std::vector<signed char> flip(static_cast<size_t>(nf), -1);
  int flipped = 0;
  for (int seed = 0; seed < nf; ++seed)
  {
    if (flip[size_t(seed)] >= 0)
      continue;
    flip[size_t(seed)] = 0;
    std::queue<int> queue;
    queue.push(seed);
    while (!queue.empty())
    {
      const int f = queue.front();
      queue.pop();
      for (const auto& [g, same] : neighbours[size_t(f)])
      {
        // Directions agree after flipping when (same XOR flip f XOR flip g) is false.
        const signed char wanted = static_cast<signed char>(same ? !flip[size_t(f)] : flip[size_t(f)]);
        if (flip[size_t(g)] < 0)
        {
          flip[size_t(g)] = wanted;
          queue.push(g);
        }
        else if (flip[size_t(g)] != wanted)
          return -1;
      }
    }
  }
  for (int f = 0; f < nf; ++f)
    if (flip[size_t(f)] == 1)
    {
      std::swap(s.triangles(f, 1), s.triangles(f, 2));
      ++flipped;
    }
  return flipped;
}
}

int collapseShortEdges(SurfaceMesh& surface, double fraction, std::vector<int>& originalOfPoint,
  std::vector<int>& originalOfTriangle)
{
  const Eigen::Index n = surface.points.rows(), m = surface.triangles.rows();
  if (!(fraction > 0) || m == 0)
    return 0;
  double total = 0;
  for (Eigen::Index f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k)
      total += (surface.points.row(surface.triangles(f, k)) -
        surface.points.row(surface.triangles(f, (k + 1) % 3))).norm();
  const double threshold = fraction * total / double(3 * m); // each edge counted twice
  Points x = surface.points;
  Triangles t = surface.triangles;
  std::vector<char> aliveTriangle(size_t(m), 1), alivePoint(size_t(n), 1);
  std::vector<std::vector<int>> around(static_cast<size_t>(n));
  for (Eigen::Index f = 0; f < m; ++f)
    for (int k = 0; k < 3; ++k)
      around[size_t(t(f, k))].push_back(int(f));
  const auto normal = [&](int f, int from, const Eigen::RowVector3d& to) {
    Eigen::RowVector3d p[3];
    for (int k = 0; k < 3; ++k)
      p[k] = t(f, k) == from ? to : Eigen::RowVector3d(x.row(t(f, k)));
    return Eigen::Vector3d((p[1] - p[0]).cross(p[2] - p[0]).transpose());
  };
  const auto neighbours = [&](int v) {
    std::vector<int> list;
    for (int f : around[size_t(v)])
      for (int k = 0; k < 3; ++k)
        if (t(f, k) != v)
          list.push_back(t(f, k));
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    return list;
  };
  int collapsed = 0, living = int(n);
  for (bool changed = true; changed && living > 4;)
  {
    changed = false;
    std::vector<std::tuple<double, int, int>> shortEdges;
    for (Eigen::Index f = 0; f < m; ++f)
      if (aliveTriangle[size_t(f)])
        for (int k = 0; k < 3; ++k)
        {
          const int a = t(f, k), b = t(f, (k + 1) % 3);
          const double length = (x.row(a) - x.row(b)).norm();
          if (a < b && length < threshold)
            shortEdges.emplace_back(length, a, b);
        }
    std::sort(shortEdges.begin(), shortEdges.end());
    for (const auto& [length, a, b] : shortEdges)
    {
      if (!alivePoint[size_t(a)] || !alivePoint[size_t(b)] || living <= 4)
        continue;
      if ((x.row(a) - x.row(b)).norm() >= threshold)
        continue;
      // The link condition: a and b share exactly the two vertices opposite their edge,
      // so the collapse keeps the surface a closed 2-manifold of the same genus.
      std::vector<int> shared, both;
      for (int f : around[size_t(a)])
        if (t(f, 0) == b || t(f, 1) == b || t(f, 2) == b)
          both.push_back(f);
      const std::vector<int> na = neighbours(a), nb = neighbours(b);
      std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(shared));
      if (both.size() != 2 || shared.size() != 2)
        continue;
      // No triangle left around the new point turns over or becomes degenerate.
      const Eigen::RowVector3d middle = 0.5 * (x.row(a) + x.row(b));
      bool safe = true;
      for (const int v : { a, b })
        for (int f : around[size_t(v)])
        {
          if (f == both[0] || f == both[1])
            continue;
          const Eigen::Vector3d before = normal(f, -1, middle), after = normal(f, v, middle);
          if (!(after.norm() > 0) || before.dot(after) <= 0)
            safe = false;
        }
      if (!safe)
        continue;
      x.row(a) = middle;
      for (int f : both)
        aliveTriangle[size_t(f)] = 0;
      std::vector<int> merged;
      for (int f : around[size_t(a)])
        if (aliveTriangle[size_t(f)])
          merged.push_back(f);
      for (int f : around[size_t(b)])
        if (aliveTriangle[size_t(f)])
        {
          for (int k = 0; k < 3; ++k)
            if (t(f, k) == b)
              t(f, k) = a;
          merged.push_back(f);
        }
      around[size_t(a)] = std::move(merged);
      for (int v : shared)
        around[size_t(v)].erase(std::remove_if(around[size_t(v)].begin(), around[size_t(v)].end(),
                                  [&](int f) { return !aliveTriangle[size_t(f)]; }),
          around[size_t(v)].end());
      around[size_t(b)].clear();
      alivePoint[size_t(b)] = 0;
      --living;
      ++collapsed;
      changed = true;
    }
  }
  if (collapsed == 0)
    return 0;
  std::vector<int> index(size_t(n), -1), points, triangles;
  for (Eigen::Index v = 0; v < n; ++v)
    if (alivePoint[size_t(v)])
    {
      index[size_t(v)] = int(points.size());
      points.push_back(originalOfPoint.empty() ? int(v) : originalOfPoint[size_t(v)]);
    }
  for (Eigen::Index f = 0; f < m; ++f)
    if (aliveTriangle[size_t(f)])
      triangles.push_back(int(f));
  SurfaceMesh result;
  result.points.resize(Eigen::Index(points.size()), 3);
  for (Eigen::Index v = 0; v < n; ++v)
    if (index[size_t(v)] >= 0)
      result.points.row(index[size_t(v)]) = x.row(v);
  result.triangles.resize(Eigen::Index(triangles.size()), 3);
  std::vector<int> triangleOrigin;
  for (size_t r = 0; r < triangles.size(); ++r)
  {
    for (int k = 0; k < 3; ++k)
      result.triangles(Eigen::Index(r), k) = index[size_t(t(triangles[r], k))];
    triangleOrigin.push_back(originalOfTriangle.empty() ? triangles[r] : originalOfTriangle[size_t(triangles[r])]);
  }
  surface = std::move(result);
  originalOfPoint = std::move(points);
  originalOfTriangle = std::move(triangleOrigin);
  return collapsed;
}

int countNonManifoldVertices(const SurfaceMesh& s)
{
  // The link of a vertex: its triangles, joined when they share an edge at the vertex.
  const Eigen::Index nv = s.points.rows();
  std::vector<std::vector<int>> trianglesOf(static_cast<size_t>(nv));
  for (Eigen::Index f = 0; f < s.triangles.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      trianglesOf[size_t(s.triangles(f, k))].push_back(int(f));
  int bad = 0;
  for (Eigen::Index v = 0; v < nv; ++v)
  {
    const auto& fan = trianglesOf[size_t(v)];
    if (fan.size() < 2)
      continue;
    std::vector<int> parent(fan.size());
    std::iota(parent.begin(), parent.end(), 0);
    std::map<int, int> firstWithNeighbour; // other vertex -> fan index
    for (size_t i = 0; i < fan.size(); ++i)
      for (int k = 0; k < 3; ++k)
      {
        const int w = s.triangles(fan[i], k);
        if (w == v)
          continue;
        auto [it, inserted] = firstWithNeighbour.emplace(w, int(i));
        if (!inserted)
          parent[size_t(findRoot(parent, int(i)))] = findRoot(parent, it->second);
      }
    int roots = 0;
    for (size_t i = 0; i < fan.size(); ++i)
      roots += findRoot(parent, int(i)) == int(i);
    bad += roots > 1;
  }
  return bad;
}

Status prepareSurface(SurfaceMesh& surface, const SurfacePreparationOptions& options,
  SurfacePreparationReport& report)
{
  report = SurfacePreparationReport();
  if (surface.points.rows() == 0 || surface.triangles.rows() == 0)
    return Status::failure("the surface is empty (no points or no triangles)");
  if (const Status finite = checkFiniteCoordinates(surface.points); !finite)
    return Status::failure("the surface: " + finite.message);
  // Exact predicates (here and in TetGen) square and cube coordinate differences: beyond
  // this they would overflow.
  constexpr double kLargestCoordinate = 1e30;
  if (surface.points.cwiseAbs().maxCoeff() > kLargestCoordinate)
    return Status::failure("the surface has coordinates beyond 1e30 in magnitude; rescale it");
  if (surface.triangles.minCoeff() < 0 || surface.triangles.maxCoeff() >= surface.points.rows())
    return Status::failure("the surface has triangles with invalid point indices");

  surface = cleanSurface(surface, report.cleaning);
  if (!report.cleaning.summary().empty())
    report.changes.push_back("input surface cleaned: " + report.cleaning.summary());
  if (surface.triangles.rows() == 0)
    return Status::failure("the surface has no triangle with three distinct points");

  // Non-manifold first: a fin or two solids touching at a vertex also look open or
  // disconnected, but the non-manifold part is the cause to name.
  SurfaceTopology topo = measureSurfaceTopology(surface);
  if (topo.nonManifoldEdges > 0)
    return Status::failure("the surface is non-manifold: " + std::to_string(topo.nonManifoldEdges) +
      " edges are shared by more than two triangles");
  report.nonManifoldVertices = countNonManifoldVertices(surface);
  if (report.nonManifoldVertices > 0)
    return Status::failure("the surface is non-manifold at " + std::to_string(report.nonManifoldVertices) +
      " vertices (their triangles form more than one fan)");
  if (topo.boundaryEdges > 0)
    return Status::failure("the surface is open: " + std::to_string(topo.boundaryEdges) +
      " boundary edges (a closed surface has none)");
  if (topo.components > 1)
  {
    if (!options.keepLargestComponent)
      return Status::failure("the surface has " + std::to_string(topo.components) +
        " connected components (one closed surface is needed; the option to keep the largest "
        "component drops the others)");
    report.droppedComponents = keepLargestComponent(surface, report.cleaning.originalOfTriangle);
    // Re-clean to drop the points of the removed components.
    SurfaceCleaning again;
    surface = cleanSurface(surface, again);
    std::vector<int> points, triangles;
    for (int p : again.originalOfPoint)
      points.push_back(report.cleaning.originalOfPoint[size_t(p)]);
    for (int t : again.originalOfTriangle)
      triangles.push_back(report.cleaning.originalOfTriangle[size_t(t)]);
    report.cleaning.originalOfPoint = points;
    report.cleaning.originalOfTriangle = triangles;
    report.changes.push_back("kept the largest of " + std::to_string(topo.components) +
      " components (" + std::to_string(report.droppedComponents) + " dropped)");
    topo = measureSurfaceTopology(surface);
  }
  if (topo.eulerCharacteristic != 2)
    return Status::failure("the surface has genus " + std::to_string((2 - topo.eulerCharacteristic) / 2) +
      " (Euler characteristic " + std::to_string(topo.eulerCharacteristic) +
      "); only genus-0 solids map onto a cuboid");

  report.reorientedTriangles = orientConsistently(surface);
  if (report.reorientedTriangles < 0)
    return Status::failure("the surface is not orientable");
  if (report.reorientedTriangles > 0)
    report.changes.push_back(std::to_string(report.reorientedTriangles) +
      " triangles flipped to agree with their neighbours' orientation");
  report.shortEdgesCollapsed = collapseShortEdges(surface, options.shortEdgeFraction,
    report.cleaning.originalOfPoint, report.cleaning.originalOfTriangle);
  if (report.shortEdgesCollapsed > 0)
  {
    char percent[32];
    std::snprintf(percent, sizeof percent, "%g%%", 100 * options.shortEdgeFraction);
    report.changes.push_back(std::to_string(report.shortEdgesCollapsed) + " edges shorter than " +
      percent + " of the mean edge length collapsed to their midpoints");
  }
  topo = measureSurfaceTopology(surface);
  if (topo.degenerateTriangles > 0)
    return Status::failure("the surface has " + std::to_string(topo.degenerateTriangles) +
      " degenerate (zero-area) triangles");
  if (topo.signedVolume < 0)
  {
    surface.triangles.col(1).swap(surface.triangles.col(2));
    report.reversed = true;
    report.changes.push_back("the surface was oriented inward; turned outward");
    topo.signedVolume = -topo.signedVolume;
  }
  if (!(topo.signedVolume > 0))
    return Status::failure("the surface encloses no volume");

  if (options.checkSelfIntersections || options.repairSelfIntersections)
  {
    const SelfIntersectionReport crossings = findSelfIntersections(surface);
    report.selfIntersectionsFound = crossings.pairs;
    report.selfIntersectionsLeft = crossings.pairs;
    if (crossings.pairs > 0 && options.repairSelfIntersections)
    {
      Status repaired = repairSelfIntersections(surface, report.repairHausdorff);
      if (!repaired)
        return repaired;
      // The repaired surface passes every check again: CGAL may leave it open, flat
      // (zero volume) or inward (found by fuzzing, Testing/Fuzz/corpus/regression-*).
      SurfacePreparationOptions recheck;
      recheck.shortEdgeFraction = options.shortEdgeFraction; // 0 keeps the repair's surface too
      SurfacePreparationReport second;
      const Status valid = prepareSurface(surface, recheck, second);
      report.selfIntersectionsLeft = second.selfIntersectionsFound;
      if (second.selfIntersectionsFound > 0)
        return Status::failure("the self-intersection repair left " +
          std::to_string(second.selfIntersectionsFound) + " of " + std::to_string(crossings.pairs) +
          " crossing triangle pairs");
      if (!valid)
        return Status::failure("after repairing " + std::to_string(crossings.pairs) +
          " self-intersecting triangle pairs: " + valid.message);
      // The repair re-triangulates: input triangles no longer map one to one.
      report.cleaning.originalOfPoint.assign(size_t(surface.points.rows()), -1);
      report.cleaning.originalOfTriangle.assign(size_t(surface.triangles.rows()), -1);
      report.changes.push_back("repaired " + std::to_string(crossings.pairs) +
        " self-intersecting triangle pairs (" + std::to_string(report.selfIntersectionsLeft) +
        " left, Hausdorff distance " + std::to_string(report.repairHausdorff) + ")");
      for (const std::string& change : second.changes)
        report.changes.push_back("after the repair: " + change);
      report.reorientedTriangles += second.reorientedTriangles;
      report.shortEdgesCollapsed += second.shortEdgesCollapsed;
      report.reversed = report.reversed != second.reversed;
      topo = second.topology;
    }
    else if (crossings.pairs > 0)
      return Status::failure("the surface intersects itself: " + std::to_string(crossings.pairs) +
        " pairs of crossing triangles (first: input triangles " +
        std::to_string(report.cleaning.originalOfTriangle[size_t(crossings.firstTriangle)]) + " and " +
        std::to_string(report.cleaning.originalOfTriangle[size_t(crossings.secondTriangle)]) +
        "); use the self-intersection repair option");
  }
  report.topology = topo;
  return Status::success();
}
}
