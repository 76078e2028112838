#include "Pipeline.h"

#include "CubeLayout.h"
#include "FieldData.h"
#include "JsonWriter.h"
#include "MessageCollector.h"
#include "ProgressLine.h"
#include "vtkHTAlign.h"
#include "vtkHTBoundaryPartition.h"
#include "vtkHTCuboidMap.h"
#include "vtkHTHarmonicForms.h"
#include "vtkHTTetrahedralize.h"

#include "vtkAlgorithm.h"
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
double seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
    cuboid->SetNewtonSolver(options.newtonSolver);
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
  json.value("negative_cotangent_weights", (long long)fieldNumber(f, "NegativeWeights"));
  json.value("edges", (long long)fieldNumber(f, "Edges"));
  json.value("inverted_tetrahedra", (long long)fieldNumber(f, "InvertedTetrahedra"));
  json.value("inverted_before_repair", (long long)fieldNumber(f, "InvertedBeforeRepair"));
  json.value("flat_before_repair", (long long)fieldNumber(f, "FlatBeforeRepair"));
  json.value("mips_mean_before_repair", fieldNumber(f, "MeanMIPSBeforeRepair"));
  json.value("mips_max_before_repair", fieldNumber(f, "MaxMIPSBeforeRepair"));
  json.value("min_jacobian_before_repair", fieldNumber(f, "MinJacobianBeforeRepair"));
  json.value("repair_applied", fieldNumber(f, "RepairApplied") != 0);
  json.value("repair_kept", fieldNumber(f, "RepairKept") != 0);
  json.value("bijective", fieldNumber(f, "Bijective") != 0);
  json.value("map", fieldText(f, "MapKind"));
  json.value("numerically_flat", (long long)fieldNumber(f, "NumericallyFlat"));
  json.value("flat_threshold", fieldNumber(f, "FlatThreshold"));
  // Distortion as ../shared/measure/check_distortion.py counts it (MapQuality.h): of the
  // map written, and of the harmonic map before the optimization.
  const auto distortion = [&](const char* name, const std::string& suffix) {
    json.beginObject(name);
    json.value("mips_mean", fieldNumber(f, ("MIPSMean" + suffix).c_str()));
    json.value("mips_p99", fieldNumber(f, ("MIPSP99" + suffix).c_str()));
    json.value("mips_max", fieldNumber(f, ("MIPSMax" + suffix).c_str()));
    json.value("volume_ratio_min", fieldNumber(f, ("VolumeRatioMin" + suffix).c_str()));
    json.value("volume_ratio_p001", fieldNumber(f, ("VolumeRatioP001" + suffix).c_str()));
    json.value("numerically_flat", (long long)fieldNumber(f, ("NumericallyFlat" + suffix).c_str()));
    json.endObject();
  };
  distortion("distortion", "");
  distortion("distortion_harmonic", "Harmonic");
  json.value("optimization_iterations", (long long)fieldNumber(f, "OptimizationIterations"));
  json.value("boundary_optimization_iterations", (long long)fieldNumber(f, "BoundaryOptimizationIterations"));
  json.value("optimization_timed_out", fieldNumber(f, "OptimizationTimedOut") != 0);
  json.value("outside_cuboid_before_repair", (long long)fieldNumber(f, "OutsideBeforeRepair"));
  json.value("outside_cuboid", (long long)fieldNumber(f, "OutsideCuboid"));
  json.value("folded_boundary_before_repair", (long long)fieldNumber(f, "FoldedBoundaryBeforeRepair"));
  json.value("folded_boundary_after_repair", (long long)fieldNumber(f, "FoldedBoundaryAfterRepair"));
  json.value("borders_repaired", (long long)fieldNumber(f, "BordersRepaired"));
  json.value("repair_iterations", (long long)fieldNumber(f, "RepairIterations"));
  json.value("repair_flips", (long long)fieldNumber(f, "RepairFlips"));
  json.value("non_positive_before_refinement", (long long)fieldNumber(f, "NonPositiveBeforeRefinement"));
  json.value("repair_refine_rounds", (long long)fieldNumber(f, "RepairRefineRounds"));
  json.value("repair_refine_rounds_tried", (long long)fieldNumber(f, "RepairRefineRoundsTried"));
  json.value("repair_refined_tets", (long long)fieldNumber(f, "RepairRefinedTets"));
  json.value("repair_refined_vertices", (long long)fieldNumber(f, "RepairRefinedVertices"));
  json.value("repair_local_rounds", (long long)fieldNumber(f, "RepairLocalRounds"));
  json.value("repair_local_rounds_tried", (long long)fieldNumber(f, "RepairLocalRoundsTried"));
  json.value("repair_local_tets", (long long)fieldNumber(f, "RepairLocalTets"));
  json.value("repair_pressed_tets", (long long)fieldNumber(f, "RepairPressedTets"));
  json.value("repair_pressed_region_tets", (long long)fieldNumber(f, "RepairPressedRegionTets"));
  json.value("repair_pressed_iterations", (long long)fieldNumber(f, "RepairPressedIterations"));
  json.value("repair_flip_checks", (long long)fieldNumber(f, "RepairFlipChecks"));
  json.value("repair_factorizations", (long long)fieldNumber(f, "RepairFactorizations"));
  json.value("repair_conjugate_gradients", (long long)fieldNumber(f, "RepairConjugateGradients"));
  json.value("repair_amg_setups", (long long)fieldNumber(f, "RepairAmgSetups"));
  json.value("repair_amg_unconverged", (long long)fieldNumber(f, "RepairAmgUnconverged"));
  json.value("repair_flip_check_stops", (long long)fieldNumber(f, "RepairFlipCheckStops"));
  json.value("flat_tetrahedra", (long long)fieldNumber(f, "FlatTetrahedra"));
  json.value("flat_by_construction", (long long)fieldNumber(f, "FlatByConstruction"));
  json.value("flat_elements_before_split", (long long)fieldNumber(f, "FlatElementsBefore"));
  json.value("forced_folds_before_split", (long long)fieldNumber(f, "ForcedFoldsBefore"));
  json.value("flat_split_new_vertices", (long long)fieldNumber(f, "FlatSplitNewVertices"));
  json.value("min_jacobian", fieldNumber(f, "MinJacobian"));
  json.value("mean_jacobian", fieldNumber(f, "MeanJacobian"));
  json.value("mips_min", fieldNumber(f, "MinMIPS"));
  json.value("mips_mean", fieldNumber(f, "MeanMIPS"));
  json.value("mips_max", fieldNumber(f, "MaxMIPS"));
  json.array("scales", { fieldNumber(f, "Scales", 0), fieldNumber(f, "Scales", 1), fieldNumber(f, "Scales", 2) });
  json.value("orthogonality_energy", fieldNumber(f, "OrthogonalityEnergy"));
  json.value("orthogonality_energy_unit_scales", fieldNumber(f, "OrthogonalityEnergyUnitScales"));
  json.array("u_range", { fieldNumber(f, "Range_u", 0), fieldNumber(f, "Range_u", 1) });
  json.array("v_range", { fieldNumber(f, "Range_v", 0), fieldNumber(f, "Range_v", 1) });
  json.array("w_range", { fieldNumber(f, "Range_w", 0), fieldNumber(f, "Range_w", 1) });
  json.value("patch_error", fieldNumber(f, "PatchError"));
  json.value("closure_error", fieldNumber(f, "ClosureError"));
  json.array("residuals", { fieldNumber(f, "Residual_u"), fieldNumber(f, "Residual_v"), fieldNumber(f, "Residual_w") });
  json.value("layout_corners", (long long)fieldNumber(f, "LayoutCorners"));
  {
    // The partition's figures, from the field data of its boundary output.
    vtkFieldData* p = result.patches->GetFieldData();
    json.beginObject("partition");
    json.value("method", fieldText(p, "PartitionMethod"));
    json.value("valid", fieldNumber(p, "LayoutValid") == 1.0);
    json.beginObject("rules");
    for (int rule = 0; rule < ht::CubeLayoutRuleCount; ++rule)
    {
      const std::string name = ht::cubeLayoutRuleName(rule);
      json.value(name, fieldNumber(p, ("LayoutRule_" + name).c_str()) == 1.0);
    }
    json.endObject();
    json.value("fidelity", fieldNumber(p, "PartitionFidelity"));
    json.value("energy", fieldNumber(p, "PartitionEnergy"));
    json.value("border_edges", (long long)fieldNumber(p, "LayoutBorderEdges"));
    json.value("corners", (long long)fieldNumber(p, "LayoutCorners"));
    json.value("locked_triangles", (long long)fieldNumber(p, "LockedTriangles"));
    json.value("necks_found", (long long)fieldNumber(p, "PartitionNecksFound"));
    json.value("necks_left", (long long)fieldNumber(p, "PartitionNecksLeft"));
    json.value("neck_triangles_moved", (long long)fieldNumber(p, "PartitionNeckTrianglesMoved"));
    std::vector<double> areas, frame;
    for (int patch = 0; patch < ht::PatchCount; ++patch)
      areas.push_back(fieldNumber(p, ("PatchArea_" + std::string(ht::patchName(patch))).c_str()));
    for (int k = 0; k < 9; ++k)
      frame.push_back(fieldNumber(p, "PartitionFrame", k));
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
        before.push_back(fieldNumber(p, "FrameSearchInverted", int(c)));
        after.push_back(fieldNumber(p, "FrameSearchRepaired", int(c)));
      }
      json.array("turns_deg", turn);
      json.array("inverted_plus_outside_before_repair", before);
      json.array("inverted_plus_outside_after_repair", after);
      json.value("choice", (long long)fieldNumber(p, "FrameSearchChoice"));
      json.value("seconds", fieldNumber(p, "FrameSearchSeconds"));
      json.endObject();
    }
    json.endObject();
  }
  json.value("self_intersections_found", (long long)fieldNumber(f, "SelfIntersectionsFound"));
  json.value("self_intersections_left", (long long)fieldNumber(f, "SelfIntersectionsLeft"));
  json.value("repair_hausdorff_distance", fieldNumber(f, "RepairHausdorffDistance"));
  json.value("dropped_components", (long long)fieldNumber(f, "DroppedComponents"));
  json.value("short_edges_collapsed", (long long)fieldNumber(f, "ShortEdgesCollapsed"));
  json.beginObject("timings_s");
  json.value("tetrahedralize", result.secondsTetrahedralize);
  json.value("partition", result.secondsPartition);
  json.value("partition_labelling", fieldNumber(result.patches->GetFieldData(), "PartitionLabellingSeconds"));
  json.value("partition_flat_split", fieldNumber(result.patches->GetFieldData(), "FlatSplitSeconds"));
  json.value("assemble", fieldNumber(f, "AssemblySeconds"));
  json.value("solve_u", fieldNumber(f, "SolveSeconds_u"));
  json.value("solve_v", fieldNumber(f, "SolveSeconds_v"));
  json.value("solve_w", fieldNumber(f, "SolveSeconds_w"));
  json.value("forms_stage", result.secondsForms);
  json.value("scale", fieldNumber(f, "ScaleSeconds"));
  json.value("integrate", fieldNumber(f, "IntegrateSeconds"));
  json.value("repair", fieldNumber(f, "RepairSeconds"));
  json.value("repair_boundary", fieldNumber(f, "RepairBoundarySeconds"));
  json.value("repair_boundary_optimize", fieldNumber(f, "RepairBoundaryOptimizeSeconds"));
  json.value("repair_follow", fieldNumber(f, "RepairFollowSeconds"));
  json.value("repair_flips", fieldNumber(f, "RepairFlipSeconds"));
  json.value("repair_refine", fieldNumber(f, "RepairRefineSeconds"));
  json.value("repair_local", fieldNumber(f, "RepairLocalSeconds"));
  json.value("repair_pressed", fieldNumber(f, "RepairPressedSeconds"));
  json.value("repair_optimize", fieldNumber(f, "OptimizationSeconds"));
  json.value("cuboid_stage", result.secondsCuboid);
  json.value("total", totalSeconds);
  json.endObject();
  json.endObject();
  return bool(out);
}
