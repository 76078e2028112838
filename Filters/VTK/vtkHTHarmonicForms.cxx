#include "vtkHTHarmonicForms.h"

#include "HarmonicForms.h"
#include "TetGeometry.h"
#include "vtkHTCoreAdapter.h"
#include "vtkHTParallel.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkHTHarmonicForms);

namespace
{
// The "PatchMask" point array as the core's bitmasks; empty when missing.
std::vector<unsigned char> patchMasks(vtkUnstructuredGrid* mesh)
{
  const std::vector<double> values = vtkHTCoreAdapter::pointValues(mesh, "PatchMask");
  return std::vector<unsigned char>(values.begin(), values.end());
}
}

int vtkHTHarmonicForms::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const vtkSmartPointer<vtkUnstructuredGrid> input =
    vtkHTParallel::gatherOnRoot(vtkUnstructuredGrid::GetData(inputVector[0]));
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  if (!vtkHTParallel::isRoot())
    return 1;
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkWarningMacro("Empty input mesh: no forms to solve.");
    return 1;
  }
  ht::TetMesh mesh;
  ht::Status ok = vtkHTCoreAdapter::toTetMesh(input, mesh);
  const std::vector<unsigned char> masks = patchMasks(input);
  if (ok && masks.empty())
    ok = ht::Status::failure("the input has no 'PatchMask' point array; run Boundary Partition first");
  ht::HarmonicForms forms;
  if (ok)
    ok = ht::solveHarmonicForms(mesh, masks, forms, vtkHTCoreAdapter::progressOf(this, 0.0, 0.9));
  if (!ok)
  {
    vtkErrorMacro(<< "Harmonic forms: " << ok.message);
    return 0;
  }
  vtkHTCoreAdapter::reportStage(this, 0.9, "per-tet forms");

  output->ShallowCopy(input);
  const vtkIdType n = output->GetNumberOfPoints();
  vtkHTCoreAdapter::addPointArray(output, "HarmonicU", forms.u.data(), n);
  vtkHTCoreAdapter::addPointArray(output, "HarmonicV", forms.v.data(), n);
  vtkHTCoreAdapter::addPointArray(output, "HarmonicW", forms.w.data(), n);
  vtkHTCoreAdapter::addPointArray(output, "ClosedFormH", forms.h.data(), n);
  vtkHTCoreAdapter::addPointArray(output, "ExactCorrection", forms.f2.data(), n);
  vtkHTCoreAdapter::addFormGradients(output, mesh, forms.u, forms.v, forms.w);

  vtkFieldData* fields = output->GetFieldData();
  vtkHTCoreAdapter::setField(fields, "NegativeWeights", double(forms.weights.negative));
  vtkHTCoreAdapter::setField(fields, "Edges", double(forms.weights.edges));
  vtkHTCoreAdapter::setField(fields, "DegenerateTets", double(forms.degenerateTets));
  vtkHTCoreAdapter::setField(fields, "AssemblySeconds", forms.assemblySeconds);
  const ht::SolveInfo* infos[3] = { &forms.solveU, &forms.solveV, &forms.solveW };
  const char* names[3] = { "u", "v", "w" };
  for (int k = 0; k < 3; ++k)
  {
    vtkHTCoreAdapter::setField(fields, (std::string("SolveSeconds_") + names[k]).c_str(), infos[k]->seconds);
    vtkHTCoreAdapter::setField(fields, (std::string("Residual_") + names[k]).c_str(), infos[k]->relativeResidual);
  }
  vtkHTCoreAdapter::setField(fields, "Solver", std::string(forms.solveU.solver));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkHTHarmonicForms::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
