/**
 * @class vtkHTTetrahedralize
 * @brief Quality tetrahedral mesh of a closed genus-0 triangle surface (TetGen).
 *
 * Input: vtkPolyData, a closed, manifold, single-component, genus-0 triangle surface
 * (polygons are fan-triangulated; an inward-oriented surface is accepted, TetGen does
 * not depend on orientation).
 * Output: vtkUnstructuredGrid of positively oriented tetrahedra with the point array
 * "SurfacePointId" (the input point each vertex coincides with, -1 for Steiner points)
 * and field data "TetGenSwitches", "VolumeBound", "TetrahedralizeSeconds".
 * Output 1: the boundary triangles of the tet mesh (vtkPolyData on the same points) with
 * the cell array "SurfaceCellId": the input cell each triangle comes from (-1 for
 * triangles of a refined surface, when PreserveSurface is off).
 *
 * The mesh size comes from MaxVolume if set, else from TargetVertices (the volume bound
 * is derived from the shape's volume; the count reached is reported in the field data
 * and a warning when it misses by more than 30%). A size whose estimated peak memory
 * exceeds the memory available is refused before TetGen runs (IgnoreMemoryEstimate).
 */
#ifndef vtkHTTetrahedralize_h
#define vtkHTTetrahedralize_h

#include "HarmonicTransferFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <vector>

namespace ht
{
struct SurfaceCleaning;
struct SurfaceMesh;
struct TetrahedralizeResult;
}
class vtkPolyData;
class vtkUnstructuredGrid;

class HARMONICTRANSFERFILTERS_EXPORT vtkHTTetrahedralize : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkHTTetrahedralize* New();
  vtkTypeMacro(vtkHTTetrahedralize, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Wanted number of vertices; 0 (default) lets the surface and quality bound decide.
  vtkSetClampMacro(TargetVertices, int, 0, VTK_INT_MAX);
  vtkGetMacro(TargetVertices, int);
  ///@}

  ///@{
  /// Maximum tetrahedron volume (TetGen -a); 0 (default) means none. Overrides TargetVertices.
  vtkSetClampMacro(MaxVolume, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaxVolume, double);
  ///@}

  ///@{
  /// Radius-edge ratio bound (TetGen -q), default 1.2; 0 disables quality refinement.
  vtkSetClampMacro(RadiusEdgeRatio, double, 0.0, 10.0);
  vtkGetMacro(RadiusEdgeRatio, double);
  ///@}

  ///@{
  /// Minimum dihedral angle in degrees for the quality bound (TetGen -q/d); 0 (default): TetGen's.
  vtkSetClampMacro(MinDihedralAngle, double, 0.0, 30.0);
  vtkGetMacro(MinDihedralAngle, double);
  ///@}

  ///@{
  /// Keep the input surface unsplit (TetGen -Y), default on.
  vtkSetMacro(PreserveSurface, bool);
  vtkGetMacro(PreserveSurface, bool);
  vtkBooleanMacro(PreserveSurface, bool);
  ///@}

  ///@{
  /// Keep only the largest connected component of the input (default off: several
  /// components are an error).
  vtkSetMacro(KeepLargestComponent, bool);
  vtkGetMacro(KeepLargestComponent, bool);
  vtkBooleanMacro(KeepLargestComponent, bool);
  ///@}

  ///@{
  /// Refuse a surface whose triangles cross each other (default on); TetGen would fail.
  vtkSetMacro(CheckSelfIntersections, bool);
  vtkGetMacro(CheckSelfIntersections, bool);
  vtkBooleanMacro(CheckSelfIntersections, bool);
  ///@}

  ///@{
  /// Remove self-intersections (CGAL, genus preserved) and go on (default off). The pairs
  /// found and left and the Hausdorff distance to the input are in the field data.
  vtkSetMacro(RepairSelfIntersections, bool);
  vtkGetMacro(RepairSelfIntersections, bool);
  vtkBooleanMacro(RepairSelfIntersections, bool);
  ///@}

  ///@{
  /// Edges shorter than this fraction of the mean edge length are collapsed to their
  /// midpoints before meshing, where the surface stays a closed manifold and no triangle
  /// turns over (default 0.01; 0 keeps every edge). The count is the field
  /// ShortEdgesCollapsed.
  vtkSetClampMacro(ShortEdgeFraction, double, 0.0, 0.5);
  vtkGetMacro(ShortEdgeFraction, double);
  ///@}

  ///@{
  /// Seconds TetGen may run before the filter gives up with an error (default 0: no limit).
  vtkSetClampMacro(TimeLimit, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TimeLimit, double);
  ///@}

  ///@{
  /// Mesh even when the estimated peak memory of the size asked for (TargetVertices, or
  /// the count MaxVolume implies) exceeds the memory available (default off: such a size
  /// is an error naming both figures; MemoryEstimate.h).
  vtkSetMacro(IgnoreMemoryEstimate, bool);
  vtkGetMacro(IgnoreMemoryEstimate, bool);
  vtkBooleanMacro(IgnoreMemoryEstimate, bool);
  ///@}

  ///@{
  /// The map the memory estimate is for: 1 (default) the optimized map, which Cuboid Map
  /// computes by default (Enforce Bijectivity), 0 the harmonic map, which needs far less.
  vtkSetClampMacro(EstimateForOptimizedMap, int, 0, 1);
  vtkGetMacro(EstimateForOptimizedMap, int);
  ///@}

protected:
  vtkHTTetrahedralize();
  ~vtkHTTetrahedralize() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int TargetVertices = 0;
  double MaxVolume = 0.0;
  double RadiusEdgeRatio = 1.2;
  double MinDihedralAngle = 0.0;
  bool PreserveSurface = true;
  bool KeepLargestComponent = false;
  bool CheckSelfIntersections = true;
  bool RepairSelfIntersections = false;
  double ShortEdgeFraction = 0.01;
  double TimeLimit = 0.0;
  bool IgnoreMemoryEstimate = false;
  int EstimateForOptimizedMap = 1;

private:
  void FillBoundary(const ht::TetrahedralizeResult& result, const ht::SurfaceCleaning& cleaning,
    const std::vector<vtkIdType>& cellOfTriangle, const ht::SurfaceMesh& surface,
    vtkPolyData* boundary, vtkUnstructuredGrid* mesh);
  vtkHTTetrahedralize(const vtkHTTetrahedralize&) = delete;
  void operator=(const vtkHTTetrahedralize&) = delete;
};

#endif
