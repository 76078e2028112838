// Dirichlet solves with every linear solver backend: they agree with each other, the
// iterative one reproduces exact solutions, and ill-posed problems fail with a message.
#include "HarmonicSolve.h"
#include "TestMeshes.h"
#include "Tetrahedralize.h"

#include <gtest/gtest.h>

#include <random>

namespace
{
std::vector<ht::LinearSolver> availableBackends()
{
  std::vector<ht::LinearSolver> backends;
  for (ht::LinearSolver s :
    { ht::LinearSolver::Hypre, ht::LinearSolver::Cholmod, ht::LinearSolver::EigenLDLT,
      ht::LinearSolver::EigenCG })
    if (ht::linearSolverAvailable(s))
      backends.push_back(s);
  return backends;
}

// The unit cube mesh with every vertex moved by up to 0.15 of the grid step, along the
// faces it lies on only (so the faces stay planar and the box stays the unit cube).
ht::TetMesh perturbedCube(int n)
{
  ht::TetMesh mesh = ht::testing::unitCubeTets(n);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> offset(-0.15 / n, 0.15 / n);
  for (Eigen::Index i = 0; i < mesh.points.rows(); ++i)
    for (int d = 0; d < 3; ++d)
    {
      const double x = mesh.points(i, d);
      const double shift = offset(random);
      if (x > 1e-12 && x < 1 - 1e-12)
        mesh.points(i, d) = x + shift;
    }
  return mesh;
}

struct Problem
{
  std::vector<char> fixed;
  Eigen::VectorXd values, load;
};

// u = 1 where coordinate axis is at its max over the mesh (within margin), 0 at its min.
Problem slabProblem(const ht::TetMesh& mesh, int axis, double margin)
{
  const Eigen::Index n = mesh.points.rows();
  const double lo = mesh.points.col(axis).minCoeff(), hi = mesh.points.col(axis).maxCoeff();
  Problem p{ std::vector<char>(size_t(n), 0), Eigen::VectorXd::Zero(n), {} };
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const double x = mesh.points(i, axis);
    if (x >= hi - margin)
    {
      p.fixed[size_t(i)] = 1;
      p.values[i] = 1.0;
    }
    else if (x <= lo + margin)
      p.fixed[size_t(i)] = 1;
  }
  return p;
}

ht::SparseMatrix stiffnessOf(const ht::TetMesh& mesh)
{
  return ht::cotangentStiffness(mesh, ht::computeTetGeometry(mesh));
}

// Solves with every backend and checks they agree to 1e-8 (max norm).
void expectBackendsAgree(const ht::SparseMatrix& K, const Problem& p)
{
  std::vector<Eigen::VectorXd> solutions;
  for (ht::LinearSolver backend : availableBackends())
  {
    ht::SolveOptions options;
    options.solver = backend;
    ht::SolveInfo info;
    Eigen::VectorXd x;
    ht::Status ok = ht::solveDirichlet(K, p.fixed, p.values, p.load, x, &info, options);
    ASSERT_TRUE(ok.ok) << ht::linearSolverName(backend) << ": " << ok.message;
    EXPECT_EQ(info.backend, backend);
    EXPECT_LT(info.relativeResidual, 1e-9) << ht::linearSolverName(backend);
    if (backend == ht::LinearSolver::Hypre || backend == ht::LinearSolver::EigenCG)
      EXPECT_GT(info.iterations, 0);
    else
      EXPECT_EQ(info.iterations, 0);
    solutions.push_back(x);
  }
  for (size_t k = 1; k < solutions.size(); ++k)
    EXPECT_LT((solutions[k] - solutions[0]).cwiseAbs().maxCoeff(), 1e-8)
      << ht::linearSolverName(availableBackends()[k]) << " vs "
      << ht::linearSolverName(availableBackends()[0]);
}
}

TEST(HarmonicSolve, BackendsAgreeOnBall)
{
  ht::TetrahedralizeOptions options;
  options.targetVertices = 4000;
  ht::TetrahedralizeResult ball;
  ASSERT_TRUE(ht::tetrahedralize(ht::testing::icosphere(3), options, ball).ok);
  const ht::SparseMatrix K = stiffnessOf(ball.mesh);
  for (int axis = 0; axis < 3; ++axis)
    expectBackendsAgree(K, slabProblem(ball.mesh, axis, 0.3));
  // A load on the free vertices too, as for the exact correction of w.
  Problem p = slabProblem(ball.mesh, 2, 0.3);
  p.load = -(K * p.values);
  p.values.setZero();
  expectBackendsAgree(K, p);
}

TEST(HarmonicSolve, BackendsAgreeOnPerturbedCube)
{
  const ht::TetMesh mesh = perturbedCube(10);
  ASSERT_GT(ht::computeTetGeometry(mesh).volumes.minCoeff(), 0.0);
  const ht::SparseMatrix K = stiffnessOf(mesh);
  for (int axis = 0; axis < 3; ++axis)
    expectBackendsAgree(K, slabProblem(mesh, axis, 0.25));
}

TEST(HarmonicSolve, CubeLinearSolutionIsExactWithEveryBackend)
{
  // Dirichlet x on x = 0 and x = 1, natural elsewhere: the P1 solution is x itself on
  // any mesh of the box whose faces stay planar.
  const ht::TetMesh mesh = perturbedCube(12);
  const ht::SparseMatrix K = stiffnessOf(mesh);
  const Problem p = slabProblem(mesh, 0, 1e-12);
  for (ht::LinearSolver backend : availableBackends())
  {
    ht::SolveOptions options;
    options.solver = backend;
    Eigen::VectorXd x;
    ht::Status ok = ht::solveDirichlet(K, p.fixed, p.values, p.load, x, nullptr, options);
    ASSERT_TRUE(ok.ok) << ok.message;
    EXPECT_LT((x - mesh.points.col(0)).cwiseAbs().maxCoeff(), 1e-8)
      << ht::linearSolverName(backend);
  }
  // And a linear function fixed on the whole boundary.
  const Eigen::VectorXd exact =
    mesh.points.col(0) + 2 * mesh.points.col(1) - 0.5 * mesh.points.col(2);
  std::vector<char> fixed(size_t(mesh.points.rows()), 0);
  for (Eigen::Index i = 0; i < mesh.points.rows(); ++i)
    for (int d = 0; d < 3; ++d)
      if (mesh.points(i, d) < 1e-12 || mesh.points(i, d) > 1 - 1e-12)
        fixed[size_t(i)] = 1;
  for (ht::LinearSolver backend : availableBackends())
  {
    ht::SolveOptions options;
    options.solver = backend;
    Eigen::VectorXd x;
    ASSERT_TRUE(ht::solveDirichlet(K, fixed, exact, {}, x, nullptr, options).ok);
    EXPECT_LT((x - exact).cwiseAbs().maxCoeff(), 1e-8) << ht::linearSolverName(backend);
  }
}

TEST(HarmonicSolve, ZeroDataGiveZero)
{
  const ht::TetMesh mesh = perturbedCube(6);
  const ht::SparseMatrix K = stiffnessOf(mesh);
  Problem p = slabProblem(mesh, 2, 1e-12);
  p.values.setZero();
  for (ht::LinearSolver backend : availableBackends())
  {
    ht::SolveOptions options;
    options.solver = backend;
    Eigen::VectorXd x;
    ht::SolveInfo info;
    ht::Status ok = ht::solveDirichlet(K, p.fixed, p.values, p.load, x, &info, options);
    ASSERT_TRUE(ok.ok) << ht::linearSolverName(backend) << ": " << ok.message;
    EXPECT_EQ(x.cwiseAbs().maxCoeff(), 0.0) << ht::linearSolverName(backend);
  }
}

TEST(HarmonicSolve, IllPosedProblemsFailWithAMessage)
{
  const ht::TetMesh cube = ht::testing::unitCubeTets(3);
  const ht::SparseMatrix K = stiffnessOf(cube);
  const Eigen::Index n = cube.points.rows();
  // Nothing fixed: K is singular (constants are in its null space).
  for (ht::LinearSolver backend : availableBackends())
  {
    ht::SolveOptions options;
    options.solver = backend;
    Eigen::VectorXd x;
    ht::Status ok = ht::solveDirichlet(
      K, std::vector<char>(size_t(n), 0), Eigen::VectorXd::Zero(n), {}, x, nullptr, options);
    EXPECT_FALSE(ok.ok) << ht::linearSolverName(backend);
    EXPECT_NE(ok.message.find("no vertex is fixed"), std::string::npos) << ok.message;
  }

  // Two separate cubes, only the first one fixed: the second is a singular free region.
  ht::TetMesh two;
  two.points.resize(2 * n, 3);
  two.points << cube.points, cube.points.rowwise() + Eigen::RowVector3d(2, 0, 0);
  two.tets.resize(2 * cube.tets.rows(), 4);
  two.tets << cube.tets, (cube.tets.array() + int(n)).matrix();
  const ht::SparseMatrix K2 = stiffnessOf(two);
  std::vector<char> fixed(size_t(2 * n), 0);
  for (Eigen::Index i = 0; i < n; ++i)
    fixed[size_t(i)] = cube.points(i, 0) < 1e-12;
  for (ht::LinearSolver backend : availableBackends())
  {
    ht::SolveOptions options;
    options.solver = backend;
    Eigen::VectorXd x;
    ht::Status ok =
      ht::solveDirichlet(K2, fixed, Eigen::VectorXd::Zero(2 * n), {}, x, nullptr, options);
    EXPECT_FALSE(ok.ok) << ht::linearSolverName(backend);
    EXPECT_NE(ok.message.find(std::to_string(n) + " free vertices are connected to no fixed"),
      std::string::npos)
      << ok.message;
  }
}

TEST(HarmonicSolve, ReportsNonConvergenceAndMissingBackends)
{
  const ht::TetMesh mesh = perturbedCube(6);
  const ht::SparseMatrix K = stiffnessOf(mesh);
  const Problem p = slabProblem(mesh, 0, 1e-12);
  ht::SolveOptions options;
  options.solver = ht::LinearSolver::Hypre;
  options.tolerance = 1e-14;
  options.maxIterations = 1;
  Eigen::VectorXd x;
  ht::Status ok = ht::solveDirichlet(K, p.fixed, p.values, p.load, x, nullptr, options);
  EXPECT_FALSE(ok.ok);
  if (ht::linearSolverAvailable(ht::LinearSolver::Hypre))
    EXPECT_NE(ok.message.find("did not converge"), std::string::npos) << ok.message;
  else
    EXPECT_NE(ok.message.find("not compiled in"), std::string::npos) << ok.message;

  options.maxIterations = 0;
  options.tolerance = 1e-10;
  EXPECT_FALSE(ht::solveDirichlet(K, p.fixed, p.values, p.load, x, nullptr, options).ok);
  if (!ht::linearSolverAvailable(ht::LinearSolver::Cholmod))
  {
    options.solver = ht::LinearSolver::Cholmod;
    ok = ht::solveDirichlet(K, p.fixed, p.values, p.load, x, nullptr, options);
    EXPECT_NE(ok.message.find("not compiled in"), std::string::npos) << ok.message;
  }
}

TEST(HarmonicSolve, AutomaticPicksTheIterativeSolverForLargeSystemsOnly)
{
  const ht::TetMesh mesh = perturbedCube(6);
  const ht::SparseMatrix K = stiffnessOf(mesh);
  const Problem p = slabProblem(mesh, 1, 1e-12);
  Eigen::VectorXd x;
  ht::SolveInfo info;
  ASSERT_TRUE(ht::solveDirichlet(K, p.fixed, p.values, p.load, x, &info).ok);
  EXPECT_NE(info.backend, ht::LinearSolver::Hypre); // 343 vertices: a direct solve
  EXPECT_NE(info.backend, ht::LinearSolver::Automatic);
  ht::SolveOptions options;
  options.hypreMinFreeVertices = 100;
  ASSERT_TRUE(ht::solveDirichlet(K, p.fixed, p.values, p.load, x, &info, options).ok);
  EXPECT_EQ(info.backend,
    ht::linearSolverAvailable(ht::LinearSolver::Hypre) ? ht::LinearSolver::Hypre : info.backend);
  EXPECT_LT((x - mesh.points.col(1)).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(HarmonicSolve, IterativeBackendsStartFromTheGuess)
{
  const ht::TetMesh mesh = perturbedCube(8);
  const ht::SparseMatrix K = stiffnessOf(mesh);
  const Problem p = slabProblem(mesh, 2, 1e-12);
  for (ht::LinearSolver backend : { ht::LinearSolver::Hypre, ht::LinearSolver::EigenCG })
  {
    if (!ht::linearSolverAvailable(backend))
      continue;
    ht::SolveOptions options;
    options.solver = backend;
    Eigen::VectorXd cold, warm;
    ht::SolveInfo coldInfo, warmInfo;
    ASSERT_TRUE(ht::solveDirichlet(K, p.fixed, p.values, p.load, cold, &coldInfo, options).ok);
    // Started from a slightly perturbed solution, fewer iterations reach the same answer.
    Eigen::VectorXd guess = cold;
    for (Eigen::Index i = 0; i < guess.size(); ++i)
      guess[i] += 1e-6 * std::sin(double(i));
    ht::PreparedDirichlet prepared;
    ASSERT_TRUE(ht::prepareDirichlet(K, p.fixed, p.values, p.load, prepared, options).ok);
    ASSERT_TRUE(ht::setInitialGuess(prepared, guess).ok);
    ASSERT_TRUE(ht::solvePreparedDirichlet(prepared, warm, &warmInfo, options).ok)
      << ht::linearSolverName(backend);
    EXPECT_LT(warmInfo.iterations, coldInfo.iterations) << ht::linearSolverName(backend);
    EXPECT_LT((warm - cold).cwiseAbs().maxCoeff(), 1e-9) << ht::linearSolverName(backend);
    EXPECT_FALSE(ht::setInitialGuess(prepared, Eigen::VectorXd::Zero(3)).ok);
  }
}

TEST(HarmonicSolve, ConjugateGradientsReportNonConvergence)
{
  const ht::TetMesh mesh = perturbedCube(6);
  const ht::SparseMatrix K = stiffnessOf(mesh);
  const Problem p = slabProblem(mesh, 0, 1e-12);
  ht::SolveOptions options;
  options.solver = ht::LinearSolver::EigenCG;
  options.maxIterationsCG = 2;
  Eigen::VectorXd x;
  const ht::Status ok = ht::solveDirichlet(K, p.fixed, p.values, p.load, x, nullptr, options);
  EXPECT_FALSE(ok.ok);
  EXPECT_NE(ok.message.find("did not converge"), std::string::npos) << ok.message;
}
