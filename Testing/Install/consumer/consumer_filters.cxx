// Uses the installed HarmonicTransfer::Filters: HT Checkerboard with 2 boxes per parameter
// on one tetrahedron whose parameters UVW are its coordinates must cut it into cells that
// each lie in one box, of both parities.
#include "vtkHTCheckerboard.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdio>

int main()
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> uvw;
  uvw->SetName("UVW");
  uvw->SetNumberOfComponents(3);
  const double corners[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (const auto& corner : corners)
  {
    points->InsertNextPoint(corner);
    uvw->InsertNextTuple(corner);
  }
  vtkNew<vtkUnstructuredGrid> tet;
  tet->SetPoints(points);
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  tet->InsertNextCell(VTK_TETRA, 4, ids);
  tet->GetPointData()->AddArray(uvw);

  vtkNew<vtkHTCheckerboard> board;
  board->SetInputData(tet);
  board->SetCells(2);
  board->EqualCubesOff();
  board->Update();
  vtkUnstructuredGrid* out = board->GetOutput();
  vtkDataArray* parity = out->GetCellData()->GetArray("CheckerboardCell");
  vtkDataArray* parameters = out->GetPointData()->GetArray("UVW");
  int inOneBox = 0, odd = 0;
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType c = 0; parity && parameters && c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, cellPoints);
    bool one = true;
    for (int k = 0; k < 3; ++k)
    {
      double low = 1e300, high = -1e300;
      for (vtkIdType i = 0; i < cellPoints->GetNumberOfIds(); ++i)
      {
        const double x = 2 * parameters->GetComponent(cellPoints->GetId(i), k);
        low = std::fmin(low, x);
        high = std::fmax(high, x);
      }
      one = one && std::floor(low + 1e-9) >= std::ceil(high - 1e-9) - 1;
    }
    inOneBox += one ? 1 : 0;
    odd += parity->GetComponent(c, 0) == 1 ? 1 : 0;
  }
  const vtkIdType cells = out->GetNumberOfCells();
  std::printf("HT Checkerboard: %lld cells, %d in one box, %d odd\n", static_cast<long long>(cells), inOneBox, odd);
  const bool ok = cells > 1 && inOneBox == cells && odd > 0 && odd < cells;
  std::puts(ok ? "consumer_filters ok" : "consumer_filters FAILED");
  return ok ? 0 : 1;
}
