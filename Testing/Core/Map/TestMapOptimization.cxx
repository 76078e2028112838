// The foldover-free map optimization (MapOptimization.h): the energy's derivatives and
// its Hessian's eigensystem against finite differences, then constructed folds, twists
// and squeezed layers on a cube that the optimization clears with the fixed coordinates
// exact and the boundary one to one.
#include "BoundarySurface.h"
#include "MapOptimization.h"
#include "MapQuality.h"
#include "SystemsAmg.h"
#include "TestMeshes.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <iostream>
#include <limits>
#include <random>
#include <string>

namespace
{
using Matrix9 = Eigen::Matrix<double, 9, 9>;

Eigen::Matrix3d randomMatrix(std::mt19937& random, bool positive)
{
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (;;)
  {
    Eigen::Matrix3d J;
    for (int i = 0; i < 9; ++i)
      J.data()[i] = d(random);
    J += Eigen::Matrix3d::Identity() * (positive ? 1.0 : 0.0);
    if (!positive || J.determinant() > 0.05)
      return J;
  }
}

// The boundary triangles of a cube mesh with their patch (the one common mask bit).
void boundaryLabels(const ht::TetMesh& mesh, const std::vector<unsigned char>& masks,
  ht::Triangles& triangles, std::vector<int>& patches)
{
  triangles = ht::extractBoundary(mesh).surface.triangles;
  patches.assign(size_t(triangles.rows()), -1);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const unsigned common = masks[size_t(triangles(f, 0))] & masks[size_t(triangles(f, 1))] &
      masks[size_t(triangles(f, 2))];
    for (int p = 0; p < ht::PatchCount; ++p)
      if (common == (1u << p))
        patches[size_t(f)] = p;
  }
}

int offFace(const std::vector<unsigned char>& masks, const Eigen::Vector3d& scales, const ht::Points& x)
{
  int off = 0;
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (int k = 0; k < 3; ++k)
    {
      if (masks[size_t(i)] & (1u << (2 * k)))
        off += x(i, k) != scales[k];
      if (masks[size_t(i)] & (1u << (2 * k + 1)))
        off += x(i, k) != 0.0;
    }
  return off;
}

struct Cube
{
  ht::TetMesh mesh = ht::testing::unitCubeTets(6);
  std::vector<unsigned char> masks = ht::testing::cubeFaceMasks(mesh);
  Eigen::Vector3d scales{ 1.0, 1.2, 0.9 };
  ht::Triangles triangles;
  std::vector<int> patches;
  Cube() { boundaryLabels(mesh, masks, triangles, patches); }
  explicit Cube(int cells)
    : mesh(ht::testing::unitCubeTets(cells))
    , masks(ht::testing::cubeFaceMasks(mesh))
  {
    boundaryLabels(mesh, masks, triangles, patches);
  }
  ht::Points identity() const { return mesh.points * scales.asDiagonal(); }
};
}

TEST(MapEnergy, GradientAndHessianMatchFiniteDifferences)
{
  std::mt19937 random(7);
  for (int trial = 0; trial < 40; ++trial)
  {
    const bool barrier = trial % 2 == 0;
    const double eps = barrier ? 0.0 : 0.3;
    const Eigen::Matrix3d J = randomMatrix(random, barrier);
    Eigen::Matrix3d dF;
    Matrix9 H;
    const double f = ht::mapEnergyDensity(J, eps, 1.0, &dF, &H, false);
    ASSERT_TRUE(std::isfinite(f));
    const double h = 1e-6;
    for (int e = 0; e < 9; ++e)
    {
      Eigen::Matrix3d plus = J, minus = J;
      plus.data()[e] += h;
      minus.data()[e] -= h;
      Eigen::Matrix3d dPlus, dMinus;
      const double fPlus = ht::mapEnergyDensity(plus, eps, 1.0, &dPlus);
      const double fMinus = ht::mapEnergyDensity(minus, eps, 1.0, &dMinus);
      const double scale = 1 + std::abs(dF.data()[e]);
      EXPECT_NEAR((fPlus - fMinus) / (2 * h), dF.data()[e], 1e-5 * scale) << "trial " << trial;
      for (int g = 0; g < 9; ++g)
      {
        const double fd = (dPlus.data()[g] - dMinus.data()[g]) / (2 * h);
        EXPECT_NEAR(fd, H(g, e), 1e-4 * (1 + std::abs(H(g, e)))) << "trial " << trial << " entry " << g << "," << e;
      }
    }
    // Projected: positive semidefinite, and equal to the exact one where that already is.
    Matrix9 P;
    ht::mapEnergyDensity(J, eps, 1.0, nullptr, &P, true);
    const Eigen::SelfAdjointEigenSolver<Matrix9> exact(H), projected(P);
    EXPECT_GE(projected.eigenvalues().minCoeff(), -1e-9 * (1 + projected.eigenvalues().maxCoeff()));
    if (exact.eigenvalues().minCoeff() > 0)
      EXPECT_LT((P - H).norm(), 1e-9 * (1 + H.norm()));
  }
}

TEST(MapEnergy, BoundaryBarrierMatchesFiniteDifferences)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> d(-0.6, 0.6);
  for (int trial = 0; trial < 40; ++trial)
  {
    // Half the trials at eps = 0 (the barrier, J positive), half regularized (J of any sign).
    const double eps = trial % 2 ? 0.3 : 0.0;
    Eigen::Matrix2d J;
    do
      J << 1 + d(random), d(random), d(random), (trial % 4 == 1 ? -1 : 1) + d(random);
    while (eps == 0 && J.determinant() < 0.05);
    Eigen::Matrix2d dF;
    Eigen::Matrix4d H;
    ASSERT_TRUE(std::isfinite(ht::boundaryEnergyDensity(J, eps, 1.0, &dF, &H, false)));
    const double h = 1e-6;
    for (int e = 0; e < 4; ++e)
    {
      Eigen::Matrix2d plus = J, minus = J, dPlus, dMinus;
      plus.data()[e] += h;
      minus.data()[e] -= h;
      const double fd = (ht::boundaryEnergyDensity(plus, eps, 1.0, &dPlus) -
                          ht::boundaryEnergyDensity(minus, eps, 1.0, &dMinus)) / (2 * h);
      EXPECT_NEAR(fd, dF.data()[e], 1e-5 * (1 + std::abs(fd)));
      for (int g = 0; g < 4; ++g)
        EXPECT_NEAR((dPlus.data()[g] - dMinus.data()[g]) / (2 * h), H(g, e), 1e-4 * (1 + std::abs(H(g, e))));
    }
    Eigen::Matrix4d P;
    ht::boundaryEnergyDensity(J, eps, 1.0, nullptr, &P, true);
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(P).eigenvalues().minCoeff(), -1e-9 * (1 + P.norm()));
  }
  Eigen::Matrix2d folded;
  folded << 1, 0, 0, -0.1;
  EXPECT_TRUE(std::isinf(ht::boundaryEnergyDensity(folded, 0.0, 1.0)));
  EXPECT_TRUE(std::isfinite(ht::boundaryEnergyDensity(folded, 0.1, 1.0)));
  EXPECT_NEAR(ht::boundaryEnergyDensity(Eigen::Matrix2d::Identity(), 0.0, 1.0), 2.0, 1e-12);
}

TEST(MapEnergy, MinimalAtRotationsAndBarrierAtZeroVolume)
{
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::Matrix3d dF;
  EXPECT_NEAR(ht::mapEnergyDensity(R, 0.0, 1.0, &dF), 2.0, 1e-12);
  EXPECT_LT(dF.norm(), 1e-12);
  Eigen::Matrix3d flat = Eigen::Matrix3d::Identity();
  flat(2, 2) = 0;
  EXPECT_TRUE(std::isinf(ht::mapEnergyDensity(flat, 0.0, 1.0)));
  flat(2, 2) = -0.5;
  EXPECT_TRUE(std::isinf(ht::mapEnergyDensity(flat, 0.0, 1.0)));
  EXPECT_TRUE(std::isfinite(ht::mapEnergyDensity(flat, 0.1, 1.0)));
}

TEST(MapOptimization, KeepsTheIdentityOfAScaledCube)
{
  Cube c;
  c.scales = Eigen::Vector3d::Ones();
  ht::Points x = c.identity();
  ht::MapOptimizationReport report;
  ASSERT_TRUE(ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, x, report).ok);
  EXPECT_LT((x - c.identity()).cwiseAbs().maxCoeff(), 1e-9);
  // Tets and boundary triangles both at their minimum, 1 + lambda, the triangles weighted.
  EXPECT_NEAR(report.energyAfter, 2.0 * (1 + ht::MapOptimizationOptions().boundaryWeight), 1e-9);
}

namespace
{
// The cube's identity map tangled: 0 random folds of every interior vertex, 1 a layer
// squeezed by u = x^8, 2 the interior twisted about the z axis by up to 150 degrees.
ht::Points tangledCube(const Cube& c, int construction)
{
  ht::Points x = c.identity();
  if (construction == 0)
  {
    std::mt19937 random(3);
    std::uniform_real_distribution<double> d(-0.35, 0.35);
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      if (c.masks[size_t(i)] == 0)
        for (int k = 0; k < 3; ++k)
          x(i, k) += d(random) * c.scales[k];
  }
  else if (construction == 1)
    x.col(0) = c.mesh.points.col(0).array().pow(8.0).matrix() * c.scales[0];
  else
    for (Eigen::Index i = 0; i < x.rows(); ++i)
    {
      if (c.masks[size_t(i)] != 0)
        continue;
      const Eigen::Vector2d p(x(i, 0) - 0.5 * c.scales[0], x(i, 1) - 0.5 * c.scales[1]);
      const double angle = 2.6 * (1 - 2 * std::max(std::abs(p[0] / c.scales[0]), std::abs(p[1] / c.scales[1])));
      x(i, 0) = 0.5 * c.scales[0] + std::cos(angle) * p[0] - std::sin(angle) * p[1];
      x(i, 1) = 0.5 * c.scales[1] + std::sin(angle) * p[0] + std::cos(angle) * p[1];
    }
  return x;
}
}

TEST(MapOptimization, ClearsInteriorFoldsAndKeepsFixedCoordinatesExact)
{
  Cube c;
  ht::Points x = tangledCube(c, 0);
  const int before = ht::measureMapQuality(c.mesh, x).inverted;
  ASSERT_GT(before, 50);
  ht::MapOptimizationReport report;
  const ht::Status ok = ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, x, report);
  ASSERT_TRUE(ok.ok) << ok.message;
  const ht::MapQuality q = ht::measureMapQuality(c.mesh, x);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_EQ(q.flatImage, 0);
  EXPECT_EQ(report.nonPositiveAfter, 0);
  EXPECT_GE(report.iterationsToUntangle, 1);
  EXPECT_EQ(offFace(c.masks, c.scales, x), 0);
  // Back near the identity: distortion close to a similarity.
  EXPECT_LT(q.maxMips / 3.0, 1.5);
}

// A local solve (MapOptimizationOptions::held, the Bijectivity repair's local untangling):
// a fold in the middle of the cube, the vertices away from it held. The region between
// comes untangled; the held vertices do not move by a bit; the energy has only the tets
// that touch a free vertex.
TEST(MapOptimization, HeldVerticesStayAndTheRegionBetweenIsUntangled)
{
  Cube c;
  ht::Points x = c.identity();
  const Eigen::RowVector3d centre(0.5, 0.5, 0.5);
  std::vector<char> held(size_t(x.rows()), 1);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  int free = 0;
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    if ((c.mesh.points.row(i) - centre).norm() < 0.3)
    {
      held[size_t(i)] = 0;
      ++free;
      for (int k = 0; k < 3; ++k)
        x(i, k) += d(random) * c.scales[k];
    }
  ASSERT_GT(free, 5);
  ASSERT_GT(ht::measureMapQuality(c.mesh, x).inverted, 5);
  const ht::Points start = x;
  ht::MapOptimizationOptions options;
  options.held = held;
  ht::MapOptimizationReport report;
  const ht::Status ok = ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, x, report, options);
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_EQ(ht::measureMapQuality(c.mesh, x).inverted, 0);
  EXPECT_EQ(report.nonPositiveAfter, 0);
  EXPECT_EQ(report.freeVariables, 3 * free);
  EXPECT_LT(report.tets, c.mesh.tets.rows() / 2);
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    if (held[size_t(i)])
      for (int k = 0; k < 3; ++k)
        ASSERT_EQ(x(i, k), start(i, k)) << "held vertex " << i << " moved";
  // A held vertex count that does not match the mesh is refused.
  options.held.pop_back();
  EXPECT_FALSE(ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, x, report, options).ok);
}

// A tet pressed nearly flat (det J 1e-10, every tet positive: what an untangling that ends
// with stuck tets leaves after the flips). The barrier lifts a det by about half of itself
// a Newton step, so the whole map would take dozens of steps; the region around it is
// optimized alone first (pressedDeterminant), and the whole map then takes a few.
TEST(MapOptimization, APressedTetIsLiftedInItsRegionFirst)
{
  Cube c(10); // the region of 3 rings is then a small part of the cube
  ht::Points x = c.identity();
  // The interior vertex nearest the centre, moved to just above the face of one of its
  // tets opposite it (the star of a vertex of this grid is convex).
  Eigen::Index v = -1;
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    if (c.masks[size_t(i)] == 0 &&
      (v < 0 || (c.mesh.points.row(i) - Eigen::RowVector3d(0.5, 0.5, 0.5)).norm() <
          (c.mesh.points.row(v) - Eigen::RowVector3d(0.5, 0.5, 0.5)).norm()))
      v = i;
  ASSERT_GE(v, 0);
  Eigen::Index tet = -1;
  for (Eigen::Index t = 0; t < c.mesh.tets.rows() && tet < 0; ++t)
    for (int l = 0; l < 4; ++l)
      if (c.mesh.tets(t, l) == v)
        tet = t;
  ASSERT_GE(tet, 0);
  Eigen::RowVector3d centroid = Eigen::RowVector3d::Zero();
  for (int l = 0; l < 4; ++l)
    if (c.mesh.tets(tet, l) != v)
      centroid += x.row(c.mesh.tets(tet, l)) / 3.0;
  x.row(v) = centroid + 1e-10 * (x.row(v) - centroid);
  const ht::MapQuality start = ht::measureMapQuality(c.mesh, x);
  ASSERT_EQ(start.inverted, 0);
  ht::MapOptimizationReport lifted, whole;
  ht::Points y = x;
  ASSERT_TRUE(ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, x, lifted).ok);
  ht::MapOptimizationOptions off;
  off.pressedDeterminant = 0;
  ASSERT_TRUE(ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, y, whole, off).ok);
  EXPECT_LT(lifted.minJacobianBefore, 1e-8);
  EXPECT_GE(lifted.pressedTets, 1);
  EXPECT_GT(lifted.pressedRegionTets, lifted.pressedTets);
  EXPECT_LT(lifted.pressedRegionTets, c.mesh.tets.rows());
  EXPECT_GT(lifted.pressedIterations, 0);
  EXPECT_EQ(whole.pressedTets, 0);
  // Fewer steps of the whole map, the same optimum.
  EXPECT_LT(lifted.iterations - lifted.pressedIterations, whole.iterations / 2)
    << lifted.iterations << " steps with " << lifted.pressedIterations << " in the region, " << whole.iterations
    << " without";
  EXPECT_NEAR(lifted.energyAfter, whole.energyAfter, 1e-4 * whole.energyAfter);
  EXPECT_GT(lifted.minJacobianAfter, 0.1);
  EXPECT_EQ(ht::measureMapQuality(c.mesh, x).inverted, 0);
  EXPECT_EQ(offFace(c.masks, c.scales, x), 0);
}

// The caller's check where the untangling stalls (MapOptimizationOptions::stuckCheck, the
// Bijectivity repair's flips tried on a copy): the bumped cube's fold has no positions,
// so the untangling makes no progress and ends after stallIterations such steps. A check
// that says no changes nothing but is asked at those steps; one that says yes ends the
// untangling at the first of them.
TEST(MapOptimization, AStuckCheckEndsTheUntanglingWhereItStalls)
{
  const ht::testing::BumpedCube bumped;
  ht::Triangles triangles;
  std::vector<int> patches;
  boundaryLabels(bumped.mesh, bumped.masks, triangles, patches);
  ht::MapOptimizationOptions options;
  options.polishTangled = false; // the run ends with the untangling
  const auto optimize = [&](ht::Points& x, ht::MapOptimizationReport& report, const ht::MapOptimizationOptions& o) {
    x = bumped.parameter;
    const ht::Status ok = ht::optimizeMap(bumped.mesh, bumped.masks, bumped.scales, triangles, patches, x, report, o);
    ASSERT_TRUE(ok.ok) << ok.message;
  };
  ht::Points plain, declined, stopped;
  ht::MapOptimizationReport plainReport, declinedReport, stoppedReport;
  optimize(plain, plainReport, options);
  ASSERT_GE(plainReport.nonPositiveAfter, 1);
  EXPECT_EQ(plainReport.stuckChecks, 0);
  int asked = 0;
  options.stuckCheck = [&](const ht::Points& y) {
    ++asked;
    EXPECT_EQ(y.rows(), bumped.mesh.points.rows());
    EXPECT_EQ(offFace(bumped.masks, bumped.scales, y), 0);
    return false;
  };
  optimize(declined, declinedReport, options);
  EXPECT_GE(asked, 1);
  EXPECT_EQ(declinedReport.stuckChecks, asked);
  EXPECT_FALSE(declinedReport.endedByStuckCheck);
  EXPECT_EQ(declinedReport.iterations, plainReport.iterations);
  EXPECT_TRUE(declined == plain);
  int askedFirst = 0;
  options.stuckCheck = [&](const ht::Points&) {
    ++askedFirst;
    return true;
  };
  optimize(stopped, stoppedReport, options);
  EXPECT_EQ(askedFirst, 1);
  EXPECT_TRUE(stoppedReport.endedByStuckCheck);
  EXPECT_LT(stoppedReport.iterations, plainReport.iterations);
  EXPECT_GE(stoppedReport.nonPositiveAfter, 1);
  EXPECT_LE(stoppedReport.nonPositiveAfter, stoppedReport.nonPositiveBefore);
  EXPECT_EQ(offFace(bumped.masks, bumped.scales, stopped), 0);
  std::cout << "untangling: " << plainReport.iterations << " steps to its stall, " << asked
            << " without progress; ended by the check after " << stoppedReport.iterations << "\n";
}

TEST(MapOptimization, StopsAtItsTimeLimitWithItsPromisesKept)
{
  Cube c;
  ht::Points tangled = c.identity();
  std::mt19937 random(3);
  std::uniform_real_distribution<double> d(-0.35, 0.35);
  for (Eigen::Index i = 0; i < tangled.rows(); ++i)
    if (c.masks[size_t(i)] == 0)
      for (int k = 0; k < 3; ++k)
        tangled(i, k) += d(random) * c.scales[k];
  const int before = ht::measureMapQuality(c.mesh, tangled).inverted;
  ASSERT_GT(before, 50);
  // A limit already spent: no Newton step starts, the map comes back as it went in.
  ht::MapOptimizationOptions options;
  options.timeLimitSeconds = 1e-12;
  ht::Points x = tangled;
  ht::MapOptimizationReport report;
  ht::Status ok = ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, x, report, options);
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_TRUE(report.timedOut);
  EXPECT_EQ(report.iterations, 0);
  EXPECT_LE(report.nonPositiveAfter, report.nonPositiveBefore);
  EXPECT_EQ(offFace(c.masks, c.scales, x), 0);
  EXPECT_EQ(ht::measureMapQuality(c.mesh, x).inverted, before);
  // A limit never reached changes nothing: the same steps, the same map, to the bit.
  options.timeLimitSeconds = 1e9;
  ht::Points limited = tangled, unlimited = tangled;
  ht::MapOptimizationReport limitedReport, unlimitedReport;
  ASSERT_TRUE(ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, limited, limitedReport, options).ok);
  ASSERT_TRUE(ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, unlimited, unlimitedReport).ok);
  EXPECT_FALSE(limitedReport.timedOut);
  EXPECT_EQ(limitedReport.iterations, unlimitedReport.iterations);
  EXPECT_TRUE(limited == unlimited);
  EXPECT_EQ(limitedReport.nonPositiveAfter, 0);
}

TEST(MapOptimization, UnsqueezesALayerAndSlidesTheBoundary)
{
  // u = x^8: the layer near x = 0 is squeezed (det J down to about 1e-5), the face
  // positions of the side patches with it. The optimization lets the boundary slide.
  Cube c;
  ht::Points x = tangledCube(c, 1);
  ht::MapOptimizationReport report;
  const ht::Status ok = ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, x, report);
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_LT(report.minJacobianBefore, 1e-4);
  EXPECT_GT(report.minJacobianAfter, 0.5);
  EXPECT_LT(report.energyAfter, report.energyBefore);
  EXPECT_EQ(offFace(c.masks, c.scales, x), 0);
  EXPECT_EQ(ht::measureMapQuality(c.mesh, x).inverted, 0);
  EXPECT_LT((x - c.identity()).cwiseAbs().maxCoeff(), 1e-3);
}

// The least det J2 of the boundary triangles in their faces, against the source triangle
// (its patch scaled to the face's area); like the optimizer's, up to the patch scale.
double leastFaceArea(const Cube& c, const ht::Points& x)
{
  double least = std::numeric_limits<double>::infinity();
  for (Eigen::Index f = 0; f < c.triangles.rows(); ++f)
  {
    const int axis = c.patches[size_t(f)] / 2;
    const bool positive = c.patches[size_t(f)] % 2 == 0;
    const int a = positive ? (axis + 1) % 3 : (axis + 2) % 3, b = positive ? (axis + 2) % 3 : (axis + 1) % 3;
    const auto area = [&](const ht::Points& y) {
      const Eigen::RowVector3d p = y.row(c.triangles(f, 0)), q = y.row(c.triangles(f, 1)), r = y.row(c.triangles(f, 2));
      return (q[a] - p[a]) * (r[b] - p[b]) - (q[b] - p[b]) * (r[a] - p[a]);
    };
    least = std::min(least, area(x) / area(c.identity()));
  }
  return least;
}

// u = x^8 on the whole cube, the boundary with it: the side patches' triangles have areas
// down to about 1e-7 of their own, as a convex-combination embedding leaves them.
ht::Points squeezedCube(const Cube& c)
{
  ht::Points x = c.identity();
  x.col(0) = c.mesh.points.col(0).array().pow(8.0).matrix() * c.scales[0];
  return x;
}

TEST(MapOptimization, SurfaceOnlyOptimizesTheBoundaryAloneAndKeepsItOneToOne)
{
  Cube c;
  const ht::Points x = squeezedCube(c);
  ASSERT_LT(leastFaceArea(c, x), 1e-5);
  ht::MapOptimizationOptions options;
  options.surfaceOnly = true;
  ht::Points y = x;
  ht::MapOptimizationReport report;
  const ht::Status ok = ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, y, report, options);
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_GT(report.iterations, 0);
  EXPECT_LT(report.energyAfter, report.energyBefore);
  EXPECT_EQ(report.tets, 0);
  // The interior where it was, to the bit; the boundary one to one, unsqueezed, fixed
  // coordinates exact.
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    if (c.masks[size_t(i)] == 0)
      EXPECT_TRUE(y.row(i) == x.row(i)) << "interior vertex " << i << " moved";
  EXPECT_GT(leastFaceArea(c, y), 0.3);
  EXPECT_EQ(offFace(c.masks, c.scales, y), 0);
  // The boundary's optimum is the identity's boundary (each face a similarity of itself).
  double largest = 0;
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    if (c.masks[size_t(i)] != 0)
      largest = std::max(largest, (y.row(i) - c.identity().row(i)).cwiseAbs().maxCoeff());
  EXPECT_LT(largest, 1e-4);
}

TEST(MapOptimization, UntwistsTheInteriorAboutAnAxis)
{
  // The interior turned by up to 150 degrees about the z axis, the boundary held: a
  // twist no single-vertex move undoes.
  Cube c;
  c.scales = Eigen::Vector3d::Ones();
  ht::Points x = c.identity();
  for (Eigen::Index i = 0; i < x.rows(); ++i)
  {
    if (c.masks[size_t(i)] != 0)
      continue;
    const Eigen::Vector2d p(x(i, 0) - 0.5, x(i, 1) - 0.5);
    const double r = p.norm(), angle = 2.6 * (1 - 2 * std::max(std::abs(p[0]), std::abs(p[1])));
    x(i, 0) = 0.5 + std::cos(angle) * p[0] - std::sin(angle) * p[1];
    x(i, 1) = 0.5 + std::sin(angle) * p[0] + std::cos(angle) * p[1];
    (void)r;
  }
  ASSERT_GT(ht::measureMapQuality(c.mesh, x).inverted, 20);
  ht::MapOptimizationReport report;
  ASSERT_TRUE(ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, x, report).ok);
  EXPECT_EQ(ht::measureMapQuality(c.mesh, x).inverted, 0);
  EXPECT_EQ(report.nonPositiveAfter, 0);
}

// The Newton systems preconditioned by an AMG hierarchy (NewtonSolver::Amg) instead of a
// factorization: the folds, the twist and the squeezed layer above come out one to one
// the same, with no factorization at all, to the same optimum.
TEST(MapOptimization, TheAmgPreconditionerReachesTheFactorizationsOptimum)
{
  if (std::string why; !ht::SystemsAmg::available(&why))
    GTEST_SKIP() << "hypre is not available: " << why;
  const char* names[] = { "random folds", "squeezed layer", "twist" };
  for (int construction = 0; construction < 3; ++construction)
  {
    SCOPED_TRACE(names[construction]);
    Cube c;
    const ht::Points start = tangledCube(c, construction);
    ht::MapOptimizationReport direct, amg;
    ht::Points xDirect = start, xAmg = start;
    ht::MapOptimizationOptions options;
    options.newtonSolver = ht::MapOptimizationOptions::NewtonSolver::Direct;
    ASSERT_TRUE(ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, xDirect, direct, options).ok);
    options.newtonSolver = ht::MapOptimizationOptions::NewtonSolver::Amg;
    const ht::Status ok = ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, xAmg, amg, options);
    ASSERT_TRUE(ok.ok) << ok.message;
    EXPECT_GT(direct.factorizations, 0);
    EXPECT_EQ(direct.amgSetups, 0);
    EXPECT_GT(amg.amgSetups, 0);
    // Only a system that not even a fresh hierarchy solves is factored.
    EXPECT_EQ(amg.factorizations, amg.amgUnconverged);
    if (construction > 0)
      EXPECT_EQ(amg.amgUnconverged, 0);
    // Fewer setups than steps: a hierarchy serves later systems too.
    EXPECT_LT(amg.amgSetups, amg.iterations);
    const ht::MapQuality q = ht::measureMapQuality(c.mesh, xAmg);
    EXPECT_EQ(q.inverted, 0);
    EXPECT_EQ(q.flatImage, 0);
    EXPECT_EQ(amg.nonPositiveAfter, 0);
    EXPECT_EQ(offFace(c.masks, c.scales, xAmg), 0);
    EXPECT_NEAR(amg.energyAfter, direct.energyAfter, 1e-3 * direct.energyAfter);
    EXPECT_LT((xAmg - xDirect).cwiseAbs().maxCoeff(), 1e-2);
  }
  // Automatic decides by the factorization's predicted flops: above the threshold the
  // hierarchy, below it the factorization, each as when asked for by name.
  Cube c;
  const ht::Points start = tangledCube(c, 2);
  ht::MapOptimizationOptions automatic;
  automatic.amgMinUnknowns = 0;
  for (const double threshold : { 0.0, 1e30 })
  {
    automatic.amgMinFactorFlops = threshold;
    ht::Points x = start;
    ht::MapOptimizationReport report;
    ASSERT_TRUE(ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, x, report, automatic).ok);
    EXPECT_EQ(ht::measureMapQuality(c.mesh, x).inverted, 0);
    if (threshold == 0.0)
    {
      EXPECT_GT(report.amgSetups, 0);
      EXPECT_EQ(report.factorizations, report.amgUnconverged);
    }
    else
    {
      EXPECT_EQ(report.amgSetups, 0);
      EXPECT_GT(report.factorizations, 0);
    }
  }
}

// One V-cycle is a fixed symmetric positive definite preconditioner: CG with it solves a
// coupled 3-coordinate system (a vector Laplacian plus a coupling between coordinates,
// like the Newton systems) in far fewer iterations than unknowns, and also a later system
// of the same pattern that it was not set up on.
TEST(SystemsAmg, PreconditionsCoupledCoordinateSystems)
{
  if (std::string why; !ht::SystemsAmg::available(&why))
    GTEST_SKIP() << "hypre is not available: " << why;
  Cube c(12);
  const Eigen::Index n = c.mesh.points.rows();
  std::vector<Eigen::Triplet<double>> entries;
  const auto add = [&](Eigen::Index i, Eigen::Index j, double v) {
    if (i >= j)
      entries.emplace_back(int(i), int(j), v);
  };
  for (Eigen::Index t = 0; t < c.mesh.tets.rows(); ++t)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
      {
        const Eigen::Index i = c.mesh.tets(t, a), j = c.mesh.tets(t, b);
        const double l = a == b ? 3.0 : -1.0;
        for (int k = 0; k < 3; ++k)
          for (int m = 0; m < 3; ++m)
            add(3 * i + k, 3 * j + m, l * (k == m ? 1.0 : 0.3));
      }
  std::vector<int> function(size_t(3 * n));
  for (Eigen::Index q = 0; q < 3 * n; ++q)
    function[size_t(q)] = int(q % 3);
  Eigen::SparseMatrix<double> lower(3 * n, 3 * n);
  lower.setFromTriplets(entries.begin(), entries.end());
  const double shift = 1e-3;
  ht::SystemsAmg amg;
  ASSERT_TRUE(amg.setup(lower, shift, function).ok);
  ASSERT_TRUE(amg.ready());
  const auto solve = [&](const Eigen::SparseMatrix<double>& L, int& iterations) {
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(3 * n, -1.0, 2.0);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(3 * n), r = b, z;
    amg.apply(r, z);
    Eigen::VectorXd p = z;
    double rz = r.dot(z);
    for (iterations = 0; iterations < 3 * n && r.norm() > 1e-8 * b.norm(); ++iterations)
    {
      const Eigen::VectorXd q = L.selfadjointView<Eigen::Lower>() * p + shift * p;
      const double a = rz / p.dot(q);
      x += a * p;
      r -= a * q;
      amg.apply(r, z);
      const double next = r.dot(z);
      p = z + (next / rz) * p;
      rz = next;
    }
    return (L.selfadjointView<Eigen::Lower>() * x + shift * x - b).norm() / b.norm();
  };
  int iterations = 0;
  EXPECT_LT(solve(lower, iterations), 1e-8);
  EXPECT_LT(iterations, 40) << "of " << 3 * n << " unknowns";
  // A later system: the same pattern, its values changed by up to 30 %.
  Eigen::SparseMatrix<double> later = lower;
  std::mt19937 random(5);
  std::uniform_real_distribution<double> d(0.85, 1.15);
  for (int k = 0; k < later.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(later, k); it; ++it)
      if (it.row() == it.col())
        it.valueRef() *= 1.3;
      else
        it.valueRef() *= d(random);
  int laterIterations = 0;
  EXPECT_LT(solve(later, laterIterations), 1e-8);
  EXPECT_LT(laterIterations, 80);
  // The rows handed to hypre in runs of a few thousand entries (some 40 runs, a row's lower
  // entries from many earlier columns each): the same matrix, so the same V-cycle to the
  // bit. A row that went to the wrong run or lost an entry changes it.
  {
    const Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(3 * n, 2.0, -1.0);
    Eigen::VectorXd once, inRuns;
    ASSERT_TRUE(amg.setup(lower, shift, function).ok);
    amg.apply(r, once);
    ht::SystemsAmg chunked;
    ASSERT_TRUE(chunked.setup(lower, shift, function, 5000).ok);
    chunked.apply(r, inRuns);
    ASSERT_EQ(once.size(), inRuns.size());
    EXPECT_TRUE((once.array() == inRuns.array()).all()) << "largest difference "
                                                       << (once - inRuns).cwiseAbs().maxCoeff();
    // And a matrix that differs in one entry gives another cycle: the comparison can fail.
    Eigen::SparseMatrix<double> changed = lower;
    changed.coeffRef(3 * n - 1, 3 * n - 4) += 0.5;
    ASSERT_TRUE(chunked.setup(changed, shift, function, 5000).ok);
    chunked.apply(r, inRuns);
    EXPECT_FALSE((once.array() == inRuns.array()).all());
  }
  // Mismatched sizes and coordinates are refused; the hierarchy is then not ready.
  EXPECT_FALSE(amg.setup(lower, shift, std::vector<int>(3)).ok);
  std::vector<int> bad = function;
  bad[0] = 3;
  EXPECT_FALSE(amg.setup(lower, shift, bad).ok);
}

TEST(MapOptimization, RejectsAFoldedBoundaryAndBadSizes)
{
  Cube c;
  ht::Points x = c.identity();
  const Eigen::Index front = ht::testing::vertexAt(c.mesh, 1.0, 0.5, 0.5);
  ASSERT_GE(front, 0);
  x(front, 1) += 0.4; // across its neighbours in the front face
  const ht::Points input = x;
  ht::MapOptimizationReport report;
  ht::Status ok = ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, x, report);
  EXPECT_FALSE(ok.ok);
  EXPECT_NE(ok.message.find("one to one"), std::string::npos) << ok.message;
  EXPECT_TRUE((x.array() == input.array()).all());
  ht::Points shorter = x.topRows(x.rows() - 1);
  EXPECT_FALSE(ht::optimizeMap(c.mesh, c.masks, c.scales, c.triangles, c.patches, shorter, report).ok);
}
