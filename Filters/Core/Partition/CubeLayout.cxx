#include "CubeLayout.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <bitset>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <utility>

namespace ht
{
namespace
{
int patchCountOf(unsigned mask)
{
  return int(std::bitset<PatchCount>(mask).count());
}

// Bits of the opposite pairs (front/back, left/right, top/bottom) that are both set.
unsigned oppositePairsOf(unsigned mask)
{
  return mask & (mask >> 1) & 0b010101u;
}

std::string patchList(unsigned mask)
{
  std::string list;
  for (int p = 0; p < PatchCount; ++p)
    if (mask & (1u << p))
      list += (list.empty() ? "" : ", ") + std::string(patchName(p));
  return list;
}

int findRoot(std::vector<int>& parent, int i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// Half-edge h = 3 t + i runs from corner i to corner (i + 1) % 3 of triangle t.
int halfEdgeStart(const Triangles& triangles, int h)
{
  return triangles(h / 3, h % 3);
}

int halfEdgeEnd(const Triangles& triangles, int h)
{
  return triangles(h / 3, (h % 3 + 1) % 3);
}

int nextInTriangle(int h)
{
  return 3 * (h / 3) + (h % 3 + 1) % 3;
}

// twin[h]: the half-edge running the other way along the same edge. Returns a message
// naming the first edge that is a border, non-manifold or inconsistently oriented.
std::string pairHalfEdges(const Triangles& triangles, std::vector<int>& twin)
{
  const int halfEdges = int(triangles.rows()) * 3;
  std::vector<std::pair<std::uint64_t, int>> keyed(halfEdges);
  for (int h = 0; h < halfEdges; ++h)
  {
    const int from = halfEdgeStart(triangles, h), to = halfEdgeEnd(triangles, h);
    const int a = std::min(from, to), b = std::max(from, to);
    keyed[h] = { (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b), h };
  }
  std::sort(keyed.begin(), keyed.end());
  twin.assign(halfEdges, -1);
  for (size_t begin = 0; begin < keyed.size();)
  {
    size_t end = begin;
    while (end < keyed.size() && keyed[end].first == keyed[begin].first)
      ++end;
    const int h = keyed[begin].second;
    const int a = halfEdgeStart(triangles, h), b = halfEdgeEnd(triangles, h);
    std::ostringstream why;
    if (end - begin != 2)
      why << "the surface is not a closed edge-manifold: edge (" << a << ", " << b
          << ") is used by " << (end - begin) << " triangle(s), expected 2";
    else if (halfEdgeStart(triangles, keyed[begin + 1].second) != b)
      why << "the surface is not consistently oriented: edge (" << a << ", " << b
          << ") runs the same way in triangles " << h / 3 << " and "
          << keyed[begin + 1].second / 3;
    if (!why.str().empty())
      return why.str();
    twin[h] = keyed[begin + 1].second;
    twin[keyed[begin + 1].second] = h;
    begin = end;
  }
  return {};
}

// The boundary half-edges of a patch (those whose twin lies in another patch) form
// cycles; the successor of boundary half-edge a->b is found by turning around b inside
// the patch, which keeps loops apart even where a patch touches itself at a vertex.
int nextBoundaryHalfEdge(const std::vector<int>& twin, const std::vector<int>& patchOfTriangle,
  int h)
{
  const int patch = patchOfTriangle[h / 3];
  int out = nextInTriangle(h); // b -> x in the same triangle
  for (size_t guard = 0; guard < twin.size(); ++guard)
  {
    if (patchOfTriangle[twin[out] / 3] != patch)
      return out;
    out = nextInTriangle(twin[out]);
  }
  return -1;
}
}

std::vector<unsigned char> patchVertexMasks(const SurfaceMesh& surface,
  const std::vector<int>& patchOfTriangle)
{
  const Eigen::Index vertexCount = surface.points.rows();
  std::vector<unsigned char> masks(size_t(vertexCount), 0);
  const Eigen::Index triangleCount =
    std::min<Eigen::Index>(surface.triangles.rows(), Eigen::Index(patchOfTriangle.size()));
  for (Eigen::Index t = 0; t < triangleCount; ++t)
  {
    const int patch = patchOfTriangle[size_t(t)];
    if (patch < 0 || patch >= PatchCount)
      continue;
    for (int c = 0; c < 3; ++c)
    {
      const int v = surface.triangles(t, c);
      if (v >= 0 && v < vertexCount)
        masks[size_t(v)] |= (unsigned char)(1u << patch);
    }
  }
  return masks;
}

const char* cubeLayoutRuleName(int rule)
{
  static const char* const names[CubeLayoutRuleCount] = { "labels", "closed_manifold",
    "six_patches", "connected", "disks", "three_patches_at_most", "opposites_apart",
    "four_neighbours", "eight_corners" };
  return rule >= 0 && rule < CubeLayoutRuleCount ? names[rule] : "";
}

namespace
{
// Rules 1 (labels only) and 3 to 9, with the half-edge pairing known.
CubeLayoutReport checkPairedLayout(const SurfaceMesh& surface, const std::vector<int>& twin,
  const std::vector<int>& patchOfTriangle);
}

CubeLayoutReport checkCubeLayout(const SurfaceMesh& surface,
  const std::vector<int>& patchOfTriangle)
{
  CubeLayoutReport report;
  const Triangles& triangles = surface.triangles;
  const int triangleCount = int(triangles.rows());
  const int vertexCount = int(surface.points.rows());
  auto fail = [&report](const std::string& why) {
    report.valid = false;
    report.failedRule = why;
    return report;
  };

  // Rule 1: well-formed input.
  if (int(patchOfTriangle.size()) != triangleCount)
    return fail("expected one label per triangle: " + std::to_string(patchOfTriangle.size()) +
      " labels for " + std::to_string(triangleCount) + " triangles");
  for (int t = 0; t < triangleCount; ++t)
  {
    if (patchOfTriangle[t] < 0 || patchOfTriangle[t] >= PatchCount)
      return fail("triangle " + std::to_string(t) + " has label " +
        std::to_string(patchOfTriangle[t]) + ", expected 0..5");
    for (int c = 0; c < 3; ++c)
      if (triangles(t, c) < 0 || triangles(t, c) >= vertexCount)
        return fail("triangle " + std::to_string(t) + " refers to vertex " +
          std::to_string(triangles(t, c)) + " of " + std::to_string(vertexCount));
    if (triangles(t, 0) == triangles(t, 1) || triangles(t, 1) == triangles(t, 2) ||
      triangles(t, 2) == triangles(t, 0))
      return fail("triangle " + std::to_string(t) + " repeats a vertex");
  }

  report.rulePassed[RuleLabels] = true;

  // Rule 2: closed oriented manifold, needed for the edge pairing used below.
  std::vector<int> twin;
  if (std::string why = pairHalfEdges(triangles, twin); !why.empty())
    return fail(why);
  return checkPairedLayout(surface, twin, patchOfTriangle);
}

CubeLayoutReport checkCubeLayout(const SurfaceMesh& surface, const std::vector<int>& twin,
  const std::vector<int>& patchOfTriangle)
{
  CubeLayoutReport report;
  const int triangleCount = int(surface.triangles.rows());
  if (int(patchOfTriangle.size()) != triangleCount || int(twin.size()) != 3 * triangleCount)
  {
    report.failedRule = "expected one label per triangle and one twin per half-edge: " +
      std::to_string(patchOfTriangle.size()) + " labels and " + std::to_string(twin.size()) +
      " twins for " + std::to_string(triangleCount) + " triangles";
    return report;
  }
  for (int t = 0; t < triangleCount; ++t)
    if (patchOfTriangle[t] < 0 || patchOfTriangle[t] >= PatchCount)
    {
      report.failedRule = "triangle " + std::to_string(t) + " has label " +
        std::to_string(patchOfTriangle[t]) + ", expected 0..5";
      return report;
    }
  return checkPairedLayout(surface, twin, patchOfTriangle);
}

namespace
{
CubeLayoutReport checkPairedLayout(const SurfaceMesh& surface, const std::vector<int>& twin,
  const std::vector<int>& patchOfTriangle)
{
  CubeLayoutReport report;
  const Triangles& triangles = surface.triangles;
  const int triangleCount = int(triangles.rows());
  const int vertexCount = int(surface.points.rows());
  auto fail = [&report](const std::string& why) {
    report.valid = false;
    report.failedRule = why;
    return report;
  };

  // Statistics.
  std::array<int, PatchCount> edgeCount{};
  std::array<std::array<int, PatchCount>, PatchCount> sharedEdges{};
  std::vector<int> parent(static_cast<size_t>(triangleCount));
  std::iota(parent.begin(), parent.end(), 0);
  for (int t = 0; t < triangleCount; ++t)
  {
    const int p = patchOfTriangle[t];
    ++report.triangleCount[p];
    const Eigen::RowVector3d a = surface.points.row(triangles(t, 0));
    const Eigen::RowVector3d b = surface.points.row(triangles(t, 1));
    const Eigen::RowVector3d c = surface.points.row(triangles(t, 2));
    report.area[p] += 0.5 * (b - a).cross(c - a).norm();
  }
  for (int h = 0; h < 3 * triangleCount; ++h)
  {
    if (h > twin[h])
      continue; // each edge once
    const int t0 = h / 3, t1 = twin[h] / 3;
    const int p = patchOfTriangle[t0], q = patchOfTriangle[t1];
    ++edgeCount[p];
    if (p == q)
    {
      parent[findRoot(parent, t0)] = findRoot(parent, t1);
      continue;
    }
    ++edgeCount[q];
    ++sharedEdges[p][q];
    ++sharedEdges[q][p];
    ++report.borderEdges;
  }
  for (int t = 0; t < triangleCount; ++t)
    if (findRoot(parent, t) == t)
      ++report.components[patchOfTriangle[t]];

  std::vector<char> visited(size_t(3 * triangleCount), 0);
  for (int h = 0; h < 3 * triangleCount; ++h)
  {
    const int p = patchOfTriangle[h / 3];
    if (visited[h] || patchOfTriangle[twin[h] / 3] == p)
      continue;
    ++report.boundaryLoops[p];
    for (int e = h; e >= 0 && !visited[e]; e = nextBoundaryHalfEdge(twin, patchOfTriangle, e))
      visited[e] = 1;
  }

  const std::vector<unsigned char> masks = patchVertexMasks(surface, patchOfTriangle);
  std::array<int, PatchCount> patchVertices{};
  int crowdedVertex = -1; // first vertex meeting more than three patches
  std::array<int, PatchCount> contactVertices{}; // indexed by the even patch of the pair
  std::array<int, PatchCount> firstContact;
  firstContact.fill(-1);
  std::array<int, 8> cornersOfCombination{};     // bit 0: back, bit 1: right, bit 2: bottom
  std::array<int, 8> firstCornerOfCombination;
  firstCornerOfCombination.fill(-1);
  for (int v = 0; v < vertexCount; ++v)
  {
    const unsigned mask = masks[v];
    for (int p = 0; p < PatchCount; ++p)
      patchVertices[p] += (mask >> p) & 1u;
    const int meeting = patchCountOf(mask);
    if (meeting > 3 && crowdedVertex < 0)
      crowdedVertex = v;
    if (const unsigned pairs = oppositePairsOf(mask))
    {
      ++report.oppositeContactVertices;
      for (int p = 0; p < PatchCount; p += 2)
        if ((pairs >> p) & 1u)
          if (contactVertices[p]++ == 0)
            firstContact[p] = v;
    }
    else if (meeting == 3)
    {
      ++report.corners;
      const int combination =
        ((mask >> Back) & 1u) | (((mask >> Right) & 1u) << 1) | (((mask >> Bottom) & 1u) << 2);
      if (cornersOfCombination[combination]++ == 0)
        firstCornerOfCombination[combination] = v;
    }
  }

  // Rules 3 to 9: every flag first, then the first failure is named below. Rules 4 and 5
  // are flagged over the present patches only.
  std::array<bool, CubeLayoutRuleCount>& passed = report.rulePassed;
  passed.fill(true);
  for (int p = 0; p < PatchCount; ++p)
  {
    for (int q = p + 1; q < PatchCount; ++q)
      if (q != oppositePatch(p) && sharedEdges[p][q] == 0)
        passed[RuleFourNeighbours] = false;
    passed[RuleSixPatches] = passed[RuleSixPatches] && report.triangleCount[p] > 0;
    if (report.triangleCount[p] == 0)
      continue; // rules 4 and 5 over the present patches: a missing one is rule 3's
    passed[RuleConnected] = passed[RuleConnected] && report.components[p] == 1;
    const int euler = patchVertices[p] - edgeCount[p] + report.triangleCount[p];
    passed[RuleDisks] = passed[RuleDisks] && euler == 1 && report.boundaryLoops[p] == 1;
  }
  passed[RuleThreePatchesAtMost] = crowdedVertex < 0;
  passed[RuleOppositesApart] = report.oppositeContactVertices == 0;
  passed[RuleEightCorners] = report.corners == 8 &&
    std::all_of(cornersOfCombination.begin(), cornersOfCombination.end(),
      [](int n) { return n == 1; });

  for (int p = 0; p < PatchCount; ++p)
    if (report.triangleCount[p] == 0)
      return fail(std::string("patch '") + patchName(p) + "' is missing (no triangle has label " +
        std::to_string(p) + ")");
  for (int p = 0; p < PatchCount; ++p)
    if (report.components[p] != 1)
      return fail(std::string("patch '") + patchName(p) + "' is not one connected region (" +
        std::to_string(report.components[p]) + " components)");
  for (int p = 0; p < PatchCount; ++p)
  {
    const int euler = patchVertices[p] - edgeCount[p] + report.triangleCount[p];
    if (euler != 1 || report.boundaryLoops[p] != 1)
      return fail(std::string("patch '") + patchName(p) +
        "' is not a topological disk (Euler characteristic " + std::to_string(euler) + ", " +
        std::to_string(report.boundaryLoops[p]) + " boundary loops)");
  }
  if (crowdedVertex >= 0)
    return fail("vertex " + std::to_string(crowdedVertex) + " meets " +
      std::to_string(patchCountOf(masks[crowdedVertex])) + " patches (" +
      patchList(masks[crowdedVertex]) + "), at most 3 may meet");
  for (int p = 0; p < PatchCount; p += 2)
    if (contactVertices[p] > 0)
      return fail(std::string("opposite patches '") + patchName(p) + "' and '" +
        patchName(oppositePatch(p)) + "' touch at " + std::to_string(contactVertices[p]) +
        " vertices (first: vertex " + std::to_string(firstContact[p]) + ")");
  for (int p = 0; p < PatchCount; ++p)
    for (int q = p + 1; q < PatchCount; ++q)
      if (q != oppositePatch(p) && sharedEdges[p][q] == 0)
        return fail(std::string("patches '") + patchName(p) + "' and '" + patchName(q) +
          "' share no edge, every patch must border the four non-opposite ones");
  if (report.corners != 8)
    return fail("expected 8 corners where three patches meet, found " +
      std::to_string(report.corners));
  for (int combination = 0; combination < 8; ++combination)
    if (cornersOfCombination[combination] != 1)
    {
      const unsigned mask = (1u << ((combination & 1) ? Back : Front)) |
        (1u << ((combination & 2) ? Right : Left)) | (1u << ((combination & 4) ? Bottom : Top));
      std::string where = cornersOfCombination[combination] == 0 ? "none"
        : std::to_string(cornersOfCombination[combination]) + ", first: vertex " +
          std::to_string(firstCornerOfCombination[combination]);
      return fail("the corner where " + patchList(mask) + " meet must occur once, found " +
        where);
    }
  report.valid = true;
  return report;
}
}
}
