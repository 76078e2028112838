// Per-tetrahedron geometry of a P1 (piecewise linear) tet mesh.
#pragma once

#include "Mesh.h"

#include <Eigen/Dense>

#include <cmath>

#include <vector>

namespace ht
{
struct TetGeometry
{
  // #T signed volumes: (b-a).((c-a)x(d-a))/6, positive for positively oriented tets.
  Eigen::VectorXd volumes;
  // #T*4 by 3: row 4t+k is the gradient of the k-th barycentric coordinate of tet t
  // (zero rows for degenerate tets).
  Points barycentricGradients;
  // Number of tets whose volume is below 1e-14 of the bounding-box diagonal cubed.
  int degenerateTets = 0;
};

TetGeometry computeTetGeometry(const TetMesh& mesh);

// The volume below which a tet counts as degenerate: 1e-14 times the cube of the
// bounding-box diagonal.
double degenerateVolume(const TetMesh& mesh);

// Tet t's signed volume and the gradients of its four barycentric coordinates (rows 0-3),
// exactly as computeTetGeometry stores them, for loops that need them once and should not
// keep #T x 4 x 3 doubles (fresh memory is slow to touch). False, with zero gradients,
// when |volume| <= tiny.
inline bool tetBarycentricGradients(const TetMesh& mesh, Eigen::Index t, double tiny,
  double& volume, Eigen::Matrix<double, 4, 3, Eigen::RowMajor>& gradients)
{
  const Eigen::RowVector3d a = mesh.points.row(mesh.tets(t, 0));
  Eigen::Matrix3d edges; // rows: b-a, c-a, d-a
  for (int k = 0; k < 3; ++k)
    edges.row(k) = mesh.points.row(mesh.tets(t, k + 1)) - a;
  volume = edges.determinant() / 6.0;
  if (std::abs(volume) <= tiny)
  {
    gradients.setZero();
    return false;
  }
  // The gradients of barycentric coordinates 1..3 are the columns of edges^{-1};
  // the gradient of coordinate 0 is minus their sum.
  const Eigen::Matrix3d inverse = edges.inverse();
  Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
  for (int k = 0; k < 3; ++k)
  {
    gradients.row(k + 1) = inverse.col(k).transpose();
    sum += inverse.col(k).transpose();
  }
  gradients.row(0) = -sum;
  return true;
}

// Gradient of the linear interpolant of vertexValues on each tet: #T by 3.
// These are the 1-forms as piecewise constant vector fields e with
// omega([vi,vj]) = <vj - vi, e>.
Points tetGradients(const TetMesh& mesh, const TetGeometry& geometry,
  const Eigen::VectorXd& vertexValues);

// The unique undirected edges of the tets, #E by 2 with first < second, sorted.
Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> tetEdges(const Tets& tets);
}
