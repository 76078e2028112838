// Similarities from moments and landmarks, and the frame comparison (Alignment.h).
#include "Alignment.h"
#include "TestMeshes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>

namespace
{
// The unit cube's tets made a lopsided wedge (the y extent grows with x, the z extent with
// y): three distinct spreads and a clear skewness along each axis, so that the moments
// settle every sign.
ht::TetMesh lopsidedSolid()
{
  ht::TetMesh mesh = ht::testing::unitCubeTets(6);
  for (Eigen::Index i = 0; i < mesh.points.rows(); ++i)
  {
    const Eigen::Vector3d x = mesh.points.row(i).transpose();
    mesh.points.row(i) =
      Eigen::RowVector3d(2.0 * x[0], (0.5 + x[0]) * x[1], (0.3 + 0.7 * x[1]) * x[2]);
  }
  return mesh;
}

ht::Similarity testSimilarity()
{
  ht::Similarity s;
  s.scale = 1.3;
  s.rotation = Eigen::AngleAxisd(40.0 * EIGEN_PI / 180.0, Eigen::Vector3d(1, 2, 0.5).normalized())
                 .toRotationMatrix();
  s.translation = Eigen::Vector3d(0.4, -1.5, 2.0);
  return s;
}

ht::Points moved(const ht::Points& points, const ht::Similarity& s)
{
  ht::Points out(points.rows(), 3);
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    out.row(i) = s.apply(points.row(i).transpose()).transpose();
  return out;
}
}

TEST(Alignment, MomentsRecoverASimilarityOfTheSolid)
{
  const ht::TetMesh source = lopsidedSolid();
  const ht::Similarity applied = testSimilarity();
  ht::TetMesh target = source;
  target.points = moved(source.points, applied);
  ht::ShapeMoments ms, mt;
  ASSERT_TRUE(ht::solidMoments(source, ms).ok);
  ASSERT_TRUE(ht::solidMoments(target, mt).ok);
  EXPECT_NEAR(mt.measure, ms.measure * 1.3 * 1.3 * 1.3, 1e-10 * mt.measure);
  std::cout << "skewness " << ms.skewness.transpose() << "\n";
  for (int a = 0; a < 3; ++a)
    EXPECT_GT(std::abs(ms.skewness[a]), 0.05) << "axis " << a;
  ht::MomentsAlignment alignment;
  ASSERT_TRUE(ht::alignByMoments(ms, mt, alignment).ok);
  EXPECT_TRUE(alignment.ambiguity.empty()) << alignment.ambiguity;
  ASSERT_EQ(alignment.candidates.size(), 1u);
  const ht::Similarity& found = alignment.candidates[0];
  const ht::Similarity expected = applied.inverse();
  EXPECT_NEAR(found.scale, expected.scale, 1e-12);
  EXPECT_LT((found.rotation - expected.rotation).norm(), 1e-10);
  EXPECT_LT((found.translation - expected.translation).norm(), 1e-10);
  // found o applied is the identity on the points.
  EXPECT_LT((moved(target.points, found) - source.points).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Alignment, MomentsOfTheSurfaceRecoverASimilarity)
{
  ht::SurfaceMesh source = ht::testing::boxSurface(2.0, 1.0, 0.6, 6);
  for (Eigen::Index i = 0; i < source.points.rows(); ++i)
  {
    const Eigen::Vector3d x = source.points.row(i).transpose();
    source.points.row(i) = Eigen::RowVector3d(x[0] + 0.3 * x[1] * x[1], x[1] + 0.4 * x[2] * x[2], x[2] + 0.2 * x[0] * x[0]);
  }
  const ht::Similarity applied = testSimilarity();
  ht::SurfaceMesh target = source;
  target.points = moved(source.points, applied);
  ht::ShapeMoments ms, mt;
  ASSERT_TRUE(ht::surfaceMoments(source, ms).ok);
  ASSERT_TRUE(ht::surfaceMoments(target, mt).ok);
  ht::MomentsAlignment alignment;
  ASSERT_TRUE(ht::alignByMoments(ms, mt, alignment).ok);
  ASSERT_FALSE(alignment.candidates.empty());
  EXPECT_TRUE(alignment.ambiguity.empty()) << alignment.ambiguity;
  EXPECT_LT((moved(target.points, alignment.candidates[0]) - source.points).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Alignment, MirrorSymmetricShapeNamesTheAmbiguityAndGivesEveryFittingRotation)
{
  // A box: mirror-symmetric across all three planes, every skewness 0. The moments
  // cannot tell the four proper rotations that map the box's axes onto each other apart.
  ht::TetMesh box = ht::testing::unitCubeTets(4);
  for (Eigen::Index i = 0; i < box.points.rows(); ++i)
    box.points.row(i) = box.points.row(i).cwiseProduct(Eigen::RowVector3d(3.0, 2.0, 1.0));
  const ht::Similarity applied = testSimilarity();
  ht::TetMesh target = box;
  target.points = moved(box.points, applied);
  ht::ShapeMoments ms, mt;
  ASSERT_TRUE(ht::solidMoments(box, ms).ok);
  ASSERT_TRUE(ht::solidMoments(target, mt).ok);
  ht::MomentsAlignment alignment;
  ASSERT_TRUE(ht::alignByMoments(ms, mt, alignment).ok);
  EXPECT_NE(alignment.ambiguity.find("mirror-symmetric"), std::string::npos) << alignment.ambiguity;
  ASSERT_EQ(alignment.candidates.size(), 4u);
  // Each candidate maps the target's vertex set onto the box's (a symmetry of the box).
  const Eigen::Vector3d corner = box.points.colwise().maxCoeff().transpose();
  for (const ht::Similarity& candidate : alignment.candidates)
  {
    EXPECT_NEAR(candidate.rotation.determinant(), 1.0, 1e-12);
    const ht::Points back = moved(target.points, candidate);
    EXPECT_LT((back.colwise().maxCoeff().transpose() - corner).norm(), 1e-9);
  }
  // The applied similarity's inverse is one of them.
  const ht::Similarity expected = applied.inverse();
  int matches = 0;
  for (const ht::Similarity& candidate : alignment.candidates)
    matches += (candidate.rotation - expected.rotation).norm() < 1e-9;
  EXPECT_EQ(matches, 1);
}

TEST(Alignment, LandmarksGiveTheLeastSquaresSimilarity)
{
  ht::Points from(5, 3);
  from << 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3, 1, 1, 1;
  const ht::Similarity applied = testSimilarity();
  ht::Similarity found;
  ASSERT_TRUE(ht::similarityFromLandmarks(from, moved(from, applied), found).ok);
  EXPECT_NEAR(found.scale, applied.scale, 1e-12);
  EXPECT_LT((found.rotation - applied.rotation).norm(), 1e-12);
  EXPECT_LT((found.translation - applied.translation).norm(), 1e-12);
  // Three points in a plane are enough (a proper rotation, not a reflection).
  ASSERT_TRUE(ht::similarityFromLandmarks(from.topRows(3), moved(from.topRows(3), applied), found).ok);
  EXPECT_LT((found.rotation - applied.rotation).norm(), 1e-12);
  // Noise: still a proper rotation near the applied one.
  ht::Points noisy = moved(from, applied);
  noisy(4, 0) += 0.01;
  ASSERT_TRUE(ht::similarityFromLandmarks(from, noisy, found).ok);
  EXPECT_NEAR(found.rotation.determinant(), 1.0, 1e-12);
  EXPECT_LT((found.rotation - applied.rotation).norm(), 0.02);
}

TEST(Alignment, BadLandmarksAreRefusedWithAMessage)
{
  ht::Points three(3, 3), four(4, 3), two(2, 3), line(4, 3);
  three << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  four << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  two << 0, 0, 0, 1, 0, 0;
  line << 0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3;
  ht::Similarity s;
  ht::Status status = ht::similarityFromLandmarks(three, four, s);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("3 and 4 points"), std::string::npos) << status.message;
  status = ht::similarityFromLandmarks(two, two, s);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("at least 3"), std::string::npos) << status.message;
  status = ht::similarityFromLandmarks(four, line, s);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("one line"), std::string::npos) << status.message;
  ht::Points nan = four;
  nan(2, 1) = std::nan("");
  status = ht::similarityFromLandmarks(four, nan, s);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("finite"), std::string::npos) << status.message;
}

TEST(Alignment, LandmarkTextIsReadAndBadLinesNamed)
{
  std::istringstream good("# landmarks\n1,2,3\n\n 4.5, -6, 7e-1\r\n8 9 10\n");
  ht::Points points;
  ASSERT_TRUE(ht::readLandmarks(good, "a.csv", points).ok);
  ASSERT_EQ(points.rows(), 3);
  EXPECT_DOUBLE_EQ(points(1, 0), 4.5);
  EXPECT_DOUBLE_EQ(points(1, 2), 0.7);
  EXPECT_DOUBLE_EQ(points(2, 2), 10);
  for (const char* bad : { "1,2\n", "1,2,3,4\n", "1,x,3\n", "1,nan,3\n", "1,2,inf\n" })
  {
    std::istringstream in(std::string("0,0,0\n") + bad);
    const ht::Status status = ht::readLandmarks(in, "b.csv", points);
    EXPECT_FALSE(status.ok) << bad;
    EXPECT_NE(status.message.find("b.csv, line 2"), std::string::npos) << status.message;
  }
}

TEST(Alignment, FrameAngleIsZeroForTheCarriedFrameAndTheTurnOtherwise)
{
  const Eigen::Matrix3d sourceFrame =
    Eigen::AngleAxisd(0.3, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix().transpose();
  const Eigen::Matrix3d rotation = testSimilarity().rotation;
  const Eigen::Matrix3d carried = ht::carriedFrame(sourceFrame, rotation);
  EXPECT_NEAR(ht::frameAngle(sourceFrame, carried, rotation), 0.0, 1e-6);
  // The carried frame's axes, brought back by the rotation, are the source's.
  EXPECT_LT(((rotation * carried.transpose()).transpose() - sourceFrame).norm(), 1e-12);
  const Eigen::Matrix3d turned =
    carried * Eigen::AngleAxisd(30.0 * EIGEN_PI / 180.0, Eigen::Vector3d(1, 0, 0)).toRotationMatrix();
  EXPECT_NEAR(ht::frameAngle(sourceFrame, turned, rotation), 30.0, 1e-9);
  EXPECT_NEAR(ht::frameAngle(sourceFrame, sourceFrame * Eigen::Vector3d(1, -1, -1).asDiagonal(),
                Eigen::Matrix3d::Identity()),
    180.0, 1e-9);
}
