// Properties of the as-rigid-as-possible deformation (Arap.h): the energy never grows,
// stiff constraints reproduce the targets, rigid motions and the identity are fixed
// points, noise is smoothed towards a rigid copy, and bad input fails with a message.
#include "Arap.h"
#include "TestMeshes.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <utility>

namespace
{
using ht::Points;
using ht::SurfaceMesh;

// Subdivided icosahedron on the unit sphere, outward oriented, 10*4^s+2 vertices.
// Built here so that these tests do not depend on the shared test meshes.
SurfaceMesh subdividedIcosahedron(int subdivisions)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> points = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 },
    { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 },
    { -t, 0, 1 } };
  std::vector<Eigen::Vector3i> faces = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 },
    { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 },
    { 8, 6, 7 }, { 9, 8, 1 } };
  for (auto& p : points)
  {
    p.normalize();
  }
  for (int level = 0; level < subdivisions; ++level)
  {
    std::map<std::pair<int, int>, int> midpoint;
    auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoint.find(key);
      if (found != midpoint.end())
      {
        return found->second;
      }
      points.push_back((points[static_cast<size_t>(a)] + points[static_cast<size_t>(b)]).normalized());
      const int index = static_cast<int>(points.size()) - 1;
      midpoint.emplace(key, index);
      return index;
    };
    std::vector<Eigen::Vector3i> finer;
    for (const auto& f : faces)
    {
      const int ab = middle(f(0), f(1));
      const int bc = middle(f(1), f(2));
      const int ca = middle(f(2), f(0));
      finer.insert(finer.end(), { { f(0), ab, ca }, { f(1), bc, ab }, { f(2), ca, bc }, { ab, bc, ca } });
    }
    faces = std::move(finer);
  }
  SurfaceMesh mesh;
  mesh.points.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i)
  {
    mesh.points.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
  {
    mesh.triangles.row(static_cast<Eigen::Index>(f)) = faces[f].transpose();
  }
  return mesh;
}

// A non-convex, anisotropic rest shape: the sphere stretched and pushed in and out, so
// the cotangent weights vary and some are negative (clamped).
SurfaceMesh bumpySurface(int subdivisions)
{
  SurfaceMesh mesh = subdividedIcosahedron(subdivisions);
  for (Eigen::Index i = 0; i < mesh.points.rows(); ++i)
  {
    const Eigen::Vector3d p = mesh.points.row(i).transpose();
    const double radius = 1.0 + 0.2 * std::sin(3.0 * p.x()) * std::cos(2.0 * p.y() + p.z());
    mesh.points.row(i) = (radius * Eigen::Vector3d(1.6 * p.x(), p.y(), 0.8 * p.z())).transpose();
  }
  return mesh;
}

double boundingBoxDiagonal(const Points& points)
{
  return (points.colwise().maxCoeff() - points.colwise().minCoeff()).norm();
}

double maxRowDistance(const Points& a, const Points& b)
{
  return (a - b).rowwise().norm().maxCoeff();
}

Points withNoise(const Points& points, double amplitude, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-amplitude, amplitude);
  Points noisy = points;
  for (Eigen::Index k = 0; k < noisy.size(); ++k)
  {
    noisy.data()[k] += uniform(random);
  }
  return noisy;
}

// A twist: rotation about the x axis by an angle growing linearly along x, a large,
// smooth, non-rigid motion.
Points twisted(const Points& points, double radiansPerUnit)
{
  Points out = points;
  for (Eigen::Index i = 0; i < points.rows(); ++i)
  {
    const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(radiansPerUnit * points(i, 0), Eigen::Vector3d::UnitX()).toRotationMatrix();
    out.row(i) = (rotation * points.row(i).transpose()).transpose();
  }
  return out;
}

Points rigidlyMoved(const Points& points, const Eigen::Matrix3d& rotation, const Eigen::RowVector3d& shift)
{
  return (points * rotation.transpose()).rowwise() + shift;
}

Eigen::Matrix3d obliqueRotation(double radians)
{
  return Eigen::AngleAxisd(radians, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
}

ht::ArapResult solveOrFail(const SurfaceMesh& rest, const ht::ArapOptions& options, const Points& targets,
  const Points& initial, ht::ArapPrecomputed* precomputed = nullptr)
{
  ht::ArapPrecomputed pre;
  ht::Status status = ht::arapPrecompute(rest, options, pre);
  EXPECT_TRUE(status.ok) << status.message;
  ht::ArapResult result;
  if (status)
  {
    status = ht::arapSolve(pre, targets, initial, result);
    EXPECT_TRUE(status.ok) << status.message;
  }
  if (precomputed)
  {
    *precomputed = std::move(pre);
  }
  return result;
}

void expectNonIncreasing(const std::vector<double>& energy)
{
  ASSERT_FALSE(energy.empty());
  for (size_t k = 1; k < energy.size(); ++k)
  {
    EXPECT_LE(energy[k], energy[k - 1] + 1e-12 * energy[0]) << "iteration " << k;
  }
}

// Rigidity energy of positions alone: arapEnergy with the positions as their own targets.
double rigidityEnergy(const ht::ArapPrecomputed& pre, const Points& positions)
{
  return ht::arapEnergy(pre, positions, positions);
}

TEST(Arap, EnergyNeverIncreases)
{
  const SurfaceMesh rest = bumpySurface(3);
  const double size = boundingBoxDiagonal(rest.points);
  const Points targets = withNoise(twisted(rest.points, 1.2), 0.02 * size, 1);
  for (const double weight : { 1.0, 0.01 })
  {
    ht::ArapOptions options;
    options.positionalWeight = weight;
    options.iterations = 30;
    ht::ArapPrecomputed pre;
    const ht::ArapResult result = solveOrFail(rest, options, targets, targets, &pre);
    ASSERT_EQ(result.energyPerIteration.size(), 31u);
    expectNonIncreasing(result.energyPerIteration);
    // The twist itself is far from rigid and the targets hold on to it, so about half of
    // the initial energy remains with weight 1.
    EXPECT_LT(result.energyPerIteration.back(), 0.6 * result.energyPerIteration.front()) << "weight " << weight;

    // Bookkeeping: entry 0 is the initial positions' energy, the last entry the final
    // positions', and the per-vertex rigidity plus the positional term add up to it.
    EXPECT_NEAR(result.energyPerIteration.front(), ht::arapEnergy(pre, targets, targets),
      1e-12 * result.energyPerIteration.front());
    const double last = ht::arapEnergy(pre, result.positions, targets);
    EXPECT_NEAR(result.energyPerIteration.back(), last, 1e-12 * last);
    const double positional = pre.lambda * (result.positions - targets).squaredNorm();
    EXPECT_NEAR(result.vertexEnergy.sum() + positional, last, 1e-12 * last);
    EXPECT_EQ(result.vertexEnergy.size(), rest.points.rows());
    EXPECT_GE(result.vertexEnergy.minCoeff(), 0.0);
  }
}

TEST(Arap, HugePositionalWeightReproducesTargets)
{
  const SurfaceMesh rest = bumpySurface(3);
  const double size = boundingBoxDiagonal(rest.points);
  const Points targets = withNoise(twisted(rest.points, 1.5), 0.05 * size, 2);
  ht::ArapOptions options;
  options.positionalWeight = 1e8;
  const Points initial = rest.points; // far from the targets: the constraints must win anyway
  const ht::ArapResult result = solveOrFail(rest, options, targets, initial);
  ASSERT_EQ(result.positions.rows(), rest.points.rows());
  EXPECT_LT(maxRowDistance(result.positions, targets), 1e-6 * size);
}

TEST(Arap, RigidMotionOfTheRestIsReproduced)
{
  const SurfaceMesh rest = bumpySurface(3);
  const double size = boundingBoxDiagonal(rest.points);
  const Points targets = rigidlyMoved(rest.points, obliqueRotation(1.0), Eigen::RowVector3d(0.3, -2.0, 5.0));

  ht::ArapOptions options;
  ht::ArapPrecomputed pre;
  const ht::ArapResult fromTargets = solveOrFail(rest, options, targets, targets, &pre);
  EXPECT_LT(maxRowDistance(fromTargets.positions, targets), 1e-8 * size);
  EXPECT_LT(fromTargets.energyPerIteration.back(), 1e-20 * size * size * pre.lambda * rest.points.rows());

  // From the rest pose the rotations have to be discovered; the global optimum (energy 0)
  // is the only one here and the iterations converge to it.
  options.iterations = 40;
  const ht::ArapResult fromRest = solveOrFail(rest, options, targets, rest.points);
  expectNonIncreasing(fromRest.energyPerIteration);
  EXPECT_LT(maxRowDistance(fromRest.positions, targets), 1e-8 * size);
}

TEST(Arap, IdentityIsAFixedPoint)
{
  const SurfaceMesh rest = bumpySurface(3);
  const double size = boundingBoxDiagonal(rest.points);
  const ht::ArapResult result = solveOrFail(rest, ht::ArapOptions(), rest.points, rest.points);
  EXPECT_LT(maxRowDistance(result.positions, rest.points), 1e-12 * size);
  for (const double energy : result.energyPerIteration)
  {
    EXPECT_LT(energy, 1e-24 * size * size * rest.points.rows());
  }
}

TEST(Arap, NoisyTargetsAreMadeMoreRigid)
{
  const SurfaceMesh rest = bumpySurface(3);
  const double size = boundingBoxDiagonal(rest.points);
  const Points targets = withNoise(rest.points, 0.02 * size, 3);
  ht::ArapPrecomputed pre;
  const ht::ArapResult result = solveOrFail(rest, ht::ArapOptions(), targets, targets, &pre);
  const double targetRigidity = rigidityEnergy(pre, targets);
  const double resultRigidity = result.vertexEnergy.sum();
  EXPECT_LT(resultRigidity, 0.25 * targetRigidity);
  EXPECT_NEAR(resultRigidity, rigidityEnergy(pre, result.positions), 1e-12 * targetRigidity);
  // The rest surface is the rigid copy the noise was added to.
  EXPECT_LT((result.positions - rest.points).norm(), 0.75 * (targets - rest.points).norm());
}

TEST(Arap, ScaleInvariant)
{
  const SurfaceMesh rest = bumpySurface(2);
  const Points targets = withNoise(twisted(rest.points, 1.0), 0.05, 4);
  const ht::ArapResult unit = solveOrFail(rest, ht::ArapOptions(), targets, targets);
  SurfaceMesh scaledRest = rest;
  scaledRest.points *= 1000.0;
  const ht::ArapResult scaled = solveOrFail(scaledRest, ht::ArapOptions(), 1000.0 * targets, 1000.0 * targets);
  EXPECT_LT(maxRowDistance(scaled.positions / 1000.0, unit.positions), 1e-9 * boundingBoxDiagonal(rest.points));
}

TEST(Arap, SeveralComponents)
{
  // Two spheres far apart: one stays, one is moved rigidly. The positional term keeps the
  // system definite although the graph Laplacian has two constants in its null space.
  const SurfaceMesh sphere = subdividedIcosahedron(2);
  const Eigen::Index n = sphere.points.rows();
  SurfaceMesh rest;
  rest.points.resize(2 * n, 3);
  rest.points.topRows(n) = sphere.points;
  rest.points.bottomRows(n) = sphere.points.rowwise() + Eigen::RowVector3d(10.0, 0.0, 0.0);
  rest.triangles.resize(2 * sphere.triangles.rows(), 3);
  rest.triangles.topRows(sphere.triangles.rows()) = sphere.triangles;
  rest.triangles.bottomRows(sphere.triangles.rows()) = sphere.triangles.array() + static_cast<int>(n);

  Points targets = rest.points;
  targets.bottomRows(n) = rigidlyMoved(rest.points.bottomRows(n), obliqueRotation(0.7), Eigen::RowVector3d(1, 2, 3));
  const ht::ArapResult result = solveOrFail(rest, ht::ArapOptions(), targets, targets);
  EXPECT_LT(maxRowDistance(result.positions, targets), 1e-8 * boundingBoxDiagonal(rest.points));
}

TEST(Arap, DegenerateTrianglesGiveFiniteResults)
{
  SurfaceMesh rest = bumpySurface(2);
  const Eigen::Index n = rest.points.rows();
  const int a = rest.triangles(0, 0);
  const int b = rest.triangles(0, 1);
  // A new vertex on the midpoint of edge ab: the triangle (a, m, b) has zero area.
  rest.points.conservativeResize(n + 1, 3);
  rest.points.row(n) = 0.5 * (rest.points.row(a) + rest.points.row(b));
  rest.triangles.conservativeResize(rest.triangles.rows() + 2, 3);
  rest.triangles.row(rest.triangles.rows() - 2) << a, static_cast<int>(n), b;
  rest.triangles.row(rest.triangles.rows() - 1) << a, a, b; // repeated vertex

  ht::ArapPrecomputed pre;
  ASSERT_TRUE(ht::arapPrecompute(rest, ht::ArapOptions(), pre).ok);
  for (const double w : pre.ringWeight)
  {
    EXPECT_TRUE(std::isfinite(w));
    EXPECT_GE(w, ht::arapMinimumWeight);
  }
  // The new vertex has edges to a and b only, both of weight 0 before clamping.
  EXPECT_EQ(pre.ringStart[static_cast<size_t>(n) + 1] - pre.ringStart[static_cast<size_t>(n)], 2);
  EXPECT_GE(pre.clampedEdgeCount, 2);

  const Points targets = withNoise(rest.points, 0.01, 5);
  ht::ArapResult result;
  ASSERT_TRUE(ht::arapSolve(pre, targets, targets, result).ok);
  EXPECT_TRUE(result.positions.allFinite());
  EXPECT_TRUE(result.vertexEnergy.allFinite());
  expectNonIncreasing(result.energyPerIteration);
}

TEST(Arap, CotangentWeightsAndLambda)
{
  // Unit square split along the diagonal 0-2: the diagonal faces two right angles
  // (cot 90 = 0, clamped), each side one 45 degree angle (weight cot(45)/2 = 1/2).
  SurfaceMesh square;
  square.points.resize(4, 3);
  square.points << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  square.triangles.resize(2, 3);
  square.triangles << 0, 1, 2, 0, 2, 3;
  ht::ArapOptions options;
  options.positionalWeight = 3.0;
  ht::ArapPrecomputed pre;
  ASSERT_TRUE(ht::arapPrecompute(square, options, pre).ok);
  ASSERT_EQ(pre.ringStart, (std::vector<int>{ 0, 3, 5, 8, 10 }));
  EXPECT_EQ(pre.ringNeighbor, (std::vector<int>{ 1, 2, 3, 0, 2, 0, 1, 3, 0, 2 }));
  const std::vector<double> expected = { 0.5, ht::arapMinimumWeight, 0.5, 0.5, 0.5, ht::arapMinimumWeight, 0.5,
    0.5, 0.5, 0.5 };
  ASSERT_EQ(pre.ringWeight.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k)
  {
    EXPECT_NEAR(pre.ringWeight[k], expected[k], 1e-15) << "edge " << k;
  }
  EXPECT_EQ(pre.clampedEdgeCount, 1);
  EXPECT_NEAR(pre.meanLaplacianDiagonal, 1.0 + ht::arapMinimumWeight / 2.0, 1e-15);
  EXPECT_NEAR(pre.lambda, 3.0 * pre.meanLaplacianDiagonal, 1e-15);
}

TEST(Arap, BestFitRotationMatchesSvd)
{
  std::mt19937 random(6);
  std::normal_distribution<double> normal;
  auto randomMatrix = [&] {
    Eigen::Matrix3d m;
    for (int k = 0; k < 9; ++k)
    {
      m.data()[k] = normal(random);
    }
    return m;
  };
  auto svdRotation = [](const Eigen::Matrix3d& s) {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(s, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d u = svd.matrixU();
    if ((svd.matrixV() * u.transpose()).determinant() < 0.0)
    {
      u.col(2) *= -1.0;
    }
    return Eigen::Matrix3d(svd.matrixV() * u.transpose());
  };
  int reflections = 0;
  for (int trial = 0; trial < 3000; ++trial)
  {
    Eigen::Matrix3d s = randomMatrix();
    if (trial % 3 == 1)
    {
      // Flat one-ring: rest edges in a plane, covariance of rank two.
      const Eigen::Vector3d planeNormal = Eigen::Vector3d::Random().normalized();
      s = (Eigen::Matrix3d::Identity() - planeNormal * planeNormal.transpose()) * s;
    }
    if (trial % 3 == 2)
    {
      // Nearly rigid: a rotation times a positive definite matrix.
      const Eigen::Matrix3d a = randomMatrix();
      s = (a * a.transpose() + 0.1 * Eigen::Matrix3d::Identity()) * obliqueRotation(0.001 * trial);
    }
    reflections += s.determinant() < 0.0;
    const Eigen::Matrix3d expected = svdRotation(s);
    const Eigen::Matrix3d r = ht::bestFitRotation(1e-3 * s);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    // The optimum value trace(R S) is well conditioned even where R itself is not.
    EXPECT_NEAR((r * s).trace(), (expected * s).trace(), 1e-12 * s.norm()) << "trial " << trial;
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(s);
    const Eigen::Vector3d sigma = svd.singularValues();
    if (sigma(1) - sigma(2) > 0.05 * sigma(0))
    {
      EXPECT_LT((r - expected).norm(), 1e-9) << "trial " << trial;
    }
  }
  EXPECT_GT(reflections, 300); // the reflection fix was exercised

  // The rotation does not depend on the covariance's scale, also where |S|^4 would
  // overflow or underflow.
  const Eigen::Matrix3d s = randomMatrix();
  for (const double scale : { 1e-70, 1e-30, 1e30, 1e70 })
  {
    EXPECT_LT((ht::bestFitRotation(scale * s) - svdRotation(s)).norm(), 1e-12) << "scale " << scale;
  }

  // Degenerate covariances: zero and rank one still give rotations.
  EXPECT_EQ(ht::bestFitRotation(Eigen::Matrix3d::Zero()), Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d rankOne = Eigen::Vector3d(1, 2, 3) * Eigen::RowVector3d(-1, 0.5, 2);
  const Eigen::Matrix3d r = ht::bestFitRotation(rankOne);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  EXPECT_NEAR((r * rankOne).trace(), rankOne.jacobiSvd().singularValues()(0), 1e-12 * rankOne.norm());
}

TEST(Arap, ProgressAndCancellation)
{
  const SurfaceMesh rest = bumpySurface(1);
  ht::ArapPrecomputed pre;
  ASSERT_TRUE(ht::arapPrecompute(rest, ht::ArapOptions(), pre).ok);
  ht::ArapResult result;
  int calls = 0;
  ht::Status status = ht::arapSolve(pre, rest.points, rest.points, result, [&](double fraction, const char*) {
    EXPECT_GE(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    return ++calls < 3;
  });
  EXPECT_FALSE(status.ok);
  EXPECT_EQ(status.message, "cancelled");
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(result.positions.rows(), 0);
}

TEST(Arap, BadInputFailsWithAMessage)
{
  ht::ArapPrecomputed pre;
  ht::Status status = ht::arapPrecompute(SurfaceMesh(), ht::ArapOptions(), pre);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("empty"), std::string::npos) << status.message;

  const SurfaceMesh rest = bumpySurface(1);
  SurfaceMesh nanRest = rest;
  nanRest.points(4, 2) = std::numeric_limits<double>::quiet_NaN();
  status = ht::arapPrecompute(nanRest, ht::ArapOptions(), pre);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("NaN"), std::string::npos) << status.message;
  EXPECT_NE(status.message.find("vertex 4"), std::string::npos) << status.message;

  SurfaceMesh badIndex = rest;
  badIndex.triangles(3, 1) = static_cast<int>(rest.points.rows());
  status = ht::arapPrecompute(badIndex, ht::ArapOptions(), pre);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("triangle 3"), std::string::npos) << status.message;

  for (const double weight : { 0.0, -1.0, std::numeric_limits<double>::quiet_NaN() })
  {
    ht::ArapOptions options;
    options.positionalWeight = weight;
    status = ht::arapPrecompute(rest, options, pre);
    EXPECT_FALSE(status.ok);
    EXPECT_NE(status.message.find("positionalWeight"), std::string::npos) << status.message;
  }
  ht::ArapOptions negativeIterations;
  negativeIterations.iterations = -1;
  EXPECT_FALSE(ht::arapPrecompute(rest, negativeIterations, pre).ok);

  ht::ArapResult result;
  ht::ArapPrecomputed notComputed;
  status = ht::arapSolve(notComputed, rest.points, rest.points, result);
  EXPECT_FALSE(status.ok);
  EXPECT_FALSE(status.message.empty());

  ASSERT_TRUE(ht::arapPrecompute(rest, ht::ArapOptions(), pre).ok);
  Points nanTargets = rest.points;
  nanTargets(7, 0) = std::numeric_limits<double>::quiet_NaN();
  status = ht::arapSolve(pre, nanTargets, rest.points, result);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("targets"), std::string::npos) << status.message;
  EXPECT_NE(status.message.find("vertex 7"), std::string::npos) << status.message;

  Points infiniteInitial = rest.points;
  infiniteInitial(2, 1) = std::numeric_limits<double>::infinity();
  status = ht::arapSolve(pre, rest.points, infiniteInitial, result);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("initial"), std::string::npos) << status.message;

  const Points shortTargets = rest.points.topRows(rest.points.rows() - 1);
  status = ht::arapSolve(pre, shortTargets, rest.points, result);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("rows"), std::string::npos) << status.message;
  status = ht::arapSolve(pre, rest.points, shortTargets, result);
  EXPECT_FALSE(status.ok);

  EXPECT_TRUE(std::isnan(ht::arapEnergy(pre, shortTargets, rest.points)));
}

TEST(Arap, RealMeshesDeNoise)
{
  int tested = 0;
  for (const char* file : { "spot.obj", "bunny.obj", "max-planck.obj" })
  {
    const std::string path = ht::testing::sharedMesh(file);
    if (path.empty())
    {
      continue;
    }
    const SurfaceMesh rest = ht::testing::readObj(path);
    ASSERT_GT(rest.points.rows(), 0) << path;
    const double size = boundingBoxDiagonal(rest.points);
    const Points targets = withNoise(rest.points, 0.002 * size, 7);
    ht::ArapPrecomputed pre;
    const ht::ArapResult result = solveOrFail(rest, ht::ArapOptions(), targets, targets, &pre);
    ASSERT_TRUE(result.positions.allFinite()) << file;
    expectNonIncreasing(result.energyPerIteration);
    EXPECT_LT(result.vertexEnergy.sum(), 0.5 * rigidityEnergy(pre, targets)) << file;
    ++tested;
  }
  if (tested == 0)
  {
    GTEST_SKIP() << "shared data folder absent";
  }
}
}
