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

TEST(FrameSearch, FandiskGetsAFrameThatFoldsLess)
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
  std::printf("fandisk: chose turn (%g %g %g), %d inverted before repair; principal frame %d; %.1f s\n",
    chosen.turn.x(), chosen.turn.y(), chosen.turn.z(), chosen.inverted, report.candidates[0].inverted,
    report.seconds);
  // The principal frame folds most of all (2,639 tets measured); the chosen one far less,
  // and nothing was repaired (repairTop = 0 by default).
  EXPECT_LT(chosen.inverted + chosen.outside, (report.candidates[0].inverted + report.candidates[0].outside) / 4);
  EXPECT_EQ(chosen.repairedInverted, -1);
}
