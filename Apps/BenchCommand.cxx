// harmonic-transfer bench: times every stage of the pipeline on one mesh at one size,
// repeatedly (min and median), TetGen alone as the yardstick, and the transfer when asked;
// writes the figures as JSON (bench/run.sh, BENCHMARKS.md).
#include "CommandLine.h"
#include "Commands.h"
#include "FieldData.h"
#include "JsonWriter.h"
#include "Pipeline.h"
#include "SurfaceIO.h"
#include "Tetrahedralize.h"
#include "vtkHTAlign.h"
#include "vtkHTStructureTransfer.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

namespace
{
struct Samples
{
  std::map<std::string, std::vector<double>> seconds;
  void add(const std::string& stage, double s) { this->seconds[stage].push_back(s); }
};

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

double field(vtkDataObject* data, const char* name)
{
  return fieldNumber(data->GetFieldData(), name);
}

double peakResidentMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // kilobytes on Linux
}

ht::SurfaceMesh coreSurface(vtkPolyData* poly)
{
  ht::SurfaceMesh s;
  s.points.resize(poly->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
    poly->GetPoint(i, &s.points(i, 0));
  std::vector<std::array<int, 3>> triangles;
  for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    poly->GetCellPoints(c, n, ids);
    for (vtkIdType k = 2; k < n; ++k)
      triangles.push_back({ int(ids[0]), int(ids[k - 1]), int(ids[k]) });
  }
  s.triangles.resize(Eigen::Index(triangles.size()), 3);
  for (size_t f = 0; f < triangles.size(); ++f)
    s.triangles.row(Eigen::Index(f)) << triangles[f][0], triangles[f][1], triangles[f][2];
  return s;
}
}

int benchCommand(int argc, char** argv)
{
  CommandLine args({ "input", "target-vertices", "repeat", "output", "structure", "target" }, {});
  std::string error;
  if (!args.parse(argc, argv, 2, error))
    return fail(error);
  if (!args.has("input") || !args.has("output"))
    return fail("bench needs --input and --output (and optionally --target-vertices, --repeat, "
                "--structure with --target for the transfer)");
  long long target = 0, repeat = 3;
  if (!args.integer("target-vertices", target, error) || !args.integer("repeat", repeat, error))
    return fail(error);
  repeat = std::max(1LL, repeat);
  vtkSmartPointer<vtkDataObject> data = readMesh(args.text("input"), error);
  if (!data)
    return fail(error);
  vtkSmartPointer<vtkPolyData> surface = asSurface(data);

  ParameterizeOptions options;
  options.targetVertices = target;
  Samples samples;
  ParameterizeResult last;
  for (long long r = 0; r < repeat; ++r)
  {
    ParameterizeResult result;
    if (!parameterize(surface, nullptr, options, result, error))
      return fail(error);
    samples.add("tetrahedralize_stage", result.secondsTetrahedralize);
    samples.add("partition", result.secondsPartition); // the whole filter
    samples.add("partition_labelling", field(result.patches, "PartitionLabellingSeconds"));
    samples.add("partition_flat_split", field(result.patches, "FlatSplitSeconds"));
    samples.add("assemble", field(result.volume, "AssemblySeconds"));
    samples.add("solve_u", field(result.volume, "SolveSeconds_u"));
    samples.add("solve_v", field(result.volume, "SolveSeconds_v"));
    samples.add("solve_w", field(result.volume, "SolveSeconds_w"));
    samples.add("scale", field(result.volume, "ScaleSeconds"));
    samples.add("integrate", field(result.volume, "IntegrateSeconds"));
    samples.add("harmonic_total", field(result.volume, "AssemblySeconds") +
        field(result.volume, "SolveSeconds_u") + field(result.volume, "SolveSeconds_v") +
        field(result.volume, "SolveSeconds_w") + field(result.volume, "ScaleSeconds") +
        field(result.volume, "IntegrateSeconds"));
    samples.add("forms_filter", result.secondsForms);
    samples.add("cuboid_filter", result.secondsCuboid);
    samples.add("bijectivity_repair", field(result.volume, "RepairSeconds"));
    samples.add("map_optimization", field(result.volume, "OptimizationSeconds"));
    last = result;
  }

  // The yardstick: one TetGen run with the switches the pipeline settled on.
  {
    ht::TetrahedralizeOptions yardstick;
    yardstick.maxVolume = field(last.volume, "VolumeBound");
    ht::SurfaceMesh core = coreSurface(surface);
    for (long long r = 0; r < repeat; ++r)
    {
      ht::TetrahedralizeResult result;
      const auto start = std::chrono::steady_clock::now();
      if (ht::tetrahedralize(core, yardstick, result))
        samples.add("tetgen", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  }

  // The transfer of a structure into a target shape, when asked.
  long long structureVertices = 0;
  if (args.has("structure") && args.has("target"))
  {
    vtkSmartPointer<vtkDataObject> structureData = readMesh(args.text("structure"), error);
    vtkSmartPointer<vtkDataObject> targetData = structureData ? readMesh(args.text("target"), error) : nullptr;
    if (!targetData)
      return fail(error);
    ParameterizeResult targetResult;
    ParameterizeOptions targetOptions;
    targetOptions.targetVertices = target;
    targetOptions.alignTo = last.volume; // as `transfer` does by default: the source's frame carried over
    targetOptions.align = vtkHTAlign::Icp;
    if (!parameterize(asSurface(targetData), nullptr, targetOptions, targetResult, error))
      return fail("target: " + error);
    vtkSmartPointer<vtkPolyData> structure = asSurface(structureData);
    structureVertices = structure->GetNumberOfPoints();
    for (long long r = 0; r < repeat; ++r)
    {
      vtkNew<vtkHTStructureTransfer> transfer;
      transfer->SetInputData(0, last.volume);
      transfer->SetInputData(1, targetResult.volume);
      transfer->SetInputData(2, structure);
      const auto start = std::chrono::steady_clock::now();
      transfer->Update();
      const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      vtkDataObject* moved = transfer->GetOutputDataObject(0);
      samples.add("transfer_locate", field(moved, "LocateSeconds"));
      samples.add("transfer_direct", field(moved, "DirectSeconds"));
      samples.add("transfer_arap", field(moved, "ArapSeconds"));
      samples.add("transfer_arap_precompute", field(moved, "ArapPrecomputeSeconds"));
      samples.add("transfer_total", total);
    }
  }

  std::ofstream out(args.text("output"));
  JsonWriter json(out);
  json.beginObject();
  json.value("input", args.text("input"));
  json.value("target_vertices", target);
  json.value("vertices", (long long)last.volume->GetNumberOfPoints());
  json.value("tetrahedra", (long long)last.volume->GetNumberOfCells());
  json.value("repeat", repeat);
  json.value("threads", (long long)std::thread::hardware_concurrency());
  json.value("solver", std::string(last.volume->GetFieldData()->GetAbstractArray("Solver")
                                       ? last.volume->GetFieldData()->GetAbstractArray("Solver")->GetVariantValue(0).ToString()
                                       : ""));
  json.value("inverted_tetrahedra", (long long)field(last.volume, "InvertedTetrahedra"));
  json.value("inverted_before_repair", (long long)field(last.volume, "InvertedBeforeRepair"));
  json.value("outside_cuboid", (long long)field(last.volume, "OutsideCuboid"));
  json.value("numerically_flat", (long long)field(last.volume, "NumericallyFlat"));
  json.value("mips_mean", field(last.volume, "MIPSMean"));
  json.value("mips_p99", field(last.volume, "MIPSP99"));
  json.value("mips_max", field(last.volume, "MIPSMax"));
  json.value("volume_ratio_min", field(last.volume, "VolumeRatioMin"));
  json.value("mips_p99_harmonic", field(last.volume, "MIPSP99Harmonic"));
  json.value("volume_ratio_min_harmonic", field(last.volume, "VolumeRatioMinHarmonic"));
  json.value("bijective", field(last.volume, "Bijective") != 0);
  json.value("structure_vertices", structureVertices);
  json.value("peak_rss_mb", peakResidentMegabytes());
  json.beginObject("seconds");
  for (const auto& [stage, values] : samples.seconds)
  {
    json.beginObject(stage);
    json.value("min", *std::min_element(values.begin(), values.end()));
    json.value("median", median(values));
    json.endObject();
  }
  json.endObject();
  json.endObject();
  if (!out)
    return fail("cannot write " + args.text("output"));
  std::cout << "bench: " << args.text("input") << " at " << last.volume->GetNumberOfPoints()
            << " vertices -> " << args.text("output") << "\n";
  return 0;
}
