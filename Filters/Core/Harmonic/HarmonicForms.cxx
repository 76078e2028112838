#include "HarmonicForms.h"

#include "SpatialOrder.h"

#include <chrono>
#include <future>
#include <string>

namespace ht
{
namespace
{
Status checkPatches(const std::vector<unsigned char>& masks, int onePatch, int zeroPatch)
{
  bool hasOne = false, hasZero = false;
  for (unsigned char m : masks)
  {
    const bool one = m & (1u << onePatch), zero = m & (1u << zeroPatch);
    if (one && zero)
      return Status::failure(std::string("a vertex lies on both the ") + patchName(onePatch) +
        " and the " + patchName(zeroPatch) + " patch");
    hasOne |= one;
    hasZero |= zero;
  }
  if (!hasOne || !hasZero)
    return Status::failure(std::string("the ") + patchName(hasOne ? zeroPatch : onePatch) +
      " patch has no vertex");
  return Status::success();
}

// The Dirichlet data of a coordinate: 1 on onePatch, 0 on zeroPatch.
void coordinateProblem(const std::vector<unsigned char>& patchMasks, int onePatch,
  int zeroPatch, std::vector<char>& fixed, Eigen::VectorXd& values)
{
  const Eigen::Index n = Eigen::Index(patchMasks.size());
  fixed.assign(size_t(n), 0);
  values = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const unsigned char m = patchMasks[size_t(i)];
    if (m & (1u << onePatch))
    {
      fixed[size_t(i)] = 1;
      values[i] = 1.0;
    }
    else if (m & (1u << zeroPatch))
      fixed[size_t(i)] = 1;
  }
}
}

Status solveHarmonicCoordinate(const TetMesh& mesh, const SparseMatrix& stiffness,
  const std::vector<unsigned char>& patchMasks, int onePatch, int zeroPatch,
  Eigen::VectorXd& potential, SolveInfo* info, const SolveOptions& options)
{
  if (Eigen::Index(patchMasks.size()) != mesh.points.rows())
    return Status::failure("the patch masks do not match the mesh's vertex count");
  Status ok = checkPatches(patchMasks, onePatch, zeroPatch);
  if (!ok)
    return ok;
  std::vector<char> fixed;
  Eigen::VectorXd values;
  coordinateProblem(patchMasks, onePatch, zeroPatch, fixed, values);
  return solveDirichlet(stiffness, fixed, values, Eigen::VectorXd(), potential, info, options);
}

Status solveHarmonicForms(const TetMesh& mesh, const std::vector<unsigned char>& patchMasks,
  HarmonicForms& forms, const ProgressCallback& progress, const HarmonicFormsOptions& options)
{
  const Eigen::Index n = mesh.points.rows();
  if (n == 0 || mesh.tets.rows() == 0)
    return Status::failure("the tet mesh is empty");
  if (Eigen::Index(patchMasks.size()) != n)
    return Status::failure("the patch masks do not match the mesh's vertex count");
  for (int p = 0; p < PatchCount; p += 2)
  {
    Status ok = checkPatches(patchMasks, p, p + 1);
    if (!ok)
      return ok;
  }
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    for (int c = 0; c < 4; ++c)
      if (mesh.tets(t, c) < 0 || mesh.tets(t, c) >= n)
        return Status::failure("a tetrahedron has a vertex index out of range");
  if (!reportProgress(progress, 0.0, "assemble stiffness"))
    return Status::failure("cancelled");
  const auto start = std::chrono::steady_clock::now();
  // Everything below runs on the mesh renumbered along a Morton curve (SpatialOrder.h):
  // the assembly and the AMG solves are faster in that order. The potentials are put
  // back in the mesh's own order at the end.
  std::vector<int> newIndex;
  const std::vector<int> order = mortonOrder(mesh.points);
  const TetMesh local = renumberedMesh(mesh, order, newIndex);
  std::vector<unsigned char> masks(static_cast<size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k)
    masks[size_t(k)] = patchMasks[size_t(order[size_t(k)])];
  const SparseMatrix stiffness = cotangentStiffness(local, &forms.degenerateTets);
  forms.weights = countNegativeWeights(stiffness);
  forms.assemblySeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // The three problems: u (1 on front, 0 on back), v (1 on left, 0 on right) and the
  // exact correction f2 of w, with K (h + f2) = 0 off the top and bottom: its load is -K h.
  // hypre runs on one core; the checks and the free-block extraction of the next problem
  // (prepareDirichlet, no hypre call) run on the other meanwhile.
  Eigen::VectorXd u, v, h = Eigen::VectorXd::Zero(n), f2;
  std::vector<char> fixed[3];
  Eigen::VectorXd values[3], load;
  coordinateProblem(masks, Front, Back, fixed[0], values[0]);
  coordinateProblem(masks, Left, Right, fixed[1], values[1]);
  fixed[2].assign(size_t(n), 0);
  values[2] = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const unsigned char m = masks[size_t(i)];
    if (m & (1u << Top))
      h[i] = 1.0;
    if (m & ((1u << Top) | (1u << Bottom)))
      fixed[2][size_t(i)] = 1;
  }
  PreparedDirichlet prepared[3];
  auto prepare = [&](int k) {
    if (k == 2)
      load = -(stiffness * h);
    prepareDirichlet(stiffness, fixed[k], values[k], k == 2 ? load : Eigen::VectorXd(),
      prepared[k], options.solve);
  };
  auto ahead = [&](int k) { return std::async(std::launch::async, prepare, k); };
  SolveInfo* infos[3] = { &forms.solveU, &forms.solveV, &forms.solveW };
  Eigen::VectorXd* solutions[3] = { &u, &v, &f2 };
  const char* names[3] = { "solving u: ", "solving v: ", "solving the exact correction of w: " };
  const char* stages[3] = { "solve u", "solve v", "solve w" };
  const double fractions[3] = { 0.1, 0.4, 0.7 };
  // w on the second core (Eigen CG, no hypre call) while u and v go through hypre here.
  int freeW = 0;
  for (char f : fixed[2])
    freeW += !f;
  const bool hypreSolves = linearSolverAvailable(LinearSolver::Hypre) &&
    (options.solve.solver == LinearSolver::Hypre ||
      (options.solve.solver == LinearSolver::Automatic &&
        freeW >= options.solve.hypreMinFreeVertices));
  const bool overlap = options.overlapW && hypreSolves;
  SolveOptions cgOptions = options.solve;
  cgOptions.solver = LinearSolver::EigenCG;
  cgOptions.tolerance = options.wCGTolerance;
  Status wStatus;
  double wOwnSeconds = 0;
  std::future<void> wJob;
  if (overlap)
    wJob = std::async(std::launch::async, [&] {
      const auto t0 = std::chrono::steady_clock::now();
      load = -(stiffness * h);
      prepareDirichlet(stiffness, fixed[2], values[2], load, prepared[2], cgOptions);
      wStatus = solvePreparedDirichlet(prepared[2], f2, &forms.solveW, cgOptions);
      prepared[2] = PreparedDirichlet();
      wOwnSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }); // joined below, or by the future's destructor on an early return
  prepare(0);
  std::future<void> next;
  for (int k = 0; k < (overlap ? 2 : 3); ++k)
  {
    if (next.valid())
      next.get();
    if (!reportProgress(progress, fractions[k], stages[k]))
      return Status::failure("cancelled");
    if (k + 1 < (overlap ? 2 : 3))
      next = ahead(k + 1); // joined by the next pass or by the future's destructor
    const Status ok = solvePreparedDirichlet(
      prepared[k], *solutions[k], infos[k], options.solve, k > 0);
    if (!ok)
      return Status::failure(names[k] + ok.message);
    prepared[k] = PreparedDirichlet(); // free the block before the next one is solved
  }
  if (overlap)
  {
    if (!reportProgress(progress, fractions[2], stages[2]))
      return Status::failure("cancelled");
    const auto waitStart = std::chrono::steady_clock::now();
    wJob.get();
    const double wait =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - waitStart).count();
    if (wStatus)
    {
      forms.solveW.overlapped = true;
      forms.solveW.ownSeconds = wOwnSeconds;
      forms.solveW.seconds = wait;
    }
    else
    {
      // CG did not converge (or failed): w through hypre after all.
      prepare(2);
      const Status ok = solvePreparedDirichlet(prepared[2], f2, &forms.solveW, options.solve);
      if (!ok)
        return Status::failure(names[2] + ok.message);
      prepared[2] = PreparedDirichlet();
    }
  }
  // Back to the mesh's vertex order.
  for (Eigen::VectorXd* x : { &forms.u, &forms.v, &forms.h, &forms.f2 })
    x->resize(n);
  for (Eigen::Index k = 0; k < n; ++k)
  {
    const int i = order[size_t(k)];
    forms.u[i] = u[k];
    forms.v[i] = v[k];
    forms.h[i] = h[k];
    forms.f2[i] = f2[k];
  }
  forms.w = forms.h + forms.f2;
  if (!reportProgress(progress, 1.0, "forms solved"))
    return Status::failure("cancelled");
  return Status::success();
}
}
