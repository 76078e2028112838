// The short-edge collapse before meshing (SurfacePreparation.h): what it removes, what it
// keeps, and the surfaces it must leave alone.
#include "SurfaceChecks.h"
#include "SurfacePreparation.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

namespace
{
using ht::SurfaceMesh;

// Mean edge length over the triangles' edges (each interior edge counted twice, as the
// collapse counts them).
double meanEdge(const SurfaceMesh& s)
{
  double total = 0;
  for (Eigen::Index f = 0; f < s.triangles.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      total += (s.points.row(s.triangles(f, k)) - s.points.row(s.triangles(f, (k + 1) % 3))).norm();
  return total / double(3 * s.triangles.rows());
}

double shortestEdge(const SurfaceMesh& s)
{
  double shortest = 1e300;
  for (Eigen::Index f = 0; f < s.triangles.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      shortest = std::min(shortest,
        (s.points.row(s.triangles(f, k)) - s.points.row(s.triangles(f, (k + 1) % 3))).norm());
  return shortest;
}

// The sphere with some vertices pulled next to a neighbour (as marching cubes leaves them
// next to a grid point): edges of 1e-5 to 1e-3 of the mean.
SurfaceMesh sphereWithShortEdges(std::vector<int>& moved)
{
  SurfaceMesh s = ht::testing::icosphere(3);
  std::vector<char> touched(size_t(s.points.rows()), 0);
  const double scales[] = { 1e-5, 1e-4, 1e-3 };
  for (Eigen::Index f = 0, count = 0; f < s.triangles.rows() && count < 9; f += 37)
  {
    const int a = s.triangles(f, 0), b = s.triangles(f, 1);
    if (touched[size_t(a)] || touched[size_t(b)])
      continue;
    touched[size_t(a)] = touched[size_t(b)] = 1;
    const double t = scales[count % 3];
    s.points.row(a) = ((1 - t) * s.points.row(b) + t * s.points.row(a)).normalized();
    moved.push_back(a);
    ++count;
  }
  return s;
}

TEST(ShortEdgeCollapse, RemovesTheShortEdgesAndKeepsAClosedOrientedSphere)
{
  std::vector<int> moved;
  SurfaceMesh s = sphereWithShortEdges(moved);
  const SurfaceMesh input = s;
  const double mean = meanEdge(s);
  ASSERT_LT(shortestEdge(s), 1e-4 * mean);
  std::vector<int> points, triangles;
  const int collapsed = ht::collapseShortEdges(s, 1e-2, points, triangles);
  EXPECT_EQ(collapsed, int(moved.size()));
  EXPECT_EQ(s.points.rows(), input.points.rows() - collapsed);
  EXPECT_EQ(s.triangles.rows(), input.triangles.rows() - 2 * collapsed);
  EXPECT_GT(shortestEdge(s), 1e-2 * mean);
  const ht::SurfaceTopology topology = ht::measureSurfaceTopology(s);
  EXPECT_EQ(topology.eulerCharacteristic, 2);
  EXPECT_EQ(topology.boundaryEdges, 0);
  EXPECT_EQ(topology.nonManifoldEdges, 0);
  EXPECT_EQ(topology.degenerateTriangles, 0);
  // Each kept point is its input point, or the midpoint of a collapsed edge; each kept
  // triangle keeps its input orientation (its normal still points outward).
  ASSERT_EQ(points.size(), size_t(s.points.rows()));
  ASSERT_EQ(triangles.size(), size_t(s.triangles.rows()));
  int midpoints = 0;
  for (Eigen::Index v = 0; v < s.points.rows(); ++v)
  {
    const double move = (s.points.row(v) - input.points.row(points[size_t(v)])).norm();
    EXPECT_LT(move, 1e-2 * mean);
    midpoints += move > 0;
  }
  EXPECT_EQ(midpoints, collapsed);
  for (Eigen::Index f = 0; f < s.triangles.rows(); ++f)
  {
    const Eigen::RowVector3d a = s.points.row(s.triangles(f, 0)), b = s.points.row(s.triangles(f, 1)),
                             c = s.points.row(s.triangles(f, 2));
    EXPECT_GT((b - a).cross(c - a).dot(a + b + c), 0) << "triangle " << f << " turned over";
  }
}

TEST(ShortEdgeCollapse, LeavesSurfacesWithoutShortEdgesAndTheSmallestOnesAlone)
{
  SurfaceMesh sphere = ht::testing::icosphere(3);
  const SurfaceMesh input = sphere;
  std::vector<int> points, triangles;
  EXPECT_EQ(ht::collapseShortEdges(sphere, 1e-2, points, triangles), 0);
  EXPECT_EQ(sphere.points, input.points);
  EXPECT_EQ(sphere.triangles, input.triangles);
  // Off: a fraction of 0.
  std::vector<int> moved;
  SurfaceMesh pulled = sphereWithShortEdges(moved);
  const SurfaceMesh before = pulled;
  EXPECT_EQ(ht::collapseShortEdges(pulled, 0.0, points, triangles), 0);
  EXPECT_EQ(pulled.points, before.points);
  // A tetrahedron with one short edge: collapsing it would leave no solid.
  SurfaceMesh tetrahedron;
  tetrahedron.points.resize(4, 3);
  tetrahedron.points << 0, 0, 0, 1e-6, 0, 0, 0, 1, 0, 0, 0, 1;
  tetrahedron.triangles.resize(4, 3);
  tetrahedron.triangles << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  EXPECT_EQ(ht::collapseShortEdges(tetrahedron, 1e-2, points, triangles), 0);
  EXPECT_EQ(tetrahedron.points.rows(), 4);
}

TEST(ShortEdgeCollapse, PrepareSurfaceCollapsesAndSaysSo)
{
  std::vector<int> moved;
  SurfaceMesh s = sphereWithShortEdges(moved);
  const Eigen::Index inputPoints = s.points.rows();
  ht::SurfacePreparationOptions options;
  ht::SurfacePreparationReport report;
  ASSERT_TRUE(ht::prepareSurface(s, options, report));
  EXPECT_EQ(report.shortEdgesCollapsed, int(moved.size()));
  EXPECT_EQ(s.points.rows(), inputPoints - report.shortEdgesCollapsed);
  bool said = false;
  for (const std::string& change : report.changes)
    said = said || change.find("collapsed") != std::string::npos;
  EXPECT_TRUE(said);
  // Each point maps back to a distinct input point.
  std::vector<int> origin = report.cleaning.originalOfPoint;
  std::sort(origin.begin(), origin.end());
  EXPECT_TRUE(std::adjacent_find(origin.begin(), origin.end()) == origin.end());
  EXPECT_GE(origin.front(), 0);
  EXPECT_LT(origin.back(), int(inputPoints));

  SurfaceMesh kept = sphereWithShortEdges(moved);
  options.shortEdgeFraction = 0;
  ht::SurfacePreparationReport untouched;
  ASSERT_TRUE(ht::prepareSurface(kept, options, untouched));
  EXPECT_EQ(untouched.shortEdgesCollapsed, 0);
  EXPECT_EQ(kept.points.rows(), inputPoints);
}
}
