#include "TetFlips.h"

#include "FlatElements.h"
#include "Orientation.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <string>

namespace ht
{
namespace
{
using Tet = std::array<int, 4>;
using Edge = std::array<int, 2>;
using Face = std::array<int, 3>;

// The face opposite local vertex k, ordered so that (tet[k], face) is positive when the
// tet is (FlatElements.cxx uses the same table).
const int faceOf[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
const int edgeOf[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
constexpr double infinity = std::numeric_limits<double>::infinity();

Edge sortedEdge(int a, int b)
{
  return a < b ? Edge{ a, b } : Edge{ b, a };
}

Face sortedFace(int a, int b, int c)
{
  Face f{ a, b, c };
  std::sort(f.begin(), f.end());
  return f;
}

// +1 when the permutation taking (0,1,2,3) to p is even, -1 when odd.
int parity(std::array<int, 4> p)
{
  int sign = 1;
  for (int i = 0; i < 4; ++i)
    while (p[size_t(i)] != i)
    {
      std::swap(p[size_t(i)], p[size_t(p[size_t(i)])]);
      sign = -sign;
    }
  return sign;
}

// Six times the signed volume, computed on the sorted vertex indices (then signed by the
// permutation), so a tet's value does not depend on how its vertices are listed: the
// tie-break compares the same number for the same tet in every pass.
double signedVolume(const Points& x, const Tet& t)
{
  std::array<int, 4> order{ 0, 1, 2, 3 };
  std::sort(order.begin(), order.end(), [&](int i, int j) { return t[size_t(i)] < t[size_t(j)]; });
  const Eigen::RowVector3d a = x.row(t[size_t(order[0])]);
  const Eigen::Vector3d e1 = (x.row(t[size_t(order[1])]) - a).transpose(),
                        e2 = (x.row(t[size_t(order[2])]) - a).transpose(),
                        e3 = (x.row(t[size_t(order[3])]) - a).transpose();
  return parity(order) * e1.dot(e2.cross(e3));
}

int sign(const Points& x, const Tet& t)
{
  return orientation3d(&x(t[0], 0), &x(t[1], 0), &x(t[2], 0), &x(t[3], 0));
}

// What a candidate flip does: the tets it removes and adds, and its effect on the map.
struct Candidate
{
  std::vector<int> removed;
  std::vector<Tet> added;
  int ring = 0;                     // 0: a 2-3 flip; else the tets around the removed edge
  int oldBad = 0, newBad = 0;       // non-positive in parameter space
  double oldMin = 0, newMin = 0;    // smallest signed parameter volume (x6)
  bool valid = false;
};

enum class Refusal
{
  None,
  Source,
  Masks
};

// The lexicographic key of a set of new tets in parameter space: fewer non-positive,
// then a larger smallest signed volume. Monotone under union, so the dynamic program
// over the link polygon's triangulations finds the best one.
struct Cost
{
  int bad = std::numeric_limits<int>::max(); // max: infeasible
  double min = -infinity;
  bool feasible() const { return bad != std::numeric_limits<int>::max(); }
  bool betterThan(const Cost& o) const { return bad < o.bad || (bad == o.bad && min > o.min); }
  static Cost combine(const Cost& a, const Cost& b)
  {
    if (!a.feasible() || !b.feasible())
      return {};
    return { a.bad + b.bad, std::min(a.min, b.min) };
  }
};

class FlipMesh
{
public:
  FlipMesh(const TetMesh& source, const Points& parameter, const std::vector<unsigned char>& masks,
    const FlipOptions& options)
    : x_(source.points)
    , u_(parameter)
    , masks_(masks)
    , options_(options)
    , incident_(masks.size())
  {
    tets_.resize(size_t(source.tets.rows()));
    alive_.assign(tets_.size(), 1);
    std::vector<int> count(masks.size(), 0);
    for (Eigen::Index t = 0; t < source.tets.rows(); ++t)
      for (int k = 0; k < 4; ++k)
        ++count[size_t(source.tets(t, k))];
    for (size_t v = 0; v < masks.size(); ++v)
      incident_[v].reserve(size_t(count[v]));
    for (Eigen::Index t = 0; t < source.tets.rows(); ++t)
      for (int k = 0; k < 4; ++k)
      {
        tets_[size_t(t)][size_t(k)] = source.tets(t, k);
        incident_[size_t(source.tets(t, k))].push_back(int(t));
      }
  }

  size_t slots() const { return tets_.size(); }
  bool alive(int t) const { return alive_[size_t(t)] != 0; }
  bool bad(int t) const { return sign(u_, tets_[size_t(t)]) <= 0; }

  Tets compacted() const
  {
    Tets result(Eigen::Index(std::count(alive_.begin(), alive_.end(), 1)), 4);
    Eigen::Index row = 0;
    for (size_t t = 0; t < tets_.size(); ++t)
      if (alive_[t])
      {
        for (int k = 0; k < 4; ++k)
          result(row, k) = tets_[t][size_t(k)];
        ++row;
      }
    return result;
  }

  // The best acceptable flip among those removing tet t (a 2-3 on each interior face, an
  // edge removal on each interior edge), or an invalid candidate.
  Candidate bestFlipAround(int t, FlipReport& report) const
  {
    Candidate best;
    const Tet& tet = tets_[size_t(t)];
    for (int k = 0; k < 4; ++k)
    {
      Candidate c = flip23(t, k, report);
      if (c.valid && (!best.valid || preferred(c, best)))
        best = std::move(c);
    }
    for (const auto& e : edgeOf)
    {
      Candidate c = removeEdge(t, tet[size_t(e[0])], tet[size_t(e[1])], report);
      if (c.valid && (!best.valid || preferred(c, best)))
        best = std::move(c);
    }
    return best;
  }

  void apply(const Candidate& c)
  {
    for (int t : c.removed)
      remove(t);
    for (const Tet& t : c.added)
      add(t);
  }

private:
  bool contains(int t, int v) const
  {
    const Tet& tet = tets_[size_t(t)];
    return tet[0] == v || tet[1] == v || tet[2] == v || tet[3] == v;
  }

  // The other tet with face (a,b,c), or -1 on the boundary.
  int neighbour(int t, int a, int b, int c) const
  {
    for (int s : incident_[size_t(a)])
      if (s != t && contains(s, b) && contains(s, c))
        return s;
    return -1;
  }

  void remove(int t)
  {
    for (int v : tets_[size_t(t)])
    {
      std::vector<int>& list = incident_[size_t(v)];
      const auto it = std::find(list.begin(), list.end(), t);
      *it = list.back();
      list.pop_back();
    }
    alive_[size_t(t)] = 0;
    free_.push_back(t);
  }

  void add(const Tet& tet)
  {
    int t;
    if (free_.empty())
    {
      t = int(tets_.size());
      tets_.push_back(tet);
      alive_.push_back(1);
    }
    else
    {
      t = free_.back();
      free_.pop_back();
      tets_[size_t(t)] = tet;
      alive_[size_t(t)] = 1;
    }
    for (int v : tet)
      incident_[size_t(v)].push_back(t);
  }

  static bool preferred(const Candidate& a, const Candidate& b)
  {
    const int da = a.newBad - a.oldBad, db = b.newBad - b.oldBad;
    return da < db || (da == db && a.newMin > b.newMin);
  }

  double minSourceVolume(const std::vector<int>& removed) const
  {
    double smallest = infinity;
    for (int t : removed)
      smallest = std::min(smallest, signedVolume(x_, tets_[size_t(t)]));
    return smallest;
  }

  // Whether a new tet is allowed in the source (positive, not a sliver of the cavity).
  bool sourceAllows(const Tet& t, double minRemovedVolume) const
  {
    return sign(x_, t) > 0 && signedVolume(x_, t) >= options_.minSourceVolumeRatio * minRemovedVolume;
  }

  // Whether a new tet keeps the patch structure: not flat by construction, a vertex
  // inside the solid.
  bool masksAllow(const Tet& t) const
  {
    if (flatKind(t.data(), masks_) != FlatKind::None)
      return false;
    return masks_[size_t(t[0])] == 0 || masks_[size_t(t[1])] == 0 || masks_[size_t(t[2])] == 0 ||
      masks_[size_t(t[3])] == 0;
  }

  bool chord(int a, int b) const { return masks_[size_t(a)] != 0 && masks_[size_t(b)] != 0; }

  bool sharedBit(int a, int b, int c) const
  {
    return (masks_[size_t(a)] & masks_[size_t(b)] & masks_[size_t(c)]) != 0;
  }

  // Checks a candidate in both spaces and fills its figures; refusals are counted.
  void evaluate(Candidate& c, FlipReport& report) const
  {
    c.valid = false;
    for (int t : c.removed)
      if (sign(x_, tets_[size_t(t)]) <= 0)
        return; // rounding left this source tet non-positive: the tiling argument fails
    const double smallest = minSourceVolume(c.removed);
    for (const Tet& t : c.added)
      if (!sourceAllows(t, smallest))
      {
        ++report.refusedBySource;
        return;
      }
    std::vector<Edge> oldEdges;
    std::vector<Face> oldFaces;
    for (int r : c.removed)
    {
      const Tet& t = tets_[size_t(r)];
      for (const auto& e : edgeOf)
        oldEdges.push_back(sortedEdge(t[size_t(e[0])], t[size_t(e[1])]));
      for (const auto& f : faceOf)
        oldFaces.push_back(sortedFace(t[size_t(f[0])], t[size_t(f[1])], t[size_t(f[2])]));
    }
    for (const Tet& t : c.added)
    {
      bool allowed = masksAllow(t);
      for (const auto& e : edgeOf)
      {
        const Edge edge = sortedEdge(t[size_t(e[0])], t[size_t(e[1])]);
        if (allowed && chord(edge[0], edge[1]) &&
          std::find(oldEdges.begin(), oldEdges.end(), edge) == oldEdges.end())
          allowed = false;
      }
      for (const auto& f : faceOf)
      {
        const Face face = sortedFace(t[size_t(f[0])], t[size_t(f[1])], t[size_t(f[2])]);
        if (allowed && sharedBit(face[0], face[1], face[2]) &&
          std::find(oldFaces.begin(), oldFaces.end(), face) == oldFaces.end())
          allowed = false;
      }
      if (!allowed)
      {
        ++report.refusedByMasks;
        return;
      }
    }
    c.oldBad = c.newBad = 0;
    c.oldMin = c.newMin = infinity;
    for (int r : c.removed)
    {
      c.oldBad += sign(u_, tets_[size_t(r)]) <= 0;
      c.oldMin = std::min(c.oldMin, signedVolume(u_, tets_[size_t(r)]));
    }
    for (const Tet& t : c.added)
    {
      c.newBad += sign(u_, t) <= 0;
      c.newMin = std::min(c.newMin, signedVolume(u_, t));
    }
    c.valid = c.newBad < c.oldBad || (c.newBad == c.oldBad && c.newMin > c.oldMin);
    report.refusedByMap += !c.valid;
  }

  // The 2-3 flip of the face of tet t opposite its local vertex k.
  Candidate flip23(int t, int k, FlipReport& report) const
  {
    Candidate c;
    const Tet& tet = tets_[size_t(t)];
    const int p = tet[size_t(k)], f0 = tet[size_t(faceOf[k][0])], f1 = tet[size_t(faceOf[k][1])],
              f2 = tet[size_t(faceOf[k][2])];
    const int s = neighbour(t, f0, f1, f2);
    if (s < 0)
      return c; // a boundary face stays
    int q = -1;
    for (int v : tets_[size_t(s)])
      if (v != f0 && v != f1 && v != f2)
        q = v;
    // (p, f0, f1, f2) is positive: the three tets around the edge (p, q) are
    // (p, q, f_i, f_i+1), as for a ring in the order of edge removal below.
    c.removed = { t, s };
    c.added = { { p, q, f0, f1 }, { p, q, f1, f2 }, { p, q, f2, f0 } };
    evaluate(c, report);
    return c;
  }

  // Removal of the edge (a, b) of tet t when it is interior and has at most maxEdgeRing
  // tets around it.
  Candidate removeEdge(int t, int a, int b, FlipReport& report) const
  {
    Candidate c;
    const Tet& tet = tets_[size_t(t)];
    std::array<int, 4> local{};
    int others = 2;
    for (int k = 0; k < 4; ++k)
      local[size_t(tet[size_t(k)] == a ? 0 : tet[size_t(k)] == b ? 1 : others++)] = k;
    if (parity(local) < 0)
      std::swap(local[2], local[3]);
    // The link of (a, b) in the order where every (a, b, ring[i], ring[i+1]) is positive.
    std::vector<int> ring{ tet[size_t(local[2])], tet[size_t(local[3])] };
    std::vector<int> around{ t };
    for (int current = t;;)
    {
      const int s = neighbour(current, a, b, ring.back());
      if (s < 0)
        return c; // a boundary edge stays
      if (s == t)
      {
        ring.pop_back(); // back at ring[0]
        break;
      }
      if (int(around.size()) >= options_.maxEdgeRing)
        return c;
      int w = -1;
      for (int v : tets_[size_t(s)])
        if (v != a && v != b && v != ring.back())
          w = v;
      ring.push_back(w);
      around.push_back(s);
      current = s;
    }
    const int n = int(ring.size());
    if (n < 3)
      return c;
    c.removed = around;
    c.ring = n;
    for (int r : around)
      if (sign(x_, tets_[size_t(r)]) <= 0)
        return c;
    const double smallest = minSourceVolume(around);
    std::vector<int> split;
    if (!triangulateLink(a, b, ring, smallest, true, split))
    {
      std::vector<int> ignored;
      ++(triangulateLink(a, b, ring, smallest, false, ignored) ? report.refusedByMasks
                                                               : report.refusedBySource);
      return c;
    }
    collectTriangles(a, b, ring, split, 0, n - 1, c.added);
    evaluate(c, report);
    return c;
  }

  // The new tets over and under the link triangle (i, k, j), i < k < j.
  static std::array<Tet, 2> tetsOnTriangle(int a, int b, const std::vector<int>& ring, int i, int k, int j)
  {
    const int vi = ring[size_t(i)], vk = ring[size_t(k)], vj = ring[size_t(j)];
    return { Tet{ a, vi, vk, vj }, Tet{ b, vi, vj, vk } };
  }

  // Shewchuk's dynamic program over the triangulations of the link polygon: best[i][j]
  // is the best triangulation of ring[i..j] (closed by the chord i-j), split[i][j] its
  // apex k. Returns false when no triangulation is feasible.
  bool triangulateLink(int a, int b, const std::vector<int>& ring, double smallest,
    bool withMasks, std::vector<int>& split) const
  {
    const int n = int(ring.size());
    std::vector<Cost> best(size_t(n * n));
    split.assign(size_t(n * n), -1);
    const auto side = [n](int i, int j) { return j - i == 1 || (i == 0 && j == n - 1); };
    for (int i = 0; i + 1 < n; ++i)
      best[size_t(i * n + i + 1)] = { 0, infinity };
    for (int length = 2; length < n; ++length)
      for (int i = 0; i + length < n; ++i)
      {
        const int j = i + length;
        Cost& cell = best[size_t(i * n + j)];
        for (int k = i + 1; k < j; ++k)
        {
          const Cost sub = Cost::combine(best[size_t(i * n + k)], best[size_t(k * n + j)]);
          if (!sub.feasible())
            continue;
          const int vi = ring[size_t(i)], vk = ring[size_t(k)], vj = ring[size_t(j)];
          bool feasible = true;
          Cost here{ 0, infinity };
          for (const Tet& t : tetsOnTriangle(a, b, ring, i, k, j))
          {
            feasible = feasible && sourceAllows(t, smallest) && (!withMasks || masksAllow(t));
            here.bad += sign(u_, t) <= 0;
            here.min = std::min(here.min, signedVolume(u_, t));
          }
          if (withMasks)
            feasible = feasible && !sharedBit(vi, vk, vj) && (side(i, k) || !chord(vi, vk)) &&
              (side(k, j) || !chord(vk, vj)) && (side(i, j) || !chord(vi, vj));
          if (!feasible)
            continue;
          const Cost total = Cost::combine(sub, here);
          if (total.betterThan(cell))
          {
            cell = total;
            split[size_t(i * n + j)] = k;
          }
        }
      }
    return best[size_t(n - 1)].feasible();
  }

  void collectTriangles(int a, int b, const std::vector<int>& ring, const std::vector<int>& split,
    int i, int j, std::vector<Tet>& out) const
  {
    if (j - i < 2)
      return;
    const int n = int(ring.size());
    const int k = split[size_t(i * n + j)];
    for (const Tet& t : tetsOnTriangle(a, b, ring, i, k, j))
      out.push_back(t);
    collectTriangles(a, b, ring, split, i, k, out);
    collectTriangles(a, b, ring, split, k, j, out);
  }

  const Points& x_;
  const Points& u_;
  const std::vector<unsigned char>& masks_;
  const FlipOptions& options_;
  std::vector<Tet> tets_;
  std::vector<char> alive_;
  std::vector<int> free_;
  std::vector<std::vector<int>> incident_; // per vertex, the live tets containing it
};
}

int countNonPositiveTets(const Tets& tets, const Points& parameter)
{
  int bad = 0;
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    bad += orientation3d(&parameter(tets(t, 0), 0), &parameter(tets(t, 1), 0),
             &parameter(tets(t, 2), 0), &parameter(tets(t, 3), 0)) <= 0;
  return bad;
}

Status flipToUntangle(TetMesh& source, const Points& parameter,
  const std::vector<unsigned char>& masks, FlipReport& report, const FlipOptions& options)
{
  const auto start = std::chrono::steady_clock::now();
  report = {};
  const Eigen::Index n = source.points.rows();
  if (parameter.rows() != n)
    return Status::failure("flips: the parameter positions (" + std::to_string(parameter.rows()) +
      ") do not match the mesh vertices (" + std::to_string(n) + ")");
  if (Eigen::Index(masks.size()) != n)
    return Status::failure("flips: the patch masks (" + std::to_string(masks.size()) +
      ") do not match the mesh vertices (" + std::to_string(n) + ")");
  if (options.maxEdgeRing < 3)
    return Status::failure("flips: maxEdgeRing must be at least 3");
  for (Eigen::Index t = 0; t < source.tets.rows(); ++t)
    for (int k = 0; k < 4; ++k)
      if (source.tets(t, k) < 0 || source.tets(t, k) >= n)
        return Status::failure("flips: tet " + std::to_string(t) + " has a vertex index out of range");
  report.tetsBefore = int(source.tets.rows());
  report.badBefore = countNonPositiveTets(source.tets, parameter);
  if (report.badBefore > 0)
  {
    FlipMesh mesh(source, parameter, masks, options);
    for (int pass = 0; pass < options.maxPasses; ++pass)
    {
      std::vector<int> bad;
      for (size_t t = 0; t < mesh.slots(); ++t)
        if (mesh.alive(int(t)) && mesh.bad(int(t)))
          bad.push_back(int(t));
      int flipped = 0;
      for (int t : bad)
      {
        // The slot may hold a new tet by now: it is worked on only while bad.
        if (!mesh.alive(t) || !mesh.bad(t))
          continue;
        const Candidate best = mesh.bestFlipAround(t, report);
        if (!best.valid)
          continue;
        mesh.apply(best);
        ++flipped;
        if (best.ring == 0)
          ++report.flips23;
        else if (best.ring == 3)
          ++report.flips32;
        else if (best.ring == 4)
          ++report.flips44;
        else
          ++report.edgeRemovals;
      }
      if (flipped == 0)
        break;
      ++report.passes;
    }
    source.tets = mesh.compacted();
  }
  report.tetsAfter = int(source.tets.rows());
  report.badAfter = countNonPositiveTets(source.tets, parameter);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status::success();
}
}
