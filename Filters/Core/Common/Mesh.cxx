#include "Mesh.h"

#include <algorithm>

namespace ht
{
const char* patchName(int patch)
{
  static const char* const names[PatchCount] = { "front", "back", "left", "right", "top",
    "bottom" };
  return (patch >= 0 && patch < PatchCount) ? names[patch] : "invalid";
}

std::vector<int> tetsWithinRings(const TetMesh& mesh, std::vector<int> seeds, int rings)
{
  const Eigen::Index n = mesh.points.rows();
  std::vector<std::vector<int>> tetsOf(static_cast<size_t>(n));
  if (rings > 0)
    for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
      for (int k = 0; k < 4; ++k)
        tetsOf[size_t(mesh.tets(t, k))].push_back(int(t));
  std::vector<char> chosen(size_t(mesh.tets.rows()), 0);
  for (int t : seeds)
    chosen[size_t(t)] = 1;
  size_t ringStart = 0; // the last ring's first tet in seeds
  for (int ring = 0; ring < rings; ++ring)
  {
    std::vector<int> next;
    for (size_t s = ringStart; s < seeds.size(); ++s)
      for (int k = 0; k < 4; ++k)
        for (int u : tetsOf[size_t(mesh.tets(seeds[s], k))])
          if (!chosen[size_t(u)])
          {
            chosen[size_t(u)] = 1;
            next.push_back(u);
          }
    ringStart = seeds.size();
    seeds.insert(seeds.end(), next.begin(), next.end());
  }
  std::sort(seeds.begin(), seeds.end());
  return seeds;
}

std::vector<char> heldOutside(const TetMesh& mesh, const std::vector<int>& region)
{
  std::vector<char> held(size_t(mesh.points.rows()), 1), inRegion(size_t(mesh.tets.rows()), 0);
  for (int t : region)
  {
    inRegion[size_t(t)] = 1;
    for (int l = 0; l < 4; ++l)
      held[size_t(mesh.tets(t, l))] = 0;
  }
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    if (!inRegion[size_t(t)])
      for (int l = 0; l < 4; ++l)
        held[size_t(mesh.tets(t, l))] = 1;
  return held;
}
}
