#include "vtkHTAlign.h"

#include "Alignment.h"
#include "BoundarySurface.h"
#include "vtkHTCoreAdapter.h"
#include "vtkHTParallel.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIterativeClosestPointTransform.h"
#include "vtkLandmarkTransform.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnstructuredGrid.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkHTAlign);

vtkHTAlign::vtkHTAlign()
{
  this->SetNumberOfInputPorts(4);
  this->SetNumberOfOutputPorts(2);
}

const char* vtkHTAlign::MethodName(int method)
{
  switch (method)
  {
    case None:
      return "none";
    case Moments:
      return "moments";
    case Icp:
      return "icp";
    case Landmarks:
      return "landmarks";
    default:
      return "";
  }
}

int vtkHTAlign::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port < 2 ? "vtkPointSet" : "vtkDataSet");
  if (port >= 2)
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

namespace
{
// A shape as the alignment needs it: its boundary with only the referenced points (ICP
// takes every point of its source as a candidate landmark), the solid when it has one.
struct Shape
{
  bool solid = false;
  ht::TetMesh tets;
  ht::SurfaceMesh boundary; // compact
  vtkSmartPointer<vtkPolyData> surface;
  double diagonal = 0;
};

ht::SurfaceMesh compact(const ht::SurfaceMesh& surface)
{
  std::vector<int> index(size_t(surface.points.rows()), -1);
  int used = 0;
  ht::SurfaceMesh out;
  out.triangles = surface.triangles;
  for (Eigen::Index t = 0; t < surface.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k)
    {
      int& i = index[size_t(surface.triangles(t, k))];
      if (i < 0)
        i = used++;
      out.triangles(t, k) = i;
    }
  out.points.resize(used, 3);
  for (size_t v = 0; v < index.size(); ++v)
    if (index[v] >= 0)
      out.points.row(index[v]) = surface.points.row(Eigen::Index(v));
  return out;
}

vtkSmartPointer<vtkPolyData> toPolyData(const ht::SurfaceMesh& surface)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(surface.points.rows());
  for (Eigen::Index i = 0; i < surface.points.rows(); ++i)
    points->SetPoint(i, surface.points(i, 0), surface.points(i, 1), surface.points(i, 2));
  vtkNew<vtkCellArray> cells;
  for (Eigen::Index t = 0; t < surface.triangles.rows(); ++t)
  {
    const vtkIdType ids[3] = { surface.triangles(t, 0), surface.triangles(t, 1), surface.triangles(t, 2) };
    cells->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  return poly;
}

ht::Status shapeOf(vtkPointSet* data, const char* what, Shape& shape)
{
  ht::SurfaceMesh boundary;
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(data))
  {
    ht::Status ok = vtkHTCoreAdapter::toTetMesh(grid, shape.tets);
    if (!ok)
      return ht::Status::failure(std::string("the ") + what + ": " + ok.message);
    boundary = ht::extractBoundary(shape.tets).surface;
    shape.solid = true;
  }
  else if (auto* poly = vtkPolyData::SafeDownCast(data))
  {
    ht::Status ok = vtkHTCoreAdapter::toSurface(poly, boundary);
    if (!ok)
      return ht::Status::failure(std::string("the ") + what + ": " + ok.message);
  }
  else
    return ht::Status::failure(std::string("the ") + what + " must be a tet mesh or a surface");
  if (boundary.triangles.rows() == 0)
    return ht::Status::failure(std::string("the ") + what + " has no boundary triangles");
  shape.boundary = compact(boundary);
  shape.surface = toPolyData(shape.boundary);
  shape.diagonal =
    (shape.boundary.points.colwise().maxCoeff() - shape.boundary.points.colwise().minCoeff()).norm();
  return ht::Status::success();
}

// Root mean square distance from the target's boundary vertices, moved by s, to the
// source's boundary (at most about 4000 vertices, evenly strided).
double rmsDistance(const Shape& target, const ht::Similarity& s, vtkStaticCellLocator* source)
{
  const Eigen::Index n = target.boundary.points.rows();
  const Eigen::Index stride = std::max<Eigen::Index>(1, n / 4000);
  vtkNew<vtkGenericCell> cell;
  double sum = 0;
  int count = 0;
  for (Eigen::Index i = 0; i < n; i += stride)
  {
    const Eigen::Vector3d x = s.apply(target.boundary.points.row(i).transpose());
    double point[3] = { x[0], x[1], x[2] }, closest[3], distance2;
    vtkIdType cellId;
    int subId;
    source->FindClosestPoint(point, closest, cell, cellId, subId, distance2);
    sum += distance2;
    ++count;
  }
  return count > 0 ? std::sqrt(sum / count) : 0.0;
}

// ICP in similarity mode from start: the target's boundary moved by start is fitted to the
// source's boundary; returns the composed similarity.
ht::Similarity refineByIcp(const Shape& target, const ht::Similarity& start, const Shape& source,
  int iterations)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(target.boundary.points.rows());
  for (Eigen::Index i = 0; i < target.boundary.points.rows(); ++i)
  {
    const Eigen::Vector3d x = start.apply(target.boundary.points.row(i).transpose());
    points->SetPoint(i, x.data());
  }
  vtkNew<vtkPolyData> moved;
  moved->SetPoints(points);
  vtkNew<vtkIterativeClosestPointTransform> icp;
  icp->SetSource(moved);
  icp->SetTarget(source.surface);
  icp->GetLandmarkTransform()->SetModeToSimilarity();
  icp->StartByMatchingCentroidsOff();
  icp->SetMaximumNumberOfIterations(iterations);
  icp->SetMaximumNumberOfLandmarks(1000);
  icp->CheckMeanDistanceOn();
  icp->SetMeanDistanceModeToRMS();
  icp->SetMaximumMeanDistance(1e-9 * source.diagonal);
  icp->Update();
  vtkMatrix4x4* m = icp->GetMatrix();
  Eigen::Matrix3d linear;
  Eigen::Vector3d shift;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
      linear(r, c) = m->GetElement(r, c);
    shift[r] = m->GetElement(r, 3);
  }
  ht::Similarity step;
  step.scale = std::cbrt(linear.determinant());
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(linear, Eigen::ComputeFullU | Eigen::ComputeFullV);
  step.rotation = svd.matrixU() * svd.matrixV().transpose();
  step.translation = shift;
  if (!(step.scale > 0) || !step.rotation.allFinite() || step.rotation.determinant() < 0)
    return start;
  return step.after(start);
}

ht::Points pointsOf(vtkDataSet* data)
{
  ht::Points points(data->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
    data->GetPoint(i, &points(i, 0));
  return points;
}

void setMatrix(vtkFieldData* fields, const char* name, const Eigen::Matrix3d& m)
{
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> rows = m;
  vtkHTCoreAdapter::setFieldTuple(fields, name, rows.data(), 9);
}
}

int vtkHTAlign::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // As every filter here (decisions.md §15): the whole shapes on rank 0.
  const vtkSmartPointer<vtkPointSet> target =
    vtkHTParallel::gatherOnRoot(vtkPointSet::GetData(inputVector[0]));
  const vtkSmartPointer<vtkPointSet> source =
    vtkHTParallel::gatherOnRoot(vtkPointSet::GetData(inputVector[1]));
  const vtkSmartPointer<vtkDataSet> sourceLandmarks =
    vtkHTParallel::gatherOnRoot(vtkDataSet::GetData(inputVector[2]));
  const vtkSmartPointer<vtkDataSet> targetLandmarks =
    vtkHTParallel::gatherOnRoot(vtkDataSet::GetData(inputVector[3]));
  vtkPointSet* output = vtkPointSet::GetData(outputVector, 0);
  vtkPointSet* moved = vtkPointSet::GetData(outputVector, 1);
  if (!vtkHTParallel::isRoot())
    return 1;
  if (!target || target->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("Empty target: nothing to align.");
    return 1;
  }
  if (!source || source->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The source (input 1) is empty: it is the shape the target is aligned to.");
    return 0;
  }
  const auto start = std::chrono::steady_clock::now();
  output->ShallowCopy(target);
  ht::Similarity similarity;
  std::string ambiguity;
  Shape sourceShape, targetShape;
  ht::Status ok;
  if (this->Method != None)
  {
    ok = shapeOf(source, "source", sourceShape);
    if (ok)
      ok = shapeOf(target, "target", targetShape);
    if (!ok)
    {
      vtkErrorMacro(<< "Alignment: " << ok.message);
      return 0;
    }
  }
  vtkNew<vtkStaticCellLocator> locator;
  if (this->Method != None)
  {
    locator->SetDataSet(sourceShape.surface);
    locator->BuildLocator();
  }
  if (this->Method == Moments || this->Method == Icp)
  {
    const bool solid = sourceShape.solid && targetShape.solid;
    ht::ShapeMoments ms, mt;
    ok = solid ? ht::solidMoments(sourceShape.tets, ms) : ht::surfaceMoments(sourceShape.boundary, ms);
    if (ok)
      ok = solid ? ht::solidMoments(targetShape.tets, mt) : ht::surfaceMoments(targetShape.boundary, mt);
    ht::MomentsAlignment moments;
    if (ok)
      ok = ht::alignByMoments(ms, mt, moments);
    if (!ok)
    {
      vtkErrorMacro(<< "Alignment by moments: " << ok.message);
      return 0;
    }
    std::vector<ht::Similarity> starts = moments.candidates;
    if (this->Method == Icp)
    {
      // The target's own pose too: two shapes posed alike but unlike in their moments
      // (different shapes) are best fitted from where they are.
      ht::Similarity pose = moments.candidates.front();
      pose.rotation.setIdentity();
      pose.translation = ms.centroid - pose.scale * mt.centroid;
      starts.push_back(pose);
      for (ht::Similarity& start : starts)
        start = refineByIcp(targetShape, start, sourceShape, this->IcpIterations);
    }
    double best = std::numeric_limits<double>::infinity(), second = best;
    for (const ht::Similarity& candidate : starts)
    {
      const double rms = rmsDistance(targetShape, candidate, locator);
      if (rms < best)
      {
        second = best;
        best = rms;
        similarity = candidate;
      }
      else
        second = std::min(second, rms);
    }
    if (!moments.ambiguity.empty())
    {
      std::ostringstream text;
      text << moments.ambiguity << "; the " << (this->Method == Icp ? "ICP fit" : "rotation")
           << " nearest the source surface was kept (rms distance " << best / sourceShape.diagonal
           << " of the diagonal, the next " << second / sourceShape.diagonal
           << "): check the layouts, or give landmarks";
      ambiguity = text.str();
      vtkWarningMacro(<< "Alignment: " << ambiguity << ".");
    }
  }
  else if (this->Method == Landmarks)
  {
    if (!sourceLandmarks || !targetLandmarks)
    {
      vtkErrorMacro("Alignment by landmarks needs the source's landmarks (input 2) and the "
                    "target's (input 3).");
      return 0;
    }
    if (sourceLandmarks->GetNumberOfPoints() != targetLandmarks->GetNumberOfPoints())
    {
      vtkErrorMacro(<< "Alignment by landmarks: the source's landmarks are "
                    << sourceLandmarks->GetNumberOfPoints() << " points, the target's "
                    << targetLandmarks->GetNumberOfPoints()
                    << ": they must be the same points in the same order.");
      return 0;
    }
    ok = ht::similarityFromLandmarks(pointsOf(targetLandmarks), pointsOf(sourceLandmarks), similarity);
    if (!ok)
    {
      vtkErrorMacro(<< "Alignment by landmarks: " << ok.message);
      return 0;
    }
  }

  vtkFieldData* fields = output->GetFieldData();
  vtkHTCoreAdapter::setField(fields, "AlignmentMethod", std::string(MethodName(this->Method)));
  vtkHTCoreAdapter::setField(fields, "AlignmentScale", similarity.scale);
  setMatrix(fields, "AlignmentRotation", similarity.rotation);
  vtkHTCoreAdapter::setFieldTuple(fields, "AlignmentTranslation", similarity.translation.data(), 3);
  vtkHTCoreAdapter::setField(fields, "AlignmentRms",
    this->Method == None ? 0.0 : rmsDistance(targetShape, similarity, locator) / sourceShape.diagonal);
  vtkHTCoreAdapter::setField(fields, "AlignmentAmbiguity", ambiguity);
  vtkHTCoreAdapter::setField(fields, "AlignmentSeconds",
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if (vtkDataArray* frame = source->GetFieldData()->GetArray("PartitionFrame"))
  {
    if (frame->GetNumberOfComponents() * frame->GetNumberOfTuples() < 9)
    {
      vtkErrorMacro("The source's PartitionFrame has fewer than 9 values.");
      return 0;
    }
    Eigen::Matrix3d sourceFrame;
    for (int k = 0; k < 9; ++k)
      sourceFrame(k / 3, k % 3) = frame->GetComponent(0, k);
    setMatrix(fields, "AlignedFrame", ht::carriedFrame(sourceFrame, similarity.rotation));
  }
  else
  {
    fields->RemoveArray("AlignedFrame");
    vtkWarningMacro("The source has no PartitionFrame field (connect the source's HT Boundary "
                    "Partition, Harmonic Forms or Cuboid Map output): no AlignedFrame is written.");
  }

  moved->ShallowCopy(output);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(target->GetNumberOfPoints());
  for (vtkIdType i = 0; i < target->GetNumberOfPoints(); ++i)
  {
    Eigen::Vector3d x;
    target->GetPoint(i, x.data());
    points->SetPoint(i, similarity.apply(x).data());
  }
  moved->SetPoints(points);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkHTAlign::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << MethodName(this->Method) << "\n";
  os << indent << "IcpIterations: " << this->IcpIterations << "\n";
}
