// Untangling by moving one vertex at a time (Gauss-Seidel over the tangled vertices), in
// the spirit of Freitag and Plassmann's optimization-based untangling (2000), with det J
// in place of the volume.
//
// For a vertex x, the image volume of every tet around it is affine in x, so
// d_t(x) = det J_t = image volume / source volume is too. Each move minimizes the convex
// penalty
//   Q(x) = sum_t max(0, tau_t - d_t(x))^2   (+ the cuboid's walls, when box is set)
// by an active-set Newton iteration; Q reaches 0 exactly when every tet around x can have
// det J >= tau_t. Two phases, each through the targets in turn when stuck:
//   focused:  only vertices of non-positive tets move; their non-positive tets aim at
//             target x (mean det J of the vertex's positive tets), a positive tet at
//             min(that, half its det J); a move is kept only when it lowers the number of
//             non-positive tets around x (exact predicate);
//   absolute: every tet around x aims at the target as a det J (about 1 on average, the
//             cuboid map's scales multiplying to the solid's volume), so vertices around
//             the tangles move too and make room.
// After stallSweeps sweeps without fewer non-positive tets the next target (then phase)
// is taken, and at the end the visited set grows by a ring, up to maxRings.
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
  int stallSweeps = 5;  // sweeps without progress before the next target or ring
  int maxRings = 3;    // rings around the tangled tets at most (8 gave the same counts on the six meshes, 2.6x slower)
  // tau, in turn when stuck: first (focused) as fractions of the mean det J of the
  // vertex's positive tets, then as absolute det J
  std::vector<double> targets{ 0.2, 0.05, 0.01, 0.002 };
  // When positive: the cuboid [0, box] movable vertices are kept in (a penalty ten
  // times stronger than the det J terms), and vertices outside it move back.
  Eigen::Vector3d box = Eigen::Vector3d::Zero();
};

struct LocalUntangleReport
{
  int badBefore = 0, badAfter = 0; // tets not positively oriented (exact predicate)
  int unmovable = 0;               // bad tets with four fixed vertices, at the end
  int sweeps = 0, moves = 0, rings = 0;
  double minJacobianAfter = 0;     // over the tets around moved vertices
  double seconds = 0;
};

// The coordinates each vertex may change, from its PatchMask bits (patch p fixes
// coordinate p / 2): 7 inside, two bits on a face, one on a cuboid edge, 0 at a corner.
std::vector<unsigned char> freeAxesOfPatchMasks(const std::vector<unsigned char>& masks);

// source: positively oriented tets; movable: #V bit sets, bit k set when coordinate k of
// the vertex may change (0: fixed; freeAxesOfPatchMasks lets the boundary slide in its
// faces); parameter: #V by 3, in place.
// Fails on mismatched sizes or cancellation (parameter is then as it was).
Status untangleLocally(const TetMesh& source, const std::vector<unsigned char>& movable,
  Points& parameter, LocalUntangleReport& report, const LocalUntangleOptions& options = {},
  const ProgressCallback& progress = {});

// Where single moves stay stuck (every vertex of a tangled tet alone has no position that
// makes its star positive), the vertices of each cluster of tangled tets (tangled tets
// sharing a vertex) and rings - 1 rings around them move together: Levenberg-Marquardt
// on the same penalty, with every tet around them aiming at target times the mean det J
// of their positive tets (a positive tet at no more than half its det J). det J is affine
// in each vertex, so the linearization is exact vertex by vertex. A cluster's move is kept
// only when its tets are fewer tangled (exact predicate) and its vertices stay in the
// box; rings grow from 1 to maxRings until the cluster is untangled.
struct ClusterUntangleOptions
{
  int maxRings = 3;
  int iterations = 200;     // Levenberg-Marquardt steps per cluster and ring count
  int maxVariables = 900;   // a larger region is not tried (dense normal equations)
  int maxClusterTets = 40;  // larger clusters are left to the single moves
  double target = 0.2;
  Eigen::Vector3d box = Eigen::Vector3d::Zero();
};

struct ClusterUntangleReport
{
  int badBefore = 0, badAfter = 0;
  int clusters = 0, improvedClusters = 0, solvedClusters = 0;
  int iterations = 0;
  double seconds = 0;
};

// Arguments as for untangleLocally (movable: the free axes of each vertex).
Status untangleClusters(const TetMesh& source, const std::vector<unsigned char>& movable,
  Points& parameter, ClusterUntangleReport& report, const ClusterUntangleOptions& options = {});
}
