#include "vtkHTTetrahedralize.h"

#include "BoundarySurface.h"
#include "SurfacePreparation.h"
#include "Tetrahedralize.h"
#include "vtkHTCoreAdapter.h"
#include "vtkHTParallel.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <map>

vtkStandardNewMacro(vtkHTTetrahedralize);

vtkHTTetrahedralize::vtkHTTetrahedralize()
{
  this->SetNumberOfOutputPorts(2);
}

int vtkHTTetrahedralize::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

void vtkHTTetrahedralize::FillBoundary(const ht::TetrahedralizeResult& result,
  const ht::SurfaceCleaning& cleaning, const std::vector<vtkIdType>& cellOfTriangle,
  const ht::SurfaceMesh& surface, vtkPolyData* boundary, vtkUnstructuredGrid* mesh)
{
  // Input cell of each boundary triangle: through the cleaned surface's triangle with the
  // same three (cleaned) points; -1 for triangles TetGen made by splitting the surface.
  std::map<std::array<int, 3>, int> triangleOf;
  for (Eigen::Index f = 0; f < surface.triangles.rows(); ++f)
  {
    std::array<int, 3> key = { surface.triangles(f, 0), surface.triangles(f, 1), surface.triangles(f, 2) };
    std::sort(key.begin(), key.end());
    triangleOf[key] = int(f);
  }
  const ht::BoundarySurface faces = ht::extractBoundary(result.mesh);
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkIdTypeArray> surfaceCell;
  surfaceCell->SetName("SurfaceCellId");
  vtkIdType unmatched = 0;
  for (Eigen::Index f = 0; f < faces.surface.triangles.rows(); ++f)
  {
    vtkIdType ids[3];
    std::array<int, 3> key;
    for (int k = 0; k < 3; ++k)
    {
      ids[k] = faces.surface.triangles(f, k);
      key[size_t(k)] = result.surfacePointOfVertex[size_t(ids[k])];
    }
    std::sort(key.begin(), key.end());
    auto it = key[0] >= 0 ? triangleOf.find(key) : triangleOf.end();
    vtkIdType cell = -1;
    const int original = it != triangleOf.end() ? cleaning.originalOfTriangle[size_t(it->second)] : -1;
    if (original >= 0)
      cell = cellOfTriangle[size_t(original)];
    else
      ++unmatched;
    triangles->InsertNextCell(3, ids);
    surfaceCell->InsertNextValue(cell);
  }
  boundary->SetPoints(mesh->GetPoints());
  boundary->SetPolys(triangles);
  boundary->GetCellData()->AddArray(surfaceCell);
  boundary->GetPointData()->PassData(mesh->GetPointData());
  vtkHTCoreAdapter::setField(mesh->GetFieldData(), "BoundaryTrianglesNotFromInput", double(unmatched));
}

int vtkHTTetrahedralize::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkHTTetrahedralize::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const vtkSmartPointer<vtkPolyData> input =
    vtkHTParallel::gatherOnRoot(vtkPolyData::GetData(inputVector[0]));
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  if (!vtkHTParallel::isRoot())
    return 1;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("Empty input surface: nothing to tetrahedralize.");
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  vtkHTCoreAdapter::reportStage(this, 0.0, "prepare surface");
  ht::SurfaceMesh surface;
  std::string warning;
  std::vector<vtkIdType> cellOfTriangle;
  ht::Status ok = vtkHTCoreAdapter::toSurface(input, surface, &warning, &cellOfTriangle);
  if (!warning.empty())
    vtkWarningMacro(<< warning);
  ht::SurfacePreparationOptions preparation;
  preparation.keepLargestComponent = this->KeepLargestComponent;
  preparation.checkSelfIntersections = this->CheckSelfIntersections;
  preparation.repairSelfIntersections = this->RepairSelfIntersections;
  preparation.shortEdgeFraction = this->ShortEdgeFraction;
  ht::SurfacePreparationReport prepared;
  if (ok)
  {
    ok = ht::prepareSurface(surface, preparation, prepared);
    for (const std::string& change : prepared.changes)
      vtkWarningMacro(<< "Input surface: " << change << ".");
  }
  const ht::SurfaceCleaning& cleaning = prepared.cleaning;
  if (!ok)
  {
    vtkErrorMacro(<< "Cannot tetrahedralize: " << ok.message);
    return 0;
  }
  // TetGen takes no callback: the bar moves before and after it, and a cancel asked for
  // during it takes effect when it returns.
  if (!vtkHTCoreAdapter::reportStage(this, 0.1, "TetGen"))
  {
    vtkErrorMacro("Cancelled before TetGen; the output is empty.");
    return 0;
  }

  ht::TetrahedralizeOptions options;
  options.targetVertices = this->TargetVertices;
  options.maxVolume = this->MaxVolume;
  options.radiusEdgeRatio = this->RadiusEdgeRatio;
  options.minDihedralDegrees = this->MinDihedralAngle;
  options.preserveSurface = this->PreserveSurface;
  options.timeLimitSeconds = this->TimeLimit;
  options.checkMemory = !this->IgnoreMemoryEstimate;
  options.memoryEstimateFor = this->EstimateForOptimizedMap ? ht::MapKind::Optimized : ht::MapKind::Harmonic;
  ht::TetrahedralizeResult result;
  ok = ht::tetrahedralize(surface, options, result);
  if (!ok)
  {
    vtkErrorMacro(<< "Tetrahedralization failed: " << ok.message);
    return 0;
  }
  if (!result.note.empty())
    vtkWarningMacro(<< result.note);
  if (!vtkHTCoreAdapter::reportStage(this, 0.9, "boundary and arrays"))
  {
    vtkErrorMacro("Cancelled after TetGen; the output is empty.");
    return 0;
  }

  vtkHTCoreAdapter::fromTetMesh(result.mesh.points, result.mesh.tets, output);
  vtkNew<vtkIdTypeArray> surfacePoint;
  surfacePoint->SetName("SurfacePointId");
  surfacePoint->SetNumberOfTuples(vtkIdType(result.surfacePointOfVertex.size()));
  for (size_t i = 0; i < result.surfacePointOfVertex.size(); ++i)
  {
    const int cleaned = result.surfacePointOfVertex[i];
    surfacePoint->SetValue(vtkIdType(i), cleaned < 0 ? -1 : cleaning.originalOfPoint[size_t(cleaned)]);
  }
  output->GetPointData()->AddArray(surfacePoint);
  this->FillBoundary(result, cleaning, cellOfTriangle, surface,
    vtkPolyData::GetData(outputVector, 1), output);
  vtkFieldData* fields = output->GetFieldData();
  vtkHTCoreAdapter::setField(fields, "TetGenSwitches", result.switches);
  vtkHTCoreAdapter::setField(fields, "VolumeBound", result.volumeBound);
  vtkHTCoreAdapter::setField(fields, "SurfaceVolume", result.surfaceVolume);
  vtkHTCoreAdapter::setField(fields, "TetGenRuns", double(result.runs));
  vtkHTCoreAdapter::setField(fields, "SelfIntersectionsFound", double(prepared.selfIntersectionsFound));
  vtkHTCoreAdapter::setField(fields, "SelfIntersectionsLeft", double(prepared.selfIntersectionsLeft));
  vtkHTCoreAdapter::setField(fields, "RepairHausdorffDistance", prepared.repairHausdorff);
  vtkHTCoreAdapter::setField(fields, "DroppedComponents", double(prepared.droppedComponents));
  vtkHTCoreAdapter::setField(fields, "ShortEdgesCollapsed", double(prepared.shortEdgesCollapsed));
  vtkHTCoreAdapter::setField(fields, "ReorientedTriangles", double(prepared.reorientedTriangles));
  vtkHTCoreAdapter::setField(fields, "SurfaceReversed", prepared.reversed ? 1.0 : 0.0);
  vtkHTCoreAdapter::setField(fields, "VerticesWithoutBound", double(result.verticesWithoutBound));
  vtkHTCoreAdapter::setField(fields, "VolumeBoundConstant", result.volumeBoundConstant);
  vtkHTCoreAdapter::setField(fields, "TetrahedralizeSeconds",
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkHTTetrahedralize::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetVertices: " << this->TargetVertices << "\n";
  os << indent << "MaxVolume: " << this->MaxVolume << "\n";
  os << indent << "RadiusEdgeRatio: " << this->RadiusEdgeRatio << "\n";
  os << indent << "MinDihedralAngle: " << this->MinDihedralAngle << "\n";
  os << indent << "PreserveSurface: " << this->PreserveSurface << "\n";
  os << indent << "KeepLargestComponent: " << this->KeepLargestComponent << "\n";
  os << indent << "CheckSelfIntersections: " << this->CheckSelfIntersections << "\n";
  os << indent << "RepairSelfIntersections: " << this->RepairSelfIntersections << "\n";
  os << indent << "ShortEdgeFraction: " << this->ShortEdgeFraction << "\n";
  os << indent << "TimeLimit: " << this->TimeLimit << "\n";
  os << indent << "IgnoreMemoryEstimate: " << this->IgnoreMemoryEstimate << "\n";
  os << indent << "EstimateForOptimizedMap: " << this->EstimateForOptimizedMap << "\n";
}
