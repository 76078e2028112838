#include "FlatElements.h"

#include "Orientation.h"

#include <algorithm>
#include <array>
#include <bitset>
#include <string>

namespace ht
{
namespace
{
// The face opposite local vertex k, ordered so that it is outward for a positive tet.
const int faceOf[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
const int edgeOf[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };

using Tet = std::array<int, 4>;
using Face = std::array<int, 3>;
using Edge = std::array<int, 2>;

Face sortedFace(int a, int b, int c)
{
  Face k = { a, b, c };
  std::sort(k.begin(), k.end());
  return k;
}

Edge sortedEdge(int a, int b)
{
  return a < b ? Edge{ a, b } : Edge{ b, a };
}

bool sharesTwoAxes(unsigned common)
{
  return std::bitset<3>(axesOfMask(common)).count() >= 2;
}

// The boundary, looked up by sorted edges and faces.
struct BoundaryIndex
{
  std::vector<std::pair<Edge, int>> edges; // two entries per boundary edge
  std::vector<std::pair<Face, int>> faces;

  BoundaryIndex(const std::vector<Face>& triangles)
  {
    for (size_t f = 0; f < triangles.size(); ++f)
    {
      const Face& t = triangles[f];
      faces.push_back({ sortedFace(t[0], t[1], t[2]), int(f) });
      for (int k = 0; k < 3; ++k)
        edges.push_back({ sortedEdge(t[size_t(k)], t[size_t((k + 1) % 3)]), int(f) });
    }
    std::sort(edges.begin(), edges.end());
    std::sort(faces.begin(), faces.end());
  }

  // Triangles containing the edge (sorted).
  std::vector<int> trianglesOf(const Edge& e) const
  {
    std::vector<int> result;
    auto it = std::lower_bound(edges.begin(), edges.end(), std::make_pair(e, -1));
    for (; it != edges.end() && it->first == e; ++it)
      result.push_back(it->second);
    return result;
  }

  int triangleOf(const Face& f) const
  {
    auto it = std::lower_bound(faces.begin(), faces.end(), std::make_pair(f, -1));
    return it != faces.end() && it->first == f ? it->second : -1;
  }
};

struct EdgeFinding
{
  Edge edge;
  int chordPatch; // -1: interior edge (c); else the patch of a chord (d)
};

// Unique tet edges and faces whose vertices share a mask bit, classified.
void findForcedFolds(const std::vector<Tet>& tets, const std::vector<unsigned char>& masks,
  const BoundaryIndex& boundary, const std::vector<int>& labels,
  std::vector<EdgeFinding>& edges, std::vector<Face>& faces, ForcedFoldCounts& counts,
  bool interiorChords = false)
{
  std::vector<Edge> candidates;
  std::vector<Face> faceCandidates;
  for (const Tet& t : tets)
  {
    for (const auto& e : edgeOf)
      if ((masks[size_t(t[size_t(e[0])])] & masks[size_t(t[size_t(e[1])])]) ||
        (interiorChords && masks[size_t(t[size_t(e[0])])] && masks[size_t(t[size_t(e[1])])]))
        candidates.push_back(sortedEdge(t[size_t(e[0])], t[size_t(e[1])]));
    for (const auto& f : faceOf)
      if (masks[size_t(t[size_t(f[0])])] & masks[size_t(t[size_t(f[1])])] &
        masks[size_t(t[size_t(f[2])])])
        faceCandidates.push_back(
          sortedFace(t[size_t(f[0])], t[size_t(f[1])], t[size_t(f[2])]));
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::sort(faceCandidates.begin(), faceCandidates.end());
  faceCandidates.erase(
    std::unique(faceCandidates.begin(), faceCandidates.end()), faceCandidates.end());

  edges.clear();
  faces.clear();
  counts = ForcedFoldCounts();
  auto isBoundaryEdge = [&](const Edge& e) { return !boundary.trianglesOf(e).empty(); };
  for (const Edge& e : candidates)
  {
    const std::vector<int> triangles = boundary.trianglesOf(e);
    if (triangles.empty())
    {
      edges.push_back({ e, -1 });
      ++((masks[size_t(e[0])] & masks[size_t(e[1])]) ? counts.interiorEdges : counts.interiorChords);
    }
    else if (triangles.size() == 2 && labels[size_t(triangles[0])] == labels[size_t(triangles[1])] &&
      sharesTwoAxes(masks[size_t(e[0])] & masks[size_t(e[1])]))
    {
      edges.push_back({ e, labels[size_t(triangles[0])] });
      ++counts.borderChords;
    }
  }
  for (const Face& f : faceCandidates)
  {
    if (boundary.triangleOf(f) >= 0)
      continue;
    faces.push_back(f);
    counts.interiorFaces += isBoundaryEdge({ f[0], f[1] }) && isBoundaryEdge({ f[0], f[2] }) &&
      isBoundaryEdge({ f[1], f[2] });
  }
}

// The mesh being split, with vertex -> tets and vertex -> boundary triangles incidence
// kept up to date by every split.
struct Splitter
{
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> image; // parameter positions, carried along when not empty
  std::vector<unsigned char> masks;
  std::vector<Tet> tets;
  std::vector<Face> triangles; // oriented boundary triangles
  std::vector<int> labels;
  std::vector<std::vector<int>> tetsOf, trianglesOf;
  std::vector<VertexParents> parents; // of every vertex added, in order
  int nonPositive = 0;

  void buildIncidence()
  {
    tetsOf.assign(points.size(), {});
    trianglesOf.assign(points.size(), {});
    for (size_t t = 0; t < tets.size(); ++t)
      for (int v : tets[t])
        tetsOf[size_t(v)].push_back(int(t));
    for (size_t f = 0; f < triangles.size(); ++f)
      for (int v : triangles[f])
        trianglesOf[size_t(v)].push_back(int(f));
  }

  // Cells (tets or triangles) of vertex a that contain all of `others`.
  template <class Cells>
  static std::vector<int> cellsWith(const Cells& cells, const std::vector<std::vector<int>>& of,
    int a, std::initializer_list<int> others)
  {
    std::vector<int> result;
    for (int c : of[size_t(a)])
    {
      const auto& cell = cells[size_t(c)];
      bool all = true;
      for (int o : others)
        all = all && std::find(cell.begin(), cell.end(), o) != cell.end();
      if (all)
        result.push_back(c);
    }
    return result;
  }

  // A new vertex at the average of `from` (its image too, if images are carried).
  int addVertex(std::initializer_list<int> from, unsigned char mask)
  {
    Eigen::Vector3d x = Eigen::Vector3d::Zero(), y = Eigen::Vector3d::Zero();
    VertexParents p = { -1, -1, -1, -1 };
    std::copy(from.begin(), from.end(), p.begin());
    parents.push_back(p);
    for (int v : from)
    {
      x += points[size_t(v)];
      if (!image.empty())
        y += image[size_t(v)];
    }
    points.push_back(x / double(from.size()));
    if (!image.empty())
      image.push_back(y / double(from.size()));
    masks.push_back(mask);
    tetsOf.emplace_back();
    trianglesOf.emplace_back();
    return int(points.size()) - 1;
  }

  // Replaces, in turn, each vertex of the cell that is in `replaced` by x: the parts of
  // a tet (or triangle) split at a point x on its sub-simplex `replaced`. The first part
  // keeps the cell's index, the others are appended; the incidence follows.
  template <class Cell>
  static void split(std::vector<Cell>& cells, std::vector<std::vector<int>>& of, int c, int x,
    std::initializer_list<int> replaced, std::vector<int>* appended)
  {
    const Cell cell = cells[size_t(c)];
    bool first = true;
    for (size_t k = 0; k < cell.size(); ++k)
    {
      if (std::find(replaced.begin(), replaced.end(), cell[k]) == replaced.end())
        continue;
      Cell part = cell;
      part[k] = x;
      int index = c;
      if (first)
      {
        cells[size_t(c)] = part;
        auto& list = of[size_t(cell[k])];
        list.erase(std::find(list.begin(), list.end(), c));
        first = false;
      }
      else
      {
        index = int(cells.size());
        cells.push_back(part);
        for (int v : part)
          if (v != x)
            of[size_t(v)].push_back(index);
        if (appended)
          appended->push_back(index);
      }
      of[size_t(x)].push_back(index);
    }
  }

  void splitTets(const std::vector<int>& which, int x, std::initializer_list<int> replaced)
  {
    std::vector<int> made;
    for (int t : which)
    {
      made.assign(1, t);
      split(tets, tetsOf, t, x, replaced, &made);
      for (int p : made)
      {
        const Tet& tet = tets[size_t(p)];
        nonPositive += orientation3d(points[size_t(tet[0])].data(), points[size_t(tet[1])].data(),
                         points[size_t(tet[2])].data(), points[size_t(tet[3])].data()) <= 0;
      }
    }
  }

  void splitTriangles(const std::vector<int>& which, int x, std::initializer_list<int> replaced)
  {
    for (int f : which)
    {
      const size_t before = triangles.size();
      split(triangles, trianglesOf, f, x, replaced, nullptr);
      for (size_t k = before; k < triangles.size(); ++k)
        labels.push_back(labels[size_t(f)]);
    }
  }
};

std::vector<Tet> toTets(const Tets& tets)
{
  std::vector<Tet> result(size_t(tets.rows()));
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    for (int k = 0; k < 4; ++k)
      result[size_t(t)][size_t(k)] = tets(t, k);
  return result;
}

std::vector<Face> toFaces(const Triangles& triangles)
{
  std::vector<Face> result(size_t(triangles.rows()));
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      result[size_t(f)][size_t(k)] = triangles(f, k);
  return result;
}

// (a) and (b) tets and the kind (b) faces of the latter.
FlatElementCounts countFlat(const std::vector<Tet>& tets, const std::vector<unsigned char>& masks)
{
  FlatElementCounts counts;
  for (const Tet& t : tets)
  {
    const FlatKind kind = flatKind(t.data(), masks);
    counts.allOnOnePatch += kind == FlatKind::AllOnOnePatch;
    counts.threeOnBorder += kind == FlatKind::ThreeOnBorder;
  }
  return counts;
}
}

bool isFlatTriangleByConstruction(unsigned char a, unsigned char b, unsigned char c)
{
  return sharesTwoAxes(unsigned(a & b & c));
}

FlatKind flatKind(const int* tet, const std::vector<unsigned char>& masks)
{
  const unsigned char m0 = masks[size_t(tet[0])], m1 = masks[size_t(tet[1])],
                      m2 = masks[size_t(tet[2])], m3 = masks[size_t(tet[3])];
  if (m0 & m1 & m2 & m3)
    return FlatKind::AllOnOnePatch;
  if (isFlatTriangleByConstruction(m1, m2, m3) || isFlatTriangleByConstruction(m0, m2, m3) ||
    isFlatTriangleByConstruction(m0, m1, m3) || isFlatTriangleByConstruction(m0, m1, m2))
    return FlatKind::ThreeOnBorder;
  return FlatKind::None;
}

FlatElementCounts countFlatByConstruction(const Tets& tets, const std::vector<unsigned char>& masks)
{
  return countFlat(toTets(tets), masks);
}

ForcedFoldCounts countForcedFolds(const Tets& tets, const std::vector<unsigned char>& masks,
  const Triangles& boundaryTriangles, const std::vector<int>& patchOfTriangle)
{
  std::vector<EdgeFinding> edges;
  std::vector<Face> faces;
  ForcedFoldCounts counts;
  findForcedFolds(toTets(tets), masks, BoundaryIndex(toFaces(boundaryTriangles)),
    patchOfTriangle, edges, faces, counts, true);
  return counts;
}

namespace
{
Status validateInput(const TetMesh& mesh, const std::vector<unsigned char>& masks,
  const Triangles& boundaryTriangles, const std::vector<int>& patchOfTriangle,
  const std::vector<int>* vertexIds)
{
  const Eigen::Index n = mesh.points.rows();
  if (Eigen::Index(masks.size()) != n)
    return Status::failure("the patch masks do not match the mesh vertices");
  if (vertexIds && Eigen::Index(vertexIds->size()) != n)
    return Status::failure("the vertex ids do not match the mesh vertices");
  if (Eigen::Index(patchOfTriangle.size()) != boundaryTriangles.rows())
    return Status::failure("the patch labels do not match the boundary triangles");
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    for (int k = 0; k < 4; ++k)
      if (mesh.tets(t, k) < 0 || mesh.tets(t, k) >= n)
        return Status::failure("tet " + std::to_string(t) + " has a vertex index out of range");
  for (Eigen::Index f = 0; f < boundaryTriangles.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
      if (boundaryTriangles(f, k) < 0 || boundaryTriangles(f, k) >= n)
        return Status::failure(
          "boundary triangle " + std::to_string(f) + " has a vertex index out of range");
    if (patchOfTriangle[size_t(f)] < 0 || patchOfTriangle[size_t(f)] >= PatchCount)
      return Status::failure("boundary triangle " + std::to_string(f) + " has no valid patch");
  }
  for (Eigen::Index i = 0; i < n; ++i)
    for (int axis = 0; axis < 3; ++axis)
      if (((masks[size_t(i)] >> (2 * axis)) & 3u) == 3u)
        return Status::failure("vertex " + std::to_string(i) + " lies on both " +
          patchName(2 * axis) + " and " + patchName(2 * axis + 1));
  return Status::success();
}

void load(Splitter& s, const TetMesh& mesh, const std::vector<unsigned char>& masks,
  const Triangles& boundaryTriangles, const std::vector<int>& patchOfTriangle)
{
  s.points.resize(size_t(mesh.points.rows()));
  for (Eigen::Index i = 0; i < mesh.points.rows(); ++i)
    s.points[size_t(i)] = mesh.points.row(i).transpose();
  s.masks = masks;
  s.tets = toTets(mesh.tets);
  s.triangles = toFaces(boundaryTriangles);
  s.labels = patchOfTriangle;
}

void store(Splitter& s, TetMesh& mesh, std::vector<unsigned char>& masks,
  Triangles& boundaryTriangles, std::vector<int>& patchOfTriangle, std::vector<int>* vertexIds)
{
  const size_t newCount = s.points.size();
  mesh.points.resize(Eigen::Index(newCount), 3);
  for (size_t i = 0; i < newCount; ++i)
    mesh.points.row(Eigen::Index(i)) = s.points[i].transpose();
  mesh.tets.resize(Eigen::Index(s.tets.size()), 4);
  for (size_t t = 0; t < s.tets.size(); ++t)
    for (int k = 0; k < 4; ++k)
      mesh.tets(Eigen::Index(t), k) = s.tets[t][size_t(k)];
  boundaryTriangles.resize(Eigen::Index(s.triangles.size()), 3);
  for (size_t f = 0; f < s.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k)
      boundaryTriangles(Eigen::Index(f), k) = s.triangles[f][size_t(k)];
  patchOfTriangle = std::move(s.labels);
  masks = std::move(s.masks);
  if (vertexIds)
    vertexIds->resize(newCount, -1);
}

// Splits (c), (d), (e) and what is left of (a), (b), in passes until none is left.
Status splitPasses(Splitter& s, const FlatElementOptions& options, FlatElementReport& report)
{
  std::vector<EdgeFinding> edges;
  std::vector<Face> faces;
  ForcedFoldCounts folds;
  report.before = countFlat(s.tets, s.masks);
  for (int pass = 0;; ++pass)
  {
    findForcedFolds(s.tets, s.masks, BoundaryIndex(s.triangles), s.labels, edges, faces, folds,
      options.splitInteriorChords);
    const FlatElementCounts flat = countFlat(s.tets, s.masks);
    if (pass == 0)
      report.foldsBefore = folds;
    if (edges.empty() && faces.empty() && flat.total() == 0)
      break;
    if (pass == options.maxPasses)
    {
      report.remaining = folds.total() + flat.total();
      break;
    }
    ++report.passes;
    s.buildIncidence();

    for (const EdgeFinding& finding : edges)
    {
      const int a = finding.edge[0], b = finding.edge[1];
      const std::vector<int> around = s.cellsWith(s.tets, s.tetsOf, a, { b });
      if (around.empty())
        continue;
      std::vector<int> sides;
      if (finding.chordPatch >= 0)
      {
        sides = s.cellsWith(s.triangles, s.trianglesOf, a, { b });
        if (sides.size() != 2)
          return Status::failure("a boundary edge is not shared by two boundary triangles");
      }
      const int x = s.addVertex(
        { a, b }, finding.chordPatch >= 0 ? (unsigned char)(1u << finding.chordPatch) : 0);
      s.splitTets(around, x, { a, b });
      s.splitTriangles(sides, x, { a, b });
      if (finding.chordPatch >= 0)
        ++report.borderChordSplits;
      else
        ++((s.masks[size_t(a)] & s.masks[size_t(b)]) ? report.interiorEdgeSplits
                                                      : report.interiorChordSplits);
    }

    for (const Face& f : faces)
    {
      const std::vector<int> sides = s.cellsWith(s.tets, s.tetsOf, f[0], { f[1], f[2] });
      if (sides.empty())
        continue; // an edge split above went through it
      if (sides.size() != 2)
        return Status::failure("an interior face is not shared by two tets");
      s.splitTets(sides, s.addVertex({ f[0], f[1], f[2] }, 0), { f[0], f[1], f[2] });
      ++report.interiorFaceSplits;
    }

    // What the edge and face splits leave of (a) and (b): only in degenerate layouts.
    for (size_t t = 0; t < s.tets.size(); ++t)
    {
      const Tet tet = s.tets[t];
      if (flatKind(tet.data(), s.masks) == FlatKind::None)
        continue;
      int opposite = -1;
      for (int k = 0; k < 4 && opposite < 0; ++k)
        if (isFlatTriangleByConstruction(s.masks[size_t(tet[faceOf[k][0]])],
              s.masks[size_t(tet[faceOf[k][1]])], s.masks[size_t(tet[faceOf[k][2]])]))
          opposite = k;
      if (opposite < 0)
      {
        s.splitTets({ int(t) }, s.addVertex({ tet[0], tet[1], tet[2], tet[3] }, 0),
          { tet[0], tet[1], tet[2], tet[3] });
        ++report.centroidSplits;
        continue;
      }
      const int a = tet[faceOf[opposite][0]], b = tet[faceOf[opposite][1]],
                c = tet[faceOf[opposite][2]];
      const std::vector<int> sides = s.cellsWith(s.tets, s.tetsOf, a, { b, c });
      if (sides.size() == 2)
      {
        s.splitTets(sides, s.addVertex({ a, b, c }, 0), { a, b, c });
        ++report.interiorFaceSplits;
        continue;
      }
      const std::vector<int> triangle = s.cellsWith(s.triangles, s.trianglesOf, a, { b, c });
      if (sides.size() != 1 || triangle.size() != 1)
        return Status::failure("a flat boundary face of tet " + std::to_string(t) +
          " is missing from the boundary triangles");
      const int x = s.addVertex({ a, b, c }, (unsigned char)(1u << s.labels[size_t(triangle[0])]));
      s.splitTets(sides, x, { a, b, c });
      s.splitTriangles(triangle, x, { a, b, c });
      ++report.boundaryFaceSplits;
    }
  }
  report.nonPositiveTets = s.nonPositive;
  return Status::success();
}
}

Status splitFlatByConstruction(TetMesh& mesh, std::vector<unsigned char>& masks,
  Triangles& boundaryTriangles, std::vector<int>& patchOfTriangle, FlatElementReport& report,
  std::vector<int>* vertexIds, const FlatElementOptions& options)
{
  report = FlatElementReport();
  const Status valid = validateInput(mesh, masks, boundaryTriangles, patchOfTriangle, vertexIds);
  if (!valid)
    return valid;
  Splitter s;
  load(s, mesh, masks, boundaryTriangles, patchOfTriangle);
  const Status ok = splitPasses(s, options, report);
  if (!ok)
    return ok;
  report.newVertices = int(s.points.size()) - int(mesh.points.rows());
  store(s, mesh, masks, boundaryTriangles, patchOfTriangle, vertexIds);
  return Status::success();
}

Status refineTets(TetMesh& mesh, std::vector<unsigned char>& masks, Triangles& boundaryTriangles,
  std::vector<int>& patchOfTriangle, const std::vector<int>& tets, Points* parameter,
  std::vector<int>* vertexIds, int* newVertices, std::vector<VertexParents>* parents)
{
  const Status valid = validateInput(mesh, masks, boundaryTriangles, patchOfTriangle, vertexIds);
  if (!valid)
    return valid;
  if (parameter && parameter->rows() != mesh.points.rows())
    return Status::failure("the parameter positions do not match the mesh vertices");
  std::vector<Edge> edges;
  for (int t : tets)
  {
    if (t < 0 || t >= mesh.tets.rows())
      return Status::failure("tet " + std::to_string(t) + " to refine is out of range");
    for (const auto& e : edgeOf)
      edges.push_back(sortedEdge(mesh.tets(t, e[0]), mesh.tets(t, e[1])));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

  Splitter s;
  load(s, mesh, masks, boundaryTriangles, patchOfTriangle);
  if (parameter)
  {
    s.image.resize(size_t(parameter->rows()));
    for (Eigen::Index i = 0; i < parameter->rows(); ++i)
      s.image[size_t(i)] = parameter->row(i).transpose();
  }
  s.buildIncidence();
  for (const Edge& e : edges)
  {
    const int a = e[0], b = e[1];
    const std::vector<int> around = s.cellsWith(s.tets, s.tetsOf, a, { b });
    const std::vector<int> sides = s.cellsWith(s.triangles, s.trianglesOf, a, { b });
    if (around.empty() || !(sides.empty() || sides.size() == 2))
      return Status::failure("an edge to refine is not a manifold edge of the mesh");
    unsigned char mask = 0;
    for (int f : sides)
      mask |= (unsigned char)(1u << s.labels[size_t(f)]);
    const int x = s.addVertex({ a, b }, mask);
    s.splitTets(around, x, { a, b });
    s.splitTriangles(sides, x, { a, b });
  }
  // A midpoint on a border line or a patch can make new elements of kinds (c) to (e).
  FlatElementReport report;
  const Status ok = splitPasses(s, {}, report);
  if (!ok)
    return ok;
  if (newVertices)
    *newVertices = int(s.points.size()) - int(mesh.points.rows());
  if (parents)
    *parents = s.parents;
  store(s, mesh, masks, boundaryTriangles, patchOfTriangle, vertexIds);
  if (parameter)
  {
    parameter->resize(mesh.points.rows(), 3);
    for (size_t i = 0; i < s.image.size(); ++i)
      parameter->row(Eigen::Index(i)) = s.image[i].transpose();
  }
  return Status::success();
}

Eigen::MatrixXd interpolateAtNewVertices(
  const Eigen::MatrixXd& values, const std::vector<VertexParents>& parents)
{
  Eigen::MatrixXd result(values.rows() + Eigen::Index(parents.size()), values.cols());
  result.topRows(values.rows()) = values;
  for (size_t k = 0; k < parents.size(); ++k)
  {
    const Eigen::Index i = values.rows() + Eigen::Index(k);
    int count = 0;
    result.row(i).setZero();
    for (int p : parents[k])
      if (p >= 0)
      {
        result.row(i) += result.row(p);
        ++count;
      }
    result.row(i) /= double(count);
  }
  return result;
}
}
