#include "vtkHTCoreAdapter.h"

#include "TetGeometry.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkCellData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <cctype>
#include <string>
#include <vector>

namespace vtkHTCoreAdapter
{
ht::Status toSurface(vtkPolyData* input, ht::SurfaceMesh& surface, std::string* warning,
  std::vector<vtkIdType>* cellOfTriangle)
{
  if (!input || input->GetNumberOfPoints() == 0)
    return ht::Status::failure("the input surface is empty (no points)");
  std::vector<std::array<vtkIdType, 3>> triangles;
  std::vector<vtkIdType> cells;
  vtkIdType skippedPolys = 0;
  // Cell ids of a vtkPolyData count verts, lines, polys, then strips.
  const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const vtkIdType firstStrip = firstPoly + input->GetNumberOfPolys();
  auto polys = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    polys->GetCurrentCell(n, ids);
    if (n < 3)
    {
      ++skippedPolys;
      continue;
    }
    for (vtkIdType k = 2; k < n; ++k)
    {
      triangles.push_back({ ids[0], ids[k - 1], ids[k] });
      cells.push_back(firstPoly + polys->GetCurrentCellId());
    }
  }
  auto strips = vtk::TakeSmartPointer(input->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    strips->GetCurrentCell(n, ids);
    for (vtkIdType k = 2; k < n; ++k)
    {
      if (k % 2 == 0)
        triangles.push_back({ ids[k - 2], ids[k - 1], ids[k] });
      else
        triangles.push_back({ ids[k - 1], ids[k - 2], ids[k] });
      cells.push_back(firstStrip + strips->GetCurrentCellId());
    }
  }
  if (triangles.empty())
    return ht::Status::failure(input->GetNumberOfLines() + input->GetNumberOfVerts() > 0
        ? "the input has only lines or vertices: a closed triangle surface is needed"
        : "the input surface has no triangles");
  if (warning)
  {
    warning->clear();
    if (skippedPolys > 0)
      *warning = std::to_string(skippedPolys) + " polygons with fewer than 3 points were skipped";
    if (input->GetNumberOfLines() + input->GetNumberOfVerts() > 0)
      *warning += (warning->empty() ? "" : "; ") + std::string("line and vertex cells were ignored");
  }
  if (cellOfTriangle)
    *cellOfTriangle = cells;
  const vtkIdType np = input->GetNumberOfPoints();
  surface.points.resize(np, 3);
  for (vtkIdType i = 0; i < np; ++i)
    input->GetPoint(i, &surface.points(i, 0));
  surface.triangles.resize(Eigen::Index(triangles.size()), 3);
  for (size_t f = 0; f < triangles.size(); ++f)
    for (int c = 0; c < 3; ++c)
      surface.triangles(Eigen::Index(f), c) = int(triangles[f][size_t(c)]);
  return ht::Status::success();
}

ht::Status toTetMesh(vtkUnstructuredGrid* input, ht::TetMesh& mesh)
{
  if (!input || input->GetNumberOfCells() == 0)
    return ht::Status::failure("the input mesh has no cells");
  const vtkIdType nc = input->GetNumberOfCells();
  mesh.tets.resize(nc, 4);
  for (vtkIdType c = 0; c < nc; ++c)
  {
    if (input->GetCellType(c) != VTK_TETRA)
      return ht::Status::failure("the input mesh has non-tetrahedral cells (cell " +
        std::to_string(c) + "); run Tetrahedralize first");
    vtkIdType n;
    const vtkIdType* ids;
    input->GetCellPoints(c, n, ids);
    for (int k = 0; k < 4; ++k)
      mesh.tets(c, k) = int(ids[k]);
  }
  const vtkIdType np = input->GetNumberOfPoints();
  mesh.points.resize(np, 3);
  for (vtkIdType i = 0; i < np; ++i)
    input->GetPoint(i, &mesh.points(i, 0));
  return ht::Status::success();
}

void fromTetMesh(const ht::Points& points, const ht::Tets& tets, vtkUnstructuredGrid* output)
{
  vtkNew<vtkPoints> vtkpoints;
  vtkpoints->SetDataTypeToDouble();
  vtkpoints->SetNumberOfPoints(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    vtkpoints->SetPoint(i, points(i, 0), points(i, 1), points(i, 2));
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(tets.rows(), 4 * tets.rows());
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
  {
    const vtkIdType ids[4] = { tets(t, 0), tets(t, 1), tets(t, 2), tets(t, 3) };
    cells->InsertNextCell(4, ids);
  }
  output->SetPoints(vtkpoints);
  output->SetCells(VTK_TETRA, cells);
}

std::vector<double> pointValues(vtkPointSet* data, const char* name)
{
  vtkDataArray* array = data ? data->GetPointData()->GetArray(name) : nullptr;
  std::vector<double> values;
  if (!array)
    return values;
  values.resize(size_t(array->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    values[size_t(i)] = array->GetComponent(i, 0);
  return values;
}

void addPointArray(vtkPointSet* data, const char* name, const double* values, vtkIdType count)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(count);
  for (vtkIdType i = 0; i < count; ++i)
    array->SetValue(i, values[i]);
  data->GetPointData()->AddArray(array);
}

namespace
{
vtkNew<vtkDoubleArray> vectorArray(const char* name, const ht::Points& values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(values.rows());
  for (Eigen::Index i = 0; i < values.rows(); ++i)
    array->SetTypedTuple(i, &values(i, 0));
  return array;
}
}

void addPointArray(vtkPointSet* data, const char* name, const ht::Points& values)
{
  data->GetPointData()->AddArray(vectorArray(name, values));
}

void addCellArray(vtkPointSet* data, const char* name, const ht::Points& values)
{
  data->GetCellData()->AddArray(vectorArray(name, values));
}

void addCellArray(vtkPointSet* data, const char* name, const Eigen::VectorXd& values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(vtkIdType(values.size()));
  for (vtkIdType i = 0; i < vtkIdType(values.size()); ++i)
    array->SetValue(i, values[i]);
  data->GetCellData()->AddArray(array);
}

void addFormGradients(vtkPointSet* data, const ht::TetMesh& mesh, const Eigen::VectorXd& u,
  const Eigen::VectorXd& v, const Eigen::VectorXd& w)
{
  const ht::TetGeometry geometry = ht::computeTetGeometry(mesh);
  addCellArray(data, "FormU", ht::tetGradients(mesh, geometry, u));
  addCellArray(data, "FormV", ht::tetGradients(mesh, geometry, v));
  addCellArray(data, "FormW", ht::tetGradients(mesh, geometry, w));
}

void setField(vtkFieldData* fields, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fields->AddArray(array);
}

void setField(vtkFieldData* fields, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fields->AddArray(array);
}

void setFieldTuple(vtkFieldData* fields, const char* name, const double* values, int count)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(count);
  array->SetNumberOfTuples(1);
  for (int k = 0; k < count; ++k)
    array->SetComponent(0, k, values[k]);
  fields->RemoveArray(name);
  fields->AddArray(array);
}

double getField(vtkFieldData* fields, const char* name, double fallback)
{
  vtkDataArray* array = fields ? fields->GetArray(name) : nullptr;
  return array && array->GetNumberOfTuples() > 0 ? array->GetComponent(0, 0) : fallback;
}

namespace
{
// True when the algorithm is asked to stop. The request is consumed: VTK's executive no
// longer clears AbortExecute before a run, so without this the next update would stop too.
// CheckAbort() has set AbortOutput, so the executive still marks this run's outputs aborted.
bool consumeAbort(vtkAlgorithm* algorithm)
{
  if (!algorithm->CheckAbort())
    return false;
  algorithm->AbortExecute = 0; // not SetAbortExecute: that would mark the filter modified
  return true;
}
}

std::string menuLabel(const char* className)
{
  std::string name = className ? className : "";
  if (name.rfind("vtkHT", 0) != 0)
    return name;
  std::string label = "HT";
  for (size_t i = 5; i < name.size(); ++i)
  {
    if (std::isupper(static_cast<unsigned char>(name[i])))
      label += ' ';
    label += name[i];
  }
  return label;
}

void setProgressText(vtkAlgorithm* algorithm, const char* stage)
{
  std::string text = menuLabel(algorithm->GetClassName());
  if (stage && *stage)
    text += std::string(": ") + stage;
  algorithm->SetProgressText(text.c_str());
}

ht::ProgressCallback progressOf(vtkAlgorithm* algorithm, double first, double last)
{
  return [algorithm, first, last](double fraction, const char* stage) {
    setProgressText(algorithm, stage);
    algorithm->UpdateProgress(first + (last - first) * fraction);
    return !consumeAbort(algorithm);
  };
}

bool reportStage(vtkAlgorithm* algorithm, double fraction, const char* stage)
{
  setProgressText(algorithm, stage);
  algorithm->UpdateProgress(fraction);
  return !consumeAbort(algorithm);
}
}
