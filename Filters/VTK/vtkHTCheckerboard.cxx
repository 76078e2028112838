#include "vtkHTCheckerboard.h"

#include "vtkHTCoreAdapter.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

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
}

int vtkHTCheckerboard::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  if (!input || !output)
    return 0;
  output->ShallowCopy(input);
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

  const vtkIdType np = input->GetNumberOfPoints();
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
  this->UpdateProgress(0.5);

  const vtkIdType nc = input->GetNumberOfCells();
  vtkNew<vtkUnsignedCharArray> cellParity;
  cellParity->SetName("CheckerboardCell");
  cellParity->SetNumberOfTuples(nc);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nc; ++c)
  {
    input->GetCellPoints(c, ids);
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
}
