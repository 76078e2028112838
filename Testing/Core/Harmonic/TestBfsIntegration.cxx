// Breadth-first integration of 1-forms.
#include "BfsIntegration.h"
#include "TestMeshes.h"
#include "TetGeometry.h"

#include <gtest/gtest.h>

#include <random>

TEST(BfsIntegration, ExactFormReturnsItsPotential)
{
  const ht::TetMesh mesh = ht::testing::unitCubeTets(4);
  const ht::Edges edges = ht::tetEdges(mesh.tets);
  std::mt19937 random(3);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd potential(mesh.points.rows(), 2);
  for (Eigen::Index i = 0; i < potential.rows(); ++i)
    potential.row(i) << normal(random), normal(random);
  Eigen::MatrixXd form(edges.rows(), 2);
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    form.row(e) = potential.row(edges(e, 1)) - potential.row(edges(e, 0));
  const int base = 17;
  Eigen::MatrixXd integrated;
  ASSERT_TRUE(ht::integrateFormsBfs(int(mesh.points.rows()), edges, form, base, integrated).ok);
  const Eigen::MatrixXd expected = potential.rowwise() - potential.row(base);
  EXPECT_LT((integrated - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(ht::integrationClosureError(edges, form, integrated), 1e-12);
}

TEST(BfsIntegration, NonClosedFormIsDetected)
{
  const ht::TetMesh mesh = ht::testing::unitCubeTets(2);
  const ht::Edges edges = ht::tetEdges(mesh.tets);
  Eigen::MatrixXd form = Eigen::MatrixXd::Zero(edges.rows(), 1);
  form(edges.rows() / 2, 0) = 1.0; // a single non-zero edge cannot be closed on a tet mesh
  Eigen::MatrixXd integrated;
  ASSERT_TRUE(ht::integrateFormsBfs(int(mesh.points.rows()), edges, form, 0, integrated).ok);
  EXPECT_GT(ht::integrationClosureError(edges, form, integrated), 0.5);
}

TEST(BfsIntegration, DisconnectedGraphFails)
{
  ht::Edges edges(2, 2);
  edges << 0, 1, 2, 3;
  Eigen::MatrixXd integrated;
  const ht::Status ok =
    ht::integrateFormsBfs(4, edges, Eigen::MatrixXd::Ones(2, 1), 0, integrated);
  EXPECT_FALSE(ok.ok);
  EXPECT_NE(ok.message.find("not connected"), std::string::npos);
}
