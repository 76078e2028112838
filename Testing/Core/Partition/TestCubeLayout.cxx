// The cube-layout check on hand-made labellings of a box, its building blocks (mesh
// adjacency, validity-keeping descent, sweep layout), and the automatic partition on boxes
// and spheres. The real meshes are in TestPartitionRealMeshes.cxx.
#include "BoundaryPartition.h"
#include "CubeLayout.h"
#include "PartitionDescent.h"
#include "PartitionMesh.h"
#include "PartitionSweep.h"
#include "TestMeshes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace
{
using ht::SurfaceMesh;

constexpr int GridSize = 8;
constexpr double Cell = 1.0 / GridSize;

// The unit cube surface, each face a GridSize x GridSize grid of squares, outward
// oriented. On the face normal to axis k, with face coordinates (a, b) = (axis k+1,
// axis k+2), each square is split along its diagonal where a and b both increase; the
// labellings below that work at the level of single triangles rely on it.
SurfaceMesh unitCube()
{
  std::map<std::array<int, 3>, int> index;
  std::vector<Eigen::RowVector3d> points;
  std::vector<std::array<int, 3>> triangles;
  auto vertex = [&](std::array<int, 3> grid) {
    const auto [it, added] = index.emplace(grid, int(points.size()));
    if (added)
      points.emplace_back(grid[0] * Cell, grid[1] * Cell, grid[2] * Cell);
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side <= GridSize; side += GridSize)
      for (int i = 0; i < GridSize; ++i)
        for (int j = 0; j < GridSize; ++j)
        {
          std::array<int, 4> square;
          const int di[4] = { 0, 1, 1, 0 }, dj[4] = { 0, 0, 1, 1 };
          for (int c = 0; c < 4; ++c)
          {
            std::array<int, 3> grid;
            grid[axis] = side;
            grid[(axis + 1) % 3] = i + di[c];
            grid[(axis + 2) % 3] = j + dj[c];
            square[c] = vertex(grid);
          }
          // Counter-clockwise in (a, b) faces +axis.
          if (side > 0)
          {
            triangles.push_back({ square[0], square[1], square[2] });
            triangles.push_back({ square[0], square[2], square[3] });
          }
          else
          {
            triangles.push_back({ square[0], square[2], square[1] });
            triangles.push_back({ square[0], square[3], square[2] });
          }
        }
  SurfaceMesh mesh;
  mesh.points.resize(Eigen::Index(points.size()), 3);
  for (size_t v = 0; v < points.size(); ++v)
    mesh.points.row(Eigen::Index(v)) = points[v];
  mesh.triangles.resize(Eigen::Index(triangles.size()), 3);
  for (size_t t = 0; t < triangles.size(); ++t)
    mesh.triangles.row(Eigen::Index(t)) << triangles[t][0], triangles[t][1], triangles[t][2];
  return mesh;
}

Eigen::RowVector3d centroid(const SurfaceMesh& surface, int t)
{
  return (surface.points.row(surface.triangles(t, 0)) + surface.points.row(surface.triangles(t, 1)) +
           surface.points.row(surface.triangles(t, 2))) /
    3.0;
}

// The cube face a triangle lies on, as the patch whose direction is its outward normal
// for the identity frame (front +x, back -x, left +y, right -y, top +z, bottom -z).
int faceOf(const SurfaceMesh& surface, int t)
{
  const Eigen::RowVector3d a = surface.points.row(surface.triangles(t, 0));
  const Eigen::RowVector3d n = (surface.points.row(surface.triangles(t, 1)) - a)
                                 .cross(surface.points.row(surface.triangles(t, 2)) - a);
  int axis = 0;
  n.cwiseAbs().maxCoeff(&axis);
  return 2 * axis + (n[axis] > 0 ? 0 : 1);
}

// The natural labelling, then relabel(face, centroid) where it returns a patch (>= 0).
std::vector<int> labelCube(const SurfaceMesh& surface,
  const std::function<int(int, const Eigen::RowVector3d&)>& relabel = {})
{
  std::vector<int> labels(size_t(surface.triangles.rows()));
  for (int t = 0; t < int(labels.size()); ++t)
  {
    labels[t] = faceOf(surface, t);
    if (relabel)
      if (const int patch = relabel(labels[t], centroid(surface, t)); patch >= 0)
        labels[t] = patch;
  }
  return labels;
}

bool mentions(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

TEST(CubeLayout, NaturalLabellingIsValid)
{
  const SurfaceMesh cube = unitCube();
  const ht::CubeLayoutReport report = ht::checkCubeLayout(cube, labelCube(cube));
  EXPECT_TRUE(report.valid) << report.failedRule;
  EXPECT_TRUE(report.failedRule.empty());
  EXPECT_EQ(report.corners, 8);
  EXPECT_EQ(report.oppositeContactVertices, 0);
  EXPECT_EQ(report.borderEdges, 12 * GridSize);
  for (int p = 0; p < ht::PatchCount; ++p)
  {
    EXPECT_EQ(report.triangleCount[p], 2 * GridSize * GridSize);
    EXPECT_NEAR(report.area[p], 1.0, 1e-12);
    EXPECT_EQ(report.components[p], 1);
    EXPECT_EQ(report.boundaryLoops[p], 1);
  }
}

TEST(CubeLayout, UnreferencedPointsAreIgnored)
{
  SurfaceMesh cube = unitCube();
  const std::vector<int> labels = labelCube(cube);
  const Eigen::Index surfacePoints = cube.points.rows();
  cube.points.conservativeResize(surfacePoints + 2, 3);
  cube.points.bottomRows(2) << 0.5, 0.5, 0.5, 0.25, 0.5, 0.5;
  const ht::CubeLayoutReport report = ht::checkCubeLayout(cube, labels);
  EXPECT_TRUE(report.valid) << report.failedRule;

  const std::vector<unsigned char> masks = ht::patchVertexMasks(cube, labels);
  ASSERT_EQ(masks.size(), size_t(cube.points.rows()));
  EXPECT_EQ(masks[surfacePoints], 0);
  int threePatchVertices = 0;
  for (Eigen::Index v = 0; v < surfacePoints; ++v)
  {
    const Eigen::RowVector3d x = cube.points.row(v);
    const int onFaces = int((x.array() == 0 || x.array() == 1).count());
    EXPECT_EQ(__builtin_popcount(masks[v]), onFaces) << "vertex " << v;
    threePatchVertices += onFaces == 3;
  }
  EXPECT_EQ(threePatchVertices, 8);
}

TEST(CubeLayout, IslandIsNotConnected)
{
  const SurfaceMesh cube = unitCube();
  const auto labels = labelCube(cube, [](int face, const Eigen::RowVector3d& c) {
    // Two by two squares in the middle of the front face.
    const bool middleOfFront =
      face == ht::Front && std::abs(c.y() - 0.5) < Cell && std::abs(c.z() - 0.5) < Cell;
    return middleOfFront ? int(ht::Back) : -1;
  });
  const ht::CubeLayoutReport report = ht::checkCubeLayout(cube, labels);
  EXPECT_FALSE(report.valid);
  EXPECT_EQ(report.components[ht::Back], 2);
  EXPECT_TRUE(mentions(report.failedRule, "'back' is not one connected region (2 components)"))
    << report.failedRule;
}

TEST(CubeLayout, OppositePatchesMustNotTouch)
{
  // A strip of the top face along the left edge joins front to back.
  const SurfaceMesh cube = unitCube();
  const auto labels = labelCube(cube, [](int face, const Eigen::RowVector3d& c) {
    return face == ht::Top && c.y() > 1 - Cell ? int(ht::Front) : -1;
  });
  const ht::CubeLayoutReport report = ht::checkCubeLayout(cube, labels);
  EXPECT_FALSE(report.valid);
  EXPECT_EQ(report.oppositeContactVertices, 2);
  EXPECT_TRUE(mentions(report.failedRule, "opposite patches 'front' and 'back' touch"))
    << report.failedRule;
}

TEST(CubeLayout, FourPatchesMustNotMeet)
{
  // Back takes the squares of the top face along its left edge up to the front-left-top
  // corner, where it takes only the triangle on the left edge: the corner then meets
  // front, back, left and top.
  const SurfaceMesh cube = unitCube();
  const auto labels = labelCube(cube, [](int face, const Eigen::RowVector3d& c) {
    const bool alongLeftEdge = face == ht::Top && c.y() > 1 - Cell;
    const bool onLeftEdge = 1 - c.y() < Cell / 2;
    return alongLeftEdge && (c.x() < 1 - Cell || onLeftEdge) ? int(ht::Back) : -1;
  });
  const ht::CubeLayoutReport report = ht::checkCubeLayout(cube, labels);
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report.failedRule, "meets 4 patches (front, back, left, top)"))
    << report.failedRule;
}

TEST(CubeLayout, AnnulusIsNotADisk)
{
  // Left takes the whole top face and gives the middle of its own face to top: left
  // becomes an annulus around top.
  const SurfaceMesh cube = unitCube();
  const auto labels = labelCube(cube, [](int face, const Eigen::RowVector3d& c) {
    if (face == ht::Top)
      return int(ht::Left);
    const bool middleOfLeft =
      face == ht::Left && std::abs(c.x() - 0.5) < 0.25 && std::abs(c.z() - 0.5) < 0.25;
    return middleOfLeft ? int(ht::Top) : -1;
  });
  const ht::CubeLayoutReport report = ht::checkCubeLayout(cube, labels);
  EXPECT_FALSE(report.valid);
  EXPECT_EQ(report.components[ht::Left], 1);
  EXPECT_EQ(report.boundaryLoops[ht::Left], 2);
  EXPECT_TRUE(mentions(report.failedRule,
    "'left' is not a topological disk (Euler characteristic 0, 2 boundary loops)"))
    << report.failedRule;
}

TEST(CubeLayout, MissingPatch)
{
  const SurfaceMesh cube = unitCube();
  const auto labels = labelCube(cube, [](int face, const Eigen::RowVector3d&) {
    return face == ht::Top ? int(ht::Front) : -1;
  });
  const ht::CubeLayoutReport report = ht::checkCubeLayout(cube, labels);
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report.failedRule, "patch 'top' is missing")) << report.failedRule;
}

TEST(CubeLayout, MalformedInput)
{
  SurfaceMesh cube = unitCube();
  std::vector<int> labels = labelCube(cube);

  std::vector<int> shorter(labels.begin(), labels.end() - 1);
  EXPECT_TRUE(mentions(ht::checkCubeLayout(cube, shorter).failedRule, "one label per triangle"));

  std::vector<int> outOfRange = labels;
  outOfRange[5] = 6;
  EXPECT_TRUE(mentions(ht::checkCubeLayout(cube, outOfRange).failedRule,
    "triangle 5 has label 6, expected 0..5"));

  std::swap(cube.triangles(0, 1), cube.triangles(0, 2));
  EXPECT_TRUE(mentions(ht::checkCubeLayout(cube, labels).failedRule, "consistently oriented"));

  SurfaceMesh open = unitCube();
  open.triangles.conservativeResize(open.triangles.rows() - 1, 3);
  labels.pop_back();
  EXPECT_TRUE(mentions(ht::checkCubeLayout(open, labels).failedRule, "closed edge-manifold"));
}

TEST(CubeLayoutPartition, CubeGivesNaturalLabelling)
{
  const SurfaceMesh cube = unitCube();
  const ht::PartitionResult result =
    ht::partitionByDominantNormal(cube, Eigen::Matrix3d::Identity());
  EXPECT_TRUE(result.layout.valid) << result.layout.failedRule;
  EXPECT_EQ(result.patchOfTriangle, labelCube(cube));
  EXPECT_EQ(result.cleanupPasses, 1);
  EXPECT_EQ(result.method, "dominant normal");
  EXPECT_NEAR(result.fidelity, 0.0, 1e-12);
}

TEST(CubeLayoutPartition, IsotropicShapeGetsIdentityFrame)
{
  EXPECT_TRUE(ht::principalAxesFrame(unitCube()).isIdentity(1e-12));
  EXPECT_TRUE(ht::principalAxesFrame(ht::testing::icosphere(2)).isIdentity(1e-12));
}

TEST(CubeLayoutPartition, FrameFollowsWorldAxesNotSizes)
{
  // The longest side along x, the shortest along y: still the identity, because axes are
  // matched to world axes, not ordered by their extent.
  const SurfaceMesh box = ht::testing::boxSurface(3, 1, 2, 4);
  EXPECT_TRUE(ht::principalAxesFrame(box).isIdentity(1e-9)) << ht::principalAxesFrame(box);
}

TEST(CubeLayoutPartition, RotatedBoxRecoversAxes)
{
  SurfaceMesh box = ht::testing::boxSurface(1, 2, 3, 6);
  const Eigen::Matrix3d rotation =
    Eigen::Quaterniond(0.3, -0.7, 0.2, 0.55).normalized().toRotationMatrix();
  const Eigen::RowVector3d shift(4, -2, 7);
  const std::vector<int> faceLabels = labelCube(box); // faces of the unrotated box
  box.points = (box.points * rotation.transpose()).rowwise() + shift;

  const Eigen::Matrix3d frame = ht::principalAxesFrame(box);
  EXPECT_TRUE((frame * frame.transpose()).isIdentity(1e-9));
  EXPECT_NEAR(frame.determinant(), 1.0, 1e-9);
  // Each row is (up to sign) one rotated box axis, and the rows keep the best-matching
  // world axis in front: row k has a positive k-th coordinate.
  const Eigen::Matrix3d dots = (frame * rotation).cwiseAbs();
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(dots.row(k).maxCoeff(), 1.0, 1e-9) << frame;
    EXPECT_GT(frame(k, k), 0);
  }

  const ht::PartitionResult result = ht::partitionByDominantNormal(box, frame);
  EXPECT_TRUE(result.layout.valid) << result.layout.failedRule;
  // Each face of the box is one whole patch.
  std::array<int, ht::PatchCount> patchOfFace;
  patchOfFace.fill(-1);
  for (size_t t = 0; t < faceLabels.size(); ++t)
  {
    int& patch = patchOfFace[faceLabels[t]];
    if (patch < 0)
      patch = result.patchOfTriangle[t];
    EXPECT_EQ(result.patchOfTriangle[t], patch) << "triangle " << t;
  }
}

TEST(CubeLayoutPartition, MalformedInputIsReported)
{
  const SurfaceMesh cube = unitCube();
  Eigen::Matrix3d skewed = Eigen::Matrix3d::Identity();
  skewed(0, 1) = 0.5;
  EXPECT_TRUE(mentions(ht::partitionByDominantNormal(cube, skewed).layout.failedRule, "frame"));
  EXPECT_TRUE(mentions(
    ht::partitionByDominantNormal(cube, -Eigen::Matrix3d::Identity()).layout.failedRule,
    "right-handed"));
  SurfaceMesh broken = cube;
  broken.triangles(3, 1) = int(broken.points.rows());
  EXPECT_TRUE(mentions(
    ht::partitionByDominantNormal(broken, Eigen::Matrix3d::Identity()).layout.failedRule,
    "triangle 3 refers to vertex"));
}

TEST(CubeLayoutPartition, LockedLabelsAreValidated)
{
  const SurfaceMesh cube = unitCube();
  ht::PartitionOptions options;
  options.lockedLabels.assign(5, -1);
  EXPECT_TRUE(mentions(ht::partitionByDominantNormal(cube, Eigen::Matrix3d::Identity(), options)
                         .layout.failedRule,
    "one locked label per triangle"));
  options.lockedLabels.assign(size_t(cube.triangles.rows()), -1);
  options.lockedLabels[7] = 6;
  EXPECT_TRUE(mentions(ht::partitionByDominantNormal(cube, Eigen::Matrix3d::Identity(), options)
                         .layout.failedRule,
    "triangle 7 is locked to label 6"));
}

// The rules a report marks as broken, by name.
std::vector<std::string> brokenRules(const ht::CubeLayoutReport& report)
{
  std::vector<std::string> names;
  for (int rule = 0; rule < ht::CubeLayoutRuleCount; ++rule)
    if (!report.rulePassed[size_t(rule)])
      names.push_back(ht::cubeLayoutRuleName(rule));
  return names;
}

TEST(CubeLayout, RuleFlagsMarkEveryBrokenRule)
{
  using Names = std::vector<std::string>;
  const SurfaceMesh cube = unitCube();
  EXPECT_EQ(brokenRules(ht::checkCubeLayout(cube, labelCube(cube))), Names{});

  // Top relabelled front: top is missing, front reaches back across the top, so no edge
  // between top and the others and no corner with top.
  const ht::CubeLayoutReport missing = ht::checkCubeLayout(cube,
    labelCube(cube, [](int face, const Eigen::RowVector3d&) {
      return face == ht::Top ? int(ht::Front) : -1;
    }));
  EXPECT_EQ(brokenRules(missing),
    (Names{ "six_patches", "opposites_apart", "four_neighbours", "eight_corners" }));
  EXPECT_TRUE(mentions(missing.failedRule, "patch 'top' is missing"));

  // The annulus: left takes the top face and gives the middle of its face to top.
  const ht::CubeLayoutReport annulus = ht::checkCubeLayout(cube,
    labelCube(cube, [](int face, const Eigen::RowVector3d& c) {
      if (face == ht::Top)
        return int(ht::Left);
      const bool middleOfLeft =
        face == ht::Left && std::abs(c.x() - 0.5) < 0.25 && std::abs(c.z() - 0.5) < 0.25;
      return middleOfLeft ? int(ht::Top) : -1;
    }));
  EXPECT_EQ(brokenRules(annulus),
    (Names{ "disks", "opposites_apart", "four_neighbours", "eight_corners" }));

  // Rule 1 fails: the later rules are not evaluated and read as broken; rule 2 fails:
  // rule 1 holds.
  std::vector<int> outOfRange = labelCube(cube);
  outOfRange[0] = 7;
  EXPECT_EQ(brokenRules(ht::checkCubeLayout(cube, outOfRange)).size(), size_t(ht::CubeLayoutRuleCount));
  SurfaceMesh flipped = cube;
  std::swap(flipped.triangles(0, 1), flipped.triangles(0, 2));
  const ht::CubeLayoutReport notOriented = ht::checkCubeLayout(flipped, labelCube(cube));
  EXPECT_TRUE(notOriented.rulePassed[ht::RuleLabels]);
  EXPECT_FALSE(notOriented.rulePassed[ht::RuleClosedManifold]);
}

TEST(CubeLayoutPartition, RotationFromAnglesIsParaViewsTransform)
{
  // Measured in pvpython: Transform(Rotate = [30, 40, 50]) moves the point (1, 2, 3) to
  // (1.0391379594802856, 2.6453585624694824, 2.4335713386535645).
  const Eigen::Matrix3d rotation = ht::rotationFromAngles(Eigen::Vector3d(30, 40, 50));
  const Eigen::Vector3d moved = rotation * Eigen::Vector3d(1, 2, 3);
  EXPECT_NEAR(moved.x(), 1.0391379594802856, 1e-6);
  EXPECT_NEAR(moved.y(), 2.6453585624694824, 1e-6);
  EXPECT_NEAR(moved.z(), 2.4335713386535645, 1e-6);
  EXPECT_TRUE((rotation * rotation.transpose()).isIdentity(1e-12));
  EXPECT_NEAR(rotation.determinant(), 1.0, 1e-12);
}

TEST(CubeLayoutPartition, ExplicitFrameOfARotatedBoxGivesItsOwnLabels)
{
  // A box rotated by angles (as ParaView's Transform does) and partitioned in the frame of
  // the same angles gets the labels the unrotated box gets in the world frame.
  SurfaceMesh box = ht::testing::boxSurface(3, 1, 2, 4);
  const std::vector<int> unrotated = labelCube(box);
  const Eigen::Matrix3d rotation = ht::rotationFromAngles(Eigen::Vector3d(100, -35, 60));
  box.points = box.points * rotation.transpose();
  const ht::PartitionResult result =
    ht::partitionByDominantNormal(box, ht::frameFromRotation(rotation));
  ASSERT_TRUE(result.layout.valid) << result.layout.failedRule;
  EXPECT_EQ(result.patchOfTriangle, unrotated);
  EXPECT_NEAR(result.fidelity, 0.0, 1e-9);
  // The world frame labels the rotated box otherwise.
  const ht::PartitionResult world = ht::partitionByDominantNormal(box, Eigen::Matrix3d::Identity());
  EXPECT_NE(world.patchOfTriangle, unrotated);
}

TEST(CubeLayout, CheckWithKnownTwinsAgrees)
{
  const SurfaceMesh cube = unitCube();
  ht::PartitionMesh mesh;
  ASSERT_TRUE(ht::buildPartitionMesh(cube, mesh));
  const std::vector<std::vector<int>> labellings = {
    labelCube(cube),
    labelCube(cube,
      [](int face, const Eigen::RowVector3d& c) {
        return face == ht::Top && c.y() > 1 - Cell ? int(ht::Front) : -1;
      }),
    labelCube(cube,
      [](int face, const Eigen::RowVector3d&) { return face == ht::Top ? int(ht::Front) : -1; }),
  };
  for (const std::vector<int>& labels : labellings)
  {
    const ht::CubeLayoutReport sorted = ht::checkCubeLayout(cube, labels);
    const ht::CubeLayoutReport paired = ht::checkCubeLayout(cube, mesh.twin, labels);
    EXPECT_EQ(sorted.valid, paired.valid);
    EXPECT_EQ(sorted.failedRule, paired.failedRule);
    EXPECT_EQ(sorted.corners, paired.corners);
    EXPECT_EQ(sorted.borderEdges, paired.borderEdges);
  }
}

TEST(PartitionMesh, AdjacencyOfTheCube)
{
  const SurfaceMesh cube = unitCube();
  ht::PartitionMesh mesh;
  ASSERT_TRUE(ht::buildPartitionMesh(cube, mesh));
  EXPECT_NEAR(mesh.totalArea, 6.0, 1e-12);
  for (int h = 0; h < 3 * mesh.triangleCount; ++h)
  {
    ASSERT_GE(mesh.twin[h], 0);
    EXPECT_EQ(mesh.twin[mesh.twin[h]], h);
    EXPECT_EQ(mesh.start(mesh.twin[h]), mesh.end(h));
    EXPECT_EQ(mesh.end(mesh.twin[h]), mesh.start(h));
  }
  for (int v = 0; v < mesh.vertexCount; ++v)
    for (int k = mesh.vertexStart[v]; k < mesh.vertexStart[v + 1]; ++k)
      EXPECT_EQ(mesh.start(mesh.vertexHalfEdges[k]), v);
}

TEST(PartitionMesh, RejectsOpenOrPinchedSurfaces)
{
  ht::PartitionMesh mesh;
  SurfaceMesh open = unitCube();
  open.triangles.conservativeResize(open.triangles.rows() - 1, 3);
  EXPECT_TRUE(mentions(ht::buildPartitionMesh(open, mesh).message, "closed edge-manifold"));

  // Two cubes sharing one corner: closed and edge-manifold, but not a manifold there.
  const SurfaceMesh a = unitCube();
  SurfaceMesh pinched;
  pinched.points.resize(2 * a.points.rows(), 3);
  pinched.points << a.points, (a.points.array() + 1.0).matrix();
  pinched.triangles.resize(2 * a.triangles.rows(), 3);
  pinched.triangles << a.triangles, (a.triangles.array() + int(a.points.rows())).matrix();
  int shared = -1, other = -1;
  for (Eigen::Index v = 0; v < a.points.rows(); ++v)
  {
    if (a.points.row(v).isApprox(Eigen::RowVector3d(1, 1, 1)))
      shared = int(v);
    if (a.points.row(v).isZero())
      other = int(v + a.points.rows());
  }
  ASSERT_GE(shared, 0);
  ASSERT_GE(other, 0);
  for (Eigen::Index t = a.triangles.rows(); t < pinched.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c)
      if (pinched.triangles(t, c) == other)
        pinched.triangles(t, c) = shared;
  EXPECT_TRUE(mentions(ht::buildPartitionMesh(pinched, mesh).message,
    "not a manifold at vertex " + std::to_string(shared)));
}

// Costs under which every front triangle would rather be left (their front and left costs
// swapped): the descent must move
// triangles, lower the energy, and stop at a valid layout that still has a front patch.
TEST(PartitionDescent, KeepsTheLayoutValidWhileLoweringTheEnergy)
{
  const SurfaceMesh cube = unitCube();
  ht::PartitionMesh mesh;
  ASSERT_TRUE(ht::buildPartitionMesh(cube, mesh));
  const std::vector<int> natural = labelCube(cube);
  for (const double smoothness : { 0.0, 0.25, 0.5 })
  {
    ht::PartitionCosts costs =
      ht::partitionCosts(mesh, Eigen::Matrix3d::Identity(), smoothness, {});
    for (int t = 0; t < mesh.triangleCount; ++t)
      if (natural[t] == ht::Front)
        std::swap(costs.labelCost[size_t(ht::PatchCount) * t + ht::Left],
          costs.labelCost[size_t(ht::PatchCount) * t + ht::Front]);
    std::vector<int> labels = natural;
    const double before = ht::labellingEnergy(mesh, costs, labels);
    const int moves = ht::descendValidLayout(mesh, costs, labels, 1000000);
    const double after = ht::labellingEnergy(mesh, costs, labels);
    EXPECT_GT(moves, 0) << "smoothness " << smoothness;
    EXPECT_LT(after, before) << "smoothness " << smoothness;
    const ht::CubeLayoutReport report = ht::checkCubeLayout(cube, labels);
    EXPECT_TRUE(report.valid) << "smoothness " << smoothness << ": " << report.failedRule;
    EXPECT_LT(report.triangleCount[ht::Front], 2 * GridSize * GridSize);
    EXPECT_GT(report.triangleCount[ht::Front], 0);
  }
}

TEST(PartitionDescent, LockedTrianglesStay)
{
  const SurfaceMesh cube = unitCube();
  ht::PartitionMesh mesh;
  ASSERT_TRUE(ht::buildPartitionMesh(cube, mesh));
  const std::vector<int> natural = labelCube(cube);
  ht::PartitionCosts costs = ht::partitionCosts(mesh, Eigen::Matrix3d::Identity(), 0.5, natural);
  for (int t = 0; t < mesh.triangleCount; ++t)
    if (natural[t] == ht::Front)
      std::swap(costs.labelCost[size_t(ht::PatchCount) * t + ht::Left],
        costs.labelCost[size_t(ht::PatchCount) * t + ht::Front]);
  std::vector<int> labels = natural;
  EXPECT_EQ(ht::descendValidLayout(mesh, costs, labels, 1000000), 0);
  EXPECT_EQ(labels, natural);
}

TEST(PartitionSweep, CubeAlongEachAxis)
{
  const SurfaceMesh cube = unitCube();
  ht::PartitionMesh mesh;
  ASSERT_TRUE(ht::buildPartitionMesh(cube, mesh));
  const ht::PartitionCosts costs = ht::partitionCosts(mesh, Eigen::Matrix3d::Identity(), 0.5, {});
  for (int axis = 0; axis < 3; ++axis)
  {
    std::vector<int> labels;
    const ht::Status built =
      ht::sweepLayout(mesh, costs, Eigen::Matrix3d::Identity(), labelCube(cube), axis, labels);
    ASSERT_TRUE(built) << built.message;
    const ht::CubeLayoutReport report = ht::checkCubeLayout(cube, labels);
    EXPECT_TRUE(report.valid) << "axis " << axis << ": " << report.failedRule;
    // The caps follow the guide: the faces of the sweep axis keep their labels.
    int capAgreement = 0, capTriangles = 0;
    const std::vector<int> natural = labelCube(cube);
    for (size_t t = 0; t < labels.size(); ++t)
      if (natural[t] / 2 == axis)
      {
        ++capTriangles;
        capAgreement += labels[t] == natural[t];
      }
    EXPECT_GT(capAgreement, capTriangles / 2) << "axis " << axis;
  }
}

// A guide that is far from a cube layout (front/back touching, a missing patch) still
// gives a valid sweep layout.
TEST(PartitionSweep, ValidFromAnInvalidGuide)
{
  const SurfaceMesh sphere = ht::testing::icosphere(3);
  ht::PartitionMesh mesh;
  ASSERT_TRUE(ht::buildPartitionMesh(sphere, mesh));
  const ht::PartitionCosts costs = ht::partitionCosts(mesh, Eigen::Matrix3d::Identity(), 0.5, {});
  std::vector<int> guide(size_t(mesh.triangleCount));
  for (int t = 0; t < mesh.triangleCount; ++t)
    guide[t] = mesh.normal(t, 2) > 0.3 ? ht::Top : mesh.normal(t, 0) > 0 ? ht::Front : ht::Back;
  for (int axis = 0; axis < 3; ++axis)
  {
    std::vector<int> labels;
    const ht::Status built =
      ht::sweepLayout(mesh, costs, Eigen::Matrix3d::Identity(), guide, axis, labels);
    ASSERT_TRUE(built) << built.message;
    const ht::CubeLayoutReport report = ht::checkCubeLayout(sphere, labels);
    EXPECT_TRUE(report.valid) << "axis " << axis << ": " << report.failedRule;
  }
}

TEST(CubeLayoutPartition, SpheresGiveValidLayouts)
{
  for (int subdivisions = 2; subdivisions <= 4; ++subdivisions)
  {
    const SurfaceMesh sphere = ht::testing::icosphere(subdivisions);
    const ht::PartitionResult result =
      ht::partitionByDominantNormal(sphere, Eigen::Matrix3d::Identity());
    EXPECT_TRUE(result.layout.valid) << subdivisions << ": " << result.layout.failedRule;
    // The best layout of a sphere is the projected cube, of fidelity 1 - 0.8 or so.
    EXPECT_LT(result.fidelity, 0.3) << subdivisions;
  }
}

TEST(CubeLayoutPartition, LockedStripIsKept)
{
  // The row of top squares along the front edge must be front.
  const SurfaceMesh cube = unitCube();
  const std::vector<int> natural = labelCube(cube);
  std::vector<int> locked(natural.size(), -1);
  int lockedCount = 0;
  for (int t = 0; t < int(natural.size()); ++t)
    if (natural[t] == ht::Top && centroid(cube, t).x() > 1 - Cell)
    {
      locked[t] = ht::Front;
      ++lockedCount;
    }
  ASSERT_EQ(lockedCount, 2 * GridSize);
  ht::PartitionOptions options;
  options.lockedLabels = locked;
  const ht::PartitionResult result =
    ht::partitionByDominantNormal(cube, Eigen::Matrix3d::Identity(), options);
  EXPECT_TRUE(result.layout.valid) << result.layout.failedRule;
  for (size_t t = 0; t < locked.size(); ++t)
    if (locked[t] >= 0)
      EXPECT_EQ(result.patchOfTriangle[t], locked[t]) << "triangle " << t;
  EXPECT_GT(result.fidelity, 0);
}

TEST(CubeLayoutPartition, ImpossibleLocksAreReported)
{
  const SurfaceMesh cube = unitCube();
  ht::PartitionOptions options;
  options.lockedLabels.assign(size_t(cube.triangles.rows()), int(ht::Front));
  const ht::PartitionResult result =
    ht::partitionByDominantNormal(cube, Eigen::Matrix3d::Identity(), options);
  EXPECT_FALSE(result.layout.valid);
  EXPECT_TRUE(mentions(result.layout.failedRule, "patch 'back' is missing"))
    << result.layout.failedRule;
  EXPECT_EQ(result.patchOfTriangle, options.lockedLabels);
}

TEST(CubeLayoutPartition, TooCoarseSurfaceIsReported)
{
  // A tetrahedron has four triangles for six patches.
  SurfaceMesh tetrahedron;
  tetrahedron.points.resize(4, 3);
  tetrahedron.points << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  tetrahedron.triangles.resize(4, 3);
  tetrahedron.triangles << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  const ht::PartitionResult result =
    ht::partitionByDominantNormal(tetrahedron, Eigen::Matrix3d::Identity());
  EXPECT_FALSE(result.layout.valid);
  EXPECT_EQ(result.patchOfTriangle.size(), 4u);
  EXPECT_TRUE(mentions(result.layout.failedRule, "is missing")) << result.layout.failedRule;
  EXPECT_TRUE(mentions(result.layout.failedRule, "too few triangles")) << result.layout.failedRule;
}

TEST(CubeLayoutPartition, FrameFromRotationFollowsTheShape)
{
  const SurfaceMesh box = ht::testing::boxSurface(1, 2, 3, 6);
  const ht::PartitionResult reference =
    ht::partitionByDominantNormal(box, Eigen::Matrix3d::Identity());
  ASSERT_TRUE(reference.layout.valid) << reference.layout.failedRule;
  const Eigen::Matrix3d rotation =
    Eigen::Quaterniond(0.3, -0.7, 0.2, 0.55).normalized().toRotationMatrix();
  SurfaceMesh rotated = box;
  rotated.points = box.points * rotation.transpose();
  const Eigen::Matrix3d frame = ht::frameFromRotation(rotation);
  EXPECT_TRUE((frame * frame.transpose()).isIdentity(1e-12));
  EXPECT_TRUE((frame * rotation).isIdentity(1e-12));
  const ht::PartitionResult result = ht::partitionByDominantNormal(rotated, frame);
  EXPECT_TRUE(result.layout.valid) << result.layout.failedRule;
  EXPECT_EQ(result.patchOfTriangle, reference.patchOfTriangle);
  EXPECT_NEAR(result.fidelity, 0.0, 1e-9);
}

TEST(CubeLayoutPartition, FidelityOfLabellings)
{
  const SurfaceMesh cube = unitCube();
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  EXPECT_NEAR(ht::partitionFidelity(cube, identity, labelCube(cube)), 0.0, 1e-12);
  // Every triangle labelled as its opposite face: n . d = -1 everywhere.
  std::vector<int> opposite = labelCube(cube);
  for (int& label : opposite)
    label = ht::oppositePatch(label);
  EXPECT_NEAR(ht::partitionFidelity(cube, identity, opposite), 2.0, 1e-12);
  // The top face labelled front: 1/6 of the area at n . d = 0.
  const auto topAsFront = labelCube(cube, [](int face, const Eigen::RowVector3d&) {
    return face == ht::Top ? int(ht::Front) : -1;
  });
  EXPECT_NEAR(ht::partitionFidelity(cube, identity, topAsFront), 1.0 / 6, 1e-12);
}

// A dumbbell: two balls (radii 0.5 and 0.45, centres at -0.9 and 0.9 on its axis) joined
// by a neck of radius 0.12, a surface of revolution made from an icosphere (each vertex
// moved to the profile point at its polar angle's share of the profile's arc length),
// turned by rotation.
SurfaceMesh dumbbell(const Eigen::Matrix3d& rotation)
{
  const auto radius = [](double x) { // smooth maximum of the balls' and the neck's radii
    const double a = std::sqrt(std::max(0.0, 0.25 - (x + 0.9) * (x + 0.9)));
    const double b = std::sqrt(std::max(0.0, 0.2025 - (x - 0.9) * (x - 0.9)));
    const double k = 0.04;
    double r = 0.12;
    for (const double s : { a, b })
    {
      const double h = std::clamp(0.5 + 0.5 * (s - r) / k, 0.0, 1.0);
      r = s * h + r * (1 - h) + k * h * (1 - h);
    }
    return (x <= -1.4 || x >= 1.35) ? 0.0 : r;
  };
  constexpr int Samples = 4000;
  std::vector<double> xs(Samples + 1), rs(Samples + 1), length(Samples + 1, 0.0);
  for (int i = 0; i <= Samples; ++i)
  {
    xs[size_t(i)] = -1.4 + 2.75 * i / Samples;
    rs[size_t(i)] = radius(xs[size_t(i)]);
    if (i > 0)
      length[size_t(i)] = length[size_t(i - 1)] +
        std::hypot(xs[size_t(i)] - xs[size_t(i - 1)], rs[size_t(i)] - rs[size_t(i - 1)]);
  }
  SurfaceMesh mesh = ht::testing::icosphere(4);
  for (Eigen::Index v = 0; v < mesh.points.rows(); ++v)
  {
    const Eigen::Vector3d p = mesh.points.row(v).transpose();
    const double polar = std::acos(std::clamp(-p.x(), -1.0, 1.0)); // 0 at the -x pole
    const double target = polar / M_PI * length.back();
    const size_t i = size_t(std::lower_bound(length.begin(), length.end(), target) - length.begin());
    const size_t j = std::max<size_t>(i, 1);
    const double t = (target - length[j - 1]) / std::max(length[j] - length[j - 1], 1e-300);
    const double x = xs[j - 1] + t * (xs[j] - xs[j - 1]), r = rs[j - 1] + t * (rs[j] - rs[j - 1]);
    const double around = std::hypot(p.y(), p.z());
    const Eigen::Vector3d q(x, around > 0 ? r * p.y() / around : 0.0, around > 0 ? r * p.z() / around : 0.0);
    mesh.points.row(v) = (rotation * q).transpose();
  }
  return mesh;
}

// The cube along a dumbbell: its two caps at the balls' far ends and four sides that run
// along the neck, for any turn of it, from the sweep along its axis and from the whole
// partition. The guide's label facing the neck makes a ring on the near side of each
// ball; a cap grown in the largest region of that label (the ring, its far side filled)
// took a whole ball and left the neck inside one patch, whose map the boundary embedding
// could not keep one to one (bench/make_unseen_shapes.py's dumbbell: 2,997 folded
// triangles).
TEST(CubeLayoutPartition, DumbbellGetsItsCapsAtTheEndsAndItsSidesAlongTheNeck)
{
  for (const Eigen::Matrix3d& rotation :
    { Eigen::Matrix3d(Eigen::Matrix3d::Identity()),
      Eigen::Matrix3d(Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.8, 0.5).normalized())),
      Eigen::Matrix3d(Eigen::AngleAxisd(2.4, Eigen::Vector3d(-0.6, 0.2, 0.7).normalized())) })
  {
    const SurfaceMesh surface = dumbbell(rotation);
    const Eigen::Vector3d axis = rotation.col(0);
    const Eigen::Matrix3d frame = ht::principalAxesFrame(surface);
    int along = 0;
    (frame * axis).cwiseAbs().maxCoeff(&along);
    ASSERT_NEAR(std::abs(frame.row(along).dot(axis)), 1.0, 1e-6) << frame;
    const auto expectAlongTheAxis = [&](const std::vector<int>& labels, const std::string& what) {
      std::array<double, ht::PatchCount> least, most;
      least.fill(1e300);
      most.fill(-1e300);
      for (Eigen::Index t = 0; t < surface.triangles.rows(); ++t)
      {
        const Eigen::Vector3d centroid = (surface.points.row(surface.triangles(t, 0)) +
          surface.points.row(surface.triangles(t, 1)) + surface.points.row(surface.triangles(t, 2)))
          .transpose() / 3;
        const size_t patch = size_t(labels[size_t(t)]);
        least[patch] = std::min(least[patch], centroid.dot(axis));
        most[patch] = std::max(most[patch], centroid.dot(axis));
      }
      for (int patch = 0; patch < ht::PatchCount; ++patch)
        if (patch / 2 == along) // a cap: beyond its ball's centre
          EXPECT_TRUE(least[size_t(patch)] > 0.9 || most[size_t(patch)] < -0.9)
            << what << ": " << ht::patchName(patch) << " spans " << least[size_t(patch)] << " .. "
            << most[size_t(patch)] << " along the axis";
        else // a side: from one ball over the neck to the other
          EXPECT_TRUE(least[size_t(patch)] < -0.9 && most[size_t(patch)] > 0.9)
            << what << ": " << ht::patchName(patch) << " spans " << least[size_t(patch)] << " .. "
            << most[size_t(patch)] << " along the axis";
    };

    ht::PartitionMesh mesh;
    ASSERT_TRUE(ht::buildPartitionMesh(surface, mesh));
    const ht::PartitionCosts costs = ht::partitionCosts(mesh, frame, 0.5, {});
    std::vector<int> guide(size_t(mesh.triangleCount)), labels;
    for (int t = 0; t < mesh.triangleCount; ++t)
    {
      const double* cost = &costs.labelCost[size_t(ht::PatchCount) * t];
      guide[size_t(t)] = int(std::min_element(cost, cost + ht::PatchCount) - cost);
    }
    const ht::Status built = ht::sweepLayout(mesh, costs, frame, guide, along, labels);
    ASSERT_TRUE(built) << built.message;
    ASSERT_TRUE(ht::checkCubeLayout(surface, labels).valid);
    expectAlongTheAxis(labels, "the sweep along the axis");

    const ht::PartitionResult result = ht::partitionByDominantNormal(surface, frame);
    ASSERT_TRUE(result.layout.valid) << result.layout.failedRule;
    expectAlongTheAxis(result.patchOfTriangle, "the partition");
  }
}
}
