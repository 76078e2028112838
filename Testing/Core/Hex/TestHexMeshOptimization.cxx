// The hex grid with its padding layer (HexGrid.h) and the hex mesh's untangling and
// optimization (HexMeshOptimization.h): a cube's grid perturbed, a ball's grid through a
// radial map, and a deliberately tangled small grid, each cleared with the fixed points
// exact.
#include "HexGrid.h"
#include "HexMeshOptimization.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

namespace
{
Eigen::Matrix<double, 8, 3> corners(const ht::Points& x, const ht::Hexes& hexes, Eigen::Index h)
{
  Eigen::Matrix<double, 8, 3> c;
  for (int l = 0; l < 8; ++l)
    c.row(l) = x.row(hexes(h, l));
  return c;
}

// The number of hexes with at least `faces` faces whose four points are on the surface.
int hexesWithSurfaceFaces(const ht::HexGrid& grid, int faces)
{
  static const int quads[6][4] = { { 0, 1, 2, 3 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 },
    { 3, 0, 4, 7 } };
  int count = 0;
  for (Eigen::Index h = 0; h < grid.hexes.rows(); ++h)
  {
    int onSurface = 0;
    for (const auto& q : quads)
    {
      bool all = true;
      for (int l : q)
        all = all && grid.onSurface[size_t(grid.hexes(h, l))];
      onSurface += all;
    }
    count += onSurface >= faces;
  }
  return count;
}

// The grid of [-1, 1]^3 through x -> x |x|_inf / |x|_2: the cube's surface onto the unit
// sphere.
ht::Points radialBall(const ht::HexGrid& grid)
{
  ht::Points x(grid.parameter.rows(), 3);
  for (Eigen::Index v = 0; v < x.rows(); ++v)
  {
    const Eigen::RowVector3d c = 2 * grid.parameter.row(v).array() - 1;
    x.row(v) = c.norm() > 0 ? Eigen::RowVector3d(c * c.cwiseAbs().maxCoeff() / c.norm()) : c;
  }
  return x;
}

double maxFixedMotion(const ht::Points& before, const ht::Points& after, const std::vector<unsigned char>& fixed)
{
  double motion = 0;
  for (Eigen::Index v = 0; v < before.rows(); ++v)
    if (fixed[size_t(v)])
      motion = std::max(motion, (before.row(v) - after.row(v)).cwiseAbs().maxCoeff());
  return motion;
}
}

TEST(HexGrid, ScaledJacobianOfACubeIsOneAndOfItsMirrorMinusOne)
{
  const ht::HexGrid grid = ht::hexGrid({ 2, 2, 2 }, false);
  Eigen::Matrix<double, 8, 3> c = corners(grid.parameter, grid.hexes, 0);
  EXPECT_NEAR(ht::hexScaledJacobian(c), 1.0, 1e-12);
  c.col(2) *= -1;
  EXPECT_NEAR(ht::hexScaledJacobian(c), -1.0, 1e-12);
  // A sheared box: the corners' edges at 45 degrees give sqrt(1/2).
  c = corners(grid.parameter, grid.hexes, 0);
  c.col(0) += c.col(2);
  EXPECT_NEAR(ht::hexScaledJacobian(c), std::sqrt(0.5), 1e-12);
}

TEST(HexGrid, UnpaddedGridIsTheRegularGrid)
{
  const ht::HexGrid grid = ht::hexGrid({ 5, 4, 3 }, false);
  ASSERT_EQ(grid.parameter.rows(), 60);
  ASSERT_EQ(grid.hexes.rows(), 24);
  EXPECT_NEAR(grid.parameter(59, 0), 1.0, 1e-15);
  EXPECT_NEAR(grid.parameter(1, 0), 0.25, 1e-15);
  const ht::HexMeshQuality q = ht::hexMeshQuality(grid.parameter, grid.hexes);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_NEAR(q.minimum, 1.0, 1e-12);
  // 4 by 3 by 2 cells: all but the 2 by 1 by 2 in the middle of u and v have two or more
  // faces on the surface.
  EXPECT_EQ(hexesWithSurfaceFaces(grid, 1), 24);
  EXPECT_EQ(hexesWithSurfaceFaces(grid, 2), 20);
}

TEST(HexGrid, PaddedGridHasNoHexWithTwoSurfaceFaces)
{
  const int n = 6;
  const ht::HexGrid grid = ht::hexGrid({ n, n, n }, true);
  const int boundary = n * n * n - (n - 2) * (n - 2) * (n - 2);
  ASSERT_EQ(grid.parameter.rows(), n * n * n + boundary);
  ASSERT_EQ(grid.hexes.rows(), (n - 1) * (n - 1) * (n - 1) + 6 * (n - 1) * (n - 1));
  const ht::HexMeshQuality q = ht::hexMeshQuality(grid.parameter, grid.hexes);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_GT(q.minimum, 0.3);
  EXPECT_EQ(hexesWithSurfaceFaces(grid, 2), 0);
  EXPECT_EQ(hexesWithSurfaceFaces(grid, 1), 6 * (n - 1) * (n - 1));
  int surface = 0;
  for (Eigen::Index v = 0; v < grid.parameter.rows(); ++v)
  {
    const Eigen::RowVector3d p = grid.parameter.row(v);
    const bool onCube = (p.array() == 0.0).any() || (p.array() == 1.0).any();
    EXPECT_EQ(bool(grid.onSurface[size_t(v)]), onCube) << v;
    surface += onCube;
    EXPECT_TRUE((p.array() >= 0).all() && (p.array() <= 1).all());
  }
  EXPECT_EQ(surface, boundary);
  // Every face is shared by two hexes or lies on the surface: a closed, conforming mesh.
  std::map<std::set<int>, int> faces;
  static const int quads[6][4] = { { 0, 1, 2, 3 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 },
    { 3, 0, 4, 7 } };
  for (Eigen::Index h = 0; h < grid.hexes.rows(); ++h)
    for (const auto& quad : quads)
      ++faces[{ grid.hexes(h, quad[0]), grid.hexes(h, quad[1]), grid.hexes(h, quad[2]), grid.hexes(h, quad[3]) }];
  int single = 0;
  for (const auto& face : faces)
  {
    ASSERT_LE(face.second, 2);
    single += face.second == 1;
  }
  EXPECT_EQ(single, 6 * (n - 1) * (n - 1));
}

TEST(HexMeshOptimization, PerturbedCubeGridReturnsToTheRegularGrid)
{
  const ht::HexGrid grid = ht::hexGrid({ 6, 6, 6 }, false);
  ht::Points x = grid.parameter;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> d(-0.05, 0.05);
  for (Eigen::Index v = 0; v < x.rows(); ++v)
    if (!grid.onSurface[size_t(v)])
      for (int k = 0; k < 3; ++k)
        x(v, k) += d(random);
  const ht::Points start = x;
  ht::HexOptimizationReport report;
  ASSERT_TRUE(ht::optimizeHexMesh(grid.hexes, grid.parameter, grid.onSurface, x, report).ok);
  EXPECT_EQ(report.before.inverted, 0);
  EXPECT_LT(report.before.minimum, 0.9);
  EXPECT_EQ(report.after.inverted, 0);
  EXPECT_GT(report.after.minimum, 0.999);
  EXPECT_LT((x - grid.parameter).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_EQ(maxFixedMotion(start, x, grid.onSurface), 0.0);
  EXPECT_LT(report.energyAfter, report.energyBefore);
}

TEST(HexMeshOptimization, BallThroughARadialMapImproves)
{
  // The padded grid through the radial map: its layer's hexes at the cube's corners and
  // edges squeezed and bent.
  const ht::HexGrid grid = ht::hexGrid({ 8, 8, 8 }, true);
  ht::Points x = radialBall(grid);
  const ht::Points start = x;
  ht::HexOptimizationReport report;
  ASSERT_TRUE(ht::optimizeHexMesh(grid.hexes, grid.parameter, grid.onSurface, x, report).ok);
  std::cout << "ball 8^3 padded: inverted " << report.before.inverted << " -> " << report.after.inverted
            << ", min scaled Jacobian " << report.before.minimum << " -> " << report.after.minimum << " in "
            << report.iterations << " steps\n";
  EXPECT_EQ(report.after.inverted, 0);
  EXPECT_GT(report.after.minimum, report.before.minimum);
  EXPECT_EQ(maxFixedMotion(start, x, grid.onSurface), 0.0);
  for (Eigen::Index v = 0; v < x.rows(); ++v)
    if (grid.onSurface[size_t(v)])
      EXPECT_NEAR(x.row(v).norm(), 1.0, 1e-12);
}

TEST(HexMeshOptimization, BallSurfacePointsSlideOnTheSphere)
{
  // The padded grid through the radial map, its surface points sliding on the sphere (the
  // projection x / |x|): they stay on it, and with the freedom the energy ends lower than
  // with them fixed.
  const ht::HexGrid grid = ht::hexGrid({ 8, 8, 8 }, true);
  ht::Points x = radialBall(grid);
  ht::Points fixedResult = x;
  ht::HexOptimizationReport fixedReport, slidingReport;
  ASSERT_TRUE(ht::optimizeHexMesh(grid.hexes, grid.parameter, grid.onSurface, fixedResult, fixedReport).ok);
  ht::HexSurface sphere;
  sphere.sliding = grid.onSurface;
  int projections = 0;
  sphere.project = [&projections](Eigen::Vector3d& p, Eigen::Vector3d& normal) {
    p.normalize();
    normal = p;
    ++projections;
  };
  const std::vector<unsigned char> none(grid.onSurface.size(), 0);
  ht::Points sliding = x;
  ASSERT_TRUE(
    ht::optimizeHexMesh(grid.hexes, grid.parameter, none, sliding, slidingReport, {}, {}, &sphere).ok);
  std::cout << "ball 8^3 padded: min scaled Jacobian " << slidingReport.before.minimum << ", surface fixed "
            << fixedReport.after.minimum << ", sliding " << slidingReport.after.minimum << "; energy " << fixedReport.energyAfter << " fixed, "
            << slidingReport.energyAfter << " sliding\n";
  EXPECT_GT(projections, 0);
  EXPECT_EQ(slidingReport.surfaceHeldSteps, 0); // a sphere's closest point has no kinks
  EXPECT_EQ(slidingReport.after.inverted, 0);
  EXPECT_GT(slidingReport.after.minimum, 0.3);
  EXPECT_LT(slidingReport.energyAfter, fixedReport.energyAfter);
  double moved = 0;
  for (Eigen::Index v = 0; v < x.rows(); ++v)
    if (grid.onSurface[size_t(v)])
    {
      EXPECT_NEAR(sliding.row(v).norm(), 1.0, 1e-12);
      moved = std::max(moved, (sliding.row(v) - x.row(v)).norm());
    }
  EXPECT_GT(moved, 1e-3); // they did slide
}

TEST(HexMeshOptimization, TangledSmallGridIsUntangled)
{
  // A 5^3 grid whose interior points are pushed across their neighbours: each of three
  // interior points moved two cells, which inverts the hexes around it.
  const ht::HexGrid grid = ht::hexGrid({ 5, 5, 5 }, false);
  ht::Points x = grid.parameter;
  const auto id = [](int i, int j, int k) { return i + 5 * (j + 5 * k); };
  x.row(id(1, 1, 1)) += Eigen::RowVector3d(0.5, 0.45, 0.4);
  x.row(id(3, 2, 2)) -= Eigen::RowVector3d(0.5, 0.0, 0.1);
  x.row(id(2, 3, 1)) += Eigen::RowVector3d(0.0, -0.5, 0.5);
  const ht::Points start = x;
  const ht::HexMeshQuality tangled = ht::hexMeshQuality(x, grid.hexes);
  ASSERT_GT(tangled.inverted, 6);
  ht::HexOptimizationReport report;
  ASSERT_TRUE(ht::optimizeHexMesh(grid.hexes, grid.parameter, grid.onSurface, x, report).ok);
  EXPECT_EQ(report.before.inverted, tangled.inverted);
  EXPECT_GT(report.nonPositiveBefore, 0);
  EXPECT_GT(report.iterationsToUntangle, 0);
  EXPECT_EQ(report.after.inverted, 0);
  EXPECT_EQ(report.nonPositiveAfter, 0);
  EXPECT_FALSE(report.restored);
  EXPECT_GT(report.after.minimum, 0.9); // the regular grid is the energy's minimum
  EXPECT_EQ(maxFixedMotion(start, x, grid.onSurface), 0.0);
}

TEST(HexMeshOptimization, BadInputFailsWithAMessage)
{
  const ht::HexGrid grid = ht::hexGrid({ 3, 3, 3 }, false);
  ht::Points x = grid.parameter;
  ht::HexOptimizationReport report;
  std::vector<unsigned char> shortFixed(grid.onSurface.begin(), grid.onSurface.end() - 1);
  ht::Status s = ht::optimizeHexMesh(grid.hexes, grid.parameter, shortFixed, x, report);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.message.find("size"), std::string::npos);
  ht::Hexes bad = grid.hexes;
  bad(0, 3) = int(x.rows());
  EXPECT_FALSE(ht::optimizeHexMesh(bad, grid.parameter, grid.onSurface, x, report).ok);
  ht::Points mirrored = grid.parameter;
  mirrored.col(0) *= -1;
  s = ht::optimizeHexMesh(grid.hexes, mirrored, grid.onSurface, x, report);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.message.find("reference"), std::string::npos);
  EXPECT_EQ((x - grid.parameter).cwiseAbs().maxCoeff(), 0.0);
}

TEST(HexMeshOptimization, SurfacePointsSlideOnACreasedSurface)
{
  // The ball's padded 10^3 grid with its surface points on a box turned by 0.3 rad about
  // z and 0.9 about x: the box's edges cross the grid's faces, as a shape's creases cross
  // a map's layout. The closest point of a box has kinks at its edges, so that some steps
  // along the surface do not pass; the surface points are then held for a few steps and
  // slide again. They end on the box, and no hex is inverted. (Held for good from the
  // first such step, as before session 13, 59 of the 300 stayed inverted.)
  const ht::HexGrid grid = ht::hexGrid({ 10, 10, 10 }, true);
  const Eigen::Matrix3d turn =
    (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
  const double half = 0.7;
  // The closest point of the box's surface and its face's normal.
  const auto onBox = [&](Eigen::Vector3d& p, Eigen::Vector3d& normal) {
    Eigen::Vector3d q = turn.transpose() * p;
    const bool inside = (q.cwiseAbs().array() <= half).all();
    int axis = 0;
    if (inside)
    {
      (half - q.cwiseAbs().array()).minCoeff(&axis);
      q[axis] = q[axis] >= 0 ? half : -half;
    }
    else
    {
      q = q.cwiseMax(-half).cwiseMin(half);
      (half - q.cwiseAbs().array()).minCoeff(&axis);
    }
    normal = turn.col(axis) * (q[axis] >= 0 ? 1.0 : -1.0);
    p = turn * q;
  };
  const auto distanceToBox = [&](const Eigen::Vector3d& p) {
    Eigen::Vector3d q = p, n;
    onBox(q, n);
    return (q - p).norm();
  };
  ht::Points x = radialBall(grid);
  for (Eigen::Index v = 0; v < x.rows(); ++v)
    if (grid.onSurface[size_t(v)])
    {
      Eigen::Vector3d p = x.row(v).transpose(), n;
      onBox(p, n);
      x.row(v) = p.transpose();
    }
  const ht::HexMeshQuality start = ht::hexMeshQuality(x, grid.hexes);
  ht::HexSurface box;
  box.sliding = grid.onSurface;
  box.project = onBox;
  const std::vector<unsigned char> none(grid.onSurface.size(), 0);
  ht::HexOptimizationReport report, frozenReport;
  ht::Points frozen = x;
  ht::HexOptimizationOptions heldForGood;
  heldForGood.surfaceHoldSteps = heldForGood.maxIterations;
  ASSERT_TRUE(ht::optimizeHexMesh(grid.hexes, grid.parameter, none, frozen, frozenReport, heldForGood, {}, &box).ok);
  ASSERT_TRUE(ht::optimizeHexMesh(grid.hexes, grid.parameter, none, x, report, {}, {}, &box).ok);
  std::cout << "ball grid on a turned box: inverted " << start.inverted << " -> " << report.after.inverted
            << ", min scaled Jacobian " << start.minimum << " -> " << report.after.minimum << " in "
            << report.iterations << " steps, surface held " << report.surfaceHeldSteps
            << " times; held for good: " << frozenReport.after.inverted << " inverted\n";
  EXPECT_GT(start.inverted, 0);
  EXPECT_GT(report.surfaceHeldSteps, 0); // the case this test is for
  EXPECT_EQ(report.after.inverted, 0);
  EXPECT_FALSE(report.restored);
  double farthest = 0;
  for (Eigen::Index v = 0; v < x.rows(); ++v)
    if (grid.onSurface[size_t(v)])
      farthest = std::max(farthest, distanceToBox(x.row(v).transpose()));
  EXPECT_LT(farthest, 1e-12);
}
