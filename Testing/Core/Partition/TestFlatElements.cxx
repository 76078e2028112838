// Elements that the cuboid map makes flat or folded by construction, and their splitting.
#include "BoundaryPartition.h"
#include "BoundarySurface.h"
#include "CubeLayout.h"
#include "FlatElements.h"
#include "MapQuality.h"
#include "TestMeshes.h"
#include "Tetrahedralize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>

namespace
{
unsigned char bit(int patch)
{
  return (unsigned char)(1u << patch);
}

using ht::testing::totalVolume;

int nonPositiveTets(const ht::TetMesh& mesh)
{
  int count = 0;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    count += ht::orientation3d(&mesh.points(mesh.tets(t, 0), 0), &mesh.points(mesh.tets(t, 1), 0),
               &mesh.points(mesh.tets(t, 2), 0), &mesh.points(mesh.tets(t, 3), 0)) <= 0;
  return count;
}

// Boundary triangles as sorted vertex triples, for comparing sets.
std::vector<std::array<int, 3>> sortedTriangles(const ht::Triangles& triangles)
{
  std::vector<std::array<int, 3>> result;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    std::array<int, 3> t = { triangles(f, 0), triangles(f, 1), triangles(f, 2) };
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end()); // keeps orientation
    result.push_back(t);
  }
  std::sort(result.begin(), result.end());
  return result;
}

// A mesh with its boundary triangles labelled, as the pipeline has it before the solve.
struct Labelled
{
  ht::TetMesh mesh;
  ht::Triangles triangles;
  std::vector<int> labels;
  std::vector<unsigned char> masks;
};

Labelled labelled(const ht::TetMesh& mesh, std::vector<int> labels = {})
{
  Labelled c;
  c.mesh = mesh;
  const ht::BoundarySurface boundary = ht::extractBoundary(mesh);
  c.triangles = boundary.surface.triangles;
  if (labels.empty())
    labels = ht::partitionByDominantNormal(boundary.surface, Eigen::Matrix3d::Identity())
               .patchOfTriangle;
  c.labels = labels;
  c.masks = ht::patchVertexMasks(boundary.surface, c.labels);
  return c;
}

// The labels of a box-shaped mesh by the face each boundary triangle lies on.
std::vector<int> boxLabels(const ht::TetMesh& mesh)
{
  const ht::BoundarySurface boundary = ht::extractBoundary(mesh);
  std::vector<int> labels;
  for (Eigen::Index f = 0; f < boundary.surface.triangles.rows(); ++f)
  {
    Eigen::RowVector3d centroid = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 3; ++k)
      centroid += mesh.points.row(boundary.surface.triangles(f, k)) / 3.0;
    for (int d = 0; d < 3; ++d)
    {
      if (std::abs(centroid[d] - 1.0) < 1e-12)
        labels.push_back(2 * d);
      else if (std::abs(centroid[d]) < 1e-12)
        labels.push_back(2 * d + 1);
    }
  }
  return labels;
}

// Splits and checks what every split must keep: old vertices untouched, new ones
// appended, volume, positive tets, the boundary triangles are the mesh's boundary and
// the masks are what the labels give. Returns the report.
ht::FlatElementReport splitAndCheck(Labelled& c)
{
  const ht::TetMesh before = c.mesh;
  const double volume = totalVolume(c.mesh);
  std::vector<int> ids(size_t(c.mesh.points.rows()));
  for (size_t i = 0; i < ids.size(); ++i)
    ids[i] = int(i) + 7;
  ht::FlatElementReport report;
  const ht::Status ok =
    ht::splitFlatByConstruction(c.mesh, c.masks, c.triangles, c.labels, report, &ids);
  EXPECT_TRUE(ok.ok) << ok.message;
  const Eigen::Index n = before.points.rows();
  EXPECT_EQ(c.mesh.points.rows(), n + report.newVertices);
  EXPECT_TRUE((c.mesh.points.topRows(n).array() == before.points.array()).all());
  EXPECT_EQ(ids.size(), size_t(c.mesh.points.rows()));
  for (size_t i = 0; i < ids.size(); ++i)
    EXPECT_EQ(ids[i], i < size_t(n) ? int(i) + 7 : -1);
  EXPECT_NEAR(totalVolume(c.mesh), volume, 1e-12 * std::abs(volume));
  EXPECT_EQ(nonPositiveTets(c.mesh), 0);
  EXPECT_EQ(report.nonPositiveTets, 0);
  EXPECT_EQ(report.remaining, 0);
  EXPECT_EQ(ht::countFlatByConstruction(c.mesh.tets, c.masks).total(), 0);
  EXPECT_EQ(ht::countForcedFolds(c.mesh.tets, c.masks, c.triangles, c.labels).total(), 0);
  const ht::BoundarySurface boundary = ht::extractBoundary(c.mesh);
  EXPECT_EQ(sortedTriangles(boundary.surface.triangles), sortedTriangles(c.triangles));
  ht::SurfaceMesh labelledSurface{ c.mesh.points, c.triangles };
  EXPECT_EQ(ht::patchVertexMasks(labelledSurface, c.labels), c.masks);
  return report;
}
}

TEST(FlatElements, KindsOfHandMadeTets)
{
  const unsigned char frontLeft = bit(ht::Front) | bit(ht::Left);
  const std::vector<unsigned char> masks = { bit(ht::Front), frontLeft, frontLeft,
    (unsigned char)(frontLeft | bit(ht::Top)), 0, bit(ht::Left) };
  const int allFront[4] = { 0, 1, 2, 3 };
  const int threeOnFrontLeft[4] = { 4, 1, 2, 3 };
  const int twoOnFrontLeft[4] = { 4, 1, 2, 5 };
  EXPECT_EQ(ht::flatKind(allFront, masks), ht::FlatKind::AllOnOnePatch);
  EXPECT_EQ(ht::flatKind(threeOnFrontLeft, masks), ht::FlatKind::ThreeOnBorder);
  EXPECT_EQ(ht::flatKind(twoOnFrontLeft, masks), ht::FlatKind::None);
  // Three vertices that share one patch only span a face-plane triangle, not a line.
  EXPECT_FALSE(ht::isFlatTriangleByConstruction(masks[0], masks[1], masks[2]));
  EXPECT_TRUE(ht::isFlatTriangleByConstruction(masks[1], masks[2], masks[3]));
  EXPECT_EQ(ht::axesOfMask(bit(ht::Back) | bit(ht::Bottom)), 5u);
}

TEST(FlatElements, TetOnOnePatchIsSplitAtItsCentroid)
{
  Labelled c;
  c.mesh.points.resize(4, 3);
  c.mesh.points << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  c.mesh.tets.resize(1, 4);
  c.mesh.tets << 0, 1, 2, 3;
  c = labelled(c.mesh, std::vector<int>(4, ht::Front));
  ASSERT_EQ(ht::countFlatByConstruction(c.mesh.tets, c.masks).allOnOnePatch, 1);
  const ht::FlatElementReport report = splitAndCheck(c);
  EXPECT_EQ(report.before.allOnOnePatch, 1);
  EXPECT_EQ(report.centroidSplits, 1);
  EXPECT_EQ(report.newVertices, 1);
  EXPECT_EQ(c.mesh.tets.rows(), 4);
  EXPECT_EQ(c.masks[4], 0);
  EXPECT_LT((c.mesh.points.row(4) - Eigen::RowVector3d::Constant(0.25)).norm(), 1e-15);
}

TEST(FlatElements, InteriorFaceOnABorderIsSplit)
{
  // Two tets on the triangle (0,1,2), whose vertices all lie on front and left; the
  // apexes lie on front (3) and on left (4) only.
  Labelled c;
  c.mesh.points.resize(5, 3);
  c.mesh.points << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, 1, 0.3, 0.3, -1;
  c.mesh.tets.resize(2, 4);
  c.mesh.tets << 0, 1, 2, 3, 0, 2, 1, 4;
  const ht::Triangles triangles = ht::extractBoundary(c.mesh).surface.triangles;
  std::vector<int> labels;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    labels.push_back((triangles.row(f).array() == 3).any() ? ht::Front : ht::Left);
  c = labelled(c.mesh, labels);
  ASSERT_EQ(c.masks[0], bit(ht::Front) | bit(ht::Left));
  // Both tets have all four vertices on one patch (front, left) besides the border face.
  EXPECT_EQ(ht::countFlatByConstruction(c.mesh.tets, c.masks).allOnOnePatch, 2);
  EXPECT_EQ(ht::countForcedFolds(c.mesh.tets, c.masks, c.triangles, c.labels).interiorFaces, 1);
  const ht::FlatElementReport report = splitAndCheck(c);
  EXPECT_EQ(report.interiorFaceSplits, 1);
  EXPECT_EQ(c.mesh.tets.rows(), 6);
  EXPECT_EQ(c.masks.back(), 0);
}

TEST(FlatElements, InteriorEdgeOnOnePatchIsSplit)
{
  // The cube's six tets share the diagonal (0,0,0)-(1,1,1); relabelling makes both of its
  // ends front vertices, so the diagonal is an interior edge lying in the front plane.
  const ht::TetMesh cube = ht::testing::unitCubeTets(1);
  std::vector<int> labels = boxLabels(cube);
  const ht::Triangles triangles = ht::extractBoundary(cube).surface.triangles;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    if (labels[size_t(f)] == ht::Back)
      labels[size_t(f)] = ht::Front;
  Labelled c = labelled(cube, labels);
  const ht::ForcedFoldCounts folds =
    ht::countForcedFolds(c.mesh.tets, c.masks, c.triangles, c.labels);
  EXPECT_EQ(folds.interiorEdges, 1);
  const ht::FlatElementReport report = splitAndCheck(c);
  EXPECT_EQ(report.interiorEdgeSplits, 1);
  int midpoints = 0;
  for (Eigen::Index i = 8; i < c.mesh.points.rows(); ++i)
    if ((c.mesh.points.row(i) - Eigen::RowVector3d::Constant(0.5)).norm() < 1e-15)
    {
      ++midpoints;
      EXPECT_EQ(c.masks[size_t(i)], 0);
    }
  EXPECT_EQ(midpoints, 1);
}

TEST(FlatElements, ChordAlongABorderIsSplitOnItsPatch)
{
  // Relabelling the right face as left puts both ends of the front face's diagonal
  // (1,0,0)-(1,1,1) on front and left: a chord of front lying on the front-left line.
  const ht::TetMesh cube = ht::testing::unitCubeTets(1);
  std::vector<int> labels = boxLabels(cube);
  for (int& label : labels)
    if (label == ht::Right)
      label = ht::Left;
  Labelled c = labelled(cube, labels);
  const ht::ForcedFoldCounts folds =
    ht::countForcedFolds(c.mesh.tets, c.masks, c.triangles, c.labels);
  EXPECT_GE(folds.borderChords, 1);
  const int chords = folds.borderChords;
  const ht::FlatElementReport report = splitAndCheck(c);
  EXPECT_GE(report.borderChordSplits, chords);
  // The midpoint of the front chord lies on front only.
  bool found = false;
  for (Eigen::Index i = 8; i < c.mesh.points.rows(); ++i)
    if ((c.mesh.points.row(i) - Eigen::RowVector3d(1, 0.5, 0.5)).norm() < 1e-15)
    {
      found = true;
      EXPECT_EQ(c.masks[size_t(i)], bit(ht::Front));
    }
  EXPECT_TRUE(found);
}

TEST(FlatElements, CubeWithFaceLabelsHasNone)
{
  const ht::TetMesh cube = ht::testing::unitCubeTets(3);
  Labelled c = labelled(cube, boxLabels(cube));
  EXPECT_EQ(ht::countFlatByConstruction(c.mesh.tets, c.masks).total(), 0);
  EXPECT_EQ(ht::countForcedFolds(c.mesh.tets, c.masks, c.triangles, c.labels).total(), 0);
  // The only splits are the interior chords (interior edges joining two boundary
  // vertices of different patches: the cube grid's diagonals near its edges).
  const int chords = ht::countForcedFolds(c.mesh.tets, c.masks, c.triangles, c.labels).interiorChords;
  const ht::FlatElementReport report = splitAndCheck(c);
  EXPECT_EQ(report.interiorChordSplits, report.newVertices);
  EXPECT_EQ(report.interiorEdgeSplits + report.borderChordSplits + report.interiorFaceSplits +
      report.boundaryFaceSplits + report.centroidSplits, 0);
  EXPECT_GT(chords, 0);
  EXPECT_EQ(report.newVertices, chords);
  // Without the chord splits the cube is left as it is.
  Labelled d = labelled(cube, boxLabels(cube));
  ht::FlatElementOptions noChords;
  noChords.splitInteriorChords = false;
  ht::FlatElementReport plain;
  ASSERT_TRUE(ht::splitFlatByConstruction(d.mesh, d.masks, d.triangles, d.labels, plain, nullptr, noChords).ok);
  EXPECT_EQ(plain.newVertices, 0);
  EXPECT_EQ(d.mesh.tets, cube.tets);
}

TEST(FlatElements, AfterTheSplitEveryTetHasAnInteriorVertex)
{
  const ht::TetMesh cube = ht::testing::unitCubeTets(3);
  Labelled c = labelled(cube, boxLabels(cube));
  splitAndCheck(c);
  int allOnBoundary = 0;
  for (Eigen::Index t = 0; t < c.mesh.tets.rows(); ++t)
  {
    bool boundary = true;
    for (int k = 0; k < 4; ++k)
      boundary = boundary && c.masks[size_t(c.mesh.tets(t, k))] != 0;
    allOnBoundary += boundary;
  }
  EXPECT_EQ(allOnBoundary, 0);
  EXPECT_EQ(ht::countForcedFolds(c.mesh.tets, c.masks, c.triangles, c.labels).interiorChords, 0);
}

TEST(FlatElements, BallMeshKeepsItsInvariants)
{
  ht::TetrahedralizeResult ball;
  ASSERT_TRUE(ht::tetrahedralize(ht::testing::icosphere(3), {}, ball).ok);
  Labelled c = labelled(ball.mesh);
  const ht::FlatElementCounts flat = ht::countFlatByConstruction(c.mesh.tets, c.masks);
  const ht::ForcedFoldCounts folds =
    ht::countForcedFolds(c.mesh.tets, c.masks, c.triangles, c.labels);
  const ht::FlatElementReport report = splitAndCheck(c);
  EXPECT_EQ(report.before.total(), flat.total());
  EXPECT_EQ(report.foldsBefore.total(), folds.total());
}

TEST(FlatElements, RefinementKeepsThePiecewiseLinearMap)
{
  const ht::TetMesh cube = ht::testing::unitCubeTets(2);
  Labelled c = labelled(cube, boxLabels(cube));
  Eigen::Matrix3d A;
  A << 2, 0.3, -0.1, 0.2, 1, 0.5, 0, -0.4, 3;
  const Eigen::RowVector3d b(0.1, -2, 5);
  ht::Points parameter = (c.mesh.points * A.transpose()).rowwise() + b;
  const double volume = totalVolume(c.mesh);
  int added = 0;
  const ht::Points sourceBefore = c.mesh.points, parameterBefore = parameter;
  std::vector<int> ids(size_t(c.mesh.points.rows()));
  for (size_t i = 0; i < ids.size(); ++i)
    ids[i] = int(i) + 3;
  std::vector<ht::VertexParents> parents;
  const ht::Status ok = ht::refineTets(c.mesh, c.masks, c.triangles, c.labels, { 0, 5, 17, 40 },
    &parameter, &ids, &added, &parents);
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_GT(added, 6);
  ASSERT_EQ(parameter.rows(), c.mesh.points.rows());
  const ht::Points affine = (c.mesh.points * A.transpose()).rowwise() + b;
  EXPECT_LT((parameter - affine).cwiseAbs().maxCoeff(), 1e-12);
  // The old vertices keep their positions in both spaces; each new one lies at the average
  // of its parents (earlier vertices), so values interpolated through the parents are the
  // piecewise linear interpolation: the affine map's own values at the new points.
  const Eigen::Index n = sourceBefore.rows();
  ASSERT_EQ(parents.size(), size_t(added));
  ASSERT_EQ(c.mesh.points.rows(), n + added);
  EXPECT_TRUE((c.mesh.points.topRows(n).array() == sourceBefore.array()).all());
  EXPECT_TRUE((parameter.topRows(n).array() == parameterBefore.array()).all());
  for (size_t k = 0; k < parents.size(); ++k)
  {
    int count = 0;
    for (int q : parents[k])
    {
      EXPECT_LT(q, n + Eigen::Index(k));
      count += q >= 0;
    }
    EXPECT_GE(count, 2);
    EXPECT_EQ(ids[size_t(n) + k], -1);
  }
  for (Eigen::Index i = 0; i < n; ++i)
    EXPECT_EQ(ids[size_t(i)], int(i) + 3);
  const Eigen::MatrixXd carried = ht::interpolateAtNewVertices(Eigen::MatrixXd(parameterBefore), parents);
  EXPECT_LT((carried - Eigen::MatrixXd(affine)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((ht::interpolateAtNewVertices(Eigen::MatrixXd(sourceBefore), parents) -
              Eigen::MatrixXd(c.mesh.points)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(totalVolume(c.mesh), volume, 1e-12);
  EXPECT_EQ(nonPositiveTets(c.mesh), 0);
  EXPECT_EQ(sortedTriangles(ht::extractBoundary(c.mesh).surface.triangles),
    sortedTriangles(c.triangles));
  ht::SurfaceMesh labelledSurface{ c.mesh.points, c.triangles };
  EXPECT_EQ(ht::patchVertexMasks(labelledSurface, c.labels), c.masks);
  EXPECT_EQ(ht::countForcedFolds(c.mesh.tets, c.masks, c.triangles, c.labels).total(), 0);
}

TEST(FlatElements, BadInputFailsWithAMessage)
{
  Labelled c = labelled(ht::testing::unitCubeTets(1));
  ht::FlatElementReport report;
  std::vector<unsigned char> shortMasks(3, 0);
  EXPECT_FALSE(ht::splitFlatByConstruction(c.mesh, shortMasks, c.triangles, c.labels, report).ok);
  std::vector<unsigned char> opposite = c.masks;
  opposite[0] |= bit(ht::Front) | bit(ht::Back);
  const ht::Status ok =
    ht::splitFlatByConstruction(c.mesh, opposite, c.triangles, c.labels, report);
  EXPECT_FALSE(ok.ok);
  EXPECT_NE(ok.message.find("both"), std::string::npos) << ok.message;
  std::vector<int> badLabels = c.labels;
  badLabels[0] = 9;
  EXPECT_FALSE(ht::splitFlatByConstruction(c.mesh, c.masks, c.triangles, badLabels, report).ok);
}

class FlatElementsRealMesh : public ::testing::TestWithParam<std::string>
{
};

TEST_P(FlatElementsRealMesh, NoneRemainAfterSplitting)
{
  const std::string name = GetParam();
  const std::string path = ht::testing::sharedMesh(name + ".obj");
  if (path.empty())
    GTEST_SKIP() << name << ".obj not found in HT_SHARED_DATA_DIR (" << HT_SHARED_DATA_DIR << ")";
  ht::TetrahedralizeResult tets;
  ASSERT_TRUE(ht::tetrahedralize(ht::testing::readObj(path), {}, tets).ok);
  const ht::BoundarySurface boundary = ht::extractBoundary(tets.mesh);
  const ht::PartitionResult partition =
    ht::partitionByDominantNormal(boundary.surface, ht::principalAxesFrame(boundary.surface));
  ASSERT_TRUE(partition.layout.valid) << partition.layout.failedRule;
  Labelled c = labelled(tets.mesh, partition.patchOfTriangle);
  const ht::FlatElementReport report = splitAndCheck(c);
  std::printf("%s: flat (a) %d (b) %d, folds (c) %d (d) %d (e) %d; splits: %d edges, %d chords, "
              "%d faces, %d boundary faces, %d centroids; %d new vertices, %d passes\n",
    name.c_str(), report.before.allOnOnePatch, report.before.threeOnBorder,
    report.foldsBefore.interiorEdges, report.foldsBefore.borderChords,
    report.foldsBefore.interiorFaces, report.interiorEdgeSplits, report.borderChordSplits,
    report.interiorFaceSplits, report.boundaryFaceSplits, report.centroidSplits,
    report.newVertices, report.passes);
  EXPECT_GT(report.before.total(), 0);
}

INSTANTIATE_TEST_SUITE_P(SharedData, FlatElementsRealMesh, ::testing::Values("bunny", "spot"));
