#include "Bijectivity.h"

#include <chrono>
#include <cstdlib>

namespace ht
{
UntangleOptions BijectivityOptions::defaultInteriorUntangleOptions()
{
  UntangleOptions options;
  options.holdBoundaryInVolume = true;
  options.boundaryWeight = 0; // the boundary is held: no boundary terms
  options.regionRings = 2;
  // TEMP experiment knobs
  if (const char* v = std::getenv("HTX_INNER")) options.maxInnerIterations = std::atoi(v);
  if (const char* v = std::getenv("HTX_OUTER")) options.maxOuterIterations = std::atoi(v);
  if (const char* v = std::getenv("HTX_RINGS")) options.regionRings = std::atoi(v);
  if (const char* v = std::getenv("HTX_STALL")) options.maxStalledIterations = std::atoi(v);
  if (const char* v = std::getenv("HTX_GROW")) options.stallIterations = std::atoi(v);
  if (const char* v = std::getenv("HTX_LAMBDA")) options.lambda = std::atof(v);
  if (const char* v = std::getenv("HTX_CHI")) options.initialChi = std::atof(v);
  if (const char* v = std::getenv("HTX_SIGMA")) options.minimumSigma = std::atof(v);
  return options;
}

int countOutsideCuboid(const Points& parameter, const Eigen::Vector3d& scales)
{
  int outside = 0;
  for (Eigen::Index i = 0; i < parameter.rows(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!(parameter(i, k) >= 0 && parameter(i, k) <= scales[k]))
      {
        ++outside;
        break;
      }
  return outside;
}

Status repairBijectivity(const TetMesh& mesh, const std::vector<unsigned char>& masks,
  const Eigen::Vector3d& scales, Points& parameter, BijectivityReport& report,
  const BijectivityOptions& options, const ProgressCallback& progress)
{
  const auto start = std::chrono::steady_clock::now();
  report = {};
  {
    const MapQuality q = measureMapQuality(mesh, parameter, &masks);
    report.invertedBefore = q.inverted;
    report.flatBefore = q.flatImage - q.flatByConstruction;
    report.meanMipsBefore = q.meanMips;
    report.maxMipsBefore = q.maxMips;
    report.minJacobianBefore = q.minJacobian;
  }
  report.outsideBefore = countOutsideCuboid(parameter, scales);
  if (!reportProgress(progress, 0.0, "bijectivity: boundary"))
    return Status::failure("cancelled");
  Points x = parameter;
  Status ok = embedBoundaryBijectively(mesh, masks, scales, x, report.boundary);
  if (!ok)
    return ok;
  if (!reportProgress(progress, 0.1, "bijectivity: interior"))
    return Status::failure("cancelled");
  const ProgressCallback inner = [&](double fraction, const char* stage) {
    return reportProgress(progress, 0.1 + 0.9 * fraction, stage);
  };
  ok = untangleParameterization(mesh, masks, scales, x, report.interior, options.untangle, inner);
  if (!ok)
    return ok;
  parameter = x;
  const MapQuality q = measureMapQuality(mesh, parameter, &masks);
  report.invertedAfter = q.inverted;
  report.flatAfter = q.flatImage - q.flatByConstruction;
  report.meanMipsAfter = q.meanMips;
  report.maxMipsAfter = q.maxMips;
  report.minJacobianAfter = q.minJacobian;
  report.outsideAfter = countOutsideCuboid(parameter, scales);
  report.bijective = report.invertedAfter == 0 && report.flatAfter == 0 && report.outsideAfter == 0;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  reportProgress(progress, 1.0, "bijectivity: done");
  return Status::success();
}
}
