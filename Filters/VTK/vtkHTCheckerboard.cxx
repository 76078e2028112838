#include "vtkHTCheckerboard.h"

#include "vtkHTCoreAdapter.h"

#include "vtkAppendFilter.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkAbstractArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkTableBasedClipDataSet.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkHTCheckerboard);

namespace
{
// Parity (0 even, 1 odd) of the box holding the parameters x, with n boxes per unit along
// each axis. The far faces (x = 1) belong to the last box.
int parity(const double x[3], const double n[3])
{
  long long sum = 0;
  for (int k = 0; k < 3; ++k)
  {
    const double cells = std::max(1.0, std::ceil(n[k] - 1e-9));
    sum += static_cast<long long>(std::clamp(std::floor(n[k] * x[k]), 0.0, cells - 1.0));
  }
  return int(sum & 1);
}

// The scalar the cuts follow (one parameter of UVW), removed from the output.
constexpr const char* kCutArray = "vtkHTCheckerboardCut";
const char* const kCutStages[3] = { "cut along u", "cut along v", "cut along w" };

// Makes active in `to` the arrays of the same names as the active ones of `from`.
void restoreActiveArrays(vtkDataSetAttributes* from, vtkDataSetAttributes* to)
{
  for (int attribute = 0; attribute < vtkDataSetAttributes::NUM_ATTRIBUTES; ++attribute)
  {
    vtkAbstractArray* active = from->GetAbstractAttribute(attribute);
    if (active && active->GetName() && to->GetAbstractArray(active->GetName()))
      to->SetActiveAttribute(active->GetName(), attribute);
  }
}

// The hexahedra of mesh that straddle value of its cut scalar, each split into tetrahedra
// (vtkHexahedron::Triangulate, on the hexahedron's own points), the other cells as they
// are; mesh itself when no hexahedron straddles. vtkTableBasedClipDataSet's clip of the
// hexahedra that the earlier cuts make (pieces of wedges cut along a second parameter) does
// not keep their volume: on Data/blob.vtp's harmonic map with 8 boxes, the two sides of a
// clipped hexahedron came out 5-8% of its volume off, 6e-5 of the whole in all
// (vtkCellSizeFilter), while the clips of tetrahedra, wedges and pyramids keep the volume
// to rounding. A hexahedron here has planar faces (it is a piece of a tet cut by planes),
// so splitting it into tetrahedra loses nothing, and the tetrahedra are clipped instead.
vtkSmartPointer<vtkUnstructuredGrid> splitStraddlingHexahedra(vtkUnstructuredGrid* mesh, double value)
{
  vtkDataArray* scalar = mesh->GetPointData()->GetArray(kCutArray);
  const vtkIdType cellCount = mesh->GetNumberOfCells();
  std::vector<char> split(cellCount, 0);
  vtkIdType splitCount = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cellCount; ++c)
  {
    if (mesh->GetCellType(c) != VTK_HEXAHEDRON)
      continue;
    mesh->GetCellPoints(c, ids);
    bool below = false, above = false;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const double x = scalar->GetComponent(ids->GetId(k), 0);
      below = below || x < value;
      above = above || x > value;
    }
    split[c] = below && above;
    splitCount += split[c];
  }
  if (splitCount == 0)
    return mesh;
  // The new cells, and for each the cell of mesh it comes from (for the cell data).
  vtkNew<vtkCellArray> cells;
  cells->AllocateEstimate(cellCount + 5 * splitCount, 4);
  vtkNew<vtkUnsignedCharArray> types;
  types->Allocate(cellCount + 5 * splitCount);
  vtkNew<vtkIdList> source;
  source->Allocate(cellCount + 5 * splitCount);
  vtkNew<vtkGenericCell> cell;
  vtkNew<vtkIdList> tetIds;
  vtkNew<vtkPoints> tetPoints;
  for (vtkIdType c = 0; c < cellCount; ++c)
  {
    if (!split[c])
    {
      mesh->GetCellPoints(c, ids);
      cells->InsertNextCell(ids);
      types->InsertNextValue(static_cast<unsigned char>(mesh->GetCellType(c)));
      source->InsertNextId(c);
      continue;
    }
    mesh->GetCell(c, cell);
    cell->Triangulate(0, tetIds, tetPoints); // tetIds: the mesh's point ids, 4 per tetrahedron
    for (vtkIdType t = 0; t + 3 < tetIds->GetNumberOfIds(); t += 4)
    {
      const vtkIdType tet[4] = { tetIds->GetId(t), tetIds->GetId(t + 1), tetIds->GetId(t + 2), tetIds->GetId(t + 3) };
      cells->InsertNextCell(4, tet);
      types->InsertNextValue(VTK_TETRA);
      source->InsertNextId(c);
    }
  }
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->SetPoints(mesh->GetPoints());
  out->GetPointData()->ShallowCopy(mesh->GetPointData());
  out->GetFieldData()->ShallowCopy(mesh->GetFieldData());
  out->SetCells(types, cells);
  vtkCellData* from = mesh->GetCellData();
  for (int a = 0; a < from->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = from->GetAbstractArray(a);
    vtkSmartPointer<vtkAbstractArray> copy = vtk::TakeSmartPointer(array->NewInstance());
    copy->SetName(array->GetName());
    copy->SetNumberOfComponents(array->GetNumberOfComponents());
    copy->SetNumberOfTuples(source->GetNumberOfIds());
    array->GetTuples(source, copy);
    out->GetCellData()->AddArray(copy);
  }
  restoreActiveArrays(from, out->GetCellData());
  return out;
}

// Cuts mesh along the planes x_axis = i / n (i = 1 .. boxes - 1) of the parameter array
// UVW, slab by slab: each clip keeps the part above the border as the rest to cut and sets
// the part below aside. The slabs are appended with their shared border points merged, so
// the border faces are inner faces of one mesh. Returns null when the algorithm is asked to stop.
vtkSmartPointer<vtkUnstructuredGrid> cutAlong(
  vtkAlgorithm* algorithm, vtkDataSet* mesh, int axis, double n, double first, double last)
{
  const int boxes = int(std::max(1.0, std::ceil(n - 1e-9)));
  auto coordinate = [axis](vtkDataSet* data) {
    vtkDataArray* uvw = data->GetPointData()->GetArray("UVW");
    vtkNew<vtkDoubleArray> values;
    values->SetName(kCutArray);
    values->SetNumberOfTuples(data->GetNumberOfPoints());
    for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
      values->SetValue(i, uvw->GetComponent(i, axis));
    // Made the active scalars, which the clip does not pass on (SetActiveScalars keeps the
    // array that was active, SetScalars would remove it).
    data->GetPointData()->AddArray(values);
    data->GetPointData()->SetActiveScalars(kCutArray);
  };
  vtkSmartPointer<vtkDataSet> rest = mesh;
  vtkNew<vtkAppendFilter> slabs;
  slabs->MergePointsOn();
  // The two sides of a clip interpolate their border points along the edges in opposite
  // directions, which may differ in the last bits: merge within 1e-10 of the mesh's size.
  slabs->SetTolerance(1e-10 * std::max(mesh->GetLength(), 1e-300));
  slabs->ToleranceIsAbsoluteOn();
  for (int i = 1; i < boxes && rest->GetNumberOfCells() > 0; ++i)
  {
    if (!vtkHTCoreAdapter::reportStage(algorithm, first + (last - first) * (i - 1) / boxes, kCutStages[axis]))
      return nullptr;
    const double border = i / n;
    coordinate(rest);
    double range[2];
    rest->GetPointData()->GetArray(kCutArray)->GetRange(range);
    if (range[1] <= border)
      break; // all of the rest is below this border: it is the last slab
    if (range[0] >= border)
      continue; // all above
    if (auto grid = vtkUnstructuredGrid::SafeDownCast(rest))
      rest = splitStraddlingHexahedra(grid, border);
    vtkNew<vtkTableBasedClipDataSet> clip;
    clip->SetInputData(rest);
    clip->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, kCutArray);
    clip->SetValue(border);
    clip->GenerateClippedOutputOn();
    clip->Update();
    vtkNew<vtkUnstructuredGrid> below;
    below->ShallowCopy(clip->GetClippedOutput());
    slabs->AddInputData(below);
    rest = vtkSmartPointer<vtkUnstructuredGrid>::New();
    rest->ShallowCopy(clip->GetOutput());
  }
  slabs->AddInputData(rest);
  slabs->Update();
  vtkSmartPointer<vtkUnstructuredGrid> cut = slabs->GetOutput();
  cut->GetPointData()->RemoveArray(kCutArray);
  return cut;
}

// The point arrays of vtkIdType of `from` (SurfacePointId), which the clips do not
// interpolate and so drop: carried to the points of `to` that lie on a point of `from`
// (within tolerance: the cuts keep the points they do not make, and the slabs' merge moves
// none farther), -1 at the points the cuts made.
void carryIdArrays(vtkDataSet* from, vtkUnstructuredGrid* to, double tolerance)
{
  std::vector<vtkIdTypeArray*> arrays;
  for (int a = 0; a < from->GetPointData()->GetNumberOfArrays(); ++a)
  {
    auto ids = vtkIdTypeArray::SafeDownCast(from->GetPointData()->GetAbstractArray(a));
    if (ids && ids->GetName() && !to->GetPointData()->GetAbstractArray(ids->GetName()))
      arrays.push_back(ids);
  }
  if (arrays.empty() || to->GetNumberOfPoints() == 0)
    return;
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(from);
  locator->BuildLocator();
  std::vector<vtkSmartPointer<vtkIdTypeArray>> carried;
  for (vtkIdTypeArray* ids : arrays)
  {
    auto values = vtkSmartPointer<vtkIdTypeArray>::New();
    values->SetName(ids->GetName());
    values->SetNumberOfComponents(ids->GetNumberOfComponents());
    values->SetNumberOfTuples(to->GetNumberOfPoints());
    values->Fill(-1);
    carried.push_back(values);
  }
  for (vtkIdType p = 0; p < to->GetNumberOfPoints(); ++p)
  {
    double x[3], distance2;
    to->GetPoint(p, x);
    const vtkIdType source = locator->FindClosestPointWithinRadius(tolerance, x, distance2);
    if (source < 0)
      continue;
    for (size_t a = 0; a < arrays.size(); ++a)
      carried[a]->SetTuple(p, source, arrays[a]);
  }
  for (auto& values : carried)
    to->GetPointData()->AddArray(values);
}

}

int vtkHTCheckerboard::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkHTCheckerboard::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  if (!input || !output)
    return 0;
  if (input->GetNumberOfPoints() == 0)
    return 1;
  vtkDataArray* uvw = input->GetPointData()->GetArray("UVW");
  if (!uvw || uvw->GetNumberOfComponents() != 3)
  {
    vtkErrorMacro("The input has no 3-component point array 'UVW': apply HT Cuboid Map first.");
    return 0;
  }

  // Boxes per unit of u, v, w.
  double n[3] = { double(this->Cells), double(this->Cells), double(this->Cells) };
  vtkDataArray* scales = input->GetFieldData()->GetArray("Scales");
  if (this->EqualCubes && scales && scales->GetNumberOfValues() == 3)
  {
    const double c[3] = { scales->GetComponent(0, 0), scales->GetComponent(1, 0), scales->GetComponent(2, 0) };
    const double longest = std::max({ c[0], c[1], c[2] });
    if (longest > 0 && c[0] > 0 && c[1] > 0 && c[2] > 0)
      for (int k = 0; k < 3; ++k)
        n[k] = this->Cells * c[k] / longest;
  }
  else if (this->EqualCubes)
    vtkWarningMacro("No 'Scales' field (from HT Cuboid Map): the boxes are Cells along each of u, v, w.");

  // The input as an unstructured grid (a structured grid's hexahedra become cells of it).
  vtkNew<vtkAppendFilter> copy;
  copy->SetInputData(input);
  copy->Update();
  vtkSmartPointer<vtkUnstructuredGrid> mesh = copy->GetOutput();
  if (this->CutAtBorders)
  {
    vtkSmartPointer<vtkUnstructuredGrid> uncut = mesh;
    for (int axis = 0; axis < 3; ++axis)
    {
      mesh = cutAlong(this, mesh, axis, n[axis], 0.9 * axis / 3.0, 0.9 * (axis + 1) / 3.0);
      if (!mesh)
      {
        vtkErrorMacro("Cancelled.");
        return 0;
      }
    }
    carryIdArrays(uncut, mesh, 1e-10 * std::max(uncut->GetLength(), 1e-300));
  }
  output->ShallowCopy(mesh);
  output->GetFieldData()->PassData(input->GetFieldData());
  // The input's active arrays stay active (the cuts drop them), so that ParaView colours
  // the output as it coloured the input.
  restoreActiveArrays(input->GetPointData(), output->GetPointData());
  restoreActiveArrays(input->GetCellData(), output->GetCellData());
  if (!vtkHTCoreAdapter::reportStage(this, 0.9, "colour the boxes"))
  {
    vtkErrorMacro("Cancelled.");
    output->Initialize();
    return 0;
  }

  uvw = output->GetPointData()->GetArray("UVW");
  const vtkIdType np = output->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> wave;
  wave->SetName("Checkerboard");
  wave->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    double x[3];
    uvw->GetTuple(i, x);
    double value = 1.0;
    for (int k = 0; k < 3; ++k)
      value *= std::sin(vtkMath::Pi() * n[k] * x[k]);
    wave->SetValue(i, value);
  }
  output->GetPointData()->AddArray(wave);

  const vtkIdType nc = output->GetNumberOfCells();
  vtkNew<vtkUnsignedCharArray> cellParity;
  cellParity->SetName("CheckerboardCell");
  cellParity->SetNumberOfTuples(nc);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nc; ++c)
  {
    output->GetCellPoints(c, ids);
    double centroid[3] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      for (int d = 0; d < 3; ++d)
        centroid[d] += uvw->GetComponent(ids->GetId(k), d) / double(ids->GetNumberOfIds());
    cellParity->SetValue(c, static_cast<unsigned char>(ids->GetNumberOfIds() > 0 ? parity(centroid, n) : 0));
  }
  output->GetCellData()->AddArray(cellParity);
  vtkHTCoreAdapter::setField(output->GetFieldData(), "CheckerboardBoxesU", n[0]);
  vtkHTCoreAdapter::setField(output->GetFieldData(), "CheckerboardBoxesV", n[1]);
  vtkHTCoreAdapter::setField(output->GetFieldData(), "CheckerboardBoxesW", n[2]);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkHTCheckerboard::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Cells: " << this->Cells << "\n";
  os << indent << "EqualCubes: " << this->EqualCubes << "\n";
  os << indent << "CutAtBorders: " << this->CutAtBorders << "\n";
}
