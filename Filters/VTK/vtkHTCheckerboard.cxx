#include "vtkHTCheckerboard.h"

#include "vtkHTCoreAdapter.h"

#include "vtkAppendFilter.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkAbstractArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkTableBasedClipDataSet.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>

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
    for (int axis = 0; axis < 3; ++axis)
    {
      mesh = cutAlong(this, mesh, axis, n[axis], 0.9 * axis / 3.0, 0.9 * (axis + 1) / 3.0);
      if (!mesh)
      {
        vtkErrorMacro("Cancelled.");
        return 0;
      }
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
