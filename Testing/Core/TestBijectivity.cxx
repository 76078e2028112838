// The bijectivity repair (Bijectivity.h): the boundary made one to one onto the cuboid's
// surface, then the interior untangled against it. Constructed folds on a cube; the real
// meshes are in Testing/Pipeline (TestPipeline, EnforceBijectivity).
#include "Bijectivity.h"
#include "BoundaryEmbedding.h"
#include "MapQuality.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <random>

namespace
{
using ht::testing::cubeFaceMasks;

using ht::testing::vertexAt;

// Fixed coordinates exactly at their face values (the scales or 0).
int offFace(const std::vector<unsigned char>& masks, const Eigen::Vector3d& scales,
  const ht::Points& parameter)
{
  int off = 0;
  for (Eigen::Index i = 0; i < parameter.rows(); ++i)
    for (int k = 0; k < 3; ++k)
    {
      if (masks[size_t(i)] & (1u << (2 * k)))
        off += parameter(i, k) != scales[k];
      if (masks[size_t(i)] & (1u << (2 * k + 1)))
        off += parameter(i, k) != 0.0;
    }
  return off;
}

// A cube map with a front patch vertex pushed across its neighbours inside the face, a
// front/left border vertex pushed past the next one along its edge, and (optionally) an
// interior vertex pushed through its neighbours.
struct FoldedCube
{
  ht::TetMesh mesh = ht::testing::unitCubeTets(5);
  std::vector<unsigned char> masks = cubeFaceMasks(mesh);
  Eigen::Vector3d scales{ 1.0, 1.3, 0.8 };
  ht::Points parameter;
  Eigen::Index front = -1, border = -1, interior = -1;
  explicit FoldedCube(bool foldInterior)
  {
    parameter = mesh.points * scales.asDiagonal();
    front = vertexAt(mesh, 1.0, 0.4, 0.4);
    border = vertexAt(mesh, 1.0, 1.0, 0.6);
    interior = vertexAt(mesh, 0.4, 0.4, 0.6);
    parameter(front, 1) += 0.5 * scales[1]; // two columns across
    parameter(front, 2) += 0.3 * scales[2];
    parameter(border, 2) -= 0.45 * scales[2]; // past two neighbours along the edge
    if (foldInterior)
      parameter.row(interior) += Eigen::RowVector3d(0.35, 0.4, -0.3);
  }
};
}

TEST(BoundaryEmbedding, UnfoldsFacesAndBordersAndKeepsFixedCoordinates)
{
  FoldedCube c(false);
  ASSERT_GE(c.front, 0);
  ASSERT_GE(c.border, 0);
  const ht::Points input = c.parameter;
  const int before = ht::countFoldedBoundaryTriangles(c.mesh, c.masks, c.parameter);
  ASSERT_GE(before, 4);

  ht::BoundaryEmbeddingReport report;
  const ht::Status ok =
    ht::embedBoundaryBijectively(c.mesh, c.masks, c.scales, c.parameter, report);
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_EQ(report.foldedBefore, before);
  EXPECT_EQ(report.foldedAfter, 0);
  EXPECT_EQ(ht::countFoldedBoundaryTriangles(c.mesh, c.masks, c.parameter), 0);
  EXPECT_EQ(report.bordersRepaired, 1);
  EXPECT_GE(report.facesRepaired, 1);
  EXPECT_EQ(offFace(c.masks, c.scales, c.parameter), 0);
  // Interior vertices are not touched, nor faces that were not folded.
  for (Eigen::Index i = 0; i < c.parameter.rows(); ++i)
    if (c.masks[size_t(i)] == 0 || (c.masks[size_t(i)] & (1u << ht::Front)) == 0)
      EXPECT_TRUE((c.parameter.row(i).array() == input.row(i).array()).all()) << "vertex " << i;
  // The border is strictly monotone again along its edge.
  std::vector<std::pair<double, double>> border; // (source z, parameter z)
  for (Eigen::Index i = 0; i < c.parameter.rows(); ++i)
    if ((c.masks[size_t(i)] & 5u) == 5u) // front and left
      border.emplace_back(c.mesh.points(i, 2), c.parameter(i, 2));
  std::sort(border.begin(), border.end());
  ASSERT_EQ(border.size(), 6u);
  for (size_t k = 1; k < border.size(); ++k)
    EXPECT_GT(border[k].second, border[k - 1].second);
}

TEST(BoundaryEmbedding, LeavesAOneToOneBoundaryUnchanged)
{
  const ht::TetMesh mesh = ht::testing::unitCubeTets(3);
  const auto masks = cubeFaceMasks(mesh);
  ht::Points parameter = mesh.points;
  parameter.col(1) = parameter.col(1).array().square(); // monotone: one to one
  const ht::Points input = parameter;
  ht::BoundaryEmbeddingReport report;
  ASSERT_TRUE(ht::embedBoundaryBijectively(mesh, masks, Eigen::Vector3d::Ones(), parameter, report).ok);
  EXPECT_EQ(report.foldedBefore, 0);
  EXPECT_EQ(report.movedVertices, 0);
  EXPECT_TRUE((parameter.array() == input.array()).all());
}

TEST(BoundaryEmbedding, RejectsUnusableLayouts)
{
  const ht::TetMesh mesh = ht::testing::unitCubeTets(3);
  auto masks = cubeFaceMasks(mesh);
  ht::Points parameter = mesh.points;
  ht::BoundaryEmbeddingReport report;
  EXPECT_FALSE(ht::embedBoundaryBijectively(mesh, masks, Eigen::Vector3d(1, 0, 1), parameter, report).ok);
  // A corner lost: the triangles around it no longer lie on one patch.
  const Eigen::Index corner = vertexAt(mesh, 1, 1, 1);
  ASSERT_GE(corner, 0);
  masks[size_t(corner)] = 1u << ht::Front;
  const ht::Status ok =
    ht::embedBoundaryBijectively(mesh, masks, Eigen::Vector3d::Ones(), parameter, report);
  EXPECT_FALSE(ok.ok);
  EXPECT_NE(ok.message.find("patch"), std::string::npos) << ok.message;
  EXPECT_TRUE((parameter.array() == mesh.points.array()).all());
}

TEST(Bijectivity, RepairsBoundaryAndInteriorFolds)
{
  FoldedCube c(true);
  ASSERT_GE(c.interior, 0);
  const int before = ht::measureMapQuality(c.mesh, c.parameter).inverted;
  ASSERT_GT(before, 10);
  ht::BijectivityReport report;
  const ht::Status ok = ht::repairBijectivity(c.mesh, c.masks, c.scales, c.parameter, report);
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_EQ(report.invertedBefore, before);
  EXPECT_TRUE(report.bijective);
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(ht::measureMapQuality(c.mesh, c.parameter).inverted, 0);
  EXPECT_EQ(ht::measureMapQuality(c.mesh, c.parameter).flatImage, 0);
  EXPECT_EQ(ht::countOutsideCuboid(c.parameter, c.scales), 0);
  EXPECT_EQ(offFace(c.masks, c.scales, c.parameter), 0);
  EXPECT_EQ(ht::countFoldedBoundaryTriangles(c.mesh, c.masks, c.parameter), 0);
}

TEST(Bijectivity, OptimizesASqueezedBoundaryFirstAndTheSolidInFewerSteps)
{
  // The map squeezed towards x = 0 (u = x^8), boundary and interior, and the interior
  // folded: the side patches' triangles have areas down to 1e-7 of their own, as the
  // boundary embedding leaves them on real meshes (bunny turned: 1e-8). With the boundary's
  // map optimized alone first (the default), the solid's optimization starts from a
  // boundary in shape; without it, its barrier rules the first Newton steps.
  ht::TetMesh mesh = ht::testing::unitCubeTets(6);
  const auto masks = cubeFaceMasks(mesh);
  const Eigen::Vector3d scales(1.0, 1.2, 0.9);
  ht::Points squeezed = mesh.points * scales.asDiagonal();
  squeezed.col(0) = mesh.points.col(0).array().pow(8.0).matrix() * scales[0];
  std::mt19937 random(5);
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  for (Eigen::Index i = 0; i < squeezed.rows(); ++i)
    if (masks[size_t(i)] == 0)
      for (int k = 1; k < 3; ++k)
        squeezed(i, k) += d(random) * scales[k];
  ASSERT_GT(ht::measureMapQuality(mesh, squeezed).inverted, 20);
  ASSERT_EQ(ht::countFoldedBoundaryTriangles(mesh, masks, squeezed), 0);
  int steps[2] = {};
  for (int first = 0; first < 2; ++first)
  {
    ht::TetMesh m = mesh;
    ht::Points x = squeezed;
    ht::BijectivityOptions options;
    options.optimizeBoundaryFirst = first == 1;
    ht::BijectivityReport report;
    const ht::Status ok = ht::repairBijectivity(m, masks, scales, x, report, options);
    ASSERT_TRUE(ok.ok) << ok.message;
    EXPECT_TRUE(report.bijective) << "boundary first: " << first;
    EXPECT_EQ(offFace(masks, scales, x), 0);
    EXPECT_EQ(ht::countFoldedBoundaryTriangles(m, masks, x), 0);
    EXPECT_EQ(report.boundaryOptimization.iterations > 0, first == 1);
    steps[first] = report.optimization.iterations;
  }
  std::printf("the solid's Newton steps: %d from the embedding, %d after the boundary alone\n", steps[0], steps[1]);
  EXPECT_LT(steps[1], steps[0]);
}

TEST(Bijectivity, PullsVerticesBackIntoTheCuboid)
{
  // A map that leaves the cuboid without inverting a tet: the boundary pushed outward
  // along a free coordinate (as the failed maximum principle does), and a border
  // overshooting its corner.
  ht::TetMesh mesh = ht::testing::unitCubeTets(4);
  const auto masks = cubeFaceMasks(mesh);
  const Eigen::Vector3d scales(1, 1, 1);
  ht::Points parameter = mesh.points;
  const Eigen::Index border = vertexAt(mesh, 1.0, 1.0, 0.75);
  ASSERT_GE(border, 0);
  parameter(border, 2) = 1.0 + 1e-6; // beyond the top corner
  ASSERT_EQ(ht::countOutsideCuboid(parameter, scales), 1);
  ht::BijectivityReport report;
  ASSERT_TRUE(ht::repairBijectivity(mesh, masks, scales, parameter, report).ok);
  EXPECT_EQ(report.outsideBefore, 1);
  EXPECT_EQ(report.outsideAfter, 0);
  EXPECT_TRUE(report.bijective);
  EXPECT_LT(parameter(border, 2), 1.0);
}

TEST(Bijectivity, Cancels)
{
  FoldedCube c(true);
  const ht::Points input = c.parameter;
  ht::BijectivityReport report;
  const ht::Status ok = ht::repairBijectivity(c.mesh, c.masks, c.scales, c.parameter, report, {},
    [](double, const char*) { return false; });
  EXPECT_FALSE(ok.ok);
  EXPECT_EQ(ok.message, "cancelled");
  EXPECT_TRUE((c.parameter.array() == input.array()).all());
}
