#include "PartitionDescent.h"

#include <algorithm>
#include <array>
#include <bitset>
#include <cstddef>

namespace ht
{
namespace
{
// The corner combination of a vertex mask (bit 0: back, bit 1: right, bit 2: bottom, as in
// checkCubeLayout), or -1 when the mask is not three pairwise non-opposite patches.
int cornerType(unsigned mask)
{
  if (std::bitset<PatchCount>(mask).count() != 3 || (mask & (mask >> 1) & 0b010101u))
    return -1;
  return int(((mask >> Back) & 1u) | (((mask >> Right) & 1u) << 1) |
    (((mask >> Bottom) & 1u) << 2));
}

class ValidLayoutDescent
{
public:
  ValidLayoutDescent(const PartitionMesh& mesh, const PartitionCosts& costs,
    std::vector<int>& labels, const NeckRule& necks)
    : mesh_(mesh)
    , costs_(costs)
    , labels_(labels)
    , count_(patchCountsAroundVertices(mesh, labels))
    , mask_(size_t(mesh.vertexCount), 0)
    , necks_(mesh, labels, mask_, necks)
    , guardNecks_(necks.active())
  {
    cornerCount_.fill(0);
    for (int v = 0; v < mesh.vertexCount; ++v)
    {
      for (int p = 0; p < PatchCount; ++p)
        if (countAt(v, p) > 0)
          mask_[v] |= (unsigned char)(1u << p);
      if (const int type = cornerType(mask_[v]); type >= 0)
        ++cornerCount_[type];
    }
    tolerance_ = 1e-12 * std::max(mesh.totalArea, 1e-300);
  }

  int run(int maxMoves)
  {
    // A first-in first-out queue of triangles to try, compacted as it is consumed.
    std::vector<int> queue;
    size_t head = 0;
    std::vector<char> queued(size_t(mesh_.triangleCount), 0);
    for (int t = 0; t < mesh_.triangleCount; ++t)
      for (int i = 0; i < 3; ++i)
        if (labels_[mesh_.across(3 * t + i)] != labels_[t])
        {
          queue.push_back(t);
          queued[t] = 1;
          break;
        }
    int moves = 0;
    while (head < queue.size() && moves < maxMoves)
    {
      const int t = queue[head++];
      queued[t] = 0;
      if (head > 4096 && 2 * head > queue.size())
      {
        queue.erase(queue.begin(), queue.begin() + std::ptrdiff_t(head));
        head = 0;
      }
      if (!tryBestMove(t))
        continue;
      ++moves;
      for (int c = 0; c < 3; ++c)
      {
        const int v = mesh_.vertex(t, c);
        for (int k = mesh_.vertexStart[v]; k < mesh_.vertexStart[v + 1]; ++k)
        {
          const int s = mesh_.vertexHalfEdges[k] / 3;
          if (!queued[s])
          {
            queued[s] = 1;
            queue.push_back(s);
          }
        }
      }
    }
    return moves;
  }

  // widenNecks's rounds (PartitionDescent.h). Returns the triangles moved.
  int widen(int maxRounds)
  {
    int moved = 0;
    for (int round = 0; round < maxRounds; ++round)
    {
      const std::vector<PatchNeck> necks = necks_.all();
      if (necks.empty())
        break;
      int movedThisRound = 0;
      for (const PatchNeck& neck : necks)
      {
        // The triangles of other patches around the neck's path, cheapest first.
        std::vector<std::pair<double, int>> candidates;
        for (const int v : neck.path)
          for (int k = mesh_.vertexStart[size_t(v)]; k < mesh_.vertexStart[size_t(v) + 1]; ++k)
          {
            const int t = mesh_.vertexHalfEdges[size_t(k)] / 3;
            const int lock = costs_.locked[size_t(t)];
            if (labels_[size_t(t)] != neck.patch && (lock < 0 || lock == neck.patch))
              candidates.emplace_back(moveChange(t, labels_[size_t(t)], neck.patch), t);
          }
        std::sort(candidates.begin(), candidates.end());
        candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
        // A triangle that touches the patch only at a vertex can join once its neighbours
        // have: passes until one moves nothing.
        for (bool progress = true; progress;)
        {
          progress = false;
          for (const auto& candidate : candidates)
          {
            const int t = candidate.second, from = labels_[size_t(t)];
            if (from == neck.patch || !keepsValid(t, from, neck.patch))
              continue;
            apply(t, from, neck.patch);
            progress = true;
            ++movedThisRound;
          }
        }
      }
      moved += movedThisRound;
      if (movedThisRound == 0)
        break;
    }
    return moved;
  }

private:
  int countAt(int v, int patch) const { return count_[size_t(PatchCount) * v + patch]; }

  // Whether the boundary of t meets the closure of patch (without t itself) in one arc
  // that contains an edge and is not the whole boundary. The boundary is walked as
  // vertex 0, edge 0, vertex 1, edge 1, vertex 2, edge 2.
  bool meetsInOneArc(int t, int patch, bool tInPatch) const
  {
    std::array<bool, 6> in;
    for (int i = 0; i < 3; ++i)
    {
      in[size_t(2 * i)] = countAt(mesh_.vertex(t, i), patch) > (tInPatch ? 1 : 0);
      in[size_t(2 * i + 1)] = labels_[mesh_.across(3 * t + i)] == patch;
    }
    return ht::meetsInOneArc(in);
  }

  bool keepsValid(int t, int from, int to) const
  {
    if (!meetsInOneArc(t, from, true) || !meetsInOneArc(t, to, false))
      return false;
    std::array<int, 8> cornerChange{};
    for (int c = 0; c < 3; ++c)
    {
      const int v = mesh_.vertex(t, c);
      const unsigned before = mask_[v];
      unsigned after = before | (1u << to);
      if (countAt(v, from) == 1)
        after &= ~(1u << from);
      if (std::bitset<PatchCount>(after).count() > 3 || (after & (after >> 1) & 0b010101u))
        return false;
      if (const int type = cornerType(before); type >= 0)
        --cornerChange[type];
      if (const int type = cornerType(after); type >= 0)
        ++cornerChange[type];
    }
    for (int type = 0; type < 8; ++type)
      if (cornerChange[type] != 0 && cornerCount_[type] + cornerChange[type] != 1)
        return false;
    return true;
  }

  double moveChange(int t, int from, int to) const
  {
    double change = costs_.labelCost[size_t(PatchCount) * t + to] -
      costs_.labelCost[size_t(PatchCount) * t + from];
    for (int i = 0; i < 3; ++i)
    {
      const int neighborLabel = labels_[mesh_.across(3 * t + i)];
      change += costs_.edgeWeight[3 * t + i] * ((neighborLabel != to) - (neighborLabel != from));
    }
    return change;
  }

  bool tryBestMove(int t)
  {
    const int from = labels_[t], lock = costs_.locked[t];
    if (lock == from)
      return false;
    std::array<std::pair<double, int>, 3> candidates;
    int candidateCount = 0;
    for (int i = 0; i < 3; ++i)
    {
      const int to = labels_[mesh_.across(3 * t + i)];
      bool seen = to == from || (lock >= 0 && to != lock);
      for (int k = 0; k < candidateCount; ++k)
        seen = seen || candidates[k].second == to;
      if (seen)
        continue;
      const double change = moveChange(t, from, to);
      if (change < -tolerance_)
        candidates[candidateCount++] = { change, to };
    }
    std::sort(candidates.begin(), candidates.begin() + candidateCount);
    for (int k = 0; k < candidateCount; ++k)
    {
      const int to = candidates[k].second;
      if (!keepsValid(t, from, to))
        continue;
      if (guardNecks_)
      {
        const int vertices[3] = { mesh_.vertex(t, 0), mesh_.vertex(t, 1), mesh_.vertex(t, 2) };
        const int before = necks_.countNear(vertices, 3);
        apply(t, from, to);
        if (necks_.countNear(vertices, 3) > before)
        {
          apply(t, to, from);
          continue;
        }
        return true;
      }
      apply(t, from, to);
      return true;
    }
    return false;
  }

  void apply(int t, int from, int to)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int v = mesh_.vertex(t, c);
      if (const int type = cornerType(mask_[v]); type >= 0)
        --cornerCount_[type];
      if (--count_[size_t(PatchCount) * v + from] == 0)
        mask_[v] &= (unsigned char)~(1u << from);
      if (++count_[size_t(PatchCount) * v + to] == 1)
        mask_[v] |= (unsigned char)(1u << to);
      if (const int type = cornerType(mask_[v]); type >= 0)
        ++cornerCount_[type];
    }
    labels_[t] = to;
  }

  const PartitionMesh& mesh_;
  const PartitionCosts& costs_;
  std::vector<int>& labels_;
  std::vector<int> count_; // #6V triangles of each patch around each vertex
  std::vector<unsigned char> mask_; // #V patches around each vertex, bit p for patch p
  NeckFinder necks_; // reads labels_ and mask_ as they change
  bool guardNecks_ = false;
  std::array<int, 8> cornerCount_;
  double tolerance_ = 0;
};
}

int descendValidLayout(const PartitionMesh& mesh, const PartitionCosts& costs,
  std::vector<int>& labels, int maxMoves, const NeckRule& necks)
{
  ValidLayoutDescent descent(mesh, costs, labels, necks);
  return descent.run(maxMoves);
}

NeckRepair widenNecks(const PartitionMesh& mesh, const PartitionCosts& costs,
  std::vector<int>& labels, const NeckRule& rule, int maxRounds, int maxMoves)
{
  NeckRepair repair;
  if (!rule.active())
    return repair;
  repair.necksBefore = int(findPatchNecks(mesh, labels, rule).size());
  repair.necksAfter = repair.necksBefore;
  if (repair.necksBefore == 0)
    return repair;
  const std::vector<int> original = labels;
  {
    // Its moves are not guarded: a round can move a neck outwards before it is gone.
    ValidLayoutDescent widening(mesh, costs, labels, rule);
    widening.widen(maxRounds);
  }
  descendValidLayout(mesh, costs, labels, maxMoves, rule);
  repair.necksAfter = int(findPatchNecks(mesh, labels, rule).size());
  if (repair.necksAfter >= repair.necksBefore)
  {
    labels = original;
    repair.necksAfter = repair.necksBefore;
    repair.undone = true;
    return repair;
  }
  for (size_t t = 0; t < labels.size(); ++t)
    repair.trianglesMoved += labels[t] != original[t];
  return repair;
}
}
