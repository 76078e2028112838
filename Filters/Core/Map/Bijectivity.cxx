#include "Bijectivity.h"
#include "SystemsAmg.h"

#include "BoundarySurface.h"
#include "CotangentStiffness.h"
#include "FlatElements.h"
#include "HarmonicSolve.h"
#include "MemoryEstimate.h"
#include "TetFlips.h"
#include "TetGeometry.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace ht
{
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

namespace
{
// Tets of the optimization's energy (not flat by construction) that are not positively
// oriented in parameter space (exact predicate).
std::vector<int> nonPositiveTets(
  const TetMesh& mesh, const std::vector<unsigned char>& masks, const Points& parameter)
{
  std::vector<int> bad;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
  {
    const int* v = &mesh.tets(t, 0);
    if (flatKind(v, masks) != FlatKind::None)
      continue;
    if (orientation3d(&parameter(v[0], 0), &parameter(v[1], 0), &parameter(v[2], 0),
          &parameter(v[3], 0)) <= 0)
      bad.push_back(int(t));
  }
  return bad;
}
}

Status repairBijectivity(TetMesh& mesh, std::vector<unsigned char>& masks,
  const Eigen::Vector3d& scales, Points& parameter, BijectivityReport& report,
  const BijectivityOptions& options, const ProgressCallback& progress)
{
  const auto start = std::chrono::steady_clock::now();
  report = {};
  report.inputVertices = int(mesh.points.rows());
  if (options.checkMemory)
  {
    // The estimate of the solver the optimization will use (MapOptimizationOptions).
    using Solver = MapOptimizationOptions::NewtonSolver;
    const Solver solver = options.optimization.newtonSolver;
    const MapKind kind = solver == Solver::Direct ? MapKind::OptimizedDirect
      : solver == Solver::Amg                     ? (SystemsAmg::available() ? MapKind::OptimizedAmg : MapKind::OptimizedDirect)
                                                  : MapKind::Optimized;
    if (Status fits = checkMemoryFits(double(mesh.points.rows()), kind); !fits)
      return fits;
  }
  // Seconds since t, for the report's per-step timings.
  const auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  const auto stage = [&](double from, double to) {
    return ProgressCallback([&progress, from, to](double fraction, const char* name) {
      return reportProgress(progress, from + (to - from) * fraction, name);
    });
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
  // The boundary triangles with their patches (refinement below splits them).
  Triangles triangles = extractBoundary(mesh).surface.triangles;
  std::vector<int> patchOfTriangle(size_t(triangles.rows()), -1);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const unsigned common =
      masks[size_t(triangles(f, 0))] & masks[size_t(triangles(f, 1))] & masks[size_t(triangles(f, 2))];
    for (int p = 0; p < PatchCount; ++p)
      if (common == (1u << p))
        patchOfTriangle[size_t(f)] = p;
  }
  // The boundary's own map is optimized on the faces before the interior follows it: the
  // embedding leaves triangles of relative area 1e-8 (convex-combination maps squeeze),
  // whose barrier would otherwise rule the solid's first Newton steps.
  if (options.optimizeBoundaryFirst && report.boundary.foldedAfter == 0)
  {
    MapOptimizationOptions surfaceOnly = options.optimization;
    surfaceOnly.surfaceOnly = true; // within the same time limit as the rounds after it
    stageStart = std::chrono::steady_clock::now();
    ok = optimizeMap(mesh, masks, scales, triangles, patchOfTriangle, x, report.boundaryOptimization,
      surfaceOnly, stage(0.05, 0.1));
    report.boundaryOptimizationSeconds = since(stageStart);
    if (!ok)
      return ok;
  }
  stageStart = std::chrono::steady_clock::now();
  if (!reportProgress(progress, 0.1, "bijectivity: interior"))
    return Status::failure("cancelled");
  // The interior follows the boundary's changes: the displacement of the boundary,
  // extended harmonically (the cotangent stiffness, boundary held), is added to the
  // interior. The harmonic map satisfies K x = 0 on interior rows, so this is the
  // Dirichlet solve for the new boundary.
  if (report.boundary.movedVertices > 0 || report.boundaryOptimization.iterations > 0)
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
  // What a repair that fails or is not kept restores (flips change the tets, refinement
  // the points and masks too).
  const TetMesh originalMesh = mesh;
  const std::vector<unsigned char> originalMasks = masks;
  const auto restore = [&]() {
    mesh = originalMesh;
    masks = originalMasks;
  };
  // The optimization keeps a boundary that is one to one onto the cuboid's faces; where the
  // embedding could not make it so, there is nothing it may start from: the map is
  // measured as it is and the reason given (not a failure: the caller gets the map and
  // its figures, bijective false). (Starting the untangling from the folded boundary,
  // regularized, was tried on the dumbbell: 165 steps, up to 5,804 triangles folded at
  // once, none of it kept.)
  if (report.boundary.foldedAfter > 0)
    report.note = std::to_string(report.boundary.foldedAfter) +
      " boundary triangles stay folded in their cuboid faces after the boundary embedding; "
      "the map could not be optimized";
  else
  {
    // One foldover-free optimization of the whole map, boundary sliding (MapOptimization.h).
    // The polish of a map that stays tangled comes last, after the flips.
    MapOptimizationOptions untangling = options.optimization;
    untangling.polishTangled = false;
    // Where the untangling's count stops falling, the flips are tried on a copy: when they
    // clear every tet left, the untangling ends there and the flips below take over (the
    // steps that would follow only press those tets flatter).
    // Only where flips follow: the first run and the flip rounds' (the refinement's and the
    // local regions' runs have no flips after them).
    MapOptimizationOptions beforeFlips = untangling;
    if (options.flipRounds > 0 && options.flipsEndStalls)
      beforeFlips.stuckCheck = [&](const Points& y) {
        TetMesh trial = mesh;
        FlipReport flips;
        if (!flipToUntangle(trial, y, masks, flips, options.flips) || flips.flips() == 0)
          return false;
        return nonPositiveTets(trial, masks, y).empty();
      };
    // The time limit holds for all rounds: each gets what the ones before left.
    const double timeLimit = options.optimization.timeLimitSeconds;
    const auto withTimeLeft = [&](MapOptimizationOptions o) {
      if (timeLimit > 0)
        o.timeLimitSeconds =
          std::max(1e-9, timeLimit - report.boundaryOptimizationSeconds - report.optimizeSeconds);
      return o;
    };
    stageStart = std::chrono::steady_clock::now();
    ok = optimizeMap(mesh, masks, scales, triangles, patchOfTriangle, x, report.optimization,
      withTimeLeft(beforeFlips), stage(0.1, 0.7));
    report.optimizeSeconds = since(stageStart);
    if (!ok)
      return ok;
    report.flipChecks = report.optimization.stuckChecks;
    report.flipCheckStops = report.optimization.endedByStuckCheck ? 1 : 0;
    // A further run's effort added to the report's.
    const auto addEffort = [&](const MapOptimizationReport& more) {
      report.optimization.iterations += more.iterations;
      report.optimization.factorizations += more.factorizations;
      report.optimization.conjugateGradients += more.conjugateGradients;
      report.optimization.amgSetups += more.amgSetups;
      report.optimization.amgUnconverged += more.amgUnconverged;
      report.optimization.pressedTets += more.pressedTets;
      report.optimization.pressedRegionTets += more.pressedRegionTets;
      report.optimization.pressedIterations += more.pressedIterations;
      report.optimization.pressedSeconds += more.pressedSeconds;
      report.optimization.stuckChecks += more.stuckChecks;
      report.optimization.timedOut = report.optimization.timedOut || more.timedOut;
    };
    // The optimization once more (after flips, or to polish), its figures added up.
    const auto optimizeAgain = [&](const MapOptimizationOptions& o, double from) -> Status {
      MapOptimizationReport again;
      stageStart = std::chrono::steady_clock::now();
      const Status status = optimizeMap(mesh, masks, scales, triangles, patchOfTriangle, x, again,
        withTimeLeft(o), stage(from, from + 0.1));
      report.optimizeSeconds += since(stageStart);
      if (!status)
      {
        restore();
        return status;
      }
      addEffort(again);
      report.flipChecks += again.stuckChecks;
      report.flipCheckStops += again.endedByStuckCheck ? 1 : 0;
      report.optimization.nonPositiveAfter = again.nonPositiveAfter;
      report.optimization.energyAfter = again.energyAfter;
      report.optimization.minJacobianAfter = again.minJacobianAfter;
      report.optimization.finalEpsilon = again.finalEpsilon;
      report.optimization.stalled = again.stalled;
      report.optimization.endedByStuckCheck = again.endedByStuckCheck;
      return status;
    };
    // Where no positions of these vertices untangle a tet, the connectivity changes:
    // topological flips valid in both spaces (TetFlips.h), then the optimization again
    // on the flipped mesh (same vertices, same boundary).
    // Rounds go on while each leaves fewer non-positive tets than the one before, or the run
    // before it ended because the flips clear what it left (stuckCheck), at most
    // flipRounds.
    for (int round = 0, previous = std::numeric_limits<int>::max();
         round < options.flipRounds && report.optimization.nonPositiveAfter > 0 &&
         (report.optimization.nonPositiveAfter < previous || report.optimization.endedByStuckCheck) &&
         !report.optimization.timedOut;
         ++round)
    {
      previous = report.optimization.nonPositiveAfter;
      FlipReport flips;
      ok = flipToUntangle(mesh, x, masks, flips, options.flips);
      if (!ok)
      {
        restore();
        return ok;
      }
      report.flips += flips.flips();
      report.flipSeconds += flips.seconds;
      if (flips.flips() == 0)
        break;
      ok = optimizeAgain(round + 1 < options.flipRounds ? beforeFlips : untangling,
        0.7 + 0.1 * (1.0 - std::pow(0.5, round)));
      if (!ok)
        return ok;
    }
    // Where tets stay non-positive, the region around them alone: the whole map's
    // continuation ended with them pressed flat (eps far below what the region needs to
    // come free); a continuation of the region on its own, the rest of the map held, can
    // unfold it. Regions grow by localRings rings a round; one is kept when the whole map
    // has fewer non-positive tets after it (the tets outside it are unchanged).
    for (int round = 0; round < options.localRounds && report.optimization.nonPositiveAfter > 0 &&
         !report.optimization.timedOut;
         ++round)
    {
      const auto localStart = std::chrono::steady_clock::now();
      const std::vector<int> stuck = nonPositiveTets(mesh, masks, x);
      if (stuck.empty())
        break;
      const std::vector<int> region = tetsWithinRings(mesh, stuck, options.localRings * (round + 1));
      MapOptimizationOptions local = withTimeLeft(untangling);
      local.held = heldOutside(mesh, region);
      Points y = x;
      MapOptimizationReport localReport;
      ok = optimizeMap(mesh, masks, scales, triangles, patchOfTriangle, y, localReport, local, stage(0.8, 0.8));
      ++report.localRoundsTried;
      report.localSeconds += since(localStart);
      report.optimizeSeconds += since(localStart);
      if (!ok)
      {
        restore();
        return ok;
      }
      addEffort(localReport);
      const int after = int(nonPositiveTets(mesh, masks, y).size());
      if (std::getenv("HT_OPTIMIZE_TRACE"))
        std::fprintf(stderr, "local untangling: %zu stuck, %zu tets in the region, %d steps, %zu -> %d non-positive\n",
          stuck.size(), region.size(), localReport.iterations, stuck.size(), after);
      if (after < int(stuck.size()))
      {
        x = std::move(y);
        ++report.localRounds;
        report.localTets += int(region.size());
        report.optimization.nonPositiveAfter = after;
        if (after == 0)
        {
          // Every tet positive: the whole map at eps = 0 (its polish never ran).
          ok = optimizeAgain(options.optimization, 0.8);
          if (!ok)
            return ok;
        }
      }
    }
    // Where tets still stay non-positive, no positions exist for this connectivity (or the
    // optimization cannot reach them): the mesh is refined there, the new vertices at the
    // midpoints of the edges of those tets and their rings (the map is unchanged and gains
    // free vertices), then optimized again. A round that leaves as many non-positive tets
    // as before it is undone, and the rounds end. (Measured and dropped: trying such a
    // round once more with two rings, and starting the round's eps where the last run
    // ended; docs/decisions.md, section 25.)
    report.nonPositiveBeforeRefinement = report.optimization.nonPositiveAfter;
    for (int round = 0; round < options.refineRounds &&
         report.optimization.nonPositiveAfter > 0 && !report.optimization.timedOut;
         ++round)
    {
      const auto refineStart = std::chrono::steady_clock::now();
      const std::vector<int> stuck = nonPositiveTets(mesh, masks, x);
      if (stuck.empty())
        break; // non-positive in floating point only: nothing the exact predicate sees
      const std::vector<int> chosen = tetsWithinRings(mesh, stuck, options.refineRings);
      ++report.refineRoundsTried;
      // The state before the round, restored when it does not help.
      const TetMesh meshBefore = mesh;
      const std::vector<unsigned char> masksBefore = masks;
      const Points xBefore = x;
      const Triangles trianglesBefore = triangles;
      const std::vector<int> patchesBefore = patchOfTriangle;
      const MapOptimizationReport optimizationBefore = report.optimization;
      const int before = report.optimization.nonPositiveAfter;
      int added = 0;
      std::vector<VertexParents> parents;
      ok = refineTets(mesh, masks, triangles, patchOfTriangle, chosen, &x, nullptr, &added, &parents);
      if (!ok)
      {
        restore();
        return Status::failure("bijectivity repair, refinement: " + ok.message);
      }
      // Fixed coordinates exact: a midpoint of two face values is one, but a centroid of
      // three (a split of kind (e)) need not be.
      for (Eigen::Index i = meshBefore.points.rows(); i < x.rows(); ++i)
        for (int k = 0; k < 3; ++k)
        {
          if (masks[size_t(i)] & (1u << (2 * k)))
            x(i, k) = scales[k];
          else if (masks[size_t(i)] & (1u << (2 * k + 1)))
            x(i, k) = 0.0;
        }
      report.refineSeconds += since(refineStart);
      ok = optimizeAgain(untangling, 0.8 + 0.1 * (1.0 - std::pow(0.5, round)));
      if (!ok)
        return ok;
      if (report.optimization.nonPositiveAfter >= before)
      {
        // No better: the round is undone (its optimization's effort stays counted).
        mesh = meshBefore;
        masks = masksBefore;
        x = xBefore;
        triangles = trianglesBefore;
        patchOfTriangle = patchesBefore;
        report.optimization.nonPositiveAfter = optimizationBefore.nonPositiveAfter;
        report.optimization.energyAfter = optimizationBefore.energyAfter;
        report.optimization.minJacobianAfter = optimizationBefore.minJacobianAfter;
        report.optimization.finalEpsilon = optimizationBefore.finalEpsilon;
        report.optimization.stalled = optimizationBefore.stalled;
        break;
      }
      ++report.refineRounds;
      report.refinedTets += int(chosen.size());
      report.refinedVertices += added;
      report.newVertexParents.insert(report.newVertexParents.end(), parents.begin(), parents.end());
    }
    if (report.optimization.nonPositiveAfter > 0 && options.optimization.polishTangled &&
      !report.optimization.timedOut)
    {
      ok = optimizeAgain(options.optimization, 0.9);
      if (!ok)
        return ok;
    }
  }
  // The boundary slid: its folds are counted again on the final positions.
  report.boundary.foldedAfter = countFoldedBoundaryTriangles(mesh, masks, x);
  // Kept only when it is better: fewer inverted tets plus vertices outside the cuboid.
  const MapQuality repaired = measureMapQuality(mesh, x, &masks);
  // The input's folds, on the input's mesh (refinement may have added vertices since).
  const int foldedInput = countFoldedBoundaryTriangles(originalMesh, originalMasks, parameter);
  const int badBefore = report.invertedBefore + report.flatBefore + report.outsideBefore + foldedInput;
  const int badAfter = repaired.inverted + repaired.flatImage - repaired.flatByConstruction +
    repaired.numericallyFlat + countOutsideCuboid(x, scales) + report.boundary.foldedAfter;
  report.kept = badAfter < badBefore ||
    (badAfter == badBefore && report.optimization.energyAfter < report.optimization.energyBefore);
  if (report.kept)
    parameter = x;
  else
    restore(); // the input's map on the input's mesh
  report.pointsChanged = report.kept && report.refinedVertices > 0;
  report.tetsChanged = report.kept && (report.flips > 0 || report.pointsChanged);
  if (!report.pointsChanged)
    report.newVertexParents.clear();
  report.qualityAfter = report.kept ? repaired : measureMapQuality(mesh, parameter, &masks);
  record(report.qualityAfter, parameter,
    report.invertedAfter, report.flatAfter, report.meanMipsAfter, report.maxMipsAfter,
    report.minJacobianAfter, report.outsideAfter);
  if (!report.kept)
    report.boundary.foldedAfter = foldedInput;
  report.bijective = report.invertedAfter == 0 && report.flatAfter == 0 && report.outsideAfter == 0 &&
    report.boundary.foldedAfter == 0;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  reportProgress(progress, 1.0, "bijectivity: done");
  return Status::success();
}
}
