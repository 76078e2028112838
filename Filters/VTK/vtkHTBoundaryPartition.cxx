#include "vtkHTBoundaryPartition.h"

#include "BoundaryPartition.h"
#include "BoundarySurface.h"
#include "CubeLayout.h"
#include "FlatElements.h"
#include "FrameSearch.h"
#include "PartitionMesh.h"
#include "PartitionNecks.h"
#include "vtkHTCoreAdapter.h"
#include "vtkHTParallel.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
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

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <chrono>
#include <map>
#include <sstream>

vtkStandardNewMacro(vtkHTBoundaryPartition);

vtkHTBoundaryPartition::vtkHTBoundaryPartition()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->SetPatchArrayName("PatchId");
  this->SetLockedArrayName("LockedPatchId");
}

vtkHTBoundaryPartition::~vtkHTBoundaryPartition()
{
  this->SetPatchArrayName(nullptr);
  this->SetLockedArrayName(nullptr);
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
// The values of the cell array arrayName of the labelled surface carried to the boundary
// triangles. Triangles that coincide with an input triangle (same SurfacePointId triple)
// take its value exactly; the others take the value of the input cell nearest to their
// centroid. Every input value must be an integer in lowest..5 (lowest: 0 for a complete
// labelling, -1 for locks, -1 meaning free); what names the array in messages.
ht::Status labelsFromSurface(vtkUnstructuredGrid* mesh, vtkPolyData* labelled,
  vtkDataArray* patchArray, const std::string& what, int lowest,
  const ht::SurfaceMesh& boundary, std::vector<int>& labels)
{
  const vtkIdType nc = labelled->GetNumberOfCells();
  if (patchArray->GetNumberOfComponents() != 1 || patchArray->GetNumberOfTuples() != nc)
    return ht::Status::failure(what + " has " + std::to_string(patchArray->GetNumberOfTuples()) +
      " tuples of " + std::to_string(patchArray->GetNumberOfComponents()) +
      " components for " + std::to_string(nc) + " cells, expected one value per cell");
  const std::string range = lowest < 0 ? "-1 (free) or 0..5" : "0..5";
  for (vtkIdType c = 0; c < nc; ++c)
  {
    const double value = patchArray->GetComponent(c, 0);
    if (!(value >= lowest && value <= 5 && value == double(int(value))))
    {
      std::ostringstream text;
      text << what << " has the value " << value << " on cell " << c << ", expected " << range;
      return ht::Status::failure(text.str());
    }
  }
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
  int unlabelled = 0;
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
    if (source < 0 && nc > 0)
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
    labels[size_t(f)] = source >= 0 ? int(patchArray->GetComponent(source, 0)) : lowest - 1;
    unlabelled += source < 0;
  }
  if (unlabelled > 0)
    return ht::Status::failure(what + ": " + std::to_string(unlabelled) +
      " boundary triangles have no input cell to take a value from");
  return ht::Status::success();
}

ht::Status userLabels(vtkUnstructuredGrid* mesh, vtkPolyData* labelled, const char* arrayName,
  const ht::SurfaceMesh& boundary, std::vector<int>& labels)
{
  const std::string name = arrayName ? arrayName : "";
  vtkDataArray* patchArray = labelled ? labelled->GetCellData()->GetArray(name.c_str()) : nullptr;
  if (!labelled || !patchArray)
    return ht::Status::failure(
      "user labels need a surface on input 1 with a cell array '" + name + "'");
  return labelsFromSurface(
    mesh, labelled, patchArray, "the user label array '" + name + "'", 0, boundary, labels);
}

// The frame search's candidates (FrameSearch.h), when it ran.
void setSearchFields(vtkFieldData* fields, const ht::FrameSearchReport& search)
{
  if (search.best < 0)
    return;
  vtkNew<vtkDoubleArray> turns, inverted, repaired;
  turns->SetName("FrameSearchTurns");
  turns->SetNumberOfComponents(3);
  inverted->SetName("FrameSearchInverted");
  repaired->SetName("FrameSearchRepaired");
  for (const ht::FrameCandidate& c : search.candidates)
  {
    turns->InsertNextTuple(c.turn.data());
    inverted->InsertNextValue(c.valid ? c.inverted + c.outside : -1);
    repaired->InsertNextValue(c.repairedInverted >= 0 ? c.repairedInverted + c.repairedOutside : -1);
  }
  fields->AddArray(turns);
  fields->AddArray(inverted);
  fields->AddArray(repaired);
  vtkHTCoreAdapter::setField(fields, "FrameSearchChoice", double(search.best));
  vtkHTCoreAdapter::setField(fields, "FrameSearchSeconds", search.seconds);
}

void setNeckFields(vtkFieldData* fields, const std::array<int, 3>& necks)
{
  vtkHTCoreAdapter::setField(fields, "PartitionNecksFound", double(necks[0]));
  vtkHTCoreAdapter::setField(fields, "PartitionNecksLeft", double(necks[1]));
  vtkHTCoreAdapter::setField(fields, "PartitionNeckTrianglesMoved", double(necks[2]));
}

void setPartitionFields(vtkFieldData* fields, const ht::CubeLayoutReport& layout,
  const Eigen::Matrix3d& frame, double fidelity, double energy, const std::string& method,
  int lockedTriangles)
{
  vtkHTCoreAdapter::setField(fields, "LayoutValid", layout.valid ? 1.0 : 0.0);
  for (int rule = 0; rule < ht::CubeLayoutRuleCount; ++rule)
    vtkHTCoreAdapter::setField(fields,
      (std::string("LayoutRule_") + ht::cubeLayoutRuleName(rule)).c_str(),
      layout.rulePassed[size_t(rule)] ? 1.0 : 0.0);
  vtkHTCoreAdapter::setField(fields, "LayoutCorners", double(layout.corners));
  vtkHTCoreAdapter::setField(fields, "LayoutBorderEdges", double(layout.borderEdges));
  vtkHTCoreAdapter::setField(fields, "PartitionFidelity", fidelity);
  vtkHTCoreAdapter::setField(fields, "PartitionEnergy", energy);
  vtkHTCoreAdapter::setField(fields, "PartitionMethod", method);
  vtkHTCoreAdapter::setField(fields, "LockedTriangles", double(lockedTriangles));
  vtkNew<vtkDoubleArray> frameArray;
  frameArray->SetName("PartitionFrame");
  frameArray->SetNumberOfComponents(9);
  frameArray->SetNumberOfTuples(1);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      frameArray->SetComponent(0, 3 * r + c, frame(r, c));
  fields->RemoveArray("PartitionFrame");
  fields->AddArray(frameArray);
  for (int p = 0; p < ht::PatchCount; ++p)
  {
    const std::string name = ht::patchName(p);
    vtkHTCoreAdapter::setField(fields, ("PatchTriangles_" + name).c_str(),
      double(layout.triangleCount[size_t(p)]));
    vtkHTCoreAdapter::setField(fields, ("PatchArea_" + name).c_str(), layout.area[size_t(p)]);
  }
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
  const auto labellingStart = std::chrono::steady_clock::now();

  if (this->Frame == Rotation &&
    !Eigen::Vector3d(this->FrameRotation[0], this->FrameRotation[1], this->FrameRotation[2])
       .allFinite())
  {
    vtkErrorMacro(<< "FrameRotation must be three finite angles in degrees.");
    return 0;
  }
  ht::PartitionOptions options;
  int lockedTriangles = 0;
  if (this->Method == DominantNormal)
  {
    const std::string lockedName = this->LockedArrayName ? this->LockedArrayName : "";
    if (labelled)
    {
      if (vtkDataArray* locked = labelled->GetCellData()->GetArray(lockedName.c_str()))
      {
        ok = labelsFromSurface(input, labelled, locked,
          "the locked label array '" + lockedName + "'", -1, boundary.surface,
          options.lockedLabels);
        if (!ok)
        {
          vtkErrorMacro(<< ok.message);
          return 0;
        }
        lockedTriangles = int(std::count_if(options.lockedLabels.begin(),
          options.lockedLabels.end(), [](int label) { return label >= 0; }));
      }
      else
        vtkWarningMacro(<< "The labelled surface has no cell array '" << lockedName
                        << "': no labels are locked.");
    }
  }
  Eigen::Matrix3d aligned = Eigen::Matrix3d::Identity();
  if (this->Frame == Aligned)
  {
    vtkDataArray* given = input->GetFieldData()->GetArray("AlignedFrame");
    if (!given || given->GetNumberOfComponents() * given->GetNumberOfTuples() < 9)
    {
      vtkErrorMacro("Frame = Aligned needs the field AlignedFrame (9 values) on the input: "
                    "run HT Align on it first.");
      return 0;
    }
    for (int k = 0; k < 9; ++k)
      aligned(k / 3, k % 3) = given->GetComponent(0, k);
    // Re-orthonormalized: a frame read back from a file has lost digits.
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(aligned, Eigen::ComputeFullU | Eigen::ComputeFullV);
    aligned = svd.matrixU() * svd.matrixV().transpose();
    if (!aligned.allFinite() || aligned.determinant() < 0.5)
    {
      vtkErrorMacro("The AlignedFrame field is not a rotation.");
      return 0;
    }
  }
  Eigen::Matrix3d frame = this->Frame == WorldAxes ? Eigen::Matrix3d::Identity()
    : this->Frame == Aligned ? aligned
    : this->Frame == Rotation
    ? ht::frameFromRotation(ht::rotationFromAngles(
        Eigen::Vector3d(this->FrameRotation[0], this->FrameRotation[1], this->FrameRotation[2])))
    : ht::principalAxesFrame(boundary.surface);
  ht::FrameSearchReport search;
  if (this->Frame == Search && this->Method == UserLabels)
    vtkWarningMacro("Frame = Search has no effect on user labels: the principal axes are used.");
  else if (this->Frame == Search)
  {
    ht::FrameSearchOptions searchOptions;
    searchOptions.partition = options;
    ok = ht::searchFrame(mesh, boundary.surface, frame, frame, search, searchOptions,
      vtkHTCoreAdapter::progressOf(this, 0.05, 0.5));
    if (!ok)
    {
      vtkErrorMacro(<< "Frame search: " << ok.message);
      return 0;
    }
  }

  std::vector<int> labels;
  ht::CubeLayoutReport layout;
  std::string method;
  double energy = 0;
  // (vertex, patch) pairs with a neck partner (PartitionNecks.h) before and after the
  // widening, and the triangles it moved; user labels are not widened, only counted.
  std::array<int, 3> necks{};
  if (this->Method == UserLabels)
  {
    ok = userLabels(input, labelled, this->PatchArrayName, boundary.surface, labels);
    if (!ok)
    {
      vtkErrorMacro(<< ok.message);
      return 0;
    }
    layout = ht::checkCubeLayout(boundary.surface, labels);
    method = "user labels";
    ht::PartitionMesh partitionMesh;
    if (layout.valid && ht::buildPartitionMesh(boundary.surface, partitionMesh))
    {
      energy = ht::labellingEnergy(partitionMesh,
        ht::partitionCosts(partitionMesh, frame, ht::PartitionOptions().smoothness, {}), labels);
      const ht::PartitionOptions defaults;
      necks[0] = necks[1] = int(ht::findPatchNecks(partitionMesh, labels,
        ht::NeckRule{ defaults.neckWidth, defaults.neckStretch }).size());
    }
  }
  else
  {
    ht::PartitionResult partition =
      ht::partitionByDominantNormal(boundary.surface, frame, options);
    labels = std::move(partition.patchOfTriangle);
    layout = partition.layout;
    method = partition.method;
    energy = partition.energy;
    necks = { partition.necksFound, partition.necksLeft, partition.neckTrianglesMoved };
  }
  if (!layout.valid)
  {
    vtkErrorMacro(<< "The boundary partition is not a valid cube layout: " << layout.failedRule);
    return 0;
  }
  const double fidelity = ht::partitionFidelity(boundary.surface, frame, labels);
  const double labellingSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - labellingStart).count();
  if (!vtkHTCoreAdapter::reportStage(this, 0.6, "flat elements"))
  {
    vtkErrorMacro("Cancelled before splitting the flat elements; the output is empty.");
    return 0;
  }
  const auto splitStart = std::chrono::steady_clock::now();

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
  const double splitSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - splitStart).count();
  vtkNew<vtkUnsignedCharArray> maskArray;
  maskArray->SetName("PatchMask");
  maskArray->SetNumberOfTuples(vtkIdType(masks.size()));
  for (size_t i = 0; i < masks.size(); ++i)
    maskArray->SetValue(vtkIdType(i), masks[i]);
  output->GetPointData()->AddArray(maskArray);

  vtkFieldData* fields = output->GetFieldData();
  setPartitionFields(fields, layout, frame, fidelity, energy, method, lockedTriangles);
  setNeckFields(fields, necks);
  setSearchFields(fields, search);
  setSearchFields(surfaceOutput->GetFieldData(), search);
  vtkHTCoreAdapter::setField(fields, "PartitionLabellingSeconds", labellingSeconds);
  vtkHTCoreAdapter::setField(fields, "FlatSplitSeconds", splitSeconds);
  vtkHTCoreAdapter::setField(fields, "FlatElementsBefore", double(flat.before.total()));
  vtkHTCoreAdapter::setField(fields, "ForcedFoldsBefore", double(flat.foldsBefore.total()));
  vtkHTCoreAdapter::setField(fields, "FlatSplitNewVertices", double(flat.newVertices));
  vtkHTCoreAdapter::setField(fields, "InteriorChordSplits", double(flat.interiorChordSplits));
  vtkHTCoreAdapter::setField(fields, "FlatElementsRemaining", double(flat.remaining));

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
  setPartitionFields(
    surfaceOutput->GetFieldData(), layout, frame, fidelity, energy, method, lockedTriangles);
  setNeckFields(surfaceOutput->GetFieldData(), necks);
  vtkHTCoreAdapter::setField(
    surfaceOutput->GetFieldData(), "PartitionLabellingSeconds", labellingSeconds);
  vtkHTCoreAdapter::setField(surfaceOutput->GetFieldData(), "FlatSplitSeconds", splitSeconds);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkHTBoundaryPartition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "Frame: " << this->Frame << "\n";
  os << indent << "FrameRotation: " << this->FrameRotation[0] << " " << this->FrameRotation[1]
     << " " << this->FrameRotation[2] << "\n";
  os << indent << "LockedArrayName: " << (this->LockedArrayName ? this->LockedArrayName : "(none)")
     << "\n";
  os << indent << "SplitFlatElements: " << this->SplitFlatElements << "\n";
  os << indent << "PatchArrayName: " << (this->PatchArrayName ? this->PatchArrayName : "(none)")
     << "\n";
}
