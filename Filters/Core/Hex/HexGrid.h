// A hexahedral grid of the unit cube, with or without a boundary padding layer, and the
// hex scaled Jacobian of VTK's vtkMeshQuality (verdict), for the hex mesh of a shape
// (vtkHTHexMesh: the grid's points are mapped back into the shape by the inverse map).
//
// Padding (pillowing, Gregson et al. 2011; Livesu et al., PolyCut): the regular grid is
// shrunk into the cube's interior and one layer of hexes joins each of its boundary quads
// to a copy of the quad on the cube's surface. A grid point on a cube edge or corner of
// the shrunk grid has one copy, on the cube's edge or corner, so the layer's hexes along
// the cube's edges are wedge-like in the cube, and no hex has two faces on the surface:
// the shape's smooth surface never has to bend a hex by 90 degrees.
#pragma once

#include "Mesh.h"

#include <array>
#include <vector>

namespace ht
{
using Hexes = Eigen::Matrix<int, Eigen::Dynamic, 8, Eigen::RowMajor>;

struct HexGrid
{
  Points parameter;                      // #V by 3, in the unit cube
  Hexes hexes;                           // #H by 8, VTK_HEXAHEDRON order, positive in parameter
  std::vector<unsigned char> onSurface;  // #V: 1 for points on the cube's surface
};

// n[d] >= 2 points along axis d (fewer are raised to 2). Grid point (i, j, k) has id
// i + n0 (j + n1 k) and its hexes come first, (n0-1)(n1-1)(n2-1) of them in the same order.
// Unpadded: point (i, j, k) at (i / (n0-1), j / (n1-1), k / (n2-1)).
// Padded: at ((i+1) / (n0+1), ...), so that the layer is as thick as the grid's spacing;
// then one surface point per boundary point of the grid, in the order of the grid's ids
// (its coordinates at the grid's extremes set to 0 or 1), then one hex per boundary quad
// of the grid: 2 ((n0-1)(n1-1) + (n1-1)(n2-1) + (n0-1)(n2-1)) of them.
HexGrid hexGrid(std::array<int, 3> n, bool padded);

// The 8 corners' (vertex, its three edge neighbours) of a VTK_HEXAHEDRON, ordered as in
// verdict's hex scaled Jacobian: positive edge determinants on a positive hex.
extern const int hexCorners[8][4];

// verdict's hex scaled Jacobian (vtkMeshQuality, ScaledJacobian): the least of the
// normalized determinants of the three edges at each corner and of the three principal
// axes at the centre; 1 for a cube, <= 0 for an inverted hex. A zero-length edge or
// axis gives DBL_MAX, as verdict does. corners: 8 by 3.
double hexScaledJacobian(const Eigen::Matrix<double, 8, 3>& corners);

struct HexMeshQuality
{
  int inverted = 0;        // hexes with scaled Jacobian <= 0
  double minimum = 1.0;    // least scaled Jacobian (1 for no hexes)
};

// scaled (optional): #H scaled Jacobians.
HexMeshQuality hexMeshQuality(const Points& points, const Hexes& hexes, std::vector<double>* scaled = nullptr);
}
