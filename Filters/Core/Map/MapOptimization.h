// Foldover-free optimization of the whole cuboid map: the repair of the map's folds and
// of its squeeze in one principled step (docs/decisions.md, section 25).
//
// Energy. E_eps(x) = sum_t w_t f_eps(J_t) over every tet that is not flat by
// construction (FlatElements.h) and has a source volume,
//   f_eps(J) = tr(J^T J) / (3 chi^(2/3)) + lambda (det J^2 + 1) / (2 chi),
//   chi = chi(det J, eps) = (det J + sqrt(eps^2 + det J^2)) / 2,
// the regularized shape + volume energy of Garanzha et al. 2021 ("Foldover-free maps in
// 50 lines of code"). J_t maps the source tet, scaled uniformly so that the solid's
// volume equals the cuboid's, onto the parameter tet, and w_t is the tet's share of the
// source volume. At eps = 0 and det J > 0, f is MIPS (1 for a similarity) plus lambda
// times a volume term (1 for a volume-preserving map) and +infinity as det J -> 0: a
// barrier. For eps > 0 it is finite on inverted tets, so a tangled map can be optimized.
//
// Unknowns. Coordinate k of vertex i is free unless its patch mask has a patch of axis k
// (CuboidMap.h); fixed coordinates are set to exactly 0 or scales[k] and never move. So
// patch vertices slide in their face plane, border vertices along their cuboid edge
// line and corners stay, and every vertex of the mesh is an unknown: the squeeze of the
// harmonic map is removed where it is, not only around the folds.
//
// Solver. Newton's method with the Hessian of each tet projected onto the positive
// semidefinite matrices by its analytic eigensystem (f depends on |J|_F^2 and det J only:
// the eigenvectors are U M V^T for the signed SVD J = U S V^T, Smith et al. 2019,
// "Analytic eigensystems for isotropic distortion energies"), assembled on the free
// coordinates into a pattern built once. The system is solved inexactly: conjugate
// gradients preconditioned by the latest CHOLMOD factorization (Eigen's sparse LDLT
// without CHOLMOD), and a new factorization only when they do not converge in a few
// iterations. Backtracking line search with the Armijo condition; a step is feasible only
// when every boundary triangle stays positively oriented in its face (the boundary stays
// one to one onto the cuboid's surface, so that positive tets make the whole map one to
// one) and, where the phase asks, every tet stays positive. While the boundary slides its
// triangles are in the energy too, as a barrier in their face plane (the d = 2 energy at
// eps = 0):
//   g(J2) = (tr(J2^T J2) + lambda (det J2^2 + 1)) / (2 det J2),
// J2 from the source triangle (its patch scaled to the face's area), weight
// boundaryWeight in all, so that Newton's steps see the faces' walls. (Regularized like
// the tets, it let Newton aim through the walls and the line search cut every step.)
//
// Phases. (1) Untangling by eps continuation (Garanzha et al.): with D the least det J,
// eps_0 makes chi(D_0, eps_0) = initialChi; after each Newton step sigma = max(1 -
// E_after / E_before, s), mu = (1 - sigma) chi(D, eps), eps = 2 sqrt(mu (mu - D)) when
// D < mu (chi(D, eps) = mu then), else 0; s starts at minimumSigma, doubles after each
// full step (up to 0.3) and falls back after a shortened one. The boundary slides. It
// ends when no tet is non-positive, or after stallIterations steps without progress:
// fewer non-positive tets than ever, a relative energy decrease of progressDecrease in a
// step, or a full step that changed a count of more than twice the fewest; or at a step
// without progress when options.stuckCheck says so (the caller's flips clear what is left).
// (2) From a map with every tet positive: eps = 0 (the barrier energy), no step may make a
// tet non-positive, until the energy's relative decrease stays below tolerance for two
// steps; tets pressed nearly flat (pressedDeterminant) are lifted in their region first.
// A map that is already positive starts at (2). (3) Where tets stay non-positive after (1)
// (report.stalled), with polishTangled: (2) at the last eps instead, which stays fixed,
// no step adding a non-positive tet, so that the rest of the map is optimized all
// the same; should the last ones come free, the barrier energy takes over.
//
// With the environment variable HT_OPTIMIZE_TRACE set, each Newton step prints one line
// (eps, energy, step length, non-positive tets, CG iterations, factorizations, and the
// seconds of its assembly, CG and factorization) and the run its timings on stderr.
#pragma once

#include "Mesh.h"
#include "Status.h"

#include <functional>
#include <vector>

namespace ht
{
struct MapOptimizationOptions
{
  double lambda = 1.0;         // weight of the volume term
  double initialChi = 0.1;     // chi at the worst tet for the first eps
  double minimumSigma = 0.1;   // least relative decrease of chi at the worst tet per step
  double maximumSigma = 0.3;   // its cap as it doubles after full Newton steps
  int maxIterations = 200;     // Newton steps in all
  double tolerance = 1e-5;     // relative energy decrease at eps = 0 that ends the run
  int maxLineSearchHalvings = 40;
  // Newton systems are solved to this relative residual by conjugate gradients
  // preconditioned with the last factorization, and factored anew when that takes more
  // than maxConjugateGradients iterations, when the residual's rate over the first
  // quarter of them would not reach the tolerance within that many, or at once after a
  // step that needed half of them (docs/decisions.md, section 25, "Session 9").
  double newtonTolerance = 1e-2;
  int maxConjugateGradients = 20;
  // The preconditioner of those conjugate gradients. Direct: the last factorization
  // (CHOLMOD's supernodal Cholesky; its fill grows with the interior, 9.4 GB at 300k
  // vertices). Amg: a BoomerAMG hierarchy of the unknowns' coordinates (SystemsAmg.h),
  // memory linear in the mesh; an earlier system's hierarchy serves while CG needs at
  // most twice the iterations it needed on its own system (and the rate rule), else one
  // is set up anew and given up to maxAmgIterations; a system that not even a fresh one
  // solves is factored (report.amgUnconverged). Automatic: Amg when hypre is built in,
  // the system has at least amgMinUnknowns free coordinates and its factorization would
  // cost more than amgMinFactorFlops (CHOLMOD's symbolic analysis of the first system;
  // armadillo: 6.1e10 at 95k vertices, 7.3e12 at 300k), else Direct (docs/decisions.md,
  // section 25, "Session 12").
  enum class NewtonSolver
  {
    Automatic,
    Direct,
    Amg
  };
  NewtonSolver newtonSolver = NewtonSolver::Automatic;
  int amgMinUnknowns = 150000;
  double amgMinFactorFlops = 2e11;
  int maxAmgIterations = 200;
  // Weight of the boundary triangles' barrier in their faces (against the tets' total of
  // 1) while the boundary slides: it keeps Newton's steps off the faces' walls.
  double boundaryWeight = 0.1;
  // An untangling phase ends after stallIterations steps without progress (phase (1)
  // above; progressDecrease: the relative energy decrease of a step that is progress).
  int stallIterations = 15;
  double progressDecrease = 1e-2;
  // Before phase (2), where tets have det J below pressedDeterminant (the volume ratio;
  // 1e-3 is the least one a map should have): the tets within pressedRings rings of them
  // are optimized alone at eps = 0 first, the rest held, then the whole map; only where
  // that region is less than half the tets (else it is the whole map's work anyway); its
  // steps do not count against the whole map's maxIterations. 0: off.
  double pressedDeterminant = 1e-3;
  int pressedRings = 3;
  // Optional, for the whole map's untangling: called with the map after each step that
  // made no progress (below) while tets are non-positive; true ends the untangling there
  // (report.endedByStuckCheck), e.g. when the caller's flips clear what is left.
  std::function<bool(const Points&)> stuckCheck;
  // Where tets stay inverted after phase (2): optimize the rest at the last eps (phase 3
  // with them allowed). Off, the map is returned as (2) left it: the caller flips first.
  bool polishTangled = true;
  // Optimize only the boundary's map on the cuboid's faces: its triangles' barrier energy
  // (the d = 2 energy at eps = 0, weight 1), the interior vertices held and no tet in the
  // energy; from a one-to-one boundary, to its optimum (phase (2) alone). The stage before
  // the solid's optimization (Bijectivity.h); report.tets is 0 and the tets' figures are
  // the input's.
  bool surfaceOnly = false;
  // #V flags or empty: vertices whose every coordinate stays where it is, and tets and
  // boundary triangles with only such vertices left out of the energy. A local solve: the
  // rest of the map held, the region between optimized on its own (Bijectivity.h, the
  // local untangling), its eps from its own worst tet.
  std::vector<char> held;
  // Seconds the optimization may take (0: no limit). No Newton step starts after it: the
  // map is returned as the last step left it (report.timedOut), with every promise of
  // optimizeMap kept, so a batch job gets the best map it had time for.
  double timeLimitSeconds = 0;
};

struct MapOptimizationReport
{
  int tets = 0;             // tets in the energy
  int excludedTets = 0;     // flat by construction or of zero source volume: not in it
  int freeVariables = 0;    // free coordinates
  int iterations = 0;       // Newton steps taken
  int iterationsToUntangle = -1; // steps until no tet was inverted or flat (-1: never)
  int factorizations = 0;
  int conjugateGradients = 0; // iterations of the preconditioned CG, all steps
  int amgSetups = 0;          // hierarchies set up (NewtonSolver::Amg)
  int amgUnconverged = 0;     // steps whose system a fresh hierarchy did not solve in maxAmgIterations
  double energyBefore = 0, energyAfter = 0; // E_0 (at eps = 0; infinite when tangled)
  double minJacobianBefore = 0, minJacobianAfter = 0; // least det J over the energy's tets
  int nonPositiveBefore = 0, nonPositiveAfter = 0;    // tets with det J <= 0 (floating point)
  double finalEpsilon = 0;
  bool stalled = false;     // no step decreased the energy
  bool timedOut = false;    // stopped by timeLimitSeconds
  // The pressed tets' region before phase (2) (pressedDeterminant): tets below it, tets in
  // the region, its Newton steps (in iterations too) and seconds; 0 when not needed.
  int pressedTets = 0, pressedRegionTets = 0, pressedIterations = 0;
  double pressedSeconds = 0;
  int stuckChecks = 0;          // calls of options.stuckCheck
  bool endedByStuckCheck = false;
  double assemblySeconds = 0, factorSeconds = 0, lineSearchSeconds = 0, seconds = 0; // factorSeconds: factorizations and CG
};

// mesh: #V points, #T positively oriented tets (the source solid); masks: #V patch masks
// (Mesh.h); scales: c0, c1, c2 > 0; boundaryTriangles: #F by 3 outward boundary triangles
// with tet-mesh indices, patchOfTriangle: #F patch of each (one common patch bit of its
// three vertices); parameter: #V by 3, in: a map whose boundary is one to one onto the
// cuboid's surface (embedBoundaryBijectively), out: the optimized map. The result keeps
// every fixed coordinate exactly, every boundary triangle positive in its face, and never
// has more non-positive tets than the input. Fails on mismatched sizes, a boundary
// triangle folded in its face on input, or cancellation (parameter then unchanged).
Status optimizeMap(const TetMesh& mesh, const std::vector<unsigned char>& masks,
  const Eigen::Vector3d& scales, const Triangles& boundaryTriangles,
  const std::vector<int>& patchOfTriangle, Points& parameter, MapOptimizationReport& report,
  const MapOptimizationOptions& options = {}, const ProgressCallback& progress = {});

// The energy density f_eps(J) above, its gradient dF (3 by 3, df/dJ) and the projected
// Hessian H (9 by 9 on J's entries in column-major order), for tests. eps = 0 and
// det J <= 0 give +infinity. projected = false gives the exact Hessian.
double mapEnergyDensity(const Eigen::Matrix3d& J, double eps, double lambda,
  Eigen::Matrix3d* dF = nullptr, Eigen::Matrix<double, 9, 9>* H = nullptr, bool projected = true);

// The d = 2 energy (tr(J2^T J2) + lambda (det J2^2 + 1)) / (2 chi(det J2, eps)); at eps = 0
// the boundary triangles' barrier g(J2) above (det J2 <= 0: +infinity). Its gradient and
// its Hessian on J2's entries in column-major order, for tests.
double boundaryEnergyDensity(const Eigen::Matrix2d& J, double eps, double lambda,
  Eigen::Matrix2d* dF = nullptr, Eigen::Matrix4d* H = nullptr, bool projected = true);
}
