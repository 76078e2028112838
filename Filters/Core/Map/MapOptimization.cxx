#include "MapOptimization.h"
#include "SystemsAmg.h"

#include "BlasThreads.h"
#include "FlatElements.h"
#include "Parallel.h"

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#ifdef HT_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <cstdio>
#include <cstdlib>

namespace ht
{
namespace
{
constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr int64_t tetBlock = 4096; // fixed blocks: sums in block order, same bits on any thread count

using Matrix9 = Eigen::Matrix<double, 9, 9>;
using Vector9 = Eigen::Matrix<double, 9, 1>;

// d det(J) / dJ.
Eigen::Matrix3d cofactor(const Eigen::Matrix3d& J)
{
  Eigen::Matrix3d c;
  c.col(0) = J.col(1).cross(J.col(2));
  c.col(1) = J.col(2).cross(J.col(0));
  c.col(2) = J.col(0).cross(J.col(1));
  return c;
}

// The energy as a function of I2 = |J|_F^2 and D = det J, with its partial derivatives
// (the d2/dI2^2 term is zero).
struct Density
{
  double value = infinity;
  double d2 = 0, d3 = 0, d23 = 0, d33 = 0;
};

// chi(D, eps) and its first two derivatives in D; eps <= 0 gives chi = D, false for D <= 0
// (the barrier's infinity).
bool regularizedDeterminant(double D, double eps, double& chi, double& chi1, double& chi2)
{
  if (eps <= 0)
  {
    chi = D;
    chi1 = 1;
    chi2 = 0;
    return D > 0;
  }
  const double r = std::sqrt(eps * eps + D * D);
  // For D < 0 the sum (D + r) cancels; the equal form eps^2 / (2 (r - D)) does not.
  chi = D >= 0 ? 0.5 * (D + r) : 0.5 * eps * eps / (r - D);
  chi1 = chi / r;
  chi2 = 0.5 * eps * eps / (r * r * r);
  return true;
}

Density density(double I2, double D, double eps, double lambda, bool derivatives)
{
  Density f;
  double chi, chi1, chi2;
  if (!regularizedDeterminant(D, eps, chi, chi1, chi2))
    return f;
  const double a = 1.0 / std::cbrt(chi * chi); // chi^(-2/3)
  const double inv = 1.0 / chi;
  const double vol = D * D + 1;
  f.value = I2 * a / 3.0 + 0.5 * lambda * vol * inv;
  if (!derivatives)
    return f;
  f.d2 = a / 3.0;
  f.d3 = -2.0 / 9.0 * I2 * a * inv * chi1 + 0.5 * lambda * (2 * D * inv - vol * chi1 * inv * inv);
  f.d23 = -2.0 / 9.0 * a * inv * chi1;
  f.d33 = I2 / 3.0 * (10.0 / 9.0 * a * inv * inv * chi1 * chi1 - 2.0 / 3.0 * a * inv * chi2) +
    0.5 * lambda *
      (2 * inv - 4 * D * chi1 * inv * inv - vol * chi2 * inv * inv + 2 * vol * chi1 * chi1 * inv * inv * inv);
  return f;
}

// Signed SVD J = U diag(s) V^T with U, V rotations (s[2] carries the sign of det J).
void signedSvd(const Eigen::Matrix3d& J, Eigen::Matrix3d& U, Eigen::Vector3d& s, Eigen::Matrix3d& V)
{
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  U = svd.matrixU();
  V = svd.matrixV();
  s = svd.singularValues();
  if (U.determinant() < 0)
  {
    U.col(2) *= -1;
    s[2] *= -1;
  }
  if (V.determinant() < 0)
  {
    V.col(2) *= -1;
    s[2] *= -1;
  }
}

Eigen::Map<const Vector9> asVector(const Eigen::Matrix3d& M)
{
  return Eigen::Map<const Vector9>(M.data());
}

// The nine eigenpairs of the Hessian of f(I2, D) on vec(J): three scaling modes from the
// Hessian in the singular values, and a twist and a flip per pair of singular values.
// Eigenvalues below zero are set to zero when projected.
template <class Mode>
void hessianEigensystem(const Eigen::Matrix3d& J, const Density& f, bool projected, const Mode& mode)
{
  Eigen::Matrix3d U, V;
  Eigen::Vector3d s;
  signedSvd(J, U, s, V);
  const Eigen::Vector3d p(s[1] * s[2], s[0] * s[2], s[0] * s[1]); // d det / d s_i
  Eigen::Matrix3d A;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      A(i, j) = 2 * f.d23 * (s[i] * p[j] + s[j] * p[i]) + f.d33 * p[i] * p[j] +
        (i == j ? 2 * f.d2 : f.d3 * s[3 - i - j]);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> scaling(A);
  const auto clamp = [projected](double value) { return projected ? std::max(value, 0.0) : value; };
  for (int m = 0; m < 3; ++m)
  {
    const double value = clamp(scaling.eigenvalues()[m]);
    if (value != 0)
      mode(value, Eigen::Matrix3d(U * scaling.eigenvectors().col(m).asDiagonal() * V.transpose()));
  }
  const double r = std::sqrt(0.5);
  const int pairs[3][3] = { { 1, 2, 0 }, { 0, 2, 1 }, { 0, 1, 2 } };
  for (const auto& pair : pairs)
  {
    const int i = pair[0], j = pair[1], k = pair[2];
    Eigen::Matrix3d twist = Eigen::Matrix3d::Zero(), flip = Eigen::Matrix3d::Zero();
    twist(i, j) = r;
    twist(j, i) = -r;
    flip(i, j) = r;
    flip(j, i) = r;
    const double twistValue = clamp(2 * f.d2 + f.d3 * s[k]);
    const double flipValue = clamp(2 * f.d2 - f.d3 * s[k]);
    if (twistValue != 0)
      mode(twistValue, Eigen::Matrix3d(U * twist * V.transpose()));
    if (flipValue != 0)
      mode(flipValue, Eigen::Matrix3d(U * flip * V.transpose()));
  }
}

// The boundary triangles' term in their face plane, regularized like the tets' (d = 2):
// f(J) = (|J|_F^2 + lambda (det J^2 + 1)) / (2 chi(det J, eps)); at eps = 0 a barrier,
// +infinity for det J <= 0.
Density density2(double I2, double D, double eps, double lambda, bool derivatives)
{
  Density f;
  double chi, chi1, chi2;
  if (!regularizedDeterminant(D, eps, chi, chi1, chi2))
    return f;
  const double inv = 1.0 / chi;
  const double g = I2 + lambda * (D * D + 1);
  f.value = 0.5 * g * inv;
  if (!derivatives)
    return f;
  f.d2 = 0.5 * inv;
  f.d3 = lambda * D * inv - 0.5 * g * chi1 * inv * inv;
  f.d23 = -0.5 * chi1 * inv * inv;
  f.d33 = lambda * inv - 2 * lambda * D * chi1 * inv * inv - 0.5 * g * chi2 * inv * inv +
    g * chi1 * chi1 * inv * inv * inv;
  return f;
}

// The four eigenpairs of the 2D density's Hessian on vec(J) (as hessianEigensystem):
// two scaling modes, a twist (2 f_I2 + f_D) and a flip (2 f_I2 - f_D); projected.
template <class Mode>
void hessianEigensystem2(const Eigen::Matrix2d& J, const Density& f, const Mode& mode, bool projected = true)
{
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix2d U = svd.matrixU(), V = svd.matrixV();
  Eigen::Vector2d s = svd.singularValues();
  if (U.determinant() < 0)
  {
    U.col(1) *= -1;
    s[1] *= -1;
  }
  if (V.determinant() < 0)
  {
    V.col(1) *= -1;
    s[1] *= -1;
  }
  const Eigen::Vector2d p(s[1], s[0]);
  Eigen::Matrix2d A;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      A(i, j) = 2 * f.d23 * (s[i] * p[j] + s[j] * p[i]) + f.d33 * p[i] * p[j] + (i == j ? 2 * f.d2 : f.d3);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> scaling(A);
  const auto emit = [&](double value, const Eigen::Matrix2d& Q) {
    if (!projected || value > 0)
      mode(value, Q);
  };
  for (int m = 0; m < 2; ++m)
    emit(scaling.eigenvalues()[m], U * scaling.eigenvectors().col(m).asDiagonal() * V.transpose());
  const double r = std::sqrt(0.5);
  Eigen::Matrix2d twist, flip;
  twist << 0, r, -r, 0;
  flip << 0, r, r, 0;
  emit(2 * f.d2 + f.d3, U * twist * V.transpose());
  emit(2 * f.d2 - f.d3, U * flip * V.transpose());
}

// A boundary triangle of the energy in its face plane: the in-plane axes ordered so that
// an outward triangle is counter-clockwise, and the barycentric gradients of its source
// triangle (scaled so that its patch's area equals its face's).
struct TriangleTerm
{
  int v[3];
  int axes[2];
  double weight;
  Eigen::Matrix2d gradients; // column l: gradient of vertex l+1's barycentric coordinate
  Eigen::Vector2d gradient0;
};

Eigen::Matrix2d jacobianOf(const TriangleTerm& t, const Points& x)
{
  Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
  for (int l = 0; l < 2; ++l)
  {
    const Eigen::Vector2d edge(x(t.v[l + 1], t.axes[0]) - x(t.v[0], t.axes[0]),
      x(t.v[l + 1], t.axes[1]) - x(t.v[0], t.axes[1]));
    J += edge * t.gradients.col(l).transpose();
  }
  return J;
}

Eigen::Vector2d gradientOf(const TriangleTerm& t, int l)
{
  return l == 0 ? t.gradient0 : Eigen::Vector2d(t.gradients.col(l - 1));
}

// One tet of the energy.
struct Term
{
  int v[4];
  int tet; // its row in mesh.tets
  double weight;
  // Column l: the gradient of vertex l+1's barycentric coordinate; vertex 0's is minus
  // their sum (gradientOf), not stored: 104 bytes a tet, 6.2M tets at 1M vertices.
  Eigen::Matrix3d gradients;
};

Eigen::Matrix3d jacobianOf(const Term& t, const Points& x)
{
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  const Eigen::Vector3d x0 = x.row(t.v[0]).transpose();
  for (int l = 0; l < 3; ++l)
    J += (x.row(t.v[l + 1]).transpose() - x0) * t.gradients.col(l).transpose();
  return J;
}

// The barycentric gradient of local vertex l of a term.
Eigen::Vector3d gradientOf(const Term& t, int l)
{
  return l == 0 ? Eigen::Vector3d(-t.gradients.rowwise().sum()) : Eigen::Vector3d(t.gradients.col(l - 1));
}

// A boundary triangle seen in its face plane: its two in-plane axes in the order that
// makes an outward triangle counter-clockwise.
struct FaceTriangle
{
  int v[3];
  int axes[2];
};

double signedArea(const FaceTriangle& f, const Points& x)
{
  const double ax = x(f.v[0], f.axes[0]), ay = x(f.v[0], f.axes[1]);
  return (x(f.v[1], f.axes[0]) - ax) * (x(f.v[2], f.axes[1]) - ay) -
    (x(f.v[1], f.axes[1]) - ay) * (x(f.v[2], f.axes[0]) - ax);
}

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A tet's six vertex pairs, and the pair of local vertices a != b.
constexpr int kTetPairs[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
constexpr int kPairIndex[4][4] = { { -1, 0, 1, 2 }, { 0, -1, 3, 4 }, { 1, 3, -1, 5 }, { 2, 4, 5, -1 } };

class Optimizer
{
public:
  // surfaceOnly: no tets in the energy and the interior vertices fixed (the boundary's own
  // map on the cuboid's faces, its triangles the only terms).
  Optimizer(const TetMesh& mesh, const std::vector<unsigned char>& masks, const Eigen::Vector3d& scales,
    const MapOptimizationOptions& options, bool surfaceOnly = false)
    : mesh_(mesh), options_(options), n_(mesh.points.rows())
  {
    const Eigen::Index T = mesh.tets.rows();
    double sourceVolume = 0;
    std::vector<double> volumes(size_t(T), 0.0);
    for (Eigen::Index t = 0; t < T; ++t)
    {
      Eigen::Matrix3d edges;
      for (int l = 0; l < 3; ++l)
        edges.col(l) = (mesh.points.row(mesh.tets(t, l + 1)) - mesh.points.row(mesh.tets(t, 0))).transpose();
      volumes[size_t(t)] = edges.determinant() / 6.0;
      if (volumes[size_t(t)] > 0)
        sourceVolume += volumes[size_t(t)];
    }
    const double scale = std::cbrt(scales.prod() / sourceVolume);
    // The tets in the energy first, so that the terms are allocated once (at 1M vertices
    // they are 0.8 GB; grown by doubling, up to twice that).
    std::vector<int> kept;
    for (Eigen::Index t = 0; t < T && !surfaceOnly; ++t)
    {
      if (!(volumes[size_t(t)] > 0) || flatKind(&mesh.tets(t, 0), masks) != FlatKind::None)
      {
        ++excluded_;
        continue;
      }
      if (isHeld(mesh.tets(t, 0)) && isHeld(mesh.tets(t, 1)) && isHeld(mesh.tets(t, 2)) && isHeld(mesh.tets(t, 3)))
        continue; // a constant of a local solve
      kept.push_back(int(t));
    }
    terms_.reserve(kept.size());
    for (const int t : kept)
    {
      Term term;
      Eigen::Matrix3d edges;
      for (int l = 0; l < 4; ++l)
        term.v[l] = mesh.tets(t, l);
      term.tet = int(t);
      for (int l = 0; l < 3; ++l)
        edges.col(l) = scale * (mesh.points.row(term.v[l + 1]) - mesh.points.row(term.v[0])).transpose();
      // J = P inverse(edges): the rows of inverse(edges) are the barycentric gradients.
      const Eigen::Matrix3d inverse = edges.inverse();
      term.gradients = inverse.transpose();
      term.weight = volumes[size_t(t)] / sourceVolume;
      terms_.push_back(term);
    }
    // Free coordinates, numbered vertex by vertex.
    dof_.assign(size_t(3 * n_), -1);
    for (Eigen::Index i = 0; i < n_; ++i)
      for (int k = 0; k < 3; ++k)
        if (!((masks[size_t(i)] >> (2 * k)) & 3u) &&
          !(surfaceOnly && !masks[size_t(i)]) && !isHeld(int(i)))
          dof_[size_t(3 * i + k)] = freeCount_++;
  }

  // Boundary triangles as barrier terms (only where the boundary slides), with a total
  // weight of weight against the tets' 1.
  void setTriangles(const Points& source, const Triangles& triangles, const std::vector<int>& patches,
    const Eigen::Vector3d& scales, double weight)
  {
    triangles_.clear();
    std::array<double, PatchCount> patchArea{};
    std::vector<double> areas(size_t(triangles.rows()), 0.0);
    double total = 0;
    for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    {
      const Eigen::Vector3d a = source.row(triangles(f, 0)).transpose();
      areas[size_t(f)] = 0.5 * (source.row(triangles(f, 1)).transpose() - a)
                                 .cross(source.row(triangles(f, 2)).transpose() - a)
                                 .norm();
      patchArea[size_t(patches[size_t(f)])] += areas[size_t(f)];
      total += areas[size_t(f)];
    }
    for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    {
      if (!(areas[size_t(f)] > 0) || (isHeld(triangles(f, 0)) && isHeld(triangles(f, 1)) && isHeld(triangles(f, 2))))
        continue;
      const int patch = patches[size_t(f)], axis = patch / 2;
      const bool positive = patch % 2 == 0;
      TriangleTerm term;
      for (int l = 0; l < 3; ++l)
        term.v[l] = triangles(f, l);
      term.axes[0] = positive ? (axis + 1) % 3 : (axis + 2) % 3;
      term.axes[1] = positive ? (axis + 2) % 3 : (axis + 1) % 3;
      const double scale = std::sqrt(scales[(axis + 1) % 3] * scales[(axis + 2) % 3] / patchArea[size_t(patch)]);
      const Eigen::Vector3d a = source.row(term.v[0]).transpose();
      const Eigen::Vector3d b = source.row(term.v[1]).transpose() - a;
      const Eigen::Vector3d c = source.row(term.v[2]).transpose() - a;
      const Eigen::Vector3d e1 = b.normalized();
      const Eigen::Vector3d e2 = b.cross(c).cross(b).normalized(); // in plane, towards c
      Eigen::Matrix2d edges;
      edges << b.dot(e1), c.dot(e1), b.dot(e2), c.dot(e2);
      edges *= scale;
      const Eigen::Matrix2d inverse = edges.inverse();
      term.gradients = inverse.transpose();
      term.gradient0 = -term.gradients.rowwise().sum();
      term.weight = weight * areas[size_t(f)] / total;
      triangles_.push_back(term);
    }
  }

  bool isHeld(int vertex) const { return !options_.held.empty() && options_.held[size_t(vertex)]; }
  int freeCount() const { return freeCount_; }
  int termCount() const { return int(terms_.size()); }
  int triangleCount() const { return int(triangles_.size()); }
  int excludedCount() const { return excluded_; }

  // The tets (rows of mesh.tets) of the energy whose det J is below threshold.
  std::vector<int> tetsBelow(const Points& x, double threshold) const
  {
    std::vector<int> tets;
    for (const Term& term : terms_)
      if (jacobianOf(term, x).determinant() < threshold)
        tets.push_back(term.tet);
    return tets;
  }

  // For the trace: the tet of least det J, its vertices' patch masks and free coordinates.
  std::string describeWorst(const Points& x, const std::vector<unsigned char>& masks) const
  {
    size_t worst = 0;
    double least = infinity;
    for (size_t t = 0; t < terms_.size(); ++t)
      if (const double D = jacobianOf(terms_[t], x).determinant(); D < least)
        least = D, worst = t;
    std::string text = "worst tet det " + std::to_string(least) + " weight/mean " +
      std::to_string(terms_.empty() ? 0.0 : terms_[worst].weight * double(terms_.size())) + " vertices (mask/free):";
    for (int l = 0; l < 4 && !terms_.empty(); ++l)
    {
      const int v = terms_[worst].v[l];
      int free = 0;
      for (int k = 0; k < 3; ++k)
        free += dof_[size_t(3 * v + k)] >= 0;
      text += " " + std::to_string(int(masks[size_t(v)])) + "/" + std::to_string(free);
    }
    return text;
  }

  // E_eps(x); least det J and count of det J <= 0 on the side.
  double energy(const Points& x, double eps, double* minDet = nullptr, int* nonPositive = nullptr) const
  {
    const int64_t blocks = parallelBlocks(int64_t(terms_.size()), tetBlock);
    std::vector<double> sums(size_t(blocks), 0.0), mins(size_t(blocks), infinity);
    std::vector<int> counts(size_t(blocks), 0);
    parallelForBlocks(int64_t(terms_.size()), tetBlock, [&](int64_t b, int64_t begin, int64_t end) {
      double sum = 0, least = infinity;
      int count = 0;
      for (int64_t t = begin; t < end; ++t)
      {
        const Term& term = terms_[size_t(t)];
        const Eigen::Matrix3d J = jacobianOf(term, x);
        const double D = J.determinant();
        least = std::min(least, D);
        count += D <= 0;
        sum += term.weight * density(J.squaredNorm(), D, eps, options_.lambda, false).value;
      }
      sums[size_t(b)] = sum;
      mins[size_t(b)] = least;
      counts[size_t(b)] = count;
    });
    double total = 0;
    for (double s : sums)
      total += s;
    std::vector<double> triangleSums(size_t(parallelBlocks(int64_t(triangles_.size()), tetBlock)), 0.0);
    parallelForBlocks(int64_t(triangles_.size()), tetBlock, [&](int64_t b, int64_t begin, int64_t end) {
      double sum = 0;
      for (int64_t f = begin; f < end; ++f)
      {
        const TriangleTerm& term = triangles_[size_t(f)];
        const Eigen::Matrix2d J = jacobianOf(term, x);
        sum += term.weight * density2(J.squaredNorm(), J.determinant(), 0.0, options_.lambda, false).value;
      }
      triangleSums[size_t(b)] = sum;
    });
    for (double s : triangleSums)
      total += s;
    if (minDet)
      *minDet = terms_.empty() ? 0 : *std::min_element(mins.begin(), mins.end());
    if (nonPositive)
    {
      *nonPositive = 0;
      for (int c : counts)
        *nonPositive += c;
    }
    return total;
  }

  // A vertex's first and last free coordinate (-1, -1 when it has none).
  std::pair<int, int> freeRange(int vertex) const
  {
    int first = -1, last = -1;
    for (int k = 0; k < 3; ++k)
      if (const int d = dof_[size_t(3 * vertex + k)]; d >= 0)
      {
        if (first < 0)
          first = d;
        last = d;
      }
    return { first, last };
  }

  // The positions in hessian_'s values of the lower triangle of term t's 12 x 12 matrix
  // (lowerPositions' order; dofs its free coordinates, -1 fixed), from its pair offsets.
  // Column c of vertex lo holds lo's own coordinates from c on, then the same rows as its
  // first column: the pair offset counts those before vertex hi's block.
  void tetPositions(int64_t t, const int* dofs, int* out) const
  {
    const int* outer = hessian_.outerIndexPtr();
    const int* offsets = &pairOffsets_[size_t(t) * 6];
    const int* v = terms_[size_t(t)].v;
    // Per local coordinate: where its column starts, and its vertex's first and last free
    // coordinate.
    int start[12], firstFree[4], lastFree[4];
    for (int a = 0; a < 4; ++a)
    {
      firstFree[a] = lastFree[a] = -1;
      for (int k = 0; k < 3; ++k)
        if (const int d = dofs[3 * a + k]; d >= 0)
        {
          if (firstFree[a] < 0)
            firstFree[a] = d;
          lastFree[a] = d;
          start[3 * a + k] = outer[d];
        }
    }
    int e = 0;
    for (int p = 0; p < 12; ++p)
    {
      const int a = p / 3, row = dofs[p];
      for (int q = 0; q <= p; ++q, ++e)
      {
        const int b = q / 3, column = dofs[q];
        if (row < 0 || column < 0)
          out[e] = -1;
        else if (a == b) // the vertex's own block: its columns hold its later coordinates first
          out[e] = row >= column ? start[q] + (row - column) : start[p] + (column - row);
        else if (const int offset = offsets[kPairIndex[a][b]]; offset < 0)
          out[e] = -1;
        else if (v[a] > v[b]) // row in the higher vertex a, column of the lower vertex b
          out[e] = start[q] + (lastFree[b] - column + 1) + offset + (row - firstFree[a]);
        else
          out[e] = start[p] + (lastFree[a] - row + 1) + offset + (column - firstFree[b]);
      }
    }
  }

  // The pattern of the free coordinates' Hessian (lower triangle) and, per tet, its vertex
  // pairs' offsets (tetPositions), per boundary triangle its 21 entries' positions.
  // The positions in hessian_'s value array of the lower triangle of a term's local
  // matrix (size dofs, local[p] < 0 for a fixed coordinate), row by row: out[e] for
  // e = p (p + 1) / 2 + q, q <= p; -1 where a coordinate is fixed or the pattern has no
  // such entry.
  void lowerPositions(const int* local, int size, int* out) const
  {
    int e = 0;
    for (int p = 0; p < size; ++p)
      for (int q = 0; q <= p; ++q, ++e)
      {
        int row = local[p], column = local[q];
        if (row < 0 || column < 0)
          continue;
        if (row < column)
          std::swap(row, column);
        const int* first = hessian_.innerIndexPtr() + hessian_.outerIndexPtr()[column];
        const int* last = hessian_.innerIndexPtr() + hessian_.outerIndexPtr()[column + 1];
        const int* found = std::lower_bound(first, last, row);
        if (found != last && *found == row)
          out[e] = int(found - hessian_.innerIndexPtr());
      }
  }

  void buildPattern()
  {
    std::vector<std::vector<int>> neighbours(static_cast<size_t>(n_));
    for (const Term& t : terms_)
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          neighbours[size_t(t.v[a])].push_back(t.v[b]);
    // Without tets (surfaceOnly) the triangles make the pattern.
    if (terms_.empty())
      for (const TriangleTerm& t : triangles_)
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            neighbours[size_t(t.v[a])].push_back(t.v[b]);
    std::vector<Eigen::Index> columnStart(size_t(freeCount_) + 1, 0);
    std::vector<int> rows;
    for (Eigen::Index i = 0; i < n_; ++i)
    {
      auto& list = neighbours[size_t(i)];
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
      for (int k = 0; k < 3; ++k)
      {
        const int column = dof_[size_t(3 * i + k)];
        if (column < 0)
          continue;
        for (int j : list)
          for (int l = 0; l < 3; ++l)
          {
            const int row = dof_[size_t(3 * j + l)];
            if (row >= column)
              rows.push_back(row);
          }
        columnStart[size_t(column) + 1] = Eigen::Index(rows.size());
      }
      std::vector<int>().swap(list);
    }
    hessian_.resize(freeCount_, freeCount_);
    hessian_.resizeNonZeros(Eigen::Index(rows.size()));
    std::copy(columnStart.begin(), columnStart.end(), hessian_.outerIndexPtr());
    std::copy(rows.begin(), rows.end(), hessian_.innerIndexPtr());
    std::fill(hessian_.valuePtr(), hessian_.valuePtr() + rows.size(), 0.0);
    // Per tet, one offset per vertex pair instead of its 78 entries' positions (1/13 of
    // the memory: at 1M vertices 0.15 GB against 1.9 GB). The free coordinates are numbered
    // vertex by vertex, so a pair's block sits at the same place below each of the lower
    // vertex's own entries in its columns (tetPositions).
    pairOffsets_.assign(terms_.size() * 6, -1);
    parallelFor(int64_t(terms_.size()), tetBlock, [&](int64_t begin, int64_t end) {
      for (int64_t t = begin; t < end; ++t)
        for (int pair = 0; pair < 6; ++pair)
        {
          int lo = terms_[size_t(t)].v[kTetPairs[pair][0]], hi = terms_[size_t(t)].v[kTetPairs[pair][1]];
          if (hi < lo)
            std::swap(lo, hi);
          const auto [loFirst, loLast] = freeRange(lo);
          const int hiFirst = freeRange(hi).first;
          if (loFirst < 0 || hiFirst < 0 || lo == hi)
            continue;
          const int* first = hessian_.innerIndexPtr() + hessian_.outerIndexPtr()[loFirst];
          const int* last = hessian_.innerIndexPtr() + hessian_.outerIndexPtr()[loFirst + 1];
          const int* found = std::lower_bound(first, last, hiFirst);
          if (found != last && *found == hiFirst)
            pairOffsets_[size_t(t) * 6 + size_t(pair)] = int(found - first) - (loLast - loFirst + 1);
        }
    });
    // A boundary triangle's edges are tet edges (or, without tets, the pattern's own).
    trianglePositions_.assign(triangles_.size() * 21, -1);
    for (size_t f = 0; f < triangles_.size(); ++f)
    {
      int local[6];
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 2; ++c)
          local[2 * a + c] = dof_[size_t(3 * triangles_[f].v[a] + triangles_[f].axes[c])];
      lowerPositions(local, 6, &trianglePositions_[f * 21]);
    }
  }

  // Gradient (on the free coordinates) and the projected Hessian into hessian_.
  void assemble(const Points& x, double eps, Eigen::VectorXd& gradient)
  {
    gradient.setZero(freeCount_);
    std::fill(hessian_.valuePtr(), hessian_.valuePtr() + hessian_.nonZeros(), 0.0);
    // The local gradients and Hessians of a chunk of terms at a time (90 doubles a tet;
    // 16,384 tets a chunk made armadillo's assembly at 150k slower, 4.6 s against 2.6 s).
    constexpr int64_t chunk = 65536;
    std::vector<double> local;
    std::vector<int> localPositions; // a chunk's tets' 78 positions, found in parallel
    for (int64_t start = 0; start < int64_t(terms_.size()); start += chunk)
    {
      const int64_t count = std::min<int64_t>(chunk, int64_t(terms_.size()) - start);
      local.assign(size_t(count) * 90, 0.0);
      localPositions.resize(size_t(count) * 78);
      parallelFor(count, 1024, [&](int64_t begin, int64_t end) {
        for (int64_t c = begin; c < end; ++c)
        {
          const Term& term = terms_[size_t(start + c)];
          {
            int dofs[12];
            for (int a = 0; a < 4; ++a)
              for (int k = 0; k < 3; ++k)
                dofs[3 * a + k] = dof_[size_t(3 * term.v[a] + k)];
            tetPositions(start + c, dofs, &localPositions[size_t(c) * 78]);
          }
          double* out = &local[size_t(c) * 90];
          const Eigen::Matrix3d J = jacobianOf(term, x);
          const Density f = density(J.squaredNorm(), J.determinant(), eps, options_.lambda, true);
          if (!std::isfinite(f.value))
            continue;
          const Eigen::Matrix3d dF = 2 * f.d2 * J + f.d3 * cofactor(J);
          for (int a = 0; a < 4; ++a)
          {
            const Eigen::Vector3d g = term.weight * dF * gradientOf(term, a);
            for (int k = 0; k < 3; ++k)
              out[3 * a + k] = g[k];
          }
          double* h = out + 12;
          hessianEigensystem(J, f, true, [&](double value, const Eigen::Matrix3d& Q) {
            double y[12];
            for (int a = 0; a < 4; ++a)
            {
              const Eigen::Vector3d qa = Q * gradientOf(term, a);
              for (int k = 0; k < 3; ++k)
                y[3 * a + k] = qa[k];
            }
            const double w = term.weight * value;
            int e = 0;
            for (int p = 0; p < 12; ++p)
              for (int q = 0; q <= p; ++q, ++e)
                h[e] += w * y[p] * y[q];
          });
        }
      });
      const auto tetDofs = [&](int64_t c, int* dofs) {
        const Term& term = terms_[size_t(start + c)];
        for (int a = 0; a < 4; ++a)
          for (int k = 0; k < 3; ++k)
            dofs[3 * a + k] = dof_[size_t(3 * term.v[a] + k)];
      };
      scatter(count, 90, 12, tetDofs, localPositions.data(), 78, local.data(), gradient);
    }
    for (int64_t start = 0; start < int64_t(triangles_.size()); start += chunk)
    {
      const int64_t count = std::min<int64_t>(chunk, int64_t(triangles_.size()) - start);
      local.assign(size_t(count) * 27, 0.0);
      parallelFor(count, 1024, [&](int64_t begin, int64_t end) {
        for (int64_t c = begin; c < end; ++c)
        {
          const TriangleTerm& term = triangles_[size_t(start + c)];
          double* out = &local[size_t(c) * 27];
          const Eigen::Matrix2d J = jacobianOf(term, x);
          const Density d = density2(J.squaredNorm(), J.determinant(), 0.0, options_.lambda, true);
          if (!std::isfinite(d.value))
            continue;
          Eigen::Matrix2d dF;
          boundaryEnergyDensity(J, 0.0, options_.lambda, &dF);
          for (int a = 0; a < 3; ++a)
          {
            const Eigen::Vector2d g = term.weight * dF * gradientOf(term, a);
            out[2 * a] = g[0];
            out[2 * a + 1] = g[1];
          }
          double* h = out + 6;
          hessianEigensystem2(J, d, [&](double value, const Eigen::Matrix2d& Q) {
            double y[6];
            for (int a = 0; a < 3; ++a)
            {
              const Eigen::Vector2d qa = Q * gradientOf(term, a);
              y[2 * a] = qa[0];
              y[2 * a + 1] = qa[1];
            }
            int e = 0;
            for (int p = 0; p < 6; ++p)
              for (int q = 0; q <= p; ++q, ++e)
                h[e] += term.weight * value * y[p] * y[q];
          });
        }
      });
      const auto triangleDofs = [&](int64_t c, int* dofs) {
        const TriangleTerm& term = triangles_[size_t(start + c)];
        for (int a = 0; a < 3; ++a)
          for (int k = 0; k < 2; ++k)
            dofs[2 * a + k] = dof_[size_t(3 * term.v[a] + term.axes[k])];
      };
      scatter(count, 27, 6, triangleDofs, &trianglePositions_[size_t(start) * 21], 21, local.data(), gradient);
    }
  }

  // Adds count terms' local gradients and Hessians into the gradient and hessian_, in term
  // order: term c has `stride` doubles at local + c * stride, its gradientSize gradient
  // entries on the free coordinates dofsOf(c, out) gives (-1: fixed), then the lower
  // triangle of its Hessian, whose `entries` positions in hessian_'s values are at
  // positions + c * entries (-1: not in it). (Split between threads by ranges of the
  // targets it was no faster on armadillo: 0.72-0.91 s an assembly against 0.76-0.79.)
  template <class DofsOf>
  void scatter(int64_t count, int stride, int gradientSize, const DofsOf& dofsOf, const int* positions, int entries,
    const double* local, Eigen::VectorXd& gradient)
  {
    double* values = hessian_.valuePtr();
    int dofs[12];
    for (int64_t c = 0; c < count; ++c)
    {
      const double* out = local + c * stride;
      dofsOf(c, dofs);
      for (int p = 0; p < gradientSize; ++p)
        if (dofs[p] >= 0)
          gradient[dofs[p]] += out[p];
      const int* pos = positions + c * entries;
      for (int e = 0; e < entries; ++e)
        if (pos[e] >= 0)
          values[pos[e]] += out[gradientSize + e];
    }
  }

  const Eigen::SparseMatrix<double>& hessian() const { return hessian_; }
  const std::vector<int>& dofs() const { return dof_; }

private:
  const TetMesh& mesh_;
  MapOptimizationOptions options_;
  Eigen::Index n_;
  std::vector<Term> terms_;
  std::vector<int> dof_;
  int freeCount_ = 0;
  int excluded_ = 0;
  Eigen::SparseMatrix<double> hessian_;
  std::vector<int> pairOffsets_; // per term, 6: kTetPairs' offsets (-1: no block)
  std::vector<TriangleTerm> triangles_;
  std::vector<int> trianglePositions_;
};
}

double mapEnergyDensity(const Eigen::Matrix3d& J, double eps, double lambda, Eigen::Matrix3d* dF,
  Matrix9* H, bool projected)
{
  const Density f = density(J.squaredNorm(), J.determinant(), eps, lambda, dF || H);
  if (!std::isfinite(f.value))
    return f.value;
  if (dF)
    *dF = 2 * f.d2 * J + f.d3 * cofactor(J);
  if (H)
  {
    H->setZero();
    hessianEigensystem(J, f, projected, [&](double value, const Eigen::Matrix3d& Q) {
      const Vector9 q = asVector(Q);
      *H += value * q * q.transpose();
    });
  }
  return f.value;
}

double boundaryEnergyDensity(const Eigen::Matrix2d& J, double eps, double lambda, Eigen::Matrix2d* dF,
  Eigen::Matrix4d* H, bool projected)
{
  const Density f = density2(J.squaredNorm(), J.determinant(), eps, lambda, dF || H);
  if (!std::isfinite(f.value))
    return f.value;
  if (dF)
  {
    const Eigen::Matrix2d cof = (Eigen::Matrix2d() << J(1, 1), -J(1, 0), -J(0, 1), J(0, 0)).finished();
    *dF = 2 * f.d2 * J + f.d3 * cof;
  }
  if (H)
  {
    H->setZero();
    hessianEigensystem2(J, f, [&](double value, const Eigen::Matrix2d& Q) {
      const Eigen::Map<const Eigen::Vector4d> q(Q.data());
      *H += value * q * q.transpose();
    }, projected);
  }
  return f.value;
}

Status optimizeMap(const TetMesh& mesh, const std::vector<unsigned char>& masks,
  const Eigen::Vector3d& scales, const Triangles& boundaryTriangles,
  const std::vector<int>& patchOfTriangle, Points& parameter, MapOptimizationReport& report,
  const MapOptimizationOptions& options, const ProgressCallback& progress)
{
  const auto start = std::chrono::steady_clock::now();
  report = {};
  const Eigen::Index n = mesh.points.rows();
  if (parameter.rows() != n || Eigen::Index(masks.size()) != n ||
    Eigen::Index(patchOfTriangle.size()) != boundaryTriangles.rows())
    return Status::failure("map optimization: sizes of mesh, masks, map or boundary labels disagree");
  if (!(scales.minCoeff() > 0))
    return Status::failure("map optimization: the cuboid's scales must be positive");
  if (!options.held.empty() && Eigen::Index(options.held.size()) != n)
    return Status::failure("map optimization: the held vertices' flags do not match the mesh");
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    for (int l = 0; l < 4; ++l)
      if (mesh.tets(t, l) < 0 || mesh.tets(t, l) >= n)
        return Status::failure("map optimization: a tet refers to a vertex that does not exist");

  std::vector<FaceTriangle> faces;
  faces.reserve(size_t(boundaryTriangles.rows()));
  for (Eigen::Index f = 0; f < boundaryTriangles.rows(); ++f)
  {
    const int patch = patchOfTriangle[size_t(f)];
    if (patch < 0 || patch >= PatchCount)
      return Status::failure("map optimization: boundary triangle " + std::to_string(f) + " has no patch");
    const int axis = patch / 2;
    FaceTriangle face;
    for (int l = 0; l < 3; ++l)
      face.v[l] = boundaryTriangles(f, l);
    // Front/left/top lie at the scale (outward +axis), back/right/bottom at 0 (outward -axis).
    const bool positive = patch % 2 == 0;
    face.axes[0] = positive ? (axis + 1) % 3 : (axis + 2) % 3;
    face.axes[1] = positive ? (axis + 2) % 3 : (axis + 1) % 3;
    faces.push_back(face);
  }
  const auto boundaryPositive = [&](const Points& x) {
    for (const FaceTriangle& f : faces)
      if (!(signedArea(f, x) > 0))
        return false;
    return true;
  };
  Points x = parameter;
  for (Eigen::Index i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
    {
      const unsigned bits = (masks[size_t(i)] >> (2 * k)) & 3u;
      if (bits == 3u)
        return Status::failure("map optimization: vertex " + std::to_string(i) + " lies on two opposite patches");
      if (bits)
        x(i, k) = bits == 1u ? scales[k] : 0.0; // front/left/top: bit 2k; back/right/bottom: bit 2k+1
    }
  if (!boundaryPositive(x))
    return Status::failure("map optimization: the boundary is not one to one onto the cuboid's faces");

  // The phases of the header. The energy with the boundary sliding (its triangles in it)
  // is the one reported before and after.
  Optimizer sliding(mesh, masks, scales, options);
  sliding.setTriangles(mesh.points, boundaryTriangles, patchOfTriangle, scales, options.boundaryWeight);
  report.tets = sliding.termCount();
  report.excludedTets = sliding.excludedCount();
  report.freeVariables = sliding.freeCount();
  double minDet = 0;
  report.energyBefore = sliding.energy(x, 0.0, &minDet, &report.nonPositiveBefore);
  report.minJacobianBefore = minDet;
  if (std::getenv("HT_OPTIMIZE_TRACE"))
    std::fprintf(stderr, "%s\n", sliding.describeWorst(x, masks).c_str());
  const auto chiOf = [](double D, double eps) {
    const double r = std::sqrt(eps * eps + D * D);
    return D >= 0 ? 0.5 * (D + r) : 0.5 * eps * eps / (r - D);
  };
  const auto epsilonFor = [](double mu, double D) { return D < mu ? 2 * std::sqrt(mu * (mu - D)) : 0.0; };
  double eps = epsilonFor(options.initialChi, minDet);
  if (report.nonPositiveBefore == 0 && minDet > 0)
    report.iterationsToUntangle = 0;

  // Newton steps on one optimizer from eps on; allowedNonPositive >= 0: a step may not
  // leave more non-positive tets than that (0: every tet stays positive); -1: any. The
  // tet non-positive. Ends when it converges at eps = 0, stalls, or (untangleOnly) as
  // soon as every tet is positive.
  const auto outOfTime = [&] {
    if (options.timeLimitSeconds > 0 && secondsSince(start) >= options.timeLimitSeconds)
      report.timedOut = true;
    return report.timedOut;
  };
  const auto run = [&](Optimizer& optimizer, int allowedNonPositive, bool untangleOnly, double from,
                     double to) -> Status {
    if (optimizer.freeCount() == 0 || optimizer.termCount() + optimizer.triangleCount() == 0)
      return Status::success();
    auto setupStart = std::chrono::steady_clock::now();
    optimizer.buildPattern();
    report.assemblySeconds += secondsSince(setupStart);
#ifdef HT_HAVE_CHOLMOD
    using Solver = Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>;
#else
    using Solver = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>;
#endif
    auto solver = std::make_unique<Solver>();
    bool analyzed = false, factoredOnce = false;
    Eigen::VectorXd gradient, step;
    double regularization = 1e-10;
    const std::vector<int>& dof = optimizer.dofs();
    const auto moved = [&](const Points& base, double alpha) {
      Points y = base;
      for (Eigen::Index i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k)
          if (const int d = dof[size_t(3 * i + k)]; d >= 0)
            y(i, k) += alpha * step[d];
      return y;
    };
    int quietSteps = 0, lastConjugateGradients = 0;
    // The preconditioner (options.newtonSolver): an AMG hierarchy of the unknowns'
    // coordinates, or the factorization below.
    SystemsAmg amg;
    bool useAmg = options.newtonSolver == MapOptimizationOptions::NewtonSolver::Amg && SystemsAmg::available();
    // Automatic: decided at the first system, by the factorization's predicted cost.
    bool chooseSolver = options.newtonSolver == MapOptimizationOptions::NewtonSolver::Automatic &&
      optimizer.freeCount() >= options.amgMinUnknowns && SystemsAmg::available();
    std::vector<int> dofFunction;
    int amgFreshIterations = 0;
    if (useAmg || chooseSolver)
    {
      dofFunction.assign(size_t(optimizer.freeCount()), 0);
      for (size_t q = 0; q < dof.size(); ++q)
        if (dof[q] >= 0)
          dofFunction[size_t(dof[q])] = int(q % 3);
    }
    double leastSigma = options.minimumSigma;
    int fewest = std::numeric_limits<int>::max(), lastGain = report.iterations, previousNonPositive = -1;
    for (int iteration = 0; report.iterations < options.maxIterations; ++iteration)
    {
      if (outOfTime())
        return Status::success();
      if (!reportProgress(progress, from + (to - from) * double(report.iterations) / options.maxIterations,
            "map optimization"))
        return Status::failure("cancelled");
      const double before = optimizer.energy(x, eps);
      const int cgBefore = report.conjugateGradients, factorBefore = report.factorizations + report.amgSetups;
      auto phaseStart = std::chrono::steady_clock::now();
      optimizer.assemble(x, eps, gradient);
      const double stepAssemblySeconds = secondsSince(phaseStart);
      report.assemblySeconds += stepAssemblySeconds;
      phaseStart = std::chrono::steady_clock::now();
      const Eigen::SparseMatrix<double>& H = optimizer.hessian();
      const double meanDiagonal = H.diagonal().mean();
      // Inexact Newton: conjugate gradients on this step's system, preconditioned by the
      // factorization of an earlier one; a new factorization only when they do not
      // converge in a few iterations (a triangular solve costs far less than a
      // factorization of a 3D mesh). The same with an AMG hierarchy in place of the factor.
      const double shift = regularization * meanDiagonal;
      // d: the iterate from zero, returned whether or not it reached the tolerance (every
      // iterate of CG is a descent direction). rateRule: give up after a quarter of the
      // limit when the residual's rate so far would not reach the tolerance within it.
      // preconditionedNorm: converged when r^T M r falls by newtonTolerance^2 (M the
      // preconditioner), else when |r| falls by newtonTolerance. The first is the AMG
      // hierarchy's rule: with it, |r| can be small while the smooth part of the error,
      // the part the untangling needs, is not (TestMapOptimization's random folds: 200
      // steps and 7 tets left against 40 steps and none).
      const auto conjugateGradients = [&](const auto& precondition, int limit, bool rateRule, bool preconditionedNorm,
                                        Eigen::VectorXd& d) {
        const Eigen::VectorXd b = -gradient;
        d = Eigen::VectorXd::Zero(b.size());
        Eigen::VectorXd r = b, z, q;
        precondition(r, z);
        Eigen::VectorXd p = z;
        double rz = r.dot(z);
        const double target = options.newtonTolerance * b.norm();
        const double rzFirst = rz, rzTarget = options.newtonTolerance * options.newtonTolerance * rz;
        for (int k = 0; k < limit && rz > 0; ++k)
        {
          q = H.selfadjointView<Eigen::Lower>() * p;
          q += shift * p;
          const double curvature = p.dot(q);
          if (!(curvature > 0))
            break;
          const double a = rz / curvature;
          d += a * p;
          r -= a * q;
          ++report.conjugateGradients;
          if (!preconditionedNorm && r.norm() <= target)
          {
            lastConjugateGradients = k + 1;
            return true;
          }
          // A preconditioner gone stale shows in the rate: where the residual's reduction
          // so far would not reach the tolerance within the limit, renew it now rather
          // than after the limit's iterations.
          if (rateRule && k + 1 == std::max(2, limit / 4))
          {
            const double reduction = preconditionedNorm ? std::sqrt(rz / rzFirst) : r.norm() / b.norm();
            if (!(reduction < 1) || (k + 1) * std::log(options.newtonTolerance) / std::log(reduction) > limit)
              break;
          }
          precondition(r, z);
          const double rzNext = r.dot(z);
          if (preconditionedNorm && rzNext <= rzTarget)
          {
            lastConjugateGradients = k + 1;
            return true;
          }
          p = z + (rzNext / rz) * p;
          rz = rzNext;
        }
        lastConjugateGradients = limit;
        return false;
      };
      if (chooseSolver)
      {
        chooseSolver = false;
#ifdef HT_HAVE_CHOLMOD
        // The symbolic factorization predicts the factor's flops (it is needed for a
        // factorization anyway): AMG where one would cost more than amgMinFactorFlops.
        // The pattern alone (the shift's diagonal is in it): no copy of the matrix. Quiet:
        // past about 1M vertices the factor would have more entries than CHOLMOD's int
        // indices hold, and CHOLMOD says "problem too large" on stderr; its flops are
        // counted all the same, and AMG is the answer then.
        const int print = solver->cholmod().print;
        solver->cholmod().print = 0;
        solver->analyzePattern(H);
        solver->cholmod().print = print;
        analyzed = true;
        useAmg = solver->info() != Eigen::Success || solver->cholmod().fl > options.amgMinFactorFlops;
        if (std::getenv("HT_OPTIMIZE_TRACE"))
          std::fprintf(stderr, "analysis: n %d nnz(A) %lld lnz %.3g flops %.3g ordering %d: %s\n", int(H.rows()),
            (long long)H.nonZeros(), solver->cholmod().lnz, solver->cholmod().fl, solver->cholmod().selected,
            useAmg ? "AMG" : "the factorization");
        if (useAmg) // its symbolic factor is large where AMG is chosen, and not needed
        {
          solver = std::make_unique<Solver>();
          analyzed = false;
        }
#else
        useAmg = true;
#endif
      }
      bool solved = false;
      if (useAmg)
      {
        const auto cycle = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { amg.apply(r, z); };
        Eigen::VectorXd d;
        // A hierarchy of an earlier system is used while it takes at most twice the
        // iterations it took on its own system (and at least the factor's limit), with the
        // rate rule; a fresh one gets up to maxAmgIterations.
        if (amg.ready() && amg.rows() == H.rows())
          solved = conjugateGradients(
            cycle, std::max(options.maxConjugateGradients, 2 * amgFreshIterations), true, true, d);
        if (!solved)
        {
          if (Status set = amg.setup(H, shift, dofFunction); !set)
          {
            if (std::getenv("HT_OPTIMIZE_TRACE"))
              std::fprintf(stderr, "%s: the factorization from here on\n", set.message.c_str());
            useAmg = false;
          }
          else
          {
            ++report.amgSetups;
            solved = conjugateGradients(cycle, options.maxAmgIterations, false, true, d);
            // Not even a fresh hierarchy solves it (a heavily tangled map: seen on a cube
            // with random folds, never on a harmonic map's): this step is factored.
            // The stale limit follows the last fresh hierarchy that converged: an
            // unconverged one's count is the cap, not its need.
            if (!solved)
              ++report.amgUnconverged;
            else
              amgFreshIterations = lastConjugateGradients;
          }
        }
        if (solved)
          step = std::move(d);
      }
      // A factor whose last use took half the limit or more is gone stale: the step after
      // such a one failed at the limit as a rule (armadillo: 12-14 iterations, then 20).
      else if (factoredOnce && lastConjugateGradients < std::max(1, options.maxConjugateGradients / 2))
      {
        // The triangular solves are memory-bound: one BLAS thread is as fast on idle
        // cores and does not spin on busy ones.
        const ScopedBlasThreads singleThreaded(1);
        const auto backSolve = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { z = solver->solve(r); };
        Eigen::VectorXd d;
        solved = conjugateGradients(backSolve, options.maxConjugateGradients, true, false, d);
        if (solved)
          step = std::move(d);
      }
      const double cgSeconds = secondsSince(phaseStart);
      bool factored = solved;
      for (int attempt = 0; attempt < 8 && !factored; ++attempt)
      {
        Eigen::SparseMatrix<double> A = H;
        for (Eigen::Index c = 0; c < A.cols(); ++c)
          A.coeffRef(c, c) += regularization * meanDiagonal;
        if (!analyzed)
        {
          solver->analyzePattern(A);
          analyzed = true;
#ifdef HT_HAVE_CHOLMOD
          // The factor's size and cost (CHOLMOD picks METIS here on 3D meshes).
          if (std::getenv("HT_OPTIMIZE_TRACE"))
            std::fprintf(stderr, "analysis: n %d nnz(A) %lld lnz %.3g flops %.3g ordering %d\n", int(A.rows()),
              (long long)A.nonZeros(), solver->cholmod().lnz, solver->cholmod().fl, solver->cholmod().selected);
#endif
        }
        solver->factorize(A);
        ++report.factorizations;
        factored = solver->info() == Eigen::Success;
        if (!factored)
          regularization *= 100;
      }
      if (!factored)
        return Status::failure("map optimization: the Newton system could not be factored");
      if (!solved)
      {
        step = solver->solve(-gradient);
        factoredOnce = true;
        lastConjugateGradients = 0;
      }
      const double stepSolveSeconds = secondsSince(phaseStart);
      report.factorSeconds += stepSolveSeconds;
      double slope = gradient.dot(step);
      if (!(slope < 0) || !step.allFinite())
      {
        step = -gradient;
        slope = -gradient.squaredNorm();
      }
      phaseStart = std::chrono::steady_clock::now();
      double alpha = 1, after = before;
      bool accepted = false;
      int rejected = 0;
      for (int halving = 0; halving < options.maxLineSearchHalvings; ++halving, alpha *= 0.5)
      {
        Points y = moved(x, alpha);
        if (!boundaryPositive(y))
        {
          ++rejected;
          continue;
        }
        int nonPositive = 0;
        const double e = optimizer.energy(y, eps, nullptr, &nonPositive);
        if (allowedNonPositive >= 0 && nonPositive > allowedNonPositive)
        {
          ++rejected;
          continue;
        }
        if (std::isfinite(e) && e <= before + 1e-4 * alpha * slope)
        {
          x = std::move(y);
          after = e;
          accepted = true;
          break;
        }
      }
      report.lineSearchSeconds += secondsSince(phaseStart);
      ++report.iterations;
      int nonPositive = 0;
      optimizer.energy(x, 0.0, &minDet, &nonPositive);
      if (std::getenv("HT_OPTIMIZE_TRACE"))
        std::fprintf(stderr, "it %d free %d eps %.3g E %.6g -> %.6g alpha %.3g (rejected %d) nonpos %d minDet %.3g cg %d factor %d s %.3f %.3f %.3f\n",
          report.iterations, optimizer.freeCount(), eps, before, after, alpha, rejected, nonPositive, minDet,
          report.conjugateGradients - cgBefore, report.factorizations + report.amgSetups - factorBefore, stepAssemblySeconds, cgSeconds,
          stepSolveSeconds - cgSeconds);
      if (report.iterationsToUntangle < 0 && nonPositive == 0 && minDet > 0)
        report.iterationsToUntangle = report.iterations;
      if (untangleOnly && nonPositive == 0 && minDet > 0)
        return Status::success();
      if (allowedNonPositive > 0 && nonPositive == 0 && minDet > 0)
      {
        // The last inverted tets came free: the barrier energy from here on.
        allowedNonPositive = 0;
        eps = 0;
        quietSteps = 0;
        continue;
      }
      // Untangling that has not lowered the count of non-positive tets for a while is
      // stuck in this setting (e.g. a tet whose fold only the boundary can undo).
      // Progress: fewer non-positive tets, or a step that lowered the energy by a good
      // share (a squeezed boundary relaxing before the tets can follow), or a full Newton
      // step that changed the tangle while eps falls and it is more than twice the fewest
      // seen (a squeezed solid relaxing: its count rises for a while before it falls;
      // armadillo's limbs, 6x). A tangle that no step changes (tets whose det only follows
      // eps down), or one that flickers near its fewest (2, 3, 2 tets), is not progress.
      const bool moving = accepted && alpha == 1 && eps > 0 && nonPositive != previousNonPositive &&
        int64_t(nonPositive) > 2 * int64_t(fewest); // fewest starts at INT_MAX
      previousNonPositive = nonPositive;
      if (nonPositive < fewest || moving ||
        (accepted && (before - after) > options.progressDecrease * std::abs(before)))
      {
        fewest = std::min(fewest, nonPositive);
        lastGain = report.iterations;
      }
      else
      {
        // The caller's check of the tets left (options.stuckCheck), at every step without
        // progress: it costs little against a step (flips on armadillo: 0.06 s), and as the
        // stuck tets' det follows eps down the flips come within reach (armadillo: none
        // clear them at det -0.03, they do at -6e-4).
        if (untangleOnly && options.held.empty() && accepted && nonPositive > 0 && options.stuckCheck)
        {
          ++report.stuckChecks;
          if (options.stuckCheck(x))
          {
            report.endedByStuckCheck = true;
            if (std::getenv("HT_OPTIMIZE_TRACE"))
              std::fprintf(stderr, "stuck check: %d non-positive, the caller takes over\n", nonPositive);
            return Status::success();
          }
        }
        if (untangleOnly && report.iterations - lastGain >= options.stallIterations)
          return Status::success();
      }
      if (!accepted)
      {
        if (eps > 0)
        {
          eps = epsilonFor((1 - options.minimumSigma) * chiOf(minDet, eps), minDet);
          continue;
        }
        report.stalled = true;
        return Status::success();
      }
      const double decrease = (before - after) / std::max(std::abs(before), 1e-300);
      // With tets left inverted (allowedNonPositive > 0) eps stays: lowering it would only
      // press those tets flat, which the flips after this have to undo.
      if (eps > 0 && allowedNonPositive <= 0)
      {
        // A full Newton step means the map follows eps easily: the least decrease of chi
        // doubles (up to 0.3); a shortened step sets it back to minimumSigma.
        leastSigma = alpha == 1 ? std::min(options.maximumSigma, 2 * leastSigma) : options.minimumSigma;
        const double sigma = std::max(decrease, leastSigma);
        eps = epsilonFor((1 - sigma) * chiOf(minDet, eps), minDet);
      }
      if (!untangleOnly && (eps == 0 || allowedNonPositive > 0) && decrease < options.tolerance)
      {
        if (++quietSteps >= 2)
          return Status::success();
      }
      else
        quietSteps = 0;
    }
    return Status::success();
  };
  if (options.surfaceOnly)
  {
    // The boundary's map alone: its triangles' barrier energy (eps = 0) from the one-to-one
    // start, the interior where it is; the line search keeps every triangle positive.
    Optimizer surface(mesh, masks, scales, options, true);
    surface.setTriangles(mesh.points, boundaryTriangles, patchOfTriangle, scales, 1.0);
    report.tets = 0;
    report.freeVariables = surface.freeCount();
    report.energyBefore = surface.energy(x, 0.0);
    eps = 0;
    const Status ok = run(surface, -1, false, 0.0, 1.0);
    if (!ok)
      return ok;
    report.energyAfter = surface.energy(x, 0.0);
    report.nonPositiveAfter = report.nonPositiveBefore;
    report.minJacobianAfter = report.minJacobianBefore;
    parameter = x;
    report.seconds = secondsSince(start);
    if (std::getenv("HT_OPTIMIZE_TRACE"))
      std::fprintf(stderr, "boundary alone: %d steps, energy %g -> %g, %.2f s: assembly %.2f solve %.2f line search %.2f, %d factorizations, %d CG iterations\n",
        report.iterations, report.energyBefore, report.energyAfter, report.seconds, report.assemblySeconds,
        report.factorSeconds, report.lineSearchSeconds, report.factorizations, report.conjugateGradients);
    return Status::success();
  }
  {
    int nonPositive = 0;
    sliding.energy(x, 0.0, &minDet, &nonPositive);
    if (nonPositive > 0 || !(minDet > 0))
    {
      // Untangling with the boundary sliding (the line search keeps it one to one).
      const Status ok = run(sliding, -1, true, 0.0, 0.6);
      if (!ok)
        return ok;
      sliding.energy(x, 0.0, &minDet, &nonPositive);
    }
    if (report.timedOut)
      ; // the map as the untangling left it
    else if (nonPositive == 0 && minDet > 0)
    {
      // Every tet is positive: the barrier energy itself (eps = 0), whose Newton steps
      // see the walls that the line search enforces.
      eps = 0;
      if (options.held.empty() && minDet < options.pressedDeterminant)
      {
        // Tets pressed nearly flat (an untangling that ended with a few stuck ones, flips
        // that turned them barely positive): the barrier lifts a det by half of itself a
        // Newton step, so from 1e-10 that is dozens of steps of the whole map. The region
        // around them first, alone, the rest held: the same steps on a small system.
        const auto pressedStart = std::chrono::steady_clock::now();
        const double leastBefore = minDet;
        const std::vector<int> pressed = sliding.tetsBelow(x, options.pressedDeterminant);
        const std::vector<int> region = tetsWithinRings(mesh, pressed, options.pressedRings);
        if (2 * region.size() < size_t(mesh.tets.rows()))
        {
          MapOptimizationOptions local = options;
          local.held = heldOutside(mesh, region);
          Optimizer around(mesh, masks, scales, local);
          around.setTriangles(mesh.points, boundaryTriangles, patchOfTriangle, scales, options.boundaryWeight);
          // Its steps do not count against the whole map's maxIterations (added at the end).
          const int iterationsBefore = report.iterations;
          const Status ok = run(around, 0, false, 0.6, 0.6);
          if (!ok)
            return ok;
          report.pressedTets = int(pressed.size());
          report.pressedRegionTets = int(region.size());
          report.pressedIterations = report.iterations - iterationsBefore;
          report.iterations = iterationsBefore;
          report.pressedSeconds = secondsSince(pressedStart);
          if (std::getenv("HT_OPTIMIZE_TRACE"))
          {
            double least = 0;
            sliding.energy(x, 0.0, &least);
            std::fprintf(stderr, "pressed tets: %d below %g, region %d tets, %d steps, %.2f s, least det %.3g -> %.3g\n",
              report.pressedTets, options.pressedDeterminant, report.pressedRegionTets, report.pressedIterations,
              report.pressedSeconds, leastBefore, least);
          }
          eps = 0;
        }
      }
      const Status ok = run(sliding, 0, false, 0.6, 1.0);
      if (!ok)
        return ok;
    }
    else
    {
      report.stalled = true;
      if (options.polishTangled)
      {
        // Tets that stay inverted: the rest of the map is still optimized at the last
        // eps, no step adding a non-positive tet.
        const Status ok = run(sliding, nonPositive, false, 0.6, 1.0);
        if (!ok)
          return ok;
      }
    }
    report.iterations += report.pressedIterations;
    report.finalEpsilon = eps;
    report.energyAfter = sliding.energy(x, 0.0, &minDet, &report.nonPositiveAfter);
    report.minJacobianAfter = minDet;
  }
  if (report.nonPositiveAfter <= report.nonPositiveBefore)
    parameter = x;
  else
  {
    report.energyAfter = report.energyBefore;
    report.minJacobianAfter = report.minJacobianBefore;
    report.nonPositiveAfter = report.nonPositiveBefore;
  }
  report.seconds = secondsSince(start);
  if (std::getenv("HT_OPTIMIZE_TRACE"))
    std::fprintf(stderr, "optimization: %.2f s: assembly %.2f solve %.2f line search %.2f, %d factorizations, %d AMG setups (%d unconverged), %d CG iterations\n",
      report.seconds, report.assemblySeconds, report.factorSeconds, report.lineSearchSeconds, report.factorizations,
      report.amgSetups, report.amgUnconverged, report.conjugateGradients);
  reportProgress(progress, 1.0, "map optimization: done");
  return Status::success();
}
}
