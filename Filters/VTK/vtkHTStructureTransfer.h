/**
 * @class vtkHTStructureTransfer
 * @brief Carries an interior structure from one parameterized shape into another.
 *
 * Input 0 (Source): M1, a parameterized tet mesh (output 0 of vtkHTCuboidMap: "UVW").
 * Input 1 (Target): M2, another parameterized tet mesh.
 * Input 2 (Structure): I1, a surface inside M1 (vtkPolyData), or a vtkMultiBlockDataSet
 *   of such surfaces (each block is transferred on its own).
 * Output: I2, same type, connectivity and point order as I1, with point arrays
 *   "DirectTransfer" (x2 = f2^-1(f1(x1))), "Displacement" (I2 - I1), "ArapEnergy" (the
 *   one-ring rigidity energy), "UVW" (the points' parameters) and "TransferStatus"
 *   (0 mapped, 1 outside M1, 2 not in M2's parameter mesh: closest cells used), and field
 *   data with the counts, the ARAP energy per iteration and the timings, and the check
 *   of the two layouts (vtkHTFrameCheck): SourceFrame, TargetFrame (PartitionFrame of each,
 *   rows u, v, w), AlignmentRotation (the target's, from vtkHTAlign, or the identity),
 *   FrameAngle (degrees between the frames after alignment), FrameAlignment,
 *   FramesCompared, FrameWarningDegrees. Frames further apart than
 *   ht::FrameAngleWarningDegrees (5) give a warning: the layouts do not correspond.
 *
 * The direct transfer is refined by as-rigid-as-possible deformation (Sorkine & Alexa):
 * starting from I1, ArapIterations local/global iterations with soft positional
 * constraints to the direct transfer (weight ArapPositionalWeight, relative to the mean
 * cotangent stiffness), the system factored once. The rest shape is I1 scaled by
 * (Vol(M2)/Vol(M1))^(1/3), so that a structure moved into a smaller or larger shape is
 * kept rigid at the right size instead of crumpling or stretching. Structures without triangles (e.g.
 * skeleton lines) get the direct transfer only.
 */
#ifndef vtkHTStructureTransfer_h
#define vtkHTStructureTransfer_h

#include "HarmonicTransferFiltersModule.h"
#include "vtkDataObjectAlgorithm.h"

class vtkPolyData;
class vtkHTCuboidCorrespondence;

class HARMONICTRANSFERFILTERS_EXPORT vtkHTStructureTransfer : public vtkDataObjectAlgorithm
{
public:
  static vtkHTStructureTransfer* New();
  vtkTypeMacro(vtkHTStructureTransfer, vtkDataObjectAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// ARAP iterations after the direct transfer (default 5; 0 keeps the direct transfer).
  vtkSetClampMacro(ArapIterations, int, 0, 1000);
  vtkGetMacro(ArapIterations, int);
  ///@}

  ///@{
  /// Weight of the positional constraints relative to the mean cotangent stiffness
  /// (default 1). Large values follow the direct transfer, small ones keep I1's shape.
  vtkSetClampMacro(ArapPositionalWeight, double, 1e-6, 1e12);
  vtkGetMacro(ArapPositionalWeight, double);
  ///@}

  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetTargetConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetStructureConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }

protected:
  vtkHTStructureTransfer();
  ~vtkHTStructureTransfer() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int ArapIterations = 5;
  double ArapPositionalWeight = 1.0;

private:
  vtkHTStructureTransfer(const vtkHTStructureTransfer&) = delete;
  void operator=(const vtkHTStructureTransfer&) = delete;
  // Progress goes from first to last of the whole run.
  bool TransferSurface(vtkPolyData* input, vtkPolyData* output, const vtkHTCuboidCorrespondence& map,
    double first, double last);
};

#endif
