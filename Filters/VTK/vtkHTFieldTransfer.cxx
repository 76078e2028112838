#include "vtkHTFieldTransfer.h"

#include "vtkHTCoreAdapter.h"
#include "vtkHTCuboidCorrespondence.h"
#include "vtkHTParallel.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <set>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkHTFieldTransfer);

vtkHTFieldTransfer::vtkHTFieldTransfer()
{
  this->SetNumberOfInputPorts(2);
}

int vtkHTFieldTransfer::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

namespace
{
// The source's arrays minus those that describe its own parameterization.
template <typename Data>
void copyableArrays(Data* data, Data* selection)
{
  static const std::set<std::string> own = { "u", "v", "w", "UVW", "ParameterCoordinates",
    "HarmonicU", "HarmonicV", "HarmonicW", "ClosedFormH", "ExactCorrection", "PatchMask",
    "SurfacePointId", "FormU", "FormV", "FormW", "JacobianDeterminant", "Orientation",
    "MorphTarget", "TransferStatus", "FieldTransferStatus" };
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = data->GetAbstractArray(a);
    if (array && array->GetName() && !own.count(array->GetName()))
      selection->AddArray(array);
  }
}
}

int vtkHTFieldTransfer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const vtkSmartPointer<vtkUnstructuredGrid> source =
    vtkHTParallel::gatherOnRoot(vtkUnstructuredGrid::GetData(inputVector[0]));
  const vtkSmartPointer<vtkUnstructuredGrid> target =
    vtkHTParallel::gatherOnRoot(vtkUnstructuredGrid::GetData(inputVector[1]));
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  if (!vtkHTParallel::isRoot())
    return 1;
  vtkHTCoreAdapter::reportStage(this, 0.0, "locators");
  // Locate the target's parameters in the source's parameter mesh: the correspondence
  // built "from" the target "to" the source.
  vtkHTCuboidCorrespondence map;
  const ht::Status ok = map.Build(target, source);
  if (!ok)
  {
    vtkErrorMacro(<< "Field transfer: " << ok.message);
    return 0;
  }
  if (!vtkHTCoreAdapter::reportStage(this, 0.2, "locate the points"))
  {
    vtkErrorMacro("Cancelled before locating the points; the output is empty.");
    return 0;
  }
  output->ShallowCopy(target);
  {
    // The check's fields go on a copy: the target's own field data is left as it is.
    vtkNew<vtkFieldData> fields;
    fields->ShallowCopy(target->GetFieldData());
    output->SetFieldData(fields);
    vtkHTFrameCheck frames;
    frames.Check(source, target);
    frames.AddFields(fields);
    const std::string frameWarning = frames.Warning();
    if (!frameWarning.empty())
      vtkWarningMacro(<< "Field transfer: " << frameWarning << ".");
  }
  vtkDataArray* uvw = target->GetPointData()->GetArray("UVW");
  const vtkIdType np = target->GetNumberOfPoints();
  std::vector<double> parameters(static_cast<size_t>(3 * np));
  for (vtkIdType i = 0; i < np; ++i)
    uvw->GetTuple(i, &parameters[size_t(3 * i)]);
  std::vector<vtkIdType> cells(static_cast<size_t>(np));
  std::vector<double> weights(static_cast<size_t>(4 * np));
  vtkNew<vtkSignedCharArray> status;
  status->SetName("FieldTransferStatus");
  status->SetNumberOfTuples(np);
  const vtkIdType outside =
    map.LocateParameters(parameters.data(), np, cells.data(), weights.data(), status->GetPointer(0));
  if (!vtkHTCoreAdapter::reportStage(this, 0.5, "interpolate point data"))
  {
    output->Initialize();
    vtkErrorMacro("Cancelled before interpolating; the output is empty.");
    return 0;
  }

  vtkNew<vtkPointData> sourcePoints;
  copyableArrays(source->GetPointData(), sourcePoints.Get());
  vtkPointData* outPoints = output->GetPointData();
  vtkNew<vtkPointData> moved;
  moved->InterpolateAllocate(sourcePoints, np);
  vtkNew<vtkIdList> ids;
  for (vtkIdType i = 0; i < np; ++i)
  {
    ids->Reset();
    if (cells[size_t(i)] >= 0)
      source->GetCellPoints(cells[size_t(i)], ids);
    if (ids->GetNumberOfIds() == 4)
      moved->InterpolatePoint(sourcePoints, i, ids, &weights[size_t(4 * i)]);
    else
      moved->NullData(i);
  }
  for (int a = 0; a < moved->GetNumberOfArrays(); ++a)
    outPoints->AddArray(moved->GetAbstractArray(a));
  outPoints->AddArray(status);

  // Cell data: the source cell containing each target tet's centroid parameters.
  vtkHTCoreAdapter::reportStage(this, 0.7, "cell data");
  vtkNew<vtkCellData> sourceCells;
  copyableArrays(source->GetCellData(), sourceCells.Get());
  if (sourceCells->GetNumberOfArrays() > 0)
  {
    const vtkIdType nc = target->GetNumberOfCells();
    std::vector<double> centroids(static_cast<size_t>(3 * nc), 0.0);
    for (vtkIdType c = 0; c < nc; ++c)
    {
      vtkIdType n;
      const vtkIdType* pts;
      target->GetCellPoints(c, n, pts);
      for (vtkIdType k = 0; k < n; ++k)
        for (int d = 0; d < 3; ++d)
          centroids[size_t(3 * c + d)] += parameters[size_t(3 * pts[k] + d)] / double(n);
    }
    std::vector<vtkIdType> containing(static_cast<size_t>(nc));
    std::vector<double> cellWeights(static_cast<size_t>(4 * nc));
    map.LocateParameters(centroids.data(), nc, containing.data(), cellWeights.data());
    vtkNew<vtkCellData> movedCells;
    movedCells->CopyAllocate(sourceCells, nc);
    for (vtkIdType c = 0; c < nc; ++c)
      movedCells->CopyData(sourceCells, std::max<vtkIdType>(containing[size_t(c)], 0), c);
    for (int a = 0; a < movedCells->GetNumberOfArrays(); ++a)
      output->GetCellData()->AddArray(movedCells->GetAbstractArray(a));
  }
  vtkHTCoreAdapter::setField(output->GetFieldData(), "PointsNotLocated", double(outside));
  if (outside > 0)
    vtkWarningMacro(<< outside << " of " << np
                    << " target points were not inside the source's parameter mesh "
                       "(FieldTransferStatus = 1): the closest source cell was used.");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkHTFieldTransfer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
