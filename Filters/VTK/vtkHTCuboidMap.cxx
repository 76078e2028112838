#include "vtkHTCuboidMap.h"

#include "CuboidMap.h"
#include "Bijectivity.h"
#include "TetGeometry.h"
#include "vtkHTCoreAdapter.h"
#include "vtkHTParallel.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkSignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <string>

vtkStandardNewMacro(vtkHTCuboidMap);

vtkHTCuboidMap::vtkHTCuboidMap()
{
  this->SetNumberOfOutputPorts(2);
}

namespace
{
bool readForms(vtkUnstructuredGrid* input, ht::HarmonicForms& forms, std::vector<unsigned char>& masks)
{
  Eigen::VectorXd* targets[5] = { &forms.u, &forms.v, &forms.w, &forms.h, &forms.f2 };
  const char* names[5] = { "HarmonicU", "HarmonicV", "HarmonicW", "ClosedFormH", "ExactCorrection" };
  for (int k = 0; k < 5; ++k)
  {
    const std::vector<double> values = vtkHTCoreAdapter::pointValues(input, names[k]);
    if (values.empty())
      return false;
    *targets[k] = Eigen::Map<const Eigen::VectorXd>(values.data(), Eigen::Index(values.size()));
  }
  const std::vector<double> maskValues = vtkHTCoreAdapter::pointValues(input, "PatchMask");
  masks.assign(maskValues.begin(), maskValues.end());
  return !masks.empty();
}

bool isFloating(vtkDataArray* array)
{
  return array->GetDataType() == VTK_FLOAT || array->GetDataType() == VTK_DOUBLE;
}

// The input's point arrays carried onto the refined mesh (Bijectivity.h, pointsChanged):
// the input's vertices keep their tuples; a new vertex gets the average of its parents'
// tuples in floating-point arrays (the linear interpolation along its edge, or over its
// face or tet), and in integer arrays the parents' value where they all agree, else -1
// (so SurfacePointId is -1, as for the flat split's vertices); PatchMask is the new
// vertex's mask. Arrays that are not numeric are not carried.
void carryPointData(vtkPointData* from, vtkPointData* to, vtkIdType inputPoints,
  const std::vector<ht::VertexParents>& parents, const std::vector<unsigned char>& masks)
{
  const vtkIdType total = inputPoints + vtkIdType(parents.size());
  for (int a = 0; a < from->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* in = from->GetArray(a);
    if (!in || in->GetNumberOfTuples() != inputPoints)
      continue;
    vtkSmartPointer<vtkDataArray> out = vtk::TakeSmartPointer(in->NewInstance());
    out->SetName(in->GetName());
    const int components = in->GetNumberOfComponents();
    out->SetNumberOfComponents(components);
    out->SetNumberOfTuples(total);
    for (vtkIdType i = 0; i < inputPoints; ++i)
      out->SetTuple(i, i, in);
    const bool floating = isFloating(in);
    const bool patchMask = in->GetName() && std::string(in->GetName()) == "PatchMask";
    for (size_t k = 0; k < parents.size(); ++k)
    {
      const vtkIdType i = inputPoints + vtkIdType(k);
      for (int c = 0; c < components; ++c)
      {
        if (patchMask)
        {
          out->SetComponent(i, c, double(masks[size_t(i)]));
          continue;
        }
        double sum = 0, first = 0;
        int count = 0;
        bool agree = true;
        for (int p : parents[k])
          if (p >= 0)
          {
            const double value = out->GetComponent(p, c);
            if (count == 0)
              first = value;
            agree = agree && value == first;
            sum += value;
            ++count;
          }
        out->SetComponent(i, c, floating ? sum / count : (agree ? first : -1.0));
      }
    }
    to->AddArray(out);
  }
}

Eigen::VectorXd interpolated(const Eigen::VectorXd& values, const std::vector<ht::VertexParents>& parents)
{
  return ht::interpolateAtNewVertices(values, parents).col(0);
}
}

int vtkHTCuboidMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const vtkSmartPointer<vtkUnstructuredGrid> input =
    vtkHTParallel::gatherOnRoot(vtkUnstructuredGrid::GetData(inputVector[0]));
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkUnstructuredGrid* parameterOutput = vtkUnstructuredGrid::GetData(outputVector, 1);
  if (!vtkHTParallel::isRoot())
    return 1;
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkWarningMacro("Empty input mesh: nothing to integrate.");
    return 1;
  }
  ht::TetMesh mesh;
  ht::Status ok = vtkHTCoreAdapter::toTetMesh(input, mesh);
  ht::HarmonicForms forms;
  std::vector<unsigned char> masks;
  if (ok && !readForms(input, forms, masks))
    ok = ht::Status::failure("the input lacks the harmonic forms (HarmonicU, HarmonicV, HarmonicW, "
                             "ClosedFormH, ExactCorrection, PatchMask); run Harmonic Forms first");
  ht::CuboidOptions options;
  options.baseVertex = int(this->BaseVertex);
  ht::CuboidMap map;
  if (ok)
    ok = ht::integrateToCuboid(mesh, masks, forms, options, map,
      vtkHTCoreAdapter::progressOf(this, 0.0, this->EnforceBijectivity ? 0.3 : 0.9));
  if (!ok)
  {
    vtkErrorMacro(<< "Cuboid map: " << ok.message);
    return 0;
  }
  // The harmonic map's own distortion, per tet, before the optimization changes it.
  Eigen::VectorXd harmonicMips, harmonicRatio;
  ht::MapQualityArrays harmonicArrays;
  harmonicArrays.mips = &harmonicMips;
  harmonicArrays.volumeRatio = &harmonicRatio;
  const ht::MapQuality before = ht::measureMapQuality(mesh, map.parameter, &masks, harmonicArrays);
  ht::BijectivityReport repair;
  // The map is always optimized when asked: a harmonic map without a fold can still be
  // squeezed flat (volume ratios of 1e-20 along limbs).
  const bool repaired = this->EnforceBijectivity != 0;
  if (repaired)
  {
    ht::BijectivityOptions options;
    options.checkMemory = !this->IgnoreMemoryEstimate;
    options.optimization.timeLimitSeconds = this->OptimizationTimeLimit;
    options.optimization.newtonSolver = this->NewtonSolver == DirectSolver
      ? ht::MapOptimizationOptions::NewtonSolver::Direct
      : this->NewtonSolver == AmgSolver ? ht::MapOptimizationOptions::NewtonSolver::Amg
                                        : ht::MapOptimizationOptions::NewtonSolver::Automatic;
    ok = ht::repairBijectivity(mesh, masks, map.scales, map.parameter, repair, options,
      vtkHTCoreAdapter::progressOf(this, 0.3, 0.9));
    if (!ok)
    {
      vtkErrorMacro(<< "Cuboid map, bijectivity repair: " << ok.message);
      return 0;
    }
    Eigen::VectorXd* coordinate[3] = { &map.u, &map.v, &map.w };
    for (int k = 0; k < 3; ++k)
    {
      *coordinate[k] = map.parameter.col(k) / map.scales[k];
      map.range[size_t(k)] = { coordinate[k]->minCoeff(), coordinate[k]->maxCoeff() };
    }
  }
  Eigen::VectorXd mips, volumeRatio;
  ht::MapQualityArrays arrays;
  arrays.orientation = &map.orientation;
  arrays.jacobian = &map.jacobian;
  arrays.mips = &mips;
  arrays.volumeRatio = &volumeRatio;
  map.quality = ht::measureMapQuality(mesh, map.parameter, &masks, arrays);
  const int outside = ht::countOutsideCuboid(map.parameter, map.scales);
  const bool bijective = map.quality.inverted == 0 && map.quality.flatImage == 0 &&
    map.quality.numericallyFlat == 0 && outside == 0;
  if (repaired && !repair.note.empty())
    vtkWarningMacro(<< "Bijectivity repair: " << repair.note << ".");
  if (repaired && repair.optimization.timedOut)
    vtkWarningMacro(<< "The map optimization stopped at its time limit of " << this->OptimizationTimeLimit
                    << " s after " << repair.optimization.iterations
                    << " Newton steps; the map is kept as far as it got.");
  if (!bijective)
    vtkWarningMacro(<< "The map is not one to one: " << map.quality.inverted << " of "
                    << map.quality.tets << " tetrahedra inverted, "
                    << map.quality.flatImage + map.quality.numericallyFlat
                    << " flat (image volume at most " << map.quality.flatThreshold
                    << " of the largest) and " << outside << " vertices outside the cuboid"
                    << (repaired ? "" : " (Enforce Bijectivity is off)") << ".");

  if (!vtkHTCoreAdapter::reportStage(this, 0.92, "output arrays"))
  {
    vtkErrorMacro("Cancelled after the integration; the output is empty.");
    return 0;
  }
  if (repair.pointsChanged)
  {
    // The repair refined the mesh: the output is the new mesh, the input's point arrays
    // interpolated at the new vertices, the forms' gradients those of the new tets; the
    // input's cell arrays, which belong to other tets, are not carried.
    output->Initialize();
    vtkHTCoreAdapter::fromTetMesh(mesh.points, mesh.tets, output);
    output->GetFieldData()->ShallowCopy(input->GetFieldData());
    carryPointData(input->GetPointData(), output->GetPointData(), input->GetNumberOfPoints(),
      repair.newVertexParents, masks);
    vtkHTCoreAdapter::addFormGradients(output, mesh, interpolated(forms.u, repair.newVertexParents),
      interpolated(forms.v, repair.newVertexParents), interpolated(forms.w, repair.newVertexParents));
  }
  else
    output->ShallowCopy(input);
  if (repair.tetsChanged && !repair.pointsChanged)
  {
    // The repair flipped tets (same vertices and boundary): the output takes the new
    // cells, and the per-tet gradients of the forms are those of the new tets.
    vtkNew<vtkUnstructuredGrid> flipped;
    vtkHTCoreAdapter::fromTetMesh(mesh.points, mesh.tets, flipped);
    output->SetCells(VTK_TETRA, flipped->GetCells());
    output->GetCellData()->Initialize();
    vtkHTCoreAdapter::addFormGradients(output, mesh, forms.u, forms.v, forms.w);
  }
  const vtkIdType n = output->GetNumberOfPoints();
  vtkHTCoreAdapter::addPointArray(output, "u", map.u.data(), n);
  vtkHTCoreAdapter::addPointArray(output, "v", map.v.data(), n);
  vtkHTCoreAdapter::addPointArray(output, "w", map.w.data(), n);
  ht::Points uvw(n, 3);
  uvw << map.u, map.v, map.w;
  vtkHTCoreAdapter::addPointArray(output, "UVW", uvw);
  vtkHTCoreAdapter::addPointArray(output, "ParameterCoordinates", map.parameter);
  output->GetPointData()->SetActiveScalars("u");

  vtkNew<vtkDoubleArray> jacobian;
  jacobian->SetName("JacobianDeterminant");
  jacobian->SetNumberOfTuples(map.jacobian.size());
  vtkNew<vtkSignedCharArray> orientation;
  orientation->SetName("Orientation");
  orientation->SetNumberOfTuples(vtkIdType(map.orientation.size()));
  for (vtkIdType t = 0; t < jacobian->GetNumberOfTuples(); ++t)
  {
    jacobian->SetValue(t, map.jacobian[t]);
    orientation->SetValue(t, map.orientation[size_t(t)]);
  }
  output->GetCellData()->AddArray(jacobian);
  output->GetCellData()->AddArray(orientation);
  vtkHTCoreAdapter::addCellArray(output, "MIPS", mips);
  vtkHTCoreAdapter::addCellArray(output, "VolumeRatio", volumeRatio);
  if (!repair.tetsChanged)
  {
    vtkHTCoreAdapter::addCellArray(output, "MIPSHarmonic", harmonicMips);
    vtkHTCoreAdapter::addCellArray(output, "VolumeRatioHarmonic", harmonicRatio);
  }

  vtkFieldData* fields = output->GetFieldData();
  vtkNew<vtkDoubleArray> scales;
  scales->SetName("Scales");
  for (int k = 0; k < 3; ++k)
    scales->InsertNextValue(map.scales[k]);
  fields->AddArray(scales);
  const ht::MapQuality& q = map.quality;
  vtkHTCoreAdapter::setField(fields, "InvertedTetrahedra", double(q.inverted));
  vtkHTCoreAdapter::setField(fields, "FlatTetrahedra", double(q.flatImage));
  vtkHTCoreAdapter::setField(fields, "FlatByConstruction", double(q.flatByConstruction));
  vtkHTCoreAdapter::setField(fields, "MinJacobian", q.minJacobian);
  vtkHTCoreAdapter::setField(fields, "MeanJacobian", q.meanJacobian);
  vtkHTCoreAdapter::setField(fields, "MinMIPS", q.minMips);
  vtkHTCoreAdapter::setField(fields, "MeanMIPS", q.meanMips);
  vtkHTCoreAdapter::setField(fields, "MaxMIPS", q.maxMips);
  vtkHTCoreAdapter::setField(fields, "MaxVolumeDistortion", q.maxVolumeDistortion);
  // Distortion as ../shared/measure counts it (MapQuality.h), after and before the
  // optimization.
  const auto distortion = [fields](const ht::MapQuality& m, const std::string& suffix) {
    vtkHTCoreAdapter::setField(fields, ("MIPSMean" + suffix).c_str(), m.mipsMean);
    vtkHTCoreAdapter::setField(fields, ("MIPSP99" + suffix).c_str(), m.mipsP99);
    vtkHTCoreAdapter::setField(fields, ("MIPSMax" + suffix).c_str(), m.mipsMax);
    vtkHTCoreAdapter::setField(fields, ("VolumeRatioMin" + suffix).c_str(), m.volumeRatioMin);
    vtkHTCoreAdapter::setField(fields, ("VolumeRatioP001" + suffix).c_str(), m.volumeRatioP001);
    vtkHTCoreAdapter::setField(fields, ("NumericallyFlat" + suffix).c_str(), double(m.numericallyFlat));
  };
  distortion(q, "");
  distortion(before, "Harmonic");
  vtkHTCoreAdapter::setField(fields, "FlatThreshold", q.flatThreshold);
  vtkHTCoreAdapter::setField(fields, "MapKind", std::string(repaired ? "optimized" : "harmonic"));
  vtkHTCoreAdapter::setField(fields, "OptimizationIterations", double(repair.optimization.iterations));
  vtkHTCoreAdapter::setField(fields, "OptimizationSeconds", repair.optimizeSeconds);
  vtkHTCoreAdapter::setField(fields, "OptimizationTimedOut", repair.optimization.timedOut ? 1.0 : 0.0);
  vtkHTCoreAdapter::setField(fields, "OrthogonalityEnergy", map.energy);
  vtkHTCoreAdapter::setField(fields, "OrthogonalityEnergyUnitScales", map.energyUnitScales);
  vtkHTCoreAdapter::setField(fields, "BaseVertex", double(map.baseVertex));
  vtkHTCoreAdapter::setField(fields, "ClosureError", map.closureError);
  vtkHTCoreAdapter::setField(fields, "PatchError", map.patchError);
  vtkHTCoreAdapter::setField(fields, "InvertedBeforeRepair", double(before.inverted));
  vtkHTCoreAdapter::setField(fields, "FlatBeforeRepair", double(before.flatImage));
  vtkHTCoreAdapter::setField(fields, "MeanMIPSBeforeRepair", before.meanMips);
  vtkHTCoreAdapter::setField(fields, "MaxMIPSBeforeRepair", before.maxMips);
  vtkHTCoreAdapter::setField(fields, "MinJacobianBeforeRepair", before.minJacobian);
  vtkHTCoreAdapter::setField(fields, "RepairApplied", double(repaired));
  vtkHTCoreAdapter::setField(fields, "RepairSeconds", repair.seconds);
  // Where the repair's time went (Bijectivity.h: steps 1 to 4).
  vtkHTCoreAdapter::setField(fields, "RepairBoundarySeconds", repair.boundarySeconds);
  vtkHTCoreAdapter::setField(fields, "RepairBoundaryOptimizeSeconds", repair.boundaryOptimizationSeconds);
  vtkHTCoreAdapter::setField(
    fields, "BoundaryOptimizationIterations", double(repair.boundaryOptimization.iterations));
  vtkHTCoreAdapter::setField(fields, "RepairFollowSeconds", repair.followSeconds);
  vtkHTCoreAdapter::setField(fields, "RepairFlipSeconds", repair.flipSeconds);
  vtkHTCoreAdapter::setField(fields, "RepairIterations", double(repair.optimization.iterations));
  vtkHTCoreAdapter::setField(fields, "OutsideBeforeRepair", double(repaired ? repair.outsideBefore
                                                                             : ht::countOutsideCuboid(map.parameter, map.scales)));
  vtkHTCoreAdapter::setField(fields, "OutsideCuboid", double(outside));
  vtkHTCoreAdapter::setField(fields, "FoldedBoundaryBeforeRepair", double(repair.boundary.foldedBefore));
  // The output's own count: a repair that was not kept left the input's folds.
  vtkHTCoreAdapter::setField(fields, "FoldedBoundaryAfterRepair",
    double(repair.kept ? repair.boundary.foldedAfter : repair.boundary.foldedBefore));
  vtkHTCoreAdapter::setField(fields, "RepairKept", double(repair.kept));
  vtkHTCoreAdapter::setField(fields, "RepairFlips", double(repair.tetsChanged ? repair.flips : 0));
  // Local refinement (Bijectivity.h, step 5): counted when the refined mesh is the output.
  vtkHTCoreAdapter::setField(fields, "NonPositiveBeforeRefinement", double(repair.nonPositiveBeforeRefinement));
  vtkHTCoreAdapter::setField(fields, "RepairRefineRounds", double(repair.pointsChanged ? repair.refineRounds : 0));
  vtkHTCoreAdapter::setField(fields, "RepairRefineRoundsTried", double(repair.refineRoundsTried));
  vtkHTCoreAdapter::setField(fields, "RepairRefinedTets", double(repair.pointsChanged ? repair.refinedTets : 0));
  vtkHTCoreAdapter::setField(fields, "RepairRefinedVertices", double(repair.pointsChanged ? repair.refinedVertices : 0));
  vtkHTCoreAdapter::setField(fields, "RepairRefineSeconds", repair.refineSeconds);
  // Local untangling (Bijectivity.h, step 4b): regions optimized alone, the rest held.
  vtkHTCoreAdapter::setField(fields, "RepairLocalRounds", double(repair.kept ? repair.localRounds : 0));
  vtkHTCoreAdapter::setField(fields, "RepairLocalRoundsTried", double(repair.localRoundsTried));
  vtkHTCoreAdapter::setField(fields, "RepairLocalTets", double(repair.kept ? repair.localTets : 0));
  vtkHTCoreAdapter::setField(fields, "RepairLocalSeconds", repair.localSeconds);
  vtkHTCoreAdapter::setField(fields, "RepairPressedTets", double(repair.optimization.pressedTets));
  vtkHTCoreAdapter::setField(fields, "RepairPressedRegionTets", double(repair.optimization.pressedRegionTets));
  vtkHTCoreAdapter::setField(fields, "RepairPressedIterations", double(repair.optimization.pressedIterations));
  vtkHTCoreAdapter::setField(fields, "RepairPressedSeconds", repair.optimization.pressedSeconds);
  vtkHTCoreAdapter::setField(fields, "RepairFlipChecks", double(repair.flipChecks));
  // The solid's Newton systems (NewtonSolver): factorizations, CG iterations, AMG
  // hierarchies and the steps a fresh hierarchy did not solve to the tolerance.
  vtkHTCoreAdapter::setField(fields, "RepairFactorizations", double(repair.optimization.factorizations));
  vtkHTCoreAdapter::setField(fields, "RepairConjugateGradients", double(repair.optimization.conjugateGradients));
  vtkHTCoreAdapter::setField(fields, "RepairAmgSetups", double(repair.optimization.amgSetups));
  vtkHTCoreAdapter::setField(fields, "RepairAmgUnconverged", double(repair.optimization.amgUnconverged));
  vtkHTCoreAdapter::setField(fields, "RepairFlipCheckStops", double(repair.flipCheckStops));
  vtkHTCoreAdapter::setField(fields, "BordersRepaired", double(repair.boundary.bordersRepaired));
  vtkHTCoreAdapter::setField(fields, "Bijective", double(bijective));
  vtkHTCoreAdapter::setField(fields, "ScaleSeconds", map.scaleSeconds);
  vtkHTCoreAdapter::setField(fields, "IntegrateSeconds", map.integrateSeconds);
  const char* names[3] = { "u", "v", "w" };
  for (int k = 0; k < 3; ++k)
  {
    vtkNew<vtkDoubleArray> range;
    range->SetName((std::string("Range_") + names[k]).c_str());
    range->InsertNextValue(map.range[size_t(k)][0]);
    range->InsertNextValue(map.range[size_t(k)][1]);
    fields->AddArray(range);
  }

  parameterOutput->ShallowCopy(output);
  vtkNew<vtkPoints> parameterPoints;
  parameterPoints->SetDataTypeToDouble();
  parameterPoints->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
    parameterPoints->SetPoint(i, &map.parameter(i, 0));
  parameterOutput->SetPoints(parameterPoints);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkHTCuboidMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BaseVertex: " << this->BaseVertex << "\n";
  os << indent << "EnforceBijectivity: " << this->EnforceBijectivity << "\n";
  os << indent << "IgnoreMemoryEstimate: " << this->IgnoreMemoryEstimate << "\n";
  os << indent << "OptimizationTimeLimit: " << this->OptimizationTimeLimit << "\n";
  os << indent << "NewtonSolver: " << this->NewtonSolver << "\n";
}
