// Properties of the P1 stiffness (tetrahedral cotangent Laplacian).
#include "CotangentStiffness.h"
#include "BoundarySurface.h"
#include "TestMeshes.h"
#include "Tetrahedralize.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <random>

namespace
{
ht::TetMesh ballMesh()
{
  ht::TetrahedralizeResult result;
  const ht::Status ok = ht::tetrahedralize(ht::testing::icosphere(2), {}, result);
  EXPECT_TRUE(ok.ok) << ok.message;
  return result.mesh;
}

// The unit cube with its interior vertices moved randomly, so that the mesh is not
// symmetric and has obtuse dihedral angles.
ht::TetMesh perturbedCube()
{
  ht::TetMesh mesh = ht::testing::unitCubeTets(4);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.06, 0.06);
  for (Eigen::Index i = 0; i < mesh.points.rows(); ++i)
  {
    const Eigen::RowVector3d x = mesh.points.row(i);
    if ((x.array() > 1e-9).all() && (x.array() < 1 - 1e-9).all())
      for (int d = 0; d < 3; ++d)
        mesh.points(i, d) += jitter(random);
  }
  return mesh;
}

std::vector<char> boundaryFlags(const ht::TetMesh& mesh)
{
  std::vector<char> onBoundary(size_t(mesh.points.rows()), 0);
  const ht::BoundarySurface boundary = ht::extractBoundary(mesh);
  for (Eigen::Index f = 0; f < boundary.surface.triangles.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      onBoundary[size_t(boundary.surface.triangles(f, c))] = 1;
  return onBoundary;
}

void checkStiffnessProperties(const ht::TetMesh& mesh)
{
  const ht::TetGeometry geometry = ht::computeTetGeometry(mesh);
  ASSERT_EQ(geometry.degenerateTets, 0);
  const ht::SparseMatrix K = ht::cotangentStiffness(mesh, geometry);
  const double scale = Eigen::VectorXd(K.diagonal()).cwiseAbs().maxCoeff();

  // Constants are in the null space.
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(K.rows());
  EXPECT_LT((K * ones).cwiseAbs().maxCoeff(), 1e-12 * scale);

  // Symmetric.
  const ht::SparseMatrix transposeDifference = ht::SparseMatrix(K.transpose()) - K;
  EXPECT_LT(transposeDifference.norm(), 1e-14 * K.norm());

  // Linear functions are reproduced: K f vanishes at interior vertices.
  const std::vector<char> onBoundary = boundaryFlags(mesh);
  for (int d = 0; d < 3; ++d)
  {
    const Eigen::VectorXd f = mesh.points.col(d) + 0.5 * mesh.points.col((d + 1) % 3);
    const Eigen::VectorXd Kf = K * f;
    double worst = 0;
    for (Eigen::Index i = 0; i < K.rows(); ++i)
      if (!onBoundary[size_t(i)])
        worst = std::max(worst, std::abs(Kf[i]));
    EXPECT_LT(worst, 1e-12 * scale * f.cwiseAbs().maxCoeff());
  }

  // Positive semi-definite (dense eigenvalues: these meshes are small).
  const Eigen::MatrixXd dense = Eigen::MatrixXd(K);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(dense);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), -1e-12 * scale);
  // ... with exactly one zero eigenvalue on a connected mesh.
  EXPECT_GT(eigen.eigenvalues()[1], 1e-9 * scale);
}
}

TEST(CotangentStiffness, PropertiesOnPerturbedCube)
{
  checkStiffnessProperties(perturbedCube());
}

TEST(CotangentStiffness, PropertiesOnTetGenBall)
{
  checkStiffnessProperties(ballMesh());
}

TEST(CotangentStiffness, MatchesDihedralCotangentFormula)
{
  // w_ij = 1/6 sum over tets at ij of l_kl cot(theta_kl), evaluated directly on one tet.
  ht::TetMesh tet;
  tet.points.resize(4, 3);
  tet.points << 0, 0, 0, 1.3, 0.1, 0, 0.2, 0.9, 0.1, 0.3, 0.2, 1.1;
  tet.tets.resize(1, 4);
  tet.tets << 0, 1, 2, 3;
  const ht::SparseMatrix K = ht::cotangentStiffness(tet, ht::computeTetGeometry(tet));
  auto point = [&](int i) { return Eigen::Vector3d(tet.points.row(i)); };
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
    {
      int k = -1, l = -1;
      for (int m = 0; m < 4; ++m)
        if (m != i && m != j)
          (k < 0 ? k : l) = m;
      // Dihedral angle at edge kl between faces (k,l,i) and (k,l,j).
      const Eigen::Vector3d axis = (point(l) - point(k)).normalized();
      Eigen::Vector3d a = point(i) - point(k), b = point(j) - point(k);
      a -= a.dot(axis) * axis;
      b -= b.dot(axis) * axis;
      const double theta = std::acos(a.normalized().dot(b.normalized()));
      const double weight = (point(l) - point(k)).norm() / std::tan(theta) / 6.0;
      EXPECT_NEAR(-K.coeff(i, j), weight, 1e-12) << "edge " << i << "," << j;
    }
}

TEST(CotangentStiffness, NegativeWeightsAreCounted)
{
  const ht::TetMesh mesh = ballMesh();
  const ht::SparseMatrix K = ht::cotangentStiffness(mesh, ht::computeTetGeometry(mesh));
  const ht::WeightSigns signs = ht::countNegativeWeights(K);
  EXPECT_GT(signs.edges, 0);
  // A TetGen ball always has some obtuse dihedral angles; the count is recorded.
  EXPECT_GT(signs.negative, 0);
  EXPECT_LT(signs.negative, signs.edges);
  std::cout << "negative cotangent weights on the ball: " << signs.negative << " of "
            << signs.edges << " edges\n";
}
