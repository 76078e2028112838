#include "LocalUntangle.h"

#include "MapQuality.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <unordered_map>

namespace ht
{
namespace
{
using SparseMatrix = Eigen::SparseMatrix<double>;

// Tets around each vertex, in compressed rows.
struct VertexTets
{
  std::vector<int> first, incident;
  VertexTets(const TetMesh& mesh)
  {
    const Eigen::Index n = mesh.points.rows(), nt = mesh.tets.rows();
    first.assign(static_cast<size_t>(n) + 1, 0);
    for (Eigen::Index t = 0; t < nt; ++t)
      for (int k = 0; k < 4; ++k)
        ++first[size_t(mesh.tets(t, k)) + 1];
    for (Eigen::Index i = 0; i < n; ++i)
      first[size_t(i) + 1] += first[size_t(i)];
    incident.resize(size_t(first.back()));
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (Eigen::Index t = 0; t < nt; ++t)
      for (int k = 0; k < 4; ++k)
        incident[size_t(fill[size_t(mesh.tets(t, k))]++)] = int(t);
  }
};

double sourceVolume(const TetMesh& mesh, int t)
{
  const auto& tet = mesh.tets.row(t);
  const Eigen::Vector3d p0 = mesh.points.row(tet[0]).transpose();
  return std::max(std::abs((mesh.points.row(tet[1]).transpose() - p0)
                             .dot((mesh.points.row(tet[2]).transpose() - p0)
                                    .cross(mesh.points.row(tet[3]).transpose() - p0))) / 6.0,
    1e-300);
}

// The affine det J of one tet around the moving vertex: d(delta) = b + a . delta.
struct Affine
{
  Eigen::Vector3d a;
  double b;
  double tau = 0; // this tet's target
};

class StarOptimizer
{
public:
  StarOptimizer(const TetMesh& source, Points& x, const std::vector<int>& start,
    const std::vector<int>& incident, const std::vector<double>& volumes,
    const Eigen::Vector3d& box, const std::vector<unsigned char>& freeAxes)
    : box_(box)
    , freeAxes_(freeAxes)
    , source_(source)
    , x_(x)
    , start_(start)
    , incident_(incident)
    , volumes_(volumes)
  {
  }

  // Exact count of non-positive tets around vertex i.
  int badAround(int i) const
  {
    int bad = 0;
    for (int k = start_[size_t(i)]; k < start_[size_t(i) + 1]; ++k)
      bad += !positive(incident_[size_t(k)]);
    return bad;
  }

  bool positive(int t) const
  {
    const auto& tet = source_.tets.row(t);
    return orientation3d(&x_(tet[0], 0), &x_(tet[1], 0), &x_(tet[2], 0), &x_(tet[3], 0)) > 0;
  }

  // Moves vertex i to the minimizer of the penalty of its tets (a convex problem);
  // returns whether it moved.
  //   focused: only a vertex with a non-positive tet moves; its non-positive tets aim at
  //     tau times the mean det J of its positive ones, and a positive tet at no more
  //     than half its current det J, so the move repairs without inflating the others
  //     (the harmonic map compresses some regions a thousandfold).
  //   otherwise: every tet aims at tau (absolute det J); vertices around the tangles move
  //     too, making room.
  bool optimize(int i, double tau, bool focused, double& worst)
  {
    forms_.clear();
    for (int k = start_[size_t(i)]; k < start_[size_t(i) + 1]; ++k)
      forms_.push_back(affine(incident_[size_t(k)], i));
    // A boundary vertex slides in its face (or along its cuboid edge): the fixed
    // coordinates drop out of the problem and stay exactly as they are.
    const unsigned char axes = freeAxes_[size_t(i)];
    for (Affine& f : forms_)
      for (int k = 0; k < 3; ++k)
        if (!(axes & (1u << k)))
          f.a[k] = 0;
    const size_t tets = forms_.size();
    double current = std::numeric_limits<double>::infinity(), positiveSum = 0;
    int positives = 0;
    for (const Affine& f : forms_)
    {
      current = std::min(current, f.b);
      if (f.b > 0)
      {
        positiveSum += f.b;
        ++positives;
      }
    }
    worst = current;
    const bool outside = box_.minCoeff() > 0 &&
      ((x_.row(i).array() < 0).any() || (x_.row(i).array() > box_.transpose().array()).any());
    if (focused)
    {
      if (current > 0 && !outside && badAround(i) == 0)
        return false;
      const double target = tau * (positives > 0 ? positiveSum / positives : 1.0);
      for (Affine& f : forms_)
        f.tau = f.b > 0 ? std::min(target, 0.5 * f.b) : target;
    }
    else
    {
      if (current >= tau && !outside)
        return false;
      for (Affine& f : forms_)
        f.tau = tau;
    }
    if (box_.minCoeff() > 0)
      for (int k = 0; k < 3; ++k)
        if (axes & (1u << k))
      {
        // Inside the cuboid: x_k / c_k >= 0 and 1 - x_k / c_k >= 0, weighted tenfold.
        const double w = 10.0 / box_[k];
        Affine low{ w * Eigen::Vector3d::Unit(k), w * x_(i, k), 0.0 };
        Affine high{ -w * Eigen::Vector3d::Unit(k), w * (box_[k] - x_(i, k)), 0.0 };
        forms_.push_back(low);
        forms_.push_back(high);
      }
    const int badBefore = focused ? badAround(i) : 0;
    Eigen::Vector3d delta = minimizePenalty();
    for (int k = 0; k < 3; ++k)
      if (!(axes & (1u << k)))
        delta[k] = 0;
      else if (box_[k] > 0) // the walls are hard: the move ends inside the closed cuboid
        delta[k] = std::clamp(x_(i, k) + delta[k], 0.0, box_[k]) - x_(i, k);
    if (delta.isZero() || !delta.allFinite())
      return false;
    double moved = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < tets; ++k)
      moved = std::min(moved, forms_[k].b + forms_[k].a.dot(delta));
    const Eigen::RowVector3d old = x_.row(i);
    x_.row(i) += delta.transpose();
    // Kept when fewer of its tets are tangled, or when it came back into the cuboid
    // without tangling more.
    const int badNow = focused ? badAround(i) : 0;
    if (focused && badNow >= badBefore && !(outside && badNow == badBefore))
    {
      x_.row(i) = old;
      return false;
    }
    worst = moved;
    return true;
  }

private:
  // det J of tet t as an affine function of the displacement of its vertex i.
  Affine affine(int t, int i) const
  {
    const auto& tet = source_.tets.row(t);
    int k = 0;
    while (tet[k] != i)
      ++k;
    // Even permutations of (0 1 2 3) that bring vertex k first; the gradient of the
    // volume (p1 - p0) . ((p2 - p0) x (p3 - p0)) / 6 with respect to p0 is
    // -((p2 - p1) x (p3 - p1)) / 6.
    static const int order[4][4] = { { 0, 1, 2, 3 }, { 1, 0, 3, 2 }, { 2, 3, 0, 1 }, { 3, 2, 1, 0 } };
    const Eigen::Vector3d p0 = x_.row(tet[order[k][0]]).transpose();
    const Eigen::Vector3d p1 = x_.row(tet[order[k][1]]).transpose();
    const Eigen::Vector3d p2 = x_.row(tet[order[k][2]]).transpose();
    const Eigen::Vector3d p3 = x_.row(tet[order[k][3]]).transpose();
    const double volume = (p1 - p0).dot((p2 - p0).cross(p3 - p0)) / 6.0;
    const Eigen::Vector3d gradient = -(p2 - p1).cross(p3 - p1) / 6.0;
    const double v = volumes_[size_t(t)];
    return { gradient / v, volume / v };
  }

  // Active-set Newton iteration on Q_tau(delta) = sum max(0, tau - d(delta))^2.
  Eigen::Vector3d minimizePenalty() const
  {
    Eigen::Vector3d delta = Eigen::Vector3d::Zero();
    const auto penalty = [&](const Eigen::Vector3d& d) {
      double q = 0;
      for (const Affine& f : forms_)
      {
        const double r = f.tau - f.b - f.a.dot(d);
        if (r > 0)
          q += r * r;
      }
      return q;
    };
    double q = penalty(delta);
    for (int iteration = 0; iteration < 30 && q > 0; ++iteration)
    {
      Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
      Eigen::Vector3d g = Eigen::Vector3d::Zero();
      for (const Affine& f : forms_)
      {
        const double r = f.tau - f.b - f.a.dot(delta);
        if (r > 0)
        {
          H += f.a * f.a.transpose();
          g -= r * f.a;
        }
      }
      // Fewer than three independent active gradients leave H singular: a small
      // multiple of its trace keeps the step finite.
      H.diagonal().array() += 1e-9 * H.trace() + 1e-300;
      const Eigen::Vector3d step = -H.ldlt().solve(g);
      double alpha = 1;
      bool improved = false;
      for (int halving = 0; halving < 30; ++halving, alpha *= 0.5)
      {
        const double next = penalty(delta + alpha * step);
        if (next < q)
        {
          delta += alpha * step;
          improved = q - next > 1e-14 * q;
          q = next;
          break;
        }
      }
      if (!improved)
        break;
    }
    return delta;
  }

  const Eigen::Vector3d box_;
  const std::vector<unsigned char>& freeAxes_;
  const TetMesh& source_;
  Points& x_;
  const std::vector<int>& start_;
  const std::vector<int>& incident_;
  const std::vector<double>& volumes_;
  std::vector<Affine> forms_;
};
}

std::vector<unsigned char> freeAxesOfPatchMasks(const std::vector<unsigned char>& masks)
{
  std::vector<unsigned char> axes(masks.size(), 7);
  for (size_t i = 0; i < masks.size(); ++i)
    for (int patch = 0; patch < PatchCount; ++patch)
      if (masks[i] & (1u << patch))
        axes[i] &= static_cast<unsigned char>(~(1u << (patch / 2)));
  return axes;
}

Status untangleLocally(const TetMesh& source, const std::vector<unsigned char>& movable,
  Points& parameter, LocalUntangleReport& report, const LocalUntangleOptions& options,
  const ProgressCallback& progress)
{
  const auto start = std::chrono::steady_clock::now();
  report = {};
  const Eigen::Index n = source.points.rows(), nt = source.tets.rows();
  if (Eigen::Index(movable.size()) != n || parameter.rows() != n)
    return Status::failure("the movable flags or parameter positions do not match the mesh");
  for (Eigen::Index t = 0; t < nt; ++t)
    for (int k = 0; k < 4; ++k)
      if (source.tets(t, k) < 0 || source.tets(t, k) >= n)
        return Status::failure("tet " + std::to_string(t) + " has a vertex index out of range");

  const VertexTets star(source);
  const std::vector<int>& first = star.first;
  const std::vector<int>& incident = star.incident;
  std::vector<double> volumes(static_cast<size_t>(nt));
  for (Eigen::Index t = 0; t < nt; ++t)
    volumes[size_t(t)] = sourceVolume(source, int(t));

  Points x = parameter;
  StarOptimizer optimizer(source, x, first, incident, volumes, options.box, movable);
  const auto badTets = [&]() {
    std::vector<int> bad;
    for (Eigen::Index t = 0; t < nt; ++t)
      if (!optimizer.positive(int(t)))
        bad.push_back(int(t));
    return bad;
  };
  std::vector<int> bad = badTets();
  std::vector<char> badFlag(static_cast<size_t>(nt), 0);
  for (int t : bad)
    badFlag[size_t(t)] = 1;
  report.badBefore = int(bad.size());
  int best = report.badBefore, stalled = 0, rings = 0, level = 0;
  Points bestPositions = x; // the absolute phase can tangle more than it untangles
  std::vector<char> queued(static_cast<size_t>(n), 0);
  std::vector<int> lastQueue; // the entries of queued that are set
  const auto isOutside = [&](int i) {
    return options.box.minCoeff() > 0 && movable[size_t(i)] &&
      ((x.row(i).array() < 0).any() || (x.row(i).array() > options.box.transpose().array()).any());
  };
  std::vector<int> outside;
  for (Eigen::Index i = 0; i < n; ++i)
    if (isOutside(int(i)))
      outside.push_back(int(i));
  double minJ = std::numeric_limits<double>::infinity();
  for (int sweep = 0; sweep < options.maxSweeps && !bad.empty(); ++sweep)
  {
    if (!reportProgress(progress, double(sweep) / options.maxSweeps, "untangle locally"))
      return Status::failure("cancelled");
    // The movable vertices of the tets below the target, grown by `rings` rings.
    std::vector<int> queue;
    for (int i : lastQueue)
      queued[size_t(i)] = 0;
    for (int t : bad)
      for (int k = 0; k < 4; ++k)
      {
        const int i = source.tets(t, k);
        if (!queued[size_t(i)])
        {
          queued[size_t(i)] = 1;
          queue.push_back(i);
        }
      }
    // Vertices outside the cuboid: found once; a move ends inside, so the list only shrinks.
    for (int i : outside)
      if (!queued[size_t(i)] && isOutside(i))
      {
        queued[size_t(i)] = 1;
        queue.push_back(i);
      }
    for (int ring = 0; ring < rings; ++ring)
    {
      const size_t size = queue.size();
      for (size_t q = 0; q < size; ++q)
        for (int k = first[size_t(queue[q])]; k < first[size_t(queue[q]) + 1]; ++k)
          for (int c = 0; c < 4; ++c)
          {
            const int j = source.tets(incident[size_t(k)], c);
            if (!queued[size_t(j)])
            {
              queued[size_t(j)] = 1;
              queue.push_back(j);
            }
          }
    }
    std::vector<int> moved;
    for (int i : queue)
    {
      if (!movable[size_t(i)])
        continue;
      double worst = 0;
      const int levels = int(options.targets.size());
      if (optimizer.optimize(i, options.targets[size_t(level % levels)], level < levels, worst))
        moved.push_back(i);
      minJ = std::min(minJ, worst);
    }
    report.moves += int(moved.size());
    ++report.sweeps;
    lastQueue.swap(queue);
    outside.erase(std::remove_if(outside.begin(), outside.end(), [&](int i) { return !isOutside(i); }),
      outside.end());
    // Only the tets around moved vertices can have changed: recheck those.
    std::vector<int> newlyBad;
    for (int i : moved)
      for (int k = first[size_t(i)]; k < first[size_t(i) + 1]; ++k)
      {
        const int t = incident[size_t(k)];
        const bool isBad = !optimizer.positive(t);
        if (isBad && !badFlag[size_t(t)])
          newlyBad.push_back(t);
        badFlag[size_t(t)] = isBad;
      }
    std::vector<int> next;
    for (int t : bad)
      if (badFlag[size_t(t)])
        next.push_back(t);
    next.insert(next.end(), newlyBad.begin(), newlyBad.end());
    bad.swap(next);
    if (int(bad.size()) < best)
    {
      best = int(bad.size());
      bestPositions = x;
      stalled = 0;
    }
    else if (++stalled >= options.stallSweeps)
    {
      // Stuck at this target: an easier one, then more vertices.
      if (level + 1 < 2 * int(options.targets.size()))
        ++level;
      else if (rings < options.maxRings)
        ++rings;
      else
        break;
      stalled = 0;
    }
  }
  report.rings = rings;
  if (int(bad.size()) > best)
  {
    x = bestPositions;
    bad = badTets();
  }
  report.badAfter = int(bad.size());
  for (int t : bad)
  {
    bool fixed = true;
    for (int k = 0; k < 4; ++k)
      fixed = fixed && !movable[size_t(source.tets(t, k))];
    report.unmovable += fixed;
  }
  report.minJacobianAfter = minJ;
  parameter = x;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status::success();
}
}

namespace ht
{
Status untangleClusters(const TetMesh& source, const std::vector<unsigned char>& freeAxes,
  Points& parameter, ClusterUntangleReport& report, const ClusterUntangleOptions& options)
{
  const auto start = std::chrono::steady_clock::now();
  report = {};
  const Eigen::Index n = source.points.rows(), nt = source.tets.rows();
  if (Eigen::Index(freeAxes.size()) != n || parameter.rows() != n)
    return Status::failure("the free axes or parameter positions do not match the mesh");
  const VertexTets star(source);
  Points& x = parameter;
  const auto positive = [&](int t) {
    const auto& tet = source.tets.row(t);
    return orientation3d(&x(tet[0], 0), &x(tet[1], 0), &x(tet[2], 0), &x(tet[3], 0)) > 0;
  };
  std::vector<int> bad;
  for (Eigen::Index t = 0; t < nt; ++t)
    if (!positive(int(t)))
      bad.push_back(int(t));
  report.badBefore = int(bad.size());

  // Clusters: bad tets that share a vertex (union-find over the bad list).
  std::vector<int> parent(bad.size());
  std::iota(parent.begin(), parent.end(), 0);
  const std::function<int(int)> root = [&](int i) {
    return parent[size_t(i)] == i ? i : parent[size_t(i)] = root(parent[size_t(i)]);
  };
  {
    std::unordered_map<int, int> seen; // vertex -> a bad tet's position in bad
    for (size_t b = 0; b < bad.size(); ++b)
      for (int k = 0; k < 4; ++k)
      {
        const auto [it, inserted] = seen.emplace(source.tets(bad[b], k), int(b));
        if (!inserted)
          parent[size_t(root(int(b)))] = root(it->second);
      }
  }
  std::map<int, std::vector<int>> clusters;
  for (size_t b = 0; b < bad.size(); ++b)
    clusters[root(int(b))].push_back(bad[b]);
  report.clusters = int(clusters.size());

  std::vector<int> variableOf(static_cast<size_t>(n) * 3, -1);
  std::vector<char> inRegion(static_cast<size_t>(n), 0), tetSeen(static_cast<size_t>(nt), 0);
  for (const auto& entry : clusters)
  {
    const std::vector<int>& seeds = entry.second;
    if (int(seeds.size()) > options.maxClusterTets)
      continue;
    for (int rings = 1; rings <= options.maxRings; ++rings)
    {
      // The region: the vertices of the seed tets grown by rings - 1 rings.
      std::vector<int> vertices;
      for (int t : seeds)
        for (int k = 0; k < 4; ++k)
        {
          const int i = source.tets(t, k);
          if (!inRegion[size_t(i)])
          {
            inRegion[size_t(i)] = 1;
            vertices.push_back(i);
          }
        }
      for (int ring = 1; ring < rings; ++ring)
      {
        const size_t size = vertices.size();
        for (size_t q = 0; q < size; ++q)
          for (int k = star.first[size_t(vertices[q])]; k < star.first[size_t(vertices[q]) + 1]; ++k)
            for (int c = 0; c < 4; ++c)
            {
              const int j = source.tets(star.incident[size_t(k)], c);
              if (!inRegion[size_t(j)])
              {
                inRegion[size_t(j)] = 1;
                vertices.push_back(j);
              }
            }
      }
      // Variables: the free coordinates of the region's vertices; tets: all around them.
      int variables = 0;
      for (int i : vertices)
        for (int k = 0; k < 3; ++k)
          if (freeAxes[size_t(i)] & (1u << k))
            variableOf[size_t(i) * 3 + size_t(k)] = variables++;
      std::vector<int> tets;
      for (int i : vertices)
        for (int k = star.first[size_t(i)]; k < star.first[size_t(i) + 1]; ++k)
        {
          const int t = star.incident[size_t(k)];
          if (!tetSeen[size_t(t)])
          {
            tetSeen[size_t(t)] = 1;
            tets.push_back(t);
          }
        }
      const auto clear = [&]() {
        for (int i : vertices)
        {
          inRegion[size_t(i)] = 0;
          for (int k = 0; k < 3; ++k)
            variableOf[size_t(i) * 3 + size_t(k)] = -1;
        }
        for (int t : tets)
          tetSeen[size_t(t)] = 0;
      };
      if (variables == 0 || variables > options.maxVariables)
      {
        clear();
        break;
      }
      int badBefore = 0;
      for (int t : tets)
        badBefore += !positive(t);
      std::vector<double> volume(tets.size());
      for (size_t q = 0; q < tets.size(); ++q)
        volume[q] = sourceVolume(source, tets[q]);
      const auto det = [&](const Points& y, size_t q) {
        const auto& tet = source.tets.row(tets[q]);
        const Eigen::Vector3d p0 = y.row(tet[0]).transpose();
        return (y.row(tet[1]).transpose() - p0)
                 .dot((y.row(tet[2]).transpose() - p0).cross(y.row(tet[3]).transpose() - p0)) /
          (6.0 * volume[q]);
      };
      // Targets: tau for the tangled tets (a fraction of the mean det J of the positive
      // ones), and no more than half its det J for a positive tet, as in the focused phase.
      double sum = 0;
      int count = 0;
      std::vector<double> tau(tets.size());
      for (size_t q = 0; q < tets.size(); ++q)
      {
        const double d = det(x, q);
        if (d > 0)
        {
          sum += d;
          ++count;
        }
      }
      const double target = options.target * (count > 0 ? sum / count : 1.0);
      for (size_t q = 0; q < tets.size(); ++q)
      {
        const double d = det(x, q);
        tau[q] = d > 0 ? std::min(target, 0.5 * d) : target;
      }
      const auto penalty = [&](const Points& y) {
        double p = 0;
        for (size_t q = 0; q < tets.size(); ++q)
        {
          const double r = tau[q] - det(y, q);
          if (r > 0)
            p += r * r;
        }
        return p;
      };
      // Levenberg-Marquardt on the penalty: det J is affine in each vertex, so its
      // linearization in all the region's coordinates at once is exact to first order.
      // The normal equations are sparse (a tet couples its own vertices): their pattern,
      // every pair of variables sharing a tet, is set once per region and each step only
      // refactorizes.
      static const int order[4][4] = { { 0, 1, 2, 3 }, { 1, 0, 3, 2 }, { 2, 3, 0, 1 }, { 3, 2, 1, 0 } };
      std::vector<int> slots(tets.size() * 12, -1); // the variable of each corner coordinate
      std::vector<Eigen::Triplet<double, int>> pattern;
      for (size_t q = 0; q < tets.size(); ++q)
      {
        for (int k = 0; k < 4; ++k)
          for (int c = 0; c < 3; ++c)
            slots[q * 12 + size_t(k) * 3 + size_t(c)] =
              variableOf[size_t(source.tets(tets[q], k)) * 3 + size_t(c)];
        for (size_t a = 0; a < 12; ++a)
          for (size_t b = 0; b < 12; ++b)
            if (slots[q * 12 + a] >= 0 && slots[q * 12 + b] >= 0)
              pattern.emplace_back(slots[q * 12 + a], slots[q * 12 + b], 0.0);
      }
      for (int v = 0; v < variables; ++v)
        pattern.emplace_back(v, v, 0.0);
      SparseMatrix H(variables, variables);
      H.setFromTriplets(pattern.begin(), pattern.end());
      H.makeCompressed();
      // Where each tet's 12 x 12 block and each diagonal entry live in H's values.
      std::vector<int> where(tets.size() * 144, -1), diagonal(static_cast<size_t>(variables));
      for (size_t q = 0; q < tets.size(); ++q)
        for (size_t a = 0; a < 12; ++a)
          for (size_t b = 0; b < 12; ++b)
            if (slots[q * 12 + a] >= 0 && slots[q * 12 + b] >= 0)
              where[q * 144 + a * 12 + b] =
                int(&H.coeffRef(slots[q * 12 + a], slots[q * 12 + b]) - H.valuePtr());
      for (int v = 0; v < variables; ++v)
        diagonal[size_t(v)] = int(&H.coeffRef(v, v) - H.valuePtr());
      Eigen::SimplicialLDLT<SparseMatrix> solver;
      solver.analyzePattern(H);
      // Two dampings: mu times the largest curvature (isotropic), and Marquardt's, mu
      // times each variable's own curvature. The harmonic map squeezes some layers a
      // billionfold across and not along (armadillo: heights 1e-8 under edges 1e-3);
      // there the isotropic damping freezes the moves along the layer that untangle it,
      // while elsewhere it is the better one (Marquardt's alone left spot 4 and max-planck
      // 2 tets). The scaled one runs where the isotropic one leaves the region tangled,
      // and the region keeps the better result.
      // The region's rows of x, saved and put back: the steps are tried on x itself, so no
      // step copies the whole map (27 MB at 1M vertices).
      const auto rows = [&]() {
        Eigen::MatrixX3d r(vertices.size(), 3);
        for (size_t q = 0; q < vertices.size(); ++q)
          r.row(Eigen::Index(q)) = x.row(vertices[q]);
        return r;
      };
      const auto setRows = [&](const Eigen::MatrixX3d& r) {
        for (size_t q = 0; q < vertices.size(); ++q)
          x.row(vertices[q]) = r.row(Eigen::Index(q));
      };
      const Eigen::MatrixX3d original = rows();
      // From the original rows; returns the region's rows at the end (x keeps them).
      const auto levenbergMarquardt = [&](bool scaled) {
        setRows(original);
        Points& y = x;
        double q0 = penalty(y), mu = 1e-3, checkpoint = q0;
        Eigen::VectorXd g(variables), curvature(variables);
        for (int iteration = 0; iteration < options.iterations && q0 > 0; ++iteration)
        {
          // Stalled: less than 1% lower than ten steps ago.
          if (iteration > 0 && iteration % 10 == 0)
          {
            if (q0 > 0.99 * checkpoint)
              break;
            checkpoint = q0;
          }
          std::fill(H.valuePtr(), H.valuePtr() + H.nonZeros(), 0.0);
          g.setZero();
          for (size_t q = 0; q < tets.size(); ++q)
          {
            const double r = tau[q] - det(y, q);
            if (r <= 0)
              continue;
            const auto& tet = source.tets.row(tets[q]);
            double gradient[12];
            for (int k = 0; k < 4; ++k)
            {
              const Eigen::Vector3d p1 = y.row(tet[order[k][1]]).transpose();
              const Eigen::Vector3d p2 = y.row(tet[order[k][2]]).transpose();
              const Eigen::Vector3d p3 = y.row(tet[order[k][3]]).transpose();
              const Eigen::Vector3d d = -(p2 - p1).cross(p3 - p1) / (6.0 * volume[q]);
              for (int c = 0; c < 3; ++c)
                gradient[k * 3 + c] = d[c];
            }
            for (size_t a = 0; a < 12; ++a)
            {
              if (slots[q * 12 + a] < 0)
                continue;
              g[slots[q * 12 + a]] -= r * gradient[a];
              for (size_t b = 0; b < 12; ++b)
                if (where[q * 144 + a * 12 + b] >= 0)
                  H.valuePtr()[where[q * 144 + a * 12 + b]] += gradient[a] * gradient[b];
            }
          }
          for (int v = 0; v < variables; ++v)
            curvature[v] = H.valuePtr()[diagonal[size_t(v)]];
          const double largest = curvature.maxCoeff() + 1e-300, floor = 1e-12 * largest;
          bool improved = false;
          for (int attempt = 0; attempt < 12 && !improved; ++attempt, mu *= 10)
          {
            SparseMatrix A = H;
            for (int v = 0; v < variables; ++v)
              A.valuePtr()[diagonal[size_t(v)]] +=
                mu * (scaled ? std::max(curvature[v], floor) : largest);
            solver.factorize(A);
            if (solver.info() != Eigen::Success)
              continue;
            const Eigen::VectorXd step = -solver.solve(g);
            if (!step.allFinite())
              continue;
            const Eigen::MatrixX3d before = rows();
            for (int i : vertices)
              for (int k = 0; k < 3; ++k)
              {
                const int v = variableOf[size_t(i) * 3 + size_t(k)];
                if (v >= 0) // the walls are hard: the step is projected into the cuboid
                  y(i, k) = options.box[k] > 0 ? std::clamp(y(i, k) + step[v], 0.0, options.box[k])
                                               : y(i, k) + step[v];
              }
            const double q1 = penalty(y);
            if (q1 < q0)
            {
              improved = q0 - q1 > 1e-14 * q0;
              q0 = q1;
              mu = std::max(mu / 100, 1e-9);
            }
            else
              setRows(before);
          }
          ++report.iterations;
          if (!improved)
            break;
        }
        return rows();
      };
      const auto tangled = [&]() { // in x
        int count = 0;
        for (int t : tets)
          count += !positive(t);
        return count;
      };
      const Eigen::MatrixX3d isotropic = levenbergMarquardt(false);
      if (const int left = tangled(); left > 0)
      {
        levenbergMarquardt(true);
        if (tangled() >= left)
          setRows(isotropic);
      }
      // Kept when the region has fewer tangled tets (exact predicate) and stays in the box;
      // x holds the result's rows now.
      int badAfter = 0;
      for (int t : tets)
        badAfter += !positive(t);
      bool inside = true;
      if (options.box.minCoeff() > 0)
        for (int i : vertices)
          for (int k = 0; k < 3; ++k)
            inside = inside && x(i, k) >= 0 && x(i, k) <= options.box[k];
      clear();
      if (badAfter < badBefore && inside)
      {
        ++report.improvedClusters;
        if (badAfter == 0)
        {
          ++report.solvedClusters;
          break;
        }
      }
      else
        setRows(original);
    }
  }
  report.badAfter = 0;
  for (Eigen::Index t = 0; t < nt; ++t)
    report.badAfter += !positive(int(t));
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status::success();
}
}
