// The foldover-free repair of the cuboid map: constructed folds on a cube and the harmonic
// maps of real meshes.
#include "BoundaryPartition.h"
#include "BoundarySurface.h"
#include "CuboidMap.h"
#include "FlatElements.h"
#include "HarmonicForms.h"
#include "MapQuality.h"
#include "TestMeshes.h"
#include "Tetrahedralize.h"
#include "Untangle.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace
{
// Vertex masks of the six faces of the unit cube.
using ht::testing::cubeFaceMasks;

int invertedTets(const ht::TetMesh& mesh, const ht::Points& image)
{
  return ht::measureMapQuality(mesh, image).inverted;
}

// Every fixed coordinate is exactly at its face value and every free one inside the box.
void expectOnFaces(const std::vector<unsigned char>& masks, const Eigen::Vector3d& scales,
  const ht::Points& parameter, double tolerance)
{
  int off = 0, outside = 0;
  for (Eigen::Index i = 0; i < parameter.rows(); ++i)
    for (int k = 0; k < 3; ++k)
    {
      const double x = parameter(i, k);
      if (masks[size_t(i)] & (1u << (2 * k)))
        off += x != scales[k];
      else if (masks[size_t(i)] & (1u << (2 * k + 1)))
        off += x != 0.0;
      else
        outside += x < -tolerance || x > scales[k] + tolerance;
    }
  EXPECT_EQ(off, 0) << "fixed coordinates moved";
  EXPECT_EQ(outside, 0) << "coordinates left the cuboid";
}
}

TEST(Untangle, RepairsConstructedFoldsOnCube)
{
  const ht::TetMesh mesh = ht::testing::unitCubeTets(5);
  const auto masks = cubeFaceMasks(mesh);
  const Eigen::Vector3d scales(1, 1, 1);
  ht::Points parameter = mesh.points;
  const double h = 0.2;
  // Push single vertices across their neighbours, moving free coordinates only: an
  // interior vertex, a front-patch vertex within the front face and a border vertex
  // along the front-left edge.
  auto vertexAt = [&](double x, double y, double z) {
    for (Eigen::Index i = 0; i < mesh.points.rows(); ++i)
      if ((mesh.points.row(i) - Eigen::RowVector3d(x, y, z)).norm() < 1e-12)
        return i;
    return Eigen::Index(-1);
  };
  const Eigen::Index interior = vertexAt(0.4, 0.4, 0.6);
  const Eigen::Index front = vertexAt(1.0, 0.4, 0.4);
  const Eigen::Index border = vertexAt(1.0, 1.0, 0.6);
  ASSERT_GE(interior, 0);
  ASSERT_GE(front, 0);
  ASSERT_GE(border, 0);
  parameter.row(interior) += Eigen::RowVector3d(1.6 * h, 1.3 * h, -1.4 * h);
  parameter(front, 1) -= 1.5 * h;
  parameter(front, 2) += 1.2 * h;
  parameter(border, 2) -= 1.6 * h;
  const ht::Points perturbed = parameter;
  const int before = invertedTets(mesh, parameter);
  ASSERT_GT(before, 10);

  ht::UntangleReport report;
  const ht::Status ok = ht::untangleParameterization(mesh, masks, scales, parameter, report);
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_EQ(report.invertedBefore, before);
  EXPECT_TRUE(report.untangled);
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(invertedTets(mesh, parameter), 0);
  EXPECT_EQ(ht::measureMapQuality(mesh, parameter).flatImage, 0);
  expectOnFaces(masks, scales, parameter, 1e-12);
  for (Eigen::Index i = 0; i < parameter.rows(); ++i)
    for (int k = 0; k < 3; ++k)
      if (masks[size_t(i)] & (3u << (2 * k)))
        EXPECT_EQ(parameter(i, k), perturbed(i, k));
  EXPECT_GT(report.mipsMaxBefore, 0.0);
  EXPECT_LT(report.mipsMaxAfter, report.mipsMaxBefore * 10);
  std::printf("cube: inverted %d -> %d, MIPS mean %.3f -> %.3f, max %.3f -> %.3f, %d outer, "
              "%d inner, %.3f s\n",
    report.invertedBefore, report.invertedAfter, report.mipsMeanBefore, report.mipsMeanAfter,
    report.mipsMaxBefore, report.mipsMaxAfter, report.outerIterations, report.innerIterations,
    report.seconds);
}

TEST(Untangle, FoldoverFreeMapIsLeftAlone)
{
  const ht::TetMesh mesh = ht::testing::unitCubeTets(3);
  const auto masks = cubeFaceMasks(mesh);
  ht::Points parameter = mesh.points;
  parameter.col(0) = parameter.col(0).array().square(); // a monotone, foldover-free map
  const ht::Points input = parameter;
  ht::UntangleReport report;
  ASSERT_TRUE(
    ht::untangleParameterization(mesh, masks, Eigen::Vector3d(1, 1, 1), parameter, report).ok);
  EXPECT_TRUE(report.untangled);
  EXPECT_EQ(report.invertedBefore, 0);
  EXPECT_EQ(report.outerIterations, 0);
  EXPECT_TRUE((parameter.array() == input.array()).all());
}

TEST(Untangle, BadInputAndCancellation)
{
  const ht::TetMesh mesh = ht::testing::unitCubeTets(3);
  auto masks = cubeFaceMasks(mesh);
  ht::Points parameter = mesh.points;
  parameter.row(21) += Eigen::RowVector3d(0.5, 0.4, 0.3);
  ht::UntangleReport report;
  const Eigen::Vector3d scales(1, 1, 1);
  ht::Points shortParameter = parameter.topRows(5);
  EXPECT_FALSE(ht::untangleParameterization(mesh, masks, scales, shortParameter, report).ok);
  EXPECT_FALSE(
    ht::untangleParameterization(mesh, masks, Eigen::Vector3d(1, 0, 1), parameter, report).ok);
  const ht::Points input = parameter;
  const ht::Status cancelled = ht::untangleParameterization(mesh, masks, scales, parameter,
    report, {}, [](double, const char*) { return false; });
  EXPECT_FALSE(cancelled.ok);
  EXPECT_EQ(cancelled.message, "cancelled");
  EXPECT_TRUE((parameter.array() == input.array()).all());
  masks[0] |= 1u << ht::Front; // vertex 0 is at the origin: back, right, bottom
  const ht::Status opposite = ht::untangleParameterization(mesh, masks, scales, parameter, report);
  EXPECT_FALSE(opposite.ok);
  EXPECT_NE(opposite.message.find("both"), std::string::npos) << opposite.message;
}

namespace
{
struct RealCase
{
  ht::TetMesh mesh;
  std::vector<unsigned char> masks;
  ht::Triangles boundaryTriangles;
  std::vector<int> labels;
  std::vector<int> surfacePoints;
  ht::CuboidMap map;
  ht::FlatElementReport flat;
  double solveSeconds = 0;
};

// Tetrahedralize, partition, split flat elements, solve and integrate.
void buildHarmonicMap(const std::string& path, RealCase& c)
{
  const ht::SurfaceMesh surface = ht::testing::readObj(path);
  ASSERT_GT(surface.triangles.rows(), 0);
  ht::TetrahedralizeResult tets;
  ht::Status ok = ht::tetrahedralize(surface, {}, tets);
  ASSERT_TRUE(ok.ok) << ok.message;
  c.mesh = tets.mesh;
  c.surfacePoints = tets.surfacePointOfVertex;
  const ht::BoundarySurface boundary = ht::extractBoundary(c.mesh);
  const ht::PartitionResult partition =
    ht::partitionByDominantNormal(boundary.surface, ht::principalAxesFrame(boundary.surface));
  ASSERT_TRUE(partition.layout.valid) << partition.layout.failedRule;
  c.masks = ht::patchVertexMasks(boundary.surface, partition.patchOfTriangle);
  c.boundaryTriangles = boundary.surface.triangles;
  c.labels = partition.patchOfTriangle;
  ok = ht::splitFlatByConstruction(c.mesh, c.masks, c.boundaryTriangles, c.labels, c.flat,
    &c.surfacePoints);
  ASSERT_TRUE(ok.ok) << ok.message;
  ASSERT_EQ(c.flat.remaining, 0);
  ht::HarmonicForms forms;
  ok = ht::solveHarmonicForms(c.mesh, c.masks, forms);
  ASSERT_TRUE(ok.ok) << ok.message;
  c.solveSeconds = forms.assemblySeconds + forms.solveU.seconds + forms.solveV.seconds +
    forms.solveW.seconds;
  ok = ht::integrateToCuboid(c.mesh, c.masks, forms, {}, c.map);
  ASSERT_TRUE(ok.ok) << ok.message;
}
}

class UntangleRealMesh : public ::testing::TestWithParam<std::string>
{
};

TEST_P(UntangleRealMesh, HarmonicMapBecomesFoldoverFree)
{
  const std::string name = GetParam();
  const std::string path = ht::testing::sharedMesh(name + ".obj");
  if (path.empty())
    GTEST_SKIP() << name << ".obj not found in HT_SHARED_DATA_DIR (" << HT_SHARED_DATA_DIR << ")";
  RealCase c;
  buildHarmonicMap(path, c);
  if (HasFatalFailure())
    return;
  const Eigen::Index vertices = c.mesh.points.rows();
  ht::Points parameter = c.map.parameter;
  ht::UntangleReport report;
  const ht::Status ok = ht::untangleWithRefinement(c.mesh, c.masks, c.boundaryTriangles,
    c.labels, c.map.scales, parameter, report, 3, &c.surfacePoints);
  ASSERT_TRUE(ok.ok) << ok.message;
  std::printf("%s: %d vertices, %d tets (%d flat split): inverted %d -> %d, boundary folds %d -> "
              "%d, MIPS mean %.3f -> %.3f, max %.3g -> %.3g; %d outer, %d inner, %d evaluations, "
              "%d refinements (+%d vertices); %.2f s (harmonic solves %.2f s)\n",
    name.c_str(), int(vertices), int(c.map.orientation.size()), c.flat.before.total(),
    report.invertedBefore, report.invertedAfter, report.foldedBoundaryBefore,
    report.foldedBoundaryAfter, report.mipsMeanBefore, report.mipsMeanAfter, report.mipsMaxBefore,
    report.mipsMaxAfter, report.outerIterations, report.innerIterations, report.energyEvaluations,
    report.refinements, report.addedVertices, report.seconds, c.solveSeconds);
  EXPECT_GT(report.invertedBefore, 0);
  EXPECT_EQ(report.excludedFlat, 0);
  EXPECT_TRUE(report.untangled);
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(report.foldedBoundaryAfter, 0);
  ASSERT_EQ(parameter.rows(), c.mesh.points.rows());
  ASSERT_EQ(c.surfacePoints.size(), size_t(c.mesh.points.rows()));
  for (size_t i = size_t(vertices); i < c.surfacePoints.size(); ++i)
    EXPECT_EQ(c.surfacePoints[i], -1);
  const ht::MapQuality q = ht::measureMapQuality(c.mesh, parameter);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_EQ(q.flatImage, 0);
  expectOnFaces(c.masks, c.map.scales, parameter, 1e-9 * c.map.scales.maxCoeff());
}

INSTANTIATE_TEST_SUITE_P(SharedData, UntangleRealMesh, ::testing::Values("bunny", "spot"));
