#include "vtkHTHexMesh.h"

#include "vtkHTCoreAdapter.h"
#include "vtkHTCuboidCorrespondence.h"
#include "vtkHTParallel.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMeshQuality.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkHTHexMesh);

int vtkHTHexMesh::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkHTHexMesh::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const int extent[6] = { 0, std::max(2, this->Dimensions[0]) - 1, 0, std::max(2, this->Dimensions[1]) - 1, 0,
    std::max(2, this->Dimensions[2]) - 1 };
  outputVector->GetInformationObject(0)->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

int vtkHTHexMesh::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const vtkSmartPointer<vtkUnstructuredGrid> input =
    vtkHTParallel::gatherOnRoot(vtkUnstructuredGrid::GetData(inputVector[0]));
  vtkStructuredGrid* output = vtkStructuredGrid::GetData(outputVector);
  if (!vtkHTParallel::isRoot())
    return 1;
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkWarningMacro("Empty input: no hexahedral mesh.");
    return 1;
  }
  vtkHTCoreAdapter::reportStage(this, 0.0, "locators");
  vtkHTCuboidCorrespondence map;
  const ht::Status ok = map.Build(input, input);
  if (!ok)
  {
    vtkErrorMacro(<< "Hex mesh: " << ok.message);
    return 0;
  }
  int n[3];
  for (int d = 0; d < 3; ++d)
    n[d] = std::max(2, this->Dimensions[d]);
  const vtkIdType count = vtkIdType(n[0]) * n[1] * n[2];
  std::vector<double> uvw(static_cast<size_t>(3 * count)), mapped(static_cast<size_t>(3 * count));
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        const vtkIdType id = i + vtkIdType(n[0]) * (j + vtkIdType(n[1]) * k);
        uvw[size_t(3 * id)] = double(i) / (n[0] - 1);
        uvw[size_t(3 * id + 1)] = double(j) / (n[1] - 1);
        uvw[size_t(3 * id + 2)] = double(k) / (n[2] - 1);
      }
  if (!vtkHTCoreAdapter::reportStage(this, 0.1, "locate the grid points"))
  {
    vtkErrorMacro("Cancelled before locating the grid points; the output is empty.");
    return 0;
  }
  vtkIdType outside = 0;
  map.MapParameters(uvw.data(), count, mapped.data(), nullptr, &outside);
  if (!vtkHTCoreAdapter::reportStage(this, 0.7, "scaled Jacobian"))
  {
    vtkErrorMacro("Cancelled before measuring the hexahedra; the output is empty.");
    return 0;
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(count);
  for (vtkIdType p = 0; p < count; ++p)
    points->SetPoint(p, &mapped[size_t(3 * p)]);
  output->SetDimensions(n);
  output->SetPoints(points);
  vtkNew<vtkDoubleArray> parameters;
  parameters->SetName("UVW");
  parameters->SetNumberOfComponents(3);
  parameters->SetNumberOfTuples(count);
  for (vtkIdType p = 0; p < count; ++p)
    parameters->SetTypedTuple(p, &uvw[size_t(3 * p)]);
  output->GetPointData()->AddArray(parameters);

  vtkNew<vtkMeshQuality> quality;
  quality->SetInputData(output);
  quality->SetHexQualityMeasureToScaledJacobian();
  quality->Update();
  vtkDataArray* scaled = quality->GetOutput()->GetCellData()->GetArray("Quality");
  double minimum = 1.0;
  vtkIdType inverted = 0;
  if (scaled)
  {
    vtkSmartPointer<vtkDataArray> copy = vtk::TakeSmartPointer(scaled->NewInstance());
    copy->DeepCopy(scaled);
    copy->SetName("ScaledJacobian");
    output->GetCellData()->AddArray(copy);
    for (vtkIdType c = 0; c < copy->GetNumberOfTuples(); ++c)
    {
      minimum = std::min(minimum, copy->GetTuple1(c));
      inverted += copy->GetTuple1(c) <= 0;
    }
  }
  vtkHTCoreAdapter::setField(output->GetFieldData(), "MinScaledJacobian", minimum);
  vtkHTCoreAdapter::setField(output->GetFieldData(), "InvertedHexahedra", double(inverted));
  vtkHTCoreAdapter::setField(output->GetFieldData(), "PointsNotLocated", double(outside));
  if (inverted > 0)
    vtkWarningMacro(<< inverted << " hexahedra are inverted (scaled Jacobian <= 0).");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkHTHexMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
}
