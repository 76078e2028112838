#include "SpatialOrder.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace ht
{
namespace
{
// The 21 low bits of x spread to every third bit.
uint64_t spreadBits(uint64_t x)
{
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}
}

std::vector<int> mortonOrder(const Points& points)
{
  const Eigen::Index n = points.rows();
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  if (n == 0)
    return order;
  const Eigen::RowVector3d lo = points.colwise().minCoeff();
  const double extent = (points.colwise().maxCoeff() - lo).maxCoeff();
  const double scale = extent > 0 ? double((1u << 21) - 1) / extent : 0.0;
  std::vector<std::pair<uint64_t, int>> keyed(static_cast<size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i)
  {
    uint64_t code = 0;
    for (int d = 0; d < 3; ++d)
    {
      double q = (points(i, d) - lo[d]) * scale;
      q = q >= 0 ? std::min(q, double((1u << 21) - 1)) : 0.0; // NaN -> 0
      code |= spreadBits(uint64_t(q)) << d;
    }
    keyed[size_t(i)] = { code, int(i) };
  }
  std::sort(keyed.begin(), keyed.end());
  for (Eigen::Index k = 0; k < n; ++k)
    order[size_t(k)] = keyed[size_t(k)].second;
  return order;
}

TetMesh renumberedMesh(const TetMesh& mesh, const std::vector<int>& order, std::vector<int>& newIndex)
{
  const Eigen::Index n = mesh.points.rows(), nt = mesh.tets.rows();
  newIndex.assign(size_t(n), 0);
  for (Eigen::Index k = 0; k < n; ++k)
    newIndex[size_t(order[size_t(k)])] = int(k);
  TetMesh result;
  result.points.resize(n, 3);
  for (Eigen::Index k = 0; k < n; ++k)
    result.points.row(k) = mesh.points.row(order[size_t(k)]);
  // Counting sort of the tets by their smallest new vertex.
  std::vector<int64_t> start(size_t(n) + 1, 0);
  auto key = [&](Eigen::Index t) {
    int m = newIndex[size_t(mesh.tets(t, 0))];
    for (int c = 1; c < 4; ++c)
      m = std::min(m, newIndex[size_t(mesh.tets(t, c))]);
    return m;
  };
  for (Eigen::Index t = 0; t < nt; ++t)
    ++start[size_t(key(t)) + 1];
  for (Eigen::Index v = 0; v < n; ++v)
    start[size_t(v) + 1] += start[size_t(v)];
  result.tets.resize(nt, 4);
  for (Eigen::Index t = 0; t < nt; ++t)
  {
    const Eigen::Index row = Eigen::Index(start[size_t(key(t))]++);
    for (int c = 0; c < 4; ++c)
      result.tets(row, c) = newIndex[size_t(mesh.tets(t, c))];
  }
  return result;
}
}
