#include "Alignment.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <istream>
#include <sstream>

namespace ht
{
Eigen::Matrix4d Similarity::matrix() const
{
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = this->scale * this->rotation;
  m.topRightCorner<3, 1>() = this->translation;
  return m;
}

Similarity Similarity::inverse() const
{
  Similarity inverse;
  inverse.scale = 1.0 / this->scale;
  inverse.rotation = this->rotation.transpose();
  inverse.translation = -inverse.scale * (inverse.rotation * this->translation);
  return inverse;
}

Similarity Similarity::after(const Similarity& first) const
{
  Similarity composed;
  composed.scale = this->scale * first.scale;
  composed.rotation = this->rotation * first.rotation;
  composed.translation = this->scale * (this->rotation * first.translation) + this->translation;
  return composed;
}

namespace
{
// The complete homogeneous symmetric polynomial of degree 3 of the values: the integral of
// a linear function cubed over a simplex is measure * 3! d! / (3 + d)! times it.
double completeCubic(const double* f, int n)
{
  double p1 = 0, p2 = 0, p3 = 0;
  for (int i = 0; i < n; ++i)
  {
    p1 += f[i];
    p2 += f[i] * f[i];
    p3 += f[i] * f[i] * f[i];
  }
  return (p1 * p1 * p1 + 3 * p1 * p2 + 2 * p3) / 6.0;
}

// Moments of simplices with n corners (4: tets, 3: triangles). corner(e, k) gives the k-th
// corner of element e relative to reference; measureOf its volume or area. Integrals of a
// linear function over a simplex: of x, measure * mean of the corners; of x x^T, measure /
// ((n)(n+1)) (sum x_i x_i^T + s s^T) with s the sum of the corners.
template <typename Corner, typename Measure>
Status simplexMoments(Eigen::Index elements, int n, const Eigen::Vector3d& reference,
  const Corner& corner, const Measure& measureOf, ShapeMoments& moments)
{
  double measure = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  const double secondFactor = 1.0 / (n * (n + 1));
  for (Eigen::Index e = 0; e < elements; ++e)
  {
    Eigen::Vector3d x[4];
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for (int k = 0; k < n; ++k)
    {
      x[k] = corner(e, k) - reference;
      s += x[k];
    }
    const double m = measureOf(x);
    Eigen::Matrix3d outer = s * s.transpose();
    for (int k = 0; k < n; ++k)
      outer += x[k] * x[k].transpose();
    measure += m;
    first += m / n * s;
    second += m * secondFactor * outer;
  }
  if (!(measure > 0) || !std::isfinite(measure) || !second.allFinite())
    return Status::failure("the shape has no volume or area to take moments of");
  const Eigen::Vector3d mean = first / measure;
  const Eigen::Matrix3d covariance = second / measure - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  if (eigen.info() != Eigen::Success)
    return Status::failure("the second moments have no eigen decomposition");
  moments.measure = measure;
  moments.centroid = mean + reference;
  for (int k = 0; k < 3; ++k)
  {
    moments.variances[k] = std::max(eigen.eigenvalues()[2 - k], 0.0);
    moments.axes.col(k) = eigen.eigenvectors().col(2 - k);
  }
  // Third moments along the axes, about the centroid.
  const double cubicFactor = 6.0 * (n == 4 ? 6.0 / 720.0 : 2.0 / 120.0);
  Eigen::Vector3d third = Eigen::Vector3d::Zero();
  for (Eigen::Index e = 0; e < elements; ++e)
  {
    Eigen::Vector3d x[4];
    for (int k = 0; k < n; ++k)
      x[k] = corner(e, k) - reference;
    const double m = measureOf(x);
    for (int a = 0; a < 3; ++a)
    {
      double f[4];
      for (int k = 0; k < n; ++k)
        f[k] = (x[k] - mean).dot(moments.axes.col(a));
      third[a] += m * cubicFactor * completeCubic(f, n);
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    const double sigma = std::sqrt(moments.variances[a]);
    moments.skewness[a] = sigma > 0 ? third[a] / (measure * sigma * sigma * sigma) : 0.0;
  }
  return Status::success();
}
}

Status solidMoments(const TetMesh& mesh, ShapeMoments& moments)
{
  if (mesh.tets.rows() == 0 || mesh.points.rows() == 0)
    return Status::failure("the tet mesh is empty");
  if ((mesh.tets.array() < 0).any() || (mesh.tets.array() >= mesh.points.rows()).any())
    return Status::failure("a tet refers to a point that does not exist");
  const Eigen::Vector3d reference = mesh.points.row(mesh.tets(0, 0)).transpose();
  return simplexMoments(
    mesh.tets.rows(), 4, reference,
    [&](Eigen::Index t, int k) { return Eigen::Vector3d(mesh.points.row(mesh.tets(t, k)).transpose()); },
    [](const Eigen::Vector3d* x) { return std::abs((x[1] - x[0]).dot((x[2] - x[0]).cross(x[3] - x[0]))) / 6.0; },
    moments);
}

Status surfaceMoments(const SurfaceMesh& surface, ShapeMoments& moments)
{
  if (surface.triangles.rows() == 0 || surface.points.rows() == 0)
    return Status::failure("the surface is empty");
  if ((surface.triangles.array() < 0).any() ||
    (surface.triangles.array() >= surface.points.rows()).any())
    return Status::failure("a triangle refers to a point that does not exist");
  const Eigen::Vector3d reference = surface.points.row(surface.triangles(0, 0)).transpose();
  return simplexMoments(
    surface.triangles.rows(), 3, reference,
    [&](Eigen::Index t, int k) {
      return Eigen::Vector3d(surface.points.row(surface.triangles(t, k)).transpose());
    },
    [](const Eigen::Vector3d* x) { return 0.5 * (x[1] - x[0]).cross(x[2] - x[0]).norm(); },
    moments);
}

namespace
{
// The axes with the signs of the skewness at the settled indices, the third column made
// to complete a proper rotation.
Eigen::Matrix3d signedAxes(const ShapeMoments& m, int p, int q, int r)
{
  Eigen::Matrix3d axes = m.axes;
  for (int k : { p, q })
    if (m.skewness[k] < 0)
      axes.col(k) *= -1;
  axes.col(r) = axes.col(p).cross(axes.col(q));
  if (axes.determinant() < 0)
    axes.col(r) *= -1;
  return axes;
}

std::string number(double value)
{
  std::ostringstream text;
  text.precision(2);
  text << value;
  return text.str();
}
}

Status alignByMoments(const ShapeMoments& source, const ShapeMoments& target,
  MomentsAlignment& result, const MomentsAlignmentOptions& options)
{
  result = MomentsAlignment();
  const double sourceSpread = source.variances.sum(), targetSpread = target.variances.sum();
  if (!(sourceSpread > 0) || !(targetSpread > 0) || !std::isfinite(sourceSpread) ||
    !std::isfinite(targetSpread))
    return Status::failure("a shape has no extent to align");
  // Axes by decreasing |skewness| on the source: the two first fix the rotation.
  std::array<int, 3> order = { 0, 1, 2 };
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return std::abs(source.skewness[a]) > std::abs(source.skewness[b]);
  });
  const int p = order[0], q = order[1], r = order[2];
  const auto settled = [&](int a) {
    return std::min(std::abs(source.skewness[a]), std::abs(target.skewness[a])) >=
      options.skewnessTolerance;
  };
  const Eigen::Matrix3d sourceAxes = signedAxes(source, p, q, r);
  const Eigen::Matrix3d targetAxes = signedAxes(target, p, q, r);
  std::vector<Eigen::Vector3d> flips = { Eigen::Vector3d::Ones() };
  if (!settled(p) || !settled(q))
  {
    Eigen::Vector3d turn = Eigen::Vector3d::Ones();
    if (settled(p))
    {
      turn[q] = turn[r] = -1;
      flips.push_back(turn);
    }
    else
      for (int a = 0; a < 3; ++a)
      {
        turn = -Eigen::Vector3d::Ones();
        turn[a] = 1;
        flips.push_back(turn);
      }
    const int unsettled = settled(p) ? 2 : 3;
    result.ambiguity = "the third moments do not settle the signs of " +
      std::to_string(unsettled) + " principal axes (skewness " +
      number(std::abs(source.skewness[q])) + " and " + number(std::abs(source.skewness[r])) +
      (settled(p) ? "" : " and " + number(std::abs(source.skewness[p]))) +
      ", below " + number(options.skewnessTolerance) + ": the shape is nearly mirror-symmetric); " +
      std::to_string(flips.size()) + " rotations fit the moments";
  }
  const double largest = std::max(source.variances[0], 1e-300);
  for (int a = 0; a < 2; ++a)
    if (source.variances[a] - source.variances[a + 1] <= options.varianceTolerance * largest)
    {
      if (!result.ambiguity.empty())
        result.ambiguity += "; ";
      result.ambiguity += "the principal axes " + std::to_string(a + 1) + " and " +
        std::to_string(a + 2) +
        " have the same second moment: the rotation about the other axis is not defined by the moments";
    }
  for (const Eigen::Vector3d& flip : flips)
  {
    Similarity s;
    s.scale = std::sqrt(sourceSpread / targetSpread);
    s.rotation = sourceAxes * flip.asDiagonal() * targetAxes.transpose();
    s.translation = source.centroid - s.scale * (s.rotation * target.centroid);
    result.candidates.push_back(s);
  }
  return Status::success();
}

Status similarityFromLandmarks(const Points& from, const Points& to, Similarity& result)
{
  if (from.rows() != to.rows())
    return Status::failure("the landmark sets have " + std::to_string(from.rows()) + " and " +
      std::to_string(to.rows()) + " points: they must be the same points in the same order");
  if (from.rows() < 3)
    return Status::failure("landmarks need at least 3 points (" + std::to_string(from.rows()) + " given)");
  if (!from.allFinite() || !to.allFinite())
    return Status::failure("a landmark coordinate is not a finite number");
  const Eigen::Index n = from.rows();
  const Eigen::RowVector3d fromMean = from.colwise().mean(), toMean = to.colwise().mean();
  const Eigen::MatrixXd x = from.rowwise() - fromMean, y = to.rowwise() - toMean;
  for (const auto* set : { &x, &y })
  {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(*set);
    const Eigen::VectorXd values = svd.singularValues();
    if (!(values[0] > 0) || values[1] <= 1e-6 * values[0])
      return Status::failure(std::string("the ") + (set == &x ? "first" : "second") +
        " landmark set lies on one line (or one point): it does not fix a rotation");
  }
  const Eigen::Matrix3d covariance = y.transpose() * x / double(n);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d d = Eigen::Vector3d::Ones();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0)
    d[2] = -1;
  const double fromVariance = x.squaredNorm() / double(n);
  result.rotation = svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
  result.scale = svd.singularValues().dot(d) / fromVariance;
  result.translation = toMean.transpose() - result.scale * (result.rotation * fromMean.transpose());
  if (!(result.scale > 0))
    return Status::failure("the landmarks give no positive scale: the two sets do not correspond");
  return Status::success();
}

Status readLandmarks(std::istream& in, const std::string& what, Points& points)
{
  std::vector<Eigen::Vector3d> read;
  std::string line;
  int lineNumber = 0;
  while (std::getline(in, line))
  {
    ++lineNumber;
    const size_t start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#')
      continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    Eigen::Vector3d x;
    std::string token;
    int count = 0;
    bool numeric = true;
    while (fields >> token)
    {
      char* end = nullptr;
      const double value = std::strtod(token.c_str(), &end);
      numeric = numeric && end && *end == '\0' && std::isfinite(value);
      if (count < 3)
        x[count] = value;
      ++count;
    }
    if (!numeric || count != 3)
      return Status::failure(what + ", line " + std::to_string(lineNumber) +
        ": expected three finite numbers x,y,z, got '" + line.substr(start) + "'");
    read.push_back(x);
  }
  points.resize(Eigen::Index(read.size()), 3);
  for (size_t i = 0; i < read.size(); ++i)
    points.row(Eigen::Index(i)) = read[i].transpose();
  return Status::success();
}

Eigen::Matrix3d carriedFrame(const Eigen::Matrix3d& sourceFrame, const Eigen::Matrix3d& rotation)
{
  return sourceFrame * rotation;
}

double frameAngle(const Eigen::Matrix3d& sourceFrame, const Eigen::Matrix3d& targetFrame,
  const Eigen::Matrix3d& rotation)
{
  const Eigen::Matrix3d q = sourceFrame * rotation * targetFrame.transpose();
  const Eigen::Vector3d axis(q(2, 1) - q(1, 2), q(0, 2) - q(2, 0), q(1, 0) - q(0, 1));
  return std::atan2(0.5 * axis.norm(), 0.5 * (q.trace() - 1.0)) * 180.0 / EIGEN_PI;
}
}
