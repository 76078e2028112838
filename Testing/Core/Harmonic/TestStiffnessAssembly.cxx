// The fast paths of the harmonic part against straightforward references: the row-wise
// threaded stiffness against a triplet assembly (bit for bit, any thread count), the
// Morton renumbering, the fused frame integrals against the per-tet gradient arrays.
#include "CotangentStiffness.h"
#include "FormScaling.h"
#include "Parallel.h"
#include "SpatialOrder.h"
#include "TestMeshes.h"
#include "TetGeometry.h"
#include "Tetrahedralize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace
{
// A ball of about 13k vertices: rows for three threads (the assembly gives each 4096 at least).
const ht::TetMesh& ballMesh()
{
  static const ht::TetMesh mesh = [] {
    ht::TetrahedralizeOptions options;
    options.targetVertices = 13000;
    ht::TetrahedralizeResult result;
    const ht::Status ok = ht::tetrahedralize(ht::testing::icosphere(3), options, result);
    EXPECT_TRUE(ok.ok) << ok.message;
    return result.mesh;
  }();
  return mesh;
}

// What the assembly did before: one triplet per (tet, a, b), summed by Eigen.
ht::SparseMatrix tripletStiffness(const ht::TetMesh& mesh, const ht::TetGeometry& geometry)
{
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
  {
    const double volume = std::abs(geometry.volumes[t]);
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        entries.emplace_back(mesh.tets(t, a), mesh.tets(t, b),
          volume *
            geometry.barycentricGradients.row(4 * t + a).dot(
              geometry.barycentricGradients.row(4 * t + b)));
  }
  ht::SparseMatrix K(mesh.points.rows(), mesh.points.rows());
  K.setFromTriplets(entries.begin(), entries.end());
  return K;
}

void expectIdentical(const ht::SparseMatrix& a, const ht::SparseMatrix& b)
{
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.nonZeros(), b.nonZeros());
  ASSERT_TRUE(a.isCompressed() && b.isCompressed());
  for (Eigen::Index k = 0; k <= a.outerSize(); ++k)
    ASSERT_EQ(a.outerIndexPtr()[k], b.outerIndexPtr()[k]);
  int differing = 0;
  for (Eigen::Index k = 0; k < a.nonZeros(); ++k)
  {
    ASSERT_EQ(a.innerIndexPtr()[k], b.innerIndexPtr()[k]);
    differing += a.valuePtr()[k] != b.valuePtr()[k];
  }
  EXPECT_EQ(differing, 0);
}
}

TEST(StiffnessAssembly, EqualsTripletAssemblyBitForBitOnAnyThreadCount)
{
  ht::TetMesh mesh = ballMesh();
  // A degenerate tet (repeated corner's position) must contribute nothing, as before.
  mesh.tets.conservativeResize(mesh.tets.rows() + 1, 4);
  mesh.tets.row(mesh.tets.rows() - 1) = mesh.tets.row(0);
  std::swap(mesh.tets(mesh.tets.rows() - 1, 2), mesh.tets(mesh.tets.rows() - 1, 3));
  const ht::TetGeometry geometry = ht::computeTetGeometry(mesh);
  const ht::SparseMatrix reference = tripletStiffness(mesh, geometry);
  ASSERT_GE(mesh.points.rows(), 3 * 4096) << "the mesh should have rows for three threads";
  for (int threads : { 1, 2, 3 })
  {
    ht::setParallelThreads(threads);
    int degenerate = -1;
    expectIdentical(ht::cotangentStiffness(mesh, &degenerate), reference);
    expectIdentical(ht::cotangentStiffness(mesh, geometry), reference);
    EXPECT_EQ(degenerate, geometry.degenerateTets);
    EXPECT_EQ(ht::computeTetGeometry(mesh).degenerateTets, geometry.degenerateTets);
  }
  ht::setParallelThreads(0);
}

TEST(StiffnessAssembly, MortonRenumberingIsAPermutationAndKeepsTheMesh)
{
  const ht::TetMesh& mesh = ballMesh();
  const std::vector<int> order = ht::mortonOrder(mesh.points);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> identity(order.size());
  std::iota(identity.begin(), identity.end(), 0);
  ASSERT_EQ(sorted, identity);
  std::vector<int> newIndex;
  const ht::TetMesh renumbered = ht::renumberedMesh(mesh, order, newIndex);
  ASSERT_EQ(renumbered.tets.rows(), mesh.tets.rows());
  for (Eigen::Index k = 0; k < mesh.points.rows(); ++k)
  {
    EXPECT_EQ(renumbered.points.row(k), mesh.points.row(order[size_t(k)]));
    EXPECT_EQ(newIndex[size_t(order[size_t(k)])], k);
  }
  // Same tets (as sorted vertex sets), each exactly once; sorted by their smallest vertex.
  auto key = [](Eigen::Matrix<int, 1, 4> t) {
    std::sort(t.data(), t.data() + 4);
    return std::array<int, 4>{ t[0], t[1], t[2], t[3] };
  };
  std::vector<std::array<int, 4>> expected, actual;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
  {
    Eigen::Matrix<int, 1, 4> mapped;
    for (int c = 0; c < 4; ++c)
      mapped[c] = newIndex[size_t(mesh.tets(t, c))];
    expected.push_back(key(mapped));
    actual.push_back(key(renumbered.tets.row(t)));
    if (t > 0)
      EXPECT_LE(renumbered.tets.row(t - 1).minCoeff(), renumbered.tets.row(t).minCoeff());
  }
  std::sort(expected.begin(), expected.end());
  std::sort(actual.begin(), actual.end());
  EXPECT_EQ(actual, expected);
  // Orientation is kept (same corner order), so signed volumes are unchanged.
  const ht::TetGeometry before = ht::computeTetGeometry(mesh), after = ht::computeTetGeometry(renumbered);
  std::vector<double> a(before.volumes.data(), before.volumes.data() + before.volumes.size());
  std::vector<double> b(after.volumes.data(), after.volumes.data() + after.volumes.size());
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
  // Morton order is local: consecutive vertices are much closer than random pairs.
  double consecutive = 0, shuffled = 0;
  std::vector<int> perm(order);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(3));
  for (size_t k = 1; k < order.size(); ++k)
  {
    consecutive += (mesh.points.row(order[k]) - mesh.points.row(order[k - 1])).norm();
    shuffled += (mesh.points.row(perm[k]) - mesh.points.row(perm[k - 1])).norm();
  }
  EXPECT_LT(consecutive, 0.25 * shuffled);
}

TEST(StiffnessAssembly, FusedFrameIntegralsMatchGradientArrays)
{
  const ht::TetMesh& mesh = ballMesh();
  const Eigen::Index n = mesh.points.rows();
  Eigen::VectorXd u(n), v(n), w(n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const Eigen::RowVector3d x = mesh.points.row(i);
    u[i] = x[0] + 0.3 * x[1] * x[1];
    v[i] = x[1] - 0.2 * x[0] * x[2];
    w[i] = x[2] + 0.1 * std::sin(3 * x[0]);
  }
  const ht::TetGeometry g = ht::computeTetGeometry(mesh);
  const ht::FrameIntegrals reference = ht::integrateFrameTerms(g.volumes,
    ht::tetGradients(mesh, g, u), ht::tetGradients(mesh, g, v), ht::tetGradients(mesh, g, w));
  ht::FrameIntegrals first;
  for (int threads : { 1, 2 })
  {
    ht::setParallelThreads(threads);
    const ht::FrameIntegrals fused = ht::integrateFrameTerms(mesh, u, v, w);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(fused.crossNorms[k], reference.crossNorms[k], 1e-12 * reference.crossNorms[k]);
      EXPECT_NEAR(fused.norms[k], reference.norms[k], 1e-12 * reference.norms[k]);
    }
    EXPECT_NEAR(fused.tripleProduct, reference.tripleProduct, 1e-12 * std::abs(reference.tripleProduct));
    EXPECT_NEAR(fused.volume, reference.volume, 1e-12 * reference.volume);
    if (threads == 1)
      first = fused;
    else // fixed blocks: the same bits on any number of threads
    {
      EXPECT_EQ(fused.crossNorms, first.crossNorms);
      EXPECT_EQ(fused.norms, first.norms);
      EXPECT_EQ(fused.tripleProduct, first.tripleProduct);
      EXPECT_EQ(fused.volume, first.volume);
    }
  }
  ht::setParallelThreads(0);
}

TEST(StiffnessAssembly, TetEdgesAreTheSortedUniquePairsOnAnyThreadCount)
{
  const ht::TetMesh& mesh = ballMesh();
  std::vector<std::pair<int, int>> pairs;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        pairs.emplace_back(std::minmax(mesh.tets(t, a), mesh.tets(t, b)));
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (int threads : { 1, 2 })
  {
    ht::setParallelThreads(threads);
    const auto edges = ht::tetEdges(mesh.tets);
    ASSERT_EQ(size_t(edges.rows()), pairs.size());
    for (size_t e = 0; e < pairs.size(); ++e)
    {
      ASSERT_EQ(edges(Eigen::Index(e), 0), pairs[e].first);
      ASSERT_EQ(edges(Eigen::Index(e), 1), pairs[e].second);
    }
  }
  ht::setParallelThreads(0);
}
