// Step 3 and 4 of the method: the three harmonic 1-forms of the cuboid map.
//
//   omega0 = du: u = 1 on front, 0 on back, harmonic elsewhere (natural condition on the
//            other boundary vertices);
//   omega1 = dv: v = 1 on left, 0 on right;
//   omega2 = dh + df2: h is a 0-form with h = 1 on top and 0 on bottom (here: 1 on top
//            vertices, 0 on all others), so dh is a closed 1-form; the exact correction
//            df2 makes omega2 harmonic: sum_j w_ij (f2_j - f2_i + dh_ij) = 0 at every
//            vertex not on top or bottom, f2 = 0 on top and bottom (so omega2 keeps dh's
//            periods between the two patches).
// Every form is stored by a potential (on a genus-0 solid every closed form is exact):
// omega([a,b]) = potential[b] - potential[a].
#pragma once

#include "HarmonicSolve.h"
#include "Status.h"

#include <vector>

namespace ht
{
struct HarmonicForms
{
  Eigen::VectorXd u, v; // #V potentials of omega0 and omega1
  Eigen::VectorXd h;    // #V the closed form's 0-form
  Eigen::VectorXd f2;   // #V the exact correction
  Eigen::VectorXd w;    // #V h + f2, the potential of omega2
  SolveInfo solveU, solveV, solveW;
  WeightSigns weights;
  int degenerateTets = 0;
  double assemblySeconds = 0;
};

struct HarmonicFormsOptions
{
  SolveOptions solve; // the linear solver of the three Dirichlet problems (see HarmonicSolve.h)
  // When u and v go to hypre (one core: see docs/decisions.md, section 20), w is solved
  // meanwhile on a second thread by Eigen's conjugate gradients (no hypre call), to
  // wCGTolerance; if that fails, by hypre after v. Off: the three in turn through hypre.
  bool overlapW = false;
  double wCGTolerance = 1e-12;
};

// patchMasks: #V bitmasks, bit p set when the vertex lies on patch p (see Mesh.h).
// Fails with a message when a patch has no vertex, when a vertex lies on two opposite
// patches, or when a solve fails.
Status solveHarmonicForms(const TetMesh& mesh, const std::vector<unsigned char>& patchMasks,
  HarmonicForms& forms, const ProgressCallback& progress = {},
  const HarmonicFormsOptions& options = {});

// u with the given Dirichlet patches solved directly (1 on onePatch, 0 on zeroPatch):
// the reference the 1-form route is tested against.
Status solveHarmonicCoordinate(const TetMesh& mesh, const SparseMatrix& stiffness,
  const std::vector<unsigned char>& patchMasks, int onePatch, int zeroPatch,
  Eigen::VectorXd& potential, SolveInfo* info = nullptr, const SolveOptions& options = {});
}
