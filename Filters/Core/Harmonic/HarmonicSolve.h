// Dirichlet problems for the stiffness matrix K, with the fixed rows eliminated
// (not penalized): find x with x_i = fixedValue_i on fixed vertices and
// (K x)_i = load_i on the others. Free boundary vertices get the natural (zero
// Neumann) condition of the FEM discretization.
//
// Backends for the free block K_ff x_f = b_f (symmetric positive definite):
//   Hypre     BoomerAMG-preconditioned conjugate gradients (hypre, when built with it);
//             iterative: stops at ||K_ff x_f - b_f|| / ||b_f|| <= tolerance.
//   Cholmod   supernodal Cholesky (SuiteSparse CHOLMOD, when built with it).
//   EigenLDLT Eigen's SimplicialLDLT (always available; slow on large meshes).
//   EigenCG   Eigen's conjugate gradients with the diagonal preconditioner, one thread
//             (always available; no hypre call, so it may run beside a hypre solve:
//             solveHarmonicForms solves w with it on the second core); iterative, with
//             the same stopping rule as Hypre. Never picked by Automatic.
//   Automatic Hypre above hypreMinFreeVertices free vertices, else Cholmod, else EigenLDLT.
#pragma once

#include "CotangentStiffness.h"
#include "Status.h"

#include <memory>
#include <vector>

namespace ht
{
enum class LinearSolver
{
  Automatic,
  Hypre,
  Cholmod,
  EigenLDLT,
  EigenCG
};

// "automatic", "hypre", "cholmod", "eigen-ldlt", "eigen-cg".
const char* linearSolverName(LinearSolver solver);
// Whether the backend was compiled in (Automatic and EigenLDLT always are).
bool linearSolverAvailable(LinearSolver solver);

// BoomerAMG knobs (advanced; the defaults are measured for P1 Laplacians of tet meshes,
// see HarmonicSolve.cxx). Enumerations are hypre's own codes.
struct AmgOptions
{
  double strongThreshold = 0.25;
  int aggressiveLevels = 1; // levels of aggressive coarsening from the finest
  int coarsening = 8;       // 8: PMIS (10: HMIS)
  int interpolation = 18;   // 18: extended+e, matrix-matrix form (6: extended+i)
  int maxInterpolationElements = 4;
  int aggressiveInterpolation = 4; // 4: multipass
  int relaxation = -1;             // -1: hypre's default (l1 Gauss-Seidel forward/backward)
  double truncation = 0;           // interpolation truncation factor (0: none)
  int aggressiveMaxElements = 0;   // entries per row of the aggressive (multipass) P; 0: all
  double aggressiveTruncation = 0; // truncation factor of the aggressive P (0: none)
  int numPaths = 1;                // paths for a strong connection in aggressive coarsening
  int maxCoarseSize = 9;           // coarsest level at most this many rows (hypre's default)
};

struct SolveOptions
{
  LinearSolver solver = LinearSolver::Automatic;
  // Iterative backends: relative residual ||K_ff x_f - b_f|| / ||b_f|| to reach. Chosen by
  // its effect on the map, not the residual: the loosest tolerance whose map has the
  // direct solve's inverted tets on every real mesh (docs/decisions.md, section 22).
  double tolerance = 1e-12;
  int maxIterations = 200; // Hypre's PCG
  int maxIterationsCG = 20000; // EigenCG (Jacobi needs hundreds to thousands)
  // Automatic picks Hypre from this many free vertices on; smaller systems stay direct
  // (exact, milliseconds). Where the backends cross: docs/decisions.md, section 20.
  int hypreMinFreeVertices = 5000;
  AmgOptions amg;
};

struct SolveInfo
{
  // "hypre-boomeramg-pcg", "cholmod-supernodal", "eigen-simplicial-ldlt" or "eigen-cg-jacobi".
  const char* solver = "";
  LinearSolver backend = LinearSolver::Automatic; // the backend that ran
  int iterations = 0;                             // PCG iterations (0 for direct backends)
  int freeVertices = 0;
  double relativeResidual = 0; // ||K_ff x_f - b_f|| / ||b_f||
  double setupSeconds = 0;     // free-block extraction, checks, factorization / AMG setup
  double seconds = 0;          // the whole call
  // Of seconds: the checks and the free-block extraction (prepareDirichlet). Not counted
  // in seconds when the problem was prepared ahead (on another thread, see below).
  double prepareSeconds = 0;
  bool preparedAhead = false;
  // Solved on another thread beside other solves (solveHarmonicForms' w): seconds is then
  // the wall time it added after the others had finished, ownSeconds its own wall time.
  bool overlapped = false;
  double ownSeconds = 0;
};

// stiffness: #V by #V, symmetric; isFixed: #V flags; values: #V, read on fixed vertices
// only; load: #V or empty (zero), read on free vertices only. solution: #V.
// Fails when nothing is fixed, when a region of free vertices touches no fixed vertex
// (the free block is singular), on non-finite input, when the requested backend is not
// compiled in, or when the iterative backend does not reach the tolerance.
Status solveDirichlet(const SparseMatrix& stiffness, const std::vector<char>& isFixed,
  const Eigen::VectorXd& values, const Eigen::VectorXd& load, Eigen::VectorXd& solution,
  SolveInfo* info = nullptr, const SolveOptions& options = {});

// solveDirichlet in two steps: prepareDirichlet does the checks and extracts the free
// block (no solver call: it may run on another thread while a solve runs, which is how
// solveHarmonicForms uses the second core), solvePreparedDirichlet solves it. The
// stiffness must outlive neither: the prepared problem holds its own copy of the block.
struct PreparedDirichlet
{
  struct Data;
  std::shared_ptr<Data> data;
};
Status prepareDirichlet(const SparseMatrix& stiffness, const std::vector<char>& isFixed,
  const Eigen::VectorXd& values, const Eigen::VectorXd& load, PreparedDirichlet& prepared,
  const SolveOptions& options = {});
// The iterative backend's starting point (#V; read on free vertices; the direct backends
// ignore it). Without one it starts from zero on the free vertices.
Status setInitialGuess(PreparedDirichlet& prepared, const Eigen::VectorXd& guess);
// preparedAhead: report the preparation as overlapped (not in SolveInfo::seconds).
Status solvePreparedDirichlet(const PreparedDirichlet& prepared, Eigen::VectorXd& solution,
  SolveInfo* info = nullptr, const SolveOptions& options = {}, bool preparedAhead = false);
}
