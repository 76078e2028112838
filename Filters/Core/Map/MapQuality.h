// Quality of a piecewise linear map from a tet mesh to new positions of its vertices
// (the parameter-space mesh): orientation, Jacobian and distortion per tet.
#pragma once

#include "Mesh.h"
#include "Orientation.h"

#include <vector>

namespace ht
{
struct MapQuality
{
  int tets = 0;
  int inverted = 0;      // image orientation opposite to the source's (robust predicate)
  int flatImage = 0;     // image tets of exactly zero volume (robust predicate)
  int flatByConstruction = 0; // all four vertices on one Dirichlet patch: flat whatever the solve
  int degenerateSource = 0;   // source tets of zero volume
  double minJacobian = 0;     // min over tets of det(J) (image volume / source volume, signed)
  double meanJacobian = 0;    // volume-weighted mean of det(J)
  double minMips = 0, meanMips = 0, maxMips = 0; // |J|_F^2 / det(J)^(2/3), ideal 3; positive tets only
  double maxVolumeDistortion = 0; // max of max(det J, 1/det J) after normalizing mean det J to 1
  // Distortion as ../shared/measure/check_distortion.py counts it, over the tets of
  // positive image volume: MIPS = |J|_F^2 / (3 det J^(2/3)), 1 for a similarity (mean
  // weighted by source volume, 99th percentile over tets, max); volume ratio = det J /
  // (total image volume / total source volume), 1 for a volume-preserving map.
  double mipsMean = 0, mipsP99 = 0, mipsMax = 0;
  double volumeRatioMin = 0, volumeRatioP001 = 0; // min and 0.1th percentile
  // Positive tets whose image volume is at most flatThreshold times the largest image
  // volume: numerically flat (point location and interpolation are meaningless there).
  int numericallyFlat = 0;
  double flatThreshold = 1e-14;
  int nonInjective() const { return inverted + flatImage + numericallyFlat; }
};

// Optional per-tet outputs of measureMapQuality, each #T when given.
struct MapQualityArrays
{
  std::vector<signed char>* orientation = nullptr; // +1, 0, -1 relative to the source tet
  Eigen::VectorXd* jacobian = nullptr;             // signed det J
  Eigen::VectorXd* mips = nullptr;                 // as mipsMean; 0 where not positive
  Eigen::VectorXd* volumeRatio = nullptr;          // as volumeRatioMin (signed)
};

// Per-tet outputs are optional: orientation (#T: +1, 0, -1 relative to the source tet),
// jacobian (#T signed det J). patchMasks (#V, may be null) enables flatByConstruction.
MapQuality measureMapQuality(const TetMesh& source, const Points& image,
  const std::vector<unsigned char>* patchMasks = nullptr,
  std::vector<signed char>* orientation = nullptr, Eigen::VectorXd* jacobian = nullptr);
MapQuality measureMapQuality(const TetMesh& source, const Points& image,
  const std::vector<unsigned char>* patchMasks, const MapQualityArrays& arrays);
}
