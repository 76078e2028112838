// Topological flips of the source mesh that untangle the parameter mesh (TetFlips.h):
// constructed 2-3, 3-2 and edge-removal cases, refusals, the invariants on a ball.
#include "BoundaryPartition.h"
#include "BoundarySurface.h"
#include "CubeLayout.h"
#include "FlatElements.h"
#include "MapQuality.h"
#include "TestMeshes.h"
#include "TetFlips.h"
#include "Tetrahedralize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <string>

namespace
{
using Tet = std::array<int, 4>;

ht::Tets tetsOf(const std::vector<Tet>& list)
{
  ht::Tets tets(Eigen::Index(list.size()), 4);
  for (size_t t = 0; t < list.size(); ++t)
    for (int k = 0; k < 4; ++k)
      tets(Eigen::Index(t), k) = list[t][size_t(k)];
  return tets;
}

ht::Points pointsOf(const std::vector<Eigen::RowVector3d>& list)
{
  ht::Points points(Eigen::Index(list.size()), 3);
  for (size_t i = 0; i < list.size(); ++i)
    points.row(Eigen::Index(i)) = list[i];
  return points;
}

using ht::testing::totalVolume;

// Faces with the number of tets using them (sorted vertex triples).
std::map<std::array<int, 3>, int> faceUse(const ht::Tets& tets)
{
  std::map<std::array<int, 3>, int> use;
  static const int faceOf[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    for (const auto& f : faceOf)
    {
      std::array<int, 3> face{ tets(t, f[0]), tets(t, f[1]), tets(t, f[2]) };
      std::sort(face.begin(), face.end());
      ++use[face];
    }
  return use;
}

// Boundary triangles with their orientation (rotated to start at the smallest index).
std::set<std::array<int, 3>> orientedBoundary(const ht::TetMesh& mesh)
{
  const ht::Triangles triangles = ht::extractBoundary(mesh).surface.triangles;
  std::set<std::array<int, 3>> result;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    std::array<int, 3> t{ triangles(f, 0), triangles(f, 1), triangles(f, 2) };
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    result.insert(t);
  }
  return result;
}

// Sorted vertex sets of the tets for which keep() holds.
std::set<Tet> tetSet(const ht::Tets& tets, const std::function<bool(const int*)>& keep)
{
  std::set<Tet> result;
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    if (keep(&tets(t, 0)))
    {
      Tet s{ tets(t, 0), tets(t, 1), tets(t, 2), tets(t, 3) };
      std::sort(s.begin(), s.end());
      result.insert(s);
    }
  return result;
}

// Interior edges (not on a boundary triangle) joining two boundary vertices.
std::set<std::array<int, 2>> interiorChords(const ht::TetMesh& mesh, const std::vector<unsigned char>& masks)
{
  std::set<std::array<int, 2>> boundaryEdges, chords;
  const ht::Triangles triangles = ht::extractBoundary(mesh).surface.triangles;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      boundaryEdges.insert({ std::min(triangles(f, k), triangles(f, (k + 1) % 3)),
        std::max(triangles(f, k), triangles(f, (k + 1) % 3)) });
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
      {
        const int a = std::min(mesh.tets(t, i), mesh.tets(t, j)), b = std::max(mesh.tets(t, i), mesh.tets(t, j));
        if (masks[size_t(a)] && masks[size_t(b)] && !boundaryEdges.count({ a, b }))
          chords.insert({ a, b });
      }
  return chords;
}

int nonPositiveInSource(const ht::TetMesh& mesh)
{
  return ht::countNonPositiveTets(mesh.tets, mesh.points);
}

// Two tets on the triangle (x, y, z) in the plane z = 0 around the origin, apexes
// p = 4 above and q = 3 below. In parameter space p is pushed below the plane but stays
// above q on the same vertical line: (p, x, y, z) inverts while the three tets around
// (p, q) stay positive.
struct TwoTets
{
  ht::TetMesh source;
  ht::Points parameter;
  std::vector<unsigned char> masks = std::vector<unsigned char>(5, 0);
  TwoTets()
  {
    const double s = std::sqrt(3.0) / 2;
    source.points = pointsOf({ { 1, 0, 0 }, { -0.5, s, 0 }, { -0.5, -s, 0 }, { 0.1, 0.05, -1 },
      { 0, 0, 1 } });
    // (4, 0, 1, 2): the apex above a counterclockwise triangle is negative with this
    // convention, so it is listed (4, 0, 2, 1); (3, 0, 1, 2) is then positive.
    source.tets = tetsOf({ { 4, 0, 2, 1 }, { 3, 0, 1, 2 } });
    parameter = source.points;
    parameter.row(4) << 0.1, 0.05, -0.5;
  }
};
}

TEST(TetFlips, ConstructedCasesArePositiveInTheSource)
{
  const TwoTets two;
  EXPECT_EQ(nonPositiveInSource(two.source), 0);
  EXPECT_EQ(ht::countNonPositiveTets(two.source.tets, two.parameter), 1);
}

TEST(TetFlips, TwoThreeFlipRemovesAnInvertedTet)
{
  TwoTets two;
  const double volume = totalVolume(two.source);
  ht::FlipReport report;
  const ht::Status ok = ht::flipToUntangle(two.source, two.parameter, two.masks, report);
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_EQ(report.badBefore, 1);
  EXPECT_EQ(report.badAfter, 0);
  EXPECT_EQ(report.flips23, 1);
  EXPECT_EQ(report.flips(), 1);
  EXPECT_EQ(report.tetsBefore, 2);
  EXPECT_EQ(report.tetsAfter, 3);
  ASSERT_EQ(two.source.tets.rows(), 3);
  EXPECT_EQ(nonPositiveInSource(two.source), 0);
  EXPECT_EQ(ht::countNonPositiveTets(two.source.tets, two.parameter), 0);
  EXPECT_NEAR(totalVolume(two.source), volume, 1e-14);
  for (Eigen::Index t = 0; t < 3; ++t) // every new tet has the edge (3, 4)
    EXPECT_TRUE((two.source.tets.row(t).array() == 3).any() && (two.source.tets.row(t).array() == 4).any());
}

TEST(TetFlips, ThreeTwoFlipRemovesAnInvertedTet)
{
  // The three tets around (p, q) = (4, 3) of the 2-3 case; in parameter space p moves
  // sideways so that the line pq misses the triangle: one or two of them invert while
  // (p, x, y, z) and (q, x, y, z) stay positive.
  TwoTets two;
  two.source.tets = tetsOf({ { 4, 3, 0, 2 }, { 4, 3, 2, 1 }, { 4, 3, 1, 0 } });
  ASSERT_EQ(nonPositiveInSource(two.source), 0);
  two.parameter = two.source.points;
  two.parameter.row(4) << 2.5, 0.3, 1.0;
  const int bad = ht::countNonPositiveTets(two.source.tets, two.parameter);
  ASSERT_GE(bad, 1);
  const double volume = totalVolume(two.source);
  ht::FlipReport report;
  ASSERT_TRUE(ht::flipToUntangle(two.source, two.parameter, two.masks, report).ok);
  EXPECT_EQ(report.badBefore, bad);
  EXPECT_EQ(report.badAfter, 0);
  EXPECT_EQ(report.flips32, 1);
  EXPECT_EQ(report.flips(), 1);
  EXPECT_EQ(report.tetsAfter, 2);
  EXPECT_EQ(nonPositiveInSource(two.source), 0);
  EXPECT_NEAR(totalVolume(two.source), volume, 1e-14);
}

// n tets around the edge (a, b) = (n, n+1), the link a regular polygon in z = 0 listed
// clockwise from above, so that (a, b, ring[i], ring[i+1]) is positive. In parameter
// space a moves far sideways: the tets on that side invert; removing the edge gives
// 2n - 4 tets over and under the polygon, all positive.
void checkEdgeRemoval(int n, int& flips44, int& edgeRemovals)
{
  std::vector<Eigen::RowVector3d> points;
  for (int i = 0; i < n; ++i)
  {
    const double angle = -2 * M_PI * i / n;
    points.push_back({ std::cos(angle), std::sin(angle), 0 });
  }
  points.push_back({ 0, 0, 1 });
  points.push_back({ 0.05, -0.02, -1 });
  std::vector<Tet> tets;
  for (int i = 0; i < n; ++i)
    tets.push_back({ n, n + 1, i, (i + 1) % n });
  ht::TetMesh source{ pointsOf(points), tetsOf(tets) };
  ASSERT_EQ(nonPositiveInSource(source), 0);
  ht::Points parameter = source.points;
  parameter.row(n) << 3.0, 0.4, 1.0;
  const int bad = ht::countNonPositiveTets(source.tets, parameter);
  ASSERT_GE(bad, 1);
  const double volume = totalVolume(source);
  ht::FlipReport report;
  ASSERT_TRUE(ht::flipToUntangle(source, parameter, std::vector<unsigned char>(size_t(n + 2), 0), report).ok);
  EXPECT_EQ(report.badAfter, 0) << n << " tets around the edge";
  EXPECT_EQ(nonPositiveInSource(source), 0);
  EXPECT_NEAR(totalVolume(source), volume, 1e-14);
  flips44 = report.flips44;
  edgeRemovals = report.edgeRemovals;
}

TEST(TetFlips, EdgeRemovalRemovesInvertedTets)
{
  int flips44 = 0, edgeRemovals = 0;
  checkEdgeRemoval(4, flips44, edgeRemovals);
  EXPECT_EQ(flips44, 1);
  EXPECT_EQ(edgeRemovals, 0);
  for (int n = 5; n <= 8; ++n)
  {
    checkEdgeRemoval(n, flips44, edgeRemovals);
    EXPECT_EQ(edgeRemovals, 1) << n;
  }
}

TEST(TetFlips, RefusesInteriorChordsAndBoundaryFaces)
{
  // The 2-3 case with p and q on the boundary (different patches): the new edge (p, q)
  // would be an interior chord.
  {
    TwoTets two;
    two.masks[3] = 1u << ht::Front;
    two.masks[4] = 1u << ht::Left;
    const ht::Tets before = two.source.tets;
    ht::FlipReport report;
    ASSERT_TRUE(ht::flipToUntangle(two.source, two.parameter, two.masks, report).ok);
    EXPECT_EQ(report.flips(), 0);
    EXPECT_GE(report.refusedByMasks, 1);
    EXPECT_EQ(report.badAfter, 1);
    EXPECT_EQ(two.source.tets, before);
  }
  // p on the boundary, q inside: (p, q) is no chord, the flip goes through.
  {
    TwoTets two;
    two.masks[4] = 1u << ht::Left;
    ht::FlipReport report;
    ASSERT_TRUE(ht::flipToUntangle(two.source, two.parameter, two.masks, report).ok);
    EXPECT_EQ(report.flips23, 1);
    EXPECT_EQ(report.badAfter, 0);
  }
  // p, x, y on one cuboid edge line (front and left), q inside: the new tet (p, q, x, y)
  // would be flat by construction (rule (b)).
  {
    TwoTets two;
    for (int v : { 0, 1, 4 })
      two.masks[size_t(v)] = (1u << ht::Front) | (1u << ht::Left);
    ht::FlipReport report;
    ASSERT_TRUE(ht::flipToUntangle(two.source, two.parameter, two.masks, report).ok);
    EXPECT_EQ(report.flips(), 0);
    EXPECT_GE(report.refusedByMasks, 1);
  }
  // A single inverted tet: all its faces are on the boundary, nothing to flip.
  {
    TwoTets two;
    two.source.tets = two.source.tets.topRows(1).eval();
    ht::FlipReport report;
    ASSERT_TRUE(ht::flipToUntangle(two.source, two.parameter, two.masks, report).ok);
    EXPECT_EQ(report.flips(), 0);
    EXPECT_EQ(report.refusedByMasks + report.refusedBySource, 0);
    EXPECT_EQ(report.badAfter, 1);
  }
}

TEST(TetFlips, RefusesFlipsThatAreInvalidInTheSource)
{
  // The 2-3 case with q moved sideways in the source so that the segment pq misses the
  // shared triangle: the bipyramid is not convex at it, the three tets around (p, q)
  // cannot all be positive in the source.
  TwoTets two;
  two.source.points.row(3) << 3.0, 0.0, -1.0;
  ASSERT_EQ(nonPositiveInSource(two.source), 0);
  two.parameter = two.source.points;
  two.parameter.row(4) << 3.0, 0.0, -0.5; // above q, below the plane: (p, x, y, z) inverted
  ASSERT_EQ(ht::countNonPositiveTets(two.source.tets, two.parameter), 1);
  ht::FlipReport report;
  ASSERT_TRUE(ht::flipToUntangle(two.source, two.parameter, two.masks, report).ok);
  EXPECT_EQ(report.flips(), 0);
  EXPECT_GE(report.refusedBySource, 1);
}

TEST(TetFlips, BadInputFailsWithAMessage)
{
  TwoTets two;
  ht::FlipReport report;
  ht::Status ok = ht::flipToUntangle(two.source, two.parameter.topRows(4), two.masks, report);
  EXPECT_FALSE(ok.ok);
  EXPECT_NE(ok.message.find("parameter"), std::string::npos);
  ok = ht::flipToUntangle(two.source, two.parameter, std::vector<unsigned char>(3, 0), report);
  EXPECT_FALSE(ok.ok);
  EXPECT_NE(ok.message.find("masks"), std::string::npos);
  two.source.tets(1, 2) = 9;
  ok = ht::flipToUntangle(two.source, two.parameter, two.masks, report);
  EXPECT_FALSE(ok.ok);
  EXPECT_NE(ok.message.find("out of range"), std::string::npos);
}

// A TetGen ball, labelled by dominant normal with its flat elements and chords split as
// in the pipeline, mapped by the identity with its interior vertices shaken: flips keep
// every invariant of a valid mesh of the same solid with the same boundary.
TEST(TetFlips, BallKeepsItsInvariants)
{
  ht::TetrahedralizeResult ball;
  ASSERT_TRUE(ht::tetrahedralize(ht::testing::icosphere(3), {}, ball).ok);
  ht::TetMesh mesh = ball.mesh;
  ht::BoundarySurface boundary = ht::extractBoundary(mesh);
  ht::Triangles triangles = boundary.surface.triangles;
  std::vector<int> labels =
    ht::partitionByDominantNormal(boundary.surface, Eigen::Matrix3d::Identity()).patchOfTriangle;
  std::vector<unsigned char> masks = ht::patchVertexMasks(boundary.surface, labels);
  ht::FlatElementReport split;
  ASSERT_TRUE(ht::splitFlatByConstruction(mesh, masks, triangles, labels, split).ok);

  double edge = 0;
  for (int k = 1; k < 4; ++k)
    edge += (mesh.points.row(mesh.tets(0, 0)) - mesh.points.row(mesh.tets(0, k))).norm() / 3;
  std::mt19937 random(7);
  std::normal_distribution<double> shake(0.0, 0.35 * edge);
  ht::Points parameter = mesh.points;
  for (Eigen::Index i = 0; i < parameter.rows(); ++i)
    if (masks[size_t(i)] == 0)
      for (int k = 0; k < 3; ++k)
        parameter(i, k) += shake(random);

  const ht::TetMesh before = mesh;
  const double volume = totalVolume(mesh);
  const int bad = ht::countNonPositiveTets(mesh.tets, parameter);
  ASSERT_GT(bad, 10);
  ht::FlipReport report;
  const ht::Status ok = ht::flipToUntangle(mesh, parameter, masks, report);
  ASSERT_TRUE(ok.ok) << ok.message;
  std::cout << "ball: " << before.tets.rows() << " tets, bad " << report.badBefore << " -> "
            << report.badAfter << ", flips 2-3 " << report.flips23 << ", 3-2 " << report.flips32
            << ", 4-4 " << report.flips44 << ", edge removals " << report.edgeRemovals
            << ", refused source " << report.refusedBySource << " masks " << report.refusedByMasks
            << " map " << report.refusedByMap
            << ", passes " << report.passes << ", " << report.seconds << " s\n";
  EXPECT_EQ(report.badBefore, bad);
  EXPECT_GT(report.flips(), 0);
  EXPECT_LT(report.badAfter, report.badBefore);
  EXPECT_EQ(report.badAfter, ht::countNonPositiveTets(mesh.tets, parameter));
  EXPECT_EQ(report.tetsAfter, int(mesh.tets.rows()));
  // 2-3: +1, 3-2: -1, 4-4: 0, edge removal of n >= 5 tets: n - 4 >= 1.
  const int change = report.tetsAfter - report.tetsBefore,
            fixedChange = report.flips23 - report.flips32;
  EXPECT_GE(change, fixedChange + report.edgeRemovals);
  EXPECT_LE(change, fixedChange + (ht::FlipOptions().maxEdgeRing - 4) * report.edgeRemovals);
  EXPECT_TRUE((mesh.points.array() == before.points.array()).all());
  EXPECT_EQ(nonPositiveInSource(mesh), 0);
  EXPECT_NEAR(totalVolume(mesh), volume, 1e-12 * volume);
  for (const auto& [face, use] : faceUse(mesh.tets))
    EXPECT_TRUE(use == 1 || use == 2);
  EXPECT_EQ(orientedBoundary(mesh), orientedBoundary(before));
  // Nothing new that the masks forbid: flat tets, tets without an interior vertex,
  // interior chords.
  const auto flat = [&](const int* t) { return ht::flatKind(t, masks) != ht::FlatKind::None; };
  const auto noInterior = [&](const int* t) {
    return masks[size_t(t[0])] && masks[size_t(t[1])] && masks[size_t(t[2])] && masks[size_t(t[3])];
  };
  for (const auto& rule : { std::function<bool(const int*)>(flat), std::function<bool(const int*)>(noInterior) })
  {
    const std::set<Tet> after = tetSet(mesh.tets, rule), old = tetSet(before.tets, rule);
    EXPECT_TRUE(std::includes(old.begin(), old.end(), after.begin(), after.end()));
  }
  const auto chordsAfter = interiorChords(mesh, masks), chordsBefore = interiorChords(before, masks);
  EXPECT_TRUE(std::includes(chordsBefore.begin(), chordsBefore.end(), chordsAfter.begin(), chordsAfter.end()));
}
