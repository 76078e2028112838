#include "MapQuality.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "Parallel.h"

namespace ht
{
namespace
{
// The value below which a fraction p of the values lie (linear interpolation between
// order statistics, as numpy.percentile).
double percentile(std::vector<double> values, double p)
{
  if (values.empty())
    return 0;
  const double position = p * double(values.size() - 1);
  const size_t below = size_t(std::floor(position));
  std::nth_element(values.begin(), values.begin() + below, values.end());
  const double low = values[below];
  if (below + 1 >= values.size())
    return low;
  const double high = *std::min_element(values.begin() + below + 1, values.end());
  return low + (position - double(below)) * (high - low);
}

void measureDistortion(MapQuality& q, const std::vector<double>& dets,
  const std::vector<double>& sourceVolumes, const std::vector<double>& mips,
  const std::vector<char>& positive, const MapQualityArrays& arrays)
{
  const size_t nt = dets.size();
  double sourceTotal = 0, imageTotal = 0, largest = 0;
  for (size_t t = 0; t < nt; ++t)
  {
    sourceTotal += sourceVolumes[t];
    imageTotal += dets[t] * sourceVolumes[t];
    largest = std::max(largest, std::abs(dets[t] * sourceVolumes[t]));
  }
  const double meanRatio = sourceTotal > 0 ? imageTotal / sourceTotal : 0;
  if (arrays.mips)
    arrays.mips->setZero(Eigen::Index(nt));
  if (arrays.volumeRatio)
    arrays.volumeRatio->setZero(Eigen::Index(nt));
  std::vector<double> positiveMips, ratios;
  double weighted = 0, weight = 0;
  for (size_t t = 0; t < nt; ++t)
  {
    const double ratio = meanRatio > 0 ? dets[t] / meanRatio : 0;
    if (arrays.volumeRatio)
      (*arrays.volumeRatio)[Eigen::Index(t)] = ratio;
    if (!positive[t])
      continue;
    if (dets[t] * sourceVolumes[t] <= q.flatThreshold * largest)
      ++q.numericallyFlat;
    if (arrays.mips)
      (*arrays.mips)[Eigen::Index(t)] = mips[t];
    positiveMips.push_back(mips[t]);
    ratios.push_back(ratio);
    weighted += mips[t] * sourceVolumes[t];
    weight += sourceVolumes[t];
  }
  if (positiveMips.empty())
    return;
  q.mipsMean = weight > 0 ? weighted / weight : 0;
  q.mipsMax = *std::max_element(positiveMips.begin(), positiveMips.end());
  q.mipsP99 = percentile(std::move(positiveMips), 0.99);
  q.volumeRatioMin = *std::min_element(ratios.begin(), ratios.end());
  q.volumeRatioP001 = percentile(std::move(ratios), 0.001);
}
}

MapQuality measureMapQuality(const TetMesh& source, const Points& image,
  const std::vector<unsigned char>* patchMasks, std::vector<signed char>* orientation,
  Eigen::VectorXd* jacobian)
{
  MapQualityArrays arrays;
  arrays.orientation = orientation;
  arrays.jacobian = jacobian;
  return measureMapQuality(source, image, patchMasks, arrays);
}

MapQuality measureMapQuality(const TetMesh& source, const Points& image,
  const std::vector<unsigned char>* patchMasks, const MapQualityArrays& arrays)
{
  std::vector<signed char>* orientation = arrays.orientation;
  Eigen::VectorXd* jacobian = arrays.jacobian;
  MapQuality q;
  const Eigen::Index nt = source.tets.rows();
  q.tets = int(nt);
  if (orientation)
    orientation->assign(size_t(nt), 0);
  if (jacobian)
    jacobian->setZero(nt);
  orientation3d(source.points.data(), source.points.data(), source.points.data(),
    source.points.data()); // the predicates' one-time initialization, before the threads
  // Per-tet work on the core's threads, per-block partial results combined in block order
  // (the same figures on any number of threads).
  struct Partial
  {
    double minJ = std::numeric_limits<double>::infinity(), sumJV = 0, sumV = 0;
    double minM = std::numeric_limits<double>::infinity(), maxM = 0, sumM = 0;
    int positive = 0, flatByConstruction = 0, degenerateSource = 0, inverted = 0, flatImage = 0;
  };
  const int64_t block = 16384;
  std::vector<Partial> partial(size_t(parallelBlocks(nt, block)));
  std::vector<double> dets(size_t(nt), 0.0), sourceVolumes(size_t(nt), 0.0), mipsOf(size_t(nt), 0.0);
  std::vector<char> positiveTet(size_t(nt), 0);
  parallelForBlocks(nt, block, [&](int64_t b, int64_t begin, int64_t end) {
    Partial& r = partial[size_t(b)];
    for (int64_t t = begin; t < end; ++t)
    {
      const auto& tet = source.tets.row(t);
      if (patchMasks)
      {
        unsigned char shared = 0xff;
        for (int k = 0; k < 4; ++k)
          shared &= (*patchMasks)[size_t(tet[k])];
        r.flatByConstruction += shared != 0;
      }
      const int sourceSign = orientation3d(&source.points(tet[0], 0), &source.points(tet[1], 0),
        &source.points(tet[2], 0), &source.points(tet[3], 0));
      const int imageSign = orientation3d(&image(tet[0], 0), &image(tet[1], 0),
        &image(tet[2], 0), &image(tet[3], 0));
      if (sourceSign == 0)
      {
        ++r.degenerateSource;
        continue;
      }
      const int relative = sourceSign * imageSign;
      if (orientation)
        (*orientation)[size_t(t)] = static_cast<signed char>(relative);
      r.inverted += relative < 0;
      r.flatImage += relative == 0;

      Eigen::Matrix3d x, p; // columns: edge vectors from vertex 0
      for (int k = 0; k < 3; ++k)
      {
        x.col(k) = (source.points.row(tet[k + 1]) - source.points.row(tet[0])).transpose();
        p.col(k) = (image.row(tet[k + 1]) - image.row(tet[0])).transpose();
      }
      const double volume = std::abs(x.determinant()) / 6.0;
      const Eigen::Matrix3d J = p * x.inverse();
      const double det = J.determinant();
      dets[size_t(t)] = det;
      sourceVolumes[size_t(t)] = volume;
      if (jacobian)
        (*jacobian)[t] = det;
      r.minJ = std::min(r.minJ, det);
      r.sumJV += det * volume;
      r.sumV += volume;
      if (relative > 0 && det > 0)
      {
        const double mips = J.squaredNorm() / std::cbrt(det * det);
        r.minM = std::min(r.minM, mips);
        r.maxM = std::max(r.maxM, mips);
        r.sumM += mips;
        ++r.positive;
        mipsOf[size_t(t)] = mips / 3.0;
        positiveTet[size_t(t)] = 1;
      }
    }
  });
  double minJ = std::numeric_limits<double>::infinity(), sumJV = 0, sumV = 0;
  double minM = std::numeric_limits<double>::infinity(), maxM = 0, sumM = 0;
  int positive = 0;
  for (const Partial& r : partial)
  {
    minJ = std::min(minJ, r.minJ);
    sumJV += r.sumJV;
    sumV += r.sumV;
    minM = std::min(minM, r.minM);
    maxM = std::max(maxM, r.maxM);
    sumM += r.sumM;
    positive += r.positive;
    q.flatByConstruction += r.flatByConstruction;
    q.degenerateSource += r.degenerateSource;
    q.inverted += r.inverted;
    q.flatImage += r.flatImage;
  }
  q.minJacobian = std::isfinite(minJ) ? minJ : 0.0;
  q.meanJacobian = sumV > 0 ? sumJV / sumV : 0.0;
  if (positive > 0)
  {
    q.minMips = minM;
    q.maxMips = maxM;
    q.meanMips = sumM / positive;
  }
  if (q.meanJacobian > 0)
    for (double det : dets)
      if (det > 0)
      {
        const double r = det / q.meanJacobian;
        q.maxVolumeDistortion = std::max(q.maxVolumeDistortion, std::max(r, 1.0 / r));
      }
  measureDistortion(q, dets, sourceVolumes, mipsOf, positiveTet, arrays);
  return q;
}
}
