// vtkHTCuboidMap on a mesh whose repair must refine it (Testing/Core/TestMeshes.h,
// BumpedCube: a forced fold no positions clear): the output is the refined mesh, and every
// point array of the input is carried, interpolated linearly at the new points.
#include "TestMeshes.h"
#include "vtkHTCoreAdapter.h"
#include "vtkHTCuboidMap.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
double fieldValue(vtkUnstructuredGrid* mesh, const char* name)
{
  vtkDataArray* a = mesh->GetFieldData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetComponent(0, 0) : -1.0;
}

double temperature(const double* x)
{
  return 2 * x[0] - x[1] + 3 * x[2] + 0.5;
}

// The input of the Cuboid Map: the mesh, the forms giving the constructed map (u, v from
// HarmonicU, HarmonicV; w from ClosedFormH + ExactCorrection), PatchMask, and three
// arrays to carry: SurfacePointId (integer), Temperature (double, linear in the source
// position) and Velocity (float, three components, linear too).
vtkSmartPointer<vtkUnstructuredGrid> cuboidMapInput(const ht::testing::BumpedCube& c)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkHTCoreAdapter::fromTetMesh(c.mesh.points, c.mesh.tets, grid);
  const vtkIdType n = grid->GetNumberOfPoints();
  const char* forms[4] = { "HarmonicU", "HarmonicV", "ClosedFormH", "ExactCorrection" };
  for (int k = 0; k < 4; ++k)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(forms[k]);
    a->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
      a->SetValue(i, k < 3 ? c.parameter(i, k) : 0.0);
    grid->GetPointData()->AddArray(a);
  }
  vtkNew<vtkDoubleArray> w; // HarmonicW = ClosedFormH + ExactCorrection
  w->SetName("HarmonicW");
  w->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> masks;
  masks->SetName("PatchMask");
  masks->SetNumberOfTuples(n);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("SurfacePointId");
  ids->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> heat;
  heat->SetName("Temperature");
  heat->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> velocity;
  velocity->SetName("Velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    w->SetValue(i, c.parameter(i, 2));
    masks->SetValue(i, c.masks[size_t(i)]);
    ids->SetValue(i, c.masks[size_t(i)] ? 1000 + i : -1);
    const double* x = &c.mesh.points(i, 0);
    heat->SetValue(i, temperature(x));
    velocity->SetTuple3(i, x[0] + 1, 2 * x[1], -x[2]);
  }
  grid->GetPointData()->AddArray(w);
  grid->GetPointData()->AddArray(masks);
  grid->GetPointData()->AddArray(ids);
  grid->GetPointData()->AddArray(heat);
  grid->GetPointData()->AddArray(velocity);
  return grid;
}
}

TEST(PipelineRefinement, CuboidMapOutputsTheRefinedMeshWithInterpolatedPointData)
{
  const ht::testing::BumpedCube c;
  vtkSmartPointer<vtkUnstructuredGrid> input = cuboidMapInput(c);
  vtkNew<vtkHTCuboidMap> map;
  map->SetInputData(input);
  map->Update();
  vtkUnstructuredGrid* volume = map->GetOutput(0);
  vtkUnstructuredGrid* cuboid = vtkUnstructuredGrid::SafeDownCast(map->GetOutputDataObject(1));
  ASSERT_NE(cuboid, nullptr);
  const vtkIdType n = input->GetNumberOfPoints(), total = volume->GetNumberOfPoints();
  EXPECT_EQ(fieldValue(volume, "Bijective"), 1.0);
  EXPECT_EQ(fieldValue(volume, "InvertedTetrahedra"), 0.0);
  EXPECT_GE(fieldValue(volume, "NonPositiveBeforeRefinement"), 1.0);
  EXPECT_GE(fieldValue(volume, "RepairRefineRounds"), 1.0);
  ASSERT_GT(total, n);
  EXPECT_EQ(fieldValue(volume, "RepairRefinedVertices"), double(total - n));
  EXPECT_EQ(cuboid->GetNumberOfPoints(), total);
  EXPECT_EQ(cuboid->GetNumberOfCells(), volume->GetNumberOfCells());
  EXPECT_GT(volume->GetNumberOfCells(), input->GetNumberOfCells());

  vtkPointData* pd = volume->GetPointData();
  vtkDataArray* heat = pd->GetArray("Temperature");
  vtkDataArray* velocity = pd->GetArray("Velocity");
  vtkDataArray* ids = pd->GetArray("SurfacePointId");
  vtkDataArray* masks = pd->GetArray("PatchMask");
  vtkDataArray* potential = pd->GetArray("HarmonicU");
  ASSERT_TRUE(heat && velocity && ids && masks && potential);
  EXPECT_EQ(heat->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(velocity->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(velocity->GetNumberOfComponents(), 3);
  EXPECT_EQ(ids->GetDataType(), VTK_ID_TYPE);
  EXPECT_EQ(masks->GetDataType(), VTK_UNSIGNED_CHAR);
  for (vtkDataArray* a : { heat, velocity, ids, masks, potential, pd->GetArray("ParameterCoordinates") })
    ASSERT_TRUE(a && a->GetNumberOfTuples() == total);
  const double scales[3] = { volume->GetFieldData()->GetArray("Scales")->GetComponent(0, 0),
    volume->GetFieldData()->GetArray("Scales")->GetComponent(1, 0),
    volume->GetFieldData()->GetArray("Scales")->GetComponent(2, 0) };
  int onBoundary = 0;
  for (vtkIdType i = 0; i < total; ++i)
  {
    double x[3], before[3];
    volume->GetPoint(i, x);
    if (i < n)
    {
      // The input's points and values as they were.
      input->GetPoint(i, before);
      EXPECT_TRUE(x[0] == before[0] && x[1] == before[1] && x[2] == before[2]) << i;
      EXPECT_EQ(ids->GetTuple1(i), input->GetPointData()->GetArray("SurfacePointId")->GetTuple1(i));
      EXPECT_EQ(masks->GetTuple1(i), double(c.masks[size_t(i)]));
      EXPECT_EQ(heat->GetTuple1(i), temperature(x));
      continue;
    }
    // A new point: linear arrays take the linear function's value there, integer ids -1.
    EXPECT_NEAR(heat->GetTuple1(i), temperature(x), 1e-12) << i;
    EXPECT_NEAR(velocity->GetComponent(i, 0), x[0] + 1, 1e-6) << i;
    EXPECT_NEAR(velocity->GetComponent(i, 1), 2 * x[1], 1e-6) << i;
    EXPECT_NEAR(velocity->GetComponent(i, 2), -x[2], 1e-6) << i;
    EXPECT_EQ(ids->GetTuple1(i), -1.0) << i;
    // Its mask is its own (where it lies), and its fixed coordinates are exact.
    const int mask = int(masks->GetTuple1(i));
    onBoundary += mask != 0;
    double u[3];
    cuboid->GetPoint(i, u);
    for (int p = 0; p < 6; ++p)
      if (mask & (1 << p))
        EXPECT_EQ(u[p / 2], p % 2 == 0 ? scales[p / 2] : 0.0) << i;
  }
  // Refining the bottom triangle's edges puts new points on the bottom patch.
  EXPECT_GT(onBoundary, 0);
}
