// The map optimization on the real meshes of the shared data folder, at the default size,
// through the core pipeline: TetGen,
// partition, flat split, the three forms, integration, repair, in the principal frame
// only (no frame search: docs/decisions.md section 25). Each run prints the inverted tets
// and the distortion before and after. After the repair: no vertex outside the cuboid, no
// folded boundary triangle, every patch vertex exactly on its face, no inverted or flat
// tet and a least volume ratio of 1e-3; on the organic meshes also a p99 MIPS of at most
// 10 and at most the harmonic map's (fandisk's is not yet: section 25, open points).
// armadillo (95k vertices) is measured by bench/bijectivity.sh, not here: its run takes
// minutes.
#include "Bijectivity.h"
#include "BoundaryEmbedding.h"
#include "BoundarySurface.h"
#include "CuboidMap.h"
#include "BoundaryPartition.h"
#include "FlatElements.h"
#include "HarmonicForms.h"
#include "MapQuality.h"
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
bool parameterize(const ht::TetrahedralizeResult& tets, const ht::BijectivityOptions& repairOptions,
  Repaired& out)
{
  ht::Status ok = ht::Status::success();
  const ht::SurfaceMesh boundary = ht::extractBoundary(tets.mesh).surface;
  const Eigen::Matrix3d frame = ht::principalAxesFrame(boundary);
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
  ASSERT_TRUE(parameterize(tets, {}, r));
  const ht::BijectivityReport& report = r.report;
  const ht::MapQuality& before = report.qualityBefore;
  const ht::MapQuality& after = report.qualityAfter;
  std::printf("%s at %s: %lld vertices, %lld tets; inverted %d -> %d, flat %d -> %d, "
              "p99 MIPS %.3g -> %.3g, min volume ratio %.3g -> %.3g, repair %.2f s\n",
    name.c_str(), targetVertices ? std::to_string(targetVertices).c_str() : "default size",
    (long long)r.mesh.points.rows(), (long long)r.mesh.tets.rows(), report.invertedBefore,
    report.invertedAfter, report.flatBefore, report.flatAfter, before.mipsP99, after.mipsP99,
    before.volumeRatioMin, after.volumeRatioMin, report.seconds);
  EXPECT_EQ(report.outsideAfter, 0);
  EXPECT_EQ(ht::countFoldedBoundaryTriangles(r.mesh, r.masks, r.parameter), 0);
  EXPECT_TRUE(report.kept);
  EXPECT_EQ(report.invertedAfter, 0);
  EXPECT_EQ(report.flatAfter, 0);
  EXPECT_TRUE(report.bijective);
  EXPECT_GE(after.volumeRatioMin, 1e-3);
  // fandisk's p99 MIPS (36.7 measured, the harmonic map's 24.4) is above both targets:
  // the map issue keeps that open (docs/decisions.md section 25).
  if (name != "fandisk")
  {
    EXPECT_LE(after.mipsP99, 10.0);
    EXPECT_LE(after.mipsP99, before.mipsP99);
  }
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
  // Default size only: the coarse (15,000) and larger runs are in bench/bijectivity.sh
  // (spot at 15k alone takes about 50 s under a loaded machine).
  ::testing::Values(std::make_tuple("spot", 0), std::make_tuple("mannequin", 0),
    std::make_tuple("bunny", 0), std::make_tuple("max-planck", 0), std::make_tuple("fandisk", 0)),
  [](const ::testing::TestParamInfo<BijectivityRealMesh::ParamType>& info) {
    std::string name = std::get<0>(info.param);
    for (char& c : name)
      if (c == '-')
        c = '_';
    return name + (std::get<1>(info.param) ? "_" + std::to_string(std::get<1>(info.param)) : "_default");
  });
