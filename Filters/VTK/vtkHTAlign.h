/**
 * @class vtkHTAlign
 * @brief Brings a target shape onto a source shape by a similarity, so that the target's
 * layout can be chosen in the source's frame carried over.
 *
 * Input 0 (Target): the shape whose layout is to be chosen: a tet mesh (vtkUnstructuredGrid
 *   of tetrahedra, e.g. from vtkHTTetrahedralize) or a closed surface (vtkPolyData).
 * Input 1 (Source): the reference shape, usually the source's parameterized mesh (output
 *   of vtkHTBoundaryPartition, vtkHTHarmonicForms or vtkHTCuboidMap), whose field data
 *   PartitionFrame (9 values, rows u, v, w) is the frame to carry over.
 * Input 2 (SourceLandmarks, optional): points on the source (any vtkDataSet; only its
 *   points are read, e.g. points picked in the render view and extracted).
 * Input 3 (TargetLandmarks, optional): the corresponding points on the target, same order.
 * Output 0: the target unchanged (points and arrays), with field data
 *   AlignmentMethod ("none", "moments", "icp", "landmarks"), AlignmentScale,
 *   AlignmentRotation (9 values, row-major), AlignmentTranslation (3): the similarity
 *   x_source = scale R x_target + t; AlignmentRms (root mean square distance of the
 *   target's boundary vertices, so moved, to the source's boundary, relative to the
 *   source's bounding-box diagonal); AlignmentAmbiguity (a sentence, or empty),
 *   AlignmentSeconds and, when
 *   the source has a PartitionFrame, AlignedFrame (9 values): PartitionFrame * R, the
 *   frame vtkHTBoundaryPartition uses with Frame = Aligned.
 * Output 1: the target moved onto the source by the similarity (to look at the fit).
 *
 * Methods (docs/decisions.md, "The transfer's correspondence"):
 * - None: the identity (the target is taken as posed like the source).
 * - Moments: centroids, spreads and principal axes matched, the axes' signs settled by the
 *   third moments (ht::alignByMoments): of the solids when both inputs are tet meshes,
 *   of the boundary surfaces otherwise. When the moments leave signs open (a nearly
 *   mirror-symmetric shape) the rotations that fit them are scored by AlignmentRms and
 *   the best is kept, with a warning.
 * - Icp: VTK's vtkIterativeClosestPointTransform in similarity mode, started from every
 *   rotation the moments allow and from the target's own pose (centroids and spreads
 *   matched); the start that ends with the least AlignmentRms wins.
 * - Landmarks: the least-squares similarity of the landmark pairs (ht::similarityFromLandmarks;
 *   errors for count mismatch, fewer than 3, collinear or non-finite points).
 */
#ifndef vtkHTAlign_h
#define vtkHTAlign_h

#include "HarmonicTransferFiltersModule.h"
#include "vtkPointSetAlgorithm.h"

class HARMONICTRANSFERFILTERS_EXPORT vtkHTAlign : public vtkPointSetAlgorithm
{
public:
  static vtkHTAlign* New();
  vtkTypeMacro(vtkHTAlign, vtkPointSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    None = 0,
    Moments = 1,
    Icp = 2,
    Landmarks = 3
  };

  ///@{
  /// How the target is brought onto the source (default Icp).
  vtkSetClampMacro(Method, int, None, Landmarks);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /// ICP iterations per start (default 100).
  vtkSetClampMacro(IcpIterations, int, 1, 10000);
  vtkGetMacro(IcpIterations, int);
  ///@}

  /// "none", "moments", "icp" or "landmarks" for a method value ("" when out of range).
  static const char* MethodName(int method);

  void SetTargetConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkHTAlign();
  ~vtkHTAlign() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = Icp;
  int IcpIterations = 100;

private:
  vtkHTAlign(const vtkHTAlign&) = delete;
  void operator=(const vtkHTAlign&) = delete;
};

#endif
