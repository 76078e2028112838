#include "Arap.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#ifdef HT_HAVE_CHOLMOD
#include <amd.h>
#else
#include <Eigen/OrderingMethods>
#endif

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace ht
{
// Eigen's SimplicialLDLT even when CHOLMOD is available: on the 12k-vertex surfaces this
// is used on, CHOLMOD's simplicial factorization is no faster and its supernodal one is
// slower. Owning the factor lets the three right-hand sides be solved in one interleaved
// pass over L (solveThreeColumns), about 3x faster than Eigen's column-by-column solve.
// The fill-reducing ordering is computed here (SuiteSparse AMD when CHOLMOD is there,
// else Eigen's AMD) and the matrix assembled already permuted, so Eigen runs with
// NaturalOrdering and makes no copies of it. Fresh memory is expensive: on the target
// machine a first-touch page fault costs 10-25 us, so every MB touched costs milliseconds.
struct ArapFactorization
{
  // order[k] is the vertex eliminated k-th: the factored matrix is A(order, order).
  std::vector<int> order;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>> solver;
};

namespace
{
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

// Twice the area below this fraction of the squared longest edge is zero to rounding:
// the cotangents would be dominated by rounding error or infinite.
constexpr double degenerateTriangleRatio = 1e-12;

// Index of the first row holding a NaN or infinity, -1 if none.
Eigen::Index firstNonFiniteRow(const Points& points)
{
  for (Eigen::Index i = 0; i < points.rows(); ++i)
  {
    if (!points.row(i).allFinite())
    {
      return i;
    }
  }
  return -1;
}

Status checkPositions(const ArapPrecomputed& pre, const Points& points, const char* name)
{
  if (points.rows() != pre.rest.rows())
  {
    return Status::failure(std::string("ARAP: ") + name + " have " + std::to_string(points.rows()) +
      " rows, the rest surface has " + std::to_string(pre.rest.rows()) + " vertices");
  }
  const Eigen::Index bad = firstNonFiniteRow(points);
  if (bad >= 0)
  {
    return Status::failure(std::string("ARAP: ") + name +
      " contain a NaN or infinite coordinate (vertex " + std::to_string(bad) + ")");
  }
  return Status::success();
}

// The reference method, kept for covariances the quaternion method cannot resolve
// accurately (nearly repeated largest eigenvalue: rank one, or a reflection with
// sigma2 ~ sigma3). There any of the (nearly) optimal rotations is acceptable.
Matrix3 rotationBySvd(const Matrix3& covariance)
{
  const Eigen::JacobiSVD<Matrix3> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Matrix3 u = svd.matrixU();
  const Matrix3& v = svd.matrixV();
  if ((v * u.transpose()).determinant() < 0.0)
  {
    u.col(2) = -u.col(2); // singular values are sorted decreasingly
  }
  return v * u.transpose();
}

// Horn's closed form: the optimal rotation's unit quaternion is the eigenvector of the
// largest eigenvalue of a symmetric, traceless 4x4 matrix N built from the covariance,
// and that eigenvalue is max trace(R S). The eigenvalue is the largest root of the
// characteristic quartic, found by Newton's method started above it (Theobald's QCP);
// the eigenvector is a column of adj(N - lambda I). This is about three times cheaper
// than an SVD, never yields a reflection, and handles the rank-two covariances of flat
// one-rings without special cases.
Matrix3 rotationFromCovariance(const Matrix3& covariance)
{
  const double norm2 = covariance.squaredNorm();
  if (!(norm2 > 0.0) || !std::isfinite(norm2))
  {
    return Matrix3::Identity();
  }
  // The quartic's terms grow like |S|^4 and the adjugate's like |S|^3; the rotation does
  // not depend on the scale, so rescale only when that could over- or underflow.
  if (norm2 < 1e-80 || norm2 > 1e80)
  {
    return rotationFromCovariance(covariance * (1.0 / std::sqrt(norm2)));
  }
  const Matrix3& s = covariance;
  const double sxx = s(0, 0), sxy = s(0, 1), sxz = s(0, 2);
  const double syx = s(1, 0), syy = s(1, 1), syz = s(1, 2);
  const double szx = s(2, 0), szy = s(2, 1), szz = s(2, 2);
  // q^T N q = trace(R(q) S) for S = sum_j w_j e_j d_j^T (rest rows, deformed columns).
  const double n[4][4] = {
    { sxx + syy + szz, syz - szy, szx - sxz, sxy - syx },
    { syz - szy, sxx - syy - szz, sxy + syx, szx + sxz },
    { szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy },
    { sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz },
  };
  // 2x2 minors of rows 0,1 (m01) and rows 2,3 (m23) for determinant and adjugate.
  auto minors = [](const double a[4][4], double m01[6], double m23[6]) {
    m01[0] = a[0][0] * a[1][1] - a[1][0] * a[0][1];
    m01[1] = a[0][0] * a[1][2] - a[1][0] * a[0][2];
    m01[2] = a[0][0] * a[1][3] - a[1][0] * a[0][3];
    m01[3] = a[0][1] * a[1][2] - a[1][1] * a[0][2];
    m01[4] = a[0][1] * a[1][3] - a[1][1] * a[0][3];
    m01[5] = a[0][2] * a[1][3] - a[1][2] * a[0][3];
    m23[5] = a[2][2] * a[3][3] - a[3][2] * a[2][3];
    m23[4] = a[2][1] * a[3][3] - a[3][1] * a[2][3];
    m23[3] = a[2][1] * a[3][2] - a[3][1] * a[2][2];
    m23[2] = a[2][0] * a[3][3] - a[3][0] * a[2][3];
    m23[1] = a[2][0] * a[3][2] - a[3][0] * a[2][2];
    m23[0] = a[2][0] * a[3][1] - a[3][0] * a[2][1];
  };
  double m01[6], m23[6];
  minors(n, m01, m23);
  // det(N - x I) = x^4 + c2 x^2 + c1 x + c0.
  const double c2 = -2.0 * norm2;
  const double c1 = -8.0 * s.determinant();
  const double c0 = m01[0] * m23[5] - m01[1] * m23[4] + m01[2] * m23[3] + m01[3] * m23[2] -
    m01[4] * m23[1] + m01[5] * m23[0];

  // Every root is real and the largest is <= sigma1 + sigma2 + sigma3 <= sqrt(3) |S|_F, so
  // Newton's method from there decreases monotonically onto it. (Tighter starts from the
  // invariants of S^T S save steps but cost more in square roots than they save.)
  double x = std::sqrt(3.0 * norm2);
  bool converged = false;
  for (int step = 0; step < 60 && !converged; ++step)
  {
    const double value = ((x * x + c2) * x + c1) * x + c0;
    const double slope = (4.0 * x * x + 2.0 * c2) * x + c1;
    if (!(slope > 0.0))
    {
      break;
    }
    const double change = value / slope;
    x -= change;
    // Near the root the convergence is quadratic: one step after a 1e-9 change the
    // root is at rounding level.
    converged = std::abs(change) <= 1e-9 * x;
    if (converged)
    {
      x -= (((x * x + c2) * x + c1) * x + c0) / ((4.0 * x * x + 2.0 * c2) * x + c1);
    }
  }
  // The slope at the root is the product of the gaps to the other eigenvalues. When it is
  // small the largest eigenvalue is (nearly) repeated and the eigenvector ill-determined.
  const double slope = (4.0 * x * x + 2.0 * c2) * x + c1;
  if (!converged || !(x > 0.0) || !(slope > 1e-2 * x * x * x))
  {
    return rotationBySvd(s);
  }

  double a[4][4];
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      a[r][c] = n[r][c] - (r == c ? x : 0.0);
    }
  }
  minors(a, m01, m23);
  // adj(N - x I) = -slope * q q^T: its largest diagonal entry marks a column at least
  // half as long as the whole adjugate, hence far from rounding noise.
  double adjugate[4][4];
  adjugate[0][0] = a[1][1] * m23[5] - a[1][2] * m23[4] + a[1][3] * m23[3];
  adjugate[0][1] = -a[0][1] * m23[5] + a[0][2] * m23[4] - a[0][3] * m23[3];
  adjugate[0][2] = a[3][1] * m01[5] - a[3][2] * m01[4] + a[3][3] * m01[3];
  adjugate[0][3] = -a[2][1] * m01[5] + a[2][2] * m01[4] - a[2][3] * m01[3];
  adjugate[1][1] = a[0][0] * m23[5] - a[0][2] * m23[2] + a[0][3] * m23[1];
  adjugate[1][2] = -a[3][0] * m01[5] + a[3][2] * m01[2] - a[3][3] * m01[1];
  adjugate[1][3] = a[2][0] * m01[5] - a[2][2] * m01[2] + a[2][3] * m01[1];
  adjugate[2][2] = a[3][0] * m01[4] - a[3][1] * m01[2] + a[3][3] * m01[0];
  adjugate[2][3] = -a[2][0] * m01[4] + a[2][1] * m01[2] - a[2][3] * m01[0];
  adjugate[3][3] = a[2][0] * m01[3] - a[2][1] * m01[1] + a[2][2] * m01[0];
  for (int r = 1; r < 4; ++r)
  {
    for (int c = 0; c < r; ++c)
    {
      adjugate[r][c] = adjugate[c][r];
    }
  }
  int column = 0;
  for (int c = 1; c < 4; ++c)
  {
    if (std::abs(adjugate[c][c]) > std::abs(adjugate[column][column]))
    {
      column = c;
    }
  }
  Eigen::Vector4d q(adjugate[0][column], adjugate[1][column], adjugate[2][column], adjugate[3][column]);
  const double length2 = q.squaredNorm();
  if (!(length2 > 0.0) || !std::isfinite(length2))
  {
    return rotationBySvd(s);
  }
  // The rotation of a unit quaternion, with the normalisation applied once at the end.
  const double w = q(0), qx = q(1), qy = q(2), qz = q(3);
  Matrix3 rotation;
  rotation << w * w + qx * qx - qy * qy - qz * qz, 2.0 * (qx * qy - w * qz), 2.0 * (qx * qz + w * qy),
    2.0 * (qx * qy + w * qz), w * w - qx * qx + qy * qy - qz * qz, 2.0 * (qy * qz - w * qx),
    2.0 * (qx * qz - w * qy), 2.0 * (qy * qz + w * qx), w * w - qx * qx - qy * qy + qz * qz;
  return rotation * (1.0 / length2);
}

// Best rotations of every one-ring for the positions x (#V by 3, row-major so that a
// neighbour gather touches one cache line). Returns the rigidity energy and, when
// vertexEnergy is given, stores each vertex's share of it.
double fitRotations(const ArapPrecomputed& pre, const Points& x, std::vector<Matrix3>& rotations,
  Eigen::VectorXd* vertexEnergy)
{
  const Eigen::Index vertexCount = pre.rest.rows();
  rotations.resize(static_cast<size_t>(vertexCount));
  if (vertexEnergy)
  {
    vertexEnergy->resize(vertexCount);
  }
  const int* neighbor = pre.ringNeighbor.data();
  const double* weight = pre.ringWeight.data();
  const double* restPosition = pre.rest.data();
  const double* position = x.data();
  double total = 0.0;
  for (Eigen::Index i = 0; i < vertexCount; ++i)
  {
    const int begin = pre.ringStart[static_cast<size_t>(i)];
    const int end = pre.ringStart[static_cast<size_t>(i) + 1];
    const Vector3 xi(position[3 * i], position[3 * i + 1], position[3 * i + 2]);
    const Vector3 pi(restPosition[3 * i], restPosition[3 * i + 1], restPosition[3 * i + 2]);
    Matrix3 covariance = Matrix3::Zero();
    for (int k = begin; k < end; ++k)
    {
      const double* xj = position + 3 * neighbor[k];
      const double* pj = restPosition + 3 * neighbor[k];
      const Vector3 deformed(xi(0) - xj[0], xi(1) - xj[1], xi(2) - xj[2]);
      const Vector3 rest(pi(0) - pj[0], pi(1) - pj[1], pi(2) - pj[2]);
      const Vector3 weightedRest = weight[k] * rest;
      covariance.noalias() += weightedRest * deformed.transpose();
    }
    const Matrix3 rotation = rotationFromCovariance(covariance);
    rotations[static_cast<size_t>(i)] = rotation;

    // Summing the residuals rather than using sum_j w_j (|d_j|^2 + |e_j|^2) - 2 trace(R S)
    // avoids cancellation when the energy is near zero.
    double energy = 0.0;
    for (int k = begin; k < end; ++k)
    {
      const double* xj = position + 3 * neighbor[k];
      const double* pj = restPosition + 3 * neighbor[k];
      const Vector3 deformed(xi(0) - xj[0], xi(1) - xj[1], xi(2) - xj[2]);
      const Vector3 rest(pi(0) - pj[0], pi(1) - pj[1], pi(2) - pj[2]);
      energy += weight[k] * (deformed - rotation * rest).squaredNorm();
    }
    if (vertexEnergy)
    {
      (*vertexEnergy)(i) = energy;
    }
    total += energy;
  }
  return total;
}

double positionalEnergy(const ArapPrecomputed& pre, const Points& x, const Points& targets)
{
  return pre.lambda * (x - targets).squaredNorm();
}

// b_i = sum_j w_ij (R_i + R_j)(p_i - p_j) + lambda t_i = R_i (L p)_i + sum_j R_j w_ij e_ij + lambda t_i.
void assembleRightHandSide(const ArapPrecomputed& pre, const std::vector<Matrix3>& rotations,
  const Points& targets, Points& rhs)
{
  const Eigen::Index vertexCount = pre.rest.rows();
  rhs.resize(vertexCount, 3);
  const int* neighbor = pre.ringNeighbor.data();
  const double* weight = pre.ringWeight.data();
  const double* restPosition = pre.rest.data();
  for (Eigen::Index i = 0; i < vertexCount; ++i)
  {
    Vector3 sum = rotations[static_cast<size_t>(i)] * pre.restLaplacian.row(i).transpose();
    const double* pi = restPosition + 3 * i;
    for (int k = pre.ringStart[static_cast<size_t>(i)]; k < pre.ringStart[static_cast<size_t>(i) + 1]; ++k)
    {
      const double* pj = restPosition + 3 * neighbor[k];
      const Vector3 weightedRest = weight[k] * Vector3(pi[0] - pj[0], pi[1] - pj[1], pi[2] - pj[2]);
      sum.noalias() += rotations[static_cast<size_t>(neighbor[k])] * weightedRest;
    }
    rhs.row(i) = sum.transpose() + pre.lambda * targets.row(i);
  }
}

// x = A^-1 rhs for the three columns at once, with A(order, order) = L D L^T. The columns
// are interleaved (row-major #V by 3), so each pass over L serves all three. work is
// scratch space kept by the caller so that no iteration allocates.
void solveThreeColumns(const ArapFactorization& factorization, const Points& rhs, Points& work, Points& x)
{
  const auto& l = factorization.solver.matrixL().nestedExpression(); // strictly lower, unit diagonal
  const Eigen::VectorXd& d = factorization.solver.vectorD();
  const int* order = factorization.order.data();
  const Eigen::Index n = rhs.rows();
  work.resize(n, 3);
  for (Eigen::Index k = 0; k < n; ++k)
  {
    work.row(k) = rhs.row(order[k]);
  }
  const auto* outer = l.outerIndexPtr();
  const auto* inner = l.innerIndexPtr();
  const auto* count = l.innerNonZeroPtr(); // null when compressed
  const double* value = l.valuePtr();
  double* v = work.data();
  for (Eigen::Index j = 0; j < n; ++j)
  {
    const double y0 = v[3 * j], y1 = v[3 * j + 1], y2 = v[3 * j + 2];
    const auto end = count ? outer[j] + count[j] : outer[j + 1];
    for (auto p = outer[j]; p < end; ++p)
    {
      double* row = v + 3 * inner[p];
      row[0] -= value[p] * y0;
      row[1] -= value[p] * y1;
      row[2] -= value[p] * y2;
    }
  }
  for (Eigen::Index j = 0; j < n; ++j)
  {
    v[3 * j] /= d(j);
    v[3 * j + 1] /= d(j);
    v[3 * j + 2] /= d(j);
  }
  for (Eigen::Index j = n - 1; j >= 0; --j)
  {
    double s0 = v[3 * j], s1 = v[3 * j + 1], s2 = v[3 * j + 2];
    const auto end = count ? outer[j] + count[j] : outer[j + 1];
    for (auto p = outer[j]; p < end; ++p)
    {
      const double* row = v + 3 * inner[p];
      s0 -= value[p] * row[0];
      s1 -= value[p] * row[1];
      s2 -= value[p] * row[2];
    }
    v[3 * j] = s0;
    v[3 * j + 1] = s1;
    v[3 * j + 2] = s2;
  }
  x.resize(n, 3);
  for (Eigen::Index k = 0; k < n; ++k)
  {
    x.row(order[k]) = work.row(k);
  }
}

// Fill-reducing elimination order of the rings' graph (a symmetric pattern without
// diagonal, sorted, no duplicates: what AMD wants). Empty on failure.
std::vector<int> fillReducingOrder(const ArapPrecomputed& pre)
{
  const int n = static_cast<int>(pre.ringStart.size()) - 1;
  std::vector<int> order(static_cast<size_t>(n));
#ifdef HT_HAVE_CHOLMOD
  const int status = amd_order(n, pre.ringStart.data(), pre.ringNeighbor.data(), order.data(), nullptr, nullptr);
  if (status != AMD_OK && status != AMD_OK_BUT_JUMBLED)
  {
    order.clear();
  }
#else
  // Eigen's AMD silently returns the identity when the diagonal is missing.
  Eigen::SparseMatrix<double> pattern(n, n);
  pattern.reserve(Eigen::VectorXi::Constant(n, 1) +
    Eigen::Map<const Eigen::VectorXi>(pre.ringStart.data() + 1, n) -
    Eigen::Map<const Eigen::VectorXi>(pre.ringStart.data(), n));
  for (int i = 0; i < n; ++i)
  {
    pattern.insert(i, i) = 1.0;
    for (int k = pre.ringStart[static_cast<size_t>(i)]; k < pre.ringStart[static_cast<size_t>(i) + 1]; ++k)
    {
      pattern.insert(pre.ringNeighbor[static_cast<size_t>(k)], i) = 1.0;
    }
  }
  Eigen::AMDOrdering<int>::PermutationType permutation;
  Eigen::AMDOrdering<int>()(pattern, permutation);
  // Eigen's ordering functors return the inverse permutation: indices()(k) is the k-th pivot.
  order.assign(permutation.indices().data(), permutation.indices().data() + n);
#endif
  return order;
}

// Half the cotangents of the three corner angles of every triangle (#F by 3), 0 for a
// triangle of zero area to rounding.
Points halfCotangents(const SurfaceMesh& mesh)
{
  Points half(mesh.triangles.rows(), 3);
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f)
  {
    const Vector3 p0 = mesh.points.row(mesh.triangles(f, 0)).transpose();
    const Vector3 p1 = mesh.points.row(mesh.triangles(f, 1)).transpose();
    const Vector3 p2 = mesh.points.row(mesh.triangles(f, 2)).transpose();
    const Vector3 edge[3] = { p2 - p1, p0 - p2, p1 - p0 }; // edge[c] is opposite corner c
    const double doubleArea = edge[1].cross(edge[2]).norm();
    const double longest = std::max({ edge[0].squaredNorm(), edge[1].squaredNorm(), edge[2].squaredNorm() });
    const bool degenerate = !(doubleArea > degenerateTriangleRatio * longest);
    for (int c = 0; c < 3; ++c)
    {
      // Corner c sees edge[c+2] towards corner c+1 and -edge[c+1] towards corner c+2.
      half(f, c) = degenerate ? 0.0 : -0.5 * edge[(c + 2) % 3].dot(edge[(c + 1) % 3]) / doubleArea;
    }
  }
  return half;
}

struct RingEntry
{
  int neighbor;
  double weight;
};

// One-rings with summed cotangent weights, neighbours sorted. The edge opposite corner c
// of a triangle gets half the cotangent at c. Edges of degenerate triangles are present
// with contribution 0 so that the connectivity does not depend on the geometry. Each
// vertex visits its triangles in index order, so w_ij and w_ji are sums of the same terms
// in the same order and equal exactly. Built from a vertex-to-corner incidence rather
// than a list of all directed half-edges, which would need three times the scratch
// memory (see ArapFactorization on why that matters).
void buildRings(const SurfaceMesh& mesh, ArapPrecomputed& out)
{
  const size_t vertexCount = static_cast<size_t>(mesh.points.rows());
  const Eigen::Index triangleCount = mesh.triangles.rows();
  const Points half = halfCotangents(mesh);
  std::vector<int> cornerStart(vertexCount + 1, 0);
  for (Eigen::Index f = 0; f < triangleCount; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++cornerStart[static_cast<size_t>(mesh.triangles(f, c)) + 1];
    }
  }
  for (size_t i = 0; i < vertexCount; ++i)
  {
    cornerStart[i + 1] += cornerStart[i];
  }
  std::vector<int> corners(static_cast<size_t>(3 * triangleCount)); // 3 f + c, by vertex
  {
    std::vector<int> fill(cornerStart.begin(), cornerStart.end() - 1);
    for (Eigen::Index f = 0; f < triangleCount; ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        corners[static_cast<size_t>(fill[static_cast<size_t>(mesh.triangles(f, c))]++)] = static_cast<int>(3 * f + c);
      }
    }
  }

  out.ringStart.assign(vertexCount + 1, 0);
  out.ringNeighbor.clear();
  out.ringWeight.clear();
  // An upper bound (no edge shared); pages beyond the used part are never touched.
  out.ringNeighbor.reserve(corners.size() * 2);
  out.ringWeight.reserve(corners.size() * 2);
  std::vector<RingEntry> ring;
  int clampedDirected = 0;
  const auto byNeighbor = [](const RingEntry& x, const RingEntry& y) { return x.neighbor < y.neighbor; };
  for (size_t i = 0; i < vertexCount; ++i)
  {
    ring.clear();
    for (int k = cornerStart[i]; k < cornerStart[i + 1]; ++k)
    {
      const Eigen::Index f = corners[static_cast<size_t>(k)] / 3;
      const int c = corners[static_cast<size_t>(k)] % 3;
      const int next = mesh.triangles(f, (c + 1) % 3);
      const int previous = mesh.triangles(f, (c + 2) % 3);
      if (next != static_cast<int>(i))
      {
        ring.push_back({ next, half(f, (c + 2) % 3) });
      }
      if (previous != static_cast<int>(i))
      {
        ring.push_back({ previous, half(f, (c + 1) % 3) });
      }
    }
    std::stable_sort(ring.begin(), ring.end(), byNeighbor);
    for (auto it = ring.begin(); it != ring.end();)
    {
      double weight = 0.0;
      const int neighbor = it->neighbor;
      for (; it != ring.end() && it->neighbor == neighbor; ++it)
      {
        weight += it->weight;
      }
      if (!(weight >= arapMinimumWeight))
      {
        weight = arapMinimumWeight;
        ++clampedDirected;
      }
      out.ringNeighbor.push_back(neighbor);
      out.ringWeight.push_back(weight);
    }
    out.ringStart[i + 1] = static_cast<int>(out.ringNeighbor.size());
  }
  out.clampedEdgeCount = clampedDirected / 2;
}
}

Eigen::Matrix3d bestFitRotation(const Eigen::Matrix3d& covariance)
{
  return rotationFromCovariance(covariance);
}

Status arapPrecompute(const SurfaceMesh& rest, const ArapOptions& options, ArapPrecomputed& out)
{
  out = ArapPrecomputed();
  const Eigen::Index vertexCount = rest.points.rows();
  if (vertexCount == 0 || rest.triangles.rows() == 0)
  {
    return Status::failure("ARAP: the rest surface is empty (" + std::to_string(vertexCount) +
      " points, " + std::to_string(rest.triangles.rows()) + " triangles)");
  }
  if (!std::isfinite(options.positionalWeight) || !(options.positionalWeight > 0.0))
  {
    return Status::failure("ARAP: positionalWeight must be finite and > 0, got " +
      std::to_string(options.positionalWeight));
  }
  if (options.iterations < 0)
  {
    return Status::failure("ARAP: iterations must be >= 0, got " + std::to_string(options.iterations));
  }
  const Eigen::Index badPoint = firstNonFiniteRow(rest.points);
  if (badPoint >= 0)
  {
    return Status::failure("ARAP: the rest positions contain a NaN or infinite coordinate (vertex " +
      std::to_string(badPoint) + ")");
  }
  if (vertexCount > std::numeric_limits<int>::max() / 3)
  {
    return Status::failure("ARAP: too many vertices");
  }
  for (Eigen::Index f = 0; f < rest.triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int v = rest.triangles(f, c);
      if (v < 0 || v >= vertexCount)
      {
        return Status::failure("ARAP: triangle " + std::to_string(f) + " refers to vertex " +
          std::to_string(v) + ", the surface has " + std::to_string(vertexCount) + " points");
      }
    }
  }

  out.options = options;
  out.rest = rest.points;
  buildRings(rest, out);
  const Eigen::Index edgeCount = static_cast<Eigen::Index>(out.ringNeighbor.size());
  if (edgeCount == 0)
  {
    out = ArapPrecomputed();
    return Status::failure("ARAP: the rest surface has no edges (every triangle repeats a vertex)");
  }
  out.restLaplacian.setZero(vertexCount, 3);
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(vertexCount);
  for (Eigen::Index i = 0; i < vertexCount; ++i)
  {
    for (int k = out.ringStart[static_cast<size_t>(i)]; k < out.ringStart[static_cast<size_t>(i) + 1]; ++k)
    {
      const double w = out.ringWeight[static_cast<size_t>(k)];
      out.restLaplacian.row(i) += w * (rest.points.row(i) - rest.points.row(out.ringNeighbor[static_cast<size_t>(k)]));
      diagonal(i) += w;
    }
  }
  out.meanLaplacianDiagonal = diagonal.mean();
  out.lambda = options.positionalWeight * out.meanLaplacianDiagonal;

  auto factorization = std::make_shared<ArapFactorization>();
  factorization->order = fillReducingOrder(out);
  if (factorization->order.size() != static_cast<size_t>(vertexCount))
  {
    out = ArapPrecomputed();
    return Status::failure("ARAP: computing the fill-reducing ordering failed");
  }
  std::vector<int> position(static_cast<size_t>(vertexCount));
  for (Eigen::Index k = 0; k < vertexCount; ++k)
  {
    position[static_cast<size_t>(factorization->order[static_cast<size_t>(k)])] = static_cast<int>(k);
  }

  // Upper triangle of (2 L + lambda I)(order, order) in compressed columns, written
  // straight from the rings: column c holds the rows r < c of the permuted neighbours,
  // sorted, then the diagonal.
  Eigen::SparseMatrix<double> system(vertexCount, vertexCount);
  system.resizeNonZeros(vertexCount + edgeCount / 2);
  int* outer = system.outerIndexPtr();
  int* inner = system.innerIndexPtr();
  double* value = system.valuePtr();
  std::vector<std::pair<int, double>> column;
  int next = 0;
  for (Eigen::Index c = 0; c < vertexCount; ++c)
  {
    const int i = factorization->order[static_cast<size_t>(c)];
    column.clear();
    for (int k = out.ringStart[static_cast<size_t>(i)]; k < out.ringStart[static_cast<size_t>(i) + 1]; ++k)
    {
      const int r = position[static_cast<size_t>(out.ringNeighbor[static_cast<size_t>(k)])];
      if (r < c)
      {
        column.emplace_back(r, -2.0 * out.ringWeight[static_cast<size_t>(k)]);
      }
    }
    std::sort(column.begin(), column.end());
    outer[c] = next;
    for (const auto& entry : column)
    {
      inner[next] = entry.first;
      value[next++] = entry.second;
    }
    inner[next] = static_cast<int>(c);
    value[next++] = 2.0 * diagonal(i) + out.lambda;
  }
  outer[vertexCount] = next;

  factorization->solver.compute(system);
  // LDLT does not fail on an indefinite matrix, so positive definiteness is checked on D.
  if (factorization->solver.info() != Eigen::Success || !(factorization->solver.vectorD().minCoeff() > 0.0))
  {
    out = ArapPrecomputed();
    return Status::failure("ARAP: factoring the global system failed (not positive definite)");
  }
  out.factorization = std::move(factorization);
  return Status::success();
}

Status arapSolve(const ArapPrecomputed& pre, const Points& constraintTargets, const Points& initial,
  ArapResult& out, const ProgressCallback& progress)
{
  out = ArapResult();
  if (!pre.factorization)
  {
    return Status::failure("ARAP: the precomputation is missing or failed");
  }
  Status status = checkPositions(pre, constraintTargets, "the constraint targets");
  if (!status)
  {
    return status;
  }
  status = checkPositions(pre, initial, "the initial positions");
  if (!status)
  {
    return status;
  }

  const int iterations = pre.options.iterations;
  out.energyPerIteration.reserve(static_cast<size_t>(iterations) + 1);
  std::vector<Matrix3> rotations;
  Points x = initial;
  Points rhs;
  Points work;
  double rigidity = fitRotations(pre, x, rotations, &out.vertexEnergy);
  out.energyPerIteration.push_back(rigidity + positionalEnergy(pre, x, constraintTargets));
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    if (!reportProgress(progress, static_cast<double>(iteration) / iterations, "ARAP iteration"))
    {
      out = ArapResult();
      return Status::failure("cancelled");
    }
    assembleRightHandSide(pre, rotations, constraintTargets, rhs);
    solveThreeColumns(*pre.factorization, rhs, work, x);
    rigidity = fitRotations(pre, x, rotations, &out.vertexEnergy);
    out.energyPerIteration.push_back(rigidity + positionalEnergy(pre, x, constraintTargets));
  }
  if (!reportProgress(progress, 1.0, "ARAP iteration"))
  {
    out = ArapResult();
    return Status::failure("cancelled");
  }
  out.positions = std::move(x);
  return Status::success();
}

double arapEnergy(const ArapPrecomputed& pre, const Points& positions, const Points& targets)
{
  if (!pre.factorization || positions.rows() != pre.rest.rows() || targets.rows() != pre.rest.rows())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::vector<Matrix3> rotations;
  return fitRotations(pre, positions, rotations, nullptr) + positionalEnergy(pre, positions, targets);
}
}
