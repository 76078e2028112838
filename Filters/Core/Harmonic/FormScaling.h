// Step 5: scale factors c0, c1, c2 making the frames (c0 e0, c1 e1, c2 e2) of the three
// 1-forms (per-tet constant vectors e_k) as orthogonal as possible:
//
//   E(c) = sum over cyclic (i,j,k) of  integral |c_i c_j e_i x e_j - c_k e_k|^2
//        = sum_k A_k (c_i c_j)^2 + D_k c_k^2 - 6 B c0 c1 c2,
//   A_k = integral |e_i x e_j|^2, D_k = integral |e_k|^2, B = integral det(e0, e1, e2).
//
// c = 0 is a trivial minimizer (E = 0). It is excluded by the constraint
// c0 c1 c2 = Vol(M): the image cuboid [0,c0]x[0,c1]x[0,c2] of a bijective map has the
// solid's volume. Under it the cross term is a constant and, with s = log c,
// E = sum_k A_k Vol^2 exp(-2 s_k) + D_k exp(2 s_k) is strictly convex on the plane
// s0 + s1 + s2 = log Vol: the minimizer is unique. On a box of sides (a,b,c) mapped
// linearly, the minimizer is c = (a,b,c) and E = 0.
#pragma once

#include "Mesh.h"
#include "Status.h"

namespace ht
{
struct FrameIntegrals
{
  Eigen::Vector3d crossNorms = Eigen::Vector3d::Zero(); // A_k (k: the form left out)
  Eigen::Vector3d norms = Eigen::Vector3d::Zero();      // D_k
  double tripleProduct = 0;                             // B
  double volume = 0;                                    // integral of 1
};

// volumes: #T (absolute values are used); e0, e1, e2: #T by 3.
FrameIntegrals integrateFrameTerms(const Eigen::VectorXd& volumes, const Points& e0,
  const Points& e1, const Points& e2);

// The same integrals of the three potentials' gradients, computed tet by tet from the
// mesh (no per-tet arrays) on the core's threads. Summed in fixed blocks of tets, so the
// result does not depend on the number of threads (it may differ from the overload above
// in the last bits: another summation order).
FrameIntegrals integrateFrameTerms(const TetMesh& mesh, const Eigen::VectorXd& u,
  const Eigen::VectorXd& v, const Eigen::VectorXd& w);

double orthogonalityEnergy(const FrameIntegrals& integrals, const Eigen::Vector3d& scales);

// The constrained minimizer. Fails when a form vanishes (D_k = 0 or A_k = 0).
Status orthogonalityScales(const FrameIntegrals& integrals, Eigen::Vector3d& scales);
}
