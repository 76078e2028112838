// harmonic-transfer transfer: a structure carried from a source shape into a target
// through their cuboid maps (vtkHTStructureTransfer), the morph between them (vtkHTMorph),
// written as structure.vtp, morph.pvd with its frames, and report.json.
#include "Alignment.h"
#include "CommandLine.h"
#include "Commands.h"
#include "FieldData.h"
#include "JsonWriter.h"
#include "MessageCollector.h"
#include "Pipeline.h"
#include "ProgressLine.h"
#include "SurfaceIO.h"
#include "vtkHTAlign.h"
#include "vtkHTMorph.h"
#include "vtkHTStructureTransfer.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace
{
const char* const kFrameNames[] = { "principal", "world", "rotation", "search", "aligned" };

// One shape of a transfer as given on the command line.
struct TransferShape
{
  std::string role;                   // "source" or "target": the options' prefix
  std::string path;
  ParameterizeOptions options;
  std::string patches, lockedPatches; // --<role>-patches, --<role>-locked-patches
  bool frameGiven = false;            // --<role>-frame or --<role>-frame-rotation
  bool given = false;                 // a volume.vtu from parameterize: used as it is
  double seconds = 0;
};

// A parameterized mesh: a volume.vtu from `parameterize` is used as it is (its frame and
// labels are fixed); anything else is parameterized now with the shape's options.
vtkSmartPointer<vtkUnstructuredGrid> parameterizedMesh(TransferShape& shape, std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  vtkSmartPointer<vtkDataObject> data = readMesh(shape.path, error);
  if (!data)
    return nullptr;
  auto* grid = vtkUnstructuredGrid::SafeDownCast(data);
  if (grid && grid->GetPointData()->GetArray("UVW"))
  {
    if (shape.frameGiven || !shape.patches.empty() || !shape.lockedPatches.empty())
    {
      error = "'" + shape.path + "' is already parameterized: its frame and labels are fixed; " +
        "give the surface to choose them";
      return nullptr;
    }
    shape.given = true;
    return grid;
  }
  vtkSmartPointer<vtkUnstructuredGrid> tets;
  if (grid && grid->IsHomogeneous() && grid->GetNumberOfCells() > 0 && grid->GetCellType(0) == VTK_TETRA)
    tets = grid;
  vtkSmartPointer<vtkPolyData> surface = tets ? nullptr : asSurface(data);
  const std::string prefix = "--" + shape.role + "-";
  if ((!shape.patches.empty() || !shape.lockedPatches.empty()) && !surface)
  {
    error = prefix + "patches and " + prefix + "locked-patches need a surface, not a tet mesh";
    return nullptr;
  }
  if (!shape.patches.empty())
    shape.options.labels = readLabels(shape.patches, (prefix + "patches").c_str(), "PatchId", surface, error);
  if (!shape.lockedPatches.empty())
    shape.options.lockedLabels = readLabels(shape.lockedPatches, (prefix + "locked-patches").c_str(),
      "LockedPatchId", surface, error);
  if ((!shape.patches.empty() && !shape.options.labels) ||
    (!shape.lockedPatches.empty() && !shape.options.lockedLabels))
    return nullptr;
  ParameterizeResult result;
  if (!parameterize(surface, tets, shape.options, result, error))
  {
    error = "'" + shape.path + "': " + error;
    return nullptr;
  }
  for (const auto& warning : result.warnings)
    std::cerr << "harmonic-transfer: warning: " << shape.path << ": " << warning << "\n";
  shape.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result.volume;
}

double fieldOf(vtkDataObject* data, const char* name)
{
  return fieldNumber(data->GetFieldData(), name);
}

// The morph's frames (morph_NNN_solid.vtp, morph_NNN_structure.vtp) and morph.pvd, the
// collection ParaView plays, staged in out. False with error set on a failure.
bool writeMorphFrames(vtkHTMorph* morph, long long frames, const MessageCollector& messages,
  ProgressLine& progress, OutputDirectory& out, std::string& error)
{
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (long long frame = 0; frame < frames; ++frame)
  {
    const double t = double(frame) / double(frames - 1);
    progress.show("morph frames", double(frame) / double(frames),
      std::to_string(frame + 1) + " of " + std::to_string(frames));
    morph->UpdateTimeStep(t);
    if (!messages.errors.empty())
    {
      error = "morph: " + messages.errors.front();
      return false;
    }
    char name[64];
    std::snprintf(name, sizeof name, "morph_%03lld", frame);
    const std::string solidFile = std::string(name) + "_solid.vtp";
    const std::string structureFile = std::string(name) + "_structure.vtp";
    if (!writeXml(morph->GetOutputDataObject(1), out.stage(solidFile), error) ||
      !writeXml(morph->GetOutputDataObject(2), out.stage(structureFile), error))
      return false;
    pvd << "    <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << solidFile << "\"/>\n"
        << "    <DataSet timestep=\"" << t << "\" part=\"1\" file=\"" << structureFile << "\"/>\n";
  }
  progress.show("morph frames", 1.0, std::to_string(frames) + " of " + std::to_string(frames));
  pvd << "  </Collection>\n</VTKFile>\n";
  {
    std::ofstream file(out.stage("morph.pvd"));
    file << pvd.str();
    if (!file)
    {
      error = "cannot write morph.pvd";
      return false;
    }
  }
  return true;
}

struct TransferTimes
{
  double source = 0, target = 0, morph = 0, total = 0; // seconds
};

// report.json of a transfer: counts, the ARAP energies, the correspondence used (the
// alignment, both frames and their angle after it) and the timings. False when the file
// cannot be written.
bool writeTransferReport(vtkPolyData* moved, vtkUnstructuredGrid* sourceMesh,
  vtkUnstructuredGrid* targetMesh, const TransferShape& source, const TransferShape& target,
  const std::string& alignName, long long frames, const TransferTimes& times,
  const std::string& path)
{
  std::ofstream file(path);
  JsonWriter json(file);
  json.beginObject();
  json.value("structure_vertices", (long long)fieldOf(moved, "StructureVertices"));
  json.value("outside_source", (long long)fieldOf(moved, "OutsideSource"));
  json.value("outside_target", (long long)fieldOf(moved, "OutsideTarget"));
  json.value("arap_iterations", (long long)fieldOf(moved, "ArapIterations"));
  std::vector<double> energies;
  if (vtkDataArray* e = moved->GetFieldData()->GetArray("ArapEnergyPerIteration"))
    for (vtkIdType i = 0; i < e->GetNumberOfTuples(); ++i)
      energies.push_back(e->GetComponent(i, 0));
  json.array("arap_energy", energies);
  json.value("direct_vs_arap_max_displacement", fieldOf(moved, "DirectVsArapMaxDisplacement"));
  json.value("source_vertices", (long long)sourceMesh->GetNumberOfPoints());
  json.value("target_vertices", (long long)targetMesh->GetNumberOfPoints());
  json.value("source_inverted_tetrahedra", (long long)fieldOf(sourceMesh, "InvertedTetrahedra"));
  json.value("target_inverted_tetrahedra", (long long)fieldOf(targetMesh, "InvertedTetrahedra"));
  json.value("frames", frames);
  {
    // The correspondence used: the alignment, both frames and their angle after it.
    vtkFieldData* m = moved->GetFieldData();
    vtkFieldData* t = targetMesh->GetFieldData();
    const auto frameRule = [&](const TransferShape& shape) -> std::string {
      if (shape.given)
        return "given (volume.vtu)";
      if (shape.options.alignTo && shape.options.align != vtkHTAlign::None)
        return "aligned";
      return kFrameNames[shape.options.frame];
    };
    json.beginObject("correspondence");
    json.value("align", alignName);
    json.value("source_frame_rule", frameRule(source));
    json.value("target_frame_rule", frameRule(target));
    json.value("source_partition_method", fieldText(sourceMesh->GetFieldData(), "PartitionMethod"));
    json.value("target_partition_method", fieldText(t, "PartitionMethod"));
    json.value("user_labels_source", fieldText(sourceMesh->GetFieldData(), "PartitionMethod") == "user labels");
    json.value("user_labels_target", fieldText(t, "PartitionMethod") == "user labels");
    json.array("source_frame", fieldNumbers(m, "SourceFrame", 9));
    json.array("target_frame", fieldNumbers(m, "TargetFrame", 9));
    json.array("alignment_rotation", fieldNumbers(m, "AlignmentRotation", 9));
    json.value("alignment_scale", t->GetArray("AlignmentScale") ? fieldOf(targetMesh, "AlignmentScale") : 1.0);
    json.array("alignment_translation", fieldNumbers(t, "AlignmentTranslation", 3));
    json.value("alignment_rms_of_diagonal", fieldOf(targetMesh, "AlignmentRms"));
    json.value("alignment_ambiguity", fieldText(t, "AlignmentAmbiguity"));
    json.value("frames_compared", fieldOf(moved, "FramesCompared") == 1.0);
    json.value("frame_angle_deg", fieldOf(moved, "FrameAngle"));
    json.value("frame_warning_deg", ht::FrameAngleWarningDegrees);
    json.value("frames_agree", fieldOf(moved, "FramesCompared") == 1.0 &&
        fieldOf(moved, "FrameAngle") <= ht::FrameAngleWarningDegrees);
    json.endObject();
  }
  json.beginObject("timings_s");
  json.value("parameterize_source", times.source);
  json.value("parameterize_target", times.target);
  json.value("align_target", fieldOf(targetMesh, "AlignmentSeconds"));
  json.value("locate", fieldOf(moved, "LocateSeconds"));
  json.value("direct", fieldOf(moved, "DirectSeconds"));
  json.value("arap", fieldOf(moved, "ArapSeconds"));
  json.value("morph", times.morph);
  json.value("total", times.total);
  json.endObject();
  json.endObject();
  return bool(file);
}
}

int transferCommand(int argc, char** argv)
{
  CommandLine args({ "source", "structure", "target", "output", "frames", "arap-iterations",
                     "arap-weight", "target-vertices", "map", "align", "frame", "frame-rotation",
                     "source-frame", "source-frame-rotation", "target-frame", "target-frame-rotation",
                     "source-patches", "source-locked-patches", "target-patches",
                     "target-locked-patches", "source-landmarks", "target-landmarks" },
    { "ignore-memory-estimate" });
  std::string error;
  if (!args.parse(argc, argv, 2, error))
    return fail(error + "\n" + kUsage);
  for (const char* required : { "source", "structure", "target", "output" })
    if (!args.has(required))
      return fail(std::string("transfer needs --") + required + "\n" + kUsage);
  long long frames = 11, iterations = 5;
  double weight = 1.0;
  ParameterizeOptions options;
  ProgressLine progress;
  options.progress = &progress;
  if (!args.integer("frames", frames, error) || !args.integer("arap-iterations", iterations, error) ||
    !args.number("arap-weight", weight, error) ||
    !args.integer("target-vertices", options.targetVertices, error))
    return fail(error);
  if (frames < 2 || frames > 10000)
    return fail("--frames must be between 2 and 10000");
  if (iterations < 0 || iterations > 1000)
    return fail("--arap-iterations must be between 0 and 1000");
  if (!(weight > 0))
    return fail("--arap-weight must be positive");
  options.ignoreMemoryEstimate = args.has("ignore-memory-estimate");
  const std::string mapKind = args.text("map", "optimized");
  if (mapKind != "optimized" && mapKind != "harmonic")
    return fail("--map must be 'optimized' or 'harmonic'");
  options.enforceBijectivity = mapKind == "optimized";

  // The correspondence (docs/decisions.md, "The transfer's correspondence"): one frame
  // rule for the pair, the target aligned onto the source before its layout is chosen.
  const std::string alignName = args.text("align", "icp");
  int align = -1;
  for (int method = vtkHTAlign::None; method <= vtkHTAlign::Landmarks; ++method)
    if (alignName == vtkHTAlign::MethodName(method))
      align = method;
  if (align < 0)
    return fail("--align must be 'none', 'moments', 'icp' or 'landmarks'");
  if ((align == vtkHTAlign::Landmarks) != (args.has("source-landmarks") || args.has("target-landmarks")))
    return fail(align == vtkHTAlign::Landmarks
        ? "--align landmarks needs --source-landmarks and --target-landmarks"
        : "--source-landmarks and --target-landmarks go with --align landmarks");
  if (align == vtkHTAlign::Landmarks && !(args.has("source-landmarks") && args.has("target-landmarks")))
    return fail("--align landmarks needs both --source-landmarks and --target-landmarks");
  if (!parseFrame(args, "", options, options, error))
    return fail(error);
  TransferShape source{ "source", args.text("source"), options }, target{ "target", args.text("target"), options };
  for (TransferShape* shape : { &source, &target })
  {
    const std::string prefix = shape->role + "-";
    if (!parseFrame(args, prefix, options, shape->options, error))
      return fail(error);
    shape->frameGiven = args.has(prefix + "frame") || args.has(prefix + "frame-rotation");
    shape->patches = args.text(prefix + "patches");
    shape->lockedPatches = args.text(prefix + "locked-patches");
    if (!shape->patches.empty() && !shape->lockedPatches.empty())
      return fail("--" + prefix + "patches (a complete labelling) and --" + prefix +
        "locked-patches exclude each other");
  }
  if (align != vtkHTAlign::None && target.frameGiven)
    return fail("the target's frame is the source's carried over by --align " + alignName +
      ": --target-frame and --target-frame-rotation go with --align none");
  if (align == vtkHTAlign::None && options.frame == 3 && !target.frameGiven)
    return fail("--frame search chooses a turn on the source alone; with --align none the "
                "target's frame cannot follow it: align the target (--align moments, icp or "
                "landmarks) or give its frame (--target-frame)");

  const auto start = std::chrono::steady_clock::now();
  vtkSmartPointer<vtkDataObject> structureData = readMesh(args.text("structure"), error);
  if (!structureData)
    return fail(error);
  vtkSmartPointer<vtkPolyData> structure = asSurface(structureData);
  vtkSmartPointer<vtkPointSet> sourceLandmarks, targetLandmarks;
  if (align == vtkHTAlign::Landmarks)
  {
    sourceLandmarks = readLandmarkFile(args.text("source-landmarks"), error);
    if (!sourceLandmarks)
      return fail(error);
    targetLandmarks = readLandmarkFile(args.text("target-landmarks"), error);
    if (!targetLandmarks)
      return fail(error);
    ht::Similarity check;
    ht::Points a(sourceLandmarks->GetNumberOfPoints(), 3), b(targetLandmarks->GetNumberOfPoints(), 3);
    for (vtkIdType i = 0; i < a.rows(); ++i)
      sourceLandmarks->GetPoint(i, &a(i, 0));
    for (vtkIdType i = 0; i < b.rows(); ++i)
      targetLandmarks->GetPoint(i, &b(i, 0));
    const ht::Status ok = ht::similarityFromLandmarks(a, b, check); // the checks are symmetric
    if (!ok) // refused before any shape is parameterized; first: the source's
      return fail("--source-landmarks / --target-landmarks: " + ok.message);
  }
  vtkSmartPointer<vtkUnstructuredGrid> sourceMesh = parameterizedMesh(source, error);
  if (!sourceMesh)
    return fail("source " + error);
  if (align != vtkHTAlign::None)
  {
    target.options.alignTo = sourceMesh;
    target.options.align = align;
    target.options.referenceLandmarks = sourceLandmarks;
    target.options.landmarks = targetLandmarks;
  }
  vtkSmartPointer<vtkUnstructuredGrid> targetMesh = parameterizedMesh(target, error);
  if (!targetMesh)
    return fail("target " + error);
  if (target.given && align != vtkHTAlign::None)
  {
    // Its layout is fixed: the alignment only serves the check of the two frames.
    std::vector<std::string> warnings;
    vtkSmartPointer<vtkPointSet> aligned =
      alignShape(targetMesh, sourceMesh, align, sourceLandmarks, targetLandmarks, warnings, error);
    if (!aligned)
      return fail("target: " + error);
    for (const auto& warning : warnings)
      std::cerr << "harmonic-transfer: warning: " << target.path << ": " << warning << "\n";
    targetMesh = vtkUnstructuredGrid::SafeDownCast(aligned);
  }
  MessageCollector messages;
  vtkNew<vtkHTStructureTransfer> transfer;
  messages.watch(transfer);
  progress.watch(transfer, "transfer");
  transfer->SetInputData(0, sourceMesh);
  transfer->SetInputData(1, targetMesh);
  transfer->SetInputData(2, structure);
  transfer->SetArapIterations(int(iterations));
  transfer->SetArapPositionalWeight(weight);
  transfer->Update();
  if (!messages.errors.empty())
    return fail("transfer: " + messages.errors.front());
  vtkPolyData* moved = vtkPolyData::SafeDownCast(transfer->GetOutputDataObject(0));

  const auto morphStart = std::chrono::steady_clock::now();
  OutputDirectory out(args.text("output"));
  if (!out.create(error) || !writeXml(moved, out.stage("structure.vtp"), error))
    return fail(error);
  vtkNew<vtkHTMorph> morph;
  messages.watch(morph);
  morph->SetInputDataObject(0, sourceMesh);
  morph->SetInputDataObject(1, targetMesh);
  morph->SetInputConnection(2, transfer->GetOutputPort());
  morph->SetNumberOfFrames(int(frames));
  if (!writeMorphFrames(morph, frames, messages, progress, out, error))
    return fail(error);
  const double morphSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - morphStart).count();
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const TransferTimes times{ source.seconds, target.seconds, morphSeconds, total };
  if (!writeTransferReport(moved, sourceMesh, targetMesh, source, target, alignName, frames, times,
        out.stage("report.json")))
    return fail("cannot write report.json");
  if (!out.commit(error))
    return fail(error);
  for (const auto& warning : messages.warnings)
    if (warning.rfind("Morph: the source's and the target's frames", 0) != 0) // the transfer said it
      std::cerr << "harmonic-transfer: warning: " << warning << "\n";
  std::cout << "transferred " << moved->GetNumberOfPoints() << " structure vertices ("
            << fieldOf(moved, "OutsideSource") << " outside the source, "
            << fieldOf(moved, "OutsideTarget") << " not located in the target) in " << total
            << " s -> " << args.text("output") << "\n";
  return 0;
}
