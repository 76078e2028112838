#include "BoundaryPartition.h"

#include "PartitionDescent.h"
#include "PartitionMesh.h"
#include "PartitionSweep.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

namespace ht
{
namespace
{
using Normals = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

constexpr int GuideMergeRounds = 20;

// A round of neck widening moves each side of a neck out by about one ring of triangles
// (the height of a triangle, about 0.9 edge lengths), so a neck of zero width needs about
// widthEdges / 2 rounds; twice that and two more leave room for rounds a lock or the layout
// rules hold back.
int neckWideningRounds(double widthEdges)
{
  return int(std::ceil(widthEdges)) + 2;
}

// Triangle normals diffused over about radius on the dual graph: (M + radius^2 K) x = M n,
// M the triangle areas, K the finite-volume stiffness l / |c_t - c_s| across each edge (c
// the centroids), scaled across creases by evocube's smoothness factor
// exp(-((n_t . n_s - 1) / creaseWidth)^2 / 2) (none when creaseWidth <= 0), so that the
// faces of a CAD part keep their own normals while the bumps of a scanned surface fade.
// Not renormalised (only clamped to length 1): where the normals cancel, around a limb,
// the vector is short and every label costs about the same there. One sparse Cholesky
// solve; the triangle normals when it fails.
Normals diffusedNormals(const PartitionMesh& mesh, double radius, double creaseWidth)
{
  const int n = mesh.triangleCount;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(size_t(4) * n);
  Eigen::MatrixXd rhs(n, 3);
  const double r2 = radius * radius;
  Normals centroid(n, 3);
  for (int t = 0; t < n; ++t)
    centroid.row(t) = (mesh.surface->points.row(mesh.vertex(t, 0)) +
      mesh.surface->points.row(mesh.vertex(t, 1)) + mesh.surface->points.row(mesh.vertex(t, 2))) / 3;
  for (int t = 0; t < n; ++t)
  {
    const double mass = std::max(mesh.area[t], 1e-12 * mesh.totalArea / n + 1e-300);
    rhs.row(t) = mesh.area[t] * mesh.normal.row(t);
    double diagonal = mass;
    for (int i = 0; i < 3; ++i)
    {
      const int h = 3 * t + i, s = mesh.across(h);
      const double d = (centroid.row(t) - centroid.row(s)).norm();
      double w = r2 * mesh.halfEdgeLength[h] / std::max(d, 1e-3 * mesh.meanEdgeLength);
      if (creaseWidth > 0)
      {
        const double x = (mesh.normal.row(t).dot(mesh.normal.row(s)) - 1) / creaseWidth;
        w *= std::max(1e-4, std::exp(-0.5 * x * x));
      }
      diagonal += w;
      entries.emplace_back(t, s, -w);
    }
    entries.emplace_back(t, t, diagonal);
  }
  Eigen::SparseMatrix<double> matrix(n, n);
  matrix.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(matrix);
  Normals result = mesh.normal;
  if (solver.info() != Eigen::Success)
    return result;
  const Eigen::MatrixXd x = solver.solve(rhs);
  for (int t = 0; t < n; ++t)
  {
    const Eigen::RowVector3d value = x.row(t);
    const double norm = value.norm();
    result.row(t) = norm > 1 ? Eigen::RowVector3d(value / norm) : value;
  }
  return result;
}

// The triangle normals smoothed by iterations rounds of averaging onto the vertices (area
// weighted) and back onto the triangles, renormalised. One round reaches about one ring of
// triangles, so features narrower than about sqrt(iterations) rings fade.
Normals averagedNormals(const PartitionMesh& mesh, int iterations)
{
  Normals normals = mesh.normal;
  std::vector<double> atVertex(3 * size_t(mesh.vertexCount));
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    std::fill(atVertex.begin(), atVertex.end(), 0.0);
    for (int t = 0; t < mesh.triangleCount; ++t)
      for (int c = 0; c < 3; ++c)
      {
        double* n = &atVertex[3 * size_t(mesh.vertex(t, c))];
        for (int k = 0; k < 3; ++k)
          n[k] += mesh.area[t] * normals(t, k);
      }
    for (int t = 0; t < mesh.triangleCount; ++t)
    {
      double sum[3] = { 0, 0, 0 };
      for (int c = 0; c < 3; ++c)
      {
        const double* n = &atVertex[3 * size_t(mesh.vertex(t, c))];
        for (int k = 0; k < 3; ++k)
          sum[k] += n[k];
      }
      const double norm = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
      if (norm > 0)
        for (int k = 0; k < 3; ++k)
          normals(t, k) = sum[k] / norm;
    }
  }
  return normals;
}

// The dominant-normal labels of one surface and the passes that smooth and clean them up.
// Locked triangles never change.
class DominantNormalLabels
{
public:
  DominantNormalLabels(const PartitionMesh& mesh, const PartitionCosts& costs,
    const Eigen::Matrix3d& frame, std::vector<int>& labels)
    : mesh_(mesh)
    , costs_(costs)
    , labels_(labels)
  {
    for (int p = 0; p < PatchCount; ++p)
      direction_[p] = patchDirection(frame, p);
  }

  // Each free triangle takes the label whose direction is closest to its normal (#F by 3).
  void labelByNormals(const Normals& normals)
  {
    labels_.resize(size_t(mesh_.triangleCount));
    for (int t = 0; t < mesh_.triangleCount; ++t)
      labels_[t] = locked(t) ? costs_.locked[t] : bestLabel(normals.row(t));
  }

  // Gives each free triangle, in turn, the label of least energy given its neighbours.
  void smooth(int passes)
  {
    const double tolerance = 1e-12 * mesh_.totalArea;
    for (int pass = 0; pass < passes; ++pass)
    {
      bool changed = false;
      for (int t = 0; t < mesh_.triangleCount; ++t)
      {
        if (locked(t))
          continue;
        std::array<double, PatchCount> energy;
        for (int p = 0; p < PatchCount; ++p)
          energy[p] = costs_.labelCost[size_t(PatchCount) * t + p];
        for (int i = 0; i < 3; ++i)
          for (int p = 0; p < PatchCount; ++p)
            if (labels_[mesh_.across(3 * t + i)] != p)
              energy[p] += costs_.edgeWeight[3 * t + i];
        const int best = int(std::min_element(energy.begin(), energy.end()) - energy.begin());
        if (energy[best] < energy[labels_[t]] - tolerance)
        {
          labels_[t] = best;
          changed = true;
        }
      }
      if (!changed)
        break;
    }
  }

  // The edge-connected regions of one label: region[t] its region, order the triangles
  // grouped by region (region r is order[start[r] .. start[r + 1])), each region's area,
  // locked area and count of locked triangles.
  struct Regions
  {
    std::vector<int> region, order, start;
    std::vector<double> area, lockedArea;
    std::vector<int> lockedCount;
  };
  Regions labelRegions() const
  {
    const int count = mesh_.triangleCount;
    Regions r;
    r.region.assign(size_t(count), -1);
    r.order.reserve(size_t(count));
    for (int seed = 0; seed < count; ++seed)
    {
      if (r.region[seed] >= 0)
        continue;
      const int id = int(r.start.size());
      r.start.push_back(int(r.order.size()));
      r.area.push_back(0);
      r.lockedArea.push_back(0);
      r.lockedCount.push_back(0);
      r.region[seed] = id;
      r.order.push_back(seed);
      for (size_t i = r.order.size() - 1; i < r.order.size(); ++i)
      {
        const int t = r.order[i];
        r.area[id] += mesh_.area[t];
        if (locked(t))
        {
          r.lockedArea[id] += mesh_.area[t];
          ++r.lockedCount[id];
        }
        for (int c = 0; c < 3; ++c)
        {
          const int across = mesh_.across(3 * t + c);
          if (r.region[across] < 0 && labels_[across] == labels_[t])
          {
            r.region[across] = id;
            r.order.push_back(across);
          }
        }
      }
    }
    r.start.push_back(count);
    return r;
  }

  // Region-level smoothing: relabels a whole edge-connected region of one label to a
  // neighbouring label when that lowers the energy (the fidelity change of its triangles
  // minus the weight of the border it shares with that label). Smaller regions first;
  // regions holding locked triangles stay. Repeats for at most rounds rounds.
  void mergeRegions(int rounds)
  {
    const int count = mesh_.triangleCount;
    for (int round = 0; round < rounds; ++round)
    {
      const Regions found = labelRegions();
      const std::vector<int>& region = found.region;
      const std::vector<int>& order = found.order;
      const std::vector<int>& regionStart = found.start;
      const std::vector<double>& regionArea = found.area;
      const std::vector<int>& hasLock = found.lockedCount;
      const int regions = int(regionStart.size()) - 1;
      std::vector<int> bySize(static_cast<size_t>(regions));
      std::iota(bySize.begin(), bySize.end(), 0);
      std::sort(bySize.begin(), bySize.end(),
        [&regionArea](int a, int b) { return regionArea[a] < regionArea[b]; });
      std::vector<char> stale(size_t(regions), 0);
      bool changed = false;
      for (int r : bySize)
      {
        if (stale[r] || hasLock[r])
          continue;
        const int own = labels_[order[regionStart[r]]];
        std::array<double, PatchCount> change{};
        std::array<bool, PatchCount> borders{};
        for (int i = regionStart[r]; i < regionStart[r + 1]; ++i)
        {
          const int t = order[i];
          for (int p = 0; p < PatchCount; ++p)
            change[p] += costs_.labelCost[size_t(PatchCount) * t + p] -
              costs_.labelCost[size_t(PatchCount) * t + own];
          for (int c = 0; c < 3; ++c)
          {
            const int h = 3 * t + c, q = labels_[mesh_.across(h)];
            if (q != own)
            {
              change[q] -= costs_.edgeWeight[h];
              borders[q] = true;
            }
          }
        }
        int best = -1;
        for (int p = 0; p < PatchCount; ++p)
          if (borders[p] && change[p] < 0 && (best < 0 || change[p] < change[best]))
            best = p;
        if (best < 0)
          continue;
        for (int i = regionStart[r]; i < regionStart[r + 1]; ++i)
        {
          const int t = order[i];
          labels_[t] = best;
          for (int c = 0; c < 3; ++c)
            stale[region[mesh_.across(3 * t + c)]] = 1;
        }
        changed = true;
      }
      if (!changed)
        break;
    }
  }

  // Moves every region that is not the kept one of its label (the one holding most locked
  // triangles, then the largest) to the label it shares most border edges with. Regions
  // holding locked triangles stay. Returns whether anything moved.
  bool removeIslands()
  {
    const int count = mesh_.triangleCount;
    const Regions found = labelRegions();
    const std::vector<int>& order = found.order; // triangles grouped by region
    const std::vector<int>& regionStart = found.start;
    const std::vector<double>& regionArea = found.area;
    const std::vector<double>& lockedArea = found.lockedArea;
    const int regions = int(regionStart.size()) - 1;

    std::array<int, PatchCount> kept;
    kept.fill(-1);
    for (int r = 0; r < regions; ++r)
    {
      int& keep = kept[labels_[order[regionStart[r]]]];
      if (keep < 0 ||
        std::make_pair(lockedArea[r], regionArea[r]) > std::make_pair(lockedArea[keep], regionArea[keep]))
        keep = r;
    }
    std::vector<int> islands;
    for (int r = 0; r < regions; ++r)
      if (kept[labels_[order[regionStart[r]]]] != r && lockedArea[r] == 0)
        islands.push_back(r);
    // Small islands first, so that a small island inside a larger one follows it.
    std::sort(islands.begin(), islands.end(),
      [&regionArea](int a, int b) { return regionArea[a] < regionArea[b]; });

    bool changed = false;
    for (int r : islands)
    {
      const int own = labels_[order[regionStart[r]]];
      std::array<int, PatchCount> border{};
      Eigen::RowVector3d summed = Eigen::RowVector3d::Zero();
      for (int i = regionStart[r]; i < regionStart[r + 1]; ++i)
      {
        const int t = order[i];
        summed += mesh_.area[t] * mesh_.normal.row(t);
        for (int c = 0; c < 3; ++c)
        {
          const int across = mesh_.across(3 * t + c);
          if (labels_[across] != own)
            ++border[labels_[across]];
        }
      }
      const int most = *std::max_element(border.begin(), border.end());
      if (most == 0)
        continue; // merged with its own label by an earlier move
      unsigned notMost = 0;
      for (int p = 0; p < PatchCount; ++p)
        if (border[p] != most)
          notMost |= 1u << p;
      const int target = bestLabel(summed, notMost);
      for (int i = regionStart[r]; i < regionStart[r + 1]; ++i)
        labels_[order[i]] = target;
      changed = true;
    }
    return changed;
  }

  // Each move merges an island with at least one region of its new label, so the number
  // of regions drops with every move and this ends.
  void removeAllIslands()
  {
    while (removeIslands())
      ;
  }

  // Moves free triangles touched by their opposite patch to their best other label.
  // Returns how many vertices were touched by two opposite patches before the pass.
  int separateOpposites(bool& moved)
  {
    const std::vector<unsigned char> masks = patchVertexMasks(*mesh_.surface, labels_);
    int contacts = 0;
    for (unsigned mask : masks)
      contacts += (mask & (mask >> 1) & 0b010101u) != 0;
    std::vector<int> next = labels_;
    moved = false;
    for (int t = 0; t < mesh_.triangleCount; ++t)
    {
      const int own = labels_[t];
      const unsigned opposite = 1u << oppositePatch(own);
      if (locked(t))
        continue;
      if ((masks[mesh_.vertex(t, 0)] | masks[mesh_.vertex(t, 1)] | masks[mesh_.vertex(t, 2)]) &
        opposite)
      {
        next[t] = bestLabel(mesh_.normal.row(t), (1u << own) | opposite);
        moved = true;
      }
    }
    labels_.swap(next);
    return contacts;
  }

private:
  bool locked(int t) const { return costs_.locked[t] >= 0; }

  // Best label for a (summed) normal among the labels not in excluded (a bitmask).
  int bestLabel(const Eigen::RowVector3d& n, unsigned excluded = 0) const
  {
    int best = -1;
    double bestScore = 0;
    for (int p = 0; p < PatchCount; ++p)
    {
      if (excluded & (1u << p))
        continue;
      const double score = n.dot(direction_[p]);
      if (best < 0 || score > bestScore)
      {
        best = p;
        bestScore = score;
      }
    }
    return best;
  }

  const PartitionMesh& mesh_;
  const PartitionCosts& costs_;
  std::vector<int>& labels_;
  std::array<Eigen::RowVector3d, PatchCount> direction_;
};

// Costs that add, to giving triangle t a label other than guide[t], more than any single
// move can gain elsewhere (twice its area plus the weight of its whole perimeter), so a
// descent on them follows the guide wherever the layout rules let it.
PartitionCosts guidedCosts(const PartitionMesh& mesh, const PartitionCosts& costs,
  const std::vector<int>& guide)
{
  constexpr double pull = 1.5;
  PartitionCosts guided = costs;
  for (int t = 0; t < mesh.triangleCount; ++t)
  {
    double weight = 2 * mesh.area[t];
    for (int i = 0; i < 3; ++i)
      weight += costs.edgeWeight[3 * t + i];
    for (int p = 0; p < PatchCount; ++p)
      if (p != guide[t])
        guided.labelCost[size_t(PatchCount) * t + p] += pull * weight;
  }
  return guided;
}

// Why the inputs cannot be partitioned, or "" when they can.
std::string inputProblem(const SurfaceMesh& surface, const Eigen::Matrix3d& frame,
  const PartitionOptions& options)
{
  if (!frame.allFinite() ||
    !(frame * frame.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-6) ||
    frame.determinant() < 0)
    return "the frame must be an orthonormal right-handed matrix (rows +u, +v, +w)";
  if (!surface.points.allFinite())
    return "the surface has non-finite point coordinates";
  if (!std::isfinite(options.layoutScale) || !std::isfinite(options.creaseWidth))
    return "the layout scale and the crease width must be finite numbers";
  // A huge width would make every neck search cover the whole surface.
  if (!std::isfinite(options.neckWidth) || !std::isfinite(options.neckStretch) ||
    options.neckWidth > 100 || (options.neckWidth > 0 && options.neckStretch < 1))
    return "the neck width must be a finite number of edge lengths up to 100 (0: off) and "
           "the neck stretch at least 1";
  const int triangleCount = int(surface.triangles.rows());
  if (options.lockedLabels.empty())
    return {};
  if (int(options.lockedLabels.size()) != triangleCount)
    return "expected one locked label per triangle: " +
      std::to_string(options.lockedLabels.size()) + " for " + std::to_string(triangleCount) +
      " triangles";
  for (int t = 0; t < triangleCount; ++t)
    if (options.lockedLabels[t] < -1 || options.lockedLabels[t] >= PatchCount)
      return "triangle " + std::to_string(t) + " is locked to label " +
        std::to_string(options.lockedLabels[t]) + ", expected -1..5";
  return {};
}

// Steps 1 and 2 of partitionByDominantNormal; counts the cleanup passes in result.
std::vector<int> cleanedDominantLabels(const PartitionMesh& mesh, const PartitionCosts& costs,
  const Eigen::Matrix3d& frame, const PartitionOptions& options, PartitionResult& result)
{
  std::vector<int> labels;
  DominantNormalLabels cleanup(mesh, costs, frame, labels);
  cleanup.labelByNormals(mesh.normal);
  cleanup.smooth(options.smoothingPasses);
  cleanup.removeAllIslands();
  int fewestContacts = std::numeric_limits<int>::max(), passesWithoutProgress = 0;
  while (result.cleanupPasses < options.maxCleanupPasses)
  {
    ++result.cleanupPasses;
    bool moved = false;
    const int contacts = cleanup.separateOpposites(moved);
    cleanup.removeAllIslands();
    if (!moved)
      break;
    if (contacts < fewestContacts)
    {
      fewestContacts = contacts;
      passesWithoutProgress = 0;
    }
    else if (++passesWithoutProgress >= 2)
      break;
  }
  return labels;
}

// The guide the sweeps follow: dominant labels of averaged normals, smoothed with the
// guide's border weight, then merged region by region.
std::vector<int> guideLabels(const PartitionMesh& mesh, const Eigen::Matrix3d& frame,
  const PartitionOptions& options)
{
  // In units of the mean edge length h: averaging over a radius r takes about
  // (r / h)^2 / 3 rounds, and partitionCosts weighs a border edge by
  // smoothness * h * length.
  const double size = std::sqrt(mesh.totalArea) / std::max(mesh.meanEdgeLength, 1e-300);
  const double radius = std::max(0.0, options.guideAveragingRadius) * size;
  const int rounds = int(std::min(100.0, std::round(radius * radius / 3)));
  const PartitionCosts costs = partitionCosts(mesh, frame,
    std::max(0.0, options.guideBorderWidth) * size, options.lockedLabels);
  std::vector<int> guide;
  DominantNormalLabels coarse(mesh, costs, frame, guide);
  coarse.labelByNormals(averagedNormals(mesh, rounds));
  coarse.smooth(options.smoothingPasses);
  coarse.mergeRegions(GuideMergeRounds);
  coarse.smooth(options.smoothingPasses);
  return guide;
}

// The first locked triangle whose label differs from its lock, or -1.
int firstBrokenLock(const std::vector<int>& locked, const std::vector<int>& labels)
{
  for (size_t t = 0; t < locked.size(); ++t)
    if (locked[t] >= 0 && labels[t] != locked[t])
      return int(t);
  return -1;
}

// Greedy one-to-one assignment of the columns of axes to world axes, largest |dot| first.
std::array<int, 3> matchWorldAxes(const Eigen::Matrix3d& axes)
{
  std::array<int, 3> worldOfAxis{ -1, -1, -1 };
  std::array<bool, 3> worldTaken{};
  for (int step = 0; step < 3; ++step)
  {
    int bestAxis = -1, bestWorld = -1;
    for (int a = 0; a < 3; ++a)
      for (int w = 0; w < 3; ++w)
        if (worldOfAxis[a] < 0 && !worldTaken[w] &&
          (bestAxis < 0 || std::abs(axes(w, a)) > std::abs(axes(bestWorld, bestAxis))))
        {
          bestAxis = a;
          bestWorld = w;
        }
    worldOfAxis[bestAxis] = bestWorld;
    worldTaken[bestWorld] = true;
  }
  return worldOfAxis;
}
}

Eigen::Matrix3d principalAxesFrame(const SurfaceMesh& surface)
{
  // Exact moments of a triangle (a, b, c) of area A: integral of x is A (a + b + c) / 3,
  // integral of x x^T is A / 12 (a a^T + b b^T + c c^T + s s^T) with s = a + b + c.
  double area = 0;
  Eigen::Vector3d firstMoment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d secondMoment = Eigen::Matrix3d::Zero();
  const Eigen::Index vertexCount = surface.points.rows();
  for (Eigen::Index t = 0; t < surface.triangles.rows(); ++t)
  {
    const auto corners = surface.triangles.row(t);
    if ((corners.array() < 0).any() || (corners.array() >= vertexCount).any())
      continue;
    const Eigen::Vector3d a = surface.points.row(corners[0]).transpose();
    const Eigen::Vector3d b = surface.points.row(corners[1]).transpose();
    const Eigen::Vector3d c = surface.points.row(corners[2]).transpose();
    const double triangleArea = 0.5 * (b - a).cross(c - a).norm();
    const Eigen::Vector3d s = a + b + c;
    area += triangleArea;
    firstMoment += triangleArea / 3 * s;
    secondMoment += triangleArea / 12 *
      (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(area > 0) || !std::isfinite(area))
    return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d mean = firstMoment / area;
  const Eigen::Matrix3d covariance = secondMoment / area - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  if (eigen.info() != Eigen::Success)
    return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d values = eigen.eigenvalues(); // ascending
  Eigen::Matrix3d axes = eigen.eigenvectors();        // columns

  const double tolerance = 1e-6 * std::max(std::abs(values[2]), 1e-300);
  const bool lowPair = values[1] - values[0] <= tolerance;
  const bool highPair = values[2] - values[1] <= tolerance;
  if (lowPair && highPair)
    return Eigen::Matrix3d::Identity();
  std::array<int, 3> worldOfAxis;
  if (lowPair || highPair)
  {
    // Only the single axis is defined by the shape; the other two follow the remaining
    // world axes, projected onto the plane normal to it.
    const int single = lowPair ? 2 : 0;
    const int first = lowPair ? 0 : 1, second = lowPair ? 1 : 2;
    const Eigen::Vector3d e = axes.col(single);
    int world = 0;
    e.cwiseAbs().maxCoeff(&world);
    const int w1 = (world + 1) % 3, w2 = (world + 2) % 3;
    axes.col(first) = (Eigen::Vector3d::Unit(w1) - e[w1] * e).normalized();
    axes.col(second) = e.cross(axes.col(first));
    worldOfAxis[single] = world;
    worldOfAxis[first] = w1;
    worldOfAxis[second] = w2;
  }
  else
    worldOfAxis = matchWorldAxes(axes);

  Eigen::Matrix3d frame;
  for (int a = 0; a < 3; ++a)
  {
    const int w = worldOfAxis[a];
    frame.row(w) = axes.col(a).transpose() * (axes(w, a) < 0 ? -1.0 : 1.0);
  }
  if (frame.determinant() < 0)
  {
    int weakest = 0;
    for (int w = 1; w < 3; ++w)
      if (frame(w, w) < frame(weakest, weakest))
        weakest = w;
    frame.row(weakest) *= -1;
  }
  return frame;
}

Eigen::Matrix3d frameFromRotation(const Eigen::Matrix3d& rotation)
{
  return rotation.transpose();
}

Eigen::Matrix3d rotationFromAngles(const Eigen::Vector3d& degrees)
{
  const Eigen::Vector3d radians = degrees * (EIGEN_PI / 180.0);
  return (Eigen::AngleAxisd(radians.z(), Eigen::Vector3d::UnitZ()) *
    Eigen::AngleAxisd(radians.x(), Eigen::Vector3d::UnitX()) *
    Eigen::AngleAxisd(radians.y(), Eigen::Vector3d::UnitY()))
    .toRotationMatrix();
}

double partitionFidelity(const SurfaceMesh& surface, const Eigen::Matrix3d& frame,
  const std::vector<int>& patchOfTriangle)
{
  double area = 0, weighted = 0;
  const Eigen::Index vertexCount = surface.points.rows();
  const Eigen::Index count =
    std::min<Eigen::Index>(surface.triangles.rows(), Eigen::Index(patchOfTriangle.size()));
  for (Eigen::Index t = 0; t < count; ++t)
  {
    const auto corners = surface.triangles.row(t);
    if ((corners.array() < 0).any() || (corners.array() >= vertexCount).any())
      continue;
    const Eigen::RowVector3d a = surface.points.row(corners[0]);
    const Eigen::RowVector3d n =
      (surface.points.row(corners[1]) - a).cross(surface.points.row(corners[2]) - a);
    const double triangleArea = 0.5 * n.norm();
    if (!(triangleArea > 0))
      continue;
    const int patch = patchOfTriangle[size_t(t)];
    const double misfit = patch >= 0 && patch < PatchCount
      ? 1 - n.dot(patchDirection(frame, patch)) / n.norm()
      : 2.0;
    area += triangleArea;
    weighted += triangleArea * misfit;
  }
  return area > 0 ? weighted / area : 0;
}

PartitionResult partitionByDominantNormal(const SurfaceMesh& surface,
  const Eigen::Matrix3d& frame, const PartitionOptions& options)
{
  PartitionResult result;
  auto fail = [&result](const std::string& why) {
    result.layout.valid = false;
    result.layout.failedRule = why;
    return result;
  };
  if (const std::string why = inputProblem(surface, frame, options); !why.empty())
    return fail(why);
  PartitionMesh mesh;
  if (const Status built = buildPartitionMesh(surface, mesh); !built)
    return fail(built.message);
  // The fidelity term of every stage uses the normals diffused over the layout scale.
  PartitionMesh layoutMesh = mesh;
  if (options.layoutScale > 0)
    layoutMesh.normal = diffusedNormals(mesh, options.layoutScale * std::sqrt(mesh.totalArea),
      options.creaseWidth);
  const PartitionCosts costs =
    partitionCosts(layoutMesh, frame, options.smoothness, options.lockedLabels);
  const int maxMoves = 50 * mesh.triangleCount + 1000;
  // The border weight makes single-triangle moves that bulge a straight border uphill, so
  // a descent on the full energy stops early; one on fidelity alone first lets the borders
  // travel to where the normals change, then the full energy straightens them.
  PartitionCosts fidelityOnly = costs;
  std::fill(fidelityOnly.edgeWeight.begin(), fidelityOnly.edgeWeight.end(), 0.0);
  // Then the necks of the polished layout are widened (docs/decisions.md section 35), before
  // the candidates are compared, so a candidate pays for its widening in energy.
  const NeckRule neckRule{ options.neckWidth, options.neckStretch };
  auto polish = [&](std::vector<int>& valid) {
    descendValidLayout(mesh, fidelityOnly, valid, maxMoves);
    descendValidLayout(mesh, costs, valid, maxMoves);
    return widenNecks(
      mesh, costs, valid, neckRule, neckWideningRounds(neckRule.widthEdges), maxMoves);
  };
  struct Candidate
  {
    double energy;
    std::vector<int> labels;
    std::string method;
    NeckRepair necks;
  };
  std::vector<Candidate> candidates;
  auto consider = [&](std::vector<int>& labels, const std::string& method,
                    const NeckRepair& necks) {
    candidates.push_back(
      { labellingEnergy(mesh, costs, labels), std::move(labels), method, necks });
  };

  // Candidate 1: the smoothed dominant-normal labels, cleaned up.
  std::vector<int> labels = cleanedDominantLabels(mesh, costs, frame, options, result);
  CubeLayoutReport layout = checkCubeLayout(surface, mesh.twin, labels);
  std::string problems; // why each candidate was dropped, "; "-separated
  auto drop = [&problems](const std::string& why) {
    problems += (problems.empty() ? "" : "; ") + why;
  };
  if (!layout.valid)
    drop("the cleaned dominant-normal labels: " + layout.failedRule);
  else
  {
    std::vector<int> polished = labels;
    const NeckRepair necks = polish(polished);
    consider(polished, "dominant normal", necks);
  }

  // Candidates 2 to 4: a sweep along each axis, following the coarser guide.
  {
    const std::vector<int> guide = guideLabels(layoutMesh, frame, options);
    const PartitionCosts guided = guidedCosts(mesh, costs, guide);
    for (int axis = 0; axis < 3; ++axis)
    {
      const std::string method = std::string("sweep along ") + patchName(2 * axis);
      std::vector<int> swept;
      if (const Status built = sweepLayout(mesh, costs, frame, guide, axis, swept); !built)
      {
        drop(built.message);
        continue;
      }
      descendValidLayout(mesh, guided, swept, maxMoves);
      const NeckRepair necks = polish(swept);
      if (const int broken = firstBrokenLock(costs.locked, swept); broken >= 0)
      {
        drop("the " + method + " could not keep triangle " + std::to_string(broken) +
          " locked to '" + patchName(costs.locked[broken]) + "'");
        continue;
      }
      consider(swept, method, necks);
    }
  }

  // The sweeps give valid layouts by construction and the descents keep them valid; each
  // is still checked, in the order of energy, and the first valid one is kept.
  std::stable_sort(candidates.begin(), candidates.end(),
    [](const Candidate& a, const Candidate& b) { return a.energy < b.energy; });
  // HT_PARTITION_TRACE: each candidate's energy and why the others were dropped.
  if (std::getenv("HT_PARTITION_TRACE"))
    for (const Candidate& candidate : candidates)
      std::fprintf(stderr,
        "partition candidate %s: energy %.6g, necks %d -> %d, %d triangles moved%s\n",
        candidate.method.c_str(), candidate.energy, candidate.necks.necksBefore,
        candidate.necks.necksAfter, candidate.necks.trianglesMoved,
        candidate.necks.undone ? " (undone)" : "");
  for (Candidate& candidate : candidates)
  {
    const CubeLayoutReport check = checkCubeLayout(surface, mesh.twin, candidate.labels);
    if (!check.valid)
    {
      drop("the " + candidate.method + " is not valid: " + check.failedRule);
      continue;
    }
    layout = check;
    result.patchOfTriangle = std::move(candidate.labels);
    result.method = candidate.method;
    result.necksFound = candidate.necks.necksBefore;
    result.necksLeft = candidate.necks.necksAfter;
    result.neckTrianglesMoved = candidate.necks.trianglesMoved;
    break;
  }
  if (std::getenv("HT_PARTITION_TRACE") && !problems.empty())
    std::fprintf(stderr, "partition candidates dropped: %s\n", problems.c_str());
  if (result.patchOfTriangle.empty())
  {
    result.method = "dominant normal";
    result.patchOfTriangle = std::move(labels);
    layout.valid = false;
    layout.failedRule = problems;
  }
  result.layout = layout;
  result.fidelity = partitionFidelity(surface, frame, result.patchOfTriangle);
  result.energy = labellingEnergy(mesh, costs, result.patchOfTriangle);
  return result;
}
}
