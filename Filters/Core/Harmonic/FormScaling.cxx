#include "FormScaling.h"

#include "Parallel.h"
#include "TetGeometry.h"

#include <cmath>
#include <vector>

namespace ht
{
FrameIntegrals integrateFrameTerms(const Eigen::VectorXd& volumes, const Points& e0,
  const Points& e1, const Points& e2)
{
  FrameIntegrals r;
  for (Eigen::Index t = 0; t < volumes.size(); ++t)
  {
    const double vol = std::abs(volumes[t]);
    const Eigen::Vector3d a = e0.row(t), b = e1.row(t), c = e2.row(t);
    r.crossNorms[0] += vol * b.cross(c).squaredNorm();
    r.crossNorms[1] += vol * c.cross(a).squaredNorm();
    r.crossNorms[2] += vol * a.cross(b).squaredNorm();
    r.norms += vol * Eigen::Vector3d(a.squaredNorm(), b.squaredNorm(), c.squaredNorm());
    r.tripleProduct += vol * a.dot(b.cross(c));
    r.volume += vol;
  }
  return r;
}

FrameIntegrals integrateFrameTerms(const TetMesh& mesh, const Eigen::VectorXd& u,
  const Eigen::VectorXd& v, const Eigen::VectorXd& w)
{
  const Eigen::Index nt = mesh.tets.rows();
  const int64_t block = 8192;
  std::vector<FrameIntegrals> partial(size_t(parallelBlocks(nt, block)));
  const double tiny = degenerateVolume(mesh);
  const Eigen::VectorXd* potentials[3] = { &u, &v, &w };
  parallelForBlocks(nt, block, [&](int64_t b, int64_t begin, int64_t end) {
    FrameIntegrals& r = partial[size_t(b)];
    Eigen::Matrix<double, 4, 3, Eigen::RowMajor> gradients;
    double volume = 0;
    for (int64_t t = begin; t < end; ++t)
    {
      tetBarycentricGradients(mesh, t, tiny, volume, gradients);
      Eigen::Vector3d e[3];
      for (int f = 0; f < 3; ++f)
      {
        Eigen::RowVector3d g = Eigen::RowVector3d::Zero(); // as tetGradients sums
        for (int k = 0; k < 4; ++k)
          g += (*potentials[f])[mesh.tets(t, k)] * gradients.row(k);
        e[f] = g.transpose();
      }
      const double vol = std::abs(volume);
      const Eigen::Vector3d &a = e[0], &bb = e[1], &c = e[2];
      r.crossNorms[0] += vol * bb.cross(c).squaredNorm();
      r.crossNorms[1] += vol * c.cross(a).squaredNorm();
      r.crossNorms[2] += vol * a.cross(bb).squaredNorm();
      r.norms += vol * Eigen::Vector3d(a.squaredNorm(), bb.squaredNorm(), c.squaredNorm());
      r.tripleProduct += vol * a.dot(bb.cross(c));
      r.volume += vol;
    }
  });
  FrameIntegrals sum;
  for (const FrameIntegrals& r : partial)
  {
    sum.crossNorms += r.crossNorms;
    sum.norms += r.norms;
    sum.tripleProduct += r.tripleProduct;
    sum.volume += r.volume;
  }
  return sum;
}

double orthogonalityEnergy(const FrameIntegrals& r, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d pair(c[1] * c[2], c[2] * c[0], c[0] * c[1]);
  double e = -6.0 * r.tripleProduct * c[0] * c[1] * c[2];
  for (int k = 0; k < 3; ++k)
    e += r.crossNorms[k] * pair[k] * pair[k] + r.norms[k] * c[k] * c[k];
  return e;
}

Status orthogonalityScales(const FrameIntegrals& r, Eigen::Vector3d& scales)
{
  if (!(r.volume > 0))
    return Status::failure("the mesh has no volume");
  for (int k = 0; k < 3; ++k)
    if (!(r.norms[k] > 0) || !(r.crossNorms[k] > 0))
      return Status::failure("a harmonic 1-form vanishes or is parallel to another one");
  // Stationarity with a multiplier lambda on sum(s) = log Vol: for x_k = c_k^2,
  //   D_k x_k - A_k Vol^2 / x_k = lambda / 2,
  // so x_k(lambda) is the positive root of D_k x^2 - (lambda/2) x - A_k Vol^2, increasing
  // in lambda; find lambda with prod x_k = Vol^2 by bisection on the log.
  const double vol = r.volume;
  auto root = [&](int k, double lambda) {
    const double half = lambda / 4.0; // x = (lambda/2 + sqrt(lambda^2/4 + 4 D A V^2)) / (2 D)
    const double q = r.norms[k] * r.crossNorms[k] * vol * vol;
    const double s = std::sqrt(half * half + q);
    return half >= 0 ? (half + s) / r.norms[k] : q / ((s - half) * r.norms[k]);
  };
  auto excess = [&](double lambda) {
    double logProduct = 0;
    for (int k = 0; k < 3; ++k)
      logProduct += std::log(root(k, lambda));
    return logProduct - 2.0 * std::log(vol);
  };
  double scale = r.norms.mean() * std::cbrt(vol * vol);
  double lo = -scale, hi = scale;
  for (int i = 0; i < 200 && excess(lo) > 0; ++i)
    lo *= 2;
  for (int i = 0; i < 200 && excess(hi) < 0; ++i)
    hi *= 2;
  if (excess(lo) > 0 || excess(hi) < 0)
    return Status::failure("the orthogonality scaling did not converge");
  for (int i = 0; i < 200 && hi - lo > 1e-15 * (std::abs(lo) + std::abs(hi)); ++i)
  {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) > 0 ? hi : lo) = mid;
  }
  const double lambda = 0.5 * (lo + hi);
  for (int k = 0; k < 3; ++k)
    scales[k] = std::sqrt(root(k, lambda));
  // Remove the bisection's last rounding so that the product constraint holds exactly.
  scales *= std::cbrt(vol / scales.prod());
  return Status::success();
}
}
