// Parallel runs (mpiexec pvbatch, pvserver with several ranks): every filter gathers its
// inputs onto rank 0 and computes there; the other ranks give empty outputs of the same
// type (docs/parallel.md). The cuboid map is a global solve over the whole solid, so a
// piece of it alone has no meaning.
#ifndef vtkHTParallel_h
#define vtkHTParallel_h

#include "vtkSmartPointer.h"

class vtkDataObject;

namespace vtkHTParallel
{
// Number of processes of the global controller (1 without MPI or in a serial run).
int processCount();
bool isRoot();

// Collective: every rank must call it, in the same order, for the same input port.
// Returns on rank 0 the pieces of all ranks appended (vtkPolyData, vtkUnstructuredGrid:
// points shared by pieces merged, ghost cells dropped; vtkMultiBlockDataSet: block by
// block), and null on the other ranks. In a serial run, returns input unchanged.
// A null input is taken as an empty piece.
vtkSmartPointer<vtkDataObject> gatherOnRoot(vtkDataObject* input);

template <class T>
vtkSmartPointer<T> gatherOnRoot(T* input)
{
  const vtkSmartPointer<vtkDataObject> gathered = gatherOnRoot(static_cast<vtkDataObject*>(input));
  return vtkSmartPointer<T>(T::SafeDownCast(gathered));
}
}

#endif
