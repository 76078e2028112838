// harmonic-transfer parameterize: one shape tetrahedralized, partitioned and mapped onto
// the cuboid (Pipeline.h), written as volume.vtu, cuboid.vtu, patches.vtp and report.json.
#include "CommandLine.h"
#include "Commands.h"
#include "Pipeline.h"
#include "ProgressLine.h"
#include "SurfaceIO.h"

#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

namespace
{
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
}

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
                     "short-edge-fraction", "newton-solver" },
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
  const std::string newtonSolver = args.text("newton-solver", "automatic");
  if (newtonSolver != "automatic" && newtonSolver != "direct" && newtonSolver != "amg")
    return fail("--newton-solver must be 'automatic', 'direct' or 'amg'");
  options.newtonSolver = newtonSolver == "direct" ? 1 : newtonSolver == "amg" ? 2 : 0;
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
