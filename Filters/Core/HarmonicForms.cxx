#include "HarmonicForms.h"

#include "SpatialOrder.h"

#include <chrono>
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
  const Eigen::Index n = mesh.points.rows();
  std::vector<char> fixed(size_t(n), 0);
  Eigen::VectorXd values = Eigen::VectorXd::Zero(n);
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

  if (!reportProgress(progress, 0.1, "solve u"))
    return Status::failure("cancelled");
  Eigen::VectorXd u, v, h = Eigen::VectorXd::Zero(n), f2;
  Status ok = solveHarmonicCoordinate(local, stiffness, masks, Front, Back, u, &forms.solveU,
    options.solve);
  if (!ok)
    return Status::failure("solving u: " + ok.message);
  if (!reportProgress(progress, 0.4, "solve v"))
    return Status::failure("cancelled");
  ok = solveHarmonicCoordinate(local, stiffness, masks, Left, Right, v, &forms.solveV,
    options.solve);
  if (!ok)
    return Status::failure("solving v: " + ok.message);
  if (!reportProgress(progress, 0.7, "solve w"))
    return Status::failure("cancelled");

  // omega2 = dh + df2 with K (h + f2) = 0 off the top and bottom: the load on f2 is -K h.
  std::vector<char> fixed(size_t(n), 0);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const unsigned char m = masks[size_t(i)];
    if (m & (1u << Top))
      h[i] = 1.0;
    if (m & ((1u << Top) | (1u << Bottom)))
      fixed[size_t(i)] = 1;
  }
  const Eigen::VectorXd load = -(stiffness * h);
  ok = solveDirichlet(
    stiffness, fixed, Eigen::VectorXd::Zero(n), load, f2, &forms.solveW, options.solve);
  if (!ok)
    return Status::failure("solving the exact correction of w: " + ok.message);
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
