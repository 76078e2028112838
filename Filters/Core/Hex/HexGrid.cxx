#include "HexGrid.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace ht
{
const int hexCorners[8][4] = { { 0, 1, 3, 4 }, { 1, 2, 0, 5 }, { 2, 3, 1, 6 }, { 3, 0, 2, 7 },
  { 4, 7, 5, 0 }, { 5, 4, 6, 1 }, { 6, 5, 7, 2 }, { 7, 6, 4, 3 } };

namespace
{
double cornerDeterminant(const Eigen::Matrix<double, 8, 3>& x, int corner)
{
  const int* c = hexCorners[corner];
  Eigen::Matrix3d edges;
  for (int l = 0; l < 3; ++l)
    edges.col(l) = (x.row(c[l + 1]) - x.row(c[0])).transpose();
  return edges.determinant();
}
}

HexGrid hexGrid(std::array<int, 3> n, bool padded)
{
  for (int& count : n)
    count = std::max(count, 2);
  const auto id = [&n](int i, int j, int k) { return i + n[0] * (j + n[1] * k); };
  const int gridPoints = n[0] * n[1] * n[2];
  std::vector<int> surfaceCopy(size_t(gridPoints), -1);
  int points = gridPoints;
  if (padded)
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          if (i == 0 || j == 0 || k == 0 || i == n[0] - 1 || j == n[1] - 1 || k == n[2] - 1)
            surfaceCopy[size_t(id(i, j, k))] = points++;
  HexGrid grid;
  grid.parameter.resize(points, 3);
  grid.onSurface.assign(size_t(points), 0);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        const int index[3] = { i, j, k };
        const int p = id(i, j, k);
        bool extreme = false;
        for (int d = 0; d < 3; ++d)
        {
          extreme = extreme || index[d] == 0 || index[d] == n[d] - 1;
          grid.parameter(p, d) = padded ? double(index[d] + 1) / (n[d] + 1) : double(index[d]) / (n[d] - 1);
        }
        if (!padded)
          grid.onSurface[size_t(p)] = extreme;
        else if (extreme)
        {
          const int s = surfaceCopy[size_t(p)];
          grid.onSurface[size_t(s)] = 1;
          for (int d = 0; d < 3; ++d)
            grid.parameter(s, d) = index[d] == 0 ? 0.0 : index[d] == n[d] - 1 ? 1.0 : grid.parameter(p, d);
        }
      }

  const int cells = (n[0] - 1) * (n[1] - 1) * (n[2] - 1);
  const int quads = padded ? 2 * ((n[0] - 1) * (n[1] - 1) + (n[1] - 1) * (n[2] - 1) + (n[0] - 1) * (n[2] - 1)) : 0;
  grid.hexes.resize(cells + quads, 8);
  int h = 0;
  for (int k = 0; k + 1 < n[2]; ++k)
    for (int j = 0; j + 1 < n[1]; ++j)
      for (int i = 0; i + 1 < n[0]; ++i, ++h)
        grid.hexes.row(h) << id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
          id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1);
  if (!padded)
    return grid;
  for (int d = 0; d < 3; ++d)
  {
    const int p = (d + 1) % 3, q = (d + 2) % 3;
    for (int side : { 0, n[d] - 1 })
      for (int b = 0; b + 1 < n[q]; ++b)
        for (int a = 0; a + 1 < n[p]; ++a, ++h)
        {
          int quad[4];
          const int corner[4][2] = { { a, b }, { a + 1, b }, { a + 1, b + 1 }, { a, b + 1 } };
          for (int l = 0; l < 4; ++l)
          {
            int index[3];
            index[d] = side;
            index[p] = corner[l][0];
            index[q] = corner[l][1];
            quad[l] = id(index[0], index[1], index[2]);
          }
          for (int l = 0; l < 4; ++l)
          {
            grid.hexes(h, l) = quad[l];
            grid.hexes(h, l + 4) = surfaceCopy[size_t(quad[l])];
          }
          Eigen::Matrix<double, 8, 3> x;
          for (int l = 0; l < 8; ++l)
            x.row(l) = grid.parameter.row(grid.hexes(h, l));
          if (cornerDeterminant(x, 0) < 0) // the grid on the other side: swap the two quads
            for (int l = 0; l < 4; ++l)
              std::swap(grid.hexes(h, l), grid.hexes(h, l + 4));
        }
  }
  return grid;
}

double hexScaledJacobian(const Eigen::Matrix<double, 8, 3>& x)
{
  const auto combination = [&x](const int (&sign)[8]) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int l = 0; l < 8; ++l)
      v += sign[l] * x.row(l).transpose();
    return v;
  };
  static const int axis1[8] = { -1, 1, 1, -1, -1, 1, 1, -1 };
  static const int axis2[8] = { -1, -1, 1, 1, -1, -1, 1, 1 };
  static const int axis3[8] = { -1, -1, -1, -1, 1, 1, 1, 1 };
  const auto normalized = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                            double& value) {
    const double la = a.squaredNorm(), lb = b.squaredNorm(), lc = c.squaredNorm();
    if (la <= DBL_MIN || lb <= DBL_MIN || lc <= DBL_MIN)
      return false;
    value = a.dot(b.cross(c)) / std::sqrt(la * lb * lc);
    return true;
  };
  double minimum = DBL_MAX, value = 0;
  if (!normalized(combination(axis1), combination(axis2), combination(axis3), value))
    return DBL_MAX;
  minimum = std::min(minimum, value);
  for (const auto& c : hexCorners)
  {
    if (!normalized((x.row(c[1]) - x.row(c[0])).transpose(), (x.row(c[2]) - x.row(c[0])).transpose(),
          (x.row(c[3]) - x.row(c[0])).transpose(), value))
      return DBL_MAX;
    minimum = std::min(minimum, value);
  }
  return minimum;
}

HexMeshQuality hexMeshQuality(const Points& points, const Hexes& hexes, std::vector<double>* scaled)
{
  HexMeshQuality quality;
  if (scaled)
    scaled->assign(size_t(hexes.rows()), 0.0);
  for (Eigen::Index h = 0; h < hexes.rows(); ++h)
  {
    Eigen::Matrix<double, 8, 3> x;
    for (int l = 0; l < 8; ++l)
      x.row(l) = points.row(hexes(h, l));
    const double value = hexScaledJacobian(x);
    if (scaled)
      (*scaled)[size_t(h)] = value;
    quality.minimum = std::min(quality.minimum, value);
    quality.inverted += value <= 0;
  }
  return quality;
}
}
