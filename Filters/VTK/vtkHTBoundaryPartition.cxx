#include "vtkHTBoundaryPartition.h"

#include "BoundaryPartition.h"
#include "BoundarySurface.h"
#include "CubeLayout.h"
#include "FlatElements.h"
#include "vtkHTCoreAdapter.h"
#include "vtkHTParallel.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkGenericCell.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <map>

vtkStandardNewMacro(vtkHTBoundaryPartition);

vtkHTBoundaryPartition::vtkHTBoundaryPartition()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->SetPatchArrayName("PatchId");
}

vtkHTBoundaryPartition::~vtkHTBoundaryPartition()
{
  this->SetPatchArrayName(nullptr);
}

int vtkHTBoundaryPartition::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkHTBoundaryPartition::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

namespace
{
// Labels of the boundary triangles taken from a labelled input surface. Triangles that
// coincide with an input triangle (same SurfacePointId triple) take its label exactly;
// the others take the label of the input cell nearest to their centroid.
ht::Status userLabels(vtkUnstructuredGrid* mesh, vtkPolyData* labelled, const char* arrayName,
  const ht::SurfaceMesh& boundary, std::vector<int>& labels)
{
  vtkDataArray* patchArray =
    labelled ? labelled->GetCellData()->GetArray(arrayName ? arrayName : "") : nullptr;
  if (!labelled || !patchArray)
    return ht::Status::failure(std::string("user labels need a surface on input 1 with a cell array '") +
      (arrayName ? arrayName : "") + "'");
  const vtkIdType nc = labelled->GetNumberOfCells();
  std::map<std::array<vtkIdType, 3>, vtkIdType> cellOfTriangle;
  for (vtkIdType c = 0; c < nc; ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    labelled->GetCellPoints(c, n, ids);
    if (n != 3)
      continue;
    std::array<vtkIdType, 3> key = { ids[0], ids[1], ids[2] };
    std::sort(key.begin(), key.end());
    cellOfTriangle[key] = c;
  }
  vtkDataArray* surfacePoint = mesh->GetPointData()->GetArray("SurfacePointId");
  vtkNew<vtkStaticCellLocator> locator;
  bool locatorBuilt = false;
  vtkNew<vtkGenericCell> cell;
  labels.resize(size_t(boundary.triangles.rows()));
  int invalid = 0;
  for (Eigen::Index f = 0; f < boundary.triangles.rows(); ++f)
  {
    vtkIdType source = -1;
    if (surfacePoint)
    {
      std::array<vtkIdType, 3> key;
      for (int k = 0; k < 3; ++k)
        key[size_t(k)] = vtkIdType(surfacePoint->GetComponent(boundary.triangles(f, k), 0));
      std::sort(key.begin(), key.end());
      auto it = cellOfTriangle.find(key);
      if (key[0] >= 0 && it != cellOfTriangle.end())
        source = it->second;
    }
    if (source < 0)
    {
      if (!locatorBuilt)
      {
        locator->SetDataSet(labelled);
        locator->BuildLocator();
        locatorBuilt = true;
      }
      double centroid[3] = { 0, 0, 0 }, closest[3], distance2;
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d)
          centroid[d] += boundary.points(boundary.triangles(f, k), d) / 3.0;
      int subId;
      locator->FindClosestPoint(centroid, closest, cell, source, subId, distance2);
    }
    const double value = source >= 0 ? patchArray->GetComponent(source, 0) : -1;
    labels[size_t(f)] = int(value);
    invalid += !(value >= 0 && value <= 5 && value == double(int(value)));
  }
  if (invalid > 0)
    return ht::Status::failure("the user PatchId array has " + std::to_string(invalid) +
      " boundary triangles without a label in 0..5");
  return ht::Status::success();
}
}

int vtkHTBoundaryPartition::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const vtkSmartPointer<vtkUnstructuredGrid> input =
    vtkHTParallel::gatherOnRoot(vtkUnstructuredGrid::GetData(inputVector[0]));
  const vtkSmartPointer<vtkPolyData> labelled =
    vtkHTParallel::gatherOnRoot(vtkPolyData::GetData(inputVector[1]));
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* surfaceOutput = vtkPolyData::GetData(outputVector, 1);
  if (!vtkHTParallel::isRoot())
    return 1;
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkWarningMacro("Empty input mesh: nothing to partition.");
    return 1;
  }
  ht::TetMesh mesh;
  ht::Status ok = vtkHTCoreAdapter::toTetMesh(input, mesh);
  if (!ok)
  {
    vtkErrorMacro(<< ok.message);
    return 0;
  }
  int nonManifold = 0;
  const ht::BoundarySurface boundary = ht::extractBoundary(mesh, &nonManifold);
  if (nonManifold > 0)
  {
    vtkErrorMacro(<< "The tet mesh is non-manifold: " << nonManifold
                  << " faces are shared by more than two tets.");
    return 0;
  }
  if (!vtkHTCoreAdapter::reportStage(this, 0.2, "partition"))
  {
    vtkErrorMacro("Cancelled before the partition; the output is empty.");
    return 0;
  }

  std::vector<int> labels;
  ht::CubeLayoutReport layout;
  if (this->Method == UserLabels)
  {
    ok = userLabels(input, labelled, this->PatchArrayName, boundary.surface, labels);
    if (!ok)
    {
      vtkErrorMacro(<< ok.message);
      return 0;
    }
    layout = ht::checkCubeLayout(boundary.surface, labels);
  }
  else
  {
    const Eigen::Matrix3d frame = this->Frame == WorldAxes
      ? Eigen::Matrix3d::Identity()
      : ht::principalAxesFrame(boundary.surface);
    ht::PartitionResult partition = ht::partitionByDominantNormal(boundary.surface, frame);
    labels = std::move(partition.patchOfTriangle);
    layout = partition.layout;
  }
  if (!layout.valid)
  {
    vtkErrorMacro(<< "The boundary partition is not a valid cube layout: " << layout.failedRule);
    return 0;
  }
  if (!vtkHTCoreAdapter::reportStage(this, 0.6, "flat elements"))
  {
    vtkErrorMacro("Cancelled before splitting the flat elements; the output is empty.");
    return 0;
  }

  std::vector<unsigned char> masks = ht::patchVertexMasks(boundary.surface, labels);
  ht::Triangles triangles = boundary.surface.triangles;
  ht::FlatElementReport flat;
  if (this->SplitFlatElements)
  {
    // The split appends vertices and tets: the output is a new mesh on which only the
    // input's SurfacePointId is carried (new vertices get -1).
    std::vector<int> surfacePoint(size_t(mesh.points.rows()), -1);
    if (vtkDataArray* ids = input->GetPointData()->GetArray("SurfacePointId"))
      for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
        surfacePoint[size_t(i)] = int(ids->GetTuple1(i));
    ok = ht::splitFlatByConstruction(mesh, masks, triangles, labels, flat, &surfacePoint);
    if (!ok)
    {
      vtkErrorMacro(<< "Splitting the elements flat by construction: " << ok.message);
      return 0;
    }
    vtkHTCoreAdapter::fromTetMesh(mesh.points, mesh.tets, output);
    output->GetFieldData()->ShallowCopy(input->GetFieldData());
    vtkNew<vtkIdTypeArray> ids;
    ids->SetName("SurfacePointId");
    ids->SetNumberOfTuples(vtkIdType(surfacePoint.size()));
    for (size_t i = 0; i < surfacePoint.size(); ++i)
      ids->SetValue(vtkIdType(i), surfacePoint[i]);
    output->GetPointData()->AddArray(ids);
  }
  else
    output->ShallowCopy(input);
  vtkNew<vtkUnsignedCharArray> maskArray;
  maskArray->SetName("PatchMask");
  maskArray->SetNumberOfTuples(vtkIdType(masks.size()));
  for (size_t i = 0; i < masks.size(); ++i)
    maskArray->SetValue(vtkIdType(i), masks[i]);
  output->GetPointData()->AddArray(maskArray);

  vtkFieldData* fields = output->GetFieldData();
  vtkHTCoreAdapter::setField(fields, "LayoutValid", 1.0);
  vtkHTCoreAdapter::setField(fields, "FlatElementsBefore", double(flat.before.total()));
  vtkHTCoreAdapter::setField(fields, "ForcedFoldsBefore", double(flat.foldsBefore.total()));
  vtkHTCoreAdapter::setField(fields, "FlatSplitNewVertices", double(flat.newVertices));
  vtkHTCoreAdapter::setField(fields, "InteriorChordSplits", double(flat.interiorChordSplits));
  vtkHTCoreAdapter::setField(fields, "FlatElementsRemaining", double(flat.remaining));
  vtkHTCoreAdapter::setField(fields, "LayoutCorners", double(layout.corners));
  vtkHTCoreAdapter::setField(fields, "LayoutBorderEdges", double(layout.borderEdges));
  for (int p = 0; p < ht::PatchCount; ++p)
  {
    const std::string name = ht::patchName(p);
    vtkHTCoreAdapter::setField(fields, ("PatchTriangles_" + name).c_str(),
      double(layout.triangleCount[size_t(p)]));
    vtkHTCoreAdapter::setField(fields, ("PatchArea_" + name).c_str(), layout.area[size_t(p)]);
  }

  surfaceOutput->SetPoints(output->GetPoints());
  vtkNew<vtkCellArray> boundaryCells;
  boundaryCells->AllocateExact(triangles.rows(), 3 * triangles.rows());
  vtkNew<vtkIntArray> patchId;
  patchId->SetName("PatchId");
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const vtkIdType ids[3] = { triangles(f, 0), triangles(f, 1), triangles(f, 2) };
    boundaryCells->InsertNextCell(3, ids);
    patchId->InsertNextValue(labels[size_t(f)]);
  }
  surfaceOutput->SetPolys(boundaryCells);
  surfaceOutput->GetCellData()->AddArray(patchId);
  surfaceOutput->GetCellData()->SetActiveScalars("PatchId");
  surfaceOutput->GetPointData()->PassData(output->GetPointData());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkHTBoundaryPartition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "Frame: " << this->Frame << "\n";
  os << indent << "SplitFlatElements: " << this->SplitFlatElements << "\n";
  os << indent << "PatchArrayName: " << (this->PatchArrayName ? this->PatchArrayName : "(none)")
     << "\n";
}
