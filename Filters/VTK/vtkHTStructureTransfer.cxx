#include "vtkHTStructureTransfer.h"

#include "Arap.h"
#include "vtkHTCoreAdapter.h"
#include "vtkHTCuboidCorrespondence.h"
#include "vtkHTParallel.h"

#include "vtkDataObjectTreeIterator.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>

vtkStandardNewMacro(vtkHTStructureTransfer);

vtkHTStructureTransfer::vtkHTStructureTransfer()
{
  this->SetNumberOfInputPorts(3);
}

vtkHTStructureTransfer::~vtkHTStructureTransfer() = default;

int vtkHTStructureTransfer::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port < 2)
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  else
  {
    info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  }
  return 1;
}

int vtkHTStructureTransfer::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* structure = vtkDataObject::GetData(inputVector[2]);
  if (!structure)
    return 0;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  if (!output || !output->IsA(structure->GetClassName()))
  {
    vtkDataObject* created = structure->NewInstance();
    outInfo->Set(vtkDataObject::DATA_OBJECT(), created);
    created->Delete();
  }
  return 1;
}

namespace
{
double seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}

bool vtkHTStructureTransfer::TransferSurface(vtkPolyData* input, vtkPolyData* output,
  const vtkHTCuboidCorrespondence& map, double first, double last)
{
  output->ShallowCopy(input);
  const vtkIdType n = input->GetNumberOfPoints();
  if (n == 0)
    return true;
  ht::Points rest(n, 3);
  for (vtkIdType i = 0; i < n; ++i)
    input->GetPoint(i, &rest(i, 0));
  if (!rest.allFinite())
  {
    vtkErrorMacro(<< "The structure has NaN or infinite point coordinates.");
    return false;
  }

  if (!vtkHTCoreAdapter::reportStage(this, first, "direct transfer"))
  {
    vtkErrorMacro("Cancelled before the direct transfer; the output is empty.");
    return false;
  }
  auto start = std::chrono::steady_clock::now();
  ht::Points uvw(n, 3), direct(n, 3);
  vtkNew<vtkSignedCharArray> status;
  status->SetName("TransferStatus");
  status->SetNumberOfTuples(n);
  vtkIdType counts[3];
  double stageSeconds[2];
  map.MapPoints(rest.data(), n, uvw.data(), direct.data(), status->GetPointer(0), counts, stageSeconds);
  const double directSeconds = seconds(start);
  if (counts[vtkHTCuboidCorrespondence::OutsideSource] > 0)
    vtkWarningMacro(<< counts[vtkHTCuboidCorrespondence::OutsideSource] << " of " << n
                    << " structure vertices lie outside the source shape (TransferStatus = 1); "
                       "they were moved with the closest point of the source.");
  if (counts[vtkHTCuboidCorrespondence::OutsideTargetParameter] > 0)
    vtkWarningMacro(<< counts[vtkHTCuboidCorrespondence::OutsideTargetParameter] << " of " << n
                    << " structure vertices could not be located in the target's parameter mesh "
                       "(TransferStatus = 2); the closest cell was used.");
  const double arapStart = first + 0.2 * (last - first);
  if (!vtkHTCoreAdapter::reportStage(this, arapStart, "ARAP refinement"))
  {
    vtkErrorMacro("Cancelled after the direct transfer; the output is empty.");
    return false;
  }

  // ARAP refinement of the direct transfer.
  start = std::chrono::steady_clock::now();
  ht::Points result = direct;
  std::vector<double> energies;
  Eigen::VectorXd vertexEnergy = Eigen::VectorXd::Zero(n);
  ht::SurfaceMesh surface;
  const bool hasTriangles = input->GetNumberOfPolys() + input->GetNumberOfStrips() > 0 &&
    vtkHTCoreAdapter::toSurface(input, surface).ok;
  double precomputeSeconds = 0;
  if (this->ArapIterations > 0 && hasTriangles)
  {
    ht::ArapOptions options;
    options.iterations = this->ArapIterations;
    options.positionalWeight = this->ArapPositionalWeight;
    // The rest shape is I1 scaled by the shapes' linear scale: rigidity at the source's
    // size would crumple a structure moved into a smaller shape (docs/decisions.md).
    surface.points *= map.LinearScale();
    ht::ArapPrecomputed pre;
    ht::Status ok = ht::arapPrecompute(surface, options, pre);
    precomputeSeconds = seconds(start);
    ht::ArapResult arap;
    if (ok)
      // From the direct transfer (docs/decisions.md, section 11): its rotations are the
      // first local step's, so a similarity between the shapes is kept exactly.
      ok = ht::arapSolve(pre, direct, direct, arap, vtkHTCoreAdapter::progressOf(this, arapStart, last));
    if (!ok)
    {
      vtkErrorMacro(<< "ARAP refinement: " << ok.message);
      return false;
    }
    result = arap.positions;
    energies = arap.energyPerIteration;
    vertexEnergy = arap.vertexEnergy;
  }
  else if (this->ArapIterations > 0)
    vtkWarningMacro("The structure has no triangles: ARAP refinement skipped, direct transfer only.");
  const double arapSeconds = seconds(start);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
    points->SetPoint(i, &result(i, 0));
  output->SetPoints(points);
  vtkPointData* pd = output->GetPointData();
  vtkHTCoreAdapter::addPointArray(output, "DirectTransfer", direct);
  vtkHTCoreAdapter::addPointArray(output, "Displacement", ht::Points(result - rest));
  vtkHTCoreAdapter::addPointArray(output, "UVW", uvw);
  vtkHTCoreAdapter::addPointArray(output, "ArapEnergy", vertexEnergy.data(), n);
  pd->AddArray(status);

  vtkFieldData* fields = output->GetFieldData();
  vtkHTCoreAdapter::setField(fields, "StructureVertices", double(n));
  vtkHTCoreAdapter::setField(fields, "OutsideSource", double(counts[vtkHTCuboidCorrespondence::OutsideSource]));
  vtkHTCoreAdapter::setField(fields, "OutsideTarget",
    double(counts[vtkHTCuboidCorrespondence::OutsideTargetParameter]));
  vtkHTCoreAdapter::setField(fields, "ArapRestScale", map.LinearScale());
  vtkHTCoreAdapter::setField(fields, "ArapIterations", double(energies.empty() ? 0 : this->ArapIterations));
  vtkNew<vtkDoubleArray> energyArray;
  energyArray->SetName("ArapEnergyPerIteration");
  for (double e : energies)
    energyArray->InsertNextValue(e);
  fields->AddArray(energyArray);
  vtkHTCoreAdapter::setField(fields, "DirectVsArapMaxDisplacement",
    n > 0 ? (result - direct).rowwise().norm().maxCoeff() : 0.0);
  vtkHTCoreAdapter::setField(fields, "LocateSeconds", stageSeconds[0]);
  vtkHTCoreAdapter::setField(fields, "DirectSeconds", directSeconds - stageSeconds[0]);
  vtkHTCoreAdapter::setField(fields, "ArapPrecomputeSeconds", precomputeSeconds);
  vtkHTCoreAdapter::setField(fields, "ArapSeconds", arapSeconds);
  return true;
}

int vtkHTStructureTransfer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const vtkSmartPointer<vtkUnstructuredGrid> source =
    vtkHTParallel::gatherOnRoot(vtkUnstructuredGrid::GetData(inputVector[0]));
  const vtkSmartPointer<vtkUnstructuredGrid> target =
    vtkHTParallel::gatherOnRoot(vtkUnstructuredGrid::GetData(inputVector[1]));
  const vtkSmartPointer<vtkDataObject> structure =
    vtkHTParallel::gatherOnRoot(vtkDataObject::GetData(inputVector[2]));
  vtkDataObject* output = vtkDataObject::GetData(outputVector);
  if (!vtkHTParallel::isRoot())
    return 1;
  if (!structure)
  {
    vtkWarningMacro("No structure to transfer.");
    return 1;
  }
  vtkHTCoreAdapter::reportStage(this, 0.0, "locators");
  vtkHTCuboidCorrespondence map;
  const ht::Status ok = map.Build(source, target);
  if (!ok)
  {
    vtkErrorMacro(<< "Structure transfer: " << ok.message);
    return 0;
  }
  vtkHTFrameCheck frames;
  frames.Check(source, target);
  const std::string frameWarning = frames.Warning();
  if (!frameWarning.empty())
    vtkWarningMacro(<< "Structure transfer: " << frameWarning << ".");
  if (auto* surface = vtkPolyData::SafeDownCast(structure))
  {
    if (!this->TransferSurface(surface, vtkPolyData::SafeDownCast(output), map, 0.1, 1.0))
      return 0;
    frames.AddFields(output->GetFieldData());
    this->UpdateProgress(1.0);
    return 1;
  }

  auto* blocks = vtkMultiBlockDataSet::SafeDownCast(structure);
  auto* outBlocks = vtkMultiBlockDataSet::SafeDownCast(output);
  if (!blocks || !outBlocks)
  {
    vtkErrorMacro("The structure must be a vtkPolyData or a vtkMultiBlockDataSet of them.");
    return 0;
  }
  outBlocks->CopyStructure(blocks);
  auto it = vtk::TakeSmartPointer(blocks->NewTreeIterator());
  double outsideSource = 0, outsideTarget = 0, vertices = 0;
  int leaves = 0, leaf = 0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    ++leaves;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem(), ++leaf)
  {
    auto* surface = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
    if (!surface)
    {
      vtkErrorMacro("Every block of the structure must be a vtkPolyData.");
      return 0;
    }
    vtkNew<vtkPolyData> moved;
    const double share = 0.9 / std::max(leaves, 1);
    if (!this->TransferSurface(surface, moved, map, 0.1 + leaf * share, 0.1 + (leaf + 1) * share))
      return 0;
    vtkFieldData* f = moved->GetFieldData();
    outsideSource += vtkHTCoreAdapter::getField(f, "OutsideSource", 0);
    outsideTarget += vtkHTCoreAdapter::getField(f, "OutsideTarget", 0);
    vertices += vtkHTCoreAdapter::getField(f, "StructureVertices", 0);
    outBlocks->SetDataSet(it, moved);
  }
  vtkHTCoreAdapter::setField(outBlocks->GetFieldData(), "StructureVertices", vertices);
  vtkHTCoreAdapter::setField(outBlocks->GetFieldData(), "OutsideSource", outsideSource);
  vtkHTCoreAdapter::setField(outBlocks->GetFieldData(), "OutsideTarget", outsideTarget);
  frames.AddFields(outBlocks->GetFieldData());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkHTStructureTransfer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ArapIterations: " << this->ArapIterations << "\n";
  os << indent << "ArapPositionalWeight: " << this->ArapPositionalWeight << "\n";
}
