/**
 * @class vtkHTHexMesh
 * @brief A hexahedral mesh of the shape: a regular grid of the cuboid mapped back.
 *
 * Input: a parameterized tet mesh (vtkHTCuboidMap output 0, with "UVW").
 * Output: a vtkUnstructuredGrid of VTK_HEXAHEDRON cells (docs/decisions.md, section 30).
 * The grid of Dimensions points (default 9 x 9 x 9) of the unit cube of (u, v, w)
 * (HexGrid.h) is mapped back into the shape: each point is located in the mesh in
 * parameter space and interpolated. With Padding (default on) the grid is shrunk into
 * the cube's interior and one layer of hexes joins it to the surface, so that no hex has
 * two faces on the shape's surface. With Optimize (default on) the mesh is untangled and
 * its quality optimized (HexMeshOptimization.h), its surface points sliding on the
 * surface (SlideSurface, default on) or fixed.
 * Cell array "ScaledJacobian" (vtkMeshQuality's hex scaled Jacobian: 1 for a cube, <= 0
 * for an inverted cell); point arrays "UVW" and "OnSurface"; field data
 * "MinScaledJacobian", "InvertedHexahedra" (of the output), "MinScaledJacobianBefore",
 * "InvertedHexahedraBefore" (before the optimization), "OptimizationIterations",
 * "OptimizationSeconds", "SurfaceHeldSteps" (times no step along the surface passed and
 * the surface points stayed for a few steps), "PointsNotLocated".
 */
#ifndef vtkHTHexMesh_h
#define vtkHTHexMesh_h

#include "HarmonicTransferFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class HARMONICTRANSFERFILTERS_EXPORT vtkHTHexMesh : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkHTHexMesh* New();
  vtkTypeMacro(vtkHTHexMesh, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Grid points along u, v, w (default 9 each, at least 2); with Padding, the points of
  /// the shrunk grid, whose boundary points each get one more point on the surface.
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /// One layer of hexes between the shrunk grid and the surface (default on).
  vtkSetMacro(Padding, bool);
  vtkGetMacro(Padding, bool);
  vtkBooleanMacro(Padding, bool);
  ///@}

  ///@{
  /// Untangle and optimize the mesh, its surface points fixed (default on).
  vtkSetMacro(Optimize, bool);
  vtkGetMacro(Optimize, bool);
  vtkBooleanMacro(Optimize, bool);
  ///@}

  ///@{
  /// With Optimize: the surface points slide on the shape's surface (default on); off:
  /// they stay where the map puts them.
  vtkSetMacro(SlideSurface, bool);
  vtkGetMacro(SlideSurface, bool);
  vtkBooleanMacro(SlideSurface, bool);
  ///@}

  ///@{
  /// Newton steps of the optimization (default 100).
  vtkSetClampMacro(MaxIterations, int, 0, 10000);
  vtkGetMacro(MaxIterations, int);
  ///@}

protected:
  vtkHTHexMesh() = default;
  ~vtkHTHexMesh() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Dimensions[3] = { 9, 9, 9 };
  bool Padding = true;
  bool Optimize = true;
  bool SlideSurface = true;
  int MaxIterations = 100;

private:
  vtkHTHexMesh(const vtkHTHexMesh&) = delete;
  void operator=(const vtkHTHexMesh&) = delete;
};

#endif
