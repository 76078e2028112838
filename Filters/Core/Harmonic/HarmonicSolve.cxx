#include "HarmonicSolve.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>

#ifdef HT_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#ifdef HT_HAVE_HYPRE
#define OMPI_SKIP_MPICXX 1 // MPI's C interface only: no MPI C++ library to link
#define MPICH_SKIP_MPICXX 1
#include "HypreRuntime.h"
#include "HypreSystem.h"

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <HYPRE_utilities.h>
#include <mpi.h>

#include <cstdlib>
#include <mutex>
#endif

namespace ht
{
namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The free block K_ff as a full symmetric CSR matrix (so it is its own CSC too), columns
// sorted, and the right side b_f = load_f - K_fd values_d.
struct FreeSystem
{
  int size = 0;
  std::vector<int> rowStart, columns;
  std::vector<double> entries;
  Eigen::VectorXd rhs;
  Eigen::VectorXd guess;          // the iterative start, empty for zero
  std::vector<char> touchesFixed; // row has a nonzero coupling to a fixed vertex

  Eigen::Map<const SparseMatrix> matrix() const
  {
    return { size, size, Eigen::Index(entries.size()), rowStart.data(), columns.data(),
      entries.data() };
  }
};

// freeIndex: #V, the row of each free vertex, -1 on fixed ones.
void extractFreeSystem(const SparseMatrix& stiffness, const std::vector<int>& freeIndex,
  int freeCount, const Eigen::VectorXd& values, const Eigen::VectorXd& load, FreeSystem& system)
{
  const Eigen::Index n = stiffness.rows();
  system.size = freeCount;
  system.rhs = Eigen::VectorXd::Zero(freeCount);
  system.touchesFixed.assign(size_t(freeCount), 0);
  system.rowStart.assign(size_t(freeCount) + 1, 0);
  system.columns.clear();
  system.entries.clear();
  system.columns.reserve(size_t(stiffness.nonZeros()));
  system.entries.reserve(size_t(stiffness.nonZeros()));
  const bool hasLoad = load.size() == n;
  // Column i of the symmetric K is row i; free indices grow with the vertex index, so
  // the sorted rows of a column stay sorted.
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const int r = freeIndex[size_t(i)];
    if (r < 0)
      continue;
    double b = hasLoad ? load[i] : 0.0;
    for (SparseMatrix::InnerIterator it(stiffness, i); it; ++it)
    {
      const int c = freeIndex[size_t(it.row())];
      if (c >= 0)
      {
        system.columns.push_back(c);
        system.entries.push_back(it.value());
      }
      else
      {
        b -= it.value() * values[it.row()];
        if (it.value() != 0)
          system.touchesFixed[size_t(r)] = 1;
      }
    }
    system.rhs[r] = b;
    system.rowStart[size_t(r) + 1] = int(system.columns.size());
  }
}

// Free vertices not connected (through nonzero couplings) to any fixed vertex: their
// block of K_ff is singular, so no backend can give a unique solution there.
int countUnanchoredFreeVertices(const FreeSystem& system)
{
  std::vector<char> reached(system.touchesFixed);
  std::vector<int> stack;
  for (int r = 0; r < system.size; ++r)
    if (reached[size_t(r)])
      stack.push_back(r);
  while (!stack.empty())
  {
    const int r = stack.back();
    stack.pop_back();
    for (int k = system.rowStart[size_t(r)]; k < system.rowStart[size_t(r) + 1]; ++k)
    {
      const int c = system.columns[size_t(k)];
      if (!reached[size_t(c)] && system.entries[size_t(k)] != 0)
      {
        reached[size_t(c)] = 1;
        stack.push_back(c);
      }
    }
  }
  return int(std::count(reached.begin(), reached.end(), 0));
}

template <typename Factorization>
Status solveDirect(
  const FreeSystem& system, Eigen::VectorXd& x, SolveInfo& info, Clock::time_point start)
{
  Factorization solver;
  solver.compute(system.matrix());
  if (solver.info() != Eigen::Success)
    return Status::failure("the free block is not positive definite (degenerate tets?)");
  info.setupSeconds = secondsSince(start);
  x = solver.solve(system.rhs);
  if (solver.info() != Eigen::Success)
    return Status::failure("the linear solve failed");
  return Status::success();
}

// Conjugate gradients with the diagonal preconditioner on the full symmetric free block;
// stops at ||K_ff x_f - b_f|| / ||b_f|| <= tolerance (Eigen's rule, as hypre's with
// HYPRE_PCGSetTwoNorm). Pure Eigen on the calling thread: safe beside a hypre solve.
Status solveConjugateGradients(const FreeSystem& system, const SolveOptions& options,
  Eigen::VectorXd& x, SolveInfo& info, Clock::time_point start)
{
  Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(options.tolerance);
  cg.setMaxIterations(options.maxIterationsCG);
  cg.compute(system.matrix());
  info.setupSeconds = secondsSince(start);
  if (system.guess.size() == system.size)
    x = cg.solveWithGuess(system.rhs, system.guess);
  else
    x = cg.solve(system.rhs);
  info.iterations = int(cg.iterations());
  if (cg.info() != Eigen::Success)
    return Status::failure("conjugate gradients did not converge: relative residual " +
      std::to_string(cg.error()) + " after " + std::to_string(cg.iterations()) +
      " iterations");
  return Status::success();
}

#ifdef HT_HAVE_HYPRE
// Destroys hypre objects on every return path (the solvers before the system).
struct HypreObjects
{
  HypreSystem system;
  HYPRE_Solver pcg = nullptr, amg = nullptr;
  ~HypreObjects()
  {
    if (pcg)
      HYPRE_ParCSRPCGDestroy(pcg);
    if (amg)
      HYPRE_BoomerAMGDestroy(amg);
    system.release();
    HYPRE_ClearAllErrors();
  }
};

std::string shortNumber(double x)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

// PCG preconditioned by one BoomerAMG V-cycle. The defaults (AmgOptions) were measured
// with bench/solver_bench on armadillo (93k vertices, slab Dirichlet sets; CPU seconds of
// u + v + w at tolerance 1e-10, shared 2-core machine, best of 3-4):
//   aggressive coarsening levels 0 / 1 / 2:  2.57 / 1.30 / 1.91 s (15 / 23 / 35 iterations;
//                                            operator complexity 1.98 / 1.12 / 1.08)
//   strong threshold 0.25 / 0.5 (1 level):   1.30 / 1.92 s
//   smoother l1-GS (default) / hybrid sym. GS (6) / Chebyshev (16): 1.30 / 1.48 / 1.64 s
//   aggressive interpolation multipass (4) / 2-stage ext+i (5, 6): 1.55 / 2.48, 2.39 s
//   PMIS + ext+e (8, 18) / HMIS + ext+i (10, 6): 1.44 / 1.63 s (25 / 23 iterations)
// The free vertices keep the order of the matrix given. TetGen's order is not local
// (consecutive vertices of armadillo are 40x farther apart than in Morton order), and
// solveHarmonicForms renumbers along a Morton curve first (SpatialOrder.h): on the
// pipeline's armadillo mesh (95,792 vertices, real partition) u + v + w took 1.19 s in
// TetGen's order and 0.84 s in Morton order (setup 0.20 -> 0.12 s per system).
// One hierarchy for the three systems does not pay (same mesh, bench/solver_bench's
// numbers in docs/decisions.md): the hierarchy of u preconditioning v and w took 140-175
// PCG iterations instead of 23-24, the Neumann matrix K + eps diag(K) 64-105.
// Accuracy: max |x - x_cholmod| was 4-7x the tolerance (93k and 297k vertices) and up to
// 21x with dominant-axis patches; the default 1e-12 is chosen by the inverted tets of the
// map (SolveOptions::tolerance). Cheaper setups measured on the pipeline's armadillo
// (95,203 vertices, Morton order, 1e-10, load 2.8-3.3, s for u + v + w, min of 5):
// defaults 0.84-0.87; pmax 3 0.88; aggressive P at most 3-4 entries 0.85; with pmax 3 too
// 0.85; ext+i MM (17) with pmax 3 0.86; 2 aggressive levels with 4-entry P 1.04 (31-38
// iterations), with 2 paths 1.00; HMIS 1.61 and truncation 0.1 0.98 (load 3.8); a
// coarsest level of up to 200 rows 1.25: none pays, the setups stay about 0.11-0.13 s.
Status solveHypre(const FreeSystem& system, const SolveOptions& options, Eigen::VectorXd& x,
  SolveInfo& info, Clock::time_point start)
{
  HypreRuntime& runtime = HypreRuntime::instance();
  if (!runtime.error().empty())
    return Status::failure(runtime.error());
  std::lock_guard<std::mutex> lock(runtime.mutex());
  static_assert(sizeof(HYPRE_Real) == sizeof(double), "hypre must use double precision");

  HypreObjects h;
  std::vector<HYPRE_Int> rowSizes(size_t(system.size));
  for (int r = 0; r < system.size; ++r)
    rowSizes[size_t(r)] = system.rowStart[size_t(r) + 1] - system.rowStart[size_t(r)];
  std::vector<HYPRE_BigInt> columns(system.columns.begin(), system.columns.end());
  const Eigen::VectorXd start0 =
    system.guess.size() == system.size ? system.guess : Eigen::VectorXd::Zero(system.size);
  if (!h.system.assemble(system.size, rowSizes.data(), columns.data(), system.entries.data(), system.rhs.data(),
        start0.data()))
    return Status::failure("hypre could not assemble the free block");
  HYPRE_ParCSRMatrix A = h.system.matrix();
  HYPRE_ParVector b = h.system.rhs(), solution = h.system.solution();

  const AmgOptions& amg = options.amg;
  HYPRE_BoomerAMGCreate(&h.amg);
  HYPRE_BoomerAMGSetPrintLevel(h.amg, 0);
  HYPRE_BoomerAMGSetCoarsenType(h.amg, amg.coarsening);
  HYPRE_BoomerAMGSetInterpType(h.amg, amg.interpolation);
  HYPRE_BoomerAMGSetPMaxElmts(h.amg, amg.maxInterpolationElements);
  HYPRE_BoomerAMGSetStrongThreshold(h.amg, amg.strongThreshold);
  HYPRE_BoomerAMGSetAggNumLevels(h.amg, amg.aggressiveLevels);
  HYPRE_BoomerAMGSetAggInterpType(h.amg, amg.aggressiveInterpolation);
  if (amg.relaxation >= 0)
    HYPRE_BoomerAMGSetRelaxType(h.amg, amg.relaxation);
  HYPRE_BoomerAMGSetTruncFactor(h.amg, amg.truncation);
  HYPRE_BoomerAMGSetAggPMaxElmts(h.amg, amg.aggressiveMaxElements);
  HYPRE_BoomerAMGSetAggTruncFactor(h.amg, amg.aggressiveTruncation);
  HYPRE_BoomerAMGSetNumPaths(h.amg, amg.numPaths);
  HYPRE_BoomerAMGSetMaxCoarseSize(h.amg, amg.maxCoarseSize);
  HYPRE_BoomerAMGSetNumSweeps(h.amg, 1);
  HYPRE_BoomerAMGSetMaxIter(h.amg, 1); // one V-cycle per PCG step
  HYPRE_BoomerAMGSetTol(h.amg, 0.0);

  HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &h.pcg);
  HYPRE_ParCSRPCGSetTol(h.pcg, options.tolerance);
  HYPRE_ParCSRPCGSetAbsoluteTol(h.pcg, 0.0);
  HYPRE_ParCSRPCGSetMaxIter(h.pcg, options.maxIterations);
  HYPRE_ParCSRPCGSetTwoNorm(h.pcg, 1); // ||r|| / ||b|| in the 2-norm, as reported
  HYPRE_ParCSRPCGSetPrintLevel(h.pcg, 0);
  HYPRE_ParCSRPCGSetPrecond(h.pcg, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, h.amg);
  HYPRE_ParCSRPCGSetup(h.pcg, A, b, solution);
  if (HYPRE_GetError() & ~HYPRE_ERROR_CONV)
    return Status::failure("the hypre AMG setup failed (the free block may be singular)");
  info.setupSeconds = secondsSince(start);
  HYPRE_ParCSRPCGSolve(h.pcg, A, b, solution);
  HYPRE_Int iterations = 0;
  HYPRE_Real finalResidual = 0;
  HYPRE_ParCSRPCGGetNumIterations(h.pcg, &iterations);
  HYPRE_ParCSRPCGGetFinalRelativeResidualNorm(h.pcg, &finalResidual);
  info.iterations = int(iterations);
  x.resize(system.size);
  h.system.getSolution(x.data());
  if (HYPRE_GetError() & ~HYPRE_ERROR_CONV)
    return Status::failure("the hypre PCG solve failed");
  if (!(finalResidual <= options.tolerance))
    return Status::failure("hypre PCG did not converge: relative residual " +
      shortNumber(finalResidual) + " after " + std::to_string(iterations) +
      " iterations (tolerance " + shortNumber(options.tolerance) + ")");
  return Status::success();
}
#endif

LinearSolver chooseBackend(const SolveOptions& options, int freeCount)
{
  if (options.solver != LinearSolver::Automatic)
    return options.solver;
  if (linearSolverAvailable(LinearSolver::Hypre) && freeCount >= options.hypreMinFreeVertices)
    return LinearSolver::Hypre;
  if (linearSolverAvailable(LinearSolver::Cholmod))
    return LinearSolver::Cholmod;
  return LinearSolver::EigenLDLT;
}
}

const char* linearSolverName(LinearSolver solver)
{
  switch (solver)
  {
    case LinearSolver::Automatic:
      return "automatic";
    case LinearSolver::Hypre:
      return "hypre";
    case LinearSolver::Cholmod:
      return "cholmod";
    case LinearSolver::EigenLDLT:
      return "eigen-ldlt";
    case LinearSolver::EigenCG:
      return "eigen-cg";
  }
  return "invalid";
}

bool linearSolverAvailable(LinearSolver solver)
{
  switch (solver)
  {
    case LinearSolver::Automatic:
    case LinearSolver::EigenLDLT:
    case LinearSolver::EigenCG:
      return true;
    case LinearSolver::Hypre:
#ifdef HT_HAVE_HYPRE
      return true;
#else
      return false;
#endif
    case LinearSolver::Cholmod:
#ifdef HT_HAVE_CHOLMOD
      return true;
#else
      return false;
#endif
  }
  return false;
}

struct PreparedDirichlet::Data
{
  Status status;
  LinearSolver backend = LinearSolver::Automatic;
  int freeCount = 0;
  std::vector<int> freeIndex; // #V, -1 on fixed vertices
  Eigen::VectorXd values;     // #V, the solution on fixed vertices
  FreeSystem system;
  double seconds = 0;
};

Status prepareDirichlet(const SparseMatrix& stiffness, const std::vector<char>& isFixed,
  const Eigen::VectorXd& values, const Eigen::VectorXd& load, PreparedDirichlet& prepared,
  const SolveOptions& options)
{
  const auto start = Clock::now();
  prepared.data = std::make_shared<PreparedDirichlet::Data>();
  PreparedDirichlet::Data& d = *prepared.data;
  auto fail = [&](const std::string& message) {
    d.status = Status::failure(message);
    d.seconds = secondsSince(start);
    return d.status;
  };
  const Eigen::Index n = stiffness.rows();
  if (stiffness.cols() != n || Eigen::Index(isFixed.size()) != n || values.size() != n ||
    (load.size() != 0 && load.size() != n))
    return fail("solveDirichlet: sizes of the matrix, the fixed flags, the values "
                "and the load disagree");
  d.freeIndex.assign(size_t(n), -1);
  for (Eigen::Index i = 0; i < n; ++i)
    if (!isFixed[size_t(i)])
      d.freeIndex[size_t(i)] = d.freeCount++;
  if (d.freeCount == n)
    return fail("solveDirichlet: no vertex is fixed, the problem has no unique solution");
  for (Eigen::Index i = 0; i < n; ++i)
    if (isFixed[size_t(i)] && !std::isfinite(values[i]))
      return fail("solveDirichlet: a fixed value is not finite");
  d.backend = chooseBackend(options, d.freeCount);
  if (!linearSolverAvailable(d.backend))
    return fail(std::string("solveDirichlet: the ") + linearSolverName(d.backend) +
      " backend is not compiled in");
  if ((d.backend == LinearSolver::Hypre && !(options.tolerance > 0 && options.maxIterations > 0)) ||
    (d.backend == LinearSolver::EigenCG && !(options.tolerance > 0 && options.maxIterationsCG > 0)))
    return fail("solveDirichlet: the iterative tolerance and iteration limit must be positive");
  d.values = values;
  for (Eigen::Index i = 0; i < n; ++i)
    if (!isFixed[size_t(i)])
      d.values[i] = 0;
  if (d.freeCount > 0)
  {
    extractFreeSystem(stiffness, d.freeIndex, d.freeCount, values, load, d.system);
    if (!d.system.rhs.allFinite() ||
      !Eigen::Map<const Eigen::VectorXd>(
        d.system.entries.data(), Eigen::Index(d.system.entries.size()))
         .allFinite())
      return fail("solveDirichlet: the load or the matrix is not finite");
    const int unanchored = countUnanchoredFreeVertices(d.system);
    if (unanchored > 0)
      return fail("solveDirichlet: " + std::to_string(unanchored) +
        " free vertices are connected to no fixed vertex, the problem has no unique solution");
  }
  d.status = Status::success();
  d.seconds = secondsSince(start);
  return d.status;
}

Status setInitialGuess(PreparedDirichlet& prepared, const Eigen::VectorXd& guess)
{
  if (!prepared.data)
    return Status::failure("setInitialGuess: the problem was not prepared");
  PreparedDirichlet::Data& d = *prepared.data;
  if (guess.size() != Eigen::Index(d.freeIndex.size()))
    return Status::failure("setInitialGuess: one value per vertex is needed");
  if (!guess.allFinite())
    return Status::failure("setInitialGuess: the guess is not finite");
  d.system.guess.resize(d.freeCount);
  for (size_t i = 0; i < d.freeIndex.size(); ++i)
    if (d.freeIndex[i] >= 0)
      d.system.guess[d.freeIndex[i]] = guess[Eigen::Index(i)];
  return Status::success();
}

Status solvePreparedDirichlet(const PreparedDirichlet& prepared, Eigen::VectorXd& solution,
  SolveInfo* info, const SolveOptions& options, bool preparedAhead)
{
  const auto start = Clock::now();
  SolveInfo local;
  SolveInfo& report = info ? *info : local;
  report = SolveInfo();
  if (!prepared.data)
    return Status::failure("solveDirichlet: the problem was not prepared");
  const PreparedDirichlet::Data& d = *prepared.data;
  report.prepareSeconds = d.seconds;
  report.preparedAhead = preparedAhead;
  // Times as if the preparation had run inside this call, unless it ran ahead.
  const auto origin =
    preparedAhead ? start : start - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(d.seconds));
  if (!d.status)
    return d.status;
  const FreeSystem& system = d.system;
  const LinearSolver backend = d.backend;
  const Eigen::Index n = Eigen::Index(d.freeIndex.size());
  solution = d.values;
  report.backend = backend;
  report.freeVertices = d.freeCount;
  if (d.freeCount == 0)
  {
    report.seconds = secondsSince(origin);
    return Status::success();
  }

  Eigen::VectorXd x;
  Status ok;
  switch (backend)
  {
    case LinearSolver::Hypre:
      report.solver = "hypre-boomeramg-pcg";
#ifdef HT_HAVE_HYPRE
      ok = solveHypre(system, options, x, report, origin);
#endif
      break;
    case LinearSolver::Cholmod:
      report.solver = "cholmod-supernodal";
#ifdef HT_HAVE_CHOLMOD
      ok = solveDirect<Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Upper>>(
        system, x, report, origin);
#endif
      break;
    case LinearSolver::EigenCG:
      report.solver = "eigen-cg-jacobi";
      ok = solveConjugateGradients(system, options, x, report, origin);
      break;
    default:
      report.solver = "eigen-simplicial-ldlt";
      ok = solveDirect<Eigen::SimplicialLDLT<SparseMatrix, Eigen::Upper>>(system, x, report, origin);
      break;
  }
  if (!ok)
    return Status::failure("solveDirichlet (" + std::string(report.solver) + "): " + ok.message);
  if (!x.allFinite())
    return Status::failure(
      "solveDirichlet (" + std::string(report.solver) + "): the solution is not finite");
  for (Eigen::Index i = 0; i < n; ++i)
    if (d.freeIndex[size_t(i)] >= 0)
      solution[i] = x[d.freeIndex[size_t(i)]];

  const double scale = system.rhs.norm();
  const double residual = (system.matrix() * x - system.rhs).norm();
  report.relativeResidual = scale > 0 ? residual / scale : residual;
  report.seconds = secondsSince(origin);
  return Status::success();
}

Status solveDirichlet(const SparseMatrix& stiffness, const std::vector<char>& isFixed,
  const Eigen::VectorXd& values, const Eigen::VectorXd& load, Eigen::VectorXd& solution,
  SolveInfo* info, const SolveOptions& options)
{
  PreparedDirichlet prepared;
  prepareDirichlet(stiffness, isFixed, values, load, prepared, options);
  return solvePreparedDirichlet(prepared, solution, info, options);
}
}
