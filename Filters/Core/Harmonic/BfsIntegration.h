// Step 6: integrating closed 1-forms along a breadth-first spanning tree.
#pragma once

#include "Status.h"

#include <Eigen/Core>

namespace ht
{
using Edges = Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor>;

// edges: #E by 2 vertex pairs (a, b); edgeValues: #E by k, column c holds the c-th form's
// value omega([a, b]) on the edge oriented from a to b. Visits vertices breadth-first
// from base, setting psi(base) = 0 and psi(y) = psi(x) + omega([x, y]) across each tree
// edge. potentials: #V by k. Fails when the edge graph is not connected.
Status integrateFormsBfs(int vertexCount, const Edges& edges, const Eigen::MatrixXd& edgeValues,
  int base, Eigen::MatrixXd& potentials);

// Largest |omega([a,b]) - (psi(b) - psi(a))| over all edges and forms: zero (to rounding)
// exactly when the forms are closed, i.e. the integral does not depend on the path.
double integrationClosureError(const Edges& edges, const Eigen::MatrixXd& edgeValues,
  const Eigen::MatrixXd& potentials);
}
