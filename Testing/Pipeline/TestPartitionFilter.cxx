// vtkHTBoundaryPartition's user controls and figures: the explicit frame rotation, locked
// labels from a cell array of the source surface, their validation, and the quality
// figures in the field data. On a subdivided box, so that the expected labels are known.
#include "vtkHTBoundaryPartition.h"
#include "vtkHTTetrahedralize.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkStringArray.h"
#include "vtkTransform.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace
{
constexpr int Cells = 6; // squares per face side
const double Size[3] = { 3, 1, 2 };

// The box [0, 3] x [0, 1] x [0, 2], each face a Cells x Cells grid of squares split in two
// triangles, outward oriented, with the cell array "Face": the patch each triangle's normal
// points to in the world frame (0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z).
vtkSmartPointer<vtkPolyData> box()
{
  std::map<std::array<int, 3>, vtkIdType> index;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkIntArray> face;
  face->SetName("Face");
  auto vertex = [&](const std::array<int, 3>& grid) {
    const auto [it, added] = index.emplace(grid, points->GetNumberOfPoints());
    if (added)
      points->InsertNextPoint(grid[0] * Size[0] / Cells, grid[1] * Size[1] / Cells,
        grid[2] * Size[2] / Cells);
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side <= Cells; side += Cells)
      for (int i = 0; i < Cells; ++i)
        for (int j = 0; j < Cells; ++j)
        {
          vtkIdType square[4];
          const int di[4] = { 0, 1, 1, 0 }, dj[4] = { 0, 0, 1, 1 };
          for (int c = 0; c < 4; ++c)
          {
            std::array<int, 3> grid;
            grid[size_t(axis)] = side;
            grid[size_t((axis + 1) % 3)] = i + di[c];
            grid[size_t((axis + 2) % 3)] = j + dj[c];
            square[c] = vertex(grid);
          }
          const vtkIdType a[3] = { square[0], square[1], square[2] };
          const vtkIdType b[3] = { square[0], square[2], square[3] };
          const vtkIdType ra[3] = { square[0], square[2], square[1] };
          const vtkIdType rb[3] = { square[0], square[3], square[2] };
          triangles->InsertNextCell(3, side > 0 ? a : ra);
          triangles->InsertNextCell(3, side > 0 ? b : rb);
          face->InsertNextValue(2 * axis + (side > 0 ? 0 : 1));
          face->InsertNextValue(2 * axis + (side > 0 ? 0 : 1));
        }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(triangles);
  surface->GetCellData()->AddArray(face);
  return surface;
}

// The surface turned as ParaView's Transform filter turns it with Rotate = angles
// (vtkPVTransform: RotateZ, RotateX, RotateY, pre-multiplied).
vtkSmartPointer<vtkPolyData> rotated(vtkPolyData* surface, const double angles[3])
{
  vtkNew<vtkTransform> transform;
  transform->RotateZ(angles[2]);
  transform->RotateX(angles[0]);
  transform->RotateY(angles[1]);
  vtkNew<vtkPoints> points;
  transform->TransformPoints(surface->GetPoints(), points);
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(surface);
  result->SetPoints(points);
  return result;
}

struct Errors
{
  std::vector<std::string> messages;
  static void callback(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    static_cast<Errors*>(clientData)->messages.push_back(static_cast<const char*>(callData));
  }
  void watch(vtkObject* object)
  {
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(&Errors::callback);
    command->SetClientData(this);
    object->AddObserver(vtkCommand::ErrorEvent, command);
  }
  bool mention(const std::string& text) const
  {
    for (const std::string& m : this->messages)
      if (m.find(text) != std::string::npos)
        return true;
    return false;
  }
};

vtkSmartPointer<vtkUnstructuredGrid> tetrahedralize(vtkPolyData* surface)
{
  vtkNew<vtkHTTetrahedralize> tetrahedralize;
  tetrahedralize->SetInputData(surface);
  tetrahedralize->Update();
  auto mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  mesh->ShallowCopy(tetrahedralize->GetOutputDataObject(0));
  return mesh;
}

// For each boundary triangle of the partition's surface output, the cell of surface it
// lies on (closest to its centroid; split triangles lie inside their input triangle).
std::vector<vtkIdType> sourceCells(vtkPolyData* patches, vtkPolyData* surface)
{
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  std::vector<vtkIdType> cells;
  for (vtkIdType f = 0; f < patches->GetNumberOfCells(); ++f)
  {
    vtkIdType n;
    const vtkIdType* ids;
    patches->GetCellPoints(f, n, ids);
    double centroid[3] = { 0, 0, 0 }, x[3], closest[3], distance2;
    for (vtkIdType k = 0; k < n; ++k)
    {
      patches->GetPoint(ids[k], x);
      for (int d = 0; d < 3; ++d)
        centroid[d] += x[d] / double(n);
    }
    vtkIdType c = -1;
    int subId;
    locator->FindClosestPoint(centroid, closest, cell, c, subId, distance2);
    cells.push_back(c);
  }
  return cells;
}

double field(vtkFieldData* fields, const std::string& name)
{
  vtkDataArray* a = fields->GetArray(name.c_str());
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetComponent(0, 0) : std::nan("");
}

const char* const PatchNames[6] = { "front", "back", "left", "right", "top", "bottom" };
const char* const RuleNames[9] = { "labels", "closed_manifold", "six_patches", "connected",
  "disks", "three_patches_at_most", "opposites_apart", "four_neighbours", "eight_corners" };
}

TEST(PartitionFilter, ExplicitRotationGivesTheUnrotatedLabels)
{
  const double angles[3] = { 100, -35, 60 };
  vtkSmartPointer<vtkPolyData> surface = rotated(box(), angles);
  vtkSmartPointer<vtkUnstructuredGrid> mesh = tetrahedralize(surface);
  ASSERT_GT(mesh->GetNumberOfCells(), 0);

  for (const int frame : { int(vtkHTBoundaryPartition::Rotation), int(vtkHTBoundaryPartition::WorldAxes) })
  {
    vtkNew<vtkHTBoundaryPartition> partition;
    Errors errors;
    errors.watch(partition);
    partition->SetInputData(0, mesh);
    partition->SetFrame(frame);
    partition->SetFrameRotation(angles[0], angles[1], angles[2]);
    partition->Update();
    auto* patches = vtkPolyData::SafeDownCast(partition->GetOutputDataObject(1));
    vtkDataArray* patchId = patches->GetCellData()->GetArray("PatchId");
    ASSERT_TRUE(errors.messages.empty()) << errors.messages.front();
    ASSERT_NE(patchId, nullptr);
    const std::vector<vtkIdType> cells = sourceCells(patches, surface);
    vtkDataArray* face = surface->GetCellData()->GetArray("Face");
    int differing = 0;
    for (vtkIdType f = 0; f < patches->GetNumberOfCells(); ++f)
      differing += int(patchId->GetComponent(f, 0)) != int(face->GetComponent(cells[size_t(f)], 0));
    if (frame == vtkHTBoundaryPartition::Rotation)
    {
      EXPECT_EQ(differing, 0) << "of " << patches->GetNumberOfCells();
      EXPECT_NEAR(field(patches->GetFieldData(), "PartitionFidelity"), 0.0, 1e-9);
    }
    else // the world axes do not see the box's faces
      EXPECT_GT(differing, patches->GetNumberOfCells() / 6);
  }
}

TEST(PartitionFilter, QualityFiguresOfABox)
{
  vtkSmartPointer<vtkPolyData> surface = box();
  vtkNew<vtkHTBoundaryPartition> partition;
  partition->SetInputData(0, tetrahedralize(surface));
  partition->SetFrame(vtkHTBoundaryPartition::WorldAxes);
  partition->Update();
  const double area[6] = { Size[1] * Size[2], Size[1] * Size[2], Size[0] * Size[2],
    Size[0] * Size[2], Size[0] * Size[1], Size[0] * Size[1] };
  for (int port = 0; port < 2; ++port)
  {
    vtkFieldData* fields = partition->GetOutputDataObject(port)->GetFieldData();
    EXPECT_EQ(field(fields, "LayoutValid"), 1.0);
    for (const char* rule : RuleNames)
      EXPECT_EQ(field(fields, std::string("LayoutRule_") + rule), 1.0) << rule;
    EXPECT_NEAR(field(fields, "PartitionFidelity"), 0.0, 1e-9);
    EXPECT_GT(field(fields, "PartitionEnergy"), 0.0); // the borders cost
    // The box's 12 edges, Cells edges each, and nothing else.
    EXPECT_EQ(field(fields, "LayoutBorderEdges"), 12.0 * Cells);
    EXPECT_EQ(field(fields, "LayoutCorners"), 8.0);
    EXPECT_EQ(field(fields, "LockedTriangles"), 0.0);
    for (int p = 0; p < 6; ++p)
      EXPECT_NEAR(field(fields, std::string("PatchArea_") + PatchNames[p]), area[p], 1e-9)
        << PatchNames[p];
    auto* method = vtkStringArray::SafeDownCast(fields->GetAbstractArray("PartitionMethod"));
    ASSERT_NE(method, nullptr);
    EXPECT_FALSE(method->GetValue(0).empty());
    vtkDataArray* frame = fields->GetArray("PartitionFrame");
    ASSERT_NE(frame, nullptr);
    ASSERT_EQ(frame->GetNumberOfComponents(), 9);
    for (int k = 0; k < 9; ++k)
      EXPECT_EQ(frame->GetComponent(0, k), k % 4 == 0 ? 1.0 : 0.0);
  }
}

TEST(PartitionFilter, LockedLabelsAreKeptExactly)
{
  // The row of front squares along the top edge is locked to top, one square in the
  // middle of the left face to left, and the rest is free.
  vtkSmartPointer<vtkPolyData> surface = box();
  vtkDataArray* face = surface->GetCellData()->GetArray("Face");
  vtkNew<vtkIntArray> locked;
  locked->SetName("LockedPatchId");
  int expectedLocked = 0;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    double centroid[3] = { 0, 0, 0 }, x[3];
    vtkIdType n;
    const vtkIdType* ids;
    surface->GetCellPoints(c, n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      surface->GetPoint(ids[k], x);
      for (int d = 0; d < 3; ++d)
        centroid[d] += x[d] / 3.0;
    }
    int label = -1;
    if (int(face->GetComponent(c, 0)) == 0 && centroid[2] > Size[2] * (1 - 1.0 / Cells))
      label = 4;
    if (int(face->GetComponent(c, 0)) == 2 && std::abs(centroid[0] - 1.5) < 0.25 &&
      std::abs(centroid[2] - 1.0) < 0.17)
      label = 2;
    locked->InsertNextValue(label);
    expectedLocked += label >= 0;
  }
  surface->GetCellData()->AddArray(locked);
  ASSERT_EQ(expectedLocked, 2 * Cells + 2);

  vtkNew<vtkHTBoundaryPartition> partition;
  Errors errors;
  errors.watch(partition);
  partition->SetInputData(0, tetrahedralize(surface));
  partition->SetInputData(1, surface);
  partition->SetFrame(vtkHTBoundaryPartition::WorldAxes);
  partition->Update();
  ASSERT_TRUE(errors.messages.empty()) << errors.messages.front();
  auto* patches = vtkPolyData::SafeDownCast(partition->GetOutputDataObject(1));
  vtkDataArray* patchId = patches->GetCellData()->GetArray("PatchId");
  ASSERT_NE(patchId, nullptr);
  const std::vector<vtkIdType> cells = sourceCells(patches, surface);
  int lockedSeen = 0, broken = 0, movedOffFront = 0;
  for (vtkIdType f = 0; f < patches->GetNumberOfCells(); ++f)
  {
    const int lock = locked->GetValue(cells[size_t(f)]);
    lockedSeen += lock >= 0;
    broken += lock >= 0 && int(patchId->GetComponent(f, 0)) != lock;
    movedOffFront += lock == 4;
  }
  EXPECT_EQ(broken, 0);
  EXPECT_GE(lockedSeen, expectedLocked); // more when the flat split cut locked triangles
  EXPECT_GE(movedOffFront, 2 * Cells);
  EXPECT_EQ(field(patches->GetFieldData(), "LockedTriangles"), double(lockedSeen));
  // Without the locks the row stays on front: the locks did something.
  vtkNew<vtkHTBoundaryPartition> free;
  free->SetInputData(0, tetrahedralize(surface));
  free->SetFrame(vtkHTBoundaryPartition::WorldAxes);
  free->Update();
  auto* freePatches = vtkPolyData::SafeDownCast(free->GetOutputDataObject(1));
  const std::vector<vtkIdType> freeCells = sourceCells(freePatches, surface);
  vtkDataArray* freeIds = freePatches->GetCellData()->GetArray("PatchId");
  int naturalLabels = 0, lockedRowCells = 0;
  for (vtkIdType f = 0; f < freePatches->GetNumberOfCells(); ++f)
    if (locked->GetValue(freeCells[size_t(f)]) == 4)
    {
      ++lockedRowCells;
      naturalLabels += int(freeIds->GetComponent(f, 0)) == 0;
    }
  EXPECT_EQ(naturalLabels, lockedRowCells);
}

TEST(PartitionFilter, InvalidLockedArraysAreClearErrors)
{
  vtkSmartPointer<vtkPolyData> surface = box();
  vtkSmartPointer<vtkUnstructuredGrid> mesh = tetrahedralize(surface);
  const vtkIdType cells = surface->GetNumberOfCells();
  struct Case
  {
    std::string name;
    vtkIdType size;
    int badValue;
    std::string expected;
  };
  const Case cases[] = {
    { "short", cells - 1, -1,
      "the locked label array 'LockedPatchId' has " + std::to_string(cells - 1) + " tuples" },
    { "seven", cells, 7, "the locked label array 'LockedPatchId' has the value 7 on cell 5, expected -1 (free) or 0..5" },
    { "minus two", cells, -2, "the value -2 on cell 5" },
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkPolyData> labelled;
    labelled->ShallowCopy(surface);
    vtkNew<vtkIntArray> locked;
    locked->SetName("LockedPatchId");
    for (vtkIdType k = 0; k < c.size; ++k)
      locked->InsertNextValue(k == 5 ? c.badValue : -1);
    labelled->GetCellData()->AddArray(locked);
    vtkNew<vtkHTBoundaryPartition> partition;
    Errors errors;
    errors.watch(partition);
    partition->SetInputData(0, mesh);
    partition->SetInputData(1, labelled);
    partition->Update();
    EXPECT_TRUE(errors.mention(c.expected))
      << c.name << ": " << (errors.messages.empty() ? "no error" : errors.messages.front());
    EXPECT_EQ(vtkPolyData::SafeDownCast(partition->GetOutputDataObject(1))->GetNumberOfCells(), 0)
      << c.name;
  }
}
