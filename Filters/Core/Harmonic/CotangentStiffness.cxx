#include "CotangentStiffness.h"

#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ht
{
namespace
{
// gradientsOf(t, volume, gradients) gives tet t's signed volume and barycentric gradients.
template <class TetGradients>
SparseMatrix assembleStiffness(const TetMesh& mesh, const TetGradients& gradientsOf)
{
  // K_ij = sum_t |t| grad(phi_i) . grad(phi_j); equal to the cotangent formula and
  // cheaper than computing dihedral angles. Assembled row by row straight into the
  // compressed matrix (K is symmetric, so its rows are its columns): row i gathers the
  // tets at vertex i, so rows are independent (threads need no atomics) and every entry
  // sums its tets in increasing tet order on any number of threads, bit for bit what
  // Eigen's setFromTriplets gave. No triplet list: it was 16 x 16 bytes per tet, and
  // touching fresh memory is what cost most (measured in BENCHMARKS.md).
  const int n = int(mesh.points.rows());
  const int64_t nt = mesh.tets.rows();
  // The corners 4 t + k at each vertex, in increasing t.
  std::vector<int64_t> cornerStart(size_t(n) + 1, 0);
  for (int64_t t = 0; t < nt; ++t)
    for (int k = 0; k < 4; ++k)
      ++cornerStart[size_t(mesh.tets(t, k)) + 1];
  for (int v = 0; v < n; ++v)
    cornerStart[size_t(v) + 1] += cornerStart[size_t(v)];
  std::vector<int64_t> corners(size_t(cornerStart.back()));
  {
    std::vector<int64_t> fill(cornerStart.begin(), cornerStart.end() - 1);
    for (int64_t t = 0; t < nt; ++t)
      for (int k = 0; k < 4; ++k)
        corners[size_t(fill[size_t(mesh.tets(t, k))]++)] = 4 * t + k;
  }

  // Visits the distinct vertices of the tets at v (v included) once each; mark[w] == v
  // when w was seen. mark is per thread, so rows in different threads do not interfere.
  auto neighbours = [&](int v, std::vector<int>& mark, auto&& visit) {
    for (int64_t c = cornerStart[size_t(v)]; c < cornerStart[size_t(v) + 1]; ++c)
    {
      const auto tet = mesh.tets.row(corners[size_t(c)] / 4);
      for (int k = 0; k < 4; ++k)
        if (mark[size_t(tet[k])] != v)
        {
          mark[size_t(tet[k])] = v;
          visit(tet[k]);
        }
    }
  };
  // One contiguous range of rows per thread (each allocates its marks once).
  const int parts = int(std::min<int64_t>(parallelThreads(), std::max(1, n / 4096)));
  auto inParts = [&](auto&& body) {
    parallelForBlocks(parts, 1, [&](int64_t part, int64_t, int64_t) {
      body(int64_t(n) * part / parts, int64_t(n) * (part + 1) / parts);
    });
  };
  std::vector<int64_t> rowStart(size_t(n) + 1, 0);
  inParts([&](int64_t begin, int64_t end) {
    std::vector<int> mark(size_t(n), -1);
    for (int v = int(begin); v < int(end); ++v)
    {
      int64_t count = 0;
      neighbours(v, mark, [&](int) { ++count; });
      rowStart[size_t(v) + 1] = count;
    }
  });
  for (int v = 0; v < n; ++v)
    rowStart[size_t(v) + 1] += rowStart[size_t(v)];

  SparseMatrix stiffness(n, n);
  stiffness.resizeNonZeros(Eigen::Index(rowStart.back()));
  int* outer = stiffness.outerIndexPtr();
  int* inner = stiffness.innerIndexPtr();
  double* values = stiffness.valuePtr();
  for (int v = 0; v <= n; ++v)
    outer[v] = int(rowStart[size_t(v)]);

  inParts([&](int64_t begin, int64_t end) {
    std::vector<int> mark(size_t(n), -1), position(size_t(n), 0);
    Eigen::Matrix<double, 4, 3, Eigen::RowMajor> gradients;
    double volume = 0;
    for (int v = int(begin); v < int(end); ++v)
    {
      int* columns = inner + rowStart[size_t(v)];
      const int size = int(rowStart[size_t(v) + 1] - rowStart[size_t(v)]);
      int count = 0;
      neighbours(v, mark, [&](int w) { columns[count++] = w; });
      std::sort(columns, columns + size);
      double* row = values + rowStart[size_t(v)];
      for (int k = 0; k < size; ++k)
      {
        position[size_t(columns[k])] = k;
        row[k] = 0.0;
      }
      for (int64_t c = cornerStart[size_t(v)]; c < cornerStart[size_t(v) + 1]; ++c)
      {
        const int64_t t = corners[size_t(c)] / 4;
        const int a = int(corners[size_t(c)] % 4);
        gradientsOf(t, volume, gradients);
        volume = std::abs(volume);
        const Eigen::RowVector3d ga = gradients.row(a);
        for (int b = 0; b < 4; ++b)
          row[position[size_t(mesh.tets(t, b))]] += volume * ga.dot(gradients.row(b));
      }
    }
  });
  return stiffness;
}
}

SparseMatrix cotangentStiffness(const TetMesh& mesh, const TetGeometry&)
{
  // Reading the stored gradients back row by row is a random gather over #T x 96 bytes,
  // slower than recomputing them (the same bits, see the header).
  return cotangentStiffness(mesh, nullptr);
}

SparseMatrix cotangentStiffness(const TetMesh& mesh, int* degenerateTets)
{
  const double tiny = degenerateVolume(mesh);
  if (degenerateTets)
  {
    std::vector<int> counts(size_t(parallelBlocks(mesh.tets.rows(), 65536)), 0);
    parallelForBlocks(mesh.tets.rows(), 65536, [&](int64_t block, int64_t begin, int64_t end) {
      for (int64_t t = begin; t < end; ++t)
      {
        const Eigen::RowVector3d a = mesh.points.row(mesh.tets(t, 0));
        Eigen::Matrix3d edges;
        for (int k = 0; k < 3; ++k)
          edges.row(k) = mesh.points.row(mesh.tets(t, k + 1)) - a;
        counts[size_t(block)] += std::abs(edges.determinant() / 6.0) <= tiny;
      }
    });
    *degenerateTets = 0;
    for (int c : counts)
      *degenerateTets += c;
  }
  // The gradients are recomputed at each of a tet's four corners: cheaper than reading
  // them back from a #T x 4 x 3 array at random (and than filling that array).
  return assembleStiffness(mesh,
    [&](int64_t t, double& volume, Eigen::Matrix<double, 4, 3, Eigen::RowMajor>& gradients) {
      tetBarycentricGradients(mesh, t, tiny, volume, gradients);
    });
}


WeightSigns countNegativeWeights(const SparseMatrix& stiffness)
{
  double largest = 0;
  for (int k = 0; k < stiffness.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(stiffness, k); it; ++it)
      largest = std::max(largest, std::abs(it.value()));
  WeightSigns signs;
  for (int k = 0; k < stiffness.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(stiffness, k); it; ++it)
      if (it.row() > it.col())
      {
        ++signs.edges;
        if (-it.value() < -1e-12 * largest)
          ++signs.negative;
      }
  return signs;
}
}
