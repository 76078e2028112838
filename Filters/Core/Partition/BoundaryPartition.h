// The automatic six-patch partition of a closed surface into a cube layout: patches that
// follow the cuboid face each triangle's normal points to most, with a valid layout built
// by construction where the normals alone do not give one.
//
// Frame convention of the project: a frame is a 3 by 3 matrix whose rows are the unit
// directions of the cuboid axes +u, +v, +w, right-handed (row0 x row1 = row2). The
// patches are the faces of the cuboid seen along these axes:
//   front = +u, back = -u, left = +v, right = -v, top = +w, bottom = -w.
// A transfer between two shapes needs the same convention on both, so that "front" of
// one is mapped onto "front" of the other; principalAxesFrame gives each shape a frame
// tied to the world axes for that reason.
#pragma once

#include "CubeLayout.h"
#include "Mesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ht
{
// The principal axes of the area-weighted second moments of the surface (exact per
// triangle), as a frame in the convention above:
//   - the axes are assigned one-to-one to the world axes x, y, z, greedily by the
//     largest |dot| first, and become rows u, v, w in that order (u pairs with x);
//   - each row is flipped so that its dot with its world axis is positive;
//   - if the result is left-handed, the row with the weakest match (smallest dot with
//     its world axis) is flipped.
// So a shape that is nearly aligned with the world axes gets a frame close to the
// identity. Axes whose second moments are equal (within 1e-6 of the largest) are not
// defined by the shape; they are replaced by the world axes projected onto their common
// eigenspace (identity for an isotropic shape such as a cube or a sphere).
// Returns the identity for a surface without area. Unreferenced points are ignored.
Eigen::Matrix3d principalAxesFrame(const SurfaceMesh& surface);

// The frame whose axes are the world axes turned by rotation (rows: rotation times x, y, z),
// so that a shape rotated by rotation keeps the labels it had in the identity frame.
Eigen::Matrix3d frameFromRotation(const Eigen::Matrix3d& rotation);

// The rotation of ParaView's Transform filter for Rotate = (x, y, z) in degrees (and of
// vtkProp3D::SetOrientation): Rz(z) Rx(x) Ry(y), i.e. a point is turned about y first, then
// about x, then about z, each about the fixed world axis. A shape transformed with
// Rotate = degrees gets, with frameFromRotation(rotationFromAngles(degrees)), the labels the
// untransformed shape gets with the world axes.
Eigen::Matrix3d rotationFromAngles(const Eigen::Vector3d& degrees);

struct PartitionOptions
{
  // Weight of the border length against fidelity: a border edge of length l costs
  // smoothness * l * (mean edge length), in the units of area of the fidelity cost
  // area * (1 - n . d). Above about 0.7 the borders start to cut the corners of a cube.
  double smoothness = 0.5;
  // The scale of the layout, as a fraction of sqrt(surface area): the fidelity term of the
  // energy (at every stage: guide, sweeps, descents) uses the triangle normals diffused over
  // about this distance instead of the triangle normals, so that bumps, scales and the
  // sides of limbs do not pull the borders around and each patch stays a compact region
  // (what it changed per mesh: docs/decisions.md, section 19). 0 uses the
  // triangle normals. The diffusion is blocked across creases whose dihedral dot product
  // n_t . n_s falls well below 1 - creaseWidth (evocube's exp(-((dot - 1) / w)^2 / 2)), so a
  // CAD part keeps its borders on its sharp edges; creaseWidth <= 0 diffuses across them.
  double layoutScale = 0.1;
  double creaseWidth = 0.25;
  // Necks (PartitionNecks.h): two borders of one patch closer than neckWidth local edge
  // lengths through the patch while its boundary between them is more than neckStretch
  // times longer. Each candidate's necks are widened after its descents (widenNecks), and
  // a layout without necks is left as it is. neckWidth 2: a tet on the boundary spans up
  // to two surface edges, so borders closer than that can share a tet; neckStretch 5: a tet
  // stretched 5 times (volume kept) has MIPS 8.5, under the project's bound of 10 on the
  // p99, and corners above 23 degrees stay out. neckWidth 0 turns it off.
  // docs/decisions.md section 35.
  double neckWidth = 2.0;
  double neckStretch = 5.0;
  int smoothingPasses = 10; // label-smoothing sweeps over dominant-normal labels
  int maxCleanupPasses = 1; // opposite-contact repairs, each followed by island removal
  // The guide the sweeps follow is labelled on coarser terms, both given as fractions of
  // sqrt(surface area) so that they do not depend on the mesh resolution: normals
  // averaged over about guideAveragingRadius, and a border weight such that a border of
  // length l costs as much as a strip of width guideBorderWidth * l labelled against its
  // normal (larger gives fewer, larger regions).
  double guideAveragingRadius = 0.03;
  double guideBorderWidth = 0.005;
  // Empty, or #F labels: -1 leaves the triangle free, 0..5 fixes its label. Every
  // candidate keeps the locked labels exactly or is dropped.
  std::vector<int> lockedLabels;
};

struct PartitionResult
{
  std::vector<int> patchOfTriangle; // #F Patch labels; empty when the input is malformed
  CubeLayoutReport layout;          // checkCubeLayout of the labels, or the input problem
  int cleanupPasses = 0;            // opposite-contact passes run on the dominant-normal
                                    // labels (step 2 below)
  double fidelity = 0; // area-weighted mean of 1 - n . d over the triangles (their own
                       // normals n, not the diffused ones), d the
                       // direction of the triangle's patch: 0 for a box, at most 2
  double energy = 0;   // labelling energy of the result (PartitionMesh.h, diffused normals)
  std::string method;  // the candidate kept: "dominant normal" or "sweep along <patch>"
  // The kept candidate's necks ((vertex, patch) pairs with a neck partner) before and after
  // widenNecks, and the triangles it moved.
  int necksFound = 0;
  int necksLeft = 0;
  int neckTrianglesMoved = 0;
};

// Area-weighted mean of 1 - n . d_label over the triangles (n the unit normal, d the
// direction of the triangle's patch in frame); 0 for an empty surface. Labels outside 0..5
// count as 2 (the worst).
double partitionFidelity(const SurfaceMesh& surface, const Eigen::Matrix3d& frame,
  const std::vector<int>& patchOfTriangle);

// surface: a closed, consistently oriented, manifold triangle surface of genus 0 (outward
// normals), #V by 3 points (unreferenced ones are ignored) and #F by 3 triangles; frame:
// rows +u, +v, +w (orthonormal, right-handed).
//
// Looks for the cube layout of least labelling energy (fidelity area (1 - n . d) plus
// smoothness times border length, PartitionMesh.h, with n the normals diffused over
// layoutScale) among up to four candidates:
//   1. dominant normal: each free triangle takes the label d maximising n . d, then
//      smoothingPasses sweeps give each free triangle the label of least energy given its
//      neighbours;
//   2. cleanup of those labels: islands (every region of a label but its largest, or the
//      one holding most locked triangles) go to the label they share most border with,
//      then for at most maxCleanupPasses passes, while anything moves and the number of
//      opposite contacts keeps falling, triangles touched by their opposite patch move to
//      their best other label and islands are removed again. A candidate if valid;
//   3. a sweep layout along each axis (sweepLayout) following a guide:
//      the dominant labels of the averaged normals, smoothed with the guide's border
//      weight and merged region by region (a region takes a neighbouring label when that
//      lowers the guide energy). Each is first moved towards the guide by single-triangle
//      moves that keep it valid (descendValidLayout with a pull towards the guide);
//   4. every valid candidate is improved by valid single-triangle moves on fidelity alone,
//      then on the full energy, and its necks are widened (neckWidth, widenNecks); the one
//      of least energy is returned.
// A candidate that breaks a lock is dropped. On a genus-0 surface the result is a valid
// layout unless the surface is very coarse or the locks cannot be met; otherwise
// layout.failedRule says, for each candidate, which rule failed and where, and
// patchOfTriangle holds the step-2 labels. Never throws. About O(F log F) plus one sparse
// Cholesky solve on the dual graph (times per mesh: docs/decisions.md, section 19).
PartitionResult partitionByDominantNormal(const SurfaceMesh& surface,
  const Eigen::Matrix3d& frame, const PartitionOptions& options = {});
}
