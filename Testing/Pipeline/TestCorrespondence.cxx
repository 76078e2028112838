// The transfer's correspondence: the target aligned onto the source before its layout is
// chosen (vtkHTAlign, Frame = Aligned), and the check of the two frames in the filters
// that use two cuboid maps. Known answers: a similarity copy, a taper, a quarter turn.
#include "MessageCollector.h"
#include "Pipeline.h"
#include "SurfaceIO.h"

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkHTAlign.h"
#include "vtkHTBoundaryPartition.h"
#include "vtkHTFieldTransfer.h"
#include "vtkHTMorph.h"
#include "vtkHTStructureTransfer.h"
#include "vtkHTTetrahedralize.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <functional>
#include <iostream>

namespace
{
vtkSmartPointer<vtkPolyData> readSurface(const std::string& file)
{
  std::string error;
  vtkSmartPointer<vtkDataObject> data = readMesh(std::string(HT_SOURCE_DATA_DIR) + "/" + file, error);
  EXPECT_NE(data, nullptr) << error;
  return data ? asSurface(data) : nullptr;
}

// blob.vtp is symmetric under a half turn about its long axis (its third moments along two
// axes are 1e-14): a similarity copy of it cannot be told from the copy turned by that
// symmetry. Bent by two quadratic terms it is lopsided: the moments settle every sign.
vtkSmartPointer<vtkPolyData> lopsidedBlob();

// The similarity of the issue: 40 degrees about a tilted axis, scale 1.3, moved.
Eigen::Matrix4d similarityCopy()
{
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = 1.3 *
    Eigen::AngleAxisd(40.0 * EIGEN_PI / 180.0, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  m.topRightCorner<3, 1>() = Eigen::Vector3d(0.7, -1.2, 2.5);
  return m;
}

template <typename Data>
vtkSmartPointer<Data> transformed(Data* data, const Eigen::Matrix4d& matrix)
{
  vtkNew<vtkTransform> transform;
  const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> rowMajor = matrix;
  transform->SetMatrix(rowMajor.data());
  vtkNew<vtkTransformFilter> filter;
  filter->SetInputData(data);
  filter->SetTransform(transform);
  filter->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  filter->Update();
  return Data::SafeDownCast(filter->GetOutput());
}

// Every point moved by f (a deformation of the whole space).
vtkSmartPointer<vtkPolyData> deformed(vtkPolyData* surface, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& f)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(surface);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    Eigen::Vector3d x;
    surface->GetPoint(i, x.data());
    points->SetPoint(i, f(x).data());
  }
  out->SetPoints(points);
  return out;
}

vtkSmartPointer<vtkPolyData> lopsidedBlob()
{
  return deformed(readSurface("blob.vtp"), [](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(x[0] + 0.2 * x[1] * x[1], x[1], x[2] + 0.15 * x[0] * x[0]);
  });
}

// The angle in degrees of the rotation of the target's alignment (its AlignmentRotation).
double alignmentTurn(vtkDataObject* target)
{
  vtkDataArray* a = target->GetFieldData()->GetArray("AlignmentRotation");
  if (!a)
    return std::nan("");
  Eigen::Matrix3d r;
  for (int k = 0; k < 9; ++k)
    r(k / 3, k % 3) = a->GetComponent(0, k);
  return Eigen::AngleAxisd(r).angle() * 180.0 / EIGEN_PI;
}

vtkSmartPointer<vtkUnstructuredGrid> tetrahedralized(vtkPolyData* surface, int vertices)
{
  vtkNew<vtkHTTetrahedralize> tets;
  tets->SetInputData(surface);
  tets->SetTargetVertices(vertices);
  tets->Update();
  return tets->GetOutput();
}

struct Shape
{
  vtkSmartPointer<vtkPolyData> surface;
  vtkSmartPointer<vtkUnstructuredGrid> tets;
};

// The parameterized mesh; with alignTo, the layout in alignTo's frame carried over.
vtkSmartPointer<vtkUnstructuredGrid> parameterized(const Shape& shape, bool harmonic,
  vtkUnstructuredGrid* alignTo = nullptr, int align = vtkHTAlign::None, int frame = 0,
  const Eigen::Vector3d& rotation = Eigen::Vector3d::Zero(), vtkPointSet* referenceLandmarks = nullptr,
  vtkPointSet* landmarks = nullptr)
{
  ParameterizeOptions options;
  options.targetVertices = 2500;
  options.enforceBijectivity = !harmonic;
  options.frame = frame;
  for (int k = 0; k < 3; ++k)
    options.frameRotation[k] = rotation[k];
  options.alignTo = alignTo;
  options.align = align;
  options.referenceLandmarks = referenceLandmarks;
  options.landmarks = landmarks;
  ParameterizeResult result;
  std::string error;
  EXPECT_TRUE(parameterize(shape.surface, shape.tets, options, result, error)) << error;
  for (const auto& warning : result.warnings)
    std::cout << "parameterize warning: " << warning << "\n";
  return result.volume;
}

vtkSmartPointer<vtkPolyData> ball(double radius, const Eigen::Vector3d& c)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetCenter(c.data());
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(10);
  sphere->Update();
  return sphere->GetOutput();
}

vtkSmartPointer<vtkPolyData> transfer(vtkUnstructuredGrid* source, vtkUnstructuredGrid* target,
  vtkPolyData* structure, MessageCollector* messages = nullptr)
{
  vtkNew<vtkHTStructureTransfer> filter;
  if (messages)
    messages->watch(filter);
  filter->SetInputData(0, source);
  filter->SetInputData(1, target);
  filter->SetInputData(2, structure);
  filter->Update();
  return vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0));
}

double field(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a ? a->GetComponent(0, 0) : std::nan("");
}

double diagonal(vtkDataSet* data)
{
  return data->GetLength();
}

// Largest distance between f(structure) and the transferred structure (same point order).
double deviation(vtkPolyData* structure, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& f,
  vtkPolyData* moved, const char* array = nullptr)
{
  vtkDataArray* values = array ? moved->GetPointData()->GetArray(array) : nullptr;
  double worst = 0;
  for (vtkIdType i = 0; i < structure->GetNumberOfPoints(); ++i)
  {
    Eigen::Vector3d x, y;
    structure->GetPoint(i, x.data());
    if (values)
      values->GetTuple(i, y.data());
    else
      moved->GetPoint(i, y.data());
    worst = std::max(worst, (f(x) - y).norm());
  }
  return worst;
}

std::function<Eigen::Vector3d(const Eigen::Vector3d&)> asFunction(const Eigen::Matrix4d& m)
{
  return [m](const Eigen::Vector3d& x) { return Eigen::Vector3d((m * x.homogeneous()).head<3>()); };
}
}

// The harmonic map folds (74 inverted tets on this mesh), and a point in a fold comes back
// from f^-1(f(x)) elsewhere even from the shape to itself: the exact reference for a copy
// with that map is the similarity applied to the source's transfer onto itself. With the
// optimized map (one to one) it is the similarity of the structure.
TEST(Correspondence, SimilarityCopyOfTheOwnTetMeshIsExactWithMomentsAndIcp)
{
  Shape source{ nullptr, tetrahedralized(lopsidedBlob(), 2500) };
  const Eigen::Matrix4d similarity = similarityCopy();
  Shape target{ nullptr, transformed(source.tets.Get(), similarity) };
  vtkSmartPointer<vtkUnstructuredGrid> sourceMap = parameterized(source, true);
  ASSERT_NE(sourceMap, nullptr);
  vtkSmartPointer<vtkPolyData> structure = ball(0.35, { 0.3, 0.1, -0.05 });
  vtkSmartPointer<vtkPolyData> itself = transfer(sourceMap, sourceMap, structure);
  const double size = diagonal(target.tets);
  for (int align : { int(vtkHTAlign::Moments), int(vtkHTAlign::Icp) })
  {
    vtkSmartPointer<vtkUnstructuredGrid> targetMap = parameterized(target, true, sourceMap, align);
    ASSERT_NE(targetMap, nullptr);
    MessageCollector messages;
    vtkSmartPointer<vtkPolyData> moved = transfer(sourceMap, targetMap, structure, &messages);
    const double direct = deviation(itself, asFunction(similarity), moved, "DirectTransfer");
    const double arap = deviation(itself, asFunction(similarity), moved);
    std::cout << vtkHTAlign::MethodName(align) << ": frame angle " << field(moved, "FrameAngle")
              << " deg, off the similarity of the transfer onto itself by " << direct / size
              << " (direct), " << arap / size << " (ARAP); off the similarity of the structure by "
              << deviation(structure, asFunction(similarity), moved) / size << " of the diagonal\n";
    EXPECT_LT(field(moved, "FrameAngle"), 1e-6);
    EXPECT_EQ(field(moved, "FramesCompared"), 1.0);
    EXPECT_FALSE(messages.warned("disagree")) << vtkHTAlign::MethodName(align);
    EXPECT_LT(direct, 1e-6 * size) << vtkHTAlign::MethodName(align);
    // ARAP starts from the direct transfer, whose rotations are the similarity's: it
    // keeps the similarity as the direct transfer does.
    EXPECT_LT(arap, 1e-6 * size) << vtkHTAlign::MethodName(align);
    EXPECT_EQ(field(moved, "OutsideSource"), 0);
  }
  // Without the alignment the check compares the frames as posed: 40 degrees apart.
  vtkSmartPointer<vtkUnstructuredGrid> unaligned = parameterized(target, true);
  MessageCollector messages;
  vtkSmartPointer<vtkPolyData> moved = transfer(sourceMap, unaligned, structure, &messages);
  std::cout << "none: frame angle " << field(moved, "FrameAngle") << " deg, off by "
            << deviation(itself, asFunction(similarity), moved, "DirectTransfer") / size
            << " of the diagonal (the principal axes followed the turn)\n";
  EXPECT_NEAR(field(moved, "FrameAngle"), 40.0, 1e-6);
  EXPECT_TRUE(messages.warned("disagree by 40 degrees"));
}

// The default map (optimized, one to one) on a coarser lopsided ellipsoid, so that its
// three optimizations stay within seconds: the copy of the own tet mesh aligned by the
// moments is exact, the copy meshed from its surface aligned by ICP (the CLI's default)
// close.
TEST(Correspondence, SimilarityCopyWithTheDefaultMap)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(28);
  sphere->SetPhiResolution(14);
  sphere->SetRadius(1.0);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> surface = deformed(sphere->GetOutput(), [](const Eigen::Vector3d& x) {
    const Eigen::Vector3d e(1.5 * x[0], 1.0 * x[1], 0.8 * x[2]);
    return Eigen::Vector3d(e[0] + 0.2 * e[1] * e[1], e[1], e[2] + 0.15 * e[0] * e[0]);
  });
  const Eigen::Matrix4d similarity = similarityCopy();
  Shape source{ nullptr, tetrahedralized(surface, 1500) };
  vtkSmartPointer<vtkUnstructuredGrid> sourceMap = parameterized(source, false);
  ASSERT_NE(sourceMap, nullptr);
  vtkSmartPointer<vtkPolyData> structure = ball(0.35, { 0.3, 0.1, -0.05 });
  const double size = diagonal(sourceMap) * 1.3;

  Shape ownCopy{ nullptr, transformed(source.tets.Get(), similarity) };
  vtkSmartPointer<vtkUnstructuredGrid> ownMap = parameterized(ownCopy, false, sourceMap, vtkHTAlign::Moments);
  ASSERT_NE(ownMap, nullptr);
  vtkSmartPointer<vtkPolyData> moved = transfer(sourceMap, ownMap, structure);
  const double own = deviation(structure, asFunction(similarity), moved, "DirectTransfer");
  std::cout << "optimized map, own tet mesh, moments: inverted " << field(sourceMap, "InvertedTetrahedra")
            << " / " << field(ownMap, "InvertedTetrahedra") << ", off by " << own / size << " of the diagonal\n";
  EXPECT_EQ(field(sourceMap, "InvertedTetrahedra"), 0);
  EXPECT_LT(own, 1e-6 * size);

  Shape meshedCopy{ transformed(surface.Get(), similarity), nullptr };
  vtkSmartPointer<vtkUnstructuredGrid> meshedMap = parameterized(meshedCopy, false, sourceMap, vtkHTAlign::Icp);
  ASSERT_NE(meshedMap, nullptr);
  moved = transfer(sourceMap, meshedMap, structure);
  const double meshed = deviation(structure, asFunction(similarity), moved);
  std::cout << "optimized map, meshed apart, icp: frame angle " << field(moved, "FrameAngle")
            << " deg, off by " << meshed / size << " of the diagonal\n";
  EXPECT_LT(field(moved, "FrameAngle"), 1e-3);
  EXPECT_LT(meshed, 1e-2 * size);
}

TEST(Correspondence, SimilarityCopyMeshedFromItsSurfaceIsCloseWithMoments)
{
  vtkSmartPointer<vtkPolyData> blob = lopsidedBlob();
  const Eigen::Matrix4d similarity = similarityCopy();
  Shape source{ blob, nullptr }, target{ transformed(blob.Get(), similarity), nullptr };
  vtkSmartPointer<vtkUnstructuredGrid> sourceMap = parameterized(source, true);
  vtkSmartPointer<vtkUnstructuredGrid> targetMap = parameterized(target, true, sourceMap, vtkHTAlign::Moments);
  ASSERT_NE(targetMap, nullptr);
  vtkSmartPointer<vtkPolyData> structure = ball(0.35, { 0.3, 0.1, -0.05 });
  vtkSmartPointer<vtkPolyData> moved = transfer(sourceMap, targetMap, structure);
  const double size = diagonal(targetMap);
  const double off = deviation(structure, asFunction(similarity), moved);
  std::cout << "meshed apart, harmonic map, moments: off by " << off / size << " of the diagonal\n";
  EXPECT_LT(off, 1e-2 * size);
}

TEST(Correspondence, TaperAndBendAreFollowed)
{
  // The lopsided blob (about 3.3 x 2 x 1.6, long along x) tapered (the section shrinks
  // from 115% at x = -1.5 to 85% at x = 1.5) and bent (the axis follows a parabola in z):
  // a smooth deformation D of space. The target is D of the source surface, meshed on its
  // own and aligned by ICP (the CLI's default); the structure should land at about D of
  // itself.
  vtkSmartPointer<vtkPolyData> blob = lopsidedBlob();
  const auto taperBend = [](const Eigen::Vector3d& x) {
    const double s = 1.0 - 0.1 * x[0];
    return Eigen::Vector3d(x[0], s * x[1], s * x[2] + 0.08 * x[0] * x[0]);
  };
  Shape source{ blob, nullptr }, target{ deformed(blob, taperBend), nullptr };
  vtkSmartPointer<vtkUnstructuredGrid> sourceMap = parameterized(source, true);
  vtkSmartPointer<vtkPolyData> structure = ball(0.3, { 0.4, 0.1, 0.0 });
  vtkSmartPointer<vtkUnstructuredGrid> targetMap = parameterized(target, true, sourceMap, vtkHTAlign::Icp);
  ASSERT_NE(targetMap, nullptr);
  MessageCollector messages;
  vtkSmartPointer<vtkPolyData> moved = transfer(sourceMap, targetMap, structure, &messages);
  const double size = diagonal(targetMap);
  const double off = deviation(structure, taperBend, moved, "DirectTransfer");
  std::cout << "taper and bend: alignment turn " << alignmentTurn(targetMap) << " deg, off by "
            << off / size << " of the diagonal\n";
  // D is no similarity: the best fit turns the target by 11 degrees (the bend and the
  // taper of a lopsided shape tilt it), and the frame follows that fit. Measured: 2.7% of
  // the diagonal (3.2% with --align none, 3.3% with moments).
  EXPECT_LT(alignmentTurn(targetMap), 20.0);
  EXPECT_LT(field(moved, "FrameAngle"), 1e-6);
  EXPECT_LT(off, 0.04 * size);
}

TEST(Correspondence, LandmarksOnAQuarterTurnTurnTheStructure)
{
  Shape source{ nullptr, tetrahedralized(lopsidedBlob(), 2500) };
  Eigen::Matrix4d quarter = Eigen::Matrix4d::Identity();
  quarter.topLeftCorner<3, 3>() = Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  quarter.topRightCorner<3, 1>() = Eigen::Vector3d(3.0, 0.0, 0.5);
  Shape target{ nullptr, transformed(source.tets.Get(), quarter) };
  // Six landmarks on the source's surface and the same points on the target.
  vtkNew<vtkPoints> sourcePoints, targetPoints;
  for (vtkIdType id : { 0, 200, 400, 800, 1200, 2000 })
  {
    Eigen::Vector3d x;
    source.tets->GetPoint(id, x.data());
    sourcePoints->InsertNextPoint(x.data());
    targetPoints->InsertNextPoint(asFunction(quarter)(x).data());
  }
  vtkNew<vtkPolyData> sourceLandmarks, targetLandmarks;
  sourceLandmarks->SetPoints(sourcePoints);
  targetLandmarks->SetPoints(targetPoints);
  vtkSmartPointer<vtkUnstructuredGrid> sourceMap = parameterized(source, true);
  vtkSmartPointer<vtkUnstructuredGrid> targetMap = parameterized(
    target, true, sourceMap, vtkHTAlign::Landmarks, 0, Eigen::Vector3d::Zero(), sourceLandmarks, targetLandmarks);
  ASSERT_NE(targetMap, nullptr);
  vtkSmartPointer<vtkPolyData> structure = ball(0.35, { 0.3, 0.1, -0.05 });
  vtkSmartPointer<vtkPolyData> itself = transfer(sourceMap, sourceMap, structure);
  vtkSmartPointer<vtkPolyData> moved = transfer(sourceMap, targetMap, structure);
  const double size = diagonal(targetMap);
  const double off = deviation(itself, asFunction(quarter), moved, "DirectTransfer");
  const double arap = deviation(itself, asFunction(quarter), moved);
  std::cout << "landmarks, quarter turn: off by " << off / size << " (direct), " << arap / size
            << " (ARAP) of the diagonal\n";
  EXPECT_LT(field(moved, "FrameAngle"), 1e-6);
  EXPECT_LT(off, 1e-6 * size);
  EXPECT_LT(arap, 1e-6 * size);
  // Each shape on its own principal frame, matched to the world axes (--align none): the
  // two frames agree in the world, so the target's layout ignores the quarter turn and
  // the structure is not turned with it.
  vtkSmartPointer<vtkUnstructuredGrid> unaligned = parameterized(target, true);
  moved = transfer(sourceMap, unaligned, structure);
  std::cout << "none, quarter turn: frame angle " << field(moved, "FrameAngle") << " deg, off by "
            << deviation(structure, asFunction(quarter), moved) / size << "\n";
  EXPECT_GT(deviation(structure, asFunction(quarter), moved), 1e-2 * size);
}

TEST(Correspondence, DisagreeingFramesAreReportedByEveryTwoMapFilter)
{
  vtkSmartPointer<vtkPolyData> blob = readSurface("blob.vtp");
  Shape shape{ blob, nullptr };
  vtkSmartPointer<vtkUnstructuredGrid> world = parameterized(shape, true, nullptr, 0, 1);
  vtkSmartPointer<vtkUnstructuredGrid> turned =
    parameterized(shape, true, nullptr, 0, 2, Eigen::Vector3d(0, 0, 30));
  ASSERT_NE(turned, nullptr);
  MessageCollector messages;
  vtkSmartPointer<vtkPolyData> moved = transfer(world, turned, ball(0.3, { 0, 0, 0 }), &messages);
  EXPECT_NEAR(field(moved, "FrameAngle"), 30.0, 1e-6);
  EXPECT_TRUE(messages.warned("disagree by 30 degrees")) << (messages.warnings.empty() ? "" : messages.warnings[0]);
  vtkDataArray* targetFrame = moved->GetFieldData()->GetArray("TargetFrame");
  ASSERT_NE(targetFrame, nullptr);
  EXPECT_EQ(targetFrame->GetNumberOfComponents(), 9);
  EXPECT_NEAR(targetFrame->GetComponent(0, 0), std::cos(30.0 * EIGEN_PI / 180.0), 1e-9);

  MessageCollector morphMessages;
  vtkNew<vtkHTMorph> morph;
  morphMessages.watch(morph);
  morph->SetInputDataObject(0, world);
  morph->SetInputDataObject(1, turned);
  morph->UpdateTimeStep(0.5);
  EXPECT_TRUE(morphMessages.warned("disagree by 30 degrees"));

  MessageCollector fieldMessages;
  vtkNew<vtkHTFieldTransfer> fields;
  fieldMessages.watch(fields);
  fields->SetInputData(0, world);
  fields->SetInputData(1, turned);
  fields->Update();
  EXPECT_TRUE(fieldMessages.warned("disagree by 30 degrees"));
  EXPECT_NEAR(field(fields->GetOutput(), "FrameAngle"), 30.0, 1e-6);
  EXPECT_FALSE(turned->GetFieldData()->GetArray("FrameAngle")) << "the input's field data was changed";

  // The same frame on both: no warning, angle 0.
  MessageCollector quiet;
  moved = transfer(world, world, ball(0.3, { 0, 0, 0 }), &quiet);
  EXPECT_NEAR(field(moved, "FrameAngle"), 0.0, 1e-9);
  EXPECT_FALSE(quiet.warned("disagree"));
}

TEST(Correspondence, BadAlignmentInputsAreErrors)
{
  vtkSmartPointer<vtkUnstructuredGrid> tets = tetrahedralized(readSurface("sphere.vtp"), 600);
  // Frame = Aligned on a mesh that was never aligned.
  {
    MessageCollector messages;
    vtkNew<vtkHTBoundaryPartition> partition;
    messages.watch(partition);
    partition->SetInputData(0, tets);
    partition->SetFrame(vtkHTBoundaryPartition::Aligned);
    partition->Update();
    ASSERT_FALSE(messages.errors.empty());
    EXPECT_NE(messages.errors[0].find("AlignedFrame"), std::string::npos) << messages.errors[0];
  }
  // Landmarks: missing, and mismatched counts.
  vtkNew<vtkPoints> three, four;
  for (int k = 0; k < 4; ++k)
  {
    const double x[3] = { double(k == 1), double(k == 2), double(k == 3) };
    four->InsertNextPoint(x);
    if (k < 3)
      three->InsertNextPoint(x);
  }
  vtkNew<vtkPolyData> a, b;
  a->SetPoints(three);
  b->SetPoints(four);
  for (bool given : { false, true })
  {
    MessageCollector messages;
    vtkNew<vtkHTAlign> align;
    messages.watch(align);
    align->SetInputData(0, tets);
    align->SetInputData(1, tets);
    if (given)
    {
      align->SetInputData(2, a);
      align->SetInputData(3, b);
    }
    align->SetMethod(vtkHTAlign::Landmarks);
    align->Update();
    ASSERT_FALSE(messages.errors.empty());
    EXPECT_NE(messages.errors[0].find(given ? "source's landmarks are 3 points, the target's 4"
                                            : "needs the source's landmarks"),
      std::string::npos)
      << messages.errors[0];
  }
}

TEST(Correspondence, MirrorSymmetricShapesWarnThatTheMomentsLeaveTheTurnOpen)
{
  // A box is symmetric across its three mid-planes: the third moments are zero and the
  // four rotations that fit the moments all fit the surface; the filter keeps one and
  // says the choice was not the moments'.
  Eigen::Matrix4d squash = Eigen::Matrix4d::Identity(); // three different sides
  squash.topLeftCorner<3, 3>() = Eigen::Vector3d(1.0, 0.7, 1.2).asDiagonal();
  vtkSmartPointer<vtkUnstructuredGrid> box = tetrahedralized(readSurface("long-box.vtp"), 600);
  vtkSmartPointer<vtkUnstructuredGrid> tets = transformed(box.Get(), squash);
  vtkSmartPointer<vtkUnstructuredGrid> turned = transformed(tets.Get(), similarityCopy());
  MessageCollector messages;
  vtkNew<vtkHTAlign> align;
  messages.watch(align);
  align->SetInputData(0, turned);
  align->SetInputData(1, tets);
  align->SetMethod(vtkHTAlign::Moments);
  align->Update();
  EXPECT_TRUE(messages.errors.empty());
  EXPECT_TRUE(messages.warned("mirror-symmetric"));
  // The fit is still exact (any of the box's symmetries is), the scale the copy's.
  EXPECT_LT(field(align->GetOutputDataObject(0), "AlignmentRms"), 1e-6);
  EXPECT_NEAR(field(align->GetOutputDataObject(0), "AlignmentScale"), 1.0 / 1.3, 1e-9);
}

// The similarity copy of every shared mesh: its own tet mesh turned, scaled and moved,
// aligned by the moments (harmonic map: the test is about the frame). The structure is a
// cloud of tet centroids, so that it lies inside whatever the shape; the reference is the
// similarity of its transfer onto the source itself.
class SharedMeshCopy : public ::testing::TestWithParam<const char*>
{
};

TEST_P(SharedMeshCopy, MomentsAlignmentGivesTheSimilarityOfTheTransfer)
{
  const std::string path = std::string(HT_SHARED_DATA_DIR) + "/" + GetParam() + ".obj";
  std::string error;
  vtkSmartPointer<vtkDataObject> data = readMesh(path, error);
  if (!data)
    GTEST_SKIP() << "the shared data folder is absent (" << path << ")";
  vtkNew<vtkCleanPolyData> clean; // the OBJ reader splits vertices at texture seams
  clean->SetInputData(asSurface(data));
  clean->Update();
  Shape source{ nullptr, tetrahedralized(clean->GetOutput(), 0) };
  ASSERT_GT(source.tets->GetNumberOfCells(), 0);
  const Eigen::Matrix4d similarity = similarityCopy();
  Shape target{ nullptr, transformed(source.tets.Get(), similarity) };
  vtkSmartPointer<vtkUnstructuredGrid> sourceMap = parameterized(source, true);
  vtkSmartPointer<vtkUnstructuredGrid> targetMap =
    parameterized(target, true, sourceMap, vtkHTAlign::Moments);
  ASSERT_NE(sourceMap, nullptr);
  ASSERT_NE(targetMap, nullptr);
  // Where the harmonic map folds, f^-1 is many-valued: a point there may come back from
  // either sheet, and 1e-11 of difference in (u, v, w) decides which (bunny: one point of
  // 400, 331 inverted tets). So the cloud keeps two rings of vertices away from them.
  const vtkIdType tets = sourceMap->GetNumberOfCells();
  vtkDataArray* uvw = sourceMap->GetPointData()->GetArray("UVW");
  std::vector<char> nearFold(size_t(sourceMap->GetNumberOfPoints()), 0);
  std::vector<vtkIdType> corners(size_t(4 * tets));
  for (vtkIdType c = 0; c < tets; ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    sourceMap->GetCellPoints(c, n, ids);
    Eigen::Vector3d p[4];
    for (int k = 0; k < 4; ++k)
    {
      corners[size_t(4 * c + k)] = ids[k];
      uvw->GetTuple(ids[k], p[k].data());
    }
    if ((p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0])) <= 0)
      for (int k = 0; k < 4; ++k)
        nearFold[size_t(ids[k])] = 1;
  }
  for (int ring = 0; ring < 2; ++ring)
  {
    std::vector<char> grown = nearFold;
    for (vtkIdType c = 0; c < tets; ++c)
    {
      bool touches = false;
      for (int k = 0; k < 4; ++k)
        touches = touches || nearFold[size_t(corners[size_t(4 * c + k)])];
      if (touches)
        for (int k = 0; k < 4; ++k)
          grown[size_t(corners[size_t(4 * c + k)])] = 1;
    }
    nearFold = grown;
  }
  vtkNew<vtkPoints> centroids;
  int skipped = 0;
  const vtkIdType stride = std::max<vtkIdType>(1, tets / 400);
  for (vtkIdType c = 0; c < tets; c += stride)
  {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    bool fold = false;
    for (int k = 0; k < 4; ++k)
    {
      Eigen::Vector3d x;
      sourceMap->GetPoint(corners[size_t(4 * c + k)], x.data());
      centroid += x / 4.0;
      fold = fold || nearFold[size_t(corners[size_t(4 * c + k)])];
    }
    if (fold)
      ++skipped;
    else
      centroids->InsertNextPoint(centroid.data());
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(centroids);
  const auto carry = [&](vtkUnstructuredGrid* to) {
    vtkNew<vtkHTStructureTransfer> filter;
    filter->SetInputData(0, sourceMap);
    filter->SetInputData(1, to);
    filter->SetInputData(2, cloud);
    filter->SetArapIterations(0);
    filter->Update();
    return vtkSmartPointer<vtkPolyData>(vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0)));
  };
  vtkSmartPointer<vtkPolyData> itself = carry(sourceMap);
  vtkSmartPointer<vtkPolyData> moved = carry(targetMap);
  const double size = diagonal(targetMap);
  const double off = deviation(itself, asFunction(similarity), moved);
  std::cout << GetParam() << ": " << sourceMap->GetNumberOfPoints() << " vertices, "
            << centroids->GetNumberOfPoints() << " structure points (" << skipped
            << " near a fold left out), frame angle " << field(moved, "FrameAngle")
            << " deg, off by " << off / size << " of the diagonal\n";
  EXPECT_GT(centroids->GetNumberOfPoints(), 100);
  EXPECT_LT(field(moved, "FrameAngle"), 1e-6);
  EXPECT_LT(off, 1e-6 * size);
}

INSTANTIATE_TEST_SUITE_P(Correspondence, SharedMeshCopy,
  ::testing::Values("bunny", "fandisk", "mannequin", "max-planck", "spot"));
// armadillo (95k vertices) takes 30 s: run it with --gtest_also_run_disabled_tests
// (measured: 1.6e-7 of the diagonal, 333 points, docs/decisions.md).
INSTANTIATE_TEST_SUITE_P(DISABLED_Armadillo, SharedMeshCopy, ::testing::Values("armadillo"));
