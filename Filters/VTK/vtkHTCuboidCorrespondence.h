// The correspondence psi = f2^-1 o f1 between two parameterized tet meshes through their
// common unit cube: a point x of M1 is located in M1 (barycentric weights), its (u,v,w)
// interpolated from M1's "UVW", located in M2's mesh in parameter space (points = M2's
// "UVW") and M2's positions interpolated there. Private to the module: the structure
// transfer and the morph share it.
#ifndef vtkHTCuboidCorrespondence_h
#define vtkHTCuboidCorrespondence_h

#include "Status.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkDataObject;
class vtkFieldData;
class vtkStaticCellLocator;
class vtkUnstructuredGrid;

class vtkHTCuboidCorrespondence
{
public:
  // Per-point outcome, stored in the "TransferStatus" point array.
  enum Outcome : signed char
  {
    Mapped = 0,
    OutsideSource = 1,          // not inside M1: the closest point of M1 was used
    OutsideTargetParameter = 2  // (u,v,w) not inside M2's parameter mesh: closest cell used
  };

  vtkHTCuboidCorrespondence();
  ~vtkHTCuboidCorrespondence();

  // Both meshes need the point array "UVW" (from vtkHTCuboidMap). Builds the locators.
  ht::Status Build(vtkUnstructuredGrid* source, vtkUnstructuredGrid* target);

  // count points of M1 (xyz, row-major) -> uvw and M2 positions (count by 3 each).
  // counts[0]: points mapped without fallback; counts[1]: outside M1; counts[2]: not in
  // M2's parameter mesh (a point can be both; outcome then says OutsideSource).
  // seconds (optional): time spent locating in M1, and in M2's parameter mesh.
  void MapPoints(const double* points, vtkIdType count, double* uvw, double* mapped,
    signed char* outcome, vtkIdType counts[3], double seconds[2] = nullptr) const;

  // count (u,v,w) triples -> M2 positions. outcome gets Mapped or OutsideTargetParameter.
  void MapParameters(const double* uvw, vtkIdType count, double* mapped, signed char* outcome,
    vtkIdType* outside) const;

  // (Vol(M2) / Vol(M1))^(1/3): the linear scale between the two shapes.
  double LinearScale() const { return this->Scale; }

  // Cell of M2's parameter mesh and barycentric weights for each (u,v,w) triple; points in
  // no cell get the closest cell and a weight set for its closest point. Returns the number
  // of those. cells: count; weights: count by 4.
  // missed (optional, count): 1 for those points.
  vtkIdType LocateParameters(const double* uvw, vtkIdType count, vtkIdType* cells, double* weights,
    signed char* missed = nullptr) const;

  // True when point x lies in a cell of M2 (used to check that a transfer landed inside).
  bool InsideTarget(const double x[3]) const;

private:
  vtkHTCuboidCorrespondence(const vtkHTCuboidCorrespondence&) = delete;
  void operator=(const vtkHTCuboidCorrespondence&) = delete;

  vtkSmartPointer<vtkUnstructuredGrid> Source, Target, TargetParameter;
  vtkSmartPointer<vtkStaticCellLocator> SourceLocator, TargetLocator, TargetParameterLocator;
  std::vector<vtkIdType> SourceNeighbours, TargetNeighbours; // faceNeighbours: 4 per tet
  vtkDataArray* SourceUVW = nullptr;
  double Scale = 1.0;
};

// Whether the two layouts a transfer uses correspond: the angle between the source's
// PartitionFrame and the target's brought into the source's pose by the target's
// AlignmentRotation (vtkHTAlign; the identity when the target was not aligned). Every
// filter that uses two cuboid maps checks it (docs/decisions.md).
struct vtkHTFrameCheck
{
  bool Available = false;  // both meshes carry a PartitionFrame
  double SourceFrame[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }; // rows u, v, w
  double TargetFrame[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double Rotation[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };    // row-major
  double Angle = 0;        // degrees
  std::string Alignment = "none"; // the target's AlignmentMethod
  bool UserLabels = false; // a layout is the user's labels: the frames do not decide it

  void Check(vtkDataObject* source, vtkDataObject* target);
  // A sentence when the frames disagree by more than ht::FrameAngleWarningDegrees (or
  // cannot be compared), "" otherwise.
  std::string Warning() const;
  // SourceFrame, TargetFrame (9 values each), AlignmentRotation, FrameAngle,
  // FrameAlignment, FramesCompared (1 when both frames were there), FrameWarningDegrees.
  void AddFields(vtkFieldData* fields) const;
};

#endif
