#include "vtkHTCuboidCorrespondence.h"

#include "Alignment.h"
#include "vtkHTCoreAdapter.h"

#include "vtkAbstractArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkVariant.h"

#include "vtkDataArray.h"
#include "vtkGenericCell.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkTetra.h"
#include "vtkUnstructuredGrid.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <chrono>
#include <sstream>
#include <cmath>
#include <vector>

namespace
{
vtkSmartPointer<vtkStaticCellLocator> makeLocator(vtkUnstructuredGrid* mesh)
{
  auto locator = vtkSmartPointer<vtkStaticCellLocator>::New();
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  return locator;
}

void interpolate(vtkUnstructuredGrid* mesh, vtkDataArray* values, vtkIdType cellId,
  const double weights[4], double out[3])
{
  out[0] = out[1] = out[2] = 0.0;
  vtkIdType n;
  const vtkIdType* ids;
  mesh->GetCellPoints(cellId, n, ids);
  for (vtkIdType k = 0; k < n; ++k)
  {
    double x[3];
    if (values)
      values->GetTuple(ids[k], x);
    else
      mesh->GetPoint(ids[k], x);
    for (int d = 0; d < 3; ++d)
      out[d] += weights[k] * x[d];
  }
}

// Face neighbours of a tet mesh: 4 per cell, the cell across the face opposite corner k,
// -1 on the boundary (and for cells that are not tets).
std::vector<vtkIdType> faceNeighbours(vtkUnstructuredGrid* mesh)
{
  struct Face
  {
    std::array<vtkIdType, 3> corners;
    vtkIdType slot; // 4 * cell + k
    bool operator<(const Face& other) const { return this->corners < other.corners; }
  };
  const vtkIdType cells = mesh->GetNumberOfCells();
  std::vector<Face> faces;
  faces.reserve(size_t(4 * cells));
  for (vtkIdType c = 0; c < cells; ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, n, ids);
    if (n != 4)
      continue;
    for (int k = 0; k < 4; ++k)
    {
      Face face{ { ids[(k + 1) % 4], ids[(k + 2) % 4], ids[(k + 3) % 4] }, 4 * c + k };
      std::sort(face.corners.begin(), face.corners.end());
      faces.push_back(face);
    }
  }
  std::sort(faces.begin(), faces.end());
  std::vector<vtkIdType> neighbours(size_t(4 * cells), -1);
  for (size_t f = 0; f + 1 < faces.size(); ++f)
    if (faces[f].corners == faces[f + 1].corners)
    {
      neighbours[size_t(faces[f].slot)] = faces[f + 1].slot / 4;
      neighbours[size_t(faces[f + 1].slot)] = faces[f].slot / 4;
    }
  return neighbours;
}

// VTK's tet accepts a point up to 1e-3 (in parametric coordinates) outside itself, and its
// weights then extrapolate: a transfer of a copy onto its similarity copy was off by 1e-6
// of the diagonal at such points. So the walk goes on to the neighbour across the face of
// the most negative weight while that raises the least weight, and a point inside the
// mesh ends in the cell that holds it. geometry: the mesh the locator searches.
vtkIdType refineCell(vtkUnstructuredGrid* geometry, const std::vector<vtkIdType>& neighbours,
  const double x[3], vtkIdType cell, double weights[4])
{
  for (int step = 0; step < 16; ++step)
  {
    const int k = int(std::min_element(weights, weights + 4) - weights);
    if (weights[k] >= -1e-13)
      break;
    const vtkIdType next = neighbours[size_t(4 * cell + k)];
    if (next < 0)
      break;
    vtkIdType n;
    const vtkIdType* ids;
    geometry->GetCellPoints(next, n, ids);
    double corners[4][3], candidate[4];
    for (int j = 0; j < 4; ++j)
      geometry->GetPoint(ids[j], corners[j]);
    if (!vtkTetra::BarycentricCoords(const_cast<double*>(x), corners[0], corners[1], corners[2],
          corners[3], candidate))
      break;
    if (*std::min_element(candidate, candidate + 4) <= weights[k])
      break;
    cell = next;
    std::copy(candidate, candidate + 4, weights);
  }
  return cell;
}

// For each of count points (row-major xyz) finds its cell in the locator's mesh and
// writes the interpolation of `values` (the mesh's points when null) to out. Points in no
// cell use the closest point of the closest cell and are flagged in missed. FindCell runs
// in parallel (thread-safe for vtkStaticCellLocator); the rare closest-point fallbacks run
// serially.
vtkIdType locateAndInterpolate(vtkStaticCellLocator* locator,
  const std::vector<vtkIdType>& neighbours, vtkUnstructuredGrid* mesh, vtkDataArray* values,
  const double* points, vtkIdType count, double* out, char* missed)
{
  auto* geometry = vtkUnstructuredGrid::SafeDownCast(locator->GetDataSet());
  vtkSMPThreadLocalObject<vtkGenericCell> cells;
  vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
    vtkGenericCell* cell = cells.Local();
    for (vtkIdType i = begin; i < end; ++i)
    {
      double x[3] = { points[3 * i], points[3 * i + 1], points[3 * i + 2] };
      double pcoords[3], weights[4];
      int subId = 0;
      vtkIdType cellId = locator->FindCell(x, 0.0, cell, subId, pcoords, weights);
      missed[i] = cellId < 0;
      if (cellId >= 0 && geometry && cell->GetCellType() == VTK_TETRA)
        cellId = refineCell(geometry, neighbours, x, cellId, weights);
      if (cellId >= 0)
        interpolate(mesh, values, cellId, weights, out + 3 * i);
    }
  });
  vtkIdType outside = 0;
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType i = 0; i < count; ++i)
  {
    if (!missed[i])
      continue;
    ++outside;
    double x[3] = { points[3 * i], points[3 * i + 1], points[3 * i + 2] };
    double closest[3], distance2, pcoords[3], weights[4];
    vtkIdType cellId = -1;
    int subId = 0;
    locator->FindClosestPoint(x, closest, cell, cellId, subId, distance2);
    if (cellId < 0)
    {
      out[3 * i] = out[3 * i + 1] = out[3 * i + 2] = 0.0;
      continue;
    }
    cell->EvaluatePosition(closest, nullptr, subId, pcoords, distance2, weights);
    interpolate(mesh, values, cellId, weights, out + 3 * i);
  }
  return outside;
}
}

namespace
{
double meshVolume(vtkUnstructuredGrid* mesh)
{
  double volume = 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, n, ids);
    if (n != 4)
      continue;
    double x[4][3];
    for (int k = 0; k < 4; ++k)
      mesh->GetPoint(ids[k], x[k]);
    double e[3][3];
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d)
        e[k][d] = x[k + 1][d] - x[0][d];
    volume += std::abs(vtkMath::Determinant3x3(e)) / 6.0;
  }
  return volume;
}
}

vtkHTCuboidCorrespondence::vtkHTCuboidCorrespondence() = default;
vtkHTCuboidCorrespondence::~vtkHTCuboidCorrespondence() = default;

ht::Status vtkHTCuboidCorrespondence::Build(vtkUnstructuredGrid* source, vtkUnstructuredGrid* target)
{
  if (!source || source->GetNumberOfCells() == 0)
    return ht::Status::failure("the source mesh is empty");
  if (!target || target->GetNumberOfCells() == 0)
    return ht::Status::failure("the target mesh is empty");
  vtkDataArray* sourceUVW = source->GetPointData()->GetArray("UVW");
  vtkDataArray* targetUVW = target->GetPointData()->GetArray("UVW");
  if (!sourceUVW || sourceUVW->GetNumberOfComponents() != 3)
    return ht::Status::failure("the source mesh has no UVW point array: parameterize it first (HT Cuboid Map)");
  if (!targetUVW || targetUVW->GetNumberOfComponents() != 3)
    return ht::Status::failure("the target mesh has no UVW point array: parameterize it first (HT Cuboid Map)");
  this->Source = source;
  this->Target = target;
  this->SourceUVW = sourceUVW;
  this->TargetParameter = vtkSmartPointer<vtkUnstructuredGrid>::New();
  this->TargetParameter->ShallowCopy(target);
  vtkNew<vtkPoints> parameterPoints;
  parameterPoints->SetDataTypeToDouble();
  parameterPoints->SetNumberOfPoints(target->GetNumberOfPoints());
  for (vtkIdType i = 0; i < target->GetNumberOfPoints(); ++i)
    parameterPoints->SetPoint(i, targetUVW->GetTuple3(i));
  this->TargetParameter->SetPoints(parameterPoints);
  const double sourceVolume = meshVolume(source), targetVolume = meshVolume(target);
  this->Scale = sourceVolume > 0 && targetVolume > 0 ? std::cbrt(targetVolume / sourceVolume) : 1.0;
  this->SourceNeighbours = faceNeighbours(this->Source);
  this->TargetNeighbours = faceNeighbours(this->Target);
  this->SourceLocator = makeLocator(this->Source);
  this->TargetLocator = makeLocator(this->Target);
  this->TargetParameterLocator = makeLocator(this->TargetParameter);
  return ht::Status::success();
}

void vtkHTCuboidCorrespondence::MapPoints(const double* points, vtkIdType count, double* uvw,
  double* mapped, signed char* outcome, vtkIdType counts[3], double seconds[2]) const
{
  std::vector<char> outsideSource(static_cast<size_t>(count)), outsideTarget(static_cast<size_t>(count));
  const auto start = std::chrono::steady_clock::now();
  locateAndInterpolate(this->SourceLocator, this->SourceNeighbours, this->Source, this->SourceUVW, points, count, uvw,
    outsideSource.data());
  const auto middle = std::chrono::steady_clock::now();
  locateAndInterpolate(this->TargetParameterLocator, this->TargetNeighbours, this->Target, nullptr, uvw, count, mapped,
    outsideTarget.data());
  if (seconds)
  {
    seconds[0] = std::chrono::duration<double>(middle - start).count();
    seconds[1] = std::chrono::duration<double>(std::chrono::steady_clock::now() - middle).count();
  }
  counts[0] = counts[1] = counts[2] = 0;
  for (vtkIdType i = 0; i < count; ++i)
  {
    outcome[i] = outsideSource[size_t(i)] ? OutsideSource
                                          : (outsideTarget[size_t(i)] ? OutsideTargetParameter : Mapped);
    counts[Mapped] += outcome[i] == Mapped;
    counts[OutsideSource] += outsideSource[size_t(i)];
    counts[OutsideTargetParameter] += outsideTarget[size_t(i)];
  }
}

void vtkHTCuboidCorrespondence::MapParameters(const double* uvw, vtkIdType count, double* mapped,
  signed char* outcome, vtkIdType* outside) const
{
  std::vector<char> missed(static_cast<size_t>(count));
  const vtkIdType n = locateAndInterpolate(this->TargetParameterLocator, this->TargetNeighbours, this->Target, nullptr,
    uvw, count, mapped, missed.data());
  if (outcome)
    for (vtkIdType i = 0; i < count; ++i)
      outcome[i] = missed[size_t(i)] ? OutsideTargetParameter : Mapped;
  if (outside)
    *outside = n;
}

vtkIdType vtkHTCuboidCorrespondence::LocateParameters(const double* uvw, vtkIdType count,
  vtkIdType* cells, double* weights, signed char* missedOut) const
{
  std::vector<char> missed(static_cast<size_t>(count));
  vtkSMPThreadLocalObject<vtkGenericCell> genericCells;
  vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
    vtkGenericCell* cell = genericCells.Local();
    for (vtkIdType i = begin; i < end; ++i)
    {
      double x[3] = { uvw[3 * i], uvw[3 * i + 1], uvw[3 * i + 2] };
      double pcoords[3];
      int subId = 0;
      cells[i] = this->TargetParameterLocator->FindCell(x, 0.0, cell, subId, pcoords, weights + 4 * i);
      missed[size_t(i)] = cells[i] < 0;
      if (cells[i] >= 0 && cell->GetCellType() == VTK_TETRA)
        cells[i] = refineCell(this->TargetParameter, this->TargetNeighbours, x, cells[i], weights + 4 * i);
    }
  });
  vtkIdType outside = 0;
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType i = 0; i < count; ++i)
  {
    if (!missed[size_t(i)])
      continue;
    ++outside;
    double x[3] = { uvw[3 * i], uvw[3 * i + 1], uvw[3 * i + 2] };
    double closest[3], distance2, pcoords[3];
    int subId = 0;
    this->TargetParameterLocator->FindClosestPoint(x, closest, cell, cells[i], subId, distance2);
    if (cells[i] >= 0)
      cell->EvaluatePosition(closest, nullptr, subId, pcoords, distance2, weights + 4 * i);
  }
  if (missedOut)
    for (vtkIdType i = 0; i < count; ++i)
      missedOut[i] = static_cast<signed char>(missed[size_t(i)]);
  return outside;
}

bool vtkHTCuboidCorrespondence::InsideTarget(const double x[3]) const
{
  vtkNew<vtkGenericCell> cell;
  double pcoords[3], weights[4];
  int subId;
  double point[3] = { x[0], x[1], x[2] };
  return this->TargetLocator->FindCell(point, 0.0, cell, subId, pcoords, weights) >= 0;
}

namespace
{
bool readNine(vtkFieldData* fields, const char* name, double values[9])
{
  vtkDataArray* array = fields ? fields->GetArray(name) : nullptr;
  if (!array || array->GetNumberOfComponents() * array->GetNumberOfTuples() < 9)
    return false;
  for (int k = 0; k < 9; ++k)
    values[k] = array->GetComponent(k / array->GetNumberOfComponents(), k % array->GetNumberOfComponents());
  return true;
}

Eigen::Matrix3d matrixOf(const double values[9])
{
  Eigen::Matrix3d m;
  for (int k = 0; k < 9; ++k)
    m(k / 3, k % 3) = values[k];
  return m;
}

bool userLabelled(vtkFieldData* fields)
{
  vtkAbstractArray* method = fields ? fields->GetAbstractArray("PartitionMethod") : nullptr;
  return method && method->GetNumberOfValues() > 0 &&
    method->GetVariantValue(0).ToString() == "user labels";
}
}

void vtkHTFrameCheck::Check(vtkDataObject* source, vtkDataObject* target)
{
  vtkFieldData* s = source ? source->GetFieldData() : nullptr;
  vtkFieldData* t = target ? target->GetFieldData() : nullptr;
  this->Available = readNine(s, "PartitionFrame", this->SourceFrame) &&
    readNine(t, "PartitionFrame", this->TargetFrame);
  if (!readNine(t, "AlignmentRotation", this->Rotation))
    for (int k = 0; k < 9; ++k)
      this->Rotation[k] = k % 4 == 0 ? 1 : 0;
  vtkAbstractArray* method = t ? t->GetAbstractArray("AlignmentMethod") : nullptr;
  this->Alignment = method && method->GetNumberOfValues() > 0 ? method->GetVariantValue(0).ToString() : "none";
  this->UserLabels = userLabelled(s) || userLabelled(t);
  this->Angle = this->Available
    ? ht::frameAngle(matrixOf(this->SourceFrame), matrixOf(this->TargetFrame), matrixOf(this->Rotation))
    : 0.0;
}

std::string vtkHTFrameCheck::Warning() const
{
  if (!this->Available)
    return "the source or the target has no PartitionFrame field: whether their layouts "
           "correspond cannot be checked";
  if (this->UserLabels || !(this->Angle > ht::FrameAngleWarningDegrees))
    return "";
  std::ostringstream text;
  text.precision(3);
  text << "the source's and the target's frames disagree by " << this->Angle
       << " degrees after alignment (alignment: " << this->Alignment << "; the threshold is "
       << ht::FrameAngleWarningDegrees
       << "): their layouts do not correspond, front of one is not front of the other. "
          "Align the target (HT Align, --align) and partition it with Frame = Aligned, or give "
          "both the same frame";
  return text.str();
}

void vtkHTFrameCheck::AddFields(vtkFieldData* fields) const
{
  vtkHTCoreAdapter::setFieldTuple(fields, "SourceFrame", this->SourceFrame, 9);
  vtkHTCoreAdapter::setFieldTuple(fields, "TargetFrame", this->TargetFrame, 9);
  vtkHTCoreAdapter::setFieldTuple(fields, "AlignmentRotation", this->Rotation, 9);
  vtkHTCoreAdapter::setField(fields, "FrameAngle", this->Angle);
  vtkHTCoreAdapter::setField(fields, "FrameAlignment", this->Alignment);
  vtkHTCoreAdapter::setField(fields, "FramesCompared", this->Available ? 1.0 : 0.0);
  vtkHTCoreAdapter::setField(fields, "FrameWarningDegrees", ht::FrameAngleWarningDegrees);
}
