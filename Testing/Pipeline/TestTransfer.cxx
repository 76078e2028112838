// Structure transfer and morph on shapes with known answers (VTK level).
#include "Pipeline.h"
#include "SurfaceIO.h"

#include "SelfIntersections.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkWindowedSincPolyDataFilter.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkDoubleArray.h"
#include "vtkHTFieldTransfer.h"
#include "vtkHTHexMesh.h"
#include "vtkHTMorph.h"
#include "vtkCellType.h"
#include "vtkCellData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkHTStructureTransfer.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkStaticCellLocator.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace
{
vtkSmartPointer<vtkPolyData> readSurface(const std::string& file)
{
  std::string error;
  vtkSmartPointer<vtkDataObject> data = readMesh(std::string(HT_SOURCE_DATA_DIR) + "/" + file, error);
  EXPECT_NE(data, nullptr) << error;
  return data ? asSurface(data) : nullptr;
}

vtkSmartPointer<vtkPolyData> transformed(vtkPolyData* surface, const Eigen::Matrix4d& matrix)
{
  vtkNew<vtkTransform> transform;
  const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> rowMajor = matrix; // VTK's layout
  transform->SetMatrix(rowMajor.data());
  vtkNew<vtkTransformPolyDataFilter> filter;
  filter->SetInputData(surface);
  filter->SetTransform(transform);
  filter->Update();
  return filter->GetOutput();
}

vtkSmartPointer<vtkUnstructuredGrid> parameterized(vtkPolyData* surface, long long vertices = 4000)
{
  ParameterizeOptions options;
  options.targetVertices = vertices;
  ParameterizeResult result;
  std::string error;
  EXPECT_TRUE(parameterize(surface, nullptr, options, result, error)) << error;
  return result.volume;
}

// A small sphere surface centred at c: the structure.
vtkSmartPointer<vtkPolyData> ball(double radius, const Eigen::Vector3d& c)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetCenter(c.data());
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  sphere->Update();
  return sphere->GetOutput();
}

vtkSmartPointer<vtkPolyData> transfer(vtkUnstructuredGrid* source, vtkUnstructuredGrid* target,
  vtkPolyData* structure, int iterations = 5, double weight = 1.0)
{
  vtkNew<vtkHTStructureTransfer> filter;
  filter->SetInputData(0, source);
  filter->SetInputData(1, target);
  filter->SetInputData(2, structure);
  filter->SetArapIterations(iterations);
  filter->SetArapPositionalWeight(weight);
  filter->Update();
  return vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0));
}

double maxDistance(vtkPolyData* a, const Eigen::Matrix4d& transform, vtkPolyData* b,
  const char* arrayOfB = nullptr)
{
  double worst = 0;
  vtkDataArray* values = arrayOfB ? b->GetPointData()->GetArray(arrayOfB) : nullptr;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    Eigen::Vector4d x(0, 0, 0, 1);
    a->GetPoint(i, x.data());
    const Eigen::Vector3d expected = (transform * x).head<3>();
    Eigen::Vector3d y;
    if (values)
      values->GetTuple(i, y.data());
    else
      b->GetPoint(i, y.data());
    worst = std::max(worst, (expected - y).norm());
  }
  return worst;
}

double field(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a ? a->GetComponent(0, 0) : std::nan("");
}

Eigen::Matrix4d affine(const Eigen::Matrix3d& linear, const Eigen::Vector3d& shift)
{
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = linear;
  m.topRightCorner<3, 1>() = shift;
  return m;
}
}

TEST(Transfer, IdentityReturnsTheStructure)
{
  vtkSmartPointer<vtkUnstructuredGrid> cube = parameterized(readSurface("cube.vtp"));
  ASSERT_NE(cube, nullptr);
  vtkSmartPointer<vtkPolyData> structure = ball(0.5, { 0.1, -0.2, 0.15 });
  vtkSmartPointer<vtkPolyData> moved = transfer(cube, cube, structure);
  ASSERT_EQ(moved->GetNumberOfPoints(), structure->GetNumberOfPoints());
  EXPECT_EQ(field(moved, "OutsideSource"), 0);
  EXPECT_EQ(field(moved, "OutsideTarget"), 0);
  const double size = 2.0; // the cube's side: the tolerance is relative to it
  EXPECT_LT(maxDistance(structure, Eigen::Matrix4d::Identity(), moved), 1e-8 * size);
  EXPECT_LT(maxDistance(structure, Eigen::Matrix4d::Identity(), moved, "DirectTransfer"), 1e-8 * size);
}

TEST(Transfer, StretchIsReproducedExactlyByTheDirectTransfer)
{
  // A box stretched along its axes: u, v, w are linear on both (linear functions are P1
  // harmonic and meet the face conditions), so f2^-1 o f1 is the stretch itself and the
  // direct transfer is exact up to the solver's precision, whatever the two tet meshes.
  vtkSmartPointer<vtkPolyData> cubeSurface = readSurface("cube.vtp");
  const Eigen::Matrix4d stretch =
    affine(Eigen::Vector3d(2.0, 1.0, 0.5).asDiagonal(), Eigen::Vector3d(3.0, -1.0, 0.5));
  vtkSmartPointer<vtkUnstructuredGrid> source = parameterized(cubeSurface);
  vtkSmartPointer<vtkUnstructuredGrid> target = parameterized(transformed(cubeSurface, stretch));
  vtkSmartPointer<vtkPolyData> structure = ball(0.6, { 0.1, 0.2, -0.1 });
  vtkSmartPointer<vtkPolyData> moved = transfer(source, target, structure);
  EXPECT_LT(maxDistance(structure, stretch, moved, "DirectTransfer"), 1e-8 * 4.0);
  // ARAP pulls the stretched ball back towards a rigid copy: I2 differs from the
  // stretch, by less than the stretch moved it.
  const double arapDeviation = maxDistance(structure, stretch, moved);
  EXPECT_GT(arapDeviation, 1e-4);
  EXPECT_LT(arapDeviation, 0.6);
}

TEST(Transfer, ShearIsApproximated)
{
  // Under a shear the harmonic map is not covariant (the Laplacian changes, and the
  // natural condition on the side faces no longer holds for the sheared linear function),
  // so only closeness in the interior is expected: within 5% of the box size for a ball
  // of radius 0.4 well inside. Measured here: 0.10, 3.4% of the size.
  vtkSmartPointer<vtkPolyData> cubeSurface = readSurface("cube.vtp");
  Eigen::Matrix3d linear;
  linear << 1.5, 0.3, 0.0, 0.0, 1.0, 0.2, 0.0, 0.0, 0.8;
  const Eigen::Matrix4d shear = affine(linear, Eigen::Vector3d(0.5, 0.0, 0.0));
  vtkSmartPointer<vtkUnstructuredGrid> source = parameterized(cubeSurface);
  vtkSmartPointer<vtkUnstructuredGrid> target = parameterized(transformed(cubeSurface, shear));
  vtkSmartPointer<vtkPolyData> structure = ball(0.4, { 0.0, 0.0, 0.0 });
  vtkSmartPointer<vtkPolyData> moved = transfer(source, target, structure, 0);
  const double deviation = maxDistance(structure, shear, moved, "DirectTransfer");
  std::cout << "shear: direct transfer deviates by " << deviation << " (box size 3)\n";
  EXPECT_LT(deviation, 0.05 * 3.0);
}

TEST(Transfer, RigidMotionGivesTheRigidlyMovedStructure)
{
  vtkSmartPointer<vtkPolyData> box = transformed(readSurface("cube.vtp"),
    affine(Eigen::Vector3d(1.0, 0.7, 0.5).asDiagonal(), Eigen::Vector3d::Zero()));
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(0.35, Eigen::Vector3d(0.2, 0.3, 1.0).normalized()).toRotationMatrix();
  const Eigen::Matrix4d rigid = affine(rotation, Eigen::Vector3d(1.0, 2.0, -0.5));
  vtkSmartPointer<vtkUnstructuredGrid> source = parameterized(box);
  vtkSmartPointer<vtkUnstructuredGrid> target = parameterized(transformed(box, rigid));
  vtkSmartPointer<vtkPolyData> structure = ball(0.3, { 0.1, 0.05, 0.0 });
  vtkSmartPointer<vtkPolyData> moved = transfer(source, target, structure);
  EXPECT_LT(maxDistance(structure, rigid, moved, "DirectTransfer"), 1e-8);
  // ARAP starts from I1, not from the moved copy: 5 iterations leave a residual of the
  // rotation still to converge (2e-7 of the box size measured here).
  EXPECT_LT(maxDistance(structure, rigid, moved), 1e-5);
}

TEST(Transfer, ArapEnergyDecreasesAndLargeWeightFollowsTheDirectTransfer)
{
  vtkSmartPointer<vtkUnstructuredGrid> source = parameterized(readSurface("sphere.vtp"));
  vtkSmartPointer<vtkUnstructuredGrid> target = parameterized(readSurface("long-box.vtp"));
  vtkSmartPointer<vtkPolyData> structure = readSurface("knot.vtp");
  vtkSmartPointer<vtkPolyData> moved = transfer(source, target, structure);
  vtkDataArray* energy = moved->GetFieldData()->GetArray("ArapEnergyPerIteration");
  ASSERT_NE(energy, nullptr);
  ASSERT_EQ(energy->GetNumberOfTuples(), 6);
  for (vtkIdType k = 1; k < energy->GetNumberOfTuples(); ++k)
    EXPECT_LE(energy->GetTuple1(k), energy->GetTuple1(k - 1) * (1 + 1e-12)) << "iteration " << k;
  EXPECT_GT(field(moved, "DirectVsArapMaxDisplacement"), 1e-6);

  vtkSmartPointer<vtkPolyData> pinned = transfer(source, target, structure, 5, 1e10);
  double worst = 0;
  vtkDataArray* direct = pinned->GetPointData()->GetArray("DirectTransfer");
  for (vtkIdType i = 0; i < pinned->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    pinned->GetPoint(i, x);
    direct->GetTuple(i, y);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(x, y)));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(Transfer, StructureOutsideTheSourceIsReported)
{
  vtkSmartPointer<vtkUnstructuredGrid> sphere = parameterized(readSurface("sphere.vtp"));
  vtkSmartPointer<vtkPolyData> structure = ball(0.3, { 0.95, 0.0, 0.0 }); // pokes out
  vtkSmartPointer<vtkPolyData> moved = transfer(sphere, sphere, structure);
  EXPECT_GT(field(moved, "OutsideSource"), 0);
  vtkDataArray* status = moved->GetPointData()->GetArray("TransferStatus");
  ASSERT_NE(status, nullptr);
  int flagged = 0;
  for (vtkIdType i = 0; i < status->GetNumberOfTuples(); ++i)
    flagged += status->GetTuple1(i) == 1;
  EXPECT_EQ(flagged, field(moved, "OutsideSource"));
}

TEST(Morph, FirstFrameIsTheSourceLastIsTheTarget)
{
  vtkSmartPointer<vtkUnstructuredGrid> source = parameterized(readSurface("sphere.vtp"));
  vtkSmartPointer<vtkUnstructuredGrid> target = parameterized(readSurface("cube.vtp"));
  vtkSmartPointer<vtkPolyData> structure = ball(0.4, { 0.1, 0.0, 0.0 });
  vtkNew<vtkHTStructureTransfer> transferFilter;
  transferFilter->SetInputData(0, source);
  transferFilter->SetInputData(1, target);
  transferFilter->SetInputData(2, structure);
  vtkNew<vtkHTMorph> morph;
  morph->SetInputDataObject(0, source);
  morph->SetInputDataObject(1, target);
  morph->SetInputConnection(2, transferFilter->GetOutputPort());
  morph->SetNumberOfFrames(5);

  morph->UpdateTimeStep(0.0);
  auto* solid = vtkUnstructuredGrid::SafeDownCast(morph->GetOutputDataObject(0));
  auto* inner = vtkPolyData::SafeDownCast(morph->GetOutputDataObject(2));
  double worst = 0;
  for (vtkIdType i = 0; i < solid->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    solid->GetPoint(i, x);
    source->GetPoint(i, y);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(x, y)));
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(maxDistance(structure, Eigen::Matrix4d::Identity(), inner), 1e-12);

  morph->UpdateTimeStep(1.0);
  solid = vtkUnstructuredGrid::SafeDownCast(morph->GetOutputDataObject(0));
  inner = vtkPolyData::SafeDownCast(morph->GetOutputDataObject(2));
  vtkDataArray* psi = solid->GetPointData()->GetArray("MorphTarget");
  ASSERT_NE(psi, nullptr);
  worst = 0;
  for (vtkIdType i = 0; i < solid->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    solid->GetPoint(i, x);
    psi->GetTuple(i, y);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(x, y)));
  }
  EXPECT_LT(worst, 1e-12);
  // The last frame's boundary lies on the target cube: every coordinate within [-1, 1].
  double bounds[6];
  solid->GetBounds(bounds);
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(std::abs(bounds[k]), 1.0, 1e-6);
  vtkPolyData* transferred = vtkPolyData::SafeDownCast(transferFilter->GetOutputDataObject(0));
  double frameError = 0;
  for (vtkIdType i = 0; i < inner->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    inner->GetPoint(i, x);
    transferred->GetPoint(i, y);
    frameError = std::max(frameError, std::sqrt(vtkMath::Distance2BetweenPoints(x, y)));
  }
  EXPECT_LT(frameError, 1e-12);

  // The time steps are advertised for ParaView's animation.
  vtkInformation* info = morph->GetOutputInformation(0);
  ASSERT_TRUE(info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  EXPECT_EQ(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 5);
}

namespace
{
ht::SurfaceMesh coreSurface(vtkPolyData* poly)
{
  ht::SurfaceMesh s;
  s.points.resize(poly->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
    poly->GetPoint(i, &s.points(i, 0));
  s.triangles.resize(poly->GetNumberOfCells(), 3);
  for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    poly->GetCellPoints(c, n, ids);
    for (int k = 0; k < 3; ++k)
      s.triangles(c, k) = int(ids[k]);
  }
  return s;
}

// The shape smoothed and shrunk by `factor` about its centroid: a structure inside it.
vtkSmartPointer<vtkPolyData> shrunkenCopy(vtkPolyData* shape, double factor)
{
  vtkNew<vtkWindowedSincPolyDataFilter> smooth;
  smooth->SetInputData(shape);
  smooth->SetNumberOfIterations(30);
  smooth->SetPassBand(0.05);
  smooth->NormalizeCoordinatesOn();
  smooth->Update();
  // The centroid of the enclosed volume (sum over the cones from the origin to each
  // triangle), which lies deeper inside a non-convex shape than the vertex average.
  vtkPolyData* smoothed = smooth->GetOutput();
  double centroid[3] = { 0, 0, 0 }, volume = 0;
  for (vtkIdType f = 0; f < smoothed->GetNumberOfCells(); ++f)
  {
    vtkIdType n;
    const vtkIdType* ids;
    smoothed->GetCellPoints(f, n, ids);
    Eigen::Vector3d a, b, c;
    smoothed->GetPoint(ids[0], a.data());
    smoothed->GetPoint(ids[1], b.data());
    smoothed->GetPoint(ids[2], c.data());
    const double cone = a.dot(b.cross(c)) / 6.0;
    volume += cone;
    for (int d = 0; d < 3; ++d)
      centroid[d] += cone * (a[d] + b[d] + c[d]) / 4.0;
  }
  for (double& x : centroid)
    x /= volume;
  const Eigen::Vector3d c(centroid[0], centroid[1], centroid[2]);
  return transformed(smoothed, affine(factor * Eigen::Matrix3d::Identity(), (1 - factor) * c));
}
}

TEST(Transfer, RealMeshStructureLandsInsideTheTarget)
{
  const std::string spotPath = std::string(HT_SHARED_DATA_DIR) + "/spot.obj";
  const std::string bunnyPath = std::string(HT_SHARED_DATA_DIR) + "/bunny.obj";
  std::string error;
  vtkSmartPointer<vtkDataObject> spotData = readMesh(spotPath, error);
  vtkSmartPointer<vtkDataObject> bunnyData = readMesh(bunnyPath, error);
  if (!spotData || !bunnyData)
    GTEST_SKIP() << "the shared data folder is absent (" << HT_SHARED_DATA_DIR << ")";
  vtkNew<vtkCleanPolyData> spotClean; // the OBJ reader splits vertices at texture seams
  spotClean->SetInputData(asSurface(spotData));
  spotClean->Update();
  vtkSmartPointer<vtkUnstructuredGrid> spot = parameterized(spotClean->GetOutput(), 0);
  vtkSmartPointer<vtkUnstructuredGrid> bunny = parameterized(asSurface(bunnyData), 0);
  ASSERT_NE(spot, nullptr);
  ASSERT_NE(bunny, nullptr);
  vtkSmartPointer<vtkPolyData> structure = shrunkenCopy(spotClean->GetOutput(), 0.35);
  vtkSmartPointer<vtkPolyData> moved = transfer(spot, bunny, structure);
  ASSERT_EQ(field(moved, "OutsideSource"), 0) << "the structure must start inside spot (" << field(moved, "StructureVertices") << " vertices)";
  EXPECT_EQ(field(moved, "OutsideTarget"), 0);

  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(bunny);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  int outside = 0;
  for (vtkIdType i = 0; i < moved->GetNumberOfPoints(); ++i)
  {
    double x[3], pcoords[3], weights[4];
    int subId;
    moved->GetPoint(i, x);
    outside += locator->FindCell(x, 0.0, cell, subId, pcoords, weights) < 0;
  }
  EXPECT_EQ(outside, 0) << "structure vertices outside the bunny";
  const long long before = ht::findSelfIntersections(coreSurface(structure)).pairs;
  const long long after = ht::findSelfIntersections(coreSurface(moved)).pairs;
  std::cout << "spot -> bunny: " << moved->GetNumberOfPoints() << " vertices, self-intersecting pairs "
            << before << " before, " << after << " after\n";
  EXPECT_LE(after, before);
}

TEST(HexMesh, CubeWithoutPaddingGivesTheRegularGrid)
{
  vtkSmartPointer<vtkUnstructuredGrid> cube = parameterized(readSurface("cube.vtp"));
  vtkNew<vtkHTHexMesh> hex;
  hex->SetInputData(cube);
  hex->SetDimensions(5, 4, 3);
  hex->PaddingOff();
  hex->Update();
  vtkUnstructuredGrid* grid = hex->GetOutput();
  ASSERT_EQ(grid->GetNumberOfPoints(), 60);
  ASSERT_EQ(grid->GetNumberOfCells(), 24);
  EXPECT_EQ(grid->GetCellType(0), VTK_HEXAHEDRON);
  double worst = 0;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i)
      {
        double x[3];
        grid->GetPoint(i + 5 * (j + 4 * k), x);
        const double expected[3] = { -1 + 2.0 * i / 4, -1 + 2.0 * j / 3, -1 + 2.0 * k / 2 };
        worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(x, expected)));
      }
  EXPECT_LT(worst, 1e-8); // u, v, w are linear on a cube: the grid is exact, the optimum
  EXPECT_NEAR(field(grid, "MinScaledJacobian"), 1.0, 1e-8);
  EXPECT_EQ(field(grid, "InvertedHexahedra"), 0);
}

TEST(HexMesh, PaddedCubeIsTheLinearImageOfThePaddedGrid)
{
  vtkSmartPointer<vtkUnstructuredGrid> cube = parameterized(readSurface("cube.vtp"));
  vtkNew<vtkHTHexMesh> hex;
  hex->SetInputData(cube);
  hex->SetDimensions(4, 4, 4);
  hex->Update();
  vtkUnstructuredGrid* grid = hex->GetOutput();
  const int n = 4, boundary = n * n * n - (n - 2) * (n - 2) * (n - 2);
  ASSERT_EQ(grid->GetNumberOfPoints(), n * n * n + boundary);
  ASSERT_EQ(grid->GetNumberOfCells(), (n - 1) * (n - 1) * (n - 1) + 6 * (n - 1) * (n - 1));
  vtkDataArray* uvw = grid->GetPointData()->GetArray("UVW");
  vtkDataArray* onSurface = grid->GetPointData()->GetArray("OnSurface");
  ASSERT_NE(uvw, nullptr);
  ASSERT_NE(onSurface, nullptr);
  double worst = 0;
  int surface = 0;
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    double x[3], t[3];
    grid->GetPoint(p, x);
    uvw->GetTuple(p, t);
    const double expected[3] = { -1 + 2 * t[0], -1 + 2 * t[1], -1 + 2 * t[2] };
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(x, expected)));
    surface += onSurface->GetTuple1(p) != 0;
  }
  EXPECT_EQ(surface, boundary);
  EXPECT_LT(worst, 1e-6); // the map is linear and the padded grid is the energy's minimum
  EXPECT_EQ(field(grid, "InvertedHexahedra"), 0);
  EXPECT_GT(field(grid, "MinScaledJacobian"), 0.5);
}

TEST(HexMesh, SphereGivesValidHexahedra)
{
  vtkSmartPointer<vtkUnstructuredGrid> sphere = parameterized(readSurface("sphere.vtp"), 6000);
  vtkNew<vtkHTHexMesh> hex;
  hex->SetInputData(sphere);
  hex->SetDimensions(6, 6, 6);
  hex->Update();
  const double minimum = field(hex->GetOutput(), "MinScaledJacobian");
  std::cout << "sphere hex mesh 6^3 padded: min scaled Jacobian " << field(hex->GetOutput(), "MinScaledJacobianBefore")
            << " before the optimization, " << minimum << " after\n";
  EXPECT_EQ(field(hex->GetOutput(), "InvertedHexahedra"), 0);
  EXPECT_GT(minimum, 0.0);
}

TEST(HexMesh, BunnyHasNoInvertedHexahedraAt17)
{
  const std::string path = std::string(HT_SHARED_DATA_DIR) + "/bunny.obj";
  std::string error;
  vtkSmartPointer<vtkDataObject> data = readMesh(path, error);
  if (!data)
    GTEST_SKIP() << "no " << path << " (../shared/data absent): " << error;
  vtkSmartPointer<vtkUnstructuredGrid> bunny = parameterized(asSurface(data), 0);
  ASSERT_NE(bunny, nullptr);
  vtkNew<vtkHTHexMesh> hex;
  hex->SetInputData(bunny);
  hex->SetDimensions(17, 17, 17);
  hex->Update();
  vtkUnstructuredGrid* grid = hex->GetOutput();
  std::cout << "bunny hex mesh 17^3 padded: " << grid->GetNumberOfCells() << " hexes, inverted "
            << field(grid, "InvertedHexahedraBefore") << " before the optimization, "
            << field(grid, "InvertedHexahedra") << " after; min scaled Jacobian "
            << field(grid, "MinScaledJacobianBefore") << " -> " << field(grid, "MinScaledJacobian") << "\n";
  EXPECT_EQ(grid->GetNumberOfCells(), 16 * 16 * 16 + 6 * 16 * 16);
  EXPECT_EQ(field(grid, "InvertedHexahedra"), 0);
  EXPECT_GT(field(grid, "MinScaledJacobian"), 0.0);
}

TEST(FieldTransfer, LinearFieldFollowsAStretch)
{
  // On a box stretched along its axes the map is the stretch itself (see above), and a
  // linear field is interpolated exactly by P1: the transferred field is f(A^-1 (y - b)).
  vtkSmartPointer<vtkPolyData> cubeSurface = readSurface("cube.vtp");
  const Eigen::Matrix4d stretch =
    affine(Eigen::Vector3d(2.0, 1.0, 0.5).asDiagonal(), Eigen::Vector3d(3.0, -1.0, 0.5));
  vtkSmartPointer<vtkUnstructuredGrid> source = parameterized(cubeSurface);
  vtkSmartPointer<vtkUnstructuredGrid> target = parameterized(transformed(cubeSurface, stretch));
  vtkNew<vtkDoubleArray> scalar;
  scalar->SetName("Temperature");
  for (vtkIdType i = 0; i < source->GetNumberOfPoints(); ++i)
  {
    double x[3];
    source->GetPoint(i, x);
    scalar->InsertNextValue(x[0] + 2 * x[1] - 0.5 * x[2]);
  }
  source->GetPointData()->AddArray(scalar);
  vtkNew<vtkDoubleArray> label;
  label->SetName("Region");
  for (vtkIdType c = 0; c < source->GetNumberOfCells(); ++c)
    label->InsertNextValue(7.0);
  source->GetCellData()->AddArray(label);
  vtkNew<vtkHTFieldTransfer> transfer;
  transfer->SetInputData(0, source);
  transfer->SetInputData(1, target);
  transfer->Update();
  vtkUnstructuredGrid* out = transfer->GetOutput();
  vtkDataArray* moved = out->GetPointData()->GetArray("Temperature");
  ASSERT_NE(moved, nullptr);
  ASSERT_EQ(out->GetPointData()->GetArray("HarmonicU"), target->GetPointData()->GetArray("HarmonicU"));
  double worst = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double y[3];
    out->GetPoint(i, y);
    const double x[3] = { (y[0] - 3.0) / 2.0, (y[1] + 1.0) / 1.0, (y[2] - 0.5) / 0.5 };
    worst = std::max(worst, std::abs(moved->GetTuple1(i) - (x[0] + 2 * x[1] - 0.5 * x[2])));
  }
  EXPECT_LT(worst, 1e-7);
  vtkDataArray* region = out->GetCellData()->GetArray("Region");
  ASSERT_NE(region, nullptr);
  EXPECT_EQ(region->GetRange()[0], 7.0);
  EXPECT_EQ(region->GetRange()[1], 7.0);
}
