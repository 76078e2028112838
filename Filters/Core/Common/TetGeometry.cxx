#include "TetGeometry.h"

#include "Parallel.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace ht
{
double degenerateVolume(const TetMesh& mesh)
{
  double diagonal = 0;
  if (mesh.points.rows() > 0)
    diagonal = (mesh.points.colwise().maxCoeff() - mesh.points.colwise().minCoeff()).norm();
  return 1e-14 * diagonal * diagonal * diagonal;
}

TetGeometry computeTetGeometry(const TetMesh& mesh)
{
  TetGeometry g;
  const Eigen::Index nt = mesh.tets.rows();
  g.volumes.resize(nt);
  g.barycentricGradients.resize(4 * nt, 3);
  const double tiny = degenerateVolume(mesh);
  std::vector<int> degenerate(size_t(parallelBlocks(nt, 16384)), 0);
  parallelForBlocks(nt, 16384, [&](int64_t block, int64_t begin, int64_t end) {
    Eigen::Matrix<double, 4, 3, Eigen::RowMajor> gradients;
    for (int64_t t = begin; t < end; ++t)
    {
      if (!tetBarycentricGradients(mesh, t, tiny, g.volumes[t], gradients))
        ++degenerate[size_t(block)];
      g.barycentricGradients.middleRows<4>(4 * t) = gradients;
    }
  });
  for (int d : degenerate)
    g.degenerateTets += d;
  return g;
}

Points tetGradients(const TetMesh& mesh, const TetGeometry& geometry,
  const Eigen::VectorXd& vertexValues)
{
  const Eigen::Index nt = mesh.tets.rows();
  Points gradients(nt, 3);
  parallelFor(nt, 16384, [&](int64_t begin, int64_t end) {
    for (int64_t t = begin; t < end; ++t)
    {
      Eigen::RowVector3d g = Eigen::RowVector3d::Zero();
      for (int k = 0; k < 4; ++k)
        g += vertexValues[mesh.tets(t, k)] * geometry.barycentricGradients.row(4 * t + k);
      gradients.row(t) = g;
    }
  });
  return gradients;
}

Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> tetEdges(const Tets& tets)
{
  // Buckets by the smaller vertex (a counting sort), each bucket sorted and deduplicated:
  // linear in the tets but for the small per-vertex sorts, several times faster than
  // sorting all 6 #T pairs at once.
  int vertexCount = 0;
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    for (int k = 0; k < 4; ++k)
      vertexCount = std::max(vertexCount, tets(t, k) + 1);
  std::vector<int> start(size_t(vertexCount) + 1, 0);
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        ++start[size_t(std::min(tets(t, a), tets(t, b))) + 1];
  for (int v = 0; v < vertexCount; ++v)
    start[size_t(v) + 1] += start[size_t(v)];
  std::vector<int> other(size_t(start.back()));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
      {
        const auto [low, high] = std::minmax(tets(t, a), tets(t, b));
        other[size_t(fill[size_t(low)]++)] = high;
      }
  // The buckets are independent: sorted, deduplicated and written out on the threads.
  std::vector<int64_t> offset(size_t(vertexCount) + 1, 0); // output rows, after dedup
  parallelFor(vertexCount, 8192, [&](int64_t begin, int64_t end) {
    for (int64_t v = begin; v < end; ++v)
    {
      auto first = other.begin() + start[size_t(v)], last = other.begin() + start[size_t(v) + 1];
      std::sort(first, last);
      offset[size_t(v) + 1] = std::unique(first, last) - first;
    }
  });
  for (int v = 0; v < vertexCount; ++v)
    offset[size_t(v) + 1] += offset[size_t(v)];
  Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> result(Eigen::Index(offset.back()), 2);
  parallelFor(vertexCount, 8192, [&](int64_t begin, int64_t end) {
    for (int64_t v = begin; v < end; ++v)
      for (int64_t k = 0; k < offset[size_t(v) + 1] - offset[size_t(v)]; ++k)
        result.row(Eigen::Index(offset[size_t(v)] + k)) << int(v), other[size_t(start[size_t(v)] + k)];
  });
  return result;
}
}
