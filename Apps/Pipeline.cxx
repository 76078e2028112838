#include "Pipeline.h"

#include "CubeLayout.h"
#include "JsonWriter.h"
#include "ProgressLine.h"
#include "vtkHTAlign.h"
#include "vtkHTBoundaryPartition.h"
#include "vtkHTCuboidMap.h"
#include "vtkHTHarmonicForms.h"
#include "vtkHTTetrahedralize.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <fstream>

namespace
{
// Collects the text of the ErrorEvent/WarningEvent a filter raises, stripped of VTK's
// "ERROR: In file, line N / vtkClass (0x...): " prefix.
struct MessageCollector
{
  std::vector<std::string> errors, warnings;

  static std::string strip(const char* text)
  {
    std::string s = text ? text : "";
    const size_t marker = s.find("): ");
    if (marker != std::string::npos)
      s = s.substr(marker + 3);
    while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
      s.pop_back();
    return s;
  }

  static void callback(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<MessageCollector*>(clientData);
    (event == vtkCommand::ErrorEvent ? self->errors : self->warnings)
      .push_back(strip(static_cast<const char*>(callData)));
  }

  void watch(vtkObject* object)
  {
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(&MessageCollector::callback);
    command->SetClientData(this);
    object->AddObserver(vtkCommand::ErrorEvent, command);
    object->AddObserver(vtkCommand::WarningEvent, command);
  }
};

double seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double field(vtkFieldData* fields, const char* name, int component = 0)
{
  vtkDataArray* a = fields->GetArray(name);
  return a && a->GetNumberOfValues() > component ? a->GetComponent(component / a->GetNumberOfComponents(), component % a->GetNumberOfComponents()) : 0.0;
}

std::string fieldText(vtkFieldData* fields, const char* name)
{
  vtkAbstractArray* a = fields->GetAbstractArray(name);
  return a && a->GetNumberOfValues() > 0 ? a->GetVariantValue(0).ToString() : std::string();
}
}

vtkSmartPointer<vtkPointSet> alignShape(vtkPointSet* shape, vtkUnstructuredGrid* reference,
  int method, vtkPointSet* referenceLandmarks, vtkPointSet* landmarks,
  std::vector<std::string>& warnings, std::string& error)
{
  MessageCollector messages;
  vtkNew<vtkHTAlign> align;
  messages.watch(align);
  align->SetInputData(0, shape);
  align->SetInputData(1, reference);
  if (referenceLandmarks)
    align->SetInputData(2, referenceLandmarks);
  if (landmarks)
    align->SetInputData(3, landmarks);
  align->SetMethod(method);
  align->Update();
  if (!messages.errors.empty())
  {
    error = messages.errors.front();
    return nullptr;
  }
  warnings.insert(warnings.end(), messages.warnings.begin(), messages.warnings.end());
  return vtkPointSet::SafeDownCast(align->GetOutputDataObject(0));
}

bool parameterize(vtkPolyData* surface, vtkUnstructuredGrid* tets, const ParameterizeOptions& options,
  ParameterizeResult& result, std::string& error)
{
  MessageCollector messages;
  auto stageFailed = [&](const char* stage) {
    error = std::string(stage) + ": " +
      (messages.errors.empty() ? std::string("failed") : messages.errors.front());
    return false;
  };

  vtkSmartPointer<vtkUnstructuredGrid> mesh = tets;
  vtkNew<vtkHTTetrahedralize> tetrahedralize;
  if (!mesh)
  {
    messages.watch(tetrahedralize);
    if (options.progress)
      options.progress->watch(tetrahedralize, "tetrahedralize");
    tetrahedralize->SetInputData(surface);
    tetrahedralize->SetTargetVertices(int(options.targetVertices));
    tetrahedralize->SetMaxVolume(options.maxVolume);
    tetrahedralize->SetRadiusEdgeRatio(options.radiusEdgeRatio);
    tetrahedralize->SetMinDihedralAngle(options.minDihedralAngle);
    tetrahedralize->SetPreserveSurface(options.preserveSurface);
    tetrahedralize->SetKeepLargestComponent(options.keepLargestComponent);
    tetrahedralize->SetCheckSelfIntersections(options.checkSelfIntersections);
    tetrahedralize->SetRepairSelfIntersections(options.repairSelfIntersections);
    tetrahedralize->SetShortEdgeFraction(options.shortEdgeFraction);
    tetrahedralize->SetTimeLimit(options.tetgenTimeLimit);
    tetrahedralize->SetIgnoreMemoryEstimate(options.ignoreMemoryEstimate);
    tetrahedralize->SetEstimateForOptimizedMap(options.enforceBijectivity ? 1 : 0);
    const auto start = std::chrono::steady_clock::now();
    tetrahedralize->Update();
    result.secondsTetrahedralize = seconds(start);
    if (!messages.errors.empty() || tetrahedralize->GetOutput()->GetNumberOfCells() == 0)
    {
      if (messages.errors.empty())
        messages.errors.push_back("the input surface is empty");
      return stageFailed("tetrahedralize");
    }
    mesh = tetrahedralize->GetOutput();
  }

  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    error = "the tet mesh is empty";
    return false;
  }
  // Partition, forms and cuboid map in one frame; false with error set on a failure.
  const auto mapInFrame = [&](int frame, ParameterizeResult& out, std::string& failure) {
    MessageCollector stageMessages;
    // Runs one filter, its messages collected and its progress shown; false with failure
    // set when it raised an error.
    const auto run = [&](vtkAlgorithm* filter, const char* stage, double& stageSeconds) {
      stageMessages.watch(filter);
      if (options.progress)
        options.progress->watch(filter, stage);
      const auto start = std::chrono::steady_clock::now();
      filter->Update();
      stageSeconds = seconds(start);
      if (stageMessages.errors.empty())
        return true;
      failure = std::string(stage) + ": " + stageMessages.errors.front();
      return false;
    };
    vtkNew<vtkHTBoundaryPartition> partition;
    partition->SetInputData(0, mesh);
    partition->SetFrame(frame);
    partition->SetFrameRotation(const_cast<double*>(options.frameRotation));
    partition->SetSplitFlatElements(options.splitFlatElements);
    if (options.labels)
    {
      partition->SetMethod(vtkHTBoundaryPartition::UserLabels);
      partition->SetInputData(1, options.labels);
    }
    else if (options.lockedLabels)
      partition->SetInputData(1, options.lockedLabels);
    if (!run(partition, "partition", out.secondsPartition))
      return false;
    vtkNew<vtkHTHarmonicForms> forms;
    forms->SetInputConnection(partition->GetOutputPort(0));
    if (!run(forms, "harmonic forms", out.secondsForms))
      return false;
    vtkNew<vtkHTCuboidMap> cuboid;
    cuboid->SetInputConnection(forms->GetOutputPort());
    cuboid->SetEnforceBijectivity(options.enforceBijectivity);
    cuboid->SetIgnoreMemoryEstimate(options.ignoreMemoryEstimate);
    cuboid->SetOptimizationTimeLimit(options.optimizeTimeLimit);
    if (!run(cuboid, "cuboid map", out.secondsCuboid))
      return false;
    out.volume = vtkUnstructuredGrid::SafeDownCast(cuboid->GetOutputDataObject(0));
    out.cuboid = vtkUnstructuredGrid::SafeDownCast(cuboid->GetOutputDataObject(1));
    out.patches = vtkPolyData::SafeDownCast(partition->GetOutputDataObject(1));
    out.warnings = stageMessages.warnings;
    return true;
  };
  if (options.labels && options.lockedLabels)
  {
    error = "partition: user labels and locked labels exclude each other";
    return false;
  }
  int frame = options.frame;
  std::vector<std::string> alignWarnings;
  if (options.alignTo && options.align != vtkHTAlign::None)
  {
    vtkSmartPointer<vtkPointSet> aligned = alignShape(mesh, options.alignTo, options.align,
      options.referenceLandmarks, options.landmarks, alignWarnings, error);
    if (!aligned)
      return false;
    mesh = vtkUnstructuredGrid::SafeDownCast(aligned);
    frame = vtkHTBoundaryPartition::Aligned;
  }
  const double secondsTetrahedralize = result.secondsTetrahedralize;
  if (!mapInFrame(frame, result, error))
    return false;
  result.warnings.insert(result.warnings.begin(), alignWarnings.begin(), alignWarnings.end());
  result.secondsTetrahedralize = secondsTetrahedralize;

  result.warnings.insert(result.warnings.begin(), messages.warnings.begin(), messages.warnings.end());
  return true;
}

bool writeParameterizeReport(const ParameterizeResult& result, double totalSeconds,
  const std::string& path, std::string& error)
{
  std::ofstream out(path);
  if (!out)
  {
    error = "cannot write '" + path + "'";
    return false;
  }
  vtkFieldData* f = result.volume->GetFieldData();
  vtkDataArray* patchIds = result.patches->GetCellData()->GetArray("PatchId");
  std::vector<double> patchCounts(6, 0.0);
  for (vtkIdType c = 0; patchIds && c < patchIds->GetNumberOfTuples(); ++c)
  {
    const int p = int(patchIds->GetComponent(c, 0));
    if (p >= 0 && p < 6)
      patchCounts[size_t(p)] += 1;
  }
  JsonWriter json(out);
  json.beginObject();
  json.value("vertices", (long long)result.volume->GetNumberOfPoints());
  json.value("tetrahedra", (long long)result.volume->GetNumberOfCells());
  json.value("boundary_triangles", (long long)result.patches->GetNumberOfCells());
  json.array("patch_triangle_counts", patchCounts);
  json.value("tetgen_switches", fieldText(f, "TetGenSwitches"));
  json.value("solver", fieldText(f, "Solver"));
  json.value("negative_cotangent_weights", (long long)field(f, "NegativeWeights"));
  json.value("edges", (long long)field(f, "Edges"));
  json.value("inverted_tetrahedra", (long long)field(f, "InvertedTetrahedra"));
  json.value("inverted_before_repair", (long long)field(f, "InvertedBeforeRepair"));
  json.value("flat_before_repair", (long long)field(f, "FlatBeforeRepair"));
  json.value("mips_mean_before_repair", field(f, "MeanMIPSBeforeRepair"));
  json.value("mips_max_before_repair", field(f, "MaxMIPSBeforeRepair"));
  json.value("min_jacobian_before_repair", field(f, "MinJacobianBeforeRepair"));
  json.value("repair_applied", field(f, "RepairApplied") != 0);
  json.value("repair_kept", field(f, "RepairKept") != 0);
  json.value("bijective", field(f, "Bijective") != 0);
  json.value("map", fieldText(f, "MapKind"));
  json.value("numerically_flat", (long long)field(f, "NumericallyFlat"));
  json.value("flat_threshold", field(f, "FlatThreshold"));
  // Distortion as ../shared/measure/check_distortion.py counts it (MapQuality.h): of the
  // map written, and of the harmonic map before the optimization.
  const auto distortion = [&](const char* name, const std::string& suffix) {
    json.beginObject(name);
    json.value("mips_mean", field(f, ("MIPSMean" + suffix).c_str()));
    json.value("mips_p99", field(f, ("MIPSP99" + suffix).c_str()));
    json.value("mips_max", field(f, ("MIPSMax" + suffix).c_str()));
    json.value("volume_ratio_min", field(f, ("VolumeRatioMin" + suffix).c_str()));
    json.value("volume_ratio_p001", field(f, ("VolumeRatioP001" + suffix).c_str()));
    json.value("numerically_flat", (long long)field(f, ("NumericallyFlat" + suffix).c_str()));
    json.endObject();
  };
  distortion("distortion", "");
  distortion("distortion_harmonic", "Harmonic");
  json.value("optimization_iterations", (long long)field(f, "OptimizationIterations"));
  json.value("boundary_optimization_iterations", (long long)field(f, "BoundaryOptimizationIterations"));
  json.value("optimization_timed_out", field(f, "OptimizationTimedOut") != 0);
  json.value("outside_cuboid_before_repair", (long long)field(f, "OutsideBeforeRepair"));
  json.value("outside_cuboid", (long long)field(f, "OutsideCuboid"));
  json.value("folded_boundary_before_repair", (long long)field(f, "FoldedBoundaryBeforeRepair"));
  json.value("folded_boundary_after_repair", (long long)field(f, "FoldedBoundaryAfterRepair"));
  json.value("borders_repaired", (long long)field(f, "BordersRepaired"));
  json.value("repair_iterations", (long long)field(f, "RepairIterations"));
  json.value("repair_flips", (long long)field(f, "RepairFlips"));
  json.value("non_positive_before_refinement", (long long)field(f, "NonPositiveBeforeRefinement"));
  json.value("repair_refine_rounds", (long long)field(f, "RepairRefineRounds"));
  json.value("repair_refine_rounds_tried", (long long)field(f, "RepairRefineRoundsTried"));
  json.value("repair_refined_tets", (long long)field(f, "RepairRefinedTets"));
  json.value("repair_refined_vertices", (long long)field(f, "RepairRefinedVertices"));
  json.value("flat_tetrahedra", (long long)field(f, "FlatTetrahedra"));
  json.value("flat_by_construction", (long long)field(f, "FlatByConstruction"));
  json.value("flat_elements_before_split", (long long)field(f, "FlatElementsBefore"));
  json.value("forced_folds_before_split", (long long)field(f, "ForcedFoldsBefore"));
  json.value("flat_split_new_vertices", (long long)field(f, "FlatSplitNewVertices"));
  json.value("min_jacobian", field(f, "MinJacobian"));
  json.value("mean_jacobian", field(f, "MeanJacobian"));
  json.value("mips_min", field(f, "MinMIPS"));
  json.value("mips_mean", field(f, "MeanMIPS"));
  json.value("mips_max", field(f, "MaxMIPS"));
  json.array("scales", { field(f, "Scales", 0), field(f, "Scales", 1), field(f, "Scales", 2) });
  json.value("orthogonality_energy", field(f, "OrthogonalityEnergy"));
  json.value("orthogonality_energy_unit_scales", field(f, "OrthogonalityEnergyUnitScales"));
  json.array("u_range", { field(f, "Range_u", 0), field(f, "Range_u", 1) });
  json.array("v_range", { field(f, "Range_v", 0), field(f, "Range_v", 1) });
  json.array("w_range", { field(f, "Range_w", 0), field(f, "Range_w", 1) });
  json.value("patch_error", field(f, "PatchError"));
  json.value("closure_error", field(f, "ClosureError"));
  json.array("residuals", { field(f, "Residual_u"), field(f, "Residual_v"), field(f, "Residual_w") });
  json.value("layout_corners", (long long)field(f, "LayoutCorners"));
  {
    // The partition's figures, from the field data of its boundary output.
    vtkFieldData* p = result.patches->GetFieldData();
    json.beginObject("partition");
    json.value("method", fieldText(p, "PartitionMethod"));
    json.value("valid", field(p, "LayoutValid") == 1.0);
    json.beginObject("rules");
    for (int rule = 0; rule < ht::CubeLayoutRuleCount; ++rule)
    {
      const std::string name = ht::cubeLayoutRuleName(rule);
      json.value(name, field(p, ("LayoutRule_" + name).c_str()) == 1.0);
    }
    json.endObject();
    json.value("fidelity", field(p, "PartitionFidelity"));
    json.value("energy", field(p, "PartitionEnergy"));
    json.value("border_edges", (long long)field(p, "LayoutBorderEdges"));
    json.value("corners", (long long)field(p, "LayoutCorners"));
    json.value("locked_triangles", (long long)field(p, "LockedTriangles"));
    std::vector<double> areas, frame;
    for (int patch = 0; patch < ht::PatchCount; ++patch)
      areas.push_back(field(p, ("PatchArea_" + std::string(ht::patchName(patch))).c_str()));
    for (int k = 0; k < 9; ++k)
      frame.push_back(field(p, "PartitionFrame", k));
    json.array("patch_area", areas);
    json.array("frame", frame);
    if (vtkDataArray* turns = p->GetArray("FrameSearchTurns"))
    {
      // The frame search's candidates: turns about the principal axes and their scores.
      json.beginObject("frame_search");
      std::vector<double> turn, before, after;
      for (vtkIdType c = 0; c < turns->GetNumberOfTuples(); ++c)
      {
        for (int k = 0; k < 3; ++k)
          turn.push_back(turns->GetComponent(c, k));
        before.push_back(field(p, "FrameSearchInverted", int(c)));
        after.push_back(field(p, "FrameSearchRepaired", int(c)));
      }
      json.array("turns_deg", turn);
      json.array("inverted_plus_outside_before_repair", before);
      json.array("inverted_plus_outside_after_repair", after);
      json.value("choice", (long long)field(p, "FrameSearchChoice"));
      json.value("seconds", field(p, "FrameSearchSeconds"));
      json.endObject();
    }
    json.endObject();
  }
  json.value("self_intersections_found", (long long)field(f, "SelfIntersectionsFound"));
  json.value("self_intersections_left", (long long)field(f, "SelfIntersectionsLeft"));
  json.value("repair_hausdorff_distance", field(f, "RepairHausdorffDistance"));
  json.value("dropped_components", (long long)field(f, "DroppedComponents"));
  json.value("short_edges_collapsed", (long long)field(f, "ShortEdgesCollapsed"));
  json.beginObject("timings_s");
  json.value("tetrahedralize", result.secondsTetrahedralize);
  json.value("partition", result.secondsPartition);
  json.value("partition_labelling", field(result.patches->GetFieldData(), "PartitionLabellingSeconds"));
  json.value("partition_flat_split", field(result.patches->GetFieldData(), "FlatSplitSeconds"));
  json.value("assemble", field(f, "AssemblySeconds"));
  json.value("solve_u", field(f, "SolveSeconds_u"));
  json.value("solve_v", field(f, "SolveSeconds_v"));
  json.value("solve_w", field(f, "SolveSeconds_w"));
  json.value("forms_stage", result.secondsForms);
  json.value("scale", field(f, "ScaleSeconds"));
  json.value("integrate", field(f, "IntegrateSeconds"));
  json.value("repair", field(f, "RepairSeconds"));
  json.value("repair_boundary", field(f, "RepairBoundarySeconds"));
  json.value("repair_boundary_optimize", field(f, "RepairBoundaryOptimizeSeconds"));
  json.value("repair_follow", field(f, "RepairFollowSeconds"));
  json.value("repair_flips", field(f, "RepairFlipSeconds"));
  json.value("repair_refine", field(f, "RepairRefineSeconds"));
  json.value("repair_optimize", field(f, "OptimizationSeconds"));
  json.value("cuboid_stage", result.secondsCuboid);
  json.value("total", totalSeconds);
  json.endObject();
  json.endObject();
  return bool(out);
}
