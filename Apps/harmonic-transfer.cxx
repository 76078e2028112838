// harmonic-transfer: the command-line driver.
//   harmonic-transfer parameterize --input SURFACE --output DIR [options]
#include "Bench.h"
#include "CommandLine.h"
#include "Pipeline.h"
#include "ProgressLine.h"
#include "SurfaceIO.h"

#include "Alignment.h"
#include "vtkCellData.h"
#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkVariant.h"
#include "vtkCallbackCommand.h"
#include "vtkFieldData.h"
#include "vtkHTAlign.h"
#include "vtkHTMorph.h"
#include "vtkHTStructureTransfer.h"
#include "JsonWriter.h"
#include "vtkIntArray.h"
#include "vtkLogger.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
const char* const kUsage =
  "usage: harmonic-transfer <command> [options]\n"
  "\n"
  "commands:\n"
  "  parameterize --input SURFACE --output DIR [--target-vertices N] [--max-volume V]\n"
  "               [--radius-edge R] [--min-dihedral DEG] [--no-preserve-surface]\n"
  "               [--frame principal|world|rotation|search] [--frame-rotation X,Y,Z]\n"
  "               [--patches FILE | --locked-patches FILE] [--largest-component]\n"
  "               [--repair-self-intersections]\n"
  "               [--no-self-intersection-check] [--tetgen-time-limit SECONDS]\n"
  "               [--short-edge-fraction F]\n"
  "               [--map optimized|harmonic] [--optimize-time-limit SECONDS]\n"
  "               [--no-flat-split] [--ignore-memory-estimate]\n"
  "      Tetrahedralizes a closed genus-0 surface (.obj .stl .ply .vtp .vtk, or a .vtu of\n"
  "      tetrahedra), partitions its boundary into six patches and computes the cuboid\n"
  "      map. Writes DIR/volume.vtu, DIR/cuboid.vtu, DIR/patches.vtp and DIR/report.json.\n"
  "      --frame: the cuboid axes u, v, w (front = +u, left = +v, top = +w): the shape's\n"
  "      principal axes matched to x, y, z, the world axes, or the world axes\n"
  "      turned by --frame-rotation X,Y,Z: degrees about x, y, z as in ParaView's\n"
  "      Transform filter (Rz Rx Ry); given alone it implies --frame rotation. search:\n"
  "      the principal axes and 11 turns of them, each partitioned and solved, and the\n"
  "      one whose map the repair leaves with the fewest inverted tets wins (about 13\n"
  "      solves; an explicit choice: it changes the layout). Default: principal.\n"
  "      --map: optimized (the default) makes the harmonic map one to one and removes\n"
  "      its squeeze by a foldover-free optimization in the layout given; harmonic\n"
  "      keeps the paper's map as solved (--no-bijectivity-repair is the same).\n"
  "      --optimize-time-limit: seconds the optimization may take (default: none); then\n"
  "      the map is kept as far as it got, and report.json says so.\n"
  "      --patches FILE: user labels, a .txt with one label 0..5 per input triangle\n"
  "      (front back left right top bottom) or a surface file with a PatchId cell array.\n"
  "      --locked-patches FILE: labels the automatic partition must keep, a .txt with one\n"
  "      label per input triangle (-1 free, 0..5 locked) or a surface file with a\n"
  "      LockedPatchId cell array.\n"
  "      --ignore-memory-estimate: mesh even when the estimated peak memory of the size\n"
  "      asked for exceeds the memory available (refused by default, with both figures).\n"
  "      --short-edge-fraction F: edges shorter than F times the mean edge length are\n"
  "      collapsed to their midpoints before meshing, where the surface stays closed and\n"
  "      no triangle turns over (default 0.01; 0 keeps the surface as given).\n"
  "\n"
  "  transfer --source S --structure I --target T --output DIR [--frames N]\n"
  "           [--arap-iterations K] [--arap-weight W] [--target-vertices N]\n"
  "           [--map optimized|harmonic] [--ignore-memory-estimate]\n"
  "           [--align none|moments|icp|landmarks] [--source-landmarks F --target-landmarks F]\n"
  "           [--frame principal|world|rotation|search] [--frame-rotation X,Y,Z]\n"
  "           [--source-frame ... --source-frame-rotation X,Y,Z] [--target-frame ...\n"
  "           --target-frame-rotation X,Y,Z] [--source-patches F | --source-locked-patches F]\n"
  "           [--target-patches F | --target-locked-patches F]\n"
  "      Carries the surface I inside S into T through the two cuboid maps (S and T:\n"
  "      surfaces, which are parameterized first, or volume.vtu files written by\n"
  "      parameterize), refines it as rigidly as possible and writes DIR/structure.vtp,\n"
  "      DIR/morph.pvd (N frames of the morphing solid's surface and the structure) and\n"
  "      DIR/report.json (with \"correspondence\": the alignment, both frames, their angle).\n"
  "      The two layouts must correspond (front onto front): S gets its frame by --frame\n"
  "      (as in parameterize; default principal), and T is brought onto S by a similarity\n"
  "      before its layout is chosen, so that T's frame is S's carried over (the map itself\n"
  "      is computed on T where it is). --align: icp (the default: VTK's ICP in similarity\n"
  "      mode, started from the moments' rotations and from T's own pose, the closest fit\n"
  "      kept), moments (principal axes, signs by the third moments), landmarks (the\n"
  "      least-squares similarity of corresponding points: F a .csv of x,y,z lines or a\n"
  "      mesh file's points, the same points in the same order on both), or none (each\n"
  "      shape gets its frame by the same --frame rule on its own; --target-frame... then\n"
  "      sets T's by hand). Frames more than 5 degrees apart after alignment are a warning.\n"
  "      --source-/--target-patches, -locked-patches: labels for one shape, as in\n"
  "      parameterize. A volume.vtu keeps its frame and labels; it is only checked.\n"
  "\n"
  "  bench --input SURFACE --output FILE.json [--target-vertices N] [--repeat R]\n"
  "        [--structure I --target T]\n"
  "      Times every stage R times (min and median), TetGen alone as the yardstick, and\n"
  "      the transfer of I into T when given; peak resident memory. See bench/run.sh.\n";

int fail(const std::string& message)
{
  std::cerr << "harmonic-transfer: error: " << message << "\n";
  return 1;
}

// Files are written under temporary names and renamed together at the end, so a failed
// run leaves nothing half-written in the output directory.
class OutputDirectory
{
public:
  explicit OutputDirectory(fs::path dir)
    : Dir(std::move(dir))
  {
  }
  ~OutputDirectory()
  {
    for (const auto& file : this->Pending)
    {
      std::error_code ignored;
      fs::remove(this->temporary(file), ignored);
    }
  }
  bool create(std::string& error)
  {
    std::error_code code;
    fs::create_directories(this->Dir, code);
    if (code)
      error = "cannot create the output directory '" + this->Dir.string() + "': " + code.message();
    return !code;
  }
  // The path to write `file` to now.
  std::string stage(const std::string& file)
  {
    this->Pending.push_back(file);
    return this->temporary(file).string();
  }
  bool commit(std::string& error)
  {
    for (const auto& file : this->Pending)
    {
      std::error_code code;
      fs::rename(this->temporary(file), this->Dir / file, code);
      if (code)
      {
        error = "cannot move " + file + " into place: " + code.message();
        return false;
      }
    }
    this->Pending.clear();
    return true;
  }

private:
  fs::path temporary(const std::string& file) const { return this->Dir / ("." + file + ".partial"); }
  fs::path Dir;
  std::vector<std::string> Pending;
};

// Labels from --patches (arrayName "PatchId") or --locked-patches ("LockedPatchId"): a
// text file with one integer per input triangle, or a surface with the cell array. The
// values are checked by the partition filter, which names the first bad one.
vtkSmartPointer<vtkPolyData> readLabels(const std::string& path, const char* option,
  const char* arrayName, vtkPolyData* surface, std::string& error)
{
  if (path.size() > 4 && path.substr(path.size() - 4) == ".txt")
  {
    std::ifstream in(path);
    if (!in)
    {
      error = "cannot open the " + std::string(option) + " file '" + path + "'";
      return nullptr;
    }
    vtkNew<vtkIntArray> labels;
    labels->SetName(arrayName);
    int label;
    while (in >> label)
      labels->InsertNextValue(label);
    if (!in.eof())
    {
      error = "the " + std::string(option) + " file '" + path + "' has a non-integer entry after " +
        std::to_string(labels->GetNumberOfTuples()) + " labels";
      return nullptr;
    }
    if (labels->GetNumberOfTuples() != surface->GetNumberOfCells())
    {
      error = "the " + std::string(option) + " file has " +
        std::to_string(labels->GetNumberOfTuples()) + " labels for " +
        std::to_string(surface->GetNumberOfCells()) + " input cells";
      return nullptr;
    }
    auto labelled = vtkSmartPointer<vtkPolyData>::New();
    labelled->ShallowCopy(surface);
    labelled->GetCellData()->AddArray(labels);
    return labelled;
  }
  vtkSmartPointer<vtkDataObject> data = readMesh(path, error);
  if (!data)
    return nullptr;
  vtkSmartPointer<vtkPolyData> labelled = asSurface(data);
  if (!labelled->GetCellData()->GetArray(arrayName))
  {
    error = "the " + std::string(option) + " file '" + path + "' has no " + arrayName +
      " cell array";
    return nullptr;
  }
  return labelled;
}

// "a,b,c" as three finite numbers.
bool parseAngles(const std::string& text, double angles[3])
{
  std::istringstream in(text);
  char comma1 = 0, comma2 = 0;
  if (!(in >> angles[0] >> comma1 >> angles[1] >> comma2 >> angles[2]) || comma1 != ',' ||
    comma2 != ',')
    return false;
  in >> std::ws;
  return in.eof() && std::isfinite(angles[0]) && std::isfinite(angles[1]) &&
    std::isfinite(angles[2]);
}

const char* const kFrameNames[] = { "principal", "world", "rotation", "search", "aligned" };

// --<prefix>frame and --<prefix>frame-rotation into options.frame and frameRotation;
// without them the frame of fallback is kept. False with error set on a bad value.
bool parseFrame(const CommandLine& args, const std::string& prefix,
  const ParameterizeOptions& fallback, ParameterizeOptions& options, std::string& error)
{
  const std::string frameKey = prefix + "frame", rotationKey = prefix + "frame-rotation";
  options.frame = fallback.frame;
  std::copy(fallback.frameRotation, fallback.frameRotation + 3, options.frameRotation);
  if (!args.has(frameKey) && !args.has(rotationKey))
    return true;
  const std::string frame = args.text(frameKey, args.has(rotationKey) ? "rotation" : "principal");
  error.clear();
  if (frame == "auto")
    error = "--" + frameKey + " auto is gone: the map is made one to one in the frame given "
            "(principal by default); --frame search is the explicit search";
  else if (frame != "principal" && frame != "world" && frame != "rotation" && frame != "search")
    error = "--" + frameKey + " must be 'principal', 'world', 'rotation' or 'search'";
  else if (frame == "rotation" && !args.has(rotationKey))
    error = "--" + frameKey + " rotation needs --" + rotationKey + " X,Y,Z (degrees)";
  else if (frame != "rotation" && args.has(rotationKey))
    error = "--" + rotationKey + " goes with --" + frameKey + " rotation, not --" + frameKey + " " + frame;
  else if (args.has(rotationKey) && !parseAngles(args.text(rotationKey), options.frameRotation))
    error = "--" + rotationKey + " expects three angles in degrees as X,Y,Z, got '" +
      args.text(rotationKey) + "'";
  options.frame = frame == "world" ? 1 : frame == "rotation" ? 2 : frame == "search" ? 3 : 0;
  return error.empty();
}

int parameterizeCommand(int argc, char** argv)
{
  CommandLine args({ "input", "output", "target-vertices", "max-volume", "radius-edge", "min-dihedral", "frame", "patches",
                     "tetgen-time-limit", "frame-rotation", "locked-patches", "map", "optimize-time-limit",
                     "short-edge-fraction" },
    { "no-preserve-surface", "largest-component", "repair-self-intersections",
      "no-self-intersection-check", "enforce-bijectivity", "no-bijectivity-repair", "no-flat-split",
      "ignore-memory-estimate" });
  std::string error;
  if (!args.parse(argc, argv, 2, error))
    return fail(error + "\n" + kUsage);
  if (!args.has("input") || !args.has("output"))
    return fail(std::string("parameterize needs --input and --output\n") + kUsage);
  ParameterizeOptions options;
  ProgressLine progress;
  options.progress = &progress;
  if (!args.integer("target-vertices", options.targetVertices, error) ||
    !args.number("max-volume", options.maxVolume, error) ||
    !args.number("radius-edge", options.radiusEdgeRatio, error) ||
    !args.number("min-dihedral", options.minDihedralAngle, error) ||
    !args.number("tetgen-time-limit", options.tetgenTimeLimit, error) ||
    !args.number("optimize-time-limit", options.optimizeTimeLimit, error) ||
    !args.number("short-edge-fraction", options.shortEdgeFraction, error))
    return fail(error);
  if (!(options.shortEdgeFraction >= 0 && options.shortEdgeFraction <= 0.5))
    return fail("--short-edge-fraction must be between 0 and 0.5");
  if (!(options.optimizeTimeLimit >= 0))
    return fail("--optimize-time-limit must be at least 0 seconds");
  if (!(options.minDihedralAngle >= 0 && options.minDihedralAngle <= 30))
    return fail("--min-dihedral must be between 0 and 30 degrees");
  options.keepLargestComponent = args.has("largest-component");
  options.repairSelfIntersections = args.has("repair-self-intersections");
  options.checkSelfIntersections = !args.has("no-self-intersection-check");
  // --enforce-bijectivity (the default now) is still accepted.
  const std::string mapKind = args.text("map", args.has("no-bijectivity-repair") ? "harmonic" : "optimized");
  if (mapKind != "optimized" && mapKind != "harmonic")
    return fail("--map must be 'optimized' or 'harmonic'");
  if (mapKind == "optimized" && args.has("no-bijectivity-repair"))
    return fail("--no-bijectivity-repair is --map harmonic; it cannot go with --map optimized");
  options.enforceBijectivity = mapKind == "optimized";
  options.splitFlatElements = !args.has("no-flat-split");
  options.ignoreMemoryEstimate = args.has("ignore-memory-estimate");
  if (options.targetVertices < 0 || options.targetVertices > 100000000)
    return fail("--target-vertices must be between 0 and 100000000");
  options.preserveSurface = !args.has("no-preserve-surface");
  if (!parseFrame(args, "", ParameterizeOptions(), options, error))
    return fail(error);
  if (args.has("patches") && args.has("locked-patches"))
    return fail("--patches (a complete labelling) and --locked-patches exclude each other");

  const auto start = std::chrono::steady_clock::now();
  vtkSmartPointer<vtkDataObject> data = readMesh(args.text("input"), error);
  if (!data)
    return fail(error);
  vtkSmartPointer<vtkUnstructuredGrid> tets;
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(data))
    if (grid->IsHomogeneous() && grid->GetNumberOfCells() > 0 && grid->GetCellType(0) == VTK_TETRA)
      tets = grid;
  vtkSmartPointer<vtkPolyData> surface = tets ? nullptr : asSurface(data);
  if (args.has("patches"))
  {
    if (!surface)
      return fail("--patches needs a surface input, not a tet mesh");
    options.labels = readLabels(args.text("patches"), "--patches", "PatchId", surface, error);
    if (!options.labels)
      return fail(error);
  }
  if (args.has("locked-patches"))
  {
    if (!surface)
      return fail("--locked-patches needs a surface input, not a tet mesh");
    options.lockedLabels =
      readLabels(args.text("locked-patches"), "--locked-patches", "LockedPatchId", surface, error);
    if (!options.lockedLabels)
      return fail(error);
  }

  ParameterizeResult result;
  if (!parameterize(surface, tets, options, result, error))
    return fail(error);
  for (const auto& warning : result.warnings)
    std::cerr << "harmonic-transfer: warning: " << warning << "\n";

  OutputDirectory out(args.text("output"));
  if (!out.create(error) || !writeXml(result.volume, out.stage("volume.vtu"), error) ||
    !writeXml(result.cuboid, out.stage("cuboid.vtu"), error) ||
    !writeXml(result.patches, out.stage("patches.vtp"), error))
    return fail(error);
  const double total =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!writeParameterizeReport(result, total, out.stage("report.json"), error) || !out.commit(error))
    return fail(error);
  std::cout << "parameterized " << result.volume->GetNumberOfPoints() << " vertices, "
            << result.volume->GetNumberOfCells() << " tetrahedra in " << total << " s -> "
            << args.text("output") << "\n";
  return 0;
}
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

// Landmarks: a .csv of x,y,z lines, or any mesh file whose points are taken in order.
vtkSmartPointer<vtkPointSet> readLandmarkFile(const std::string& path, std::string& error)
{
  if (path.size() > 4 && path.substr(path.size() - 4) == ".csv")
  {
    std::ifstream in(path);
    if (!in)
    {
      error = "cannot open the landmark file '" + path + "'";
      return nullptr;
    }
    ht::Points points;
    const ht::Status ok = ht::readLandmarks(in, "'" + path + "'", points);
    if (!ok)
    {
      error = ok.message;
      return nullptr;
    }
    vtkNew<vtkPoints> vtkpoints;
    vtkpoints->SetDataTypeToDouble();
    for (Eigen::Index i = 0; i < points.rows(); ++i)
      vtkpoints->InsertNextPoint(points(i, 0), points(i, 1), points(i, 2));
    auto set = vtkSmartPointer<vtkPolyData>::New();
    set->SetPoints(vtkpoints);
    return set;
  }
  vtkSmartPointer<vtkDataObject> data = readMesh(path, error);
  auto* points = vtkPointSet::SafeDownCast(data);
  if (!points)
  {
    if (data)
      error = "the landmark file '" + path + "' holds no points";
    return nullptr;
  }
  return points;
}

struct Messages
{
  std::vector<std::string> errors, warnings;
  static void callback(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    std::string text = callData ? static_cast<const char*>(callData) : "";
    const size_t marker = text.find("): ");
    if (marker != std::string::npos)
      text = text.substr(marker + 3);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      text.pop_back();
    auto* self = static_cast<Messages*>(clientData);
    (event == vtkCommand::ErrorEvent ? self->errors : self->warnings).push_back(text);
  }
  void watch(vtkObject* object)
  {
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(&Messages::callback);
    command->SetClientData(this);
    object->AddObserver(vtkCommand::ErrorEvent, command);
    object->AddObserver(vtkCommand::WarningEvent, command);
  }
};

double fieldOf(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetComponent(0, 0) : 0.0;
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
  const double sourceSeconds = source.seconds, targetSeconds = target.seconds;
  Messages messages;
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
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (long long frame = 0; frame < frames; ++frame)
  {
    const double t = double(frame) / double(frames - 1);
    progress.show("morph frames", double(frame) / double(frames),
      std::to_string(frame + 1) + " of " + std::to_string(frames));
    morph->UpdateTimeStep(t);
    if (!messages.errors.empty())
      return fail("morph: " + messages.errors.front());
    char name[64];
    std::snprintf(name, sizeof name, "morph_%03lld", frame);
    const std::string solidFile = std::string(name) + "_solid.vtp";
    const std::string structureFile = std::string(name) + "_structure.vtp";
    if (!writeXml(morph->GetOutputDataObject(1), out.stage(solidFile), error) ||
      !writeXml(morph->GetOutputDataObject(2), out.stage(structureFile), error))
      return fail(error);
    pvd << "    <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << solidFile << "\"/>\n"
        << "    <DataSet timestep=\"" << t << "\" part=\"1\" file=\"" << structureFile << "\"/>\n";
  }
  progress.show("morph frames", 1.0, std::to_string(frames) + " of " + std::to_string(frames));
  pvd << "  </Collection>\n</VTKFile>\n";
  {
    std::ofstream file(out.stage("morph.pvd"));
    file << pvd.str();
    if (!file)
      return fail("cannot write morph.pvd");
  }
  const double morphSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - morphStart).count();
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  {
    std::ofstream file(out.stage("report.json"));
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
      const auto values = [](vtkFieldData* fields, const char* name, int count) {
        std::vector<double> out(size_t(count), 0.0);
        vtkDataArray* a = fields->GetArray(name);
        for (int k = 0; a && k < count && k < a->GetNumberOfValues(); ++k)
          out[size_t(k)] = a->GetComponent(k / a->GetNumberOfComponents(), k % a->GetNumberOfComponents());
        return out;
      };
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
      const auto text = [](vtkFieldData* fields, const char* name) {
        vtkAbstractArray* a = fields->GetAbstractArray(name);
        return a && a->GetNumberOfValues() > 0 ? a->GetVariantValue(0).ToString() : std::string();
      };
      json.value("source_partition_method", text(sourceMesh->GetFieldData(), "PartitionMethod"));
      json.value("target_partition_method", text(t, "PartitionMethod"));
      json.value("user_labels_source", text(sourceMesh->GetFieldData(), "PartitionMethod") == "user labels");
      json.value("user_labels_target", text(t, "PartitionMethod") == "user labels");
      json.array("source_frame", values(m, "SourceFrame", 9));
      json.array("target_frame", values(m, "TargetFrame", 9));
      json.array("alignment_rotation", values(m, "AlignmentRotation", 9));
      json.value("alignment_scale", t->GetArray("AlignmentScale") ? fieldOf(targetMesh, "AlignmentScale") : 1.0);
      json.array("alignment_translation", values(t, "AlignmentTranslation", 3));
      json.value("alignment_rms_of_diagonal", fieldOf(targetMesh, "AlignmentRms"));
      json.value("alignment_ambiguity", text(t, "AlignmentAmbiguity"));
      json.value("frames_compared", fieldOf(moved, "FramesCompared") == 1.0);
      json.value("frame_angle_deg", fieldOf(moved, "FrameAngle"));
      json.value("frame_warning_deg", ht::FrameAngleWarningDegrees);
      json.value("frames_agree", fieldOf(moved, "FramesCompared") == 1.0 &&
          fieldOf(moved, "FrameAngle") <= ht::FrameAngleWarningDegrees);
      json.endObject();
    }
    json.beginObject("timings_s");
    json.value("parameterize_source", sourceSeconds);
    json.value("parameterize_target", targetSeconds);
    json.value("align_target", fieldOf(targetMesh, "AlignmentSeconds"));
    json.value("locate", fieldOf(moved, "LocateSeconds"));
    json.value("direct", fieldOf(moved, "DirectSeconds"));
    json.value("arap", fieldOf(moved, "ArapSeconds"));
    json.value("morph", morphSeconds);
    json.value("total", total);
    json.endObject();
    json.endObject();
    if (!file)
      return fail("cannot write report.json");
  }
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
}

int main(int argc, char** argv)
{
  // Messages reach the user through the collectors as single lines, not VTK's window.
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
  {
    std::cout << kUsage;
    return argc < 2 ? 1 : 0;
  }
  const std::string command = argv[1];
  // The memory estimate (MemoryEstimate.h) refuses sizes that cannot fit; an allocation
  // that fails all the same (the estimate ignored, other programs' memory) ends here with
  // a message, the output folder left as it was, rather than in std::terminate.
  try
  {
    if (command == "parameterize")
      return parameterizeCommand(argc, argv);
    if (command == "transfer")
      return transferCommand(argc, argv);
    if (command == "bench")
      return benchCommand(argc, argv);
  }
  catch (const std::bad_alloc&)
  {
    return fail("out of memory (an allocation failed): ask for fewer vertices (--target-vertices)");
  }
  return fail("unknown command '" + command + "'\n" + kUsage);
}
