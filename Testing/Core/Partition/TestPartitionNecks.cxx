// Necks of a layout (PartitionNecks.h) and their widening (widenNecks, and the neck rule of
// descendValidLayout), on a unit cube whose bottom patch is pinched between its front and
// left borders.
#include "BoundaryPartition.h"
#include "CubeLayout.h"
#include "PartitionDescent.h"
#include "PartitionMesh.h"
#include "PartitionNecks.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
using ht::SurfaceMesh;

constexpr int GridSize = 8;
constexpr double Cell = 1.0 / GridSize;

Eigen::RowVector3d centroid(const SurfaceMesh& surface, int t)
{
  return (surface.points.row(surface.triangles(t, 0)) +
           surface.points.row(surface.triangles(t, 1)) +
           surface.points.row(surface.triangles(t, 2))) /
    3.0;
}

// The patch whose direction is the triangle's outward normal (identity frame).
int faceOf(const SurfaceMesh& surface, int t)
{
  const Eigen::RowVector3d a = surface.points.row(surface.triangles(t, 0));
  const Eigen::RowVector3d n = (surface.points.row(surface.triangles(t, 1)) - a)
                                 .cross(surface.points.row(surface.triangles(t, 2)) - a);
  int axis = 0;
  n.cwiseAbs().maxCoeff(&axis);
  return 2 * axis + (n[axis] > 0 ? 0 : 1);
}

std::vector<int> naturalLabels(const SurfaceMesh& cube)
{
  std::vector<int> labels(size_t(cube.triangles.rows()));
  for (int t = 0; t < int(labels.size()); ++t)
    labels[t] = faceOf(cube, t);
  return labels;
}

// On the bottom face (z = 0), front (+x) takes x > 1/2, y < 5/8 and left (+y) takes
// y > 3/4, x < 3/4. The bottom patch keeps its main part (x < 1/2), the corner square by
// (1, 1, 0) and, joining them, a strip one cell wide (5/8 < y < 3/4, 1/2 < x < 3/4)
// between its front and left borders: a neck, since those borders are 1 cell apart there
// and 11 cells apart along the bottom's boundary through their corner (1, 1, 0). The
// layout is valid (the front-right-bottom corner moves to (1/2, 0, 0), the
// back-left-bottom one to (0, 3/4, 0)).
std::vector<int> neckedLabels(const SurfaceMesh& cube)
{
  std::vector<int> labels = naturalLabels(cube);
  for (int t = 0; t < int(labels.size()); ++t)
  {
    if (labels[t] != ht::Bottom)
      continue;
    const Eigen::RowVector3d c = centroid(cube, t);
    if (c.x() > 4 * Cell && c.y() < 5 * Cell)
      labels[t] = ht::Front;
    else if (c.y() > 6 * Cell && c.x() < 6 * Cell)
      labels[t] = ht::Left;
  }
  return labels;
}

// Costs that make the necked labelling the least energy: its own label costs nothing,
// any other the triangle's area; no border term.
ht::PartitionCosts costsFavouring(const ht::PartitionMesh& mesh, const std::vector<int>& labels)
{
  ht::PartitionCosts costs = ht::partitionCosts(mesh, Eigen::Matrix3d::Identity(), 0.0, {});
  for (int t = 0; t < mesh.triangleCount; ++t)
    for (int p = 0; p < ht::PatchCount; ++p)
      costs.labelCost[size_t(ht::PatchCount) * t + p] = p == labels[t] ? 0.0 : mesh.area[t];
  return costs;
}

struct NeckedCube : ::testing::Test
{
  void SetUp() override
  {
    cube = ht::testing::boxSurface(1, 1, 1, GridSize);
    ASSERT_TRUE(ht::buildPartitionMesh(cube, mesh));
    natural = naturalLabels(cube);
    necked = neckedLabels(cube);
    const ht::CubeLayoutReport report = ht::checkCubeLayout(cube, necked);
    ASSERT_TRUE(report.valid) << report.failedRule;
  }
  SurfaceMesh cube;
  ht::PartitionMesh mesh;
  std::vector<int> natural, necked;
};

TEST_F(NeckedCube, TheStripIsANeckOfTheBottomPatchAndNothingElseIs)
{
  EXPECT_TRUE(ht::findPatchNecks(mesh, natural).empty());
  const std::vector<ht::PatchNeck> necks = ht::findPatchNecks(mesh, necked);
  ASSERT_FALSE(necks.empty());
  for (const ht::PatchNeck& neck : necks)
  {
    EXPECT_EQ(neck.patch, ht::Bottom);
    // Both ends on the bottom face, at the strip or its mouths, one on the front border
    // and one on the left.
    for (const int v : { neck.a, neck.b })
    {
      EXPECT_NEAR(cube.points(v, 2), 0.0, 1e-12);
      EXPECT_GE(cube.points(v, 0), 3 * Cell - 1e-12);
      EXPECT_GE(cube.points(v, 1), 4 * Cell - 1e-12);
      EXPECT_LE(cube.points(v, 1), 6 * Cell + 1e-12);
    }
    const std::vector<unsigned char> masks = ht::patchVertexMasks(cube, necked);
    EXPECT_EQ((masks[neck.a] | masks[neck.b]) & ((1 << ht::Front) | (1 << ht::Left)),
      (1 << ht::Front) | (1 << ht::Left));
    EXPECT_LT(neck.width, 2 * Cell * std::sqrt(2.0) + 1e-12);
    EXPECT_EQ(neck.path.front(), neck.a);
    EXPECT_EQ(neck.path.back(), neck.b);
  }
  // A corner of a patch is not a neck however near its two borders come: the natural
  // layout's corners have borders one edge apart beside them.
  ht::NeckRule wide;
  wide.widthEdges = 3;
  EXPECT_TRUE(ht::findPatchNecks(mesh, natural, wide).empty());
}

TEST_F(NeckedCube, WideningRemovesTheNeckAndKeepsTheLayoutValid)
{
  // Costs under which the necked layout is the least energy, so that no descent alone
  // leaves it: the widening has to pay for its moves.
  const ht::PartitionCosts costs = costsFavouring(mesh, necked);
  std::vector<int> labels = necked;
  const ht::NeckRepair repair = ht::widenNecks(mesh, costs, labels, ht::NeckRule{}, 4, 100000);
  EXPECT_GT(repair.necksBefore, 0);
  EXPECT_EQ(repair.necksAfter, 0);
  EXPECT_FALSE(repair.undone);
  EXPECT_GT(repair.trianglesMoved, 0);
  const ht::CubeLayoutReport report = ht::checkCubeLayout(cube, labels);
  EXPECT_TRUE(report.valid) << report.failedRule;
  EXPECT_TRUE(ht::findPatchNecks(mesh, labels).empty());
  // Only triangles of the bottom face around the strip change hands, and they join the
  // bottom patch.
  for (int t = 0; t < mesh.triangleCount; ++t)
    if (labels[t] != necked[t])
    {
      const Eigen::RowVector3d c = centroid(cube, t);
      EXPECT_NEAR(c.z(), 0.0, 1e-12) << "triangle " << t;
      EXPECT_GT(c.x(), 2 * Cell) << "triangle " << t;
      EXPECT_GT(c.y(), 3 * Cell) << "triangle " << t;
      EXPECT_EQ(labels[t], ht::Bottom) << "triangle " << t;
    }
  EXPECT_GT(ht::labellingEnergy(mesh, costs, labels), ht::labellingEnergy(mesh, costs, necked));
}

TEST_F(NeckedCube, LayoutWithoutNecksIsLeftAsItIs)
{
  const ht::PartitionCosts costs = ht::partitionCosts(mesh, Eigen::Matrix3d::Identity(), 0.5, {});
  std::vector<int> labels = natural;
  const ht::NeckRepair repair = ht::widenNecks(mesh, costs, labels, ht::NeckRule{}, 4, 100000);
  EXPECT_EQ(repair.necksBefore, 0);
  EXPECT_EQ(repair.trianglesMoved, 0);
  EXPECT_EQ(labels, natural);
}

TEST_F(NeckedCube, LockedNeighboursHoldTheNeckAndTheLabelsAreRestored)
{
  // Every triangle locked to its label: nothing can widen the bottom patch.
  const ht::PartitionCosts costs =
    ht::partitionCosts(mesh, Eigen::Matrix3d::Identity(), 0.5, necked);
  std::vector<int> labels = necked;
  const ht::NeckRepair repair = ht::widenNecks(mesh, costs, labels, ht::NeckRule{}, 4, 100000);
  EXPECT_GT(repair.necksBefore, 0);
  EXPECT_EQ(repair.necksAfter, repair.necksBefore);
  EXPECT_EQ(labels, necked);
}

TEST_F(NeckedCube, DescentWithTheNeckRuleDoesNotPinchAPatch)
{
  // From the natural layout, costs that favour the necked one: without the rule the
  // descent walks into the neck, with it the descent stops short of it.
  const ht::PartitionCosts costs = costsFavouring(mesh, necked);
  std::vector<int> free = natural;
  ht::descendValidLayout(mesh, costs, free, 100000);
  ASSERT_TRUE(ht::checkCubeLayout(cube, free).valid);
  EXPECT_FALSE(ht::findPatchNecks(mesh, free).empty());

  std::vector<int> guarded = natural;
  const int moves = ht::descendValidLayout(mesh, costs, guarded, 100000, ht::NeckRule{});
  EXPECT_GT(moves, 0);
  const ht::CubeLayoutReport report = ht::checkCubeLayout(cube, guarded);
  EXPECT_TRUE(report.valid) << report.failedRule;
  EXPECT_TRUE(ht::findPatchNecks(mesh, guarded).empty());
  EXPECT_GT(ht::labellingEnergy(mesh, costs, guarded), ht::labellingEnergy(mesh, costs, free));
}

TEST(PartitionNecks, AutomaticPartitionOfBoxesAndSpheresHasNoNecksToWiden)
{
  // Layouts without necks come out of partitionByDominantNormal as they did without the
  // rule.
  for (const SurfaceMesh& surface :
    { ht::testing::boxSurface(2, 1, 0.5, 8), ht::testing::icosphere(3) })
  {
    ht::PartitionOptions off;
    off.neckWidth = 0;
    const ht::PartitionResult with =
      ht::partitionByDominantNormal(surface, Eigen::Matrix3d::Identity());
    const ht::PartitionResult without =
      ht::partitionByDominantNormal(surface, Eigen::Matrix3d::Identity(), off);
    ASSERT_TRUE(with.layout.valid) << with.layout.failedRule;
    EXPECT_EQ(with.necksFound, 0);
    EXPECT_EQ(with.patchOfTriangle, without.patchOfTriangle);
  }
}
}
