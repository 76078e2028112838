#include "BoundaryEmbedding.h"

#include "BoundarySurface.h"
#include "Orientation.h"

#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <bitset>
#include <cmath>
#include <string>

namespace ht
{
namespace
{
int popcount(unsigned mask)
{
  return int(std::bitset<8>(mask).count());
}

int lowestBit(unsigned mask)
{
  int bit = 0;
  while (mask && !(mask & 1u))
  {
    mask >>= 1;
    ++bit;
  }
  return bit;
}

// Exact sign of the 2D orientation of (a, b, c), counterclockwise positive: the 3D
// predicate on the points lifted to z = 0 with (0, 0, 1) as the fourth point.
int orientation2d(double ax, double ay, double bx, double by, double cx, double cy)
{
  const double a[3] = { ax, ay, 0 }, b[3] = { bx, by, 0 }, c[3] = { cx, cy, 0 },
               d[3] = { 0, 0, 1 };
  return orientation3d(a, b, c, d);
}

// The face of patch p: its fixed axis, its two in-plane axes in the cyclic order
// (fixed, first, second), and the sign of the outward normal along the fixed axis.
struct Face
{
  int axis, first, second, sign;
  explicit Face(int patch)
    : axis(patch / 2)
    , first((patch / 2 + 1) % 3)
    , second((patch / 2 + 2) % 3)
    , sign(patch % 2 == 0 ? 1 : -1)
  {
  }
  bool positive(const Points& x, int i, int j, int k) const
  {
    return sign * orientation2d(x(i, first), x(i, second), x(j, first), x(j, second),
                    x(k, first), x(k, second)) > 0;
  }
};

struct Labelled
{
  Triangles triangles;
  std::vector<int> patch; // -1: no single common patch
};

Labelled labelBoundary(const TetMesh& mesh, const std::vector<unsigned char>& masks)
{
  Labelled result;
  result.triangles = extractBoundary(mesh).surface.triangles;
  result.patch.assign(size_t(result.triangles.rows()), -1);
  for (Eigen::Index f = 0; f < result.triangles.rows(); ++f)
  {
    const unsigned common = masks[size_t(result.triangles(f, 0))] &
      masks[size_t(result.triangles(f, 1))] & masks[size_t(result.triangles(f, 2))];
    if (popcount(common) == 1)
      result.patch[size_t(f)] = lowestBit(common);
  }
  return result;
}

// Pool-adjacent-violators: the non-decreasing sequence nearest to values (least squares).
std::vector<double> isotonicRegression(const std::vector<double>& values)
{
  std::vector<double> mean;
  std::vector<int> count;
  for (double value : values)
  {
    mean.push_back(value);
    count.push_back(1);
    while (mean.size() > 1 && mean[mean.size() - 2] > mean.back())
    {
      const size_t last = mean.size() - 1;
      const double merged =
        (mean[last - 1] * count[last - 1] + mean[last] * count[last]) / (count[last - 1] + count[last]);
      count[last - 1] += count[last];
      mean[last - 1] = merged;
      mean.pop_back();
      count.pop_back();
    }
  }
  std::vector<double> result;
  for (size_t block = 0; block < mean.size(); ++block)
    result.insert(result.end(), size_t(count[block]), mean[block]);
  return result;
}

// Stage 1 on the border between patches a and b (different axes).
Status repairBorder(int a, int b, const TetMesh& mesh, const std::vector<unsigned char>& masks,
  const std::vector<std::vector<int>>& neighbours, const Eigen::Vector3d& scales, Points& x,
  bool& repaired)
{
  repaired = false;
  const unsigned key = (1u << a) | (1u << b);
  const int axis = 3 - a / 2 - b / 2; // the free coordinate along this border
  const auto onBorder = [&](int i) { return (masks[size_t(i)] & key) == key; };
  int start = -1, end = -1; // the corners where the coordinate is 0 and scales[axis]
  int vertices = 0;
  for (size_t i = 0; i < masks.size(); ++i)
  {
    if (!onBorder(int(i)))
      continue;
    ++vertices;
    if (popcount(masks[i]) == 3)
      (masks[i] & (1u << (2 * axis)) ? end : start) = int(i);
  }
  const std::string name = std::string(patchName(a)) + "/" + patchName(b) + " border";
  if (start < 0 || end < 0)
    return Status::failure("the " + name + " lacks one of its corners");
  std::vector<int> path{ start };
  std::vector<char> seen(masks.size(), 0);
  seen[size_t(start)] = 1;
  while (path.back() != end)
  {
    int next = -1, choices = 0;
    for (int j : neighbours[size_t(path.back())])
      if (onBorder(j) && !seen[size_t(j)])
      {
        next = j;
        ++choices;
      }
    if (choices != 1)
      return Status::failure("the " + name + " is not a simple path between two corners " +
        "(split the flat elements first)");
    seen[size_t(next)] = 1;
    path.push_back(next);
  }
  if (int(path.size()) != vertices)
    return Status::failure("the " + name + " has vertices off its path between the corners");

  const double length = scales[axis];
  x(start, axis) = 0;
  x(end, axis) = length;
  bool monotone = true;
  for (size_t k = 1; k < path.size(); ++k)
    monotone = monotone && x(path[k], axis) > x(path[k - 1], axis);
  if (monotone)
    return Status::success();

  repaired = true;
  std::vector<double> values, arc{ 0.0 };
  for (int i : path)
    values.push_back(std::clamp(x(i, axis), 0.0, length));
  for (size_t k = 1; k < path.size(); ++k)
    arc.push_back(arc.back() + (mesh.points.row(path[k]) - mesh.points.row(path[k - 1])).norm());
  const std::vector<double> iso = isotonicRegression(values);
  for (size_t k = 1; k + 1 < path.size(); ++k)
    x(path[k], axis) = 0.5 * iso[k] + 0.5 * length * arc[k] / arc.back();
  return Status::success();
}

// tan(theta / 2) for the angle theta between u and v.
double halfAngleTangent(const Eigen::Vector3d& u, const Eigen::Vector3d& v)
{
  const double cross = u.cross(v).norm();
  const double t = u.norm() * v.norm() - u.dot(v);
  return cross > 0 ? t / cross : 1e12;
}

// Stage 2 on patch p's face. triangles: the boundary triangles labelled p.
void repairFace(int p, const std::vector<int>& triangles, const Triangles& all,
  const TetMesh& mesh, const std::vector<unsigned char>& masks, Points& x, bool& repaired,
  int& rings, int& folded)
{
  const Face face(p);
  const auto countFolded = [&](std::vector<int>* seeds) {
    int count = 0;
    for (int f : triangles)
      if (!face.positive(x, all(f, 0), all(f, 1), all(f, 2)))
      {
        ++count;
        if (seeds)
          for (int k = 0; k < 3; ++k)
            seeds->push_back(all(f, k));
      }
    return count;
  };
  repaired = false;
  std::vector<int> seeds;
  folded = countFolded(&seeds);
  if (folded == 0)
    return;
  repaired = true;

  const unsigned interior = 1u << p;
  const Eigen::Index n = mesh.points.rows();
  std::vector<std::vector<int>> trianglesOf(static_cast<size_t>(n));
  for (int f : triangles)
    for (int k = 0; k < 3; ++k)
      trianglesOf[size_t(all(f, k))].push_back(f);
  std::vector<char> inRegion(static_cast<size_t>(n), 0);
  std::vector<int> region;
  const auto add = [&](int i) {
    if (masks[size_t(i)] == interior && !inRegion[size_t(i)])
    {
      inRegion[size_t(i)] = 1;
      region.push_back(i);
    }
  };
  for (int i : seeds)
    add(i);
  int freeVertices = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    freeVertices += masks[size_t(i)] == interior && !trianglesOf[size_t(i)].empty();

  int grown = 0;
  for (int target = 1;; target *= 2)
  {
    for (; grown < target && int(region.size()) < freeVertices; ++grown)
    {
      const std::vector<int> current = region;
      for (int i : current)
        for (int f : trianglesOf[size_t(i)])
          for (int k = 0; k < 3; ++k)
            add(all(f, k));
    }
    const bool whole = int(region.size()) >= freeVertices;
    rings = whole ? -1 : grown;

    // Floater's mean-value map on the region, the rest of the face held.
    std::vector<int> index(static_cast<size_t>(n), -1);
    for (size_t r = 0; r < region.size(); ++r)
      index[size_t(region[r])] = int(r);
    const Eigen::Index m = Eigen::Index(region.size());
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(m, 2);
    for (Eigen::Index r = 0; r < m; ++r)
    {
      const int i = region[size_t(r)];
      double diagonal = 0;
      for (int f : trianglesOf[size_t(i)])
      {
        int corner = 0;
        while (all(f, corner) != i)
          ++corner;
        const int j = all(f, (corner + 1) % 3), l = all(f, (corner + 2) % 3);
        const Eigen::Vector3d ej = (mesh.points.row(j) - mesh.points.row(i)).transpose();
        const Eigen::Vector3d el = (mesh.points.row(l) - mesh.points.row(i)).transpose();
        const double t = halfAngleTangent(ej, el);
        for (const auto& [neighbour, edge] : { std::pair<int, double>{ j, ej.norm() },
               std::pair<int, double>{ l, el.norm() } })
        {
          const double w = t / std::max(edge, 1e-300);
          diagonal += w;
          if (index[size_t(neighbour)] >= 0)
            entries.emplace_back(r, index[size_t(neighbour)], -w);
          else
          {
            rhs(r, 0) += w * x(neighbour, face.first);
            rhs(r, 1) += w * x(neighbour, face.second);
          }
        }
      }
      entries.emplace_back(r, r, diagonal);
    }
    Eigen::SparseMatrix<double> A(m, m);
    A.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
    if (lu.info() == Eigen::Success)
    {
      const Eigen::MatrixX2d y = lu.solve(rhs);
      if (y.allFinite())
        for (Eigen::Index r = 0; r < m; ++r)
        {
          x(region[size_t(r)], face.first) = y(r, 0);
          x(region[size_t(r)], face.second) = y(r, 1);
        }
    }
    folded = countFolded(nullptr);
    if (folded == 0 || whole)
      return;
  }
}
}

int countFoldedBoundaryTriangles(const TetMesh& mesh, const std::vector<unsigned char>& masks,
  const Points& parameter)
{
  const Labelled boundary = labelBoundary(mesh, masks);
  int folded = 0;
  for (Eigen::Index f = 0; f < boundary.triangles.rows(); ++f)
  {
    const int p = boundary.patch[size_t(f)];
    if (p < 0)
      return -1;
    folded += !Face(p).positive(
      parameter, boundary.triangles(f, 0), boundary.triangles(f, 1), boundary.triangles(f, 2));
  }
  return folded;
}

Status embedBoundaryBijectively(const TetMesh& mesh, const std::vector<unsigned char>& masks,
  const Eigen::Vector3d& scales, Points& parameter, BoundaryEmbeddingReport& report)
{
  report = {};
  const Eigen::Index n = mesh.points.rows();
  if (Eigen::Index(masks.size()) != n || parameter.rows() != n)
    return Status::failure("the patch masks or parameter positions do not match the mesh");
  if (!(scales.minCoeff() > 0) || !scales.allFinite())
    return Status::failure("the cuboid scales must be positive");
  const Labelled boundary = labelBoundary(mesh, masks);
  report.boundaryTriangles = int(boundary.triangles.rows());
  for (size_t f = 0; f < boundary.patch.size(); ++f)
    if (boundary.patch[f] < 0)
      return Status::failure("boundary triangle " + std::to_string(f) +
        " does not lie on exactly one patch (split the flat elements first)");

  Points x = parameter;
  for (Eigen::Index i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
    {
      if (masks[size_t(i)] & (1u << (2 * k)))
        x(i, k) = scales[k];
      if (masks[size_t(i)] & (1u << (2 * k + 1)))
        x(i, k) = 0.0;
    }
  report.foldedBefore = countFoldedBoundaryTriangles(mesh, masks, x);

  std::vector<std::vector<int>> neighbours(static_cast<size_t>(n));
  for (Eigen::Index f = 0; f < boundary.triangles.rows(); ++f)
    for (int k = 0; k < 3; ++k)
    {
      const int i = boundary.triangles(f, k), j = boundary.triangles(f, (k + 1) % 3);
      neighbours[size_t(i)].push_back(j);
      neighbours[size_t(j)].push_back(i);
    }
  for (auto& list : neighbours)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  for (int a = 0; a < PatchCount; ++a)
    for (int b = a + 1; b < PatchCount; ++b)
    {
      if (a / 2 == b / 2)
        continue;
      bool repaired = false;
      const Status ok = repairBorder(a, b, mesh, masks, neighbours, scales, x, repaired);
      if (!ok)
        return ok;
      report.bordersRepaired += repaired;
    }

  std::array<std::vector<int>, PatchCount> trianglesOf;
  for (size_t f = 0; f < boundary.patch.size(); ++f)
    trianglesOf[size_t(boundary.patch[f])].push_back(int(f));
  for (int p = 0; p < PatchCount; ++p)
  {
    bool repaired = false;
    int rings = 0, folded = 0;
    repairFace(p, trianglesOf[size_t(p)], boundary.triangles, mesh, masks, x, repaired, rings, folded);
    report.facesRepaired += repaired;
    report.foldedAfter += folded;
    if (repaired && (report.largestRings >= 0 && (rings < 0 || rings > report.largestRings)))
      report.largestRings = rings;
  }
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const double move = (x.row(i) - parameter.row(i)).norm();
    report.movedVertices += move > 0;
    report.maxMove = std::max(report.maxMove, move);
  }
  parameter = x;
  return Status::success();
}
}
