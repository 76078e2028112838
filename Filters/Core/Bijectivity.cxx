#include "Bijectivity.h"

#include "BoundarySurface.h"
#include "CotangentStiffness.h"
#include "HarmonicSolve.h"
#include "TetFlips.h"
#include "TetGeometry.h"

#include <algorithm>
#include <chrono>

namespace ht
{
UntangleOptions BijectivityOptions::defaultInteriorUntangleOptions()
{
  UntangleOptions options;
  options.holdBoundaryInVolume = true;
  options.boundaryWeight = 0; // the boundary is held: no boundary terms
  options.regionRings = 2;
  return options;
}

int countOutsideCuboid(const Points& parameter, const Eigen::Vector3d& scales)
{
  int outside = 0;
  for (Eigen::Index i = 0; i < parameter.rows(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!(parameter(i, k) >= 0 && parameter(i, k) <= scales[k]))
      {
        ++outside;
        break;
      }
  return outside;
}

Status repairBijectivity(TetMesh& mesh, const std::vector<unsigned char>& masks,
  const Eigen::Vector3d& scales, Points& parameter, BijectivityReport& report,
  const BijectivityOptions& options, const ProgressCallback& progress)
{
  const auto start = std::chrono::steady_clock::now();
  report = {};
  // Seconds since t, for the report's per-step timings.
  const auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  // The figures of a map, before or after.
  const auto record = [&](const MapQuality& q, const Points& map, int& inverted, int& flat,
                        double& meanMips, double& maxMips, double& minJacobian, int& outside) {
    inverted = q.inverted;
    flat = q.flatImage - q.flatByConstruction + q.numericallyFlat;
    meanMips = q.meanMips;
    maxMips = q.maxMips;
    minJacobian = q.minJacobian;
    outside = countOutsideCuboid(map, scales);
  };
  report.qualityBefore = measureMapQuality(mesh, parameter, &masks);
  record(report.qualityBefore, parameter, report.invertedBefore,
    report.flatBefore, report.meanMipsBefore, report.maxMipsBefore, report.minJacobianBefore,
    report.outsideBefore);
  if (!reportProgress(progress, 0.0, "bijectivity: boundary"))
    return Status::failure("cancelled");
  Points x = parameter;
  auto stageStart = std::chrono::steady_clock::now();
  Status ok = embedBoundaryBijectively(mesh, masks, scales, x, report.boundary);
  report.boundarySeconds = since(stageStart);
  if (!ok)
    return ok;
  stageStart = std::chrono::steady_clock::now();
  if (!reportProgress(progress, 0.1, "bijectivity: interior"))
    return Status::failure("cancelled");
  // The interior follows the boundary's changes: the displacement of the boundary,
  // extended harmonically (the cotangent stiffness, boundary held), is added to the
  // interior. The harmonic map satisfies K x = 0 on interior rows, so this is the
  // Dirichlet solve for the new boundary.
  if (report.boundary.movedVertices > 0 && options.followBoundary)
  {
    const SparseMatrix K = cotangentStiffness(mesh, computeTetGeometry(mesh));
    std::vector<char> fixed(masks.size());
    for (size_t i = 0; i < masks.size(); ++i)
      fixed[i] = masks[i] != 0;
    for (int k = 0; k < 3; ++k)
    {
      Eigen::VectorXd displacement = x.col(k) - parameter.col(k), extended;
      ok = solveDirichlet(K, fixed, displacement, Eigen::VectorXd(), extended);
      if (!ok)
        return Status::failure("bijectivity repair, interior update: " + ok.message);
      for (size_t i = 0; i < masks.size(); ++i)
        if (!fixed[i])
          x(Eigen::Index(i), k) += extended[Eigen::Index(i)];
    }
  }

  report.followSeconds = since(stageStart);
  // Interior: vertex by vertex first (fast, local); what stays tangled goes to the
  // elliptic untangling of its neighbourhood, then vertex by vertex again.
  // Boundary vertices slide in their faces and along their cuboid edges (corners stay);
  // a tet stays positive only with its fourth vertex on the inner side, so the boundary
  // stays one to one.
  std::vector<unsigned char> movable = freeAxesOfPatchMasks(masks);
  if (!options.slideBoundary)
    for (size_t i = 0; i < masks.size(); ++i)
      movable[i] = masks[i] == 0 ? 7 : 0;
  const auto stage = [&](double from, double to) {
    return ProgressCallback([&progress, from, to](double fraction, const char* name) {
      return reportProgress(progress, from + (to - from) * fraction, name);
    });
  };
  const Tets originalTets = mesh.tets;
  if (options.optimize)
  {
    // One foldover-free optimization of the whole map, boundary sliding (MapOptimization.h).
    const BoundarySurface boundary = extractBoundary(mesh);
    const Triangles& triangles = boundary.surface.triangles;
    std::vector<int> patchOfTriangle(size_t(triangles.rows()), -1);
    for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    {
      const unsigned common =
        masks[size_t(triangles(f, 0))] & masks[size_t(triangles(f, 1))] & masks[size_t(triangles(f, 2))];
      for (int p = 0; p < PatchCount; ++p)
        if (common == (1u << p))
          patchOfTriangle[size_t(f)] = p;
    }
    stageStart = std::chrono::steady_clock::now();
    ok = optimizeMap(mesh, masks, scales, triangles, patchOfTriangle, x, report.optimization,
      options.optimization, stage(0.1, 0.8));
    report.optimizeSeconds = since(stageStart);
    if (!ok)
      return ok;
    // Where no positions of these vertices untangle a tet, the connectivity changes:
    // topological flips valid in both spaces (TetFlips.h), then the optimization again
    // on the flipped mesh (same vertices, same boundary).
    for (int round = 0; round < options.flipRounds && report.optimization.nonPositiveAfter > 0; ++round)
    {
      FlipReport flips;
      ok = flipToUntangle(mesh, x, masks, flips, options.flips);
      if (!ok)
      {
        mesh.tets = originalTets;
        return ok;
      }
      report.flips += flips.flips();
      report.flipSeconds += flips.seconds;
      if (flips.flips() == 0)
        break;
      MapOptimizationReport again;
      stageStart = std::chrono::steady_clock::now();
      ok = optimizeMap(mesh, masks, scales, triangles, patchOfTriangle, x, again,
        options.optimization, stage(0.8 + 0.1 * round, 0.9 + 0.1 * round));
      report.optimizeSeconds += since(stageStart);
      if (!ok)
      {
        mesh.tets = originalTets;
        return ok;
      }
      report.optimization.iterations += again.iterations;
      report.optimization.nonPositiveAfter = again.nonPositiveAfter;
      report.optimization.energyAfter = again.energyAfter;
      report.optimization.minJacobianAfter = again.minJacobianAfter;
    }
  }
  else
  {
  LocalUntangleOptions local = options.local;
  local.box = scales;
  // Every local untangling, its seconds summed in the report. The first call untangles
  // nearly everything; the later ones (restarts, after the
  // clusters and the flips) start from a few stuck tets, where growing rings of moving
  // vertices costs most of their time and changed no count on the real meshes.
  LocalUntangleOptions later = local;
  later.maxRings = std::min(local.maxRings, options.laterMaxRings);
  bool first = true;
  const auto localStage = [&](Points& y, LocalUntangleReport& r, const ProgressCallback& p) {
    const Status status = untangleLocally(mesh, movable, y, r, first ? local : later, p);
    first = false;
    report.localSeconds += r.seconds;
    return status;
  };
  ok = localStage(x, report.local, stage(0.1, 0.4));
  if (!ok)
    return ok;
  // Restarted from its first target while each round leaves fewer tangled tets: a round
  // ends stuck at its last target and ring, and the next starts with moves that were
  // refused at the end of the last (max-planck 5 -> 2 tets).
  for (int round = 1; round < options.localRounds && report.local.badAfter > 0; ++round)
  {
    LocalUntangleReport again;
    Points y = x;
    ok = localStage(y, again, stage(0.4, 0.5));
    if (!ok)
      return ok;
    report.local.sweeps += again.sweeps;
    report.local.moves += again.moves;
    if (again.badAfter >= report.local.badAfter)
      break;
    x = y;
    report.local.badAfter = again.badAfter;
    report.local.unmovable = again.unmovable;
    report.local.seconds += again.seconds;
  }
  // What single moves leave: clusters of tangled tets moved together, then single moves
  // again, while that helps.
  const auto clusterStage = [&]() {
    ClusterUntangleOptions clusterOptions = options.cluster;
    clusterOptions.box = scales;
    ClusterUntangleReport clusters;
    const Status status = untangleClusters(mesh, movable, x, clusters, clusterOptions);
    report.clusterSeconds += clusters.seconds;
    report.clustersSolved += clusters.solvedClusters;
    if (status)
      report.local.badAfter = clusters.badAfter;
    return status;
  };
  for (int round = 0; round < options.clusterRounds && report.local.badAfter > 0; ++round)
  {
    const int before = report.local.badAfter;
    ok = clusterStage();
    if (!ok)
      return ok;
    if (!reportProgress(progress, 0.5, "bijectivity: clusters"))
      return Status::failure("cancelled");
    if (report.local.badAfter == 0)
      break;
    LocalUntangleReport again;
    Points y = x;
    ok = localStage(y, again, stage(0.5, 0.6));
    if (!ok)
      return ok;
    if (again.badAfter < report.local.badAfter)
    {
      x = y;
      report.local.badAfter = again.badAfter;
    }
    if (report.local.badAfter >= before)
      break;
  }
  // What no position fixes (an order around a cuboid edge line that two fans see
  // oppositely): the mesh is flipped where that helps in both spaces, then the moves again.
  for (int round = 0; round < options.flipRounds && report.local.badAfter > 0; ++round)
  {
    FlipReport flips;
    ok = flipToUntangle(mesh, x, masks, flips, options.flips);
    if (!ok)
      return ok;
    report.flips += flips.flips();
    report.flipSeconds += flips.seconds;
    if (flips.flips() == 0)
      break;
    report.local.badAfter = flips.badAfter;
    if (!reportProgress(progress, 0.6 + 0.05 * round, "bijectivity: flips"))
    {
      mesh.tets = originalTets;
      return Status::failure("cancelled");
    }
    LocalUntangleReport again;
    ok = localStage(x, again, stage(0.6, 0.7));
    if (!ok)
    {
      mesh.tets = originalTets;
      return ok;
    }
    report.local.badAfter = again.badAfter;
    if (again.badAfter > 0 && !(ok = clusterStage()))
    {
      mesh.tets = originalTets;
      return ok;
    }
  }
  if (report.local.badAfter > report.local.unmovable && options.globalFallback)
  {
    ok = untangleParameterization(mesh, masks, scales, x, report.interior, options.untangle,
      stage(0.4, 0.9));
    if (!ok)
      return ok;
    LocalUntangleReport again;
    ok = localStage(x, again, stage(0.9, 1.0));
    if (!ok)
      return ok;
    report.local.sweeps += again.sweeps;
    report.local.moves += again.moves;
    report.local.badAfter = again.badAfter;
    report.local.unmovable = again.unmovable;
  }
  }
  // The boundary slid: its folds are counted again on the final positions.
  report.boundary.foldedAfter = countFoldedBoundaryTriangles(mesh, masks, x);
  // Kept only when it is better: fewer inverted tets plus vertices outside the cuboid.
  const MapQuality repaired = measureMapQuality(mesh, x, &masks);
  const int badBefore = report.invertedBefore + report.flatBefore + report.outsideBefore;
  const int badAfter = repaired.inverted + repaired.flatImage - repaired.flatByConstruction +
    repaired.numericallyFlat + countOutsideCuboid(x, scales);
  report.kept = badAfter < badBefore ||
    (badAfter == badBefore && options.optimize &&
      report.optimization.energyAfter < report.optimization.energyBefore);
  if (report.kept)
    parameter = x;
  else
    mesh.tets = originalTets; // the input's map on the input's mesh
  report.tetsChanged = report.kept && report.flips > 0;
  report.qualityAfter = report.kept ? repaired : measureMapQuality(mesh, parameter, &masks);
  record(report.qualityAfter, parameter,
    report.invertedAfter, report.flatAfter, report.meanMipsAfter, report.maxMipsAfter,
    report.minJacobianAfter, report.outsideAfter);
  report.bijective = report.invertedAfter == 0 && report.flatAfter == 0 && report.outsideAfter == 0;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  reportProgress(progress, 1.0, "bijectivity: done");
  return Status::success();
}
}
