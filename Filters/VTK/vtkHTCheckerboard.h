/**
 * @class vtkHTCheckerboard
 * @brief A solid checkerboard of the cuboid parameters, for slices that show the map's
 * distortion (the paper's checkerboard pictures).
 *
 * Input: any data set with the 3-component point array "UVW" (HT Cuboid Map, HT Hex Mesh,
 * HT Field Transfer, HT Morph outputs).
 * The cuboid is cut into boxes: Cells along each of u, v, w, or, with EqualCubes (default),
 * into cubes of edge max(c) / Cells in parameter space (c = the field "Scales" of HT Cuboid
 * Map), so that a cube of the checkerboard is a cube of the cuboid. Box (i, j, k) holds the
 * parameters with floor(n_u u) = i, floor(n_v v) = j, floor(n_w w) = k; its parity is
 * (i + j + k) mod 2.
 * Output: an unstructured grid. With CutAtBorders (default), the input's cells are cut
 * along the iso-surfaces u = i / n_u, v = j / n_v, w = k / n_w of the piecewise-linear
 * parameters (vtkTableBasedClipDataSet, slab by slab), so that every output cell lies in a
 * single box and the boxes' borders are the iso-surfaces themselves: crisp squares on a
 * slice or on the surface, whatever the size of the tetrahedra. The cut cells are tets,
 * wedges and pyramids; point data are interpolated on the new points, cell data copied.
 * Off: the input's cells as they are. Arrays added:
 *  - cell array "CheckerboardCell" = parity (0 or 1) of the box holding the cell's centroid
 *    in parameter space: with CutAtBorders the parity of the whole cell; without it, the
 *    borders follow the tetrahedra (saw-toothed);
 *  - point array "Checkerboard" = sin(pi n_u u) sin(pi n_v v) sin(pi n_w w): its sign is +1
 *    on even boxes and -1 on odd ones, smooth, so a slice coloured by it with the two-colour
 *    preset "HT Checkerboard" (a step at 0) is crisp too, without the cut.
 * Purely local: in a parallel run every rank colours its own piece.
 */
#ifndef vtkHTCheckerboard_h
#define vtkHTCheckerboard_h

#include "HarmonicTransferFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class HARMONICTRANSFERFILTERS_EXPORT vtkHTCheckerboard : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkHTCheckerboard* New();
  vtkTypeMacro(vtkHTCheckerboard, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Boxes along the longest side of the cuboid (EqualCubes) or along each of u, v, w
  /// (default 8, 1 to 1000).
  vtkSetClampMacro(Cells, int, 1, 1000);
  vtkGetMacro(Cells, int);
  ///@}

  ///@{
  /// Cubes of equal edge in parameter space (default on); off: Cells boxes along each of
  /// u, v and w whatever the cuboid's proportions.
  vtkSetMacro(EqualCubes, bool);
  vtkGetMacro(EqualCubes, bool);
  vtkBooleanMacro(EqualCubes, bool);
  ///@}

  ///@{
  /// Cut the cells along the boxes' borders (default on), so that each output cell lies in
  /// one box; off: the input's cells, coloured by their centroids.
  vtkSetMacro(CutAtBorders, bool);
  vtkGetMacro(CutAtBorders, bool);
  vtkBooleanMacro(CutAtBorders, bool);
  ///@}

protected:
  vtkHTCheckerboard() = default;
  ~vtkHTCheckerboard() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Cells = 8;
  bool EqualCubes = true;
  bool CutAtBorders = true;

private:
  vtkHTCheckerboard(const vtkHTCheckerboard&) = delete;
  void operator=(const vtkHTCheckerboard&) = delete;
};

#endif
