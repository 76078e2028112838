#include "Untangle.h"

#include "BoundarySurface.h"
#include "FlatElements.h"
#include "MapQuality.h"

#include <Eigen/Dense>

#include <algorithm>
#include <bitset>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <limits>
#include <string>
#include <thread>
#include <cstdio>
#include <cstdlib>

namespace ht
{
namespace
{
// x^(-1/3) for normal x > 0: a bit-level first guess and four Newton steps, accurate to
// rounding and free of divisions (std::cbrt dominated the energy otherwise).
double inverseCubeRoot(double x)
{
  uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = 0x553ef0ff289dd796ull - bits / 3;
  double y;
  std::memcpy(&y, &bits, sizeof y);
  const double third = x / 3.0;
  for (int k = 0; k < 4; ++k)
    y *= 4.0 / 3.0 - third * (y * y * y);
  return y;
}

// chi(D, eps) = (D + r) / 2 with r = sqrt(eps^2 + D^2), and what its derivatives need:
// chi' = chi / r, chi'' = eps^2 / (2 r^3). For D < 0 the sum cancels, so the equal form
// eps^2 / (2 (r - D)) is used.
struct Chi
{
  double value, inverse, inverseR;
};

Chi chi(double D, double eps)
{
  const double r = std::sqrt(eps * eps + D * D);
  const double value = D >= 0 ? 0.5 * (D + r) : 0.5 * eps * eps / (r - D);
  return { value, 1.0 / value, 1.0 / r };
}

// A tet of the energy: vertices, weight and the inverse of its reference edge matrix.
struct TetTerm
{
  int v[4];
  double weight;
  Eigen::Matrix3d inverseReference;
};

// A boundary triangle of the energy, seen in its face plane: the in-plane coordinates
// (axes) are ordered so that an outward triangle is counter-clockwise.
struct TriangleTerm
{
  int v[3];
  int patch;
  int axes[2];
  double weight;
  Eigen::Matrix2d inverseReference;
};

// Runs work(begin, end, chunk) over [0, count) in `threads` contiguous chunks.
template <class Work>
void runChunks(int count, int threads, const Work& work)
{
  if (threads <= 1 || count < 16384)
  {
    work(0, count, 0);
    return;
  }
  std::vector<std::thread> pool;
  for (int c = 1; c < threads; ++c)
    pool.emplace_back([&, c] {
      work(int(int64_t(count) * c / threads), int(int64_t(count) * (c + 1) / threads), c);
    });
  work(0, int(int64_t(count) / threads), 0);
  for (auto& thread : pool)
    thread.join();
}

// The barycentric gradient of local vertex k of a term: row k-1 of the inverse
// reference, minus their sum for k = 0.
template <class Matrix>
auto barycentricGradient(const Matrix& inverseReference, int k)
{
  using Vector = Eigen::Matrix<double, Matrix::RowsAtCompileTime, 1>;
  return k == 0 ? Vector(-inverseReference.colwise().sum().transpose())
                : Vector(inverseReference.row(k - 1).transpose());
}

class Untangler
{
public:
  Untangler(const TetMesh& source, const std::vector<unsigned char>& masks,
    const UntangleOptions& options)
    : source_(source), options_(options), n_(source.points.rows())
  {
    fixed_.assign(size_t(3 * n_), 0);
    for (Eigen::Index i = 0; i < n_; ++i)
      for (int k = 0; k < 3; ++k)
        fixed_[size_t(3 * i + k)] = (masks[size_t(i)] >> (2 * k)) & 3u ? 1 : 0;
    threads_ = options.threads > 0 ? options.threads
                                   : std::max(1, int(std::thread::hardware_concurrency()));
    tetStart_.assign(size_t(n_ + 1), 0);
    for (Eigen::Index t = 0; t < source.tets.rows(); ++t)
      for (int k = 0; k < 4; ++k)
        ++tetStart_[size_t(source.tets(t, k) + 1)];
    for (Eigen::Index i = 0; i < n_; ++i)
      tetStart_[size_t(i + 1)] += tetStart_[size_t(i)];
    tetsOfVertex_.resize(size_t(tetStart_.back()));
    std::vector<int> fill(tetStart_.begin(), tetStart_.end() - 1);
    for (Eigen::Index t = 0; t < source.tets.rows(); ++t)
      for (int k = 0; k < 4; ++k)
        tetsOfVertex_[size_t(fill[size_t(source.tets(t, k))]++)] = int(t);
  }

  Points positions; // #V by 3, the current map
  bool useTriangles = true; // boundary triangles in the energy, else only counted
  bool useTets = true;      // tets in the energy
  double triangleEpsilon = 0; // > 0: the eps of the triangle terms, whatever the schedule's

  void resetRegion() { inRegion_.clear(); }

  // Fixes (or frees again) the in-plane coordinates of boundary vertices.
  void holdBoundary(const std::vector<unsigned char>& masks, bool hold)
  {
    for (Eigen::Index i = 0; i < n_; ++i)
      for (int k = 0; k < 3; ++k)
        fixed_[size_t(3 * i + k)] = (hold && masks[size_t(i)]) || ((masks[size_t(i)] >> (2 * k)) & 3u);
  }

  // --- what the energy may contain -------------------------------------------------

  // Tets of the energy and their references: J maps the source tet scaled by
  // referenceScale onto the parameter tet; weights are volume fractions.
  void setTets(const std::vector<char>& included, double referenceScale)
  {
    allTets_.clear();
    double total = 0;
    for (Eigen::Index t = 0; t < source_.tets.rows(); ++t)
    {
      if (!included[size_t(t)])
        continue;
      TetTerm term;
      Eigen::Matrix3d edges;
      for (int k = 0; k < 4; ++k)
        term.v[k] = source_.tets(t, k);
      for (int k = 0; k < 3; ++k)
        edges.col(k) = referenceScale *
          (source_.points.row(term.v[k + 1]) - source_.points.row(term.v[0])).transpose();
      term.weight = edges.determinant() / 6.0;
      term.inverseReference = edges.inverse();
      total += term.weight;
      allTets_.push_back(term);
    }
    for (TetTerm& term : allTets_)
      term.weight /= total;
  }

  // Boundary triangles with exactly one common patch bit, each against its source
  // triangle scaled so that every patch's area matches its face's.
  void setTriangles(const Triangles& triangles, const std::vector<int>& patchOfTriangle,
    const Eigen::Vector3d& scales, double weight)
  {
    allTriangles_.clear();
    std::array<double, PatchCount> patchArea{};
    std::vector<double> areas(size_t(triangles.rows()), 0.0);
    double total = 0;
    for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    {
      const Eigen::Vector3d a = source_.points.row(triangles(f, 0)).transpose();
      const Eigen::Vector3d b = source_.points.row(triangles(f, 1)).transpose();
      const Eigen::Vector3d c = source_.points.row(triangles(f, 2)).transpose();
      areas[size_t(f)] = 0.5 * (b - a).cross(c - a).norm();
      total += areas[size_t(f)];
      if (patchOfTriangle[size_t(f)] >= 0)
        patchArea[size_t(patchOfTriangle[size_t(f)])] += areas[size_t(f)];
    }
    for (Eigen::Index f = 0; f < triangles.rows(); ++f)
    {
      const int patch = patchOfTriangle[size_t(f)];
      if (patch < 0 || !(areas[size_t(f)] > 0))
        continue;
      const int axis = patch / 2;
      const double faceArea = scales[(axis + 1) % 3] * scales[(axis + 2) % 3];
      const double s = std::sqrt(faceArea / patchArea[size_t(patch)]);
      TriangleTerm term;
      for (int k = 0; k < 3; ++k)
        term.v[k] = triangles(f, k);
      term.patch = patch;
      term.axes[0] = (axis + (patch % 2 == 0 ? 1 : 2)) % 3;
      term.axes[1] = (axis + (patch % 2 == 0 ? 2 : 1)) % 3;
      const Eigen::Vector3d a = source_.points.row(term.v[0]).transpose();
      const Eigen::Vector3d e1 = source_.points.row(term.v[1]).transpose() - a;
      const Eigen::Vector3d e2 = source_.points.row(term.v[2]).transpose() - a;
      const Eigen::Vector3d x = e1.normalized();
      const Eigen::Vector3d y = e1.cross(e2).normalized().cross(x);
      Eigen::Matrix2d edges;
      edges << e1.dot(x), e2.dot(x), e1.dot(y), e2.dot(y);
      edges *= s;
      term.inverseReference = edges.inverse();
      term.weight = weight * areas[size_t(f)] / total;
      allTriangles_.push_back(term);
    }
  }

  // --- exact orientation -----------------------------------------------------------

  int tetOrientation(const TetTerm& term) const
  {
    return orientation3d(&positions(term.v[0], 0), &positions(term.v[1], 0),
      &positions(term.v[2], 0), &positions(term.v[3], 0));
  }

  // The triangle lies exactly in its face plane, so the orientation of the tet it makes
  // with any point on the inner side is exactly its in-plane orientation (an outward
  // triangle followed by an inner point is a negative tet).
  int triangleOrientation(const TriangleTerm& term) const
  {
    const int axis = term.patch / 2;
    Eigen::RowVector3d inner = positions.row(term.v[0]);
    inner[axis] += (term.patch % 2 == 0 ? -1.0 : 1.0) * (1.0 + std::abs(inner[axis]));
    return -orientation3d(&positions(term.v[0], 0), &positions(term.v[1], 0),
      &positions(term.v[2], 0), inner.data());
  }

  struct Tangles
  {
    int invertedTets = 0, flatTets = 0, foldedTriangles = 0;
    int total() const { return invertedTets + flatTets + foldedTriangles; }
  };

  // Over the whole mesh (region = false) or the current energy's terms.
  Tangles tangles(bool region, std::vector<int>* seedVertices = nullptr,
    bool triangleSeedsOnly = false) const
  {
    Tangles result;
    const auto& tets = region ? tets_ : allTets_;
    const auto& triangles = region ? triangles_ : allTriangles_;
    for (const TetTerm& term : tets)
    {
      const int sign = tetOrientation(term);
      result.invertedTets += sign < 0;
      result.flatTets += sign == 0;
      if (sign <= 0 && seedVertices && !triangleSeedsOnly)
        seedVertices->insert(seedVertices->end(), term.v, term.v + 4);
    }
    for (const TriangleTerm& term : triangles)
      if (triangleOrientation(term) <= 0)
      {
        ++result.foldedTriangles;
        if (seedVertices && useTriangles)
          seedVertices->insert(seedVertices->end(), term.v, term.v + 3);
      }
    return result;
  }

  // --- the working region ----------------------------------------------------------

  // Region = the current region and the seeds, grown by `rings` vertex rings (-1: all).
  void growRegion(const std::vector<int>& seeds, int rings)
  {
    if (inRegion_.empty())
      inRegion_.assign(size_t(n_), 0);
    for (int v : seeds)
      inRegion_[size_t(v)] = 1;
    if (rings < 0)
      std::fill(inRegion_.begin(), inRegion_.end(), 1);
    std::vector<int> front;
    for (Eigen::Index i = 0; i < n_ && rings > 0; ++i)
      if (inRegion_[size_t(i)])
        front.push_back(int(i));
    for (int r = 0; r < rings && !front.empty(); ++r)
    {
      std::vector<int> next;
      for (int v : front)
        for (int j = tetStart_[size_t(v)]; j < tetStart_[size_t(v) + 1]; ++j)
          for (int k = 0; k < 4; ++k)
          {
            const int w = source_.tets(tetsOfVertex_[size_t(j)], k);
            if (!inRegion_[size_t(w)])
            {
              inRegion_[size_t(w)] = 1;
              next.push_back(w);
            }
          }
      front.swap(next);
    }
    wholeMesh_ = std::all_of(inRegion_.begin(), inRegion_.end(), [](char c) { return c != 0; });

    variableOf_.assign(size_t(3 * n_), -1);
    variableSlot_.clear();
    blockOf_.assign(size_t(n_), -1);
    blockVertex_.clear();
    for (Eigen::Index i = 0; i < n_; ++i)
    {
      if (!inRegion_[size_t(i)])
        continue;
      bool any = false;
      for (int k = 0; k < 3; ++k)
        if (!fixed_[size_t(3 * i + k)])
        {
          variableOf_[size_t(3 * i + k)] = int(variableSlot_.size());
          variableSlot_.push_back(int(3 * i + k));
          any = true;
        }
      if (any)
      {
        blockOf_[size_t(i)] = int(blockVertex_.size());
        blockVertex_.push_back(int(i));
      }
    }
    auto moves = [&](const int* v, int count) {
      for (int k = 0; k < count; ++k)
        if (blockOf_[size_t(v[k])] >= 0)
          return true;
      return false;
    };
    tets_.clear();
    for (const TetTerm& term : allTets_)
      if (useTets && moves(term.v, 4))
        tets_.push_back(term);
    triangles_.clear();
    for (const TriangleTerm& term : allTriangles_)
      if (useTriangles && moves(term.v, 3))
        triangles_.push_back(term);

  }

  bool wholeMesh() const { return wholeMesh_; }
  int variableCount() const { return int(variableSlot_.size()); }
  int freeVertices() const { return int(blockVertex_.size()); }
  int regionTets() const { return int(tets_.size()); }
  int regionTriangles() const { return int(triangles_.size()); }

  Eigen::VectorXd variables() const
  {
    Eigen::VectorXd x(variableCount());
    for (int j = 0; j < variableCount(); ++j)
      x[j] = positions.data()[variableSlot_[size_t(j)]];
    return x;
  }

  void setVariables(const Eigen::VectorXd& x)
  {
    for (int j = 0; j < variableCount(); ++j)
      positions.data()[variableSlot_[size_t(j)]] = x[j];
  }

  // min det J over the energy's tets and triangles.
  double minDeterminant() const
  {
    double d = std::numeric_limits<double>::infinity();
    for (const TetTerm& term : tets_)
      d = std::min(d, tetJacobian(term).determinant());
    for (const TriangleTerm& term : triangles_)
      if (triangleEpsilon <= 0) // barrier terms do not drive the schedule
        d = std::min(d, triangleJacobian(term).determinant());
    return d;
  }

  // --- energy ----------------------------------------------------------------------

  // E_eps at x; the gradient too when gradient is not null.
  double energy(const Eigen::VectorXd& x, double eps, Eigen::VectorXd* gradient)
  {
    ++evaluations;
    setVariables(x);
    const int chunks = threads_;
    std::vector<double> sums(size_t(chunks), 0.0);
    if (gradient)
    {
      gradientBuffers_.resize(size_t(chunks));
      for (auto& b : gradientBuffers_)
        b.setZero(variableCount());
    }
    const double lambda = options_.lambda;
    const double epsTriangles = triangleEpsilon > 0 ? triangleEpsilon : eps;
    const int tetCount = int(tets_.size());
    runChunks(tetCount + int(triangles_.size()), chunks, [&](int begin, int end, int chunk) {
      double sum = 0;
      Eigen::VectorXd* g = gradient ? &gradientBuffers_[size_t(chunk)] : nullptr;
      for (int i = begin; i < end; ++i)
      {
        if (i < tetCount)
          sum += tetEnergy(tets_[size_t(i)], eps, lambda, g);
        else
          sum += triangleEnergy(triangles_[size_t(i - tetCount)], epsTriangles, lambda, g);
      }
      sums[size_t(chunk)] = sum;
    });
    if (gradient)
    {
      *gradient = gradientBuffers_[0];
      for (size_t c = 1; c < gradientBuffers_.size(); ++c)
        *gradient += gradientBuffers_[c];
    }
    double total = 0;
    for (double s : sums)
      total += s;
    return total;
  }

  // --- preconditioner --------------------------------------------------------------

  // The inverse of the block diagonal of the Hessian of E_eps, one 3 by 3 block per
  // vertex with free coordinates (rows and columns of fixed coordinates are identity).
  // A vertex's displacement changes J by a rank-one term, so det J is linear in it and
  // each term's block is exact; the sum is made positive definite by clamping its
  // eigenvalues.
  void updatePreconditioner(double eps)
  {
    const int blocks = freeVertices();
    const int chunks = threads_;
    hessianBuffers_.resize(size_t(chunks));
    for (auto& b : hessianBuffers_)
      b.assign(size_t(blocks), Eigen::Matrix3d::Zero());
    const double lambda = options_.lambda;
    const double epsTriangles = triangleEpsilon > 0 ? triangleEpsilon : eps;
    const int tetCount = int(tets_.size());
    runChunks(tetCount + int(triangles_.size()), chunks, [&](int begin, int end, int chunk) {
      std::vector<Eigen::Matrix3d>& H = hessianBuffers_[size_t(chunk)];
      for (int i = begin; i < end; ++i)
      {
        if (i < tetCount)
          tetHessianBlocks(tets_[size_t(i)], eps, lambda, H);
        else
          triangleHessianBlocks(triangles_[size_t(i - tetCount)], epsTriangles, lambda, H);
      }
    });
    inverseBlocks_.resize(size_t(blocks));
    for (int j = 0; j < blocks; ++j)
    {
      Eigen::Matrix3d H = hessianBuffers_[0][size_t(j)];
      for (size_t c = 1; c < hessianBuffers_.size(); ++c)
        H += hessianBuffers_[c][size_t(j)];
      const int v = blockVertex_[size_t(j)];
      for (int k = 0; k < 3; ++k)
        if (variableOf_[size_t(3 * v + k)] < 0)
        {
          H.row(k).setZero();
          H.col(k).setZero();
          H(k, k) = 1.0;
        }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
      eigen.computeDirect(H);
      const double largest = eigen.eigenvalues().cwiseAbs().maxCoeff();
      if (!(largest > 0))
      {
        inverseBlocks_[size_t(j)].setZero(); // a vertex no term of the energy moves
        continue;
      }
      const Eigen::Vector3d clamped = eigen.eigenvalues().cwiseMax(1e-8 * largest);
      inverseBlocks_[size_t(j)] = eigen.eigenvectors() * clamped.cwiseInverse().asDiagonal() *
        eigen.eigenvectors().transpose();
    }
  }

  // d = H0 q with H0 the inverse block diagonal.
  Eigen::VectorXd precondition(const Eigen::VectorXd& q) const
  {
    Eigen::VectorXd d(q.size());
    for (size_t j = 0; j < blockVertex_.size(); ++j)
    {
      const int v = blockVertex_[j];
      Eigen::Vector3d local = Eigen::Vector3d::Zero();
      int index[3];
      for (int k = 0; k < 3; ++k)
      {
        index[k] = variableOf_[size_t(3 * v + k)];
        if (index[k] >= 0)
          local[k] = q[index[k]];
      }
      const Eigen::Vector3d out = inverseBlocks_[j] * local;
      for (int k = 0; k < 3; ++k)
        if (index[k] >= 0)
          d[index[k]] = out[k];
    }
    return d;
  }

  // --- L-BFGS ----------------------------------------------------------------------

  // L-BFGS, preconditioned by the block diagonal, with an Armijo backtracking line
  // search; returns the iterations run, and E_eps before and after in energies.
  int minimize(Eigen::VectorXd& x, double eps, double stepBound, double energies[2])
  {
    std::deque<Eigen::VectorXd> S, Y;
    std::deque<double> rho;
    Eigen::VectorXd g, gNext, xNext;
    double f = energy(x, eps, &g);
    energies[0] = f;
    updatePreconditioner(eps);
    int iteration = 0;
    for (; iteration < options_.maxInnerIterations; ++iteration)
    {
      Eigen::VectorXd d = -g;
      std::vector<double> alpha(S.size());
      for (size_t i = S.size(); i-- > 0;)
      {
        alpha[i] = rho[i] * S[i].dot(d);
        d -= alpha[i] * Y[i];
      }
      d = precondition(d);
      for (size_t i = 0; i < S.size(); ++i)
        d += (alpha[i] - rho[i] * Y[i].dot(d)) * S[i];
      double slope = g.dot(d);
      if (!(slope < 0))
      {
        d = precondition(-g);
        slope = g.dot(d);
        S.clear();
        Y.clear();
        rho.clear();
      }
      if (!(slope < 0))
        break; // zero gradient
      // The first trial moves no coordinate further than stepBound.
      const double longest = d.cwiseAbs().maxCoeff();
      double t = longest > stepBound ? stepBound / longest : 1.0;
      double fNext = 0;
      bool accepted = false;
      for (int halving = 0; halving < 50; ++halving, t *= 0.5)
      {
        xNext = x + t * d;
        fNext = energy(xNext, eps, &gNext);
        if (std::isfinite(fNext) && fNext <= f + 1e-4 * t * slope)
        {
          accepted = true;
          break;
        }
      }
      if (!accepted)
        break;
      Eigen::VectorXd s = xNext - x, y = gNext - g;
      const double sy = s.dot(y);
      if (sy > 1e-12 * s.norm() * y.norm())
      {
        S.push_back(std::move(s));
        Y.push_back(std::move(y));
        rho.push_back(1.0 / sy);
        if (int(S.size()) > options_.history)
        {
          S.pop_front();
          Y.pop_front();
          rho.pop_front();
        }
      }
      const double decrease = f - fNext;
      x.swap(xNext);
      g.swap(gNext);
      f = fNext;
      if (decrease <= 1e-12 * std::abs(f))
      {
        ++iteration;
        break;
      }
    }
    setVariables(x);
    energies[1] = f;
    return iteration;
  }

  int evaluations = 0;

private:
  Eigen::Matrix3d tetJacobian(const TetTerm& term) const
  {
    Eigen::Matrix3d P;
    for (int k = 0; k < 3; ++k)
      P.col(k) = (positions.row(term.v[k + 1]) - positions.row(term.v[0])).transpose();
    return P * term.inverseReference;
  }

  Eigen::Matrix2d triangleJacobian(const TriangleTerm& term) const
  {
    Eigen::Matrix2d P;
    for (int k = 0; k < 2; ++k)
      for (int r = 0; r < 2; ++r)
        P(r, k) = positions(term.v[k + 1], term.axes[r]) - positions(term.v[0], term.axes[r]);
    return P * term.inverseReference;
  }

  void addGradient(Eigen::VectorXd& g, int vertex, int coordinate, double value) const
  {
    const int j = variableOf_[size_t(3 * vertex + coordinate)];
    if (j >= 0)
      g[j] += value;
  }

  // f = (tr(J^T J)/3) chi^(-2/3) + lambda (D^2 + 1) / chi, times the weight.
  double tetEnergy(const TetTerm& term, double eps, double lambda, Eigen::VectorXd* g) const
  {
    const Eigen::Matrix3d J = tetJacobian(term);
    const Eigen::Vector3d a = J.col(0), b = J.col(1), c = J.col(2);
    const Eigen::Vector3d bc = b.cross(c);
    const double D = a.dot(bc);
    const Chi x = chi(D, eps);
    const double y = inverseCubeRoot(x.value);
    const double chi23 = y * y; // chi^(-2/3)
    const double trace = J.squaredNorm();
    const double shape = trace * chi23 / 3.0;
    const double volume = (D * D + 1.0) * x.inverse;
    if (g)
    {
      // d shape / dD = -(2/3) shape chi'/chi = -(2/3) shape / r.
      const double dD = -(2.0 / 3.0) * shape * x.inverseR +
        lambda * (2.0 * D * x.inverse - volume * x.inverseR);
      Eigen::Matrix3d dJ;
      dJ.col(0) = bc;
      dJ.col(1) = c.cross(a);
      dJ.col(2) = a.cross(b);
      dJ = (2.0 / 3.0) * chi23 * J + dD * dJ;
      const Eigen::Matrix3d dP = term.weight * dJ * term.inverseReference.transpose();
      for (int r = 0; r < 3; ++r)
      {
        addGradient(*g, term.v[0], r, -(dP(r, 0) + dP(r, 1) + dP(r, 2)));
        for (int k = 1; k < 4; ++k)
          addGradient(*g, term.v[k], r, dP(r, k - 1));
      }
    }
    return term.weight * (shape + lambda * volume);
  }

  // f = (tr(J^T J)/2) / chi + lambda (D^2 + 1) / chi, times the weight (the 2D energy).
  double triangleEnergy(const TriangleTerm& term, double eps, double lambda,
    Eigen::VectorXd* g) const
  {
    const Eigen::Matrix2d J = triangleJacobian(term);
    const double D = J.determinant();
    const Chi x = chi(D, eps);
    const double trace = J.squaredNorm();
    const double shape = 0.5 * trace * x.inverse;
    const double volume = (D * D + 1.0) * x.inverse;
    if (g)
    {
      const double dD = -shape * x.inverseR + lambda * (2.0 * D * x.inverse - volume * x.inverseR);
      Eigen::Matrix2d cofactor;
      cofactor << J(1, 1), -J(1, 0), -J(0, 1), J(0, 0);
      const Eigen::Matrix2d dJ = x.inverse * J + dD * cofactor;
      const Eigen::Matrix2d dP = term.weight * dJ * term.inverseReference.transpose();
      for (int r = 0; r < 2; ++r)
      {
        addGradient(*g, term.v[0], term.axes[r], -(dP(r, 0) + dP(r, 1)));
        for (int k = 1; k < 3; ++k)
          addGradient(*g, term.v[k], term.axes[r], dP(r, k - 1));
      }
    }
    return term.weight * (shape + lambda * volume);
  }

  // Second derivatives in D of phi(D) = c chi^p and psi(D) = lambda (D^2 + 1) / chi.
  struct Curvature
  {
    double phi, phi1, phi2, psi2;
  };

  static Curvature curvature(double D, double eps, double lambda, double c, double p)
  {
    const Chi x = chi(D, eps);
    const double d1 = x.value * x.inverseR;                                 // chi'
    const double d2 = 0.5 * eps * eps * x.inverseR * x.inverseR * x.inverseR; // chi''
    const double q1 = d1 * x.inverse, q2 = d2 * x.inverse;                  // chi'/chi, chi''/chi
    Curvature k;
    k.phi = c * std::pow(x.value, p);
    k.phi1 = p * k.phi * q1;
    k.phi2 = p * (p - 1.0) * k.phi * q1 * q1 + p * k.phi * q2;
    k.psi2 = lambda * x.inverse * (2.0 - 4.0 * D * q1 + (D * D + 1.0) * (2.0 * q1 * q1 - q2));
    return k;
  }

  void tetHessianBlocks(const TetTerm& term, double eps, double lambda,
    std::vector<Eigen::Matrix3d>& H) const
  {
    const Eigen::Matrix3d J = tetJacobian(term);
    Eigen::Matrix3d cofactor;
    cofactor.col(0) = J.col(1).cross(J.col(2));
    cofactor.col(1) = J.col(2).cross(J.col(0));
    cofactor.col(2) = J.col(0).cross(J.col(1));
    const double D = J.col(0).dot(cofactor.col(0));
    const Curvature k = curvature(D, eps, lambda, 1.0 / 3.0, -2.0 / 3.0);
    const double trace = J.squaredNorm();
    for (int local = 0; local < 4; ++local)
    {
      const int block = blockOf_[size_t(term.v[local])];
      if (block < 0)
        continue;
      const Eigen::Vector3d g = barycentricGradient(term.inverseReference, local);
      const Eigen::Vector3d dTrace = 2.0 * J * g, dD = cofactor * g;
      H[size_t(block)] += term.weight *
        (2.0 * k.phi * g.squaredNorm() * Eigen::Matrix3d::Identity() +
          k.phi1 * (dTrace * dD.transpose() + dD * dTrace.transpose()) +
          (trace * k.phi2 + k.psi2) * dD * dD.transpose());
    }
  }

  void triangleHessianBlocks(const TriangleTerm& term, double eps, double lambda,
    std::vector<Eigen::Matrix3d>& H) const
  {
    const Eigen::Matrix2d J = triangleJacobian(term);
    Eigen::Matrix2d cofactor;
    cofactor << J(1, 1), -J(1, 0), -J(0, 1), J(0, 0);
    const double D = J.determinant();
    const Curvature k = curvature(D, eps, lambda, 0.5, -1.0);
    const double trace = J.squaredNorm();
    for (int local = 0; local < 3; ++local)
    {
      const int block = blockOf_[size_t(term.v[local])];
      if (block < 0)
        continue;
      const Eigen::Vector2d g = barycentricGradient(term.inverseReference, local);
      const Eigen::Vector2d dTrace = 2.0 * J * g, dD = cofactor * g;
      const Eigen::Matrix2d h = term.weight *
        (2.0 * k.phi * g.squaredNorm() * Eigen::Matrix2d::Identity() +
          k.phi1 * (dTrace * dD.transpose() + dD * dTrace.transpose()) +
          (trace * k.phi2 + k.psi2) * dD * dD.transpose());
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c)
          H[size_t(block)](term.axes[r], term.axes[c]) += h(r, c);
    }
  }

  const TetMesh& source_;
  const UntangleOptions& options_;
  const Eigen::Index n_;
  int threads_ = 1;
  std::vector<char> fixed_; // #V*3
  std::vector<int> tetStart_, tetsOfVertex_;
  std::vector<TetTerm> allTets_;
  std::vector<TriangleTerm> allTriangles_;
  std::vector<char> inRegion_; // #V
  bool wholeMesh_ = false;
  std::vector<int> variableOf_;   // #V*3: variable index or -1
  std::vector<int> variableSlot_; // variable -> 3 i + k
  std::vector<int> blockOf_;      // #V: block of a vertex with free coordinates, or -1
  std::vector<int> blockVertex_;  // block -> vertex
  std::vector<TetTerm> tets_;     // the energy's terms
  std::vector<TriangleTerm> triangles_;
  std::vector<Eigen::VectorXd> gradientBuffers_;
  std::vector<std::vector<Eigen::Matrix3d>> hessianBuffers_;
  std::vector<Eigen::Matrix3d> inverseBlocks_;
};

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}

Status untangleParameterization(const TetMesh& source, const std::vector<unsigned char>& masks,
  const Eigen::Vector3d& scales, Points& parameter, UntangleReport& report,
  const UntangleOptions& options, const ProgressCallback& progress)
{
  const auto start = std::chrono::steady_clock::now();
  report = UntangleReport();
  const Eigen::Index n = source.points.rows();
  const Eigen::Index nt = source.tets.rows();
  if (Eigen::Index(masks.size()) != n || parameter.rows() != n)
    return Status::failure("the patch masks or parameter positions do not match the mesh");
  if (!(scales.minCoeff() > 0) || !scales.allFinite())
    return Status::failure("the cuboid scales must be positive");
  if (!parameter.allFinite())
    return Status::failure("the parameter positions are not finite");
  for (Eigen::Index t = 0; t < nt; ++t)
    for (int k = 0; k < 4; ++k)
      if (source.tets(t, k) < 0 || source.tets(t, k) >= n)
        return Status::failure("tet " + std::to_string(t) + " has a vertex index out of range");
  for (Eigen::Index i = 0; i < n; ++i)
    for (int axis = 0; axis < 3; ++axis)
      if (((masks[size_t(i)] >> (2 * axis)) & 3u) == 3u)
        return Status::failure("vertex " + std::to_string(i) + " lies on both " +
          patchName(2 * axis) + " and " + patchName(2 * axis + 1));
  if (options.maxOuterIterations < 0 || options.maxInnerIterations < 1 || options.history < 1 ||
    !(options.minimumSigma > 0 && options.minimumSigma < 1) ||
    !(options.lambda >= 0) || !(options.initialEpsilon > 0) || !(options.initialChi > 0) ||
    !(options.minEpsilon > 0) ||
    !(options.boundaryWeight >= 0))
    return Status::failure("invalid untangle options");

  Untangler u(source, masks, options);
  u.positions = parameter;
  for (Eigen::Index i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
    {
      if (masks[size_t(i)] & (1u << (2 * k)))
        u.positions(i, k) = scales[k];
      if (masks[size_t(i)] & (1u << (2 * k + 1)))
        u.positions(i, k) = 0.0;
    }

  // Tets in the energy: all but the flat by construction and the degenerate ones.
  report.tets = int(nt);
  std::vector<char> included(size_t(nt), 1);
  double sourceVolume = 0;
  for (Eigen::Index t = 0; t < nt; ++t)
  {
    const auto& tet = source.tets.row(t);
    if (flatKind(&source.tets(t, 0), masks) != FlatKind::None)
    {
      included[size_t(t)] = 0;
      ++report.excludedFlat;
      continue;
    }
    if (orientation3d(&source.points(tet[0], 0), &source.points(tet[1], 0),
          &source.points(tet[2], 0), &source.points(tet[3], 0)) <= 0)
    {
      included[size_t(t)] = 0;
      ++report.degenerateSource;
      continue;
    }
    Eigen::Matrix3d edges;
    for (int k = 0; k < 3; ++k)
      edges.col(k) = (source.points.row(tet[k + 1]) - source.points.row(tet[0])).transpose();
    sourceVolume += edges.determinant() / 6.0;
  }
  u.setTets(included, sourceVolume > 0 ? std::cbrt(scales.prod() / sourceVolume) : 1.0);

  // Boundary triangles in their face planes: the patch is the one bit all three vertex
  // masks share (two shared bits of one axis cannot happen, of two axes is flat).
  const BoundarySurface boundary = extractBoundary(source);
  std::vector<int> patchOfTriangle(size_t(boundary.surface.triangles.rows()), -1);
  for (Eigen::Index f = 0; f < boundary.surface.triangles.rows(); ++f)
  {
    const unsigned common = masks[size_t(boundary.surface.triangles(f, 0))] &
      masks[size_t(boundary.surface.triangles(f, 1))] &
      masks[size_t(boundary.surface.triangles(f, 2))];
    if (std::bitset<8>(common).count() == 1)
      patchOfTriangle[size_t(f)] = int(std::bitset<8>(common - 1).count());
    else
      ++report.unlabelledBoundaryTriangles;
  }
  u.setTriangles(boundary.surface.triangles, patchOfTriangle, scales, options.boundaryWeight);
  u.useTriangles = options.boundaryWeight > 0;

  std::vector<int> seeds;
  const auto before = u.tangles(false, &seeds);
  report.invertedBefore = before.invertedTets;
  report.flatBefore = before.flatTets;
  report.foldedBoundaryBefore = before.foldedTriangles;
  {
    const MapQuality q = measureMapQuality(source, u.positions);
    report.minJacobianBefore = q.minJacobian;
    report.mipsMeanBefore = q.meanMips;
    report.mipsMaxBefore = q.maxMips;
  }

  auto finish = [&](const Points& result) {
    u.positions = result;
    parameter = result;
    const auto after = u.tangles(false);
    report.invertedAfter = after.invertedTets;
    report.flatAfter = after.flatTets;
    report.foldedBoundaryAfter = after.foldedTriangles;
    report.untangled = after.invertedTets == 0 && after.flatTets == 0;
    const MapQuality q = measureMapQuality(source, parameter);
    report.minJacobianAfter = q.minJacobian;
    report.mipsMeanAfter = q.meanMips;
    report.mipsMaxAfter = q.maxMips;
    report.energyEvaluations = u.evaluations;
    report.seconds = secondsSince(start);
    return Status::success();
  };
  if (before.total() == 0)
    return finish(u.positions);

  // The first trial step of a line search moves no coordinate further than a tenth of
  // the mean edge of the cuboid.
  const double stepBound = 0.1 * scales.mean();
  Points bestPositions = u.positions;
  int bestTangles = before.total();
  bool cancelled = false;

  // One run of the eps schedule on the region around `seeds`; returns its final eps.
  auto schedule = [&](const std::vector<int>& seeds, int maxOuter) {
    int rings = options.regionRings;
    u.resetRegion();
    u.growRegion(seeds, rings);
    Eigen::VectorXd x = u.variables();
    // The first eps makes chi at the worst element initialChi (the update rule below
    // with sigma = 0), and is at least initialEpsilon.
    const double D0 = u.minDeterminant();
    double eps = options.initialEpsilon;
    if (D0 < options.initialChi)
      eps = std::max(eps, 2.0 * std::sqrt(options.initialChi * (options.initialChi - D0)));
    auto tangled = u.tangles(true);
    int best = tangled.total(), stalled = 0, polished = 0;
    Points stageBest = u.positions;
    for (int outer = 0; outer < maxOuter; ++outer)
    {
      if (!reportProgress(progress, double(report.outerIterations) / (2 * maxOuter), "untangle"))
      {
        cancelled = true;
        return eps;
      }
      if (tangled.total() == 0 && polished >= options.polishIterations)
        break;
      double energies[2];
      report.innerIterations += u.minimize(x, eps, stepBound, energies);
      const double energyBefore = energies[0], energyAfter = energies[1];
      ++report.outerIterations;
      // The paper's update: chi at the worst element shrinks by at least a tenth.
      const double D = u.minDeterminant();
      const double sigma = std::max(1.0 - energyAfter / energyBefore, options.minimumSigma);
      const double mu = (1.0 - sigma) * chi(D, eps).value;
      eps = D < mu ? 2.0 * std::sqrt(mu * (mu - D)) : options.minEpsilon;

      const bool wasUntangled = tangled.total() == 0;
      tangled = u.tangles(true);
      if (std::getenv("HT_UNTANGLE_DEBUG"))
        std::fprintf(stderr, "outer %d: E %.6g -> %.6g, D %.3g, eps %.3g, tangled %d+%d+%d\n",
          outer, energyBefore, energyAfter, D, eps, tangled.invertedTets, tangled.flatTets, tangled.foldedTriangles);
      if (wasUntangled)
      {
        if (tangled.total() > 0)
        {
          u.positions = stageBest; // polishing must not tangle the map again
          tangled = u.tangles(true);
          break;
        }
        ++polished;
      }
      if (tangled.total() < best || tangled.total() == 0)
      {
        stalled = tangled.total() < best ? 0 : stalled;
        best = tangled.total();
        stageBest = u.positions;
      }
      else if (++stalled >= options.maxStalledIterations)
        break; // stuck: see untangleWithRefinement
      else if (stalled % options.stallIterations == 0 && !u.wholeMesh())
      {
        std::vector<int> more;
        u.tangles(true, &more);
        rings = std::max(1, 2 * rings);
        u.growRegion(more, rings);
        ++report.regionGrowths;
        x = u.variables();
      }
    }
    if (tangled.total() > best)
      u.positions = stageBest;
    return eps;
  };

  // Stage 1, when boundary triangles are folded: the boundary alone, each patch sliding in
  // its face plane (the 2D form of the energy), so the patches map one to one onto the
  // faces before the volume is untangled against them.
  if (u.useTriangles && before.foldedTriangles > 0)
  {
    u.useTets = false;
    std::vector<int> foldSeeds;
    u.tangles(false, &foldSeeds, true);
    schedule(foldSeeds, options.maxOuterIterations);
    if (cancelled)
      return Status::failure("cancelled");
    u.useTets = true;
  }
  // Stage 2: the volume. An unfolded boundary stays so: its terms then keep eps at
  // minEpsilon, a barrier against folding it again.
  std::vector<int> tetSeeds;
  const auto afterBoundary = u.tangles(false, &tetSeeds);
  u.triangleEpsilon = afterBoundary.foldedTriangles == 0 ? options.minEpsilon : 0.0;
  if (options.holdBoundaryInVolume && afterBoundary.foldedTriangles == 0)
    u.holdBoundary(masks, true);
  report.finalEpsilon = afterBoundary.total() > 0
    ? schedule(tetSeeds, options.maxOuterIterations) : options.minEpsilon;
  if (cancelled)
    return Status::failure("cancelled");
  const int tanglesNow = u.tangles(false).total();
  if (tanglesNow <= bestTangles)
  {
    bestTangles = tanglesNow;
    bestPositions = u.positions;
  }
  report.freeVertices = u.freeVertices();
  report.freeVariables = u.variableCount();
  report.regionTets = u.regionTets();
  reportProgress(progress, 1.0, "untangle done");
  return finish(bestPositions);
}

namespace
{
// Tets of the energy that are inverted or flat, and the tets of folded boundary triangles.
std::vector<int> tangledTets(const TetMesh& mesh, const std::vector<unsigned char>& masks,
  const Points& parameter, const Triangles& boundaryTriangles,
  const std::vector<int>& patchOfTriangle)
{
  std::vector<int> result;
  std::vector<std::vector<int>> tetsOf(size_t(mesh.points.rows()));
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
  {
    for (int k = 0; k < 4; ++k)
      tetsOf[size_t(mesh.tets(t, k))].push_back(int(t));
    if (flatKind(&mesh.tets(t, 0), masks) != FlatKind::None)
      continue;
    const auto& tet = mesh.tets.row(t);
    if (orientation3d(&parameter(tet[0], 0), &parameter(tet[1], 0), &parameter(tet[2], 0),
          &parameter(tet[3], 0)) <= 0)
      result.push_back(int(t));
  }
  for (Eigen::Index f = 0; f < boundaryTriangles.rows(); ++f)
  {
    const int patch = patchOfTriangle[size_t(f)], axis = patch / 2;
    Eigen::RowVector3d inner = parameter.row(boundaryTriangles(f, 0));
    inner[axis] += (patch % 2 == 0 ? -1.0 : 1.0) * (1.0 + std::abs(inner[axis]));
    if (orientation3d(&parameter(boundaryTriangles(f, 0), 0), &parameter(boundaryTriangles(f, 1), 0),
          &parameter(boundaryTriangles(f, 2), 0), inner.data()) < 0)
      continue;
    for (int t : tetsOf[size_t(boundaryTriangles(f, 0))])
    {
      int shared = 0;
      for (int k = 0; k < 4; ++k)
        for (int c = 0; c < 3; ++c)
          shared += mesh.tets(t, k) == boundaryTriangles(f, c);
      if (shared == 3)
        result.push_back(t);
    }
  }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}
}

Status untangleWithRefinement(TetMesh& mesh, std::vector<unsigned char>& masks,
  Triangles& boundaryTriangles, std::vector<int>& patchOfTriangle, const Eigen::Vector3d& scales,
  Points& parameter, UntangleReport& report, int maxRefinements, std::vector<int>* vertexIds,
  const UntangleOptions& options, const ProgressCallback& progress)
{
  if (Eigen::Index(patchOfTriangle.size()) != boundaryTriangles.rows())
    return Status::failure("the patch labels do not match the boundary triangles");
  Status ok = untangleParameterization(mesh, masks, scales, parameter, report, options, progress);
  if (!ok)
    return ok;
  UntangleOptions again = options;
  again.initialEpsilon = options.refinementEpsilon;
  for (int round = 0; round < maxRefinements; ++round)
  {
    if (report.untangled && report.foldedBoundaryAfter == 0)
      break;
    std::vector<int> stuck =
      tangledTets(mesh, masks, parameter, boundaryTriangles, patchOfTriangle);
    if (stuck.empty() || int(stuck.size()) > options.maxRefinedTets)
      break; // refinement is for a few stuck places, not for a map the schedule failed on
    if (options.refinementRings > 0)
    {
      // The tets sharing a vertex with a stuck one, refinementRings times.
      std::vector<std::vector<int>> tetsOf(size_t(mesh.points.rows()));
      for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
        for (int k = 0; k < 4; ++k)
          tetsOf[size_t(mesh.tets(t, k))].push_back(int(t));
      for (int ring = 0; ring < options.refinementRings; ++ring)
      {
        std::vector<int> grown = stuck;
        for (int t : stuck)
          for (int k = 0; k < 4; ++k)
            grown.insert(grown.end(), tetsOf[size_t(mesh.tets(t, k))].begin(),
              tetsOf[size_t(mesh.tets(t, k))].end());
        std::sort(grown.begin(), grown.end());
        grown.erase(std::unique(grown.begin(), grown.end()), grown.end());
        stuck.swap(grown);
      }
    }
    int added = 0;
    ok = refineTets(mesh, masks, boundaryTriangles, patchOfTriangle, stuck, &parameter,
      vertexIds, &added);
    if (!ok)
      return ok;
    UntangleReport next;
    ok = untangleParameterization(mesh, masks, scales, parameter, next, again, progress);
    if (!ok)
      return ok;
    if (std::getenv("HT_UNTANGLE_DEBUG") || std::getenv("HT_UNTANGLE_ROUNDS"))
      std::fprintf(stderr, "round %d: refined %zu tets (+%d vertices): inverted %d -> %d, folded %d -> %d, %.2f s\n",
        round, stuck.size(), added, next.invertedBefore, next.invertedAfter, next.foldedBoundaryBefore, next.foldedBoundaryAfter, next.seconds);
    ++report.refinements;
    report.refinedTets += int(stuck.size());
    report.addedVertices += added;
    report.tets = next.tets;
    report.excludedFlat = next.excludedFlat;
    report.degenerateSource = next.degenerateSource;
    report.invertedAfter = next.invertedAfter;
    report.flatAfter = next.flatAfter;
    report.foldedBoundaryAfter = next.foldedBoundaryAfter;
    report.minJacobianAfter = next.minJacobianAfter;
    report.mipsMeanAfter = next.mipsMeanAfter;
    report.mipsMaxAfter = next.mipsMaxAfter;
    report.outerIterations += next.outerIterations;
    report.innerIterations += next.innerIterations;
    report.energyEvaluations += next.energyEvaluations;
    report.finalEpsilon = next.finalEpsilon;
    report.untangled = next.untangled;
    report.seconds += next.seconds;
  }
  return Status::success();
}
}
