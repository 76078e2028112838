// The P1 finite-element stiffness matrix of a tet mesh, which is the tetrahedral
// cotangent Laplacian: K_ij = -w_ij for an edge ij with
//   w_ij = 1/6 sum over the tets at ij of l_kl cot(theta_kl),
// kl the opposite edge and theta_kl its dihedral angle, and K_ii = -sum_j K_ij
// (each row sums to zero, constants are in the null space). K is symmetric positive
// semi-definite; the weights w_ij themselves may be negative (obtuse dihedral angles).
#pragma once

#include "TetGeometry.h"

#include <Eigen/Sparse>

namespace ht
{
using SparseMatrix = Eigen::SparseMatrix<double>;

// #V by #V. Degenerate tets contribute nothing. geometry must be computeTetGeometry(mesh);
// the gradients are recomputed on the fly, bit for bit the ones it holds.
SparseMatrix cotangentStiffness(const TetMesh& mesh, const TetGeometry& geometry);
// The same matrix, bit for bit, from the mesh alone (gradients computed on the fly, no
// TetGeometry kept); degenerateTets, when given, gets TetGeometry's count.
SparseMatrix cotangentStiffness(const TetMesh& mesh, int* degenerateTets = nullptr);

// Number of edges whose weight w_ij = -K_ij is negative (strictly below
// -1e-12 times the largest |K_ij|), and the number of edges.
struct WeightSigns
{
  int negative = 0;
  int edges = 0;
};
WeightSigns countNegativeWeights(const SparseMatrix& stiffness);
}
