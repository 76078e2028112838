/**
 * @class vtkHTBoundaryPartition
 * @brief Splits the boundary of a tet mesh into the six cuboid patches.
 *
 * Input 0: the tet mesh (vtkUnstructuredGrid of tetrahedra, e.g. from vtkHTTetrahedralize).
 * Input 1 (optional): a labelled surface, usually the surface the tet mesh was made from:
 *   a vtkPolyData with an integer cell array of labels (0..5 = front, back, left, right,
 *   top, bottom). Each boundary triangle takes the value of the input triangle it
 *   coincides with (through "SurfacePointId"), or of the nearest input cell when the
 *   surface was refined. Which array is read depends on Method:
 *   - UserLabels: PatchArrayName (default "PatchId"), a complete labelling, taken as is;
 *   - DominantNormal: LockedArrayName (default "LockedPatchId"), -1 = free, 0..5 = the
 *     label the triangle must keep (PartitionOptions::lockedLabels); without that array
 *     nothing is locked (a warning says so).
 * Output 0: the tet mesh with the point array "PatchMask" (bit p set when the vertex
 *   lies on patch p) and field data describing the layout: PartitionFidelity (area-
 *   weighted mean of 1 - n . d), PartitionEnergy, PartitionMethod, PartitionFrame (9
 *   values, rows u, v, w), LockedTriangles, LayoutValid, LayoutRule_<rule> (1 per rule of
 *   the cube-layout check that holds), LayoutCorners, LayoutBorderEdges,
 *   PatchTriangles_<patch>, PatchArea_<patch>, PartitionNecksFound, PartitionNecksLeft,
 *   PartitionNeckTrianglesMoved (the necks widened, PartitionNecks.h; user labels are only
 *   counted), PartitionLabellingSeconds,
 *   FlatSplitSeconds. Output 1 carries the same field data. With Frame = Search also
 *   FrameSearchTurns (3 values per candidate, degrees about the principal axes),
 *   FrameSearchInverted and FrameSearchRepaired (inverted tets plus outside vertices of
 *   each candidate's map before and after repair, -1 when not computed), FrameSearchChoice
 *   (the index chosen) and FrameSearchSeconds (ht::searchFrame, FrameSearch.h).
 * Output 1: the boundary surface (vtkPolyData) with the cell array "PatchId".
 *
 * Frame = Aligned takes the frame from input 0's field data AlignedFrame (9 values, rows
 * u, v, w), written by vtkHTAlign: the source's frame carried over by the alignment, so
 * that a transfer's two layouts correspond; an input without it is an error.
 *
 * The layout is checked (six disks, cube adjacency, opposite patches never touching,
 * 8 corners); an invalid layout is an error naming the failed rule.
 */
#ifndef vtkHTBoundaryPartition_h
#define vtkHTBoundaryPartition_h

#include "HarmonicTransferFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class HARMONICTRANSFERFILTERS_EXPORT vtkHTBoundaryPartition : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkHTBoundaryPartition* New();
  vtkTypeMacro(vtkHTBoundaryPartition, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    DominantNormal = 0, ///< label by normal direction, then clean up (default)
    UserLabels = 1      ///< take the labels of input 1 unchanged
  };
  enum Frames
  {
    PrincipalAxes = 0, ///< principal axes of the surface, matched to x, y, z (default)
    WorldAxes = 1,     ///< u = x, v = y, w = z
    Rotation = 2,      ///< the world axes turned by FrameRotation
    Search = 3,        ///< the principal axes and 11 turns of them: the one whose map folds least
    Aligned = 4        ///< the input's field data AlignedFrame (vtkHTAlign): the source's frame carried over
  };

  ///@{
  vtkSetClampMacro(Method, int, DominantNormal, UserLabels);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  vtkSetClampMacro(Frame, int, PrincipalAxes, Aligned);
  vtkGetMacro(Frame, int);
  ///@}

  ///@{
  /// The rotation of the frame when Frame is Rotation: angles in degrees about x, y, z,
  /// the same convention as the Rotate of ParaView's Transform filter (Rz Rx Ry). The
  /// frame is the world axes turned by it (u = R x, v = R y, w = R z), so a shape
  /// rotated by Transform with Rotate = (a, b, c) and partitioned with FrameRotation =
  /// (a, b, c) gets the labels the unrotated shape gets with WorldAxes. Default (0, 0, 0).
  vtkSetVector3Macro(FrameRotation, double);
  vtkGetVector3Macro(FrameRotation, double);
  ///@}

  ///@{
  /// Name of the cell array holding user labels on input 1 (default "PatchId").
  vtkSetStringMacro(PatchArrayName);
  vtkGetStringMacro(PatchArrayName);
  ///@}

  ///@{
  /// Name of the cell array of locked labels on input 1, read when Method is
  /// DominantNormal (default "LockedPatchId"; -1 free, 0..5 locked).
  vtkSetStringMacro(LockedArrayName);
  vtkGetStringMacro(LockedArrayName);
  ///@}

  ///@{
  /// Split the tetrahedra that are flat by construction (all four vertices on one patch,
  /// or three on one patch border, and the edges and faces that force a fold) before the
  /// solve, so that no element maps to zero volume whatever the solver does (default on).
  vtkSetMacro(SplitFlatElements, bool);
  vtkGetMacro(SplitFlatElements, bool);
  vtkBooleanMacro(SplitFlatElements, bool);
  ///@}

  /// Convenience for input 1.
  void SetLabelledSurfaceConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(1, output);
  }

protected:
  vtkHTBoundaryPartition();
  ~vtkHTBoundaryPartition() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = DominantNormal;
  int Frame = PrincipalAxes;
  double FrameRotation[3] = { 0, 0, 0 };
  char* PatchArrayName = nullptr;
  char* LockedArrayName = nullptr;
  bool SplitFlatElements = true;

private:
  vtkHTBoundaryPartition(const vtkHTBoundaryPartition&) = delete;
  void operator=(const vtkHTBoundaryPartition&) = delete;
};

#endif
