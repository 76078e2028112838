// Counting crossing triangle pairs.
#include "SelfIntersections.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

TEST(SelfIntersections, ClosedSphereHasNone)
{
  EXPECT_EQ(ht::findSelfIntersections(ht::testing::icosphere(3)).pairs, 0);
}

TEST(SelfIntersections, TwoInterpenetratingSpheresCross)
{
  const ht::SurfaceMesh a = ht::testing::icosphere(2);
  ht::SurfaceMesh both;
  both.points.resize(2 * a.points.rows(), 3);
  both.points << a.points, (a.points.rowwise() + Eigen::RowVector3d(0.9, 0.1, 0.05));
  both.triangles.resize(2 * a.triangles.rows(), 3);
  both.triangles << a.triangles, (a.triangles.array() + int(a.points.rows())).matrix();
  const ht::SelfIntersectionReport report = ht::findSelfIntersections(both);
  // The two spheres meet along a circle, crossed by many triangle pairs.
  EXPECT_GT(report.pairs, 10);
  EXPECT_GE(report.firstTriangle, 0);
  EXPECT_LT(report.firstTriangle, int(a.triangles.rows()));
  EXPECT_GE(report.secondTriangle, int(a.triangles.rows()));
}

TEST(SelfIntersections, OnePushedVertexIsFound)
{
  // Pushing one vertex of a sphere through the opposite side makes its triangles cross.
  ht::SurfaceMesh s = ht::testing::icosphere(2);
  s.points.row(0) = -1.3 * s.points.row(0);
  EXPECT_GT(ht::findSelfIntersections(s).pairs, 0);
}

TEST(SelfIntersections, RealMeshesAreClean)
{
  for (const char* name : { "bunny.obj", "spot.obj" })
  {
    const std::string path = ht::testing::sharedMesh(name);
    if (path.empty())
      GTEST_SKIP() << "the shared data folder is absent";
    EXPECT_EQ(ht::findSelfIntersections(ht::testing::readObj(path)).pairs, 0) << name;
  }
}

namespace
{
ht::SurfaceMesh mesh(std::initializer_list<Eigen::RowVector3d> points,
  std::initializer_list<Eigen::RowVector3i> triangles)
{
  ht::SurfaceMesh s;
  s.points.resize(Eigen::Index(points.size()), 3);
  s.triangles.resize(Eigen::Index(triangles.size()), 3);
  Eigen::Index i = 0;
  for (const auto& p : points)
    s.points.row(i++) = p;
  i = 0;
  for (const auto& t : triangles)
    s.triangles.row(i++) = t;
  return s;
}
}

TEST(SelfIntersections, BoxHasNone)
{
  EXPECT_EQ(ht::findSelfIntersections(ht::testing::boxSurface(2, 1, 1.5, 3)).pairs, 0);
}

TEST(SelfIntersections, FoldAcrossASharedEdgeIsFound)
{
  // Two coplanar triangles on the same side of their shared edge overlap (TetGen crashed
  // on such a fold found by fuzzing); on opposite sides they do not.
  EXPECT_EQ(ht::findSelfIntersections(mesh({ { 0, 0, 0 }, { 2, 0, 0 }, { 1, 1, 0 }, { 1, 2, 0 } },
                                        { { 0, 1, 2 }, { 1, 0, 3 } })).pairs, 1);
  EXPECT_EQ(ht::findSelfIntersections(mesh({ { 0, 0, 0 }, { 2, 0, 0 }, { 1, 1, 0 }, { 1, -1, 0 } },
                                        { { 0, 1, 2 }, { 1, 0, 3 } })).pairs, 0);
}

TEST(SelfIntersections, CoplanarOverlapAndTouchingAreFound)
{
  // Sharing one vertex, coplanar, one wedge inside the other.
  EXPECT_EQ(ht::findSelfIntersections(mesh({ { 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 }, { 1, 1, 0 }, { 2, 1, 0 } },
                                        { { 0, 1, 2 }, { 0, 3, 4 } })).pairs, 1);
  // Sharing nothing: a corner of one lies on the face of the other.
  EXPECT_EQ(ht::findSelfIntersections(mesh({ { 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 }, { 1, 1, 0 }, { 1, 1, 1 }, { 2, 1, 1 } },
                                        { { 0, 1, 2 }, { 3, 4, 5 } })).pairs, 1);
  // Sharing one vertex, not coplanar, meeting only there.
  EXPECT_EQ(ht::findSelfIntersections(mesh({ { 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 }, { 1, 1, 1 }, { 2, 1, 1 } },
                                        { { 0, 1, 2 }, { 0, 3, 4 } })).pairs, 0);
}
