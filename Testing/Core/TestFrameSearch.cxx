// The frame search (FrameSearch.h): the choice follows the scores it reports, the base
// frame comes first, cancel and empty input fail, and on fandisk, whose principal frame
// the repair cannot make one to one, the chosen frame's map is.
#include "Bijectivity.h"
#include "BoundarySurface.h"
#include "CuboidMap.h"
#include "FrameSearch.h"
#include "Tetrahedralize.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace
{
struct Solid
{
  ht::TetMesh mesh;
  ht::SurfaceMesh boundary;
};

Solid tetrahedralized(const ht::SurfaceMesh& surface, int targetVertices = 0)
{
  ht::TetrahedralizeOptions options;
  options.targetVertices = targetVertices;
  ht::TetrahedralizeResult result;
  const ht::Status ok = ht::tetrahedralize(surface, options, result);
  EXPECT_TRUE(ok.ok) << ok.message;
  return { result.mesh, ht::extractBoundary(result.mesh).surface };
}

// The inverted tets plus outside vertices of the repaired map of one frame, computed here
// independently of the search.
int repairedScore(const Solid& solid, const Eigen::Matrix3d& frame)
{
  const ht::PartitionResult partition = ht::partitionByDominantNormal(solid.boundary, frame);
  EXPECT_TRUE(partition.layout.valid);
  ht::TetMesh mesh = solid.mesh;
  std::vector<unsigned char> masks = ht::patchVertexMasks(solid.boundary, partition.patchOfTriangle);
  ht::Triangles triangles = solid.boundary.triangles;
  std::vector<int> labels = partition.patchOfTriangle;
  ht::FlatElementReport flat;
  EXPECT_TRUE(ht::splitFlatByConstruction(mesh, masks, triangles, labels, flat).ok);
  ht::HarmonicForms forms;
  EXPECT_TRUE(ht::solveHarmonicForms(mesh, masks, forms).ok);
  ht::CuboidMap map;
  EXPECT_TRUE(ht::integrateToCuboid(mesh, masks, forms, {}, map).ok);
  ht::BijectivityReport report;
  // The search's own ranking repair (FrameSearchOptions::rankingRepairOptions).
  EXPECT_TRUE(ht::repairBijectivity(mesh, masks, map.scales, map.parameter, report,
    ht::FrameSearchOptions::rankingRepairOptions()).ok);
  return report.invertedAfter + report.outsideAfter;
}
}

TEST(FrameSearch, TurnFrameComposesWithTheBase)
{
  const Eigen::Matrix3d base = ht::frameFromRotation(ht::rotationFromAngles({ 10, 20, 30 }));
  EXPECT_TRUE(ht::turnFrame(base, Eigen::Vector3d::Zero()).isApprox(base, 1e-15));
  // Turned about the base frame's own w by 90 degrees: u' = v, v' = -u, w' = w.
  const Eigen::Matrix3d turned = ht::turnFrame(base, { 0, 0, 90 });
  EXPECT_TRUE(turned.row(0).isApprox(base.row(1), 1e-12));
  EXPECT_TRUE(turned.row(1).isApprox(-base.row(0), 1e-12));
  EXPECT_TRUE(turned.row(2).isApprox(base.row(2), 1e-12));
  // The world base gives the Rotation frame of the same angles.
  EXPECT_TRUE(ht::turnFrame(Eigen::Matrix3d::Identity(), { 10, 20, 30 }).isApprox(base, 1e-12));
  EXPECT_NEAR((turned * turned.transpose() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
}

TEST(FrameSearch, ChoosesTheLeastScoreAndReportsEveryCandidate)
{
  // A box turned by 30 degrees about z and partitioned in turned world frames: every
  // candidate is a valid layout, and with repairTop = 0 the least score before repair
  // wins, ties going to the better fidelity: here the turn by 45 about w, 15 degrees off
  // the box's own frame.
  ht::SurfaceMesh box = ht::testing::boxSurface(2.0, 1.0, 0.6, 6);
  const Eigen::Matrix3d turn = ht::rotationFromAngles({ 0, 0, 30 });
  for (Eigen::Index i = 0; i < box.points.rows(); ++i)
    box.points.row(i) = (turn * box.points.row(i).transpose()).transpose();
  const Solid solid = tetrahedralized(box);
  ht::FrameSearchOptions options;
  options.repairTop = 0;
  Eigen::Matrix3d best;
  ht::FrameSearchReport report;
  const ht::Status ok =
    ht::searchFrame(solid.mesh, solid.boundary, Eigen::Matrix3d::Identity(), best, report, options);
  ASSERT_TRUE(ok.ok) << ok.message;
  ASSERT_EQ(report.candidates.size(), options.turns.size());
  ASSERT_GE(report.best, 0);
  int least = -1;
  for (size_t c = 0; c < report.candidates.size(); ++c)
  {
    const ht::FrameCandidate& candidate = report.candidates[c];
    std::printf("turn (%g %g %g): valid %d, inverted %d, outside %d, fidelity %.3f\n",
      candidate.turn.x(), candidate.turn.y(), candidate.turn.z(), candidate.valid,
      candidate.inverted, candidate.outside, candidate.fidelity);
    EXPECT_EQ(candidate.repairedInverted, -1); // repairTop = 0: nothing repaired
    if (!candidate.valid)
      continue;
    const int score = candidate.inverted + candidate.outside;
    const int leastScore = least < 0 ? 0 : report.candidates[size_t(least)].inverted +
        report.candidates[size_t(least)].outside;
    if (least < 0 || score < leastScore ||
      (score == leastScore && candidate.fidelity < report.candidates[size_t(least)].fidelity))
      least = int(c);
  }
  EXPECT_EQ(report.best, least);
  EXPECT_TRUE(best.isApprox(report.candidates[size_t(least)].frame, 0));
  // Both the world frame (30 degrees off the box's) and the turn by 45 about w (15 off)
  // give each face of the box its own label.
  EXPECT_TRUE(report.candidates[0].valid);
  EXPECT_TRUE(report.candidates[3].valid);
  EXPECT_EQ(report.best, 3);
}

TEST(FrameSearch, FailsOnNoTurnsAndOnCancel)
{
  const Solid solid = tetrahedralized(ht::testing::icosphere(2));
  Eigen::Matrix3d best;
  ht::FrameSearchReport report;
  ht::FrameSearchOptions none;
  none.turns.clear();
  EXPECT_FALSE(ht::searchFrame(solid.mesh, solid.boundary, Eigen::Matrix3d::Identity(), best, report, none).ok);
  const ht::Status cancelled = ht::searchFrame(solid.mesh, solid.boundary,
    Eigen::Matrix3d::Identity(), best, report, {}, [](double, const char*) { return false; });
  EXPECT_FALSE(cancelled.ok);
  EXPECT_NE(cancelled.message.find("cancelled"), std::string::npos);
}

TEST(FrameSearch, FandiskBecomesOneToOne)
{
  const std::string path = ht::testing::sharedMesh("fandisk.obj");
  if (path.empty())
    GTEST_SKIP() << "fandisk.obj not found in HT_SHARED_DATA_DIR (" << HT_SHARED_DATA_DIR << ")";
  const Solid solid = tetrahedralized(ht::testing::readObj(path));
  const Eigen::Matrix3d principal = ht::principalAxesFrame(solid.boundary);
  Eigen::Matrix3d best;
  ht::FrameSearchReport report;
  const ht::Status ok = ht::searchFrame(solid.mesh, solid.boundary, principal, best, report);
  ASSERT_TRUE(ok.ok) << ok.message;
  const ht::FrameCandidate& chosen = report.candidates[size_t(report.best)];
  std::printf("fandisk: chose turn (%g %g %g), %d inverted before repair, %d after; principal "
              "frame %d before; %.1f s\n",
    chosen.turn.x(), chosen.turn.y(), chosen.turn.z(), chosen.inverted, chosen.repairedInverted,
    report.candidates[0].inverted, report.seconds);
  EXPECT_EQ(chosen.repairedInverted + chosen.repairedOutside, 0);
  // Recomputed outside the search, the chosen frame's repaired map is one to one and the
  // principal frame's is not: the search is what makes the difference.
  EXPECT_EQ(repairedScore(solid, best), 0);
  EXPECT_GT(repairedScore(solid, principal), 0);
}
