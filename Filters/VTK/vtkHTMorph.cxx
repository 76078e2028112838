#include "vtkHTMorph.h"

#include "BoundarySurface.h"
#include "vtkHTCoreAdapter.h"
#include "vtkHTCuboidCorrespondence.h"
#include "vtkHTParallel.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkHTMorph);

// psi for M1's vertices and M1's boundary triangles, valid while the inputs are unchanged.
struct vtkHTMorph::Cache
{
  vtkMTimeType sourceTime = 0, targetTime = 0;
  ht::Points start, end; // #V by 3: x and psi(x)
  vtkSmartPointer<vtkCellArray> boundary;
  vtkIdType outsideTarget = 0;
};

vtkHTMorph::vtkHTMorph()
  : Cached(new Cache)
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(3);
}

vtkHTMorph::~vtkHTMorph() = default;

int vtkHTMorph::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port < 2 ? "vtkUnstructuredGrid" : "vtkPolyData");
  if (port == 2)
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkHTMorph::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

vtkTypeBool vtkHTMorph::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
    return this->RequestInformation(request, inputVector, outputVector);
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
    return this->RequestData(request, inputVector, outputVector);
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkHTMorph::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  std::vector<double> times(static_cast<size_t>(this->NumberOfFrames));
  for (int i = 0; i < this->NumberOfFrames; ++i)
    times[size_t(i)] = double(i) / (this->NumberOfFrames - 1);
  const double range[2] = { 0.0, 1.0 };
  for (int port = 0; port < 3; ++port)
  {
    vtkInformation* info = outputVector->GetInformationObject(port);
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), this->NumberOfFrames);
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

int vtkHTMorph::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const vtkSmartPointer<vtkUnstructuredGrid> source =
    vtkHTParallel::gatherOnRoot(vtkUnstructuredGrid::GetData(inputVector[0]));
  const vtkSmartPointer<vtkUnstructuredGrid> target =
    vtkHTParallel::gatherOnRoot(vtkUnstructuredGrid::GetData(inputVector[1]));
  const vtkSmartPointer<vtkPolyData> structure =
    vtkHTParallel::gatherOnRoot(vtkPolyData::GetData(inputVector[2]));
  vtkUnstructuredGrid* solid = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* boundary = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* structureOut = vtkPolyData::GetData(outputVector, 2);
  if (!vtkHTParallel::isRoot())
    return 1;
  if (!source || !target || source->GetNumberOfCells() == 0 || target->GetNumberOfCells() == 0)
  {
    vtkWarningMacro("The morph needs a parameterized source and target.");
    return 1;
  }

  Cache& cache = *this->Cached;
  if (cache.sourceTime != source->GetMTime() || cache.targetTime != target->GetMTime() ||
    cache.start.rows() != source->GetNumberOfPoints())
  {
    vtkHTCoreAdapter::reportStage(this, 0.0, "locators");
    vtkHTCuboidCorrespondence map;
    const ht::Status ok = map.Build(source, target);
    vtkDataArray* uvw = source->GetPointData()->GetArray("UVW");
    ht::TetMesh mesh;
    const ht::Status tetsOk = ok ? vtkHTCoreAdapter::toTetMesh(source, mesh) : ok;
    if (!ok || !tetsOk)
    {
      vtkErrorMacro(<< "Morph: " << (ok ? tetsOk.message : ok.message));
      return 0;
    }
    vtkHTFrameCheck frames;
    frames.Check(source, target);
    const std::string frameWarning = frames.Warning();
    if (!frameWarning.empty())
      vtkWarningMacro(<< "Morph: " << frameWarning << ".");
    const vtkIdType n = source->GetNumberOfPoints();
    ht::Points parameters(n, 3);
    for (vtkIdType i = 0; i < n; ++i)
      uvw->GetTuple(i, &parameters(i, 0));
    if (!vtkHTCoreAdapter::reportStage(this, 0.3, "map the vertices"))
    {
      vtkErrorMacro("Cancelled before mapping the vertices; the output is empty.");
      return 0;
    }
    cache.start = mesh.points;
    cache.end.resize(n, 3);
    map.MapParameters(parameters.data(), n, cache.end.data(), nullptr, &cache.outsideTarget);
    const ht::BoundarySurface faces = ht::extractBoundary(mesh);
    cache.boundary = vtkSmartPointer<vtkCellArray>::New();
    for (Eigen::Index f = 0; f < faces.surface.triangles.rows(); ++f)
    {
      const vtkIdType ids[3] = { faces.surface.triangles(f, 0), faces.surface.triangles(f, 1),
        faces.surface.triangles(f, 2) };
      cache.boundary->InsertNextCell(3, ids);
    }
    cache.sourceTime = source->GetMTime();
    cache.targetTime = target->GetMTime();
  }

  // The time asked for on the port whose update triggered this request (the ports can be
  // asked for different times by different consumers).
  int port = request->Has(vtkExecutive::FROM_OUTPUT_PORT()) ? request->Get(vtkExecutive::FROM_OUTPUT_PORT()) : 0;
  if (port < 0 || port >= this->GetNumberOfOutputPorts())
    port = 0;
  vtkInformation* outInfo = outputVector->GetInformationObject(port);
  double t = 0.0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    t = std::clamp(outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()), 0.0, 1.0);

  vtkHTCoreAdapter::reportStage(this, 0.9, "blend");
  const ht::Points blended = (1.0 - t) * cache.start + t * cache.end;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(blended.rows());
  for (Eigen::Index i = 0; i < blended.rows(); ++i)
    points->SetPoint(i, &blended(i, 0));
  solid->ShallowCopy(source);
  solid->SetPoints(points);
  vtkHTCoreAdapter::addPointArray(solid, "MorphTarget", cache.end);
  vtkHTCoreAdapter::setField(solid->GetFieldData(), "MorphTime", t);
  vtkHTCoreAdapter::setField(solid->GetFieldData(), "OutsideTarget", double(cache.outsideTarget));
  boundary->SetPoints(points);
  boundary->SetPolys(cache.boundary);
  boundary->GetPointData()->PassData(solid->GetPointData());

  if (structure && structure->GetNumberOfPoints() > 0)
  {
    vtkDataArray* displacement = structure->GetPointData()->GetArray("Displacement");
    if (!displacement || displacement->GetNumberOfComponents() != 3)
    {
      vtkErrorMacro("The structure input must be the output of HT Structure Transfer "
                    "(it has no Displacement array).");
      return 0;
    }
    structureOut->ShallowCopy(structure);
    vtkNew<vtkPoints> moved;
    moved->SetDataTypeToDouble();
    moved->SetNumberOfPoints(structure->GetNumberOfPoints());
    for (vtkIdType i = 0; i < structure->GetNumberOfPoints(); ++i)
    {
      double x[3], d[3];
      structure->GetPoint(i, x);
      displacement->GetTuple(i, d);
      // x = I2 and I1 = I2 - d, so (1-t) I1 + t I2 = I2 - (1-t) d.
      const double p[3] = { x[0] - (1 - t) * d[0], x[1] - (1 - t) * d[1], x[2] - (1 - t) * d[2] };
      moved->SetPoint(i, p);
    }
    structureOut->SetPoints(moved);
  }
  for (int port = 0; port < 3; ++port)
    vtkDataObject::GetData(outputVector, port)
      ->GetInformation()
      ->Set(vtkDataObject::DATA_TIME_STEP(), t);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkHTMorph::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfFrames: " << this->NumberOfFrames << "\n";
}
