// The automatic six-patch partition on every real mesh of the shared data folder: a valid
// cube layout with default options, unrotated, in random rotations (principal-axes frame)
// and in arbitrary frames; the sweep alone with a misleading guide; locked labels kept
// exactly. Each run prints fidelity, corners, border edges, the candidate kept and time.
#include "BoundaryPartition.h"
#include "CubeLayout.h"
#include "PartitionMesh.h"
#include "PartitionSweep.h"
#include "TestMeshes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <deque>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <tuple>

namespace
{
using ht::SurfaceMesh;

// Each mesh is read once for the whole program.
const SurfaceMesh* realMesh(const std::string& name)
{
  static std::map<std::string, SurfaceMesh> cache;
  auto found = cache.find(name);
  if (found == cache.end())
  {
    const std::string path = ht::testing::sharedMesh(name + ".obj");
    if (path.empty())
      return nullptr;
    found = cache.emplace(name, ht::testing::readObj(path)).first;
  }
  return found->second.triangles.rows() > 0 ? &found->second : nullptr;
}

std::string missingMessage(const std::string& name)
{
  return name + ".obj not found in HT_SHARED_DATA_DIR (" + HT_SHARED_DATA_DIR + ")";
}

// Upper bounds on the fidelity (area-weighted mean of 1 - n . d, with the triangles' own
// normals) of the default partition, a little above what it reaches, to catch regressions
// in quality. The layout follows normals diffused over 0.1 sqrt(area), which trades some
// fidelity for compact patches (armadillo 0.32 -> 0.41).
double fidelityBound(const std::string& name)
{
  static const std::map<std::string, double> bound = { { "bunny", 0.34 }, { "spot", 0.27 },
    { "mannequin", 0.18 }, { "fandisk", 0.18 }, { "max-planck", 0.235 }, { "armadillo", 0.44 } };
  return bound.at(name);
}

// How compact a layout is, independently of the resolution: the total border length over
// sqrt(surface area), and the largest isoperimetric quotient perimeter^2 / (4 pi area) of a
// patch (1 for a round disk; a patch with strips or tentacles has a long perimeter).
struct Compactness
{
  double borderLength = 0;
  double worstQuotient = 0;
};

Compactness compactness(const SurfaceMesh& surface, const std::vector<int>& labels)
{
  ht::PartitionMesh mesh;
  Compactness result;
  if (!ht::buildPartitionMesh(surface, mesh) || labels.size() != size_t(mesh.triangleCount))
    return { 1e300, 1e300 };
  std::array<double, ht::PatchCount> perimeter{}, area{};
  for (int t = 0; t < mesh.triangleCount; ++t)
  {
    area[labels[t]] += mesh.area[t];
    for (int i = 0; i < 3; ++i)
      if (labels[mesh.across(3 * t + i)] != labels[t])
        perimeter[labels[t]] += mesh.halfEdgeLength[3 * t + i];
  }
  for (int p = 0; p < ht::PatchCount; ++p)
  {
    result.borderLength += perimeter[p] / 2;
    result.worstQuotient = std::max(result.worstQuotient,
      area[p] > 0 ? perimeter[p] * perimeter[p] / (4 * double(EIGEN_PI) * area[p]) : 1e300);
  }
  result.borderLength /= std::sqrt(mesh.totalArea);
  return result;
}

// Bounds on both, a little above what the default partition reaches. They guard against
// the layout of before the diffused normals, where the armadillo's patches ran as strips
// along its limbs: border length 22.2 sqrt(area) and a patch of quotient 42 (now 9.0 and
// 6.2, 9.4 in one of the rotations); the other meshes were at 10.5 / 9.7 (bunny),
// 8.1 / 4.8 (spot), 7.2 / 8.9 (mannequin), 8.7 / 9.9 (fandisk), 8.4 / 10.2 (max-planck).
Compactness compactnessBound(const std::string& name)
{
  static const std::map<std::string, Compactness> bound = { { "bunny", { 7.5, 5 } },
    { "spot", { 7.5, 5 } }, { "mannequin", { 6, 3 } }, { "fandisk", { 9.5, 11 } },
    { "max-planck", { 6.5, 3 } }, { "armadillo", { 11, 12 } } };
  return bound.at(name);
}

void expectCompact(const std::string& name, const SurfaceMesh& surface,
  const ht::PartitionResult& result)
{
  const Compactness measured = compactness(surface, result.patchOfTriangle);
  const Compactness bound = compactnessBound(name);
  std::cout << name << ": border length " << measured.borderLength
            << " sqrt(area), worst patch quotient " << measured.worstQuotient << "\n";
  EXPECT_LT(measured.borderLength, bound.borderLength) << name;
  EXPECT_LT(measured.worstQuotient, bound.worstQuotient) << name;
}

struct Timed
{
  ht::PartitionResult result;
  double seconds = 0;
};

Timed partition(const SurfaceMesh& surface, const ht::PartitionOptions& options = {})
{
  const auto start = std::chrono::steady_clock::now();
  Timed timed;
  timed.result = ht::partitionByDominantNormal(surface, ht::principalAxesFrame(surface), options);
  timed.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return timed;
}

void print(const std::string& what, const SurfaceMesh& surface, const Timed& timed)
{
  const ht::CubeLayoutReport& layout = timed.result.layout;
  std::cout << what << ": " << surface.triangles.rows() << " triangles, "
            << (layout.valid ? "valid" : "INVALID: " + layout.failedRule) << "; fidelity "
            << timed.result.fidelity << ", corners " << layout.corners << ", border edges "
            << layout.borderEdges << ", " << timed.result.method << ", " << timed.seconds
            << " s\n";
}

// The result agrees with itself: one label per triangle, the report matches a fresh check,
// and the fidelity matches the labels.
void expectConsistent(const SurfaceMesh& surface, const ht::PartitionResult& result,
  const Eigen::Matrix3d& frame)
{
  ASSERT_EQ(result.patchOfTriangle.size(), size_t(surface.triangles.rows()));
  const ht::CubeLayoutReport check = ht::checkCubeLayout(surface, result.patchOfTriangle);
  EXPECT_EQ(check.valid, result.layout.valid) << check.failedRule;
  EXPECT_EQ(check.corners, result.layout.corners);
  EXPECT_NEAR(ht::partitionFidelity(surface, frame, result.patchOfTriangle), result.fidelity,
    1e-12);
}

Eigen::Matrix3d randomRotation(unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> gaussian;
  return Eigen::Quaterniond(gaussian(random), gaussian(random), gaussian(random),
    gaussian(random))
    .normalized()
    .toRotationMatrix();
}

std::string testName(const std::string& mesh)
{
  std::string name = mesh;
  for (char& c : name)
    if (c == '-')
      c = '_';
  return name;
}

const char* const MeshNames[] = { "bunny", "spot", "mannequin", "fandisk", "max-planck",
  "armadillo" };

class PartitionRealMesh : public ::testing::TestWithParam<const char*>
{
};

TEST_P(PartitionRealMesh, DefaultOptionsGiveValidLayout)
{
  const std::string name = GetParam();
  const SurfaceMesh* surface = realMesh(name);
  if (!surface)
    GTEST_SKIP() << missingMessage(name);
  const Timed timed = partition(*surface);
  print(name, *surface, timed);
  const ht::CubeLayoutReport& layout = timed.result.layout;
  EXPECT_TRUE(layout.valid) << layout.failedRule;
  EXPECT_TRUE(layout.failedRule.empty()) << layout.failedRule;
  EXPECT_EQ(layout.corners, 8);
  EXPECT_EQ(layout.oppositeContactVertices, 0);
  for (int p = 0; p < ht::PatchCount; ++p)
  {
    EXPECT_EQ(layout.components[p], 1) << ht::patchName(p);
    EXPECT_EQ(layout.boundaryLoops[p], 1) << ht::patchName(p);
  }
  EXPECT_LT(timed.result.fidelity, fidelityBound(name));
  expectCompact(name, *surface, timed.result);
  expectConsistent(*surface, timed.result, ht::principalAxesFrame(*surface));
}

// Frames that have nothing to do with the shape's axes: still a valid layout.
TEST_P(PartitionRealMesh, ArbitraryFramesGiveValidLayouts)
{
  const std::string name = GetParam();
  const SurfaceMesh* surface = realMesh(name);
  if (!surface)
    GTEST_SKIP() << missingMessage(name);
  for (const unsigned seed : { 101u, 202u })
  {
    const Eigen::Matrix3d frame = randomRotation(seed);
    const auto start = std::chrono::steady_clock::now();
    Timed timed;
    timed.result = ht::partitionByDominantNormal(*surface, frame);
    timed.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    print(name + " in frame " + std::to_string(seed), *surface, timed);
    EXPECT_TRUE(timed.result.layout.valid) << seed << ": " << timed.result.layout.failedRule;
    expectConsistent(*surface, timed.result, frame);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedData, PartitionRealMesh, ::testing::ValuesIn(MeshNames),
  [](const ::testing::TestParamInfo<const char*>& info) { return testName(info.param); });

class PartitionRotatedRealMesh
  : public ::testing::TestWithParam<std::tuple<const char*, unsigned>>
{
};

TEST_P(PartitionRotatedRealMesh, PrincipalAxesFrameGivesValidLayout)
{
  const std::string name = std::get<0>(GetParam());
  const unsigned seed = std::get<1>(GetParam());
  const SurfaceMesh* original = realMesh(name);
  if (!original)
    GTEST_SKIP() << missingMessage(name);
  const Eigen::Matrix3d rotation = randomRotation(seed);
  SurfaceMesh surface = *original;
  surface.points = original->points * rotation.transpose();

  const Timed timed = partition(surface);
  print(name + " rotated (seed " + std::to_string(seed) + ")", surface, timed);
  EXPECT_TRUE(timed.result.layout.valid) << timed.result.layout.failedRule;
  EXPECT_EQ(timed.result.layout.corners, 8);
  EXPECT_LT(timed.result.fidelity, fidelityBound(name));
  expectCompact(name, surface, timed.result);
  expectConsistent(surface, timed.result, ht::principalAxesFrame(surface));
}

INSTANTIATE_TEST_SUITE_P(SharedData, PartitionRotatedRealMesh,
  ::testing::Combine(::testing::ValuesIn(MeshNames), ::testing::Values(11u, 22u, 33u)),
  [](const ::testing::TestParamInfo<std::tuple<const char*, unsigned>>& info) {
    return testName(std::get<0>(info.param)) + "_seed" + std::to_string(std::get<1>(info.param));
  });

// The sweep alone, following a guide made for another frame (the default layout), along
// each axis of a random frame: its fallbacks must still give a valid layout. The smaller
// meshes only, to keep the run short.
class PartitionSweepRealMesh : public ::testing::TestWithParam<const char*>
{
};

TEST_P(PartitionSweepRealMesh, MisleadingGuideStillGivesValidLayout)
{
  const std::string name = GetParam();
  const SurfaceMesh* surface = realMesh(name);
  if (!surface)
    GTEST_SKIP() << missingMessage(name);
  ht::PartitionMesh mesh;
  ASSERT_TRUE(ht::buildPartitionMesh(*surface, mesh));
  const Timed guide = partition(*surface);
  ASSERT_TRUE(guide.result.layout.valid) << guide.result.layout.failedRule;
  const Eigen::Matrix3d frame = randomRotation(7);
  const ht::PartitionCosts costs = ht::partitionCosts(mesh, frame, 0.5, {});
  for (int axis = 0; axis < 3; ++axis)
  {
    std::vector<int> labels;
    const ht::Status built =
      ht::sweepLayout(mesh, costs, frame, guide.result.patchOfTriangle, axis, labels);
    ASSERT_TRUE(built) << "axis " << axis << ": " << built.message;
    const ht::CubeLayoutReport report = ht::checkCubeLayout(*surface, labels);
    EXPECT_TRUE(report.valid) << "axis " << axis << ": " << report.failedRule;
  }
}

INSTANTIATE_TEST_SUITE_P(SharedData, PartitionSweepRealMesh,
  ::testing::Values("bunny", "spot", "mannequin", "fandisk", "max-planck"),
  [](const ::testing::TestParamInfo<const char*>& info) { return testName(info.param); });

// Locks about count triangles around seed (breadth-first over edges) to label.
std::vector<int> lockBall(const ht::PartitionMesh& mesh, int seed, int count, int label)
{
  std::vector<int> locked(size_t(mesh.triangleCount), -1);
  std::vector<char> seen(size_t(mesh.triangleCount), 0);
  std::deque<int> queue{ seed };
  seen[seed] = 1;
  for (int added = 0; !queue.empty() && added < count; ++added)
  {
    const int t = queue.front();
    queue.pop_front();
    locked[t] = label;
    for (int i = 0; i < 3; ++i)
      if (const int s = mesh.across(3 * t + i); !seen[s])
      {
        seen[s] = 1;
        queue.push_back(s);
      }
  }
  return locked;
}

// The front triangle farthest from the other patches (edge steps).
int deepestFrontTriangle(const ht::PartitionMesh& mesh, const std::vector<int>& labels)
{
  std::vector<int> depth(size_t(mesh.triangleCount), -1);
  std::deque<int> queue;
  for (int t = 0; t < mesh.triangleCount; ++t)
    if (labels[t] == ht::Front)
      for (int i = 0; i < 3; ++i)
        if (labels[mesh.across(3 * t + i)] != ht::Front)
        {
          depth[t] = 0;
          queue.push_back(t);
          break;
        }
  int deepest = -1;
  while (!queue.empty())
  {
    deepest = queue.front();
    queue.pop_front();
    for (int i = 0; i < 3; ++i)
      if (const int s = mesh.across(3 * deepest + i); labels[s] == ht::Front && depth[s] < 0)
      {
        depth[s] = depth[deepest] + 1;
        queue.push_back(s);
      }
  }
  return deepest;
}

class PartitionLockedRealMesh : public ::testing::TestWithParam<const char*>
{
};

// A ball of 200 triangles in the middle of the default front patch is locked to 'left',
// then a ball on the border between front and left is locked to 'front': every locked
// triangle must keep its label and the layout must stay valid.
TEST_P(PartitionLockedRealMesh, LockedLabelsAreKept)
{
  const std::string name = GetParam();
  const SurfaceMesh* surface = realMesh(name);
  if (!surface)
    GTEST_SKIP() << missingMessage(name);
  ht::PartitionMesh mesh;
  ASSERT_TRUE(ht::buildPartitionMesh(*surface, mesh));
  const Timed free = partition(*surface);
  ASSERT_TRUE(free.result.layout.valid) << free.result.layout.failedRule;
  const std::vector<int>& labels = free.result.patchOfTriangle;

  int onBorder = -1;
  for (int t = 0; t < mesh.triangleCount && onBorder < 0; ++t)
    for (int i = 0; i < 3; ++i)
      if (labels[t] == ht::Left && labels[mesh.across(3 * t + i)] == ht::Front)
        onBorder = t;
  ASSERT_GE(onBorder, 0);
  const std::pair<std::vector<int>, const char*> cases[] = {
    { lockBall(mesh, deepestFrontTriangle(mesh, labels), 200, ht::Left), "middle of front to left" },
    { lockBall(mesh, onBorder, 200, ht::Front), "front/left border to front" },
  };
  for (const auto& [locked, what] : cases)
  {
    ht::PartitionOptions options;
    options.lockedLabels = locked;
    const Timed timed = partition(*surface, options);
    print(name + " with a ball locked in the " + what, *surface, timed);
    EXPECT_TRUE(timed.result.layout.valid) << what << ": " << timed.result.layout.failedRule;
    ASSERT_EQ(timed.result.patchOfTriangle.size(), locked.size());
    int broken = 0, lockedCount = 0;
    for (size_t t = 0; t < locked.size(); ++t)
      if (locked[t] >= 0)
      {
        ++lockedCount;
        broken += timed.result.patchOfTriangle[t] != locked[t];
      }
    EXPECT_EQ(lockedCount, 200);
    EXPECT_EQ(broken, 0) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(SharedData, PartitionLockedRealMesh,
  ::testing::Values("bunny", "fandisk", "armadillo"),
  [](const ::testing::TestParamInfo<const char*>& info) { return testName(info.param); });
}
