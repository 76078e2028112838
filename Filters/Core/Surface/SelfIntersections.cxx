#include "SelfIntersections.h"

#include "Orientation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace ht
{
namespace
{
using P = const double*;

// A point off the plane of the (non-degenerate) triangle abc: orientation3d(x, y, z, off)
// then gives, exactly, the orientation of x, y, z within that plane.
Eigen::Vector3d offPlanePoint(P a, P b, P c)
{
  const Eigen::Vector3d pa(a[0], a[1], a[2]), pb(b[0], b[1], b[2]), pc(c[0], c[1], c[2]);
  const Eigen::Vector3d n = (pb - pa).cross(pc - pa);
  const double scale = std::max({ (pb - pa).norm(), (pc - pa).norm(), 1e-300 });
  Eigen::Vector3d off = pa + scale * n.normalized();
  for (int tries = 0; tries < 4 && orientation3d(a, b, c, off.data()) == 0; ++tries)
    off = pa + (4.0 * (tries + 1)) * scale * n.normalized();
  return off;
}

// Is x, known collinear with segment pq, on the closed segment?
bool onSegment(P p, P q, P x)
{
  for (int d = 0; d < 3; ++d)
    if (x[d] < std::min(p[d], q[d]) || x[d] > std::max(p[d], q[d]))
      return false;
  return true;
}

// Do the closed segments pq and rs, in the plane of `off`'s triangle, meet?
bool segmentsMeetInPlane(P p, P q, P r, P s, P off)
{
  const int d1 = orientation3d(r, s, p, off), d2 = orientation3d(r, s, q, off);
  const int d3 = orientation3d(p, q, r, off), d4 = orientation3d(p, q, s, off);
  if (d1 * d2 < 0 && d3 * d4 < 0)
    return true;
  return (d1 == 0 && onSegment(r, s, p)) || (d2 == 0 && onSegment(r, s, q)) ||
    (d3 == 0 && onSegment(p, q, r)) || (d4 == 0 && onSegment(p, q, s));
}

// Does the closed segment pq meet the closed triangle abc (exact predicates)? Coplanar
// segments are tested within the plane.
bool segmentMeetsTriangle(P p, P q, P a, P b, P c)
{
  const int sp = orientation3d(a, b, c, p), sq = orientation3d(a, b, c, q);
  if (sp == sq && sp != 0)
    return false;
  if (sp == 0 && sq == 0)
  {
    const Eigen::Vector3d offPoint = offPlanePoint(a, b, c);
    const P off = offPoint.data();
    const int s = orientation3d(a, b, c, off);
    auto inside = [&](P x) {
      const int o1 = orientation3d(a, b, x, off), o2 = orientation3d(b, c, x, off),
                o3 = orientation3d(c, a, x, off);
      return o1 * s >= 0 && o2 * s >= 0 && o3 * s >= 0;
    };
    return inside(p) || inside(q) || segmentsMeetInPlane(p, q, a, b, off) ||
      segmentsMeetInPlane(p, q, b, c, off) || segmentsMeetInPlane(p, q, c, a, off);
  }
  const int s1 = orientation3d(p, q, a, b), s2 = orientation3d(p, q, b, c),
            s3 = orientation3d(p, q, c, a);
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

// Do triangles f and g meet anywhere but in the vertices and edge they share?
// Closed triangles meet iff an edge of one meets the other. With one shared vertex v,
// any other common point makes the edge opposite v of one triangle meet the other. With
// a shared edge, they overlap only when coplanar with the far corners on the same side
// (a fold).
bool trianglesIntersect(const SurfaceMesh& s, int f, int g)
{
  auto point = [&s](int triangle, int corner) { return &s.points(s.triangles(triangle, corner), 0); };
  int sharedF[3], sharedG[3], shared = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      if (s.triangles(f, a) == s.triangles(g, b))
      {
        sharedF[shared] = a;
        sharedG[shared] = b;
        ++shared;
      }
  if (shared == 3)
    return true; // the same triangle twice
  if (shared == 2)
  {
    const int cf = 3 - sharedF[0] - sharedF[1], cg = 3 - sharedG[0] - sharedG[1];
    P a = point(f, sharedF[0]), b = point(f, sharedF[1]), c = point(f, cf), d = point(g, cg);
    if (orientation3d(a, b, c, d) != 0)
      return false;
    const Eigen::Vector3d off = offPlanePoint(a, b, c);
    return orientation3d(a, b, c, off.data()) * orientation3d(a, b, d, off.data()) > 0;
  }
  if (shared == 1)
  {
    const int vf = sharedF[0], vg = sharedG[0];
    return segmentMeetsTriangle(point(f, (vf + 1) % 3), point(f, (vf + 2) % 3), point(g, 0),
             point(g, 1), point(g, 2)) ||
      segmentMeetsTriangle(point(g, (vg + 1) % 3), point(g, (vg + 2) % 3), point(f, 0),
        point(f, 1), point(f, 2));
  }
  for (int k = 0; k < 3; ++k)
  {
    if (segmentMeetsTriangle(point(f, k), point(f, (k + 1) % 3), point(g, 0), point(g, 1), point(g, 2)))
      return true;
    if (segmentMeetsTriangle(point(g, k), point(g, (k + 1) % 3), point(f, 0), point(f, 1), point(f, 2)))
      return true;
  }
  return false;
}
}

SelfIntersectionReport findSelfIntersections(const SurfaceMesh& surface)
{
  SelfIntersectionReport report;
  const int nf = int(surface.triangles.rows());
  if (nf < 2)
    return report;
  std::vector<Eigen::AlignedBox3d> boxes(static_cast<size_t>(nf));
  Eigen::AlignedBox3d all;
  double meanDiagonal = 0;
  for (int f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
      boxes[size_t(f)].extend(Eigen::Vector3d(surface.points.row(surface.triangles(f, k))));
    all.extend(boxes[size_t(f)]);
    meanDiagonal += boxes[size_t(f)].diagonal().norm() / nf;
  }
  // Cells about the size of a triangle: each triangle touches a few cells. A few huge
  // triangles among small ones would touch very many: the cells grow until the triangles
  // touch at most 64 cells each on average.
  double cell = std::max(meanDiagonal, 1e-12 * all.diagonal().norm());
  auto span = [&](int f, int d, double size) {
    return std::pair<long, long>(long((boxes[size_t(f)].min()[d] - all.min()[d]) / size),
      long((boxes[size_t(f)].max()[d] - all.min()[d]) / size));
  };
  for (;;)
  {
    double touched = 0;
    for (int f = 0; f < nf; ++f)
    {
      double cells = 1;
      for (int d = 0; d < 3; ++d)
        cells *= double((boxes[size_t(f)].max()[d] - boxes[size_t(f)].min()[d]) / cell) + 2;
      touched += cells;
    }
    if (touched <= 64.0 * nf)
      break;
    cell *= 2;
  }
  auto key = [](long x, long y, long z) {
    return (static_cast<unsigned long long>(x & 0x1fffff) << 42) |
      (static_cast<unsigned long long>(y & 0x1fffff) << 21) | static_cast<unsigned long long>(z & 0x1fffff);
  };
  std::unordered_map<unsigned long long, std::vector<int>> grid;
  for (int f = 0; f < nf; ++f)
  {
    const auto [x0, x1] = span(f, 0, cell);
    const auto [y0, y1] = span(f, 1, cell);
    const auto [z0, z1] = span(f, 2, cell);
    for (long x = x0; x <= x1; ++x)
      for (long y = y0; y <= y1; ++y)
        for (long z = z0; z <= z1; ++z)
          grid[key(x, y, z)].push_back(f);
  }
  std::vector<std::pair<int, int>> candidates;
  for (const auto& entry : grid)
  {
    const std::vector<int>& members = entry.second;
    for (size_t i = 0; i < members.size(); ++i)
      for (size_t j = i + 1; j < members.size(); ++j)
      {
        const int f = members[i], g = members[j];
        if (boxes[size_t(f)].intersects(boxes[size_t(g)]))
          candidates.emplace_back(std::min(f, g), std::max(f, g));
      }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  for (const auto& [f, g] : candidates)
  {
    if (!trianglesIntersect(surface, f, g))
      continue;
    if (report.pairs++ == 0)
    {
      report.firstTriangle = f;
      report.secondTriangle = g;
    }
  }
  return report;
}
}
