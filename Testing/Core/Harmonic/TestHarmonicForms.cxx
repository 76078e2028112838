// The three harmonic 1-forms and the cuboid map on meshes with known answers.
#include "CuboidMap.h"
#include "FormScaling.h"
#include "HarmonicForms.h"
#include "TestMeshes.h"
#include "Tetrahedralize.h"

#include <gtest/gtest.h>

namespace
{
// Vertex masks of the six faces of the box [0,sx]x[0,sy]x[0,sz].
std::vector<unsigned char> boxFaceMasks(const ht::TetMesh& mesh, const Eigen::Vector3d& size)
{
  std::vector<unsigned char> masks(size_t(mesh.points.rows()), 0);
  for (Eigen::Index i = 0; i < mesh.points.rows(); ++i)
    for (int d = 0; d < 3; ++d)
    {
      if (std::abs(mesh.points(i, d) - size[d]) < 1e-12)
        masks[size_t(i)] |= 1u << (2 * d);     // front, left, top: the high side
      if (std::abs(mesh.points(i, d)) < 1e-12)
        masks[size_t(i)] |= 1u << (2 * d + 1); // back, right, bottom
    }
  return masks;
}

// A patch per vertex of a sphere-like mesh by the dominant coordinate of its position.
std::vector<unsigned char> dominantAxisMasks(const ht::TetMesh& mesh, const std::vector<int>& surfacePoint)
{
  std::vector<unsigned char> masks(size_t(mesh.points.rows()), 0);
  for (Eigen::Index i = 0; i < mesh.points.rows(); ++i)
  {
    if (surfacePoint[size_t(i)] < 0)
      continue;
    Eigen::Vector3d x = mesh.points.row(i);
    Eigen::Index axis;
    x.cwiseAbs().maxCoeff(&axis);
    masks[size_t(i)] = 1u << (2 * axis + (x[axis] > 0 ? 0 : 1));
  }
  return masks;
}

ht::TetMesh scaledCube(int n, const Eigen::Vector3d& size)
{
  ht::TetMesh mesh = ht::testing::unitCubeTets(n);
  for (int d = 0; d < 3; ++d)
    mesh.points.col(d) *= size[d];
  return mesh;
}
}

TEST(HarmonicForms, CubeCoordinatesAreExact)
{
  const Eigen::Vector3d size(1, 1, 1);
  const ht::TetMesh mesh = scaledCube(5, size);
  const auto masks = boxFaceMasks(mesh, size);
  ht::HarmonicForms forms;
  ht::Status ok = ht::solveHarmonicForms(mesh, masks, forms);
  ASSERT_TRUE(ok.ok) << ok.message;
  ht::CuboidMap map;
  ok = ht::integrateToCuboid(mesh, masks, forms, {}, map);
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_LT((map.u - mesh.points.col(0)).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((map.v - mesh.points.col(1)).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((map.w - mesh.points.col(2)).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_EQ(map.quality.inverted, 0);
  EXPECT_EQ(map.quality.flatImage, 0);
  EXPECT_NEAR(map.scales[0], map.scales[1], 1e-9);
  EXPECT_NEAR(map.scales[1], map.scales[2], 1e-9);
  EXPECT_NEAR(map.scales[0], 1.0, 1e-9); // c0 c1 c2 = Vol = 1
  EXPECT_LT(map.energy, 1e-12);
  EXPECT_NEAR(map.quality.minMips, 3.0, 1e-6);
  EXPECT_NEAR(map.quality.maxMips, 3.0, 1e-6);
}

TEST(HarmonicForms, BoxScalesAreItsSides)
{
  const Eigen::Vector3d size(2.0, 1.0, 0.5);
  const ht::TetMesh mesh = scaledCube(4, size);
  const auto masks = boxFaceMasks(mesh, size);
  ht::HarmonicForms forms;
  ASSERT_TRUE(ht::solveHarmonicForms(mesh, masks, forms).ok);
  ht::CuboidMap map;
  ASSERT_TRUE(ht::integrateToCuboid(mesh, masks, forms, {}, map).ok);
  for (int d = 0; d < 3; ++d)
    EXPECT_NEAR(map.scales[d], size[d], 1e-9);
  // The parameter mesh of a box is the box itself.
  EXPECT_LT((map.parameter - mesh.points).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT(map.patchError, 1e-9);
}

TEST(HarmonicForms, OneFormRouteEqualsDirectSolveOnBall)
{
  ht::TetrahedralizeResult ball;
  ASSERT_TRUE(ht::tetrahedralize(ht::testing::icosphere(3), {}, ball).ok);
  const auto masks = dominantAxisMasks(ball.mesh, ball.surfacePointOfVertex);
  ht::HarmonicForms forms;
  ht::Status ok = ht::solveHarmonicForms(ball.mesh, masks, forms);
  ASSERT_TRUE(ok.ok) << ok.message;
  const ht::SparseMatrix K =
    ht::cotangentStiffness(ball.mesh, ht::computeTetGeometry(ball.mesh));
  Eigen::VectorXd direct;
  ok = ht::solveHarmonicCoordinate(ball.mesh, K, masks, ht::Top, ht::Bottom, direct);
  ASSERT_TRUE(ok.ok) << ok.message;
  // The correction is not trivial: h alone is far from harmonic.
  EXPECT_GT((forms.h - direct).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LT((forms.w - direct).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT(forms.solveW.relativeResidual, 1e-10);
}

// w by conjugate gradients on a second thread beside hypre's u and v gives the same forms.
TEST(HarmonicForms, OverlappedWMatchesTheSequentialSolves)
{
  ht::TetrahedralizeResult ball;
  ASSERT_TRUE(ht::tetrahedralize(ht::testing::icosphere(3), {}, ball).ok);
  const auto masks = dominantAxisMasks(ball.mesh, ball.surfacePointOfVertex);
  ht::HarmonicFormsOptions sequential, overlapped;
  sequential.solve.hypreMinFreeVertices = overlapped.solve.hypreMinFreeVertices = 10;
  sequential.overlapW = false;
  overlapped.overlapW = true;
  ht::HarmonicForms a, b;
  ht::Status ok = ht::solveHarmonicForms(ball.mesh, masks, a, {}, sequential);
  ASSERT_TRUE(ok.ok) << ok.message;
  ok = ht::solveHarmonicForms(ball.mesh, masks, b, {}, overlapped);
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_FALSE(a.solveW.overlapped);
  if (!ht::linearSolverAvailable(ht::LinearSolver::Hypre))
    return; // no hypre: nothing runs beside
  EXPECT_TRUE(b.solveW.overlapped);
  EXPECT_STREQ(b.solveW.solver, "eigen-cg-jacobi");
  EXPECT_STREQ(b.solveU.solver, "hypre-boomeramg-pcg");
  EXPECT_GT(b.solveW.ownSeconds, 0.0);
  EXPECT_EQ(a.u, b.u); // u and v: the same hypre solves
  EXPECT_EQ(a.v, b.v);
  EXPECT_LT((a.w - b.w).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(b.solveW.relativeResidual, 1e-9);
}

TEST(HarmonicForms, ReportsMissingAndOverlappingPatches)
{
  const Eigen::Vector3d size(1, 1, 1);
  const ht::TetMesh mesh = scaledCube(2, size);
  auto masks = boxFaceMasks(mesh, size);
  for (auto& m : masks)
    m &= ~(1u << ht::Left);
  ht::HarmonicForms forms;
  ht::Status ok = ht::solveHarmonicForms(mesh, masks, forms);
  EXPECT_FALSE(ok.ok);
  EXPECT_NE(ok.message.find("left"), std::string::npos) << ok.message;

  masks = boxFaceMasks(mesh, size);
  masks[0] |= (1u << ht::Front) | (1u << ht::Back);
  ok = ht::solveHarmonicForms(mesh, masks, forms);
  EXPECT_FALSE(ok.ok);
  EXPECT_NE(ok.message.find("both"), std::string::npos) << ok.message;
}

TEST(FormScaling, ExcludesTheTrivialMinimizer)
{
  ht::FrameIntegrals integrals;
  integrals.volume = 8.0;
  integrals.norms << 3.0, 1.0, 0.5;
  integrals.crossNorms << 0.2, 0.7, 1.9;
  integrals.tripleProduct = 0.9;
  Eigen::Vector3d c;
  ASSERT_TRUE(ht::orthogonalityScales(integrals, c).ok);
  EXPECT_NEAR(c.prod(), integrals.volume, 1e-12 * integrals.volume);
  // A constrained minimum: moving along the constraint surface raises the energy.
  const double e = ht::orthogonalityEnergy(integrals, c);
  for (const Eigen::Vector3d step : { Eigen::Vector3d(1, -1, 0), Eigen::Vector3d(0, 1, -1),
         Eigen::Vector3d(1, 1, -2) })
    for (double t : { -1e-3, 1e-3 })
    {
      const Eigen::Vector3d moved = (c.array().log() + t * step.array()).exp();
      EXPECT_GT(ht::orthogonalityEnergy(integrals, moved), e);
    }
  EXPECT_GT(c.minCoeff(), 0.0);
}
