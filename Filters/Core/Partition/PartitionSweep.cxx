#include "PartitionSweep.h"

#include <algorithm>
#include <array>
#include <deque>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>

namespace ht
{
namespace
{
constexpr int MinimumCapTriangles = 16;
// A cap may also take triangles whose misfit 1 - n . d for its label is at most this much
// above their misfit for their guide label, which bridges thin strips of the guide.
constexpr double CapSlack = 0.5;
constexpr double CheapBorderWeight = 0.05; // path cost factor along guide side borders
constexpr int MinimumArcFraction = 12;     // each side meets a cap along >= 1/12 of its border
constexpr int CornerWindowRadius = 6;      // border positions a path may start off its corner

int nextInTriangle(int h)
{
  return 3 * (h / 3) + (h % 3 + 1) % 3;
}

bool lockedTo(const PartitionCosts& costs, int t, int label)
{
  return costs.locked[t] == label;
}

bool lockedToOther(const PartitionCosts& costs, int t, int label)
{
  return costs.locked[t] >= 0 && costs.locked[t] != label;
}

// Edge-connected components of the member triangles; component[t] = -1 for the others.
int triangleComponents(const PartitionMesh& mesh, const std::vector<char>& member,
  std::vector<int>& component)
{
  component.assign(size_t(mesh.triangleCount), -1);
  int count = 0;
  std::vector<int> stack;
  for (int seed = 0; seed < mesh.triangleCount; ++seed)
  {
    if (!member[seed] || component[seed] >= 0)
      continue;
    component[seed] = count;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i)
      {
        const int s = mesh.across(3 * t + i);
        if (member[s] && component[s] < 0)
        {
          component[s] = count;
          stack.push_back(s);
        }
      }
    }
    ++count;
  }
  return count;
}

// The member triangle farthest (in edge steps) from the non-members, or -1 without members.
int deepestTriangle(const PartitionMesh& mesh, const std::vector<char>& member)
{
  std::vector<int> depth(size_t(mesh.triangleCount), -1);
  std::deque<int> queue;
  for (int t = 0; t < mesh.triangleCount; ++t)
    if (member[t])
      for (int i = 0; i < 3; ++i)
        if (!member[mesh.across(3 * t + i)])
        {
          depth[t] = 0;
          queue.push_back(t);
          break;
        }
  int deepest = queue.empty() ? -1 : queue.front();
  while (!queue.empty())
  {
    const int t = queue.front();
    queue.pop_front();
    deepest = t;
    for (int i = 0; i < 3; ++i)
    {
      const int s = mesh.across(3 * t + i);
      if (member[s] && depth[s] < 0)
      {
        depth[s] = depth[t] + 1;
        queue.push_back(s);
      }
    }
  }
  if (deepest < 0) // members without a border: the whole surface
    for (int t = 0; t < mesh.triangleCount && deepest < 0; ++t)
      if (member[t])
        deepest = t;
  return deepest;
}

// Adds to region the first `size` allowed triangles met by a breadth-first walk from seed.
void addBall(const PartitionMesh& mesh, const std::vector<char>& allowed, int seed, int size,
  std::vector<char>& region)
{
  std::vector<char> seen(size_t(mesh.triangleCount), 0);
  std::deque<int> queue{ seed };
  seen[seed] = 1;
  for (int added = 0; !queue.empty() && added < size; ++added)
  {
    const int t = queue.front();
    queue.pop_front();
    region[t] = 1;
    for (int i = 0; i < 3; ++i)
    {
      const int s = mesh.across(3 * t + i);
      if (allowed[s] && !seen[s])
      {
        seen[s] = 1;
        queue.push_back(s);
      }
    }
  }
}

// Fills every hole of region (an edge-connected set of triangles) but the exterior, the
// one of largest area, when the hole holds only allowed triangles none of them locked to
// another label. Returns the projected area onto the plane normal to direction of the disk
// that the exterior's loop bounds (region and every other hole, fillable or not): minus
// the exterior's sum of area_t n_t . direction, the surface being closed.
double fillHoles(const PartitionMesh& mesh, const PartitionCosts& costs, int label,
  const Eigen::Vector3d& direction, const std::vector<char>& allowed, std::vector<char>& region)
{
  const int triangleCount = mesh.triangleCount;
  std::vector<char> outside(static_cast<size_t>(triangleCount), 0);
  for (int t = 0; t < triangleCount; ++t)
    outside[t] = !region[t];
  std::vector<int> component;
  const int holes = triangleComponents(mesh, outside, component);
  if (holes == 0)
    return 0;
  std::vector<double> holeArea(static_cast<size_t>(holes), 0);
  std::vector<char> fillable(static_cast<size_t>(holes), 1);
  for (int t = 0; t < triangleCount; ++t)
    if (component[t] >= 0)
    {
      holeArea[component[t]] += mesh.area[t];
      if (!allowed[t] || lockedToOther(costs, t, label))
        fillable[component[t]] = 0;
    }
  const int exterior = int(std::max_element(holeArea.begin(), holeArea.end()) - holeArea.begin());
  double projected = 0;
  for (int t = 0; t < triangleCount; ++t)
    if (component[t] == exterior)
      projected -= mesh.area[t] * mesh.normal.row(t).dot(direction);
    else if (component[t] >= 0 && fillable[component[t]])
      region[t] = 1;
  return projected;
}

// The region a cap may grow in: among the allowed triangles that have label in the guide
// or fit it nearly as well (CapSlack), an edge-connected region with every hole but the
// largest filled where it holds only allowed triangles. Of the regions, the one with most
// triangles locked to label (if any are), then the one whose filled region faces the
// label's direction d most: the largest projected area onto the face's plane, the sum of
// area_t n_t . d. A disk's projected area depends only on its border loop, so a ring of
// the guide's label around a neck or a limb, filled up to the far side, projects to no
// more than the neck's section, and the cap goes where the shape ends along d (the far
// end of a dumbbell, not the side of the near ball that faces the neck); on a shape
// without necks this is the region of largest area, as it was before. Empty when there is
// no such triangle.
std::vector<char> capRegion(const PartitionMesh& mesh, const PartitionCosts& costs,
  const std::vector<int>& guide, int label, const Eigen::Vector3d& direction,
  const std::vector<char>& allowed)
{
  const int triangleCount = mesh.triangleCount;
  std::vector<char> member(static_cast<size_t>(triangleCount), 0);
  for (int t = 0; t < triangleCount; ++t)
  {
    const double* cost = &costs.labelCost[size_t(PatchCount) * t];
    member[t] = allowed[t] &&
      (guide[t] == label ||
        (!lockedToOther(costs, t, label) &&
          cost[label] <= cost[guide[t]] + CapSlack * mesh.area[t]));
  }
  std::vector<int> component;
  const int components = triangleComponents(mesh, member, component);
  std::vector<char> region(static_cast<size_t>(triangleCount), 0);
  if (components == 0)
    return region;
  std::vector<double> area(static_cast<size_t>(components), 0), lockedArea(size_t(components), 0);
  for (int t = 0; t < triangleCount; ++t)
    if (component[t] >= 0)
    {
      area[component[t]] += mesh.area[t];
      if (lockedTo(costs, t, label))
        lockedArea[component[t]] += mesh.area[t];
    }
  // Fragments (below 1/20 of the largest region's area) are not weighed.
  const double largest = *std::max_element(area.begin(), area.end());
  double bestLocked = -1, bestProjected = -std::numeric_limits<double>::infinity();
  for (int c = 0; c < components; ++c)
  {
    if (area[c] < largest / 20 || lockedArea[c] < bestLocked)
      continue;
    std::vector<char> filled(static_cast<size_t>(triangleCount), 0);
    for (int t = 0; t < triangleCount; ++t)
      filled[t] = component[t] == c;
    const double projected = fillHoles(mesh, costs, label, direction, allowed, filled);
    if (lockedArea[c] > bestLocked || projected > bestProjected)
    {
      bestLocked = lockedArea[c];
      bestProjected = projected;
      region = std::move(filled);
    }
  }
  return region;
}

// A disk grown from seed inside region: a triangle joins when it meets the disk in one arc
// of its boundary that contains an edge (and is not its whole boundary), so the disk and
// its complement keep their topology. Breadth-first, so the disk grows evenly; a triangle
// refused once is tried again whenever a triangle around one of its vertices joins.
std::vector<char> growDisk(const PartitionMesh& mesh, const std::vector<char>& region, int seed)
{
  std::vector<char> disk(size_t(mesh.triangleCount), 0), queued(size_t(mesh.triangleCount), 0);
  std::vector<int> count(size_t(mesh.vertexCount), 0);
  std::deque<int> queue;
  auto add = [&](int t) {
    disk[t] = 1;
    for (int c = 0; c < 3; ++c)
    {
      const int v = mesh.vertex(t, c);
      ++count[v];
      for (int k = mesh.vertexStart[v]; k < mesh.vertexStart[v + 1]; ++k)
      {
        const int s = mesh.vertexHalfEdges[k] / 3;
        if (region[s] && !disk[s] && !queued[s])
        {
          queued[s] = 1;
          queue.push_back(s);
        }
      }
    }
  };
  auto meetsInOneArc = [&](int t) {
    std::array<bool, 6> in;
    for (int i = 0; i < 3; ++i)
    {
      in[size_t(2 * i)] = count[mesh.vertex(t, i)] > 0;
      in[size_t(2 * i + 1)] = disk[mesh.across(3 * t + i)] != 0;
    }
    return ht::meetsInOneArc(in);
  };
  add(seed);
  while (!queue.empty())
  {
    const int t = queue.front();
    queue.pop_front();
    queued[t] = 0;
    if (!disk[t] && meetsInOneArc(t))
      add(t);
  }
  return disk;
}

// A grown cap of label: inside the guide's region where it has one of at least
// MinimumCapTriangles triangles, else around the allowed triangle of least cost.
std::vector<char> growCap(const PartitionMesh& mesh, const PartitionCosts& costs,
  const std::vector<int>& guide, int label, const Eigen::Vector3d& direction,
  const std::vector<char>& allowed)
{
  std::vector<char> region = capRegion(mesh, costs, guide, label, direction, allowed);
  int seed = deepestTriangle(mesh, region);
  if (std::count(region.begin(), region.end(), 1) < MinimumCapTriangles)
  {
    if (seed < 0)
    {
      double best = std::numeric_limits<double>::infinity();
      for (int t = 0; t < mesh.triangleCount; ++t)
        if (allowed[t] && costs.labelCost[size_t(PatchCount) * t + label] < best)
        {
          best = costs.labelCost[size_t(PatchCount) * t + label];
          seed = t;
        }
      if (seed < 0)
        return region;
    }
    std::vector<char> ballAllowed(allowed);
    for (int t = 0; t < mesh.triangleCount; ++t)
      ballAllowed[t] = ballAllowed[t] && !lockedToOther(costs, t, label);
    addBall(mesh, ballAllowed, seed, MinimumCapTriangles, region);
  }
  return growDisk(mesh, region, seed);
}

// The border half-edges of a cap (disk) in walk order: each runs with the cap on its left,
// the next one leaves the end vertex of the previous one.
std::vector<int> capBorder(const PartitionMesh& mesh, const std::vector<char>& cap)
{
  int start = -1;
  for (int h = 0; h < 3 * mesh.triangleCount && start < 0; ++h)
    if (cap[h / 3] && !cap[mesh.across(h)])
      start = h;
  std::vector<int> border;
  if (start < 0)
    return border;
  int h = start;
  do
  {
    border.push_back(h);
    int out = nextInTriangle(h); // turn around the end vertex inside the cap
    while (cap[mesh.across(out)])
      out = nextInTriangle(mesh.twin[out]);
    h = out;
  } while (h != start && border.size() <= size_t(3 * mesh.triangleCount));
  return border;
}

// Where the four side patches should meet a cap border: the border is split into four
// arcs taking the labels sideOrder[0..3] in walk order, each at least 1/MinimumArcFraction
// of the border, at least cost. An edge costs, for a label, its length times the misfit of the side triangle
// across it (1 - n . d, plus 1 when the guide gives that triangle another label).
// Returns the positions in border where the arcs start (arc k starts with border[cuts[k]]).
std::array<int, 4> placeCorners(const PartitionMesh& mesh, const std::vector<int>& border,
  const std::vector<int>& guide, const Eigen::Matrix3d& frame, const std::array<int, 4>& sideOrder)
{
  const int m = int(border.size());
  // prefix[k][j]: cost of border edges 0..j-1 (over two turns) under label sideOrder[k].
  std::array<std::vector<double>, 4> prefix;
  for (int k = 0; k < 4; ++k)
  {
    prefix[k].assign(size_t(2 * m + 1), 0);
    const Eigen::RowVector3d d = patchDirection(frame, sideOrder[k]);
    for (int j = 0; j < 2 * m; ++j)
    {
      const int h = border[j % m], t = mesh.across(h);
      const double misfit = 1 - mesh.normal.row(t).dot(d) + (guide[t] != sideOrder[k] ? 1 : 0);
      prefix[k][j + 1] = prefix[k][j] + mesh.halfEdgeLength[h] * misfit;
    }
  }
  auto segment = [&](int k, int from, int to) { return prefix[k][to] - prefix[k][from]; };
  // For a first cut j0 the others follow by dynamic programming with running minima.
  const double infinity = std::numeric_limits<double>::infinity();
  std::array<int, 4> bestCuts{ 0, 1 % m, 2 % m, 3 % m };
  double bestCost = infinity;
  std::vector<double> cost1(size_t(2 * m + 1)), cost2(size_t(2 * m + 1));
  std::vector<int> from2(size_t(2 * m + 1));
  // Arcs of at least shortest positions keep the corners apart, so that each corner has
  // room for its path to leave the cap.
  const int shortest = std::max(1, m / MinimumArcFraction);
  auto tryFirstCut = [&](int j0) {
    const int end = j0 + m;
    // cost1[j]: arc 0 = [j0, j), arc 1 starts at j.
    for (int j = j0 + shortest; j <= end - 3 * shortest; ++j)
      cost1[j] = segment(0, j0, j);
    // cost2[j]: arcs 0 and 1 done, arc 2 starts at j: the least cost1[j1] + seg(1, j1, j)
    // over j1 <= j - shortest, kept as a running minimum.
    double running = infinity;
    int runningAt = -1;
    for (int j = j0 + 2 * shortest; j <= end - 2 * shortest; ++j)
    {
      const int j1 = j - shortest;
      if (cost1[j1] - prefix[1][j1] < running)
      {
        running = cost1[j1] - prefix[1][j1];
        runningAt = j1;
      }
      cost2[j] = running + prefix[1][j];
      from2[j] = runningAt;
    }
    running = infinity;
    runningAt = -1;
    for (int j = j0 + 3 * shortest; j <= end - shortest; ++j)
    {
      const int j2 = j - shortest;
      if (cost2[j2] - prefix[2][j2] < running)
      {
        running = cost2[j2] - prefix[2][j2];
        runningAt = j2;
      }
      const double total = running + prefix[2][j] + segment(3, j, end);
      if (total < bestCost)
      {
        bestCost = total;
        const int j2best = runningAt, j1best = from2[j2best];
        bestCuts = { j0 % m, j1best % m, j2best % m, j % m };
      }
    }
  };
  if (m >= 4)
  {
    const int step = std::max(1, m / 256);
    for (int j0 = 0; j0 < m; j0 += step)
      tryFirstCut(j0);
    if (step > 1)
    {
      const int around = bestCuts[0];
      for (int j0 = around - step; j0 <= around + step; ++j0)
        tryFirstCut(((j0 % m) + m) % m);
    }
  }
  return bestCuts;
}

// Which corner each vertex of a cap border may serve: the vertices at most radius border
// positions from cut k serve corner k (fewer where cuts are close, so windows never
// overlap). window[v] = k and offset[v] = the distance in positions, for those vertices.
void cornerWindows(const PartitionMesh& mesh, const std::vector<int>& border,
  const std::array<int, 4>& cuts, int radius, std::vector<int>& window, std::vector<int>& offset)
{
  const int m = int(border.size());
  for (int k = 0; k < 4; ++k)
  {
    const int before = ((cuts[k] - cuts[(k + 3) % 4]) % m + m) % m;
    const int after = ((cuts[(k + 1) % 4] - cuts[k]) % m + m) % m;
    const int reach = std::min(radius, (std::min(before, after) - 1) / 2);
    for (int d = -reach; d <= reach; ++d)
    {
      const int v = mesh.start(border[((cuts[k] + d) % m + m) % m]);
      window[v] = k;
      offset[v] = std::abs(d);
    }
  }
}

// A path between the caps may not pass through a cap's border vertex. So a bay of the
// rest of the surface whose mouth is an edge between two border vertices of the cap (a
// chord) would trap its vertices: every piece of the rest cut off by such chords, not
// touching a vertex of other and holding no triangle locked to another label than the
// cap's (and, when other is empty, not the largest piece), joins the cap. Each piece is a
// disk that meets the cap along one arc, so the cap stays a disk.
void fillBays(const PartitionMesh& mesh, const PartitionCosts& costs, int label,
  std::vector<char>& cap, const std::vector<char>& other)
{
  const int triangleCount = mesh.triangleCount;
  std::vector<char> onCap(size_t(mesh.vertexCount), 0), onOther(size_t(mesh.vertexCount), 0);
  for (int t = 0; t < triangleCount; ++t)
    for (int c = 0; c < 3; ++c)
    {
      onCap[mesh.vertex(t, c)] |= cap[t];
      onOther[mesh.vertex(t, c)] |= other[t];
    }
  std::vector<char> rest(size_t(triangleCount), 0);
  bool anyChord = false;
  for (int t = 0; t < triangleCount; ++t)
    rest[t] = !cap[t] && !other[t];
  auto isChord = [&](int h) { return onCap[mesh.start(h)] && onCap[mesh.end(h)]; };
  for (int h = 0; h < 3 * triangleCount && !anyChord; ++h)
    anyChord = rest[h / 3] && rest[mesh.across(h)] && isChord(h);
  if (!anyChord)
    return;
  std::vector<int> piece(size_t(triangleCount), -1);
  std::vector<double> area;
  std::vector<char> touchesOther;
  std::vector<int> stack;
  for (int seed = 0; seed < triangleCount; ++seed)
  {
    if (!rest[seed] || piece[seed] >= 0)
      continue;
    const int id = int(area.size());
    area.push_back(0);
    touchesOther.push_back(0);
    piece[seed] = id;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      area[id] += mesh.area[t];
      touchesOther[id] |= lockedToOther(costs, t, label);
      for (int c = 0; c < 3; ++c)
        touchesOther[id] |= onOther[mesh.vertex(t, c)];
      for (int i = 0; i < 3; ++i)
      {
        const int h = 3 * t + i, s = mesh.across(h);
        if (rest[s] && piece[s] < 0 && !isChord(h))
        {
          piece[s] = id;
          stack.push_back(s);
        }
      }
    }
  }
  const bool otherEmpty = std::find(other.begin(), other.end(), 1) == other.end();
  const int largest = int(std::max_element(area.begin(), area.end()) - area.begin());
  for (int t = 0; t < triangleCount; ++t)
    if (rest[t] && !touchesOther[piece[t]] && (!otherEmpty || piece[t] != largest))
      cap[t] = 1;
}

// Four vertex-disjoint paths of least total cost across the band between the caps, by
// successive shortest paths (Dijkstra on reduced costs) on the vertex-split graph of the
// band, kept implicit in the mesh: vertex v has an entry node 2v and an exit node 2v + 1
// joined by one unit of capacity; half-edge h gives an arc of capacity one from the exit
// of start(h) to the entry of end(h) where edgeAllowed(h). A path leaves the source
// through one of four top windows (capacity one each) into the entry of a top-border
// vertex, and reaches the sink from the entry of a bottom-border vertex through one of
// four bottom windows.
class BandFlow
{
public:
  struct Windows
  {
    std::vector<int> top, bottom;   // #V: the window (0..3) a border vertex is in, or -1
    std::vector<double> offsetCost; // #V: cost of entering or leaving the band there
    // Paths may start at any vertex in a top window and end at any vertex in a bottom
    // window, without the one-path-per-window limit.
    bool direct = false;
  };

  BandFlow(const PartitionMesh& mesh, const std::vector<char>& edgeAllowed,
    const std::vector<double>& edgeCost, const Windows& windows)
    : mesh_(mesh)
    , edgeAllowed_(edgeAllowed)
    , edgeCost_(edgeCost)
    , windows_(windows)
    , nodes_(2 * mesh.vertexCount + 10)
    , source_(2 * mesh.vertexCount)
    , sink_(source_ + 1)
    , vertexFlow_(size_t(mesh.vertexCount), 0)
    , borderFlow_(size_t(mesh.vertexCount), 0)
    , edgeFlow_(size_t(3 * mesh.triangleCount), 0)
  {
    windowVertices_.fill({});
    for (int v = 0; v < mesh.vertexCount; ++v)
    {
      if (windows.top[v] >= 0)
        windowVertices_[windows.top[v]].push_back(v);
      if (windows.bottom[v] >= 0)
        windowVertices_[4 + windows.bottom[v]].push_back(v);
    }
  }

  // Pushes up to units paths; returns how many went through.
  int push(int units)
  {
    // Johnson potentials keep the reduced costs non-negative: after a search each node
    // gains min(its distance, the sink's distance). Only differences matter, so all nodes
    // are shifted down by the sink's distance, and the nodes the search did not reach
    // (whose gain is exactly that) stay as they are.
    potential_.assign(size_t(nodes_), 0);
    distance_.assign(size_t(nodes_), 0);
    via_.assign(size_t(nodes_), {});
    done_.assign(size_t(nodes_), 0);
    stamp_.assign(size_t(nodes_), -1);
    int pushed = 0;
    for (; pushed < units; ++pushed)
    {
      if (!shortestPath())
        break;
      const double reach = distance_[sink_];
      for (int node : reached_)
        potential_[node] += std::min(distance_[node], reach) - reach;
      augment();
    }
    return pushed;
  }

  // The vertex sequences of the paths, from the top border to the bottom border.
  std::vector<std::vector<int>> paths() const
  {
    std::vector<std::vector<int>> result;
    for (int k = 0; k < 4; ++k)
      for (int v : windowVertices_[k])
      {
        if (!borderFlow_[v])
          continue;
        std::vector<int> path{ v };
        int u = v;
        for (size_t guard = 0; guard <= size_t(mesh_.vertexCount) && !atBottomExit(u); ++guard)
        {
          int next = -1;
          forEachFan(u, [&](int out, int) {
            if (next < 0 && edgeFlow_[out])
              next = mesh_.end(out);
          });
          if (next < 0)
            break;
          path.push_back(next);
          u = next;
        }
        if (atBottomExit(u))
          result.push_back(std::move(path));
      }
    return result;
  }

private:
  enum ArcKind : unsigned char
  {
    SourceToWindow, WindowToSource, WindowToEntry, EntryToWindow, Through, ThroughBack,
    Edge, EdgeBack, EntryToExitWindow, ExitWindowToEntry, ExitWindowToSink
  };
  struct Via
  {
    int from = -1;
    int index = -1; // window, vertex or half-edge, by kind
    ArcKind kind = SourceToWindow;
  };

  int topWindowNode(int k) const { return sink_ + 1 + k; }
  int bottomWindowNode(int k) const { return sink_ + 5 + k; }
  bool atBottomExit(int v) const { return windows_.bottom[v] >= 0 && borderFlow_[v]; }

  // f(outgoing half-edge, incoming half-edge) for each triangle around v.
  template <class F>
  void forEachFan(int v, F&& f) const
  {
    for (int k = mesh_.vertexStart[v]; k < mesh_.vertexStart[v + 1]; ++k)
    {
      const int out = mesh_.vertexHalfEdges[k];
      f(out, PartitionMesh::previous(out));
    }
  }

  bool shortestPath()
  {
    ++search_;
    reached_.clear();
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
    auto touch = [&](int node) {
      if (stamp_[node] == search_)
        return;
      stamp_[node] = search_;
      distance_[node] = std::numeric_limits<double>::infinity();
      done_[node] = 0;
      reached_.push_back(node);
    };
    auto relax = [&](int from, double d, int to, double cost, ArcKind kind, int index) {
      touch(to);
      if (done_[to])
        return;
      const double next = d + std::max(0.0, cost + potential_[from] - potential_[to]);
      if (next < distance_[to])
      {
        distance_[to] = next;
        via_[to] = { from, index, kind };
        heap.push({ next, to });
      }
    };
    touch(source_);
    distance_[source_] = 0;
    heap.push({ 0, source_ });
    while (!heap.empty())
    {
      // Not a structured binding: the lambdas below capture d and u (C++17 clang refuses).
      const auto d = heap.top().first;
      const auto u = heap.top().second;
      heap.pop();
      if (done_[u] || d > distance_[u])
        continue;
      done_[u] = 1;
      if (u == sink_)
        return true;
      if (u == source_)
      {
        for (int k = 0; k < 4; ++k)
          if (windows_.direct)
          {
            for (int v : windowVertices_[k])
              if (!borderFlow_[v])
                relax(u, d, 2 * v, windows_.offsetCost[v], WindowToEntry, v);
          }
          else if (!topUsed_[k])
            relax(u, d, topWindowNode(k), 0, SourceToWindow, k);
      }
      else if (u > sink_ && u < sink_ + 5)
      {
        const int k = u - sink_ - 1;
        if (topUsed_[k])
          relax(u, d, source_, 0, WindowToSource, k);
        for (int v : windowVertices_[k])
          if (!borderFlow_[v])
            relax(u, d, 2 * v, windows_.offsetCost[v], WindowToEntry, v);
      }
      else if (u >= sink_ + 5)
      {
        const int k = u - sink_ - 5;
        if (!bottomUsed_[k])
          relax(u, d, sink_, 0, ExitWindowToSink, k);
        for (int v : windowVertices_[4 + k])
          if (borderFlow_[v])
            relax(u, d, 2 * v, -windows_.offsetCost[v], ExitWindowToEntry, v);
      }
      else if (u % 2 == 0) // entry of vertex v
      {
        const int v = u / 2;
        if (windows_.bottom[v] >= 0)
        {
          if (!borderFlow_[v])
            relax(u, d, windows_.direct ? sink_ : bottomWindowNode(windows_.bottom[v]),
              windows_.offsetCost[v], EntryToExitWindow, v);
        }
        else if (!vertexFlow_[v])
          relax(u, d, u + 1, 0, Through, v);
        if (windows_.top[v] >= 0 && borderFlow_[v] && !windows_.direct)
          relax(u, d, topWindowNode(windows_.top[v]), -windows_.offsetCost[v], EntryToWindow, v);
        forEachFan(v, [&](int, int in) {
          if (edgeFlow_[in])
            relax(u, d, 2 * mesh_.start(in) + 1, -edgeCost_[in], EdgeBack, in);
        });
      }
      else // exit of vertex v
      {
        const int v = u / 2;
        if (vertexFlow_[v])
          relax(u, d, u - 1, 0, ThroughBack, v);
        forEachFan(v, [&](int out, int) {
          if (edgeAllowed_[out] && !edgeFlow_[out])
            relax(u, d, 2 * mesh_.end(out), edgeCost_[out], Edge, out);
        });
      }
    }
    return false;
  }

  void augment()
  {
    for (int node = sink_; node != source_;)
    {
      const Via& via = via_[node];
      switch (via.kind)
      {
        case SourceToWindow: topUsed_[via.index] = 1; break;
        case WindowToSource: topUsed_[via.index] = 0; break;
        case WindowToEntry: borderFlow_[via.index] = 1; break;
        case EntryToWindow: borderFlow_[via.index] = 0; break;
        case Through: vertexFlow_[via.index] = 1; break;
        case ThroughBack: vertexFlow_[via.index] = 0; break;
        case Edge: edgeFlow_[via.index] = 1; break;
        case EdgeBack: edgeFlow_[via.index] = 0; break;
        case EntryToExitWindow: borderFlow_[via.index] = 1; break;
        case ExitWindowToEntry: borderFlow_[via.index] = 0; break;
        case ExitWindowToSink: bottomUsed_[via.index] = 1; break;
      }
      node = via.from;
    }
  }

  const PartitionMesh& mesh_;
  const std::vector<char>& edgeAllowed_;
  const std::vector<double>& edgeCost_;
  const Windows& windows_;
  int nodes_, source_, sink_;
  std::array<std::vector<int>, 8> windowVertices_; // 0..3 top windows, 4..7 bottom
  std::array<char, 4> topUsed_{}, bottomUsed_{};
  std::vector<char> vertexFlow_, borderFlow_, edgeFlow_;
  std::vector<double> potential_, distance_;
  std::vector<Via> via_;
  std::vector<char> done_;
  std::vector<int> stamp_, reached_; // stamp_[node] == search_: touched by this search
  int search_ = 0;
};

// The half-edge from vertex a to vertex b, or -1.
int halfEdgeBetween(const PartitionMesh& mesh, int a, int b)
{
  for (int k = mesh.vertexStart[a]; k < mesh.vertexStart[a + 1]; ++k)
    if (mesh.end(mesh.vertexHalfEdges[k]) == b)
      return mesh.vertexHalfEdges[k];
  return -1;
}
}

Status sweepLayout(const PartitionMesh& mesh, const PartitionCosts& costs,
  const Eigen::Matrix3d& frame, const std::vector<int>& guide, int axis,
  std::vector<int>& labels)
{
  const int triangleCount = mesh.triangleCount, vertexCount = mesh.vertexCount;
  const int topLabel = 2 * axis, bottomLabel = 2 * axis + 1;
  const std::string where = std::string("sweep along '") + patchName(topLabel) + "'/'" +
    patchName(bottomLabel) + "': ";
  if (triangleCount < 2 * MinimumCapTriangles)
    return Status::failure(where + "the surface has too few triangles");

  // The caps.
  std::vector<char> allowed(static_cast<size_t>(triangleCount), 1);
  const Eigen::Vector3d up = frame.row(axis).transpose();
  std::vector<char> top = growCap(mesh, costs, guide, topLabel, up, allowed);
  fillBays(mesh, costs, topLabel, top, std::vector<char>(size_t(triangleCount), 0));
  std::vector<char> touchesTop(static_cast<size_t>(vertexCount), 0);
  for (int t = 0; t < triangleCount; ++t)
    if (top[t])
      for (int c = 0; c < 3; ++c)
        touchesTop[mesh.vertex(t, c)] = 1;
  for (int t = 0; t < triangleCount; ++t)
    allowed[t] = !(touchesTop[mesh.vertex(t, 0)] || touchesTop[mesh.vertex(t, 1)] ||
      touchesTop[mesh.vertex(t, 2)]);
  std::vector<char> bottom = growCap(mesh, costs, guide, bottomLabel, -up, allowed);
  fillBays(mesh, costs, bottomLabel, bottom, top);
  if (std::count(bottom.begin(), bottom.end(), 1) == 0)
    return Status::failure(where + "no room for the '" + std::string(patchName(bottomLabel)) +
      "' cap apart from the '" + patchName(topLabel) + "' cap");

  std::vector<char> side(static_cast<size_t>(triangleCount), 0);
  for (int t = 0; t < triangleCount; ++t)
    side[t] = !top[t] && !bottom[t];
  std::vector<char> onTop(static_cast<size_t>(vertexCount), 0), onBottom(size_t(vertexCount), 0),
    onSide(size_t(vertexCount), 0);
  for (int t = 0; t < triangleCount; ++t)
    for (int c = 0; c < 3; ++c)
    {
      const int v = mesh.vertex(t, c);
      onTop[v] |= top[t];
      onBottom[v] |= bottom[t];
      onSide[v] |= side[t];
    }
  // The corners on each cap border, where the guide's side labels change, then four
  // disjoint paths joining them. Seen from outside, the border of the +axis cap runs
  // counter-clockwise about +axis: from +axis1 to +axis2, -axis1, -axis2, with (axis,
  // axis1, axis2) right-handed; the border of the -axis cap runs the other way round.
  const int axis1 = (axis + 1) % 3, axis2 = (axis + 2) % 3;
  const std::array<int, 4> sideLabels = { 2 * axis1, 2 * axis2, 2 * axis1 + 1, 2 * axis2 + 1 };
  const std::vector<int> topBorder = capBorder(mesh, top), bottomBorder = capBorder(mesh, bottom);
  const std::array<int, 4> topCuts = placeCorners(mesh, topBorder, guide, frame, sideLabels);
  const std::array<int, 4> bottomCuts = placeCorners(mesh, bottomBorder, guide, frame,
    { sideLabels[0], sideLabels[3], sideLabels[2], sideLabels[1] });
  // The arcs along band edges: a path may not leave the bottom border or enter the top
  // border, nor run inside a region locked to one label; it is cheap along borders of the
  // guide between two adjacent side labels.
  std::vector<char> edgeAllowed(size_t(3 * triangleCount), 0);
  std::vector<double> edgeCost(size_t(3 * triangleCount), 0);
  auto isSideLabel = [axis](int label) { return label / 2 != axis; };
  const double tiny = 1e-9 * mesh.meanEdgeLength;
  for (int h = 0; h < 3 * triangleCount; ++h)
  {
    const int t = h / 3, s = mesh.across(h);
    if (!side[t] || !side[s] || onBottom[mesh.start(h)] || onTop[mesh.end(h)])
      continue;
    if (costs.locked[t] >= 0 && costs.locked[t] == costs.locked[s])
      continue;
    const int a = guide[t], b = guide[s];
    const bool guideBorder = a != b && isSideLabel(a) && isSideLabel(b) && oppositePatch(a) != b;
    edgeAllowed[h] = 1;
    edgeCost[h] = mesh.halfEdgeLength[h] * (guideBorder ? CheapBorderWeight : 1.0) + tiny;
  }
  auto disjointPaths = [&](int radius, std::vector<std::vector<int>>& paths) {
    BandFlow::Windows windows;
    windows.top.assign(size_t(vertexCount), -1);
    windows.bottom.assign(size_t(vertexCount), -1);
    std::vector<int> offset(size_t(vertexCount), 0);
    if (radius >= 0)
    {
      cornerWindows(mesh, topBorder, topCuts, radius, windows.top, offset);
      cornerWindows(mesh, bottomBorder, bottomCuts, radius, windows.bottom, offset);
    }
    else
    {
      windows.direct = true;
      for (int h : topBorder)
        windows.top[mesh.start(h)] = 0;
      for (int h : bottomBorder)
        windows.bottom[mesh.start(h)] = 0;
    }
    windows.offsetCost.resize(size_t(vertexCount));
    for (int v = 0; v < vertexCount; ++v)
      windows.offsetCost[v] = offset[v] * mesh.meanEdgeLength;
    BandFlow flow(mesh, edgeAllowed, edgeCost, windows);
    if (flow.push(4) < 4)
      return false;
    paths = flow.paths();
    return paths.size() == 4;
  };
  // When the paths cannot start and end next to the placed corners, each may use the
  // stretch of the border around its corner up to halfway to the next; failing that (a
  // band so thin that the placed corners face nothing), any border vertices.
  std::vector<std::vector<int>> paths;
  if (!disjointPaths(CornerWindowRadius, paths) &&
    !disjointPaths(std::numeric_limits<int>::max() / 4, paths) && !disjointPaths(-1, paths))
    return Status::failure(where + "the band between the caps does not hold four disjoint "
                                   "paths from one cap to the other");

  std::vector<char> cut(size_t(3 * triangleCount), 0);
  for (const std::vector<int>& vertices : paths)
  {
    for (size_t k = 0; k + 1 < vertices.size(); ++k)
    {
      const int h = halfEdgeBetween(mesh, vertices[k], vertices[k + 1]);
      if (h < 0)
        return Status::failure(where + "internal error: a path leaves the mesh edges");
      cut[h] = cut[mesh.twin[h]] = 1;
    }
  }

  // The four sectors, and their order along the top cap's border.
  std::vector<int> sector(static_cast<size_t>(triangleCount), -1);
  int sectors = 0;
  std::vector<int> stack;
  for (int seed = 0; seed < triangleCount; ++seed)
  {
    if (!side[seed] || sector[seed] >= 0)
      continue;
    sector[seed] = sectors;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i)
      {
        const int h = 3 * t + i, s = mesh.across(h);
        if (side[s] && !cut[h] && sector[s] < 0)
        {
          sector[s] = sectors;
          stack.push_back(s);
        }
      }
    }
    ++sectors;
  }
  if (sectors != 4)
    return Status::failure(where + "the paths cut the band into " + std::to_string(sectors) +
      " pieces instead of 4");

  // The sectors in the order the top cap's border meets them.
  std::vector<int> order;
  for (int h : topBorder)
    if (order.empty() || order.back() != sector[mesh.across(h)])
      order.push_back(sector[mesh.across(h)]);
  if (order.size() > 1 && order.front() == order.back())
    order.pop_back();
  if (order.size() != 4)
    return Status::failure(where + "the top cap meets the sectors " +
      std::to_string(order.size()) + " times instead of 4");

  std::array<std::array<double, PatchCount>, 4> sectorCost{};
  for (int t = 0; t < triangleCount; ++t)
    if (side[t])
      for (int p = 0; p < PatchCount; ++p)
        sectorCost[sector[t]][p] += costs.labelCost[size_t(PatchCount) * t + p];
  int bestRotation = 0;
  double bestCost = std::numeric_limits<double>::infinity();
  for (int rotation = 0; rotation < 4; ++rotation)
  {
    double cost = 0;
    for (int i = 0; i < 4; ++i)
      cost += sectorCost[order[i]][sideLabels[(i + rotation) % 4]];
    if (cost < bestCost)
    {
      bestCost = cost;
      bestRotation = rotation;
    }
  }
  std::array<int, 4> labelOfSector;
  for (int i = 0; i < 4; ++i)
    labelOfSector[order[i]] = sideLabels[(i + bestRotation) % 4];

  labels.assign(size_t(triangleCount), 0);
  for (int t = 0; t < triangleCount; ++t)
    labels[t] = top[t] ? topLabel : bottom[t] ? bottomLabel : labelOfSector[sector[t]];
  return Status::success();
}
}
