// Steps 5 and 6: scale the three harmonic 1-forms for orthogonality and integrate them
// breadth-first into the cuboid map psi = (c0 u, c1 v, c2 w).
#pragma once

#include "HarmonicForms.h"
#include "MapQuality.h"

#include <array>

namespace ht
{
struct CuboidOptions
{
  int baseVertex = -1; // a front-patch vertex; -1 picks the first one
};

struct CuboidMap
{
  // #V normalized coordinates: 0 on back/right/bottom, 1 on front/left/top. They come from
  // the integral, shifted once so the zero patch is at 0 and divided by the scale; never
  // rescaled by their min/max (that would move patches off their faces).
  Eigen::VectorXd u, v, w;
  Points parameter;         // #V by 3: (c0 u, c1 v, c2 w), the mesh in parameter space
  Eigen::Vector3d scales = Eigen::Vector3d::Ones(); // c0, c1, c2
  double energy = 0;           // E(c) at the chosen scales
  double energyUnitScales = 0; // E(c) at c = Vol^(1/3) (1,1,1), for comparison
  int baseVertex = -1;
  double closureError = 0;     // path dependence of the integral (0 for closed forms)
  double patchError = 0;       // max distance of a patch vertex from its face value
  std::array<std::array<double, 2>, 3> range{}; // min/max of u, v, w
  MapQuality quality;
  std::vector<signed char> orientation; // #T, see measureMapQuality
  Eigen::VectorXd jacobian;             // #T
  double scaleSeconds = 0, integrateSeconds = 0, qualitySeconds = 0;
};

Status integrateToCuboid(const TetMesh& mesh, const std::vector<unsigned char>& patchMasks,
  const HarmonicForms& forms, const CuboidOptions& options, CuboidMap& map,
  const ProgressCallback& progress = {});
}
