// Uses the installed HarmonicTransfer::Core: the stiffness matrix of a tetrahedron split
// at its centroid must have constants in its null space and reproduce linear functions
// at the interior vertex (a P1 property that holds to rounding).
#include "CotangentStiffness.h"
#include "Mesh.h"

#include <cmath>
#include <cstdio>
#include <cstring>

int main()
{
  ht::TetMesh mesh;
  mesh.points.resize(5, 3);
  mesh.points << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.25, 0.25, 0.25;
  mesh.tets.resize(4, 4);
  mesh.tets << 4, 1, 2, 3, 0, 4, 2, 3, 0, 1, 4, 3, 0, 1, 2, 4;

  int degenerate = -1;
  const ht::SparseMatrix stiffness = ht::cotangentStiffness(mesh, &degenerate);
  const Eigen::VectorXd constant = stiffness * Eigen::VectorXd::Ones(5);
  const Eigen::VectorXd linear = stiffness * (mesh.points.col(0) + 2.0 * mesh.points.col(1));
  const double scale = stiffness.coeff(4, 4);
  std::printf("degenerate %d, |K 1| %.3g, (K x)_interior %.3g, K_44 %.3g, patch 0 %s\n", degenerate,
    constant.cwiseAbs().maxCoeff(), std::abs(linear(4)), scale, ht::patchName(ht::Front));
  const bool ok = degenerate == 0 && scale > 0 && constant.cwiseAbs().maxCoeff() < 1e-12 * scale &&
    std::abs(linear(4)) < 1e-12 * scale && std::strcmp(ht::patchName(ht::Front), "front") == 0;
  std::puts(ok ? "consumer ok" : "consumer FAILED");
  return ok ? 0 : 1;
}
