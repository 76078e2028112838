#include "BfsIntegration.h"

#include <cmath>
#include <limits>
#include <vector>

namespace ht
{
Status integrateFormsBfs(int vertexCount, const Edges& edges, const Eigen::MatrixXd& edgeValues,
  int base, Eigen::MatrixXd& potentials)
{
  if (edgeValues.rows() != edges.rows())
    return Status::failure("integrateFormsBfs: one value row per edge is needed");
  if (base < 0 || base >= vertexCount)
    return Status::failure("integrateFormsBfs: the base vertex is out of range");
  // Compressed adjacency: for each vertex its incident edges in increasing edge order, each
  // with the vertex at its other end (so the walk reads no edge row) and its direction.
  std::vector<int> start(size_t(vertexCount) + 1, 0);
  const Eigen::Index edgeCount = edges.rows();
  for (Eigen::Index e = 0; e < edgeCount; ++e)
  {
    const int a = edges(e, 0), b = edges(e, 1);
    if (a < 0 || a >= vertexCount || b < 0 || b >= vertexCount)
      return Status::failure("integrateFormsBfs: an edge has a vertex out of range");
    ++start[size_t(a) + 1];
    ++start[size_t(b) + 1];
  }
  for (int v = 0; v < vertexCount; ++v)
    start[size_t(v) + 1] += start[size_t(v)];
  struct Step
  {
    int to;
    int signedEdge; // e + 1 when the edge leaves the vertex (a -> b), -(e + 1) otherwise
  };
  std::vector<Step> incident(size_t(start.back()));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int e = 0; e < int(edgeCount); ++e)
    {
      const int a = edges(e, 0), b = edges(e, 1);
      incident[size_t(fill[size_t(a)]++)] = { b, e + 1 };    // leaves a
      incident[size_t(fill[size_t(b)]++)] = { a, -(e + 1) }; // leaves b
    }
  }

  // The walk writes rows of a row-major copy (one cache line per vertex, not one per
  // form) and reads the edge values row-major too; same sums, same bits.
  const Eigen::Index forms = edgeValues.cols();
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const RowMajor values = edgeValues;
  RowMajor psi = RowMajor::Constant(vertexCount, forms, std::numeric_limits<double>::quiet_NaN());
  std::vector<char> seen(size_t(vertexCount), 0);
  std::vector<int> queue;
  queue.reserve(size_t(vertexCount));
  queue.push_back(base);
  seen[size_t(base)] = 1;
  psi.row(base).setZero();
  for (size_t head = 0; head < queue.size(); ++head)
  {
    const int x = queue[head];
    const double* from = psi.data() + Eigen::Index(x) * forms;
    for (int k = start[size_t(x)]; k < start[size_t(x) + 1]; ++k)
    {
      const Step step = incident[size_t(k)];
      if (seen[size_t(step.to)])
        continue;
      seen[size_t(step.to)] = 1;
      const double sign = step.signedEdge > 0 ? 1.0 : -1.0;
      const double* omega = values.data() + Eigen::Index(std::abs(step.signedEdge) - 1) * forms;
      double* to = psi.data() + Eigen::Index(step.to) * forms;
      for (Eigen::Index c = 0; c < forms; ++c)
        to[c] = from[c] + sign * omega[c];
      queue.push_back(step.to);
    }
  }
  potentials = psi;
  if (int(queue.size()) != vertexCount)
    return Status::failure("integrateFormsBfs: " + std::to_string(vertexCount - int(queue.size())) +
      " vertices are not connected to the base vertex");
  return Status::success();
}

double integrationClosureError(const Edges& edges, const Eigen::MatrixXd& edgeValues,
  const Eigen::MatrixXd& potentials)
{
  double worst = 0;
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    worst = std::max(worst, (potentials.row(edges(e, 1)) - potentials.row(edges(e, 0)) -
                              edgeValues.row(e))
                              .cwiseAbs()
                              .maxCoeff());
  return worst;
}
}
