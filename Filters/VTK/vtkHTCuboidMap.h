/**
 * @class vtkHTCuboidMap
 * @brief Scales the harmonic 1-forms for orthogonality and integrates them into the
 * cuboid map psi = (c0 u, c1 v, c2 w).
 *
 * Input: the output of vtkHTHarmonicForms.
 * Output 0: the tet mesh with point arrays "u", "v", "w" (0 on back/right/bottom, 1 on
 *   front/left/top; never clamped: the discrete maximum principle can fail, and the
 *   range is reported), "UVW" (3 components) and "ParameterCoordinates" (c0 u, c1 v,
 *   c2 w); cell arrays "JacobianDeterminant" and "Orientation" (+1 kept, 0 flat, -1
 *   inverted); field data: "Scales", "InvertedTetrahedra", "FlatTetrahedra",
 *   "FlatByConstruction", "MinJacobian", "MeanMIPS", "MaxMIPS", "Range_u/v/w", ...
 * Output 1: the same mesh in parameter space (points = ParameterCoordinates).
 * With Enforce Bijectivity, the outputs' cells can differ from the input's: where no
 * positions untangle a tet the repair flips tets and then refines the mesh around the
 * tets that stay inverted (Bijectivity.h). A refined output has the input's points first,
 * unchanged, and new points at edge midpoints (or face or tet centroids) after them; every
 * numeric point array of the input is carried, interpolated linearly at the new points
 * (floating-point arrays: the average of the parents' values; integer arrays: the parents'
 * common value, else -1, so SurfacePointId is -1 there; PatchMask: the new point's own
 * mask). The input's cell arrays are dropped then (the form gradients FormU, FormV, FormW
 * are recomputed). Field data: "RepairRefinedVertices", "RepairRefineRounds",
 * "RepairRefineRoundsTried", "RepairRefinedTets", "NonPositiveBeforeRefinement", "RepairRefineSeconds".
 * Before any refinement, where tets stay non-positive after the flips, the regions around
 * them are optimized alone, the rest of the map held: "RepairLocalRounds" (kept),
 * "RepairLocalRoundsTried", "RepairLocalTets" (tets of the regions kept), "RepairLocalSeconds".
 * Where tets are pressed nearly flat (volume ratio below 1e-3) when the barrier phase starts,
 * the region around them is optimized alone first: "RepairPressedTets", "RepairPressedRegionTets",
 * "RepairPressedIterations" (its Newton steps, counted in RepairIterations too), "RepairPressedSeconds".
 * Where the untangling stalls with tets left, the flips are tried on a copy after each
 * such step, and end the untangling when they clear every tet left: "RepairFlipChecks"
 * (tries), "RepairFlipCheckStops" (untanglings so ended).
 */
#ifndef vtkHTCuboidMap_h
#define vtkHTCuboidMap_h

#include "HarmonicTransferFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class HARMONICTRANSFERFILTERS_EXPORT vtkHTCuboidMap : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkHTCuboidMap* New();
  vtkTypeMacro(vtkHTCuboidMap, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Base vertex of the breadth-first integration, on the front patch; -1 (default) picks
  /// the first front vertex.
  vtkSetClampMacro(BaseVertex, vtkIdType, -1, VTK_ID_MAX);
  vtkGetMacro(BaseVertex, vtkIdType);
  ///@}

  ///@{
  /// Optimize the harmonic map into a one-to-one map with bounded distortion (default on;
  /// Bijectivity.h): the boundary made one to one onto the cuboid's surface, then the whole
  /// map optimized by a foldover-free energy, boundary vertices sliding in their faces.
  /// Field data also holds the counts and distortion of the harmonic map before it.
  vtkSetMacro(EnforceBijectivity, bool);
  vtkGetMacro(EnforceBijectivity, bool);
  vtkBooleanMacro(EnforceBijectivity, bool);
  ///@}

  ///@{
  /// Optimize even when the estimated peak memory of the optimization exceeds the memory
  /// available (default off: such a mesh is an error naming both figures, before the
  /// optimization starts; MemoryEstimate.h).
  vtkSetMacro(IgnoreMemoryEstimate, bool);
  vtkGetMacro(IgnoreMemoryEstimate, bool);
  vtkBooleanMacro(IgnoreMemoryEstimate, bool);
  ///@}

  ///@{
  /// Seconds the optimization may take (default 0: no limit). Past it no Newton step
  /// starts: the map is kept as far as it got (field data "OptimizationTimedOut" = 1, and
  /// a warning), its figures and "Bijective" measured on it as always.
  vtkSetClampMacro(OptimizationTimeLimit, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(OptimizationTimeLimit, double);
  ///@}

  /// How the optimization's Newton systems are solved: conjugate gradients preconditioned
  /// by a factorization (Direct, CHOLMOD) or by an AMG hierarchy of the unknowns'
  /// coordinates (Amg, hypre; memory linear in the mesh, what sizes of 300k vertices and
  /// more need). Automatic (the default): Amg where a factorization would cost more than
  /// 2e11 flops (about 125k vertices) when hypre is built in, else Direct.
  enum NewtonSolvers
  {
    AutomaticSolver = 0,
    DirectSolver = 1,
    AmgSolver = 2
  };
  ///@{
  vtkSetClampMacro(NewtonSolver, int, AutomaticSolver, AmgSolver);
  vtkGetMacro(NewtonSolver, int);
  ///@}

protected:
  vtkHTCuboidMap();
  ~vtkHTCuboidMap() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType BaseVertex = -1;
  bool EnforceBijectivity = true;
  bool IgnoreMemoryEstimate = false;
  double OptimizationTimeLimit = 0.0;
  int NewtonSolver = AutomaticSolver;

private:
  vtkHTCuboidMap(const vtkHTCuboidMap&) = delete;
  void operator=(const vtkHTCuboidMap&) = delete;
};

#endif
