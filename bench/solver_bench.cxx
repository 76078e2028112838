// Times the harmonic part of the cuboid map on a real surface: tetrahedralization (for
// comparison), stiffness assembly, the three Dirichlet solves u, v, w with every linear
// solver backend, and the whole solveHarmonicForms + integrateToCuboid. Prints JSON.
//
//   solver_bench surface.obj [--target N] [--repeat R] [--masks slabs|dominant]
//     [--order tetgen|morton|random] [--backends hypre,cholmod,eigen-ldlt,eigen-cg,automatic]
//     [--reference cholmod|eigen-ldlt|none] [--cache tets.bin] [--no-pipeline]
//     [--volume mesh.bin] (the pipeline's own tet mesh and PatchMask, written from a
//     parameterize volume.vtu by bench/export_volume.py; replaces the surface and masks)
//     hypre sweeps (comma lists, every combination runs): [--tolerance 1e-8,1e-10]
//     [--theta 0.25,0.5] [--aggressive 0,1,2] [--agg-interp 4] [--coarsen 10]
//     [--interp 6] [--pmax 4] [--relax -1,6] [--trunc 0,0.1] [--agg-pmax 0,4]
//     [--agg-trunc 0,0.2] [--paths 1,2] [--coarse-size 9,200]
//     [--overlap|--no-overlap] [--w-cg-tolerance 1e-12] (solveHarmonicForms: w by Eigen CG beside
//     u and v, or not; its tolerance)
//     [--guess-hops] (start u and v from the hop-count interpolation between their patches)
//   solver_bench - --volume mesh.bin --map-study 1e-5,1e-6,1e-7,1e-8 [--map-reference 1e-12]
//     the whole map (solveHarmonicForms + integrateToCuboid + repairBijectivity) at each
//     tolerance against the reference tolerance: max |u - u_ref| etc. in the unit cube,
//     inverted tets before and after the repair, iterations, seconds. Nothing else runs.
//     A tolerance of 0 is the direct solve (CHOLMOD).
//
// Every time is the minimum over the repeats (the machine may be shared).
#include "Bijectivity.h"
#include "CotangentStiffness.h"
#include "CuboidMap.h"
#include "HarmonicForms.h"
#include "HarmonicSolve.h"
#include "ObjText.h"
#include "SpatialOrder.h"
#include "Tetrahedralize.h"

#include <Eigen/IterativeLinearSolvers>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double cpuSeconds()
{
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Minimum wall and CPU time over the repeats.
struct Timing
{
  double wall = 1e300, cpu = 1e300;
};

Timing minTime(int repeat, const std::function<void()>& work)
{
  Timing best;
  for (int r = 0; r < repeat; ++r)
  {
    const auto start = Clock::now();
    const double cpu = cpuSeconds();
    work();
    best.cpu = std::min(best.cpu, cpuSeconds() - cpu);
    best.wall = std::min(best.wall, secondsSince(start));
  }
  return best;
}

// The tetrahedralization, cached between runs (TetGen takes seconds).
bool loadTets(const std::string& path, ht::TetrahedralizeResult& r, double& seconds)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return false;
  int64_t nv = 0, nt = 0;
  in.read(reinterpret_cast<char*>(&nv), sizeof nv);
  in.read(reinterpret_cast<char*>(&nt), sizeof nt);
  in.read(reinterpret_cast<char*>(&seconds), sizeof seconds);
  r.mesh.points.resize(nv, 3);
  r.mesh.tets.resize(nt, 4);
  r.surfacePointOfVertex.resize(size_t(nv));
  in.read(reinterpret_cast<char*>(r.mesh.points.data()), std::streamsize(nv * 3 * sizeof(double)));
  in.read(reinterpret_cast<char*>(r.mesh.tets.data()), std::streamsize(nt * 4 * sizeof(int)));
  in.read(
    reinterpret_cast<char*>(r.surfacePointOfVertex.data()), std::streamsize(nv * sizeof(int)));
  r.switches = "cached";
  return bool(in);
}

void saveTets(const std::string& path, const ht::TetrahedralizeResult& r, double seconds)
{
  std::ofstream out(path, std::ios::binary);
  const int64_t nv = r.mesh.points.rows(), nt = r.mesh.tets.rows();
  out.write(reinterpret_cast<const char*>(&nv), sizeof nv);
  out.write(reinterpret_cast<const char*>(&nt), sizeof nt);
  out.write(reinterpret_cast<const char*>(&seconds), sizeof seconds);
  out.write(
    reinterpret_cast<const char*>(r.mesh.points.data()), std::streamsize(nv * 3 * sizeof(double)));
  out.write(
    reinterpret_cast<const char*>(r.mesh.tets.data()), std::streamsize(nt * 4 * sizeof(int)));
  out.write(reinterpret_cast<const char*>(r.surfacePointOfVertex.data()),
    std::streamsize(nv * sizeof(int)));
}

// The core's OBJ reader (Filters/Core/ObjText.h); an empty mesh when the file cannot be read.
ht::SurfaceMesh readObj(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  ht::SurfaceMesh mesh;
  ht::ObjTextReport report;
  if (!in || !ht::parseObjText(text.str(), mesh, report))
    return {};
  return mesh;
}

std::vector<std::string> split(const std::string& list)
{
  std::vector<std::string> parts;
  std::istringstream s(list);
  std::string part;
  while (std::getline(s, part, ','))
    if (!part.empty())
      parts.push_back(part);
  return parts;
}

std::vector<double> numbers(const std::string& list)
{
  std::vector<double> out;
  for (const auto& p : split(list))
    out.push_back(std::stod(p));
  return out;
}

// Renumbers the vertices: newIndex[old] = new.
void renumber(ht::TetrahedralizeResult& result, const std::vector<int>& order,
  std::vector<unsigned char>& masks)
{
  const Eigen::Index n = result.mesh.points.rows();
  std::vector<int> newIndex(static_cast<size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k)
    newIndex[size_t(order[size_t(k)])] = int(k);
  ht::Points points(n, 3);
  std::vector<int> surfacePoint(static_cast<size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k)
  {
    points.row(k) = result.mesh.points.row(order[size_t(k)]);
    surfacePoint[size_t(k)] = result.surfacePointOfVertex[size_t(order[size_t(k)])];
  }
  for (Eigen::Index t = 0; t < result.mesh.tets.rows(); ++t)
    for (int c = 0; c < 4; ++c)
      result.mesh.tets(t, c) = newIndex[size_t(result.mesh.tets(t, c))];
  result.mesh.points = points;
  result.surfacePointOfVertex = surfacePoint;
  if (!masks.empty())
  {
    std::vector<unsigned char> moved(masks.size());
    for (Eigen::Index k = 0; k < n; ++k)
      moved[size_t(k)] = masks[size_t(order[size_t(k)])];
    masks = moved;
  }
}

using ht::mortonOrder; // Filters/Core/SpatialOrder.h, the order the pipeline solves in

// Front/back = the boundary vertices within 5% of the max/min x of the boundary, etc.
std::vector<unsigned char> slabMasks(const ht::TetrahedralizeResult& r)
{
  const ht::Points& p = r.mesh.points;
  Eigen::RowVector3d lo = Eigen::RowVector3d::Constant(1e300), hi = -lo;
  for (Eigen::Index i = 0; i < p.rows(); ++i)
    if (r.surfacePointOfVertex[size_t(i)] >= 0)
    {
      lo = lo.cwiseMin(p.row(i));
      hi = hi.cwiseMax(p.row(i));
    }
  std::vector<unsigned char> masks(size_t(p.rows()), 0);
  for (Eigen::Index i = 0; i < p.rows(); ++i)
    if (r.surfacePointOfVertex[size_t(i)] >= 0)
      for (int d = 0; d < 3; ++d)
      {
        const double margin = 0.05 * (hi[d] - lo[d]);
        if (p(i, d) >= hi[d] - margin)
          masks[size_t(i)] |= 1u << (2 * d);
        if (p(i, d) <= lo[d] + margin)
          masks[size_t(i)] |= 1u << (2 * d + 1);
      }
  return masks;
}

// Every boundary vertex on the patch of its dominant normalized coordinate.
std::vector<unsigned char> dominantAxisMasks(const ht::TetrahedralizeResult& r)
{
  const ht::Points& p = r.mesh.points;
  const Eigen::RowVector3d lo = p.colwise().minCoeff(), hi = p.colwise().maxCoeff();
  const Eigen::RowVector3d center = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  std::vector<unsigned char> masks(size_t(p.rows()), 0);
  for (Eigen::Index i = 0; i < p.rows(); ++i)
  {
    if (r.surfacePointOfVertex[size_t(i)] < 0)
      continue;
    const Eigen::RowVector3d x = (p.row(i) - center).cwiseQuotient(half);
    Eigen::Index axis;
    x.cwiseAbs().maxCoeff(&axis);
    masks[size_t(i)] = 1u << (2 * axis + (x[axis] > 0 ? 0 : 1));
  }
  return masks;
}

// The mesh and the patch masks of a parameterize run (bench/export_volume.py).
bool loadVolume(const std::string& path, ht::TetrahedralizeResult& r,
  std::vector<unsigned char>& masks)
{
  std::ifstream in(path, std::ios::binary);
  int64_t nv = 0, nt = 0;
  in.read(reinterpret_cast<char*>(&nv), sizeof nv);
  in.read(reinterpret_cast<char*>(&nt), sizeof nt);
  if (!in || nv <= 0 || nt <= 0)
    return false;
  r.mesh.points.resize(nv, 3);
  r.mesh.tets.resize(nt, 4);
  masks.resize(size_t(nv));
  in.read(reinterpret_cast<char*>(r.mesh.points.data()), std::streamsize(nv * 3 * sizeof(double)));
  in.read(reinterpret_cast<char*>(r.mesh.tets.data()), std::streamsize(nt * 4 * sizeof(int)));
  in.read(reinterpret_cast<char*>(masks.data()), std::streamsize(nv));
  r.surfacePointOfVertex.assign(size_t(nv), -1);
  for (int64_t i = 0; i < nv; ++i)
    if (masks[size_t(i)])
      r.surfacePointOfVertex[size_t(i)] = int(i);
  r.switches = "volume file";
  return bool(in);
}

// The three Dirichlet problems of solveHarmonicForms.
struct Problem
{
  const char* name;
  std::vector<char> fixed;
  Eigen::VectorXd values, load;
};

std::vector<Problem> harmonicProblems(
  const ht::SparseMatrix& K, const std::vector<unsigned char>& masks)
{
  const Eigen::Index n = K.rows();
  std::vector<Problem> problems;
  const char* names[3] = { "u", "v", "w" };
  for (int axis = 0; axis < 3; ++axis)
  {
    Problem p{ names[axis], std::vector<char>(size_t(n), 0), Eigen::VectorXd::Zero(n), {} };
    const unsigned one = 1u << (2 * axis), zero = 1u << (2 * axis + 1);
    Eigen::VectorXd h = Eigen::VectorXd::Zero(n);
    for (Eigen::Index i = 0; i < n; ++i)
    {
      if (masks[size_t(i)] & one)
      {
        p.fixed[size_t(i)] = 1;
        h[i] = 1.0;
      }
      else if (masks[size_t(i)] & zero)
        p.fixed[size_t(i)] = 1;
    }
    if (axis < 2)
      p.values = h;
    else
      p.load = -(K * h); // the exact correction f2 of w = h + f2
    problems.push_back(std::move(p));
  }
  return problems;
}

// A geometric start for a coordinate problem: d0 / (d0 + d1) with d0, d1 the hop counts
// (breadth-first over the matrix's graph) to the zero and the one patch. Empty for w
// (its free problem is the correction f2, whose natural start is zero).
Eigen::VectorXd hopGuess(const ht::SparseMatrix& K, const Problem& p)
{
  const Eigen::Index n = K.rows();
  if (p.load.size() == n)
    return Eigen::VectorXd();
  auto hops = [&](bool one) {
    std::vector<int> d(size_t(n), -1), queue;
    for (Eigen::Index i = 0; i < n; ++i)
      if (p.fixed[size_t(i)] && (p.values[i] > 0.5) == one)
      {
        d[size_t(i)] = 0;
        queue.push_back(int(i));
      }
    for (size_t head = 0; head < queue.size(); ++head)
      for (ht::SparseMatrix::InnerIterator it(K, queue[head]); it; ++it)
        if (d[size_t(it.row())] < 0)
        {
          d[size_t(it.row())] = d[size_t(queue[head])] + 1;
          queue.push_back(int(it.row()));
        }
    return d;
  };
  const std::vector<int> d1 = hops(true), d0 = hops(false);
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i)
    x[i] = double(d0[size_t(i)]) / std::max(1, d0[size_t(i)] + d1[size_t(i)]);
  return x;
}

std::string json(double x)
{
  if (!std::isfinite(x))
    return "null";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

struct HypreParameter
{
  std::string name;
  std::vector<double> values;

  void apply(ht::SolveOptions& o, double value) const
  {
    const int k = int(value);
    if (name == "tolerance")
      o.tolerance = value;
    else if (name == "theta")
      o.amg.strongThreshold = value;
    else if (name == "aggressive")
      o.amg.aggressiveLevels = k;
    else if (name == "agg-interp")
      o.amg.aggressiveInterpolation = k;
    else if (name == "coarsen")
      o.amg.coarsening = k;
    else if (name == "interp")
      o.amg.interpolation = k;
    else if (name == "pmax")
      o.amg.maxInterpolationElements = k;
    else if (name == "relax")
      o.amg.relaxation = k;
    else if (name == "trunc")
      o.amg.truncation = value;
    else if (name == "agg-pmax")
      o.amg.aggressiveMaxElements = k;
    else if (name == "agg-trunc")
      o.amg.aggressiveTruncation = value;
    else if (name == "paths")
      o.amg.numPaths = k;
    else if (name == "coarse-size")
      o.amg.maxCoarseSize = k;
  }
};

// Eigen's conjugate gradients with the diagonal (Jacobi) preconditioner on the free block,
// the same stopping rule as hypre (||r|| / ||b|| <= tolerance); single-threaded here
// (solver_bench is built without OpenMP). A comparison only: not a library backend.
ht::Status eigenConjugateGradients(const ht::SparseMatrix& K, const std::vector<char>& fixed,
  const Eigen::VectorXd& values, const Eigen::VectorXd& load, double tolerance,
  Eigen::VectorXd& solution, ht::SolveInfo& info)
{
  const auto start = Clock::now();
  const Eigen::Index n = K.rows();
  std::vector<int> index(size_t(n), -1);
  int m = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (!fixed[size_t(i)])
      index[size_t(i)] = m++;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
  for (Eigen::Index j = 0; j < n; ++j)
  {
    const int c = index[size_t(j)];
    if (c < 0)
      continue;
    if (load.size() == n)
      b[c] += load[j];
    for (ht::SparseMatrix::InnerIterator it(K, j); it; ++it)
    {
      const int r = index[size_t(it.row())];
      if (r >= 0)
        entries.emplace_back(r, c, it.value());
      else
        b[c] -= it.value() * values[it.row()];
    }
  }
  ht::SparseMatrix A(m, m);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::ConjugateGradient<ht::SparseMatrix, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(tolerance);
  cg.setMaxIterations(100000);
  cg.compute(A);
  info = ht::SolveInfo();
  info.solver = "eigen-cg-jacobi";
  info.freeVertices = m;
  info.setupSeconds = secondsSince(start);
  const Eigen::VectorXd x = cg.solve(b);
  info.iterations = int(cg.iterations());
  info.relativeResidual = (A * x - b).norm() / b.norm();
  solution = values;
  for (Eigen::Index i = 0; i < n; ++i)
    if (index[size_t(i)] >= 0)
      solution[i] = x[index[size_t(i)]];
  info.seconds = secondsSince(start);
  return cg.info() == Eigen::Success ? ht::Status::success()
                                     : ht::Status::failure("Eigen CG did not converge");
}

// The map at one tolerance: what the tolerance study compares.
struct MapRun
{
  ht::HarmonicForms forms;
  ht::CuboidMap map;
  ht::Points repaired; // the parameter after the bijectivity repair
  ht::BijectivityReport repair;
  double formsSeconds = 0, cuboidSeconds = 0;
};

// solveHarmonicForms' options from the command line (--no-overlap, --w-cg-tolerance).
ht::HarmonicFormsOptions formsOptions;

bool runMap(const ht::TetMesh& mesh, const std::vector<unsigned char>& masks, double tolerance,
  MapRun& run)
{
  ht::HarmonicFormsOptions options = formsOptions;
  options.solve.tolerance = tolerance;
  if (tolerance <= 0) // the direct solve
    options.solve.solver =
      ht::linearSolverAvailable(ht::LinearSolver::Cholmod) ? ht::LinearSolver::Cholmod : ht::LinearSolver::EigenLDLT;
  auto start = Clock::now();
  ht::Status ok = ht::solveHarmonicForms(mesh, masks, run.forms, {}, options);
  run.formsSeconds = secondsSince(start);
  if (ok)
  {
    start = Clock::now();
    ok = ht::integrateToCuboid(mesh, masks, run.forms, {}, run.map);
    run.cuboidSeconds = secondsSince(start);
  }
  if (ok)
  {
    run.repaired = run.map.parameter;
    ht::TetMesh repairedMesh = mesh; // the repair may flip and refine tets
    std::vector<unsigned char> repairedMasks = masks;
    ok = ht::repairBijectivity(repairedMesh, repairedMasks, run.map.scales, run.repaired, run.repair);
  }
  if (!ok)
    std::cerr << "map at tolerance " << tolerance << ": " << ok.message << "\n";
  return bool(ok);
}

int mapStudy(const ht::TetMesh& mesh, const std::vector<unsigned char>& masks,
  const std::vector<double>& tolerances, double referenceTolerance)
{
  MapRun reference;
  if (!runMap(mesh, masks, referenceTolerance, reference))
    return 1;
  // The mesh spacing in the unit cube, for scale: the median edge length of the map.
  const auto edges = ht::tetEdges(mesh.tets);
  std::vector<double> lengths(size_t(edges.rows()));
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
  {
    const int a = edges(e, 0), b = edges(e, 1);
    lengths[size_t(e)] = Eigen::Vector3d(reference.map.u[b] - reference.map.u[a],
      reference.map.v[b] - reference.map.v[a], reference.map.w[b] - reference.map.w[a])
                           .norm();
  }
  std::sort(lengths.begin(), lengths.end());
  std::cout << "{\n  \"vertices\": " << mesh.points.rows() << ", \"tets\": " << mesh.tets.rows()
            << ", \"edge_length_unit_cube\": {\"min\": " << json(lengths.front())
            << ", \"p01\": " << json(lengths[lengths.size() / 100])
            << ", \"median\": " << json(lengths[lengths.size() / 2]) << "},\n  \"runs\": [\n";
  std::vector<double> all = tolerances;
  all.push_back(referenceTolerance);
  for (size_t k = 0; k < all.size(); ++k)
  {
    MapRun own;
    const bool isReference = k + 1 == all.size();
    if (!isReference && !runMap(mesh, masks, all[k], own))
      return 1;
    const MapRun& r = isReference ? reference : own;
    double du = (r.map.u - reference.map.u).cwiseAbs().maxCoeff();
    double dv = (r.map.v - reference.map.v).cwiseAbs().maxCoeff();
    double dw = (r.map.w - reference.map.w).cwiseAbs().maxCoeff();
    double repairedDifference = 0;
    for (int c = 0; c < 3; ++c)
      repairedDifference = std::max(repairedDifference,
        ((r.repaired.col(c) - reference.repaired.col(c)) / reference.map.scales[c])
          .cwiseAbs()
          .maxCoeff());
    const ht::SolveInfo* infos[3] = { &r.forms.solveU, &r.forms.solveV, &r.forms.solveW };
    std::cout << (k ? ",\n" : "") << "    {\"tolerance\": " << json(all[k])
              << ", \"max_abs_difference\": {\"u\": " << json(du) << ", \"v\": " << json(dv)
              << ", \"w\": " << json(dw) << ", \"after_repair\": " << json(repairedDifference)
              << "}, \"scales\": [" << json(r.map.scales[0]) << ", " << json(r.map.scales[1])
              << ", " << json(r.map.scales[2]) << "], \"inverted_before_repair\": "
              << r.map.quality.inverted << ", \"inverted_after_repair\": "
              << r.repair.invertedAfter << ", \"outside_after_repair\": " << r.repair.outsideAfter
              << ", \"iterations\": [";
    for (int s = 0; s < 3; ++s)
      std::cout << (s ? ", " : "") << infos[s]->iterations;
    std::cout << "], \"residuals\": [";
    for (int s = 0; s < 3; ++s)
      std::cout << (s ? ", " : "") << json(infos[s]->relativeResidual);
    std::cout << "], \"solve_seconds\": [";
    for (int s = 0; s < 3; ++s)
      std::cout << (s ? ", " : "") << json(infos[s]->seconds);
    std::cout << "], \"forms_seconds\": " << json(r.formsSeconds)
              << ", \"cuboid_seconds\": " << json(r.cuboidSeconds)
              << ", \"repair_seconds\": " << json(r.repair.seconds) << "}";
    std::cout.flush();
  }
  std::cout << "\n  ]\n}\n";
  return 0;
}

ht::LinearSolver parseBackend(const std::string& name)
{
  if (name == "eigen-cg")
    return ht::LinearSolver::Automatic; // handled by name in main
  for (ht::LinearSolver s : { ht::LinearSolver::Hypre, ht::LinearSolver::Cholmod,
         ht::LinearSolver::EigenLDLT, ht::LinearSolver::Automatic })
    if (name == ht::linearSolverName(s))
      return s;
  std::cerr << "unknown backend " << name << "\n";
  std::exit(2);
}
}

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::cerr << "usage: solver_bench surface.obj [--target N] [--repeat R] [--masks "
                 "slabs|dominant] [--order tetgen|morton|random] [--backends list] "
                 "[--reference cholmod|eigen-ldlt|none] [--cache file] [--no-pipeline] "
                 "[--tolerance list] [--theta list] [--aggressive list] [--agg-interp list] "
                 "[--coarsen list] [--interp list] [--pmax list] [--relax list]\n";
    return 2;
  }
  std::string path = argv[1], maskKind = "slabs", order = "tetgen", cache, volume;
  std::string referenceName = "cholmod";
  int target = 0, repeat = 3;
  std::string backends = "hypre,cholmod";
  // hypre parameters to sweep: every combination is run. Defaults: the library's.
  const ht::SolveOptions defaults;
  std::vector<HypreParameter> sweep = {
    { "tolerance", { defaults.tolerance } },
    { "theta", { defaults.amg.strongThreshold } },
    { "aggressive", { double(defaults.amg.aggressiveLevels) } },
    { "agg-interp", { double(defaults.amg.aggressiveInterpolation) } },
    { "coarsen", { double(defaults.amg.coarsening) } },
    { "interp", { double(defaults.amg.interpolation) } },
    { "pmax", { double(defaults.amg.maxInterpolationElements) } },
    { "relax", { double(defaults.amg.relaxation) } },
    { "trunc", { defaults.amg.truncation } },
    { "agg-pmax", { double(defaults.amg.aggressiveMaxElements) } },
    { "agg-trunc", { defaults.amg.aggressiveTruncation } },
    { "paths", { double(defaults.amg.numPaths) } },
    { "coarse-size", { double(defaults.amg.maxCoarseSize) } },
  };
  bool pipeline = true, guessHops = false;
  std::vector<double> studyTolerances;
  double studyReference = 1e-12;
  for (int a = 2; a < argc; ++a)
  {
    const std::string key = argv[a];
    auto next = [&]() -> std::string
    {
      if (a + 1 >= argc)
      {
        std::cerr << key << " needs a value\n";
        std::exit(2);
      }
      return argv[++a];
    };
    auto swept = std::find_if(
      sweep.begin(), sweep.end(), [&](const HypreParameter& p) { return key == "--" + p.name; });
    if (swept != sweep.end())
      swept->values = numbers(next());
    else if (key == "--target")
      target = std::stoi(next());
    else if (key == "--repeat")
      repeat = std::stoi(next());
    else if (key == "--masks")
      maskKind = next();
    else if (key == "--order")
      order = next();
    else if (key == "--backends")
      backends = next();
    else if (key == "--reference")
      referenceName = next();
    else if (key == "--cache")
      cache = next();
    else if (key == "--volume")
      volume = next();
    else if (key == "--map-study")
      studyTolerances = numbers(next());
    else if (key == "--map-reference")
      studyReference = std::stod(next());
    else if (key == "--no-overlap")
      formsOptions.overlapW = false;
    else if (key == "--overlap")
      formsOptions.overlapW = true;
    else if (key == "--w-cg-tolerance")
      formsOptions.wCGTolerance = std::stod(next());
    else if (key == "--guess-hops")
      guessHops = true;
    else if (key == "--no-pipeline")
      pipeline = false;
    else
    {
      std::cerr << "unknown option " << key << "\n";
      return 2;
    }
  }

  ht::TetrahedralizeResult tets;
  std::vector<unsigned char> volumeMasks;
  double tetgenSeconds = std::nan(""), tetgenCpu = std::nan("");
  auto start = Clock::now();
  ht::Status ok;
  if (!volume.empty())
  {
    if (!loadVolume(volume, tets, volumeMasks))
    {
      std::cerr << "cannot read " << volume << "\n";
      return 1;
    }
    maskKind = "volume";
  }
  else if (cache.empty() || !loadTets(cache, tets, tetgenSeconds))
  {
    const ht::SurfaceMesh surface = readObj(path);
    if (surface.triangles.rows() == 0)
    {
      std::cerr << "cannot read " << path << "\n";
      return 1;
    }
    ht::TetrahedralizeOptions tetOptions;
    tetOptions.targetVertices = target;
    const double cpu = cpuSeconds();
    ok = ht::tetrahedralize(surface, tetOptions, tets);
    tetgenSeconds = secondsSince(start);
    tetgenCpu = cpuSeconds() - cpu;
    if (!ok)
    {
      std::cerr << "tetrahedralize: " << ok.message << "\n";
      return 1;
    }
    if (!cache.empty())
      saveTets(cache, tets, tetgenSeconds);
  }
  if (order == "morton")
    renumber(tets, mortonOrder(tets.mesh.points), volumeMasks);
  else if (order == "random")
  {
    std::vector<int> perm(size_t(tets.mesh.points.rows()));
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), std::mt19937(1));
    renumber(tets, perm, volumeMasks);
  }
  const ht::TetMesh& mesh = tets.mesh;
  const auto masks = maskKind == "volume" ? volumeMasks
    : maskKind == "dominant"              ? dominantAxisMasks(tets)
                                          : slabMasks(tets);

  if (!studyTolerances.empty())
    return mapStudy(mesh, masks, studyTolerances, studyReference);

  ht::TetGeometry geometry;
  const Timing geometryTime = minTime(repeat, [&] { geometry = ht::computeTetGeometry(mesh); });
  ht::SparseMatrix K;
  const Timing stiffnessTime = minTime(repeat, [&] { K = ht::cotangentStiffness(mesh, geometry); });
  const auto problems = harmonicProblems(K, masks);

  std::cout << "{\n  \"mesh\": \"" << path << "\", \"vertices\": " << mesh.points.rows()
            << ", \"tets\": " << mesh.tets.rows() << ", \"nonzeros\": " << K.nonZeros()
            << ", \"masks\": \"" << maskKind << "\", \"order\": \"" << order << "\",\n"
            << "  \"tetgen_seconds\": " << json(tetgenSeconds)
            << ", \"tetgen_cpu\": " << json(tetgenCpu) << ", \"tetgen_switches\": \""
            << tets.switches << "\", \"tetgen_runs\": " << tets.runs << ",\n"
            << "  \"assembly\": {\"geometry_seconds\": " << json(geometryTime.wall)
            << ", \"geometry_cpu\": " << json(geometryTime.cpu)
            << ", \"stiffness_seconds\": " << json(stiffnessTime.wall)
            << ", \"stiffness_cpu\": " << json(stiffnessTime.cpu) << "},\n";
  std::cout << "  \"free_vertices\": {";
  for (size_t p = 0; p < problems.size(); ++p)
    std::cout << (p ? ", " : "") << "\"" << problems[p].name
              << "\": " << std::count(problems[p].fixed.begin(), problems[p].fixed.end(), 0);
  std::cout << "},\n";

  // The reference: a direct solve.
  ht::LinearSolver referenceSolver = ht::LinearSolver::EigenLDLT;
  if (referenceName != "none")
    referenceSolver = parseBackend(referenceName);
  if (!ht::linearSolverAvailable(referenceSolver))
    referenceSolver = ht::LinearSolver::EigenLDLT;
  std::vector<Eigen::VectorXd> reference(problems.size());
  for (size_t p = 0; p < problems.size(); ++p)
  {
    if (referenceName == "none")
    {
      reference[p] = Eigen::VectorXd::Constant(K.rows(), std::nan(""));
      continue;
    }
    ht::SolveOptions o;
    o.solver = referenceSolver;
    ok = ht::solveDirichlet(
      K, problems[p].fixed, problems[p].values, problems[p].load, reference[p], nullptr, o);
    if (!ok)
    {
      std::cerr << "reference solve: " << ok.message << "\n";
      return 1;
    }
  }

  std::cout << "  \"runs\": [\n";
  bool firstRun = true;
  bool firstHypre = true;
  for (const auto& backendName : split(backends))
  {
    const bool eigenCg = backendName == "eigen-cg";
    const ht::LinearSolver backend = parseBackend(backendName);
    if (!ht::linearSolverAvailable(backend))
      continue;
    const bool iterative = backend == ht::LinearSolver::Hypre;
    size_t combinations = 1;
    if (iterative)
      for (const auto& p : sweep)
        combinations *= p.values.size();
    for (size_t combination = 0; combination < combinations; ++combination)
    {
      ht::SolveOptions o;
      o.solver = backend;
      std::cout << (firstRun ? "" : ",\n") << "    {\"backend\": \"" << backendName << "\"";
      firstRun = false;
      size_t rest = combination;
      for (const auto& p : iterative ? sweep : std::vector<HypreParameter>())
      {
        const double value = p.values[rest % p.values.size()];
        rest /= p.values.size();
        p.apply(o, value);
        std::cout << ", \"" << p.name << "\": " << json(value);
      }
      if (iterative && firstHypre)
      {
        // The first hypre call starts MPI and hypre: timed on its own.
        Eigen::VectorXd x;
        start = Clock::now();
        ht::solveDirichlet(
          K, problems[0].fixed, problems[0].values, problems[0].load, x, nullptr, o);
        const double first = secondsSince(start);
        std::cout << ", \"first_call_seconds\": " << json(first);
        firstHypre = false;
      }
      double total = 0, totalCpu = 0;
      std::cout << ", \"solves\": {";
      for (size_t p = 0; p < problems.size(); ++p)
      {
        Eigen::VectorXd x;
        ht::SolveInfo info, best;
        best.seconds = 1e300;
        double bestCpu = 1e300;
        std::string failure;
        for (int r = 0; r < repeat; ++r)
        {
          const double cpu = cpuSeconds();
          if (eigenCg)
            ok = eigenConjugateGradients(K, problems[p].fixed, problems[p].values,
              problems[p].load, o.tolerance, x, info);
          else
          {
            ht::PreparedDirichlet prepared;
            ht::prepareDirichlet(
              K, problems[p].fixed, problems[p].values, problems[p].load, prepared, o);
            const Eigen::VectorXd guess = guessHops ? hopGuess(K, problems[p]) : Eigen::VectorXd();
            if (guess.size())
              ht::setInitialGuess(prepared, guess);
            ok = ht::solvePreparedDirichlet(prepared, x, &info, o);
          }
          bestCpu = std::min(bestCpu, cpuSeconds() - cpu);
          if (!ok)
            failure = ok.message;
          if (info.seconds < best.seconds)
            best = info;
        }
        total += best.seconds;
        totalCpu += bestCpu;
        const double error = (x - reference[p]).cwiseAbs().maxCoeff();
        std::cout << (p ? ", " : "") << "\"" << problems[p].name
                  << "\": {\"seconds\": " << json(best.seconds) << ", \"cpu\": " << json(bestCpu)
                  << ", \"setup_seconds\": " << json(best.setupSeconds)
                  << ", \"iterations\": " << best.iterations
                  << ", \"residual\": " << json(best.relativeResidual)
                  << ", \"max_error\": " << json(error);
        if (!failure.empty())
          std::cout << ", \"failure\": \"" << failure << "\"";
        std::cout << "}";
      }
      std::cout << "}, \"total_seconds\": " << json(total) << ", \"total_cpu\": " << json(totalCpu)
                << "}";
      std::cout.flush();
    }
  }
  std::cout << "\n  ]";

  if (pipeline)
  {
    // The harmonic part as the filters run it: assembly + u, v, w (default options),
    // then scaling, integration and map quality. The first run is reported too: it pays
    // for first-touch page faults (and MPI's start when no solve ran before).
    ht::HarmonicForms forms;
    ht::CuboidMap map;
    Timing formsTime, cuboidTime;
    double firstSeconds = 0, scale = 0, integrate = 0, quality = 0, assembly = 1e300;
    for (int r = 0; r < repeat; ++r)
    {
      const Timing f = minTime(1, [&] { ok = ht::solveHarmonicForms(mesh, masks, forms, {}, formsOptions); });
      if (!ok)
      {
        std::cerr << "solveHarmonicForms: " << ok.message << "\n";
        return 1;
      }
      const Timing c = minTime(1, [&] { ok = ht::integrateToCuboid(mesh, masks, forms, {}, map); });
      if (!ok)
      {
        std::cerr << "integrateToCuboid: " << ok.message << "\n";
        return 1;
      }
      if (r == 0)
        firstSeconds = f.wall + c.wall;
      formsTime.wall = std::min(formsTime.wall, f.wall);
      formsTime.cpu = std::min(formsTime.cpu, f.cpu);
      assembly = std::min(assembly, forms.assemblySeconds);
      if (c.wall < cuboidTime.wall)
      {
        scale = map.scaleSeconds;
        integrate = map.integrateSeconds;
        quality = map.qualitySeconds;
      }
      cuboidTime.wall = std::min(cuboidTime.wall, c.wall);
      cuboidTime.cpu = std::min(cuboidTime.cpu, c.cpu);
    }
    // The harmonic part: solves, scaling and integration (map quality excluded).
    const double harmonic = formsTime.wall + scale + integrate;
    const double harmonicCpu = formsTime.cpu +
      cuboidTime.cpu * (scale + integrate) / std::max(scale + integrate + quality, 1e-300);
    std::cout << ",\n  \"pipeline\": {\"solve_harmonic_forms_seconds\": " << json(formsTime.wall)
              << ", \"solve_harmonic_forms_cpu\": " << json(formsTime.cpu)
              << ", \"assembly_seconds\": " << json(assembly) << ", \"solver\": \""
              << forms.solveU.solver << "\""
              << ", \"iterations\": [" << forms.solveU.iterations << ", " << forms.solveV.iterations
              << ", " << forms.solveW.iterations << "]"
              << ", \"w_overlapped\": " << (forms.solveW.overlapped ? "true" : "false")
              << ", \"w_own_seconds\": " << json(forms.solveW.ownSeconds)
              << ", \"solve_seconds\": [" << json(forms.solveU.seconds) << ", "
              << json(forms.solveV.seconds) << ", " << json(forms.solveW.seconds) << "]"
              << ", \"integrate_to_cuboid_seconds\": " << json(cuboidTime.wall)
              << ", \"integrate_to_cuboid_cpu\": " << json(cuboidTime.cpu)
              << ", \"scale_seconds\": " << json(scale)
              << ", \"integrate_seconds\": " << json(integrate)
              << ", \"quality_seconds\": " << json(quality)
              << ", \"first_run_seconds\": " << json(firstSeconds)
              << ", \"harmonic_part_seconds\": " << json(harmonic)
              << ", \"ratio_to_tetgen\": " << json(harmonic / tetgenSeconds)
              << ", \"ratio_to_tetgen_cpu\": " << json(harmonicCpu / tetgenCpu)
              << ", \"inverted\": " << map.quality.inverted << "}";
  }
  std::cout << "\n}\n";
  return 0;
}
