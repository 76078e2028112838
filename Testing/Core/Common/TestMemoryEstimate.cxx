// The memory guard: an estimate that grows with the mesh, the memory available read from
// the system, and a size that cannot fit refused before TetGen runs, with both figures.
#include "Bijectivity.h"
#include "MemoryEstimate.h"
#include "Tetrahedralize.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>

namespace
{
ht::SurfaceMesh cube()
{
  ht::SurfaceMesh s;
  s.points.resize(8, 3);
  s.points << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  s.triangles.resize(12, 3);
  s.triangles << 0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6,
    3, 0, 4, 3, 4, 7;
  return s;
}
}

TEST(MemoryEstimate, GrowsWithTheMeshAndReadsTheSystem)
{
  EXPECT_GT(ht::estimatedPeakBytes(0), 0);
  EXPECT_GT(ht::estimatedPeakBytes(2e5), ht::estimatedPeakBytes(1e5));
  // The measured figure: a few kB per vertex (docs/decisions.md, section 26).
  const double perVertex = (ht::estimatedPeakBytes(2e6) - ht::estimatedPeakBytes(1e6)) / 1e6;
  EXPECT_GT(perVertex, 1e3);
  EXPECT_LT(perVertex, 1e4);
#ifdef __linux__
  EXPECT_GT(ht::availableMemoryBytes(), 0);
#endif
  EXPECT_TRUE(ht::checkMemoryFits(1000));
}

TEST(MemoryEstimate, RefusesWhatCannotFit)
{
  if (ht::availableMemoryBytes() < 0)
    GTEST_SKIP() << "the memory available cannot be read here";
  const ht::Status status = ht::checkMemoryFits(1e12);
  ASSERT_FALSE(status.ok);
  for (const char* part : { "not enough memory", "1000000000000 vertices", "GB", "available",
         "ignore the memory estimate" })
    EXPECT_NE(status.message.find(part), std::string::npos) << part << " not in: " << status.message;
  EXPECT_EQ(status.message.find('\n'), std::string::npos);
}

TEST(MemoryEstimate, TetrahedralizeRefusesBeforeMeshing)
{
  if (ht::availableMemoryBytes() < 0)
    GTEST_SKIP() << "the memory available cannot be read here";
  ht::TetrahedralizeOptions options;
  options.targetVertices = 2000000000;
  ht::TetrahedralizeResult result;
  const auto start = std::chrono::steady_clock::now();
  ht::Status status = ht::tetrahedralize(cube(), options, result);
  ASSERT_FALSE(status.ok);
  EXPECT_NE(status.message.find("not enough memory"), std::string::npos) << status.message;
  EXPECT_EQ(result.runs, 0);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);

  // A volume bound implies a count too: 1e-12 of the unit cube's volume is far beyond.
  options = ht::TetrahedralizeOptions();
  options.maxVolume = 1e-12;
  status = ht::tetrahedralize(cube(), options, result);
  ASSERT_FALSE(status.ok);
  EXPECT_NE(status.message.find("not enough memory"), std::string::npos) << status.message;

  // A small mesh is not refused, and checkMemory off leaves the guard out.
  options = ht::TetrahedralizeOptions();
  options.targetVertices = 100;
  EXPECT_TRUE(ht::tetrahedralize(cube(), options, result)) << status.message;
  options.checkMemory = false;
  EXPECT_TRUE(ht::tetrahedralize(cube(), options, result));
}

TEST(MemoryEstimate, TheOptimizedMapNeedsMoreAndGrowsFaster)
{
  using ht::MapKind;
  for (double n : { 1e3, 1e4, 1e5, 1e6 })
    for (MapKind kind : { MapKind::Optimized, MapKind::OptimizedDirect, MapKind::OptimizedAmg })
      EXPECT_GT(ht::estimatedPeakBytes(n, kind), ht::estimatedPeakBytes(n, MapKind::Harmonic)) << n;
  // The factorization fills in faster than the mesh grows: the ratio rises with size.
  const auto ratio = [](double n, MapKind kind) {
    return ht::estimatedPeakBytes(n, kind) / ht::estimatedPeakBytes(n, MapKind::Harmonic);
  };
  EXPECT_GT(ratio(2e5, MapKind::OptimizedDirect), ratio(5e4, MapKind::OptimizedDirect));
  // The AMG hierarchy grows with the mesh: the ratio tends to a constant.
  EXPECT_NEAR(ratio(2e6, MapKind::OptimizedAmg) / ratio(1e6, MapKind::OptimizedAmg), 1.0, 0.05);
  EXPECT_LT(ht::estimatedPeakBytes(3e5, MapKind::OptimizedAmg), ht::estimatedPeakBytes(3e5, MapKind::OptimizedDirect));
  // The automatic choice is the direct estimate below the AMG threshold and one of the two above.
  EXPECT_DOUBLE_EQ(ht::estimatedPeakBytes(1e5, MapKind::Optimized), ht::estimatedPeakBytes(1e5, MapKind::OptimizedDirect));
  const double automatic = ht::estimatedPeakBytes(3e5, MapKind::Optimized);
  EXPECT_TRUE(automatic == ht::estimatedPeakBytes(3e5, MapKind::OptimizedAmg) ||
    automatic == ht::estimatedPeakBytes(3e5, MapKind::OptimizedDirect));
  // The measured points it was fitted on (docs/decisions.md, sections 26 and 25), within 10 %.
  EXPECT_NEAR(ht::estimatedPeakBytes(12627, MapKind::OptimizedDirect) / 360e6, 1.0, 0.1);
  EXPECT_NEAR(ht::estimatedPeakBytes(49189, MapKind::OptimizedDirect) / 1954e6, 1.0, 0.1);
  // The AMG line through armadillo's peak at 1M vertices (7.10 GB in the first Newton
  // step); at 298,842 (1,998 MB, the whole run) and 95,203 (592 MB) it errs on the safe
  // side, by at most 30 %.
  EXPECT_GT(ht::estimatedPeakBytes(1e6, MapKind::OptimizedAmg), 7.10e9);
  EXPECT_LT(ht::estimatedPeakBytes(1e6, MapKind::OptimizedAmg), 1.05 * 7.10e9);
  EXPECT_GT(ht::estimatedPeakBytes(298842, MapKind::OptimizedAmg), 1998e6);
  EXPECT_LT(ht::estimatedPeakBytes(298842, MapKind::OptimizedAmg), 1.15 * 1998e6);
  EXPECT_GT(ht::estimatedPeakBytes(95203, MapKind::OptimizedAmg), 592e6);
  EXPECT_LT(ht::estimatedPeakBytes(95203, MapKind::OptimizedAmg), 1.3 * 592e6);
}

namespace
{
// Sets HT_MEMORY_LIMIT for one scope.
struct MemoryLimit
{
  explicit MemoryLimit(const char* bytes) { setenv("HT_MEMORY_LIMIT", bytes, 1); }
  ~MemoryLimit() { unsetenv("HT_MEMORY_LIMIT"); }
};
}

TEST(MemoryEstimate, TheLimitCanBeGivenAndTheMessageNamesTheMap)
{
  const MemoryLimit limit("1e8");
  EXPECT_DOUBLE_EQ(ht::availableMemoryBytes(), 1e8);
  // 5,000 vertices: about 90 MB for the harmonic map, about 150 MB for the optimized one.
  EXPECT_TRUE(ht::checkMemoryFits(5000, ht::MapKind::Harmonic));
  const ht::Status status = ht::checkMemoryFits(5000, ht::MapKind::Optimized);
  ASSERT_FALSE(status.ok);
  for (const char* part : { "not enough memory", "optimized map", "harmonic map", "0.1 GB are available" })
    EXPECT_NE(status.message.find(part), std::string::npos) << part << " not in: " << status.message;
}

TEST(MemoryEstimate, TheRepairRefusesAMeshTooLargeForTheOptimization)
{
  ht::TetMesh mesh = ht::testing::unitCubeTets(17); // 5,832 vertices
  std::vector<unsigned char> masks = ht::testing::cubeFaceMasks(mesh);
  const MemoryLimit limit("1e8");
  ht::Points parameter = mesh.points;
  ht::BijectivityReport report;
  ht::Status status = ht::repairBijectivity(mesh, masks, Eigen::Vector3d::Ones(), parameter, report);
  ASSERT_FALSE(status.ok);
  EXPECT_NE(status.message.find("not enough memory"), std::string::npos) << status.message;
  EXPECT_TRUE(parameter == mesh.points);
  // Told to ignore the estimate, it optimizes (the identity, one to one already).
  ht::BijectivityOptions options;
  options.checkMemory = false;
  status = ht::repairBijectivity(mesh, masks, Eigen::Vector3d::Ones(), parameter, report, options);
  ASSERT_TRUE(status.ok) << status.message;
  EXPECT_TRUE(report.bijective);
}
