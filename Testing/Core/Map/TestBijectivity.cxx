// The bijectivity repair (Bijectivity.h): the boundary made one to one onto the cuboid's
// surface, then the interior untangled against it. Constructed folds on a cube; the real
// meshes are in Testing/Pipeline (TestPipeline, EnforceBijectivity).
#include "Bijectivity.h"
#include "BoundaryEmbedding.h"
#include "BoundarySurface.h"
#include "FlatElements.h"
#include "MapQuality.h"
#include "TetFlips.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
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

using ht::testing::BumpedCube;

// The boundary triangles of a mesh with their patch (the one bit their masks share; -1
// when not exactly one), and the source area of each patch.
std::array<double, ht::PatchCount> patchAreas(
  const ht::TetMesh& mesh, const std::vector<unsigned char>& masks, int* unlabelled)
{
  std::array<double, ht::PatchCount> area{};
  *unlabelled = 0;
  const ht::Triangles triangles = ht::extractBoundary(mesh).surface.triangles;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const unsigned common = masks[size_t(triangles(f, 0))] & masks[size_t(triangles(f, 1))] &
      masks[size_t(triangles(f, 2))];
    int patch = -1;
    for (int q = 0; q < ht::PatchCount; ++q)
      if (common == (1u << q))
        patch = q;
    if (patch < 0)
    {
      ++*unlabelled;
      continue;
    }
    const Eigen::Vector3d a = mesh.points.row(triangles(f, 0)), b = mesh.points.row(triangles(f, 1)),
                          c = mesh.points.row(triangles(f, 2));
    area[size_t(patch)] += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}
}

TEST(Bijectivity, ConstructedCaseIsValidAndHasNoPositions)
{
  BumpedCube c;
  ASSERT_GE(c.p, 0);
  for (Eigen::Index t = 0; t < c.mesh.tets.rows(); ++t)
    ASSERT_GT(c.orientation(c.mesh.tets(t, 0), c.mesh.tets(t, 1), c.mesh.tets(t, 2), c.mesh.tets(t, 3)), 0)
      << "tet " << t;
  const Eigen::Vector3d X = c.mesh.points.row(c.x), Y = c.mesh.points.row(c.y),
                        Z = c.mesh.points.row(c.z), M = c.mesh.points.row(c.m);
  EXPECT_NEAR(ht::testing::totalVolume(c.mesh), 1.0 + std::abs((Y - X).cross(Z - X).dot(M - X)) / 6, 1e-12);
  EXPECT_TRUE(c.segmentMissesTriangle);
  // The bottom triangle is an interior face of kind (e): a forced fold.
  const ht::BoundarySurface boundary = ht::extractBoundary(c.mesh);
  int unlabelled = 0;
  patchAreas(c.mesh, c.masks, &unlabelled);
  EXPECT_EQ(unlabelled, 0);
  std::vector<int> labels;
  for (Eigen::Index f = 0; f < boundary.surface.triangles.rows(); ++f)
  {
    const unsigned common = c.masks[size_t(boundary.surface.triangles(f, 0))] &
      c.masks[size_t(boundary.surface.triangles(f, 1))] & c.masks[size_t(boundary.surface.triangles(f, 2))];
    int patch = 0;
    while (common != (1u << patch))
      ++patch;
    labels.push_back(patch);
  }
  EXPECT_EQ(ht::countForcedFolds(c.mesh.tets, c.masks, boundary.surface.triangles, labels).interiorFaces, 1);
  EXPECT_EQ(ht::measureMapQuality(c.mesh, c.parameter, &c.masks).inverted, 1);
}

TEST(Bijectivity, FlipsAndOptimizationCannotClearAForcedFold)
{
  BumpedCube c;
  ht::BijectivityOptions options;
  options.refineRounds = 0;
  ht::BijectivityReport report;
  const ht::Status ok = ht::repairBijectivity(c.mesh, c.masks, c.scales, c.parameter, report, options);
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_FALSE(report.bijective);
  EXPECT_GE(report.invertedAfter + report.flatAfter, 1);
  EXPECT_FALSE(report.pointsChanged);
  EXPECT_EQ(c.mesh.points.rows(), 218);
  std::cout << "without refinement: " << report.flips << " flips, " << report.invertedAfter
            << " inverted, " << report.flatAfter << " flat\n";
}

// The flips tried on a copy where the untangling stalls (flipsEndStalls): they cannot
// clear a forced fold, so the untangling goes on to its own stall and the repair is the
// same as without the tries.
TEST(Bijectivity, FlipChecksThatCannotClearAFoldChangeNothing)
{
  BumpedCube tried, plain;
  ht::BijectivityOptions options;
  options.refineRounds = 0;
  ht::BijectivityReport triedReport, plainReport;
  ASSERT_TRUE(ht::repairBijectivity(tried.mesh, tried.masks, tried.scales, tried.parameter, triedReport, options).ok);
  options.flipsEndStalls = false;
  ASSERT_TRUE(ht::repairBijectivity(plain.mesh, plain.masks, plain.scales, plain.parameter, plainReport, options).ok);
  EXPECT_GE(triedReport.flipChecks, 1);
  EXPECT_EQ(triedReport.flipCheckStops, 0);
  EXPECT_EQ(plainReport.flipChecks, 0);
  EXPECT_EQ(triedReport.optimization.iterations, plainReport.optimization.iterations);
  EXPECT_EQ(triedReport.invertedAfter, plainReport.invertedAfter);
  EXPECT_EQ(triedReport.flips, plainReport.flips);
  EXPECT_TRUE(tried.parameter == plain.parameter);
}

TEST(Bijectivity, LocalRefinementClearsAForcedFold)
{
  BumpedCube c;
  const ht::TetMesh input = c.mesh;
  const std::vector<unsigned char> inputMasks = c.masks;
  int unlabelled = 0;
  const std::array<double, ht::PatchCount> areas = patchAreas(c.mesh, c.masks, &unlabelled);
  const double volume = ht::testing::totalVolume(c.mesh);
  ht::BijectivityReport report;
  const ht::Status ok = ht::repairBijectivity(c.mesh, c.masks, c.scales, c.parameter, report);
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_TRUE(report.bijective);
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(report.flatAfter, 0);
  EXPECT_EQ(report.outsideAfter, 0);
  EXPECT_GE(report.nonPositiveBeforeRefinement, 1);
  EXPECT_GE(report.refineRounds, 1);
  std::cout << report.flips << " flips, then " << report.nonPositiveBeforeRefinement
            << " non-positive; refinement: " << report.refineRounds << " rounds, "
            << report.refinedTets << " tets refined, " << report.refinedVertices
            << " vertices added to " << report.inputVertices << "\n";
  ASSERT_TRUE(report.pointsChanged);
  EXPECT_TRUE(report.tetsChanged);
  // The new mesh: the input's vertices first, unchanged; each new one at its parents' average.
  const Eigen::Index n = input.points.rows();
  EXPECT_EQ(report.inputVertices, n);
  ASSERT_EQ(c.mesh.points.rows(), n + report.refinedVertices);
  ASSERT_EQ(report.newVertexParents.size(), size_t(report.refinedVertices));
  ASSERT_EQ(c.masks.size(), size_t(c.mesh.points.rows()));
  ASSERT_EQ(c.parameter.rows(), c.mesh.points.rows());
  EXPECT_TRUE((c.mesh.points.topRows(n).array() == input.points.array()).all());
  EXPECT_TRUE(std::equal(inputMasks.begin(), inputMasks.end(), c.masks.begin()));
  const Eigen::MatrixXd interpolated =
    ht::interpolateAtNewVertices(Eigen::MatrixXd(input.points), report.newVertexParents);
  EXPECT_LT((interpolated - Eigen::MatrixXd(c.mesh.points)).cwiseAbs().maxCoeff(), 1e-15);
  // Local: the stuck tets and their ring, a small part of the mesh.
  EXPECT_GT(report.refinedVertices, 0);
  EXPECT_LT(report.refinedTets, input.tets.rows() / 10);
  // The source solid, its tets positive, the layout (patch areas) and fixed coordinates kept.
  EXPECT_NEAR(ht::testing::totalVolume(c.mesh), volume, 1e-12);
  EXPECT_EQ(ht::countNonPositiveTets(c.mesh.tets, c.mesh.points), 0);
  const std::array<double, ht::PatchCount> after = patchAreas(c.mesh, c.masks, &unlabelled);
  EXPECT_EQ(unlabelled, 0);
  for (int q = 0; q < ht::PatchCount; ++q)
    EXPECT_NEAR(after[size_t(q)], areas[size_t(q)], 1e-12) << ht::patchName(q);
  EXPECT_EQ(offFace(c.masks, c.scales, c.parameter), 0);
  EXPECT_EQ(ht::measureMapQuality(c.mesh, c.parameter, &c.masks).inverted, 0);
  EXPECT_EQ(ht::countFoldedBoundaryTriangles(c.mesh, c.masks, c.parameter), 0);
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
    std::vector<unsigned char> mmasks = masks;
    ht::Points x = squeezed;
    ht::BijectivityOptions options;
    options.optimizeBoundaryFirst = first == 1;
    ht::BijectivityReport report;
    const ht::Status ok = ht::repairBijectivity(m, mmasks, scales, x, report, options);
    ASSERT_TRUE(ok.ok) << ok.message;
    EXPECT_TRUE(report.bijective) << "boundary first: " << first;
    EXPECT_EQ(offFace(mmasks, scales, x), 0);
    EXPECT_EQ(ht::countFoldedBoundaryTriangles(m, mmasks, x), 0);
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
  auto masks = cubeFaceMasks(mesh);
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
