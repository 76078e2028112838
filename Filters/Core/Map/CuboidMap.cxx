#include "CuboidMap.h"

#include "BfsIntegration.h"
#include "FormScaling.h"
#include "TetGeometry.h"

#include <chrono>
#include <cmath>

namespace ht
{
namespace
{
double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}

Status integrateToCuboid(const TetMesh& mesh, const std::vector<unsigned char>& patchMasks,
  const HarmonicForms& forms, const CuboidOptions& options, CuboidMap& map,
  const ProgressCallback& progress)
{
  const Eigen::Index n = mesh.points.rows();
  if (forms.u.size() != n || forms.v.size() != n || forms.w.size() != n ||
    Eigen::Index(patchMasks.size()) != n)
    return Status::failure("the harmonic forms or patch masks do not match the mesh");
  if (!reportProgress(progress, 0.0, "scale forms"))
    return Status::failure("cancelled");

  auto start = std::chrono::steady_clock::now();
  // Straight from the mesh: no TetGeometry and per-tet gradient arrays (fresh memory).
  const FrameIntegrals integrals = integrateFrameTerms(mesh, forms.u, forms.v, forms.w);
  Status ok = orthogonalityScales(integrals, map.scales);
  if (!ok)
    return ok;
  map.energy = orthogonalityEnergy(integrals, map.scales);
  map.energyUnitScales =
    orthogonalityEnergy(integrals, Eigen::Vector3d::Constant(std::cbrt(integrals.volume)));
  map.scaleSeconds = secondsSince(start);
  if (!reportProgress(progress, 0.3, "integrate forms"))
    return Status::failure("cancelled");

  start = std::chrono::steady_clock::now();
  map.baseVertex = options.baseVertex;
  if (map.baseVertex < 0)
    for (Eigen::Index i = 0; i < n && map.baseVertex < 0; ++i)
      if (patchMasks[size_t(i)] & (1u << Front))
        map.baseVertex = int(i);
  if (map.baseVertex < 0 || map.baseVertex >= n ||
    !(patchMasks[size_t(map.baseVertex)] & (1u << Front)))
    return Status::failure("the base vertex of the integration must lie on the front patch");

  // The scaled 1-forms on each edge: c0 du, c1 dv and c2 (dh + df2).
  const Edges edges = tetEdges(mesh.tets);
  Eigen::MatrixXd edgeValues(edges.rows(), 3);
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
  {
    const int a = edges(e, 0), b = edges(e, 1);
    edgeValues(e, 0) = map.scales[0] * (forms.u[b] - forms.u[a]);
    edgeValues(e, 1) = map.scales[1] * (forms.v[b] - forms.v[a]);
    edgeValues(e, 2) = map.scales[2] * ((forms.h[b] - forms.h[a]) + (forms.f2[b] - forms.f2[a]));
  }
  Eigen::MatrixXd psi;
  ok = integrateFormsBfs(int(n), edges, edgeValues, map.baseVertex, psi);
  if (!ok)
    return ok;
  map.closureError = integrationClosureError(edges, edgeValues, psi);

  // One shift per coordinate puts its zero patch (back, right, bottom) at 0.
  const int zeroPatch[3] = { Back, Right, Bottom };
  Eigen::VectorXd* coordinate[3] = { &map.u, &map.v, &map.w };
  map.parameter.resize(n, 3);
  map.patchError = 0;
  for (int k = 0; k < 3; ++k)
  {
    double sum = 0;
    int count = 0;
    for (Eigen::Index i = 0; i < n; ++i)
      if (patchMasks[size_t(i)] & (1u << zeroPatch[k]))
      {
        sum += psi(i, k);
        ++count;
      }
    const double shift = sum / count;
    *coordinate[k] = (psi.col(k).array() - shift) / map.scales[k];
    // The integral meets the Dirichlet values up to rounding (patchError records by how
    // much); they are then set exactly, so that patch vertices lie exactly on their faces
    // and a tet with all vertices on one patch is exactly flat rather than of random sign.
    for (Eigen::Index i = 0; i < n; ++i)
    {
      const unsigned char m = patchMasks[size_t(i)];
      double& x = (*coordinate[k])[i];
      if (m & (1u << zeroPatch[k]))
      {
        map.patchError = std::max(map.patchError, std::abs(x));
        x = 0.0;
      }
      if (m & (1u << (zeroPatch[k] - 1)))
      {
        map.patchError = std::max(map.patchError, std::abs(x - 1.0));
        x = 1.0;
      }
    }
    map.parameter.col(k) = map.scales[k] * *coordinate[k];
    map.range[size_t(k)] = { coordinate[k]->minCoeff(), coordinate[k]->maxCoeff() };
  }
  map.integrateSeconds = secondsSince(start);
  if (!reportProgress(progress, 0.6, "measure quality"))
    return Status::failure("cancelled");

  start = std::chrono::steady_clock::now();
  map.quality = measureMapQuality(mesh, map.parameter, &patchMasks, &map.orientation, &map.jacobian);
  map.qualitySeconds = secondsSince(start);
  reportProgress(progress, 1.0, "cuboid map done");
  return Status::success();
}
}
