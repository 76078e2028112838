// The frame the partition follows, chosen by how well the cuboid map it leads to can be
// made one to one (docs/decisions.md, "Frame search").
//
// The layout follows the frame's axes (BoundaryPartition.h), and the frame decides more
// than any other option how much the harmonic map folds (fandisk's frames:
// docs/decisions.md, section 21). So the search tries the base frame and turns of it, and
// for each:
//   1. partitions the boundary (partitionByDominantNormal), splits the flat elements (on a
//      copy of the mesh), solves the three harmonic forms and integrates the cuboid map;
//   2. counts its inverted tets (flat by construction excluded) and vertices outside the
//      cuboid: the score before repair;
//   3. the repairTop candidates of least score are repaired (repairBijectivity), and the
//      one left with the fewest inverted tets plus outside vertices wins (ties: the score
//      before repair, then the better partition fidelity). repairTop = 0 (the default)
//      chooses by the score before repair alone: since the repair optimizes the whole map
//      (MapOptimization.h, seconds to minutes per candidate), ranking by it costs more
//      than the search itself.
// Costs one partition and three solves per candidate plus repairTop repairs: for a
// 90k-vertex mesh about 13 times the harmonic part. The search changes the layout a
// transfer relies on, so it is an explicit choice (Frame = Search), never a fallback.
#pragma once

#include "Bijectivity.h"
#include "BoundaryPartition.h"
#include "FlatElements.h"
#include "HarmonicForms.h"

#include <string>
#include <vector>

namespace ht
{
struct FrameSearchOptions
{
  // Turns of the base frame, in degrees about its u, v, w axes (rotationFromAngles); the
  // first should be (0, 0, 0), the base frame itself. The 24 rotations of the cube give
  // the same layout, so the turns lie within 45 degrees.
  std::vector<Eigen::Vector3d> turns = defaultTurns();
  int repairTop = 0;
  PartitionOptions partition;
  FlatElementOptions flat;
  HarmonicFormsOptions forms;
  BijectivityOptions repair; // for the repairTop candidates
  static std::vector<Eigen::Vector3d> defaultTurns();
};

struct FrameCandidate
{
  Eigen::Vector3d turn = Eigen::Vector3d::Zero(); // degrees about the base frame's axes
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity(); // rows +u, +v, +w
  bool valid = false;      // a valid cube layout, and the map could be computed
  std::string failure;     // why not, when !valid
  double fidelity = 0;     // partitionFidelity of its labels
  int inverted = -1;       // inverted tets of the harmonic map (before repair)
  int outside = -1;        // vertices outside the cuboid (before repair)
  int repairedInverted = -1, repairedOutside = -1; // after repairBijectivity; -1: not repaired
  int tets = 0;
  double seconds = 0;
};

struct FrameSearchReport
{
  std::vector<FrameCandidate> candidates;
  int best = -1; // index into candidates
  double seconds = 0;
};

// mesh: the tet mesh before the flat split; boundary: its outward boundary surface
// (extractBoundary(mesh).surface); base: rows +u, +v, +w (e.g. principalAxesFrame).
// best receives the winning frame. Fails when no candidate gives a valid layout and map,
// or when cancelled.
Status searchFrame(const TetMesh& mesh, const SurfaceMesh& boundary, const Eigen::Matrix3d& base,
  Eigen::Matrix3d& best, FrameSearchReport& report, const FrameSearchOptions& options = {},
  const ProgressCallback& progress = {});

// The frame turned by the given angles about its own axes: rows of rotation^T * base.
Eigen::Matrix3d turnFrame(const Eigen::Matrix3d& base, const Eigen::Vector3d& degrees);
}
