// Similarity transforms that bring one shape onto another, and the comparison of two
// partition frames (docs/decisions.md, "The transfer's correspondence").
//
// A transfer sends a point of M1 to the point of M2 with the same (u, v, w), so the two
// layouts must correspond: front of M1 onto front of M2. The target's layout is chosen in
// the source's frame carried over by the rotation part of a similarity x_source =
// scale * rotation * x_target + translation that brings the target onto the source. This
// file gives that similarity from the shapes' moments or from corresponding landmarks;
// ICP (VTK's) refines the moments' one in the VTK layer (vtkHTAlign).
//
// Frames follow the project's convention (BoundaryPartition.h): rows +u, +v, +w.
#pragma once

#include "Mesh.h"
#include "Status.h"

#include <Eigen/Core>

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

namespace ht
{
// x -> scale * rotation * x + translation (rotation proper, scale > 0).
struct Similarity
{
  double scale = 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return scale * (rotation * x) + translation; }
  Eigen::Matrix4d matrix() const;
  Similarity inverse() const;
  // (this o first)(x) = this(first(x)).
  Similarity after(const Similarity& first) const;
};

// The moments of a solid (tets) or of a surface (triangles), exact per element.
struct ShapeMoments
{
  double measure = 0;                                   // volume or area
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d variances = Eigen::Vector3d::Zero();  // second central moments / measure, descending
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();   // columns: the principal axes in that order
                                                        // (signs as the eigen solver gives them)
  Eigen::Vector3d skewness = Eigen::Vector3d::Zero();   // third central moment along each axis /
                                                        // (measure * sigma^3), for the axes as given
};

// Fails on an empty or degenerate (zero measure, non-finite) input.
Status solidMoments(const TetMesh& mesh, ShapeMoments& moments);
Status surfaceMoments(const SurfaceMesh& surface, ShapeMoments& moments);

struct MomentsAlignmentOptions
{
  // |skewness| below this leaves an axis's sign to the shape's symmetry: the moments
  // cannot tell +a from -a (a box, an ellipsoid, anything mirror-symmetric across the
  // plane normal to a). A uniform solid's skewness along a strongly asymmetric axis is
  // 0.3 to 1; 0.02 is well above what meshing noise gives on a symmetric shape (1e-4).
  double skewnessTolerance = 0.02;
  // Two variances closer than this (relative to the largest) leave the axes in their
  // plane undefined (a solid of revolution, a cube).
  double varianceTolerance = 1e-3;
};

// Similarities bringing target onto source by the moments: centroids matched, scale
// cbrt (volume) or sqrt (area) of the measures' ratio, principal axes matched in order of
// decreasing variance, signs such that the skewness along each axis is positive. The two
// axes of largest |skewness| (on the source) fix the rotation; the third follows from
// them (a proper rotation). candidates[0] is the moments' answer; when an axis's sign is
// not settled (|skewness| < skewnessTolerance for two axes or more) the other proper
// rotations that fit the moments are candidates too (2 or 4 in all: turns by 180 degrees
// about the settled axis, or about each axis), and ambiguity says why in one line, so
// that the caller can choose among them by a distance (vtkHTAlign: the surface distance,
// then ICP). ambiguity also names axes whose variances coincide: then the rotation about
// that axis is arbitrary and only ICP or landmarks can settle it.
struct MomentsAlignment
{
  std::vector<Similarity> candidates;
  std::string ambiguity; // empty when the moments settle the rotation
};
Status alignByMoments(const ShapeMoments& source, const ShapeMoments& target,
  MomentsAlignment& result, const MomentsAlignmentOptions& options = {});

// The least-squares similarity (Umeyama 1991) with to[i] ~ scale R from[i] + t.
// from, to: #N by 3, the same points in the same order. Fails with a message when the
// counts differ, there are fewer than 3 points, a coordinate is not finite, or either
// set is collinear (its second singular value below 1e-6 of the first): no rotation then.
Status similarityFromLandmarks(const Points& from, const Points& to, Similarity& result);

// Landmarks as text: one point per line as x,y,z (commas, optional spaces); empty lines
// and lines starting with '#' are skipped. what names the file in messages.
Status readLandmarks(std::istream& in, const std::string& what, Points& points);

// The frame a shape gets when its pose relates to the source's by rotation (x_source =
// rotation x_target + ...): the source frame's axes carried over, rows sourceFrame *
// rotation.
Eigen::Matrix3d carriedFrame(const Eigen::Matrix3d& sourceFrame, const Eigen::Matrix3d& rotation);

// The angle in degrees of the rotation between the source's frame and the target's frame
// carried into the source's pose by rotation (0 when targetFrame = carriedFrame(...)).
double frameAngle(const Eigen::Matrix3d& sourceFrame, const Eigen::Matrix3d& targetFrame,
  const Eigen::Matrix3d& rotation);

// Frames of two shapes further apart than this (degrees) after alignment get a warning:
// the layouts then do not correspond (docs/decisions.md).
constexpr double FrameAngleWarningDegrees = 5.0;
}
