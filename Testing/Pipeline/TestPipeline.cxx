// The four filters chained as the CLI and ParaView chain them, on generated shapes and on
// every real mesh of the shared data folder.
#include "Pipeline.h"
#include "SurfaceIO.h"

#include "vtkCellData.h"
#include "vtkCellSizeFilter.h"
#include "vtkStaticPointLocator.h"
#include "vtkDataArray.h"
#include "vtkHTCheckerboard.h"
#include "vtkHTTetrahedralize.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <sys/stat.h>

namespace
{
double fieldValue(vtkUnstructuredGrid* mesh, const char* name, int component = 0)
{
  vtkDataArray* a = mesh->GetFieldData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetComponent(component / a->GetNumberOfComponents(), component % a->GetNumberOfComponents()) : 0.0;
}

// The checks every successful parameterization must pass.
void checkParameterization(const ParameterizeResult& result, const std::string& name)
{
  vtkUnstructuredGrid* volume = result.volume;
  vtkUnstructuredGrid* cuboid = result.cuboid;
  ASSERT_NE(volume, nullptr);
  ASSERT_NE(cuboid, nullptr);
  vtkDataArray* masks = volume->GetPointData()->GetArray("PatchMask");
  ASSERT_NE(masks, nullptr);
  const double scales[3] = { fieldValue(volume, "Scales", 0), fieldValue(volume, "Scales", 1),
    fieldValue(volume, "Scales", 2) };

  // Integration meets the Dirichlet values (before they are set exactly) ...
  EXPECT_LT(fieldValue(volume, "PatchError"), 1e-9) << name;
  EXPECT_LT(fieldValue(volume, "ClosureError"), 1e-9) << name;
  // ... and every patch vertex lies on its face of the cuboid.
  double worst = 0;
  for (vtkIdType i = 0; i < volume->GetNumberOfPoints(); ++i)
  {
    const int mask = int(masks->GetTuple1(i));
    double x[3];
    cuboid->GetPoint(i, x);
    for (int p = 0; p < 6; ++p)
      if (mask & (1 << p))
      {
        const int axis = p / 2;
        const double face = (p % 2 == 0) ? scales[axis] : 0.0;
        worst = std::max(worst, std::abs(x[axis] - face));
      }
  }
  EXPECT_LT(worst, 1e-9) << name;

  // The coordinates stay in [0,1] up to the failure of the discrete maximum principle;
  // the overshoot is recorded, not clamped. 2e-2: max-planck (surface angles down to 0.12
  // degrees, kept by TetGen -Y) reaches -0.0112 at 11.8k and -0.0109 at 32k vertices.
  const char* coordinates[3] = { "u", "v", "w" };
  for (const char* c : coordinates)
  {
    double range[2];
    volume->GetPointData()->GetArray(c)->GetRange(range);
    EXPECT_GT(range[0], -2e-2) << name << " " << c;
    EXPECT_LT(range[1], 1 + 2e-2) << name << " " << c;
    std::cout << name << ": " << c << " in [" << range[0] << ", " << range[1] << "]\n";
  }
  const double inverted = fieldValue(volume, "InvertedTetrahedra");
  std::cout << name << ": " << volume->GetNumberOfPoints() << " vertices, "
            << volume->GetNumberOfCells() << " tets, " << inverted << " inverted ("
            << 100.0 * inverted / volume->GetNumberOfCells() << "%), "
            << fieldValue(volume, "FlatTetrahedra") << " flat, "
            << fieldValue(volume, "FlatByConstruction") << " flat by construction, "
            << fieldValue(volume, "NegativeWeights") << " of " << fieldValue(volume, "Edges")
            << " edges with negative weights\n";
  ::testing::Test::RecordProperty(name + "_inverted", std::to_string(int(inverted)));
  EXPECT_LT(inverted, 0.1 * volume->GetNumberOfCells()) << name;
}

vtkSmartPointer<vtkPolyData> ellipsoid(double a, double b, double c)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(40);
  sphere->SetPhiResolution(24);
  vtkNew<vtkTransform> scale;
  scale->Scale(a, b, c);
  vtkNew<vtkTransformPolyDataFilter> transform;
  transform->SetInputConnection(sphere->GetOutputPort());
  transform->SetTransform(scale);
  transform->Update();
  return transform->GetOutput();
}
}

TEST(Pipeline, EllipsoidParameterizes)
{
  ParameterizeResult result;
  std::string error;
  ASSERT_TRUE(parameterize(ellipsoid(2.0, 1.0, 0.7), nullptr, {}, result, error)) << error;
  checkParameterization(result, "ellipsoid");
  // The scales follow the shape's proportions: the long axis gets the largest scale.
  EXPECT_GT(fieldValue(result.volume, "Scales", 0), fieldValue(result.volume, "Scales", 1));
  EXPECT_GT(fieldValue(result.volume, "Scales", 1), fieldValue(result.volume, "Scales", 2));
}

TEST(Pipeline, TargetVerticesIsReached)
{
  ParameterizeOptions options;
  options.targetVertices = 8000;
  ParameterizeResult result;
  std::string error;
  ASSERT_TRUE(parameterize(ellipsoid(1.0, 1.0, 1.0), nullptr, options, result, error)) << error;
  const double reached = double(result.volume->GetNumberOfPoints());
  EXPECT_NEAR(reached / options.targetVertices, 1.0, 0.15);
}

TEST(Pipeline, NonTetrahedralGridIsAnError)
{
  ParameterizeResult result;
  std::string error;
  vtkNew<vtkUnstructuredGrid> empty;
  EXPECT_FALSE(parameterize(nullptr, empty, {}, result, error));
  EXPECT_FALSE(error.empty());
}

class RealMesh : public ::testing::TestWithParam<std::string>
{
};

TEST_P(RealMesh, Parameterizes)
{
  const std::string path = std::string(HT_SHARED_DATA_DIR) + "/" + GetParam() + ".obj";
  struct stat info;
  if (stat(path.c_str(), &info) != 0)
    GTEST_SKIP() << "the shared data folder is absent (" << path << ")";
  std::string error;
  vtkSmartPointer<vtkDataObject> data = readMesh(path, error);
  ASSERT_NE(data, nullptr) << error;
  ParameterizeResult result;
  // The automatic partition gives a valid cube layout on every real mesh with the default
  // options (TestPartitionRealMeshes checks rotated copies too). The map is optimized
  // through the filters on the two smallest meshes only: the optimization itself is
  // tested on every mesh by TestBijectivityRealMeshes, and through the filters it took
  // 50 s (max-planck) to 440 s (fandisk, loaded machine) more here; armadillo's takes
  // minutes (BENCHMARKS.md, "Map optimization").
  ParameterizeOptions options;
  options.enforceBijectivity = GetParam() == "bunny" || GetParam() == "spot";
  ASSERT_TRUE(parameterize(asSurface(data), nullptr, options, result, error)) << error;
  if (options.enforceBijectivity)
  {
    EXPECT_EQ(fieldValue(result.volume, "Bijective"), 1.0) << GetParam();
    EXPECT_EQ(fieldValue(result.volume, "InvertedTetrahedra"), 0.0) << GetParam();
  }
  vtkFieldData* partition = result.patches->GetFieldData();
  EXPECT_EQ(partition->GetArray("LayoutValid")->GetComponent(0, 0), 1.0);
  std::cout << GetParam() << ": partition fidelity "
            << partition->GetArray("PartitionFidelity")->GetComponent(0, 0) << ", "
            << partition->GetArray("LayoutBorderEdges")->GetComponent(0, 0) << " border edges\n";
  checkParameterization(result, GetParam());
}

INSTANTIATE_TEST_SUITE_P(SharedData, RealMesh,
  ::testing::Values("bunny", "spot", "mannequin", "fandisk", "max-planck", "armadillo"));

TEST(Pipeline, BoundaryKeepsTheInputPointsAndCells)
{
  vtkSmartPointer<vtkPolyData> surface = ellipsoid(1.5, 1.0, 0.8);
  vtkNew<vtkHTTetrahedralize> tetrahedralize;
  tetrahedralize->SetInputData(surface);
  tetrahedralize->SetTargetVertices(3000);
  tetrahedralize->Update();
  auto* mesh = vtkUnstructuredGrid::SafeDownCast(tetrahedralize->GetOutputDataObject(0));
  auto* boundary = vtkPolyData::SafeDownCast(tetrahedralize->GetOutputDataObject(1));
  ASSERT_NE(boundary, nullptr);
  // Every input triangle appears once on the preserved boundary, on the same points.
  EXPECT_EQ(boundary->GetNumberOfCells(), surface->GetNumberOfCells());
  vtkDataArray* cells = boundary->GetCellData()->GetArray("SurfaceCellId");
  vtkDataArray* points = mesh->GetPointData()->GetArray("SurfacePointId");
  ASSERT_NE(cells, nullptr);
  ASSERT_NE(points, nullptr);
  std::vector<int> seen(size_t(surface->GetNumberOfCells()), 0);
  for (vtkIdType f = 0; f < boundary->GetNumberOfCells(); ++f)
  {
    const vtkIdType c = vtkIdType(cells->GetTuple1(f));
    ASSERT_GE(c, 0);
    ++seen[size_t(c)];
    // The triangle's points are the input cell's points.
    vtkIdType n, m;
    const vtkIdType *ids, *inputIds;
    boundary->GetCellPoints(f, n, ids);
    surface->GetCellPoints(c, m, inputIds);
    std::vector<vtkIdType> a, b(inputIds, inputIds + m);
    for (vtkIdType k = 0; k < n; ++k)
      a.push_back(vtkIdType(points->GetTuple1(ids[k])));
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b);
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), surface->GetNumberOfCells());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    const vtkIdType p = vtkIdType(points->GetTuple1(i));
    if (p < 0)
      continue;
    double x[3], y[3];
    mesh->GetPoint(i, x);
    surface->GetPoint(p, y);
    EXPECT_EQ(vtkMath::Distance2BetweenPoints(x, y), 0.0);
  }
}

namespace
{
// Cells of a HT Checkerboard output that straddle a box border: some point's n_k x_k
// (clamped to the cuboid [0, n_k]) lies more than tolerance outside the box of the cell's
// centroid, along some axis.
vtkIdType cellsAcrossBorders(vtkUnstructuredGrid* board, double tolerance)
{
  const double n[3] = { fieldValue(board, "CheckerboardBoxesU"), fieldValue(board, "CheckerboardBoxesV"),
    fieldValue(board, "CheckerboardBoxesW") };
  vtkDataArray* uvw = board->GetPointData()->GetArray("UVW");
  vtkNew<vtkIdList> ids;
  vtkIdType across = 0;
  for (vtkIdType c = 0; c < board->GetNumberOfCells(); ++c)
  {
    board->GetCellPoints(c, ids);
    bool inOneBox = true;
    for (int k = 0; k < 3 && inOneBox; ++k)
    {
      auto scaled = [&](vtkIdType point) { return std::clamp(n[k] * uvw->GetComponent(point, k), 0.0, n[k]); };
      double centre = 0;
      for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
        centre += scaled(ids->GetId(i)) / double(ids->GetNumberOfIds());
      const double box = std::min(std::floor(centre), std::ceil(n[k] - 1e-9) - 1.0);
      for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
        inOneBox = inOneBox && scaled(ids->GetId(i)) > box - tolerance && scaled(ids->GetId(i)) < box + 1 + tolerance;
    }
    across += inOneBox ? 0 : 1;
  }
  return across;
}

double totalVolume(vtkDataSet* mesh)
{
  vtkNew<vtkCellSizeFilter> sizes;
  sizes->SetInputData(mesh);
  sizes->ComputeVertexCountOff();
  sizes->ComputeLengthOff();
  sizes->ComputeAreaOff();
  sizes->Update();
  vtkDataArray* volumes = vtkDataSet::SafeDownCast(sizes->GetOutput())->GetCellData()->GetArray("Volume");
  double sum = 0;
  for (vtkIdType c = 0; c < volumes->GetNumberOfTuples(); ++c)
    sum += volumes->GetComponent(c, 0);
  return sum;
}
}

// Crisp squares: HT Checkerboard cuts the tets along the iso-surfaces of u, v, w at the
// boxes' borders, so each output cell lies in a single box (its points' parameters within
// the box of its centroid, to 1e-6 of a box), the cut keeps the solid's volume (to 1e-12)
// and SurfacePointId;
// without the cut many tets straddle a border (the saw-toothed squares).
TEST(Pipeline, CheckerboardCellsLieInOneBox)
{
  ParameterizeResult result;
  std::string error;
  ParameterizeOptions options;
  options.targetVertices = 1500;
  options.enforceBijectivity = false;
  ASSERT_TRUE(parameterize(ellipsoid(1.5, 1.0, 0.8), nullptr, options, result, error)) << error;
  vtkNew<vtkHTCheckerboard> board;
  board->SetInputData(result.volume);
  board->SetCells(5);
  board->Update();
  vtkUnstructuredGrid* cut = board->GetOutput();
  ASSERT_GT(cut->GetNumberOfCells(), result.volume->GetNumberOfCells());
  EXPECT_EQ(cellsAcrossBorders(cut, 1e-6), 0) << "of " << cut->GetNumberOfCells() << " cells";
  // To rounding: every piece of a tet cut by planes has planar faces, so vtkCellSizeFilter's
  // volumes of the pieces add up to the tets' (before the straddling hexahedra were split
  // into tets for the clip, 1.3e-5 of the whole was lost here; a slab lost or doubled would
  // be 1/125 of it).
  EXPECT_NEAR(totalVolume(cut), totalVolume(result.volume), 1e-12 * totalVolume(result.volume));
  // SurfacePointId, which the clips drop, is carried: each input point keeps its id at its
  // place in the output, the points the cuts made get -1.
  vtkDataArray* inputIds = result.volume->GetPointData()->GetArray("SurfacePointId");
  vtkDataArray* cutIds = cut->GetPointData()->GetArray("SurfacePointId");
  ASSERT_NE(inputIds, nullptr);
  ASSERT_NE(cutIds, nullptr) << "SurfacePointId did not survive the cut";
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cut);
  locator->BuildLocator();
  vtkIdType surfaceIn = 0, surfaceOut = 0, moved = 0, wrong = 0;
  for (vtkIdType p = 0; p < result.volume->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    result.volume->GetPoint(p, x);
    const vtkIdType q = locator->FindClosestPoint(x);
    cut->GetPoint(q, y);
    moved += vtkMath::Distance2BetweenPoints(x, y) > 0 ? 1 : 0;
    wrong += cutIds->GetComponent(q, 0) != inputIds->GetComponent(p, 0) ? 1 : 0;
    surfaceIn += inputIds->GetComponent(p, 0) >= 0 ? 1 : 0;
  }
  for (vtkIdType q = 0; q < cut->GetNumberOfPoints(); ++q)
    surfaceOut += cutIds->GetComponent(q, 0) >= 0 ? 1 : 0;
  EXPECT_EQ(moved, 0) << "input points not in the output";
  EXPECT_EQ(wrong, 0) << "input points whose SurfacePointId differs in the output";
  EXPECT_EQ(surfaceOut, surfaceIn) << "output points with a SurfacePointId";
  ASSERT_NE(cut->GetCellData()->GetArray("CheckerboardCell"), nullptr);
  ASSERT_NE(cut->GetPointData()->GetArray("Checkerboard"), nullptr);
  EXPECT_EQ(cut->GetPointData()->GetArray("vtkHTCheckerboardCut"), nullptr);
  double parities[2];
  cut->GetCellData()->GetArray("CheckerboardCell")->GetRange(parities);
  EXPECT_EQ(parities[0], 0.0);
  EXPECT_EQ(parities[1], 1.0);

  board->CutAtBordersOff();
  board->Update();
  EXPECT_EQ(board->GetOutput()->GetNumberOfCells(), result.volume->GetNumberOfCells());
  EXPECT_GT(cellsAcrossBorders(board->GetOutput(), 1e-6), board->GetOutput()->GetNumberOfCells() / 20);
}
