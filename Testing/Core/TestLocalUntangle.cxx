// The vertex-by-vertex and the cluster untangling (LocalUntangle.h) on constructed folds
// of a cube map: boundary vertices slide in their faces and along their edges with their
// fixed coordinates exact, corners stay, and a fold that no single move can undo is undone
// by moving its cluster together.
#include "LocalUntangle.h"
#include "MapQuality.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

namespace
{
using ht::testing::cubeFaceMasks;

using ht::testing::vertexAt;

int nonPositive(const ht::TetMesh& mesh, const ht::Points& x)
{
  int bad = 0;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
  {
    const auto& tet = mesh.tets.row(t);
    bad += ht::orientation3d(&x(tet[0], 0), &x(tet[1], 0), &x(tet[2], 0), &x(tet[3], 0)) <= 0;
  }
  return bad;
}

// Coordinates that must not change (those not in the vertex's free axes) that changed.
int fixedChanged(const std::vector<unsigned char>& axes, const ht::Points& before, const ht::Points& after)
{
  int changed = 0;
  for (Eigen::Index i = 0; i < before.rows(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!(axes[size_t(i)] & (1u << k)))
        changed += before(i, k) != after(i, k);
  return changed;
}
}

TEST(LocalUntangle, FreeAxesFollowThePatchMasks)
{
  // bit 2k, 2k + 1: the patches of axis k (front/back u, left/right v, top/bottom w).
  const std::vector<unsigned char> masks{ 0, 1, 2, 4, 8, 16, 32, 1 | 4, 2 | 32, 1 | 4 | 16 };
  const std::vector<unsigned char> expected{ 7, 6, 6, 5, 5, 3, 3, 4, 2, 0 };
  EXPECT_EQ(ht::freeAxesOfPatchMasks(masks), expected);
}

TEST(LocalUntangle, BoundaryVerticesSlideInTheirFacesWithFixedCoordinatesExact)
{
  // A front patch vertex pushed inside its face across its neighbours: its own tets fold
  // and no interior vertex can unfold a tet whose other three vertices lie in the face.
  // Held, the fold stays; sliding, it is undone, and no fixed coordinate moves a bit.
  const ht::TetMesh mesh = ht::testing::unitCubeTets(4);
  const std::vector<unsigned char> masks = cubeFaceMasks(mesh);
  const Eigen::Vector3d scales(1.0, 1.3, 0.8);
  ht::Points folded = mesh.points * scales.asDiagonal();
  const Eigen::Index front = vertexAt(mesh, 1.0, 0.5, 0.5);
  const Eigen::Index border = vertexAt(mesh, 1.0, 1.0, 0.5);
  ASSERT_GE(front, 0);
  ASSERT_GE(border, 0);
  folded(front, 1) += 0.4 * scales[1];
  folded(border, 2) -= 0.4 * scales[2]; // past its neighbour along the front/left edge
  const int before = nonPositive(mesh, folded);
  ASSERT_GT(before, 0);

  ht::LocalUntangleOptions options;
  options.box = scales;
  std::vector<unsigned char> held(masks.size());
  for (size_t i = 0; i < masks.size(); ++i)
    held[i] = masks[i] == 0 ? 7 : 0;
  ht::Points x = folded;
  ht::LocalUntangleReport report;
  ASSERT_TRUE(ht::untangleLocally(mesh, held, x, report, options).ok);
  EXPECT_GT(report.badAfter, 0) << "held boundary: the fold cannot be undone from inside";

  const std::vector<unsigned char> sliding = ht::freeAxesOfPatchMasks(masks);
  x = folded;
  ASSERT_TRUE(ht::untangleLocally(mesh, sliding, x, report, options).ok);
  EXPECT_EQ(report.badBefore, before);
  EXPECT_EQ(report.badAfter, 0);
  EXPECT_EQ(nonPositive(mesh, x), 0);
  EXPECT_EQ(fixedChanged(sliding, folded, x), 0);
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_GE(x(i, k), 0.0);
      EXPECT_LE(x(i, k), scales[k]);
    }
}

TEST(LocalUntangle, ClusterOfTwoSwappedVerticesIsUndone)
{
  // Two neighbouring interior vertices swapped: one cluster, moved together in one
  // Levenberg-Marquardt solve, untangled. (That the cluster stage undoes what single
  // moves cannot is shown on a real mesh: TestBijectivityRealMeshes, max-planck.)
  const ht::TetMesh mesh = ht::testing::unitCubeTets(4);
  const std::vector<unsigned char> masks = cubeFaceMasks(mesh);
  const std::vector<unsigned char> axes = ht::freeAxesOfPatchMasks(masks);
  const Eigen::Vector3d scales(1.0, 1.0, 1.0);
  ht::Points folded = mesh.points;
  const Eigen::Index a = vertexAt(mesh, 0.5, 0.5, 0.5), b = vertexAt(mesh, 0.75, 0.5, 0.5);
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  folded.row(a).swap(folded.row(b));
  const int before = nonPositive(mesh, folded);
  ASSERT_GT(before, 0);

  ht::ClusterUntangleOptions options;
  options.box = scales;
  ht::Points x = folded;
  ht::ClusterUntangleReport report;
  ASSERT_TRUE(ht::untangleClusters(mesh, axes, x, report, options).ok);
  EXPECT_EQ(report.badBefore, before);
  EXPECT_EQ(report.badAfter, 0);
  EXPECT_EQ(report.clusters, 1);
  EXPECT_EQ(report.solvedClusters, 1);
  EXPECT_EQ(nonPositive(mesh, x), 0);
  EXPECT_EQ(fixedChanged(axes, folded, x), 0);
}

TEST(LocalUntangle, ClusterUntangleRejectsMismatchedSizes)
{
  const ht::TetMesh mesh = ht::testing::unitCubeTets(1);
  ht::Points x = mesh.points;
  ht::ClusterUntangleReport report;
  const ht::Status ok = ht::untangleClusters(mesh, std::vector<unsigned char>(2, 7), x, report);
  EXPECT_FALSE(ok.ok);
  EXPECT_FALSE(ok.message.empty());
}
