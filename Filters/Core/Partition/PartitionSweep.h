// A cube layout built by construction, following a guide labelling where it can.
#pragma once

#include "PartitionMesh.h"
#include "Status.h"

#include <vector>

namespace ht
{
// mesh: a closed genus-0 surface; costs: the labelling costs (locks included); frame: rows
// +u, +v, +w; guide: #F labels 0..5 of any topology (usually coarse dominant-normal
// labels); axis 0, 1 or 2.
//
// Builds the layout as a sweep along the axis:
//   1. the cap "+axis" (patch 2 axis) is a disk grown triangle by triangle, each addition
//      meeting the disk in one arc of its boundary, inside a region of triangles that the
//      guide gives that label or that fit it nearly as well, its holes filled: of those
//      regions, the one whose disk (the region with every hole but the largest) has the
//      largest projected area onto the face's plane, so that a ring of the label around a
//      neck (a dumbbell's near ball) loses to the shape's end along +axis;
//      bays of the rest cut off by an edge between two of its border vertices join it;
//   2. the cap "-axis" is grown the same way among the triangles that share no vertex with
//      the first cap;
//   3. what is left is a band between the caps. On each cap border four corners are placed
//      where the guide's side labels change in their cyclic order around the axis (a
//      cyclic dynamic program); four vertex-disjoint paths join them (a minimum-cost flow
//      whose edges are cheap along borders of the guide between two adjacent side
//      labels) and cut the band into four disks, which get the four side labels in their
//      cyclic order around the axis, in the rotation of least cost.
// Caps never take, and paths never cross the inside of, a region of triangles locked to
// one other label. On a genus-0 surface with enough triangles the result is a valid cube
// layout; the function fails with a message when a step cannot be done (no four disjoint
// paths: the band is too thin). Locked labels may still be broken (a locked region can
// land in the wrong sector); the caller checks. O(F log F).
Status sweepLayout(const PartitionMesh& mesh, const PartitionCosts& costs,
  const Eigen::Matrix3d& frame, const std::vector<int>& guide, int axis,
  std::vector<int>& labels);
}
