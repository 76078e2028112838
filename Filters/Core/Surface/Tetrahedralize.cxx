#include "Tetrahedralize.h"

#include "MemoryEstimate.h"
#include "Orientation.h"
#include "SurfaceChecks.h"

#include <tetgen.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <memory>
#include <limits>
#include <sstream>
#include <csetjmp>
#include <csignal>
#include <mutex>
#include <new>
#include <setjmp.h>
#include <signal.h>
#include <thread>
#include <vector>

namespace ht
{
namespace
{
// TetGen's own exit codes (tetgen.cxx, terminatetetgen).
std::string tetgenError(int code)
{
  switch (code)
  {
    case 1:
      return "TetGen ran out of memory (ask for fewer vertices)";
    case 2:
      return "TetGen hit an internal error";
    case 3:
      return "TetGen found self-intersecting surface triangles";
    case 4:
      return "TetGen found a very small input feature (below its tolerance)";
    case 5:
      return "TetGen found two nearly coincident input facets";
    case 10:
      return "TetGen rejected the input (invalid surface)";
    default:
      return "TetGen failed with code " + std::to_string(code);
  }
}

// k in N = N0 + k Vol / a, the vertices TetGen (-pq1.2Y) adds inside a shape of volume Vol
// for a volume bound a: measured 0.216-0.226 on bunny, spot and max-planck from 90k to
// 500k vertices (docs/decisions.md). Roughly the inverse of the mean tet volume over the
// bound (about a fifth) times the tets per vertex (about five).
constexpr double kVolumeBoundPerVertex = 0.22;

// One TetGen run, owned jointly by the caller and the thread that runs it, so that a run
// abandoned after a timeout can finish safely on its own.
struct TetgenJob
{
  tetgenio in, out;
  std::string switches;
  Status status;
};

void fillInput(const SurfaceMesh& surface, tetgenio& in)
{
  in.firstnumber = 0;
  in.numberofpoints = int(surface.points.rows());
  in.pointlist = new REAL[size_t(in.numberofpoints) * 3];
  for (int i = 0; i < in.numberofpoints; ++i)
    for (int d = 0; d < 3; ++d)
      in.pointlist[3 * i + d] = surface.points(i, d);
  in.numberoffacets = int(surface.triangles.rows());
  in.facetlist = new tetgenio::facet[size_t(in.numberoffacets)];
  in.facetmarkerlist = nullptr;
  for (int f = 0; f < in.numberoffacets; ++f)
  {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int c = 0; c < 3; ++c)
      facet.polygonlist[0].vertexlist[c] = surface.triangles(f, c);
  }
}

// TetGen 1.5 as Debian builds it keeps its assert()s, and some degenerate inputs trip
// one (e.g. `nonconvex' in finddirection during segment recovery, found by the fuzzer on
// a self-intersection repair's output): abort() would end the whole process, ParaView
// included. While TetGen runs, SIGABRT raised on its thread jumps back here instead; on
// other threads the previous disposition applies. The TetGen run's own memory is leaked
// in that case (its destructors are skipped), a fair price for a message instead of a
// crash.
thread_local sigjmp_buf* tetgenAbortJump = nullptr;
struct sigaction previousAbortAction;

extern "C" void onTetgenAbort(int signal)
{
  if (tetgenAbortJump)
    siglongjmp(*tetgenAbortJump, 1);
  // Not ours: what was there before (ParaView's handler, or the default).
  if (previousAbortAction.sa_handler != SIG_DFL && previousAbortAction.sa_handler != SIG_IGN &&
    !(previousAbortAction.sa_flags & SA_SIGINFO))
    previousAbortAction.sa_handler(signal);
  else
  {
    std::signal(SIGABRT, SIG_DFL);
    std::raise(SIGABRT);
  }
}

// tetrahedralize() with TetGen's failures as a Status: its int codes, other exceptions,
// and assertion aborts.
Status tetrahedralizeGuarded(tetgenbehavior& behavior, tetgenio& in, tetgenio& out)
{
  static std::once_flag installed;
  std::call_once(installed, [] {
    struct sigaction action = {};
    action.sa_handler = onTetgenAbort;
    sigemptyset(&action.sa_mask);
    sigaction(SIGABRT, &action, &previousAbortAction);
  });
  sigjmp_buf jump;
  if (sigsetjmp(jump, 1) != 0)
  {
    tetgenAbortJump = nullptr;
    return Status::failure("TetGen failed an internal check on this surface (an assertion; "
                           "the surface is probably degenerate: nearly coplanar or folded "
                           "triangles)");
  }
  tetgenAbortJump = &jump;
  Status status;
  try
  {
    tetrahedralize(&behavior, &in, &out);
  }
  catch (int code)
  {
    status = Status::failure(tetgenError(code));
  }
  catch (const std::bad_alloc&)
  {
    status = Status::failure(tetgenError(1));
  }
  catch (...)
  {
    status = Status::failure("TetGen failed");
  }
  tetgenAbortJump = nullptr;
  return status;
}

void runJob(TetgenJob& job)
{
  tetgenbehavior behavior;
  std::vector<char> buffer(job.switches.begin(), job.switches.end());
  buffer.push_back('\0');
  if (!behavior.parse_commandline(buffer.data()))
  {
    job.status = Status::failure("invalid TetGen switches '" + job.switches + "'");
    return;
  }
  job.status = tetrahedralizeGuarded(behavior, job.in, job.out);
  if (!job.status)
    return;
  if (job.out.numberoftetrahedra <= 0)
    job.status = Status::failure("TetGen produced no tetrahedra");
}

Status runTetgen(const SurfaceMesh& surface, const std::string& switches, double timeLimit,
  std::shared_ptr<TetgenJob>& job)
{
  job = std::make_shared<TetgenJob>();
  job->switches = switches;
  fillInput(surface, job->in);
  if (timeLimit <= 0)
  {
    runJob(*job);
    return job->status;
  }
  std::packaged_task<void()> task([job] { runJob(*job); });
  std::future<void> done = task.get_future();
  std::thread(std::move(task)).detach();
  if (done.wait_for(std::chrono::duration<double>(timeLimit)) == std::future_status::timeout)
    return Status::failure("TetGen did not finish within the time limit of " +
      std::to_string(timeLimit) + " s");
  return job->status;
}

std::string formatSwitches(const TetrahedralizeOptions& options, double volumeBound)
{
  std::ostringstream s;
  s.precision(6);
  s << "pzQ";
  if (options.radiusEdgeRatio > 0)
  {
    s << "q" << options.radiusEdgeRatio;
    if (options.minDihedralDegrees > 0)
      s << "/" << options.minDihedralDegrees;
  }
  if (volumeBound > 0)
    s << "a" << volumeBound;
  if (options.preserveSurface)
    s << "Y";
  s << options.extraSwitches;
  return s.str();
}
}

double enclosedVolume(const SurfaceMesh& surface)
{
  double volume = 0;
  for (Eigen::Index f = 0; f < surface.triangles.rows(); ++f)
  {
    const Eigen::Vector3d a = surface.points.row(surface.triangles(f, 0));
    const Eigen::Vector3d b = surface.points.row(surface.triangles(f, 1));
    const Eigen::Vector3d c = surface.points.row(surface.triangles(f, 2));
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

namespace
{
Status tetrahedralizeChecked(const SurfaceMesh& surface, const TetrahedralizeOptions& options,
  TetrahedralizeResult& result)
{
  if (surface.points.rows() < 4 || surface.triangles.rows() < 4)
    return Status::failure("the surface is empty or has fewer than 4 triangles");
  if (const Status finite = checkFiniteCoordinates(surface.points); !finite)
    return Status::failure("the surface: " + finite.message);
  {
    // TetGen merges points closer than 1e-8 of the bounding box (its -T tolerance) and
    // crashes on what the merge leaves (fuzzing: a tetrahedron with one vertex at 1e13).
    // Edges must stay well above that tolerance.
    const double size = (surface.points.colwise().maxCoeff() - surface.points.colwise().minCoeff()).maxCoeff();
    double shortest = std::numeric_limits<double>::infinity();
    for (Eigen::Index f = 0; f < surface.triangles.rows(); ++f)
      for (int k = 0; k < 3; ++k)
      {
        const int a = surface.triangles(f, k), b = surface.triangles(f, (k + 1) % 3);
        if (a < 0 || b < 0 || a >= surface.points.rows() || b >= surface.points.rows())
          return Status::failure("triangle " + std::to_string(f) + " has a vertex index out of range");
        shortest = std::min(shortest, (surface.points.row(a) - surface.points.row(b)).norm());
      }
    if (!(shortest > 1e-7 * size))
    {
      std::ostringstream text;
      text << "the surface's shortest edge (" << shortest << ") is below 1e-7 of its size ("
           << size << "): TetGen cannot resolve coordinates spanning that many orders of magnitude";
      return Status::failure(text.str());
    }
  }
  result = TetrahedralizeResult();
  result.surfaceVolume = enclosedVolume(surface);
  if (!(std::abs(result.surfaceVolume) > 0))
    return Status::failure("the surface encloses no volume");

  const int surfaceVertices = int(surface.points.rows());
  const double volume = std::abs(result.surfaceVolume);
  if (options.checkMemory)
  {
    const double vertices = options.maxVolume > 0
      ? surfaceVertices + kVolumeBoundPerVertex * volume / options.maxVolume
      : double(std::max(options.targetVertices, surfaceVertices));
    if (Status fits = checkMemoryFits(vertices, options.memoryEstimateFor); !fits)
      return fits;
  }
  tetgenio out;
  auto run = [&](double bound) {
    std::shared_ptr<TetgenJob> job;
    const std::string switches = formatSwitches(options, bound);
    Status ok = runTetgen(surface, switches, options.timeLimitSeconds, job);
    ++result.runs;
    if (ok)
    {
      result.switches = switches;
      result.volumeBound = bound;
      // tetgenio owns raw arrays: hand them over by swapping the members used below.
      std::swap(out.pointlist, job->out.pointlist);
      std::swap(out.numberofpoints, job->out.numberofpoints);
      std::swap(out.tetrahedronlist, job->out.tetrahedronlist);
      std::swap(out.numberoftetrahedra, job->out.numberoftetrahedra);
      std::swap(out.numberofcorners, job->out.numberofcorners);
    }
    return ok;
  };

  Status ok;
  if (options.maxVolume > 0 || options.targetVertices <= 0)
    ok = run(options.maxVolume);
  else
  {
    // The vertex count behaves like N(a) = N0 + k Vol / a: N0 the count without a volume
    // bound (set by the preserved surface and the quality bound), k a shape constant.
    // One run without a bound gives N0; one with the typical k (kVolumeBoundPerVertex)
    // gives k for this shape; a third run, only when the second misses by more than 15%.
    ok = run(0.0);
    const int free = out.numberofpoints;
    result.verticesWithoutBound = free;
    const int target = options.targetVertices;
    if (ok && target <= 1.1 * free)
    {
      if (target < free)
        result.note = "target of " + std::to_string(target) + " vertices is below the " +
          std::to_string(free) + " that the preserved surface and quality bound need; meshed "
          "without a volume bound (simplify the surface for a coarser mesh)";
    }
    else if (ok)
    {
      double bound = kVolumeBoundPerVertex * volume / (target - free);
      ok = run(bound);
      const int reached = out.numberofpoints;
      if (ok && std::abs(double(reached) / target - 1.0) > 0.15 && reached > free)
      {
        const double k = (reached - free) * bound / volume;
        bound = k * volume / (target - free);
        ok = run(bound);
      }
    }
  }
  if (!ok)
    return ok;

  TetMesh& mesh = result.mesh;
  mesh.points.resize(out.numberofpoints, 3);
  for (int i = 0; i < out.numberofpoints; ++i)
    for (int d = 0; d < 3; ++d)
      mesh.points(i, d) = out.pointlist[3 * i + d];
  mesh.tets.resize(out.numberoftetrahedra, 4);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    for (int c = 0; c < 4; ++c)
      mesh.tets(t, c) = out.tetrahedronlist[t * out.numberofcorners + c];
    const auto& tet = mesh.tets.row(t);
    if (orientation3d(&mesh.points(tet[0], 0), &mesh.points(tet[1], 0), &mesh.points(tet[2], 0),
          &mesh.points(tet[3], 0)) < 0)
      std::swap(mesh.tets(t, 2), mesh.tets(t, 3));
  }
  // TetGen keeps the input points first, in order (duplicates aside): match by position.
  result.surfacePointOfVertex.assign(size_t(out.numberofpoints), -1);
  for (int i = 0; i < std::min(out.numberofpoints, surfaceVertices); ++i)
    if (mesh.points.row(i) == surface.points.row(i))
      result.surfacePointOfVertex[size_t(i)] = i;
  if (options.targetVertices > 0 && result.note.empty() &&
    std::abs(double(out.numberofpoints) / options.targetVertices - 1.0) > 0.3)
    result.note = "reached " + std::to_string(out.numberofpoints) + " vertices for a target of " +
      std::to_string(options.targetVertices);
  if (result.volumeBound > 0 && result.verticesWithoutBound > 0)
    result.volumeBoundConstant =
      (out.numberofpoints - result.verticesWithoutBound) * result.volumeBound / volume;
  return Status::success();
}
}

Status tetrahedralize(const SurfaceMesh& surface, const TetrahedralizeOptions& options,
  TetrahedralizeResult& result)
{
  try
  {
    return tetrahedralizeChecked(surface, options, result);
  }
  catch (const std::bad_alloc&)
  {
    result = TetrahedralizeResult();
    return Status::failure("out of memory while meshing (an allocation failed); ask for fewer vertices");
  }
}
}
