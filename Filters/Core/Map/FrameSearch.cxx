#include "FrameSearch.h"

#include "CubeLayout.h"
#include "CuboidMap.h"

#include <algorithm>
#include <chrono>

namespace ht
{
std::vector<Eigen::Vector3d> FrameSearchOptions::defaultTurns()
{
  // The base frame, the three half-right turns about one axis, the three about two, four
  // turns of 30 degrees about all three with each sign pattern up to the cube's symmetry,
  // and one asymmetric turn: 12 frames spread over the rotations modulo the cube's 24.
  return { { 0, 0, 0 }, { 45, 0, 0 }, { 0, 45, 0 }, { 0, 0, 45 }, { 45, 45, 0 }, { 45, 0, 45 },
    { 0, 45, 45 }, { 30, 30, 30 }, { -30, 30, 30 }, { 30, -30, 30 }, { 30, 30, -30 },
    { 45, 0, -30 } };
}

Eigen::Matrix3d turnFrame(const Eigen::Matrix3d& base, const Eigen::Vector3d& degrees)
{
  return rotationFromAngles(degrees).transpose() * base;
}

namespace
{
// The cuboid map of one frame, before repair; fills the candidate's figures.
Status evaluate(const TetMesh& input, const SurfaceMesh& boundary, const FrameSearchOptions& options,
  FrameCandidate& candidate, TetMesh& mesh, std::vector<unsigned char>& masks, CuboidMap& map)
{
  const PartitionResult partition = partitionByDominantNormal(boundary, candidate.frame, options.partition);
  if (!partition.layout.valid)
    return Status::failure("no valid cube layout: " + partition.layout.failedRule);
  std::vector<int> labels = partition.patchOfTriangle;
  candidate.fidelity = partitionFidelity(boundary, candidate.frame, labels);
  mesh = input;
  masks = patchVertexMasks(boundary, labels);
  Triangles triangles = boundary.triangles;
  FlatElementReport flat;
  Status ok = splitFlatByConstruction(mesh, masks, triangles, labels, flat, nullptr, options.flat);
  if (!ok)
    return ok;
  HarmonicForms forms;
  ok = solveHarmonicForms(mesh, masks, forms, {}, options.forms);
  if (!ok)
    return ok;
  ok = integrateToCuboid(mesh, masks, forms, CuboidOptions(), map);
  if (!ok)
    return ok;
  candidate.tets = int(mesh.tets.rows());
  candidate.inverted = map.quality.inverted;
  candidate.outside = countOutsideCuboid(map.parameter, map.scales);
  return Status::success();
}
}

Status searchFrame(const TetMesh& mesh, const SurfaceMesh& boundary, const Eigen::Matrix3d& base,
  Eigen::Matrix3d& best, FrameSearchReport& report, const FrameSearchOptions& options,
  const ProgressCallback& progress)
{
  const auto start = std::chrono::steady_clock::now();
  report = {};
  if (options.turns.empty())
    return Status::failure("the frame search has no candidate turns");
  const size_t count = options.turns.size();
  const int repairTop = std::max(options.repairTop, 0);
  const double repairShare = repairTop > 0 ? 0.3 : 0.0;
  // The maps of the repairTop best candidates so far (score before repair, then order),
  // so that no map is computed twice and at most repairTop + 1 are in memory.
  struct Kept
  {
    int index;
    int score;
    double fidelity;
    TetMesh mesh;
    std::vector<unsigned char> masks;
    CuboidMap map;
  };
  std::vector<Kept> kept;
  for (size_t c = 0; c < count; ++c)
  {
    if (!reportProgress(progress, (1 - repairShare) * double(c) / double(count), "frame search: candidates"))
      return Status::failure("cancelled");
    const auto candidateStart = std::chrono::steady_clock::now();
    FrameCandidate candidate;
    candidate.turn = options.turns[c];
    candidate.frame = turnFrame(base, candidate.turn);
    Kept k{ int(c), 0, 0.0, {}, {}, {} };
    const Status ok = evaluate(mesh, boundary, options, candidate, k.mesh, k.masks, k.map);
    candidate.valid = ok.ok;
    if (!ok)
      candidate.failure = ok.message;
    candidate.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - candidateStart).count();
    report.candidates.push_back(candidate);
    if (!ok)
      continue;
    k.score = candidate.inverted + candidate.outside;
    k.fidelity = candidate.fidelity;
    // Ties go to the better fidelity (the frame the normals follow more closely).
    const auto before = [](const Kept& a, const Kept& b) {
      return a.score < b.score || (a.score == b.score && a.fidelity < b.fidelity);
    };
    const int keep = std::max(repairTop, 1);
    if (int(kept.size()) < keep || before(k, kept.back()))
    {
      const auto at = std::upper_bound(kept.begin(), kept.end(), k, before);
      kept.insert(at, std::move(k));
      if (int(kept.size()) > keep)
        kept.pop_back();
    }
  }
  if (kept.empty())
    return Status::failure("no frame gave a valid layout and map: " + report.candidates[0].failure);
  int chosen = kept.front().index;
  if (repairTop > 0 && kept.front().score > 0)
  {
    int bestAfter = -1;
    for (size_t r = 0; r < kept.size(); ++r)
    {
      if (!reportProgress(progress, 1 - repairShare + repairShare * double(r) / double(kept.size()),
            "frame search: repairs"))
        return Status::failure("cancelled");
      Kept& k = kept[r];
      FrameCandidate& candidate = report.candidates[size_t(k.index)];
      const auto repairStart = std::chrono::steady_clock::now();
      BijectivityReport repaired;
      if (!repairBijectivity(k.mesh, k.masks, k.map.scales, k.map.parameter, repaired, options.repair))
        continue; // a layout the repair cannot work with: it keeps its score before repair
      candidate.repairedInverted = repaired.invertedAfter;
      candidate.repairedOutside = repaired.outsideAfter;
      candidate.seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - repairStart).count();
      const int after = repaired.invertedAfter + repaired.outsideAfter;
      if (bestAfter < 0 || after < bestAfter)
      {
        bestAfter = after;
        chosen = k.index;
      }
      if (after == 0)
        break; // one to one: nothing can do better
    }
  }
  report.best = chosen;
  best = report.candidates[size_t(chosen)].frame;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  reportProgress(progress, 1.0, "frame search: done");
  return Status::success();
}
}
