#include "vtkHTParallel.h"

#include "vtkAppendFilter.h"
#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDataSetAttributes.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <vector>

namespace vtkHTParallel
{
namespace
{
// Relative to the bounding-box diagonal: far above float round-off (1e-7), far below any
// edge of a mesh we can solve on.
constexpr double kMergeTolerance = 1e-6;

vtkMultiProcessController* controller()
{
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  return c && c->GetNumberOfProcesses() > 1 ? c : nullptr;
}

// A shallow copy without the cells another rank owns (duplicate ghost cells).
template <class T>
vtkSmartPointer<T> withoutGhosts(T* piece)
{
  auto copy = vtkSmartPointer<T>::New();
  copy->ShallowCopy(piece);
  if (copy->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()))
    copy->RemoveGhostCells();
  return copy;
}

vtkSmartPointer<vtkDataObject> appendPolyData(const std::vector<vtkPolyData*>& pieces)
{
  vtkNew<vtkAppendPolyData> append;
  for (vtkPolyData* piece : pieces)
    append->AddInputData(withoutGhosts(piece));
  // Pieces of a distributed surface share the points on their cuts, computed by each rank
  // on its own (a source's pieces differ there by round-off, in float coordinates): merge
  // points closer than kMergeTolerance of the bounding-box diagonal so the surface is
  // closed again.
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(append->GetOutputPort());
  clean->PointMergingOn();
  clean->ToleranceIsAbsoluteOff();
  clean->SetTolerance(kMergeTolerance);
  clean->ConvertLinesToPointsOff();
  clean->ConvertPolysToLinesOff();
  clean->ConvertStripsToPolysOff();
  clean->Update();
  return clean->GetOutput();
}

vtkSmartPointer<vtkDataObject> appendGrids(const std::vector<vtkUnstructuredGrid*>& pieces)
{
  vtkNew<vtkAppendFilter> append;
  append->MergePointsOn();
  append->ToleranceIsAbsoluteOff();
  append->SetTolerance(kMergeTolerance);
  for (vtkUnstructuredGrid* piece : pieces)
    append->AddInputData(withoutGhosts(piece));
  append->Update();
  return append->GetOutput();
}

vtkIdType sizeOf(vtkDataObject* data)
{
  return data ? data->GetNumberOfElements(vtkDataObject::POINT) : 0;
}

vtkSmartPointer<vtkDataObject> merge(const std::vector<vtkSmartPointer<vtkDataObject>>& all)
{
  std::vector<vtkDataObject*> pieces;
  for (const auto& piece : all)
    if (sizeOf(piece) > 0 || vtkMultiBlockDataSet::SafeDownCast(piece))
      pieces.push_back(piece);
  if (pieces.empty())
    return all.empty() ? nullptr : all.front();
  // A piece whose rank holds everything (a single-piece reader, or the output of one of
  // our filters upstream) is passed on as it is, in its own vertex order.
  if (pieces.size() == 1)
    return pieces.front();

  if (vtkPolyData::SafeDownCast(pieces.front()))
  {
    std::vector<vtkPolyData*> surfaces;
    for (vtkDataObject* piece : pieces)
      if (auto* surface = vtkPolyData::SafeDownCast(piece))
        surfaces.push_back(surface);
    return appendPolyData(surfaces);
  }
  if (vtkUnstructuredGrid::SafeDownCast(pieces.front()))
  {
    std::vector<vtkUnstructuredGrid*> grids;
    for (vtkDataObject* piece : pieces)
      if (auto* grid = vtkUnstructuredGrid::SafeDownCast(piece))
        grids.push_back(grid);
    return appendGrids(grids);
  }
  auto* first = vtkMultiBlockDataSet::SafeDownCast(pieces.front());
  if (!first)
    return pieces.front();
  // Block by block: the blocks at the same place in every rank's tree are appended.
  auto merged = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  merged->CopyStructure(first);
  auto it = vtk::TakeSmartPointer(first->NewTreeIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    std::vector<vtkSmartPointer<vtkDataObject>> blocks;
    for (vtkDataObject* piece : pieces)
      if (auto* tree = vtkMultiBlockDataSet::SafeDownCast(piece))
        blocks.emplace_back(tree->GetDataSet(it));
    merged->SetDataSet(it, merge(blocks));
  }
  return merged;
}
}

int processCount()
{
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  return c ? c->GetNumberOfProcesses() : 1;
}

bool isRoot()
{
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  return !c || c->GetLocalProcessId() == 0;
}

vtkSmartPointer<vtkDataObject> gatherOnRoot(vtkDataObject* input)
{
  vtkMultiProcessController* c = controller();
  if (!c)
    return input;
  vtkSmartPointer<vtkDataObject> send = input;
  if (!send)
    send = vtkSmartPointer<vtkPolyData>::New();
  std::vector<vtkSmartPointer<vtkDataObject>> received;
  c->Gather(send, received, 0);
  if (c->GetLocalProcessId() != 0)
    return nullptr;
  // Rank 0's own piece: the input itself, not its marshalled copy.
  if (!received.empty())
    received[0] = send;
  return merge(received);
}
}
