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
 * Output: the input with
 *  - point array "Checkerboard" = sin(pi n_u u) sin(pi n_v v) sin(pi n_w w): its sign is +1
 *    on even boxes and -1 on odd ones, and it is smooth, so a slice coloured by it with the
 *    two-colour preset "HT Checkerboard" (a step at 0) has crisp box borders where the
 *    interpolated value crosses 0, even across large tetrahedra;
 *  - cell array "CheckerboardCell" = parity (0 or 1) of the box holding the cell's centroid
 *    in parameter space (piecewise constant: borders follow the tetrahedra).
 * Purely local: in a parallel run every rank colours its own piece.
 */
#ifndef vtkHTCheckerboard_h
#define vtkHTCheckerboard_h

#include "HarmonicTransferFiltersModule.h"
#include "vtkDataSetAlgorithm.h"

class HARMONICTRANSFERFILTERS_EXPORT vtkHTCheckerboard : public vtkDataSetAlgorithm
{
public:
  static vtkHTCheckerboard* New();
  vtkTypeMacro(vtkHTCheckerboard, vtkDataSetAlgorithm);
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

protected:
  vtkHTCheckerboard() = default;
  ~vtkHTCheckerboard() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Cells = 8;
  bool EqualCubes = true;

private:
  vtkHTCheckerboard(const vtkHTCheckerboard&) = delete;
  void operator=(const vtkHTCheckerboard&) = delete;
};

#endif
