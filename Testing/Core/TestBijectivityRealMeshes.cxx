// The bijectivity repair on every real mesh of the shared data folder, at the default
// size and at a coarse one (15,000 target vertices), through the core pipeline: TetGen,
// partition, flat split, the three forms, integration, repair. As the CLI's --frame auto
// does (docs/decisions.md section 24): the principal axes first, and where their repaired
// map still folds or leaves the cuboid, the frame search (FrameSearch.h), the better map
// kept. Each run prints the inverted tets before and after, and the principal frame's
// count when the search ran. After the repair: zero inverted tets, no vertex outside the
// cuboid, no folded boundary triangle, u, v, w in [0, 1], and every patch vertex exactly
// on its face.
#include "Bijectivity.h"
#include "BoundaryEmbedding.h"
#include "BoundarySurface.h"
#include "CuboidMap.h"
#include "FrameSearch.h"
#include "Tetrahedralize.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <tuple>

namespace
{
struct Repaired
{
  ht::TetMesh mesh;
  std::vector<unsigned char> masks;
  ht::Points parameter;
  Eigen::Vector3d scales;
  ht::BijectivityReport report;
};

// The core pipeline from a tet mesh; false (with a failure recorded) when a stage fails.
bool parameterize(const ht::TetrahedralizeResult& tets, bool search,
  const ht::BijectivityOptions& repairOptions, Repaired& out)
{
  ht::Status ok = ht::Status::success();
  const ht::SurfaceMesh boundary = ht::extractBoundary(tets.mesh).surface;
  Eigen::Matrix3d frame = ht::principalAxesFrame(boundary);
  if (search)
  {
    ht::FrameSearchReport searchReport;
    ok = ht::searchFrame(tets.mesh, boundary, frame, frame, searchReport);
    EXPECT_TRUE(ok.ok) << ok.message;
    if (!ok)
      return false;
  }
  const ht::PartitionResult partition = ht::partitionByDominantNormal(boundary, frame);
  EXPECT_TRUE(partition.layout.valid) << partition.layout.failedRule;
  if (!partition.layout.valid)
    return false;
  out.mesh = tets.mesh;
  out.masks = ht::patchVertexMasks(boundary, partition.patchOfTriangle);
  ht::Triangles triangles = boundary.triangles;
  std::vector<int> labels = partition.patchOfTriangle;
  ht::FlatElementReport flat;
  ok = ht::splitFlatByConstruction(out.mesh, out.masks, triangles, labels, flat);
  EXPECT_TRUE(ok.ok) << ok.message;
  ht::HarmonicForms forms;
  if (ok)
    ok = ht::solveHarmonicForms(out.mesh, out.masks, forms);
  EXPECT_TRUE(ok.ok) << ok.message;
  ht::CuboidMap map;
  if (ok)
    ok = ht::integrateToCuboid(out.mesh, out.masks, forms, {}, map);
  EXPECT_TRUE(ok.ok) << ok.message;
  if (!ok)
    return false;
  out.parameter = map.parameter;
  out.scales = map.scales;
  ok = ht::repairBijectivity(out.mesh, out.masks, out.scales, out.parameter, out.report, repairOptions);
  EXPECT_TRUE(ok.ok) << ok.message;
  return ok.ok;
}

bool parameterize(const std::string& path, int targetVertices, bool search,
  const ht::BijectivityOptions& repairOptions, Repaired& out)
{
  ht::TetrahedralizeOptions tetOptions;
  tetOptions.targetVertices = targetVertices;
  ht::TetrahedralizeResult tets;
  const ht::Status ok = ht::tetrahedralize(ht::testing::readObj(path), tetOptions, tets);
  EXPECT_TRUE(ok.ok) << ok.message;
  return ok.ok && parameterize(tets, search, repairOptions, out);
}

int badness(const ht::BijectivityReport& report)
{
  return report.invertedAfter + report.outsideAfter;
}

class BijectivityRealMesh : public ::testing::TestWithParam<std::tuple<const char*, int>>
{
};
}

TEST_P(BijectivityRealMesh, RepairLeavesTheMapOneToOne)
{
  const std::string name = std::get<0>(GetParam());
  const int targetVertices = std::get<1>(GetParam());
  const std::string path = ht::testing::sharedMesh(name + ".obj");
  if (path.empty())
    GTEST_SKIP() << name << ".obj not found in HT_SHARED_DATA_DIR (" << HT_SHARED_DATA_DIR << ")";
  ht::TetrahedralizeOptions tetOptions;
  tetOptions.targetVertices = targetVertices;
  ht::TetrahedralizeResult tets;
  const ht::Status ok = ht::tetrahedralize(ht::testing::readObj(path), tetOptions, tets);
  ASSERT_TRUE(ok.ok) << ok.message;
  Repaired r;
  ASSERT_TRUE(parameterize(tets, false, {}, r));
  std::string frame = "principal frame";
  if (badness(r.report) > 0)
  {
    Repaired searched;
    ASSERT_TRUE(parameterize(tets, true, {}, searched));
    frame = "frame search (principal frame: " + std::to_string(r.report.invertedAfter) +
      " inverted, " + std::to_string(r.report.outsideAfter) + " outside)";
    if (badness(searched.report) < badness(r.report))
      r = std::move(searched);
  }
  const ht::BijectivityReport& report = r.report;
  std::printf("%s at %s: %lld vertices, %lld tets; inverted %d -> %d, outside %d -> %d, "
              "mean MIPS %.2f -> %.2f, repair %.2f s, %s\n",
    name.c_str(), targetVertices ? std::to_string(targetVertices).c_str() : "default size",
    (long long)r.mesh.points.rows(), (long long)r.mesh.tets.rows(), report.invertedBefore,
    report.invertedAfter, report.outsideBefore, report.outsideAfter, report.meanMipsBefore,
    report.meanMipsAfter, report.seconds, frame.c_str());
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(report.flatAfter, 0);
  EXPECT_EQ(report.outsideAfter, 0);
  EXPECT_EQ(ht::countFoldedBoundaryTriangles(r.mesh, r.masks, r.parameter), 0);
  EXPECT_TRUE(report.kept);
  // In the closed cuboid, and each patch on its face exactly (front/left/top at the scale,
  // back/right/bottom at 0).
  int off = 0, outside = 0;
  for (Eigen::Index i = 0; i < r.parameter.rows(); ++i)
    for (int k = 0; k < 3; ++k)
    {
      outside += !(r.parameter(i, k) >= 0 && r.parameter(i, k) <= r.scales[k]);
      if (r.masks[size_t(i)] & (1u << (2 * k)))
        off += r.parameter(i, k) != r.scales[k];
      if (r.masks[size_t(i)] & (1u << (2 * k + 1)))
        off += r.parameter(i, k) != 0.0;
    }
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(off, 0);
}

INSTANTIATE_TEST_SUITE_P(SharedData, BijectivityRealMesh,
  // Coarse: 15,000 target vertices; mannequin's and armadillo's surfaces alone have more
  // (24,103 and 95,203 vertices with the surface kept), so their coarse run is the default.
  ::testing::Values(std::make_tuple("spot", 0), std::make_tuple("spot", 15000),
    std::make_tuple("mannequin", 0), std::make_tuple("bunny", 0), std::make_tuple("bunny", 15000),
    std::make_tuple("max-planck", 0), std::make_tuple("max-planck", 15000),
    std::make_tuple("fandisk", 0), std::make_tuple("fandisk", 15000), std::make_tuple("armadillo", 0)),
  [](const ::testing::TestParamInfo<BijectivityRealMesh::ParamType>& info) {
    std::string name = std::get<0>(info.param);
    for (char& c : name)
      if (c == '-')
        c = '_';
    return name + (std::get<1>(info.param) ? "_" + std::to_string(std::get<1>(info.param)) : "_default");
  });

// Without the cluster stage (and the flips after it) max-planck keeps tets that no single
// move can untangle: the stage is what brings it to zero (above).
TEST(BijectivityStages, ClustersAreWhatUntanglesMaxPlanck)
{
  const std::string path = ht::testing::sharedMesh("max-planck.obj");
  if (path.empty())
    GTEST_SKIP() << "max-planck.obj not found in HT_SHARED_DATA_DIR (" << HT_SHARED_DATA_DIR << ")";
  ht::BijectivityOptions noClusters;
  noClusters.clusterRounds = 0;
  noClusters.flipRounds = 0;
  Repaired r;
  ASSERT_TRUE(parameterize(path, 0, false, noClusters, r));
  std::printf("max-planck without the cluster stage: inverted %d -> %d\n", r.report.invertedBefore,
    r.report.invertedAfter);
  EXPECT_GT(r.report.invertedAfter, 0);
}
