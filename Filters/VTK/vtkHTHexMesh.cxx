#include "vtkHTHexMesh.h"

#include "BoundarySurface.h"
#include "HexMeshOptimization.h"
#include "vtkHTCoreAdapter.h"
#include "vtkHTCuboidCorrespondence.h"
#include "vtkHTParallel.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkGenericCell.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkTriangle.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMeshQuality.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkHTHexMesh);

namespace
{
// The cuboid's edge lengths (HT Cuboid Map's "Scales"); 1, 1, 1 without them.
Eigen::Vector3d cuboidScales(vtkUnstructuredGrid* input)
{
  Eigen::Vector3d scales(1, 1, 1);
  vtkDataArray* array = input->GetFieldData()->GetArray("Scales");
  if (array && array->GetNumberOfValues() == 3)
    for (int k = 0; k < 3; ++k)
      if (array->GetComponent(k, 0) > 0)
        scales[k] = array->GetComponent(k, 0);
  return scales;
}

// The closest point of the solid's boundary surface and the normal of its triangle.
class SurfaceProjection
{
public:
  // False when the solid is not a tet mesh.
  bool Build(vtkUnstructuredGrid* solid)
  {
    ht::TetMesh mesh;
    if (!vtkHTCoreAdapter::toTetMesh(solid, mesh))
      return false;
    const ht::Triangles triangles = ht::extractBoundary(mesh).surface.triangles;
    vtkNew<vtkCellArray> cells;
    for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    {
      const vtkIdType ids[3] = { triangles(f, 0), triangles(f, 1), triangles(f, 2) };
      cells->InsertNextCell(3, ids);
    }
    this->Surface->SetPoints(solid->GetPoints());
    this->Surface->SetPolys(cells);
    this->Locator->SetDataSet(this->Surface);
    this->Locator->BuildLocator();
    return triangles.rows() > 0;
  }
  void operator()(Eigen::Vector3d& x, Eigen::Vector3d& normal)
  {
    double closest[3], distance2;
    vtkIdType cellId;
    int subId;
    this->Locator->FindClosestPoint(x.data(), closest, this->Cell, cellId, subId, distance2);
    normal = Eigen::Vector3d::UnitZ();
    if (cellId < 0)
      return;
    x = Eigen::Vector3d(closest);
    vtkPoints* points = this->Cell->GetPoints();
    if (points->GetNumberOfPoints() >= 3)
      vtkTriangle::ComputeNormal(points, 3, std::vector<vtkIdType>{ 0, 1, 2 }.data(), normal.data());
  }

private:
  vtkNew<vtkPolyData> Surface;
  vtkNew<vtkStaticCellLocator> Locator;
  vtkNew<vtkGenericCell> Cell;
};

// vtkMeshQuality's hex scaled Jacobian of the output as "ScaledJacobian"; its least value
// and the hexes at or below 0.
void addScaledJacobian(vtkUnstructuredGrid* output, double& minimum, vtkIdType& inverted)
{
  vtkNew<vtkMeshQuality> quality;
  quality->SetInputData(output);
  quality->SetHexQualityMeasureToScaledJacobian();
  quality->Update();
  vtkDataArray* scaled = quality->GetOutput()->GetCellData()->GetArray("Quality");
  minimum = 1.0;
  inverted = 0;
  if (!scaled)
    return;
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
}

int vtkHTHexMesh::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkHTHexMesh::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const vtkSmartPointer<vtkUnstructuredGrid> input =
    vtkHTParallel::gatherOnRoot(vtkUnstructuredGrid::GetData(inputVector[0]));
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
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
  const ht::HexGrid grid =
    ht::hexGrid({ this->Dimensions[0], this->Dimensions[1], this->Dimensions[2] }, this->Padding);
  const vtkIdType count = grid.parameter.rows();
  if (!vtkHTCoreAdapter::reportStage(this, 0.05, "locate the grid points"))
  {
    vtkErrorMacro("Cancelled before locating the grid points; the output is empty.");
    return 0;
  }
  vtkIdType outside = 0;
  ht::Points mapped(count, 3);
  map.MapParameters(grid.parameter.data(), count, mapped.data(), nullptr, &outside);

  ht::HexOptimizationReport report;
  report.before = report.after = ht::hexMeshQuality(mapped, grid.hexes);
  if (this->Optimize && this->MaxIterations > 0)
  {
    ht::Points reference = grid.parameter;
    const Eigen::Vector3d scales = cuboidScales(input);
    for (int d = 0; d < 3; ++d)
      reference.col(d) *= scales[d];
    ht::HexOptimizationOptions options;
    options.maxIterations = this->MaxIterations;
    // Sliding: the surface points are unknowns in their tangent plane, not fixed.
    SurfaceProjection projection;
    if (this->SlideSurface && !projection.Build(input))
    {
      vtkErrorMacro("Hex mesh: the input is not a tet mesh with a boundary; the output is empty.");
      return 0;
    }
    ht::HexSurface surface;
    surface.sliding = grid.onSurface;
    surface.project = [&projection](Eigen::Vector3d& x, Eigen::Vector3d& normal) { projection(x, normal); };
    const std::vector<unsigned char> fixed =
      this->SlideSurface ? std::vector<unsigned char>(grid.onSurface.size(), 0) : grid.onSurface;
    const ht::Status optimized = ht::optimizeHexMesh(grid.hexes, reference, fixed, mapped, report, options,
      vtkHTCoreAdapter::progressOf(this, 0.2, 0.9), this->SlideSurface ? &surface : nullptr);
    if (!optimized)
    {
      vtkErrorMacro(<< "Hex mesh: " << optimized.message << "; the output is empty.");
      return 0;
    }
  }
  if (!vtkHTCoreAdapter::reportStage(this, 0.9, "scaled Jacobian"))
  {
    vtkErrorMacro("Cancelled before measuring the hexahedra; the output is empty.");
    return 0;
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(count);
  for (vtkIdType p = 0; p < count; ++p)
    points->SetPoint(p, &mapped(p, 0));
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(grid.hexes.rows(), 8 * grid.hexes.rows());
  for (Eigen::Index h = 0; h < grid.hexes.rows(); ++h)
  {
    vtkIdType ids[8];
    for (int l = 0; l < 8; ++l)
      ids[l] = grid.hexes(h, l);
    cells->InsertNextCell(8, ids);
  }
  output->SetPoints(points);
  output->SetCells(VTK_HEXAHEDRON, cells);
  vtkNew<vtkDoubleArray> parameters;
  parameters->SetName("UVW");
  parameters->SetNumberOfComponents(3);
  parameters->SetNumberOfTuples(count);
  vtkNew<vtkUnsignedCharArray> onSurface;
  onSurface->SetName("OnSurface");
  onSurface->SetNumberOfTuples(count);
  for (vtkIdType p = 0; p < count; ++p)
  {
    parameters->SetTypedTuple(p, &grid.parameter(p, 0));
    onSurface->SetValue(p, grid.onSurface[size_t(p)]);
  }
  output->GetPointData()->AddArray(parameters);
  output->GetPointData()->AddArray(onSurface);

  double minimum = 1.0;
  vtkIdType inverted = 0;
  addScaledJacobian(output, minimum, inverted);
  vtkFieldData* fields = output->GetFieldData();
  vtkHTCoreAdapter::setField(fields, "MinScaledJacobian", minimum);
  vtkHTCoreAdapter::setField(fields, "InvertedHexahedra", double(inverted));
  vtkHTCoreAdapter::setField(fields, "MinScaledJacobianBefore", report.before.minimum);
  vtkHTCoreAdapter::setField(fields, "InvertedHexahedraBefore", double(report.before.inverted));
  vtkHTCoreAdapter::setField(fields, "OptimizationIterations", double(report.iterations));
  vtkHTCoreAdapter::setField(fields, "OptimizationSeconds", report.seconds);
  vtkHTCoreAdapter::setField(fields, "SurfaceHeldSteps", double(report.surfaceHeldSteps));
  vtkHTCoreAdapter::setField(fields, "PointsNotLocated", double(outside));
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
  os << indent << "Padding: " << this->Padding << "\n";
  os << indent << "Optimize: " << this->Optimize << "\n";
  os << indent << "SlideSurface: " << this->SlideSurface << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
}
