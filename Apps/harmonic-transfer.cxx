// harmonic-transfer: the command-line driver.
//   harmonic-transfer parameterize --input SURFACE --output DIR [options]
#include "Bench.h"
#include "CommandLine.h"
#include "Pipeline.h"
#include "ProgressLine.h"
#include "SurfaceIO.h"

#include "vtkCellData.h"
#include "vtkCallbackCommand.h"
#include "vtkFieldData.h"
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
  "\n"
  "  transfer --source S --structure I --target T --output DIR [--frames N]\n"
  "           [--arap-iterations K] [--arap-weight W] [--target-vertices N]\n"
  "           [--ignore-memory-estimate]\n"
  "      Carries the surface I inside S into T through the two cuboid maps (S and T:\n"
  "      surfaces, which are parameterized first, or volume.vtu files written by\n"
  "      parameterize), refines it as rigidly as possible and writes DIR/structure.vtp,\n"
  "      DIR/morph.pvd (N frames of the morphing solid's surface and the structure) and\n"
  "      DIR/report.json.\n"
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

int parameterizeCommand(int argc, char** argv)
{
  CommandLine args({ "input", "output", "target-vertices", "max-volume", "radius-edge", "min-dihedral", "frame", "patches",
                     "tetgen-time-limit", "frame-rotation", "locked-patches", "map", "optimize-time-limit" },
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
    !args.number("optimize-time-limit", options.optimizeTimeLimit, error))
    return fail(error);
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
  const std::string frame =
    args.text("frame", args.has("frame-rotation") ? "rotation" : "principal");
  if (frame == "auto")
    return fail("--frame auto is gone: the map is made one to one in the frame given "
                "(principal by default); --frame search is the explicit search");
  if (frame != "principal" && frame != "world" && frame != "rotation" && frame != "search")
    return fail("--frame must be 'principal', 'world', 'rotation' or 'search'");
  options.frame = frame == "world" ? 1 : frame == "rotation" ? 2 : frame == "search" ? 3 : 0;
  if (frame == "rotation" && !args.has("frame-rotation"))
    return fail("--frame rotation needs --frame-rotation X,Y,Z (degrees)");
  if (frame != "rotation" && args.has("frame-rotation"))
    return fail("--frame-rotation goes with --frame rotation, not --frame " + frame);
  if (args.has("frame-rotation") && !parseAngles(args.text("frame-rotation"), options.frameRotation))
    return fail("--frame-rotation expects three angles in degrees as X,Y,Z, got '" +
      args.text("frame-rotation") + "'");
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
// A parameterized mesh: a volume.vtu from `parameterize` is used as it is; anything else
// is parameterized now.
vtkSmartPointer<vtkUnstructuredGrid> parameterizedMesh(const std::string& path,
  const ParameterizeOptions& options, double& seconds, std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  vtkSmartPointer<vtkDataObject> data = readMesh(path, error);
  if (!data)
    return nullptr;
  auto* grid = vtkUnstructuredGrid::SafeDownCast(data);
  if (grid && grid->GetPointData()->GetArray("UVW"))
  {
    seconds = 0;
    return grid;
  }
  vtkSmartPointer<vtkUnstructuredGrid> tets;
  if (grid && grid->IsHomogeneous() && grid->GetNumberOfCells() > 0 && grid->GetCellType(0) == VTK_TETRA)
    tets = grid;
  ParameterizeResult result;
  if (!parameterize(tets ? nullptr : asSurface(data).Get(), tets, options, result, error))
  {
    error = "'" + path + "': " + error;
    return nullptr;
  }
  for (const auto& warning : result.warnings)
    std::cerr << "harmonic-transfer: warning: " << path << ": " << warning << "\n";
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result.volume;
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
                     "arap-weight", "target-vertices" },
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

  const auto start = std::chrono::steady_clock::now();
  vtkSmartPointer<vtkDataObject> structureData = readMesh(args.text("structure"), error);
  if (!structureData)
    return fail(error);
  vtkSmartPointer<vtkPolyData> structure = asSurface(structureData);
  double sourceSeconds = 0, targetSeconds = 0;
  vtkSmartPointer<vtkUnstructuredGrid> source =
    parameterizedMesh(args.text("source"), options, sourceSeconds, error);
  if (!source)
    return fail("source " + error);
  vtkSmartPointer<vtkUnstructuredGrid> target =
    parameterizedMesh(args.text("target"), options, targetSeconds, error);
  if (!target)
    return fail("target " + error);

  Messages messages;
  vtkNew<vtkHTStructureTransfer> transfer;
  messages.watch(transfer);
  progress.watch(transfer, "transfer");
  transfer->SetInputData(0, source);
  transfer->SetInputData(1, target);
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
  morph->SetInputDataObject(0, source);
  morph->SetInputDataObject(1, target);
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
    json.value("source_vertices", (long long)source->GetNumberOfPoints());
    json.value("target_vertices", (long long)target->GetNumberOfPoints());
    json.value("source_inverted_tetrahedra", (long long)fieldOf(source, "InvertedTetrahedra"));
    json.value("target_inverted_tetrahedra", (long long)fieldOf(target, "InvertedTetrahedra"));
    json.value("frames", frames);
    json.beginObject("timings_s");
    json.value("parameterize_source", sourceSeconds);
    json.value("parameterize_target", targetSeconds);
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
