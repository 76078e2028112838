// Untangling by moving one vertex at a time (Gauss-Seidel over the tangled vertices), each
// to where the worst of its tets is best: the classic optimization-based untangling of
// Freitag and Plassmann (2000), with det J in place of the volume.
//
// For a vertex x, the image volume of every tet around it is affine in x, so
// d_t(x) = det J_t = image volume / source volume is too, and max_x min_t d_t(x) is a
// small linear program. It is solved through the convex penalty
//   Q_tau(x) = sum_t max(0, tau - d_t(x))^2
// by an active-set Newton iteration, for a few targets tau from 0.2 down to 0.002 (det J
// is about 1 on average, the cuboid map's scales multiplying to the solid's volume);
// Q_tau reaches 0 exactly when every tet around x can have det J >= tau. A move is kept
// only when it lowers the number of non-positive tets around x (exact predicate) or keeps
// it and raises the worst det J, so every sweep is monotone.
//
// Sweeps visit the movable vertices of the non-positive tets; after stallSweeps sweeps
// without fewer non-positive tets the set grows by a ring of vertices, up to maxRings.
// Fixed vertices (e.g. the boundary after BoundaryEmbedding.h) never move, so a tet whose
// four vertices are all fixed cannot be repaired here (split interior chords first:
// FlatElements.h).
#pragma once

#include "Mesh.h"
#include "Status.h"

#include <vector>

namespace ht
{
struct LocalUntangleOptions
{
  int maxSweeps = 1000;
  int stallSweeps = 10; // sweeps without progress before the set grows by a ring
  int maxRings = 8;    // rings around the tangled tets at most
  // tau, in turn when stuck, as fractions of the mean |det J| of the vertex's tets
  std::vector<double> targets{ 0.2, 0.05, 0.01, 0.002 };
};

struct LocalUntangleReport
{
  int badBefore = 0, badAfter = 0; // tets not positively oriented (exact predicate)
  int unmovable = 0;               // bad tets with four fixed vertices, at the end
  int sweeps = 0, moves = 0, rings = 0;
  double minJacobianAfter = 0;     // over the tets around moved vertices
  double seconds = 0;
};

// source: positively oriented tets; movable: #V flags; parameter: #V by 3, in place.
// Fails on mismatched sizes or cancellation (parameter is then as it was).
Status untangleLocally(const TetMesh& source, const std::vector<char>& movable,
  Points& parameter, LocalUntangleReport& report, const LocalUntangleOptions& options = {},
  const ProgressCallback& progress = {});
}
