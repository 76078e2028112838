#include "SystemsAmg.h"

#ifdef HT_HAVE_HYPRE
#include "HypreRuntime.h"
#include "HypreSystem.h"

#include <HYPRE_utilities.h>
#include <_hypre_utilities.h> // hypre_CTAlloc: the dof functions are freed by hypre

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <vector>
#endif

namespace ht
{
#ifdef HT_HAVE_HYPRE
namespace
{
// hypre takes the whole symmetric matrix in rows; the optimizer has its lower triangle by
// columns. Row r is the entries (r, c < r), one in each earlier column that has row r,
// then column r itself (the diagonal, with the shift, and below it). The rows go to hypre
// a run of about chunkEntries entries at a time, so that no full copy is ever made (it
// was 12 bytes a full entry beside hypre's own 12: 72 MB on armadillo at 95k vertices).
bool assembleFullRows(const Eigen::SparseMatrix<double>& lower, double shift, int64_t chunkEntries, HypreSystem& system)
{
  static_assert(sizeof(HYPRE_Int) == sizeof(int), "hypre's HYPRE_Int must be an int");
  const int n = int(lower.rows());
  const int* outer = lower.outerIndexPtr();
  const int* inner = lower.innerIndexPtr();
  const double* values = lower.valuePtr();
  std::vector<HYPRE_Int> rowSizes(size_t(n), 0);
  for (int c = 0; c < n; ++c)
  {
    rowSizes[size_t(c)] += outer[c + 1] - outer[c];
    for (int p = outer[c]; p < outer[c + 1]; ++p)
      if (inner[p] != c)
        ++rowSizes[size_t(inner[p])];
  }
  if (!system.create(HYPRE_Int(n), rowSizes.data()))
    return false;
  const int64_t fullEntries = 2 * int64_t(outer[n]) - n;
  if (chunkEntries <= 0)
    chunkEntries = std::max<int64_t>(int64_t(1) << 20, fullEntries / 16);
  std::vector<HYPRE_BigInt> columns;
  std::vector<double> entries;
  std::vector<int64_t> cursor;
  for (int first = 0; first < n;)
  {
    int last = first;
    int64_t count = 0;
    while (last < n && (last == first || count + rowSizes[size_t(last)] <= chunkEntries))
      count += rowSizes[size_t(last++)];
    columns.resize(size_t(count));
    entries.resize(size_t(count));
    cursor.assign(size_t(last - first), 0);
    for (int r = first + 1; r < last; ++r)
      cursor[size_t(r - first)] = cursor[size_t(r - first - 1)] + rowSizes[size_t(r - 1)];
    // (r, c) for c < r: earlier columns' entries in rows first..last-1, by column.
    for (int c = 0; c < last; ++c)
    {
      const int* end = inner + outer[c + 1];
      for (const int* p = std::lower_bound(inner + outer[c], end, std::max(first, c + 1)); p != end && *p < last; ++p)
      {
        int64_t& at = cursor[size_t(*p - first)];
        columns[size_t(at)] = HYPRE_BigInt(c);
        entries[size_t(at)] = values[p - inner];
        ++at;
      }
    }
    // (r, c) for c >= r: column r.
    for (int r = first; r < last; ++r)
    {
      int64_t& at = cursor[size_t(r - first)];
      for (int p = outer[r]; p < outer[r + 1]; ++p, ++at)
      {
        columns[size_t(at)] = HYPRE_BigInt(inner[p]);
        entries[size_t(at)] = values[p] + (inner[p] == r ? shift : 0.0);
      }
    }
    system.setRows(HYPRE_Int(first), HYPRE_Int(last - first), rowSizes.data() + first, columns.data(), entries.data());
    first = last;
  }
  return system.finish();
}
}
#endif

#ifdef HT_HAVE_HYPRE
struct SystemsAmg::Impl
{
  HypreSystem system;
  HYPRE_Solver amg = nullptr;

  void release()
  {
    if (amg)
      HYPRE_BoomerAMGDestroy(amg);
    amg = nullptr;
    system.release();
    HYPRE_ClearAllErrors();
  }
  ~Impl() { release(); }
};

SystemsAmg::SystemsAmg() = default;

SystemsAmg::~SystemsAmg()
{
  if (impl_)
  {
    std::lock_guard<std::mutex> lock(HypreRuntime::instance().mutex());
    impl_.reset();
  }
}

bool SystemsAmg::available(std::string* why)
{
  const std::string& error = HypreRuntime::instance().error();
  if (why)
    *why = error;
  return error.empty();
}

bool SystemsAmg::ready() const
{
  return impl_ && impl_->amg;
}

int SystemsAmg::rows() const
{
  return impl_ ? int(impl_->system.rows()) : 0;
}

Status SystemsAmg::setup(
  const Eigen::SparseMatrix<double>& lower, double shift, const std::vector<int>& function, int64_t chunkEntries)
{
  HypreRuntime& runtime = HypreRuntime::instance();
  if (!runtime.error().empty())
    return Status::failure(runtime.error());
  const Eigen::Index n = lower.rows();
  if (lower.cols() != n || Eigen::Index(function.size()) != n || n == 0)
    return Status::failure("systems AMG: the matrix and the unknowns' coordinates disagree");
  for (int f : function)
    if (f < 0 || f > 2)
      return Status::failure("systems AMG: an unknown's coordinate is not 0, 1 or 2");
  std::lock_guard<std::mutex> lock(runtime.mutex());
  if (!impl_)
    impl_ = std::make_unique<Impl>();
  Impl& h = *impl_;
  // The last hierarchy and matrix go first, before the new ones are made: at 300k vertices
  // each is hundreds of MB.
  h.release();
  static_assert(sizeof(HYPRE_Real) == sizeof(double), "hypre must use double precision");
  static_assert(sizeof(HYPRE_Int) == sizeof(int), "hypre's HYPRE_Int must be an int");
  if (!lower.isCompressed())
    return Status::failure("systems AMG: the matrix is not compressed");
  if (!assembleFullRows(lower, shift, chunkEntries, h.system))
  {
    h.release();
    return Status::failure("systems AMG: hypre could not assemble the system");
  }
  // Settings measured on armadillo's Newton systems (240,770 unknowns; docs/decisions.md
  // section 25, "Session 12"): HMIS coarsening, extended+i interpolation of at most 4
  // entries, strong threshold 0.5 (the usual choice for 3D systems), one level of
  // aggressive coarsening, l1-scaled hybrid symmetric Gauss-Seidel; one V-cycle a call.
  HYPRE_BoomerAMGCreate(&h.amg);
  HYPRE_BoomerAMGSetPrintLevel(h.amg, 0);
  HYPRE_BoomerAMGSetCoarsenType(h.amg, 10);
  HYPRE_BoomerAMGSetInterpType(h.amg, 6);
  HYPRE_BoomerAMGSetPMaxElmts(h.amg, 4);
  HYPRE_BoomerAMGSetStrongThreshold(h.amg, 0.5);
  HYPRE_BoomerAMGSetAggNumLevels(h.amg, 1);
  HYPRE_BoomerAMGSetRelaxType(h.amg, 8);
  HYPRE_BoomerAMGSetMaxIter(h.amg, 1);
  HYPRE_BoomerAMGSetTol(h.amg, 0.0);
  HYPRE_BoomerAMGSetNumFunctions(h.amg, 3);
  // hypre takes ownership of the dof-function array and frees it with its own allocator.
  HYPRE_Int* dofFunction = hypre_CTAlloc(HYPRE_Int, n, HYPRE_MEMORY_HOST);
  for (Eigen::Index i = 0; i < n; ++i)
    dofFunction[i] = HYPRE_Int(function[size_t(i)]);
  HYPRE_BoomerAMGSetDofFunc(h.amg, dofFunction);
  HYPRE_BoomerAMGSetup(h.amg, h.system.matrix(), h.system.rhs(), h.system.solution());
  if (HYPRE_GetError())
  {
    h.release();
    return Status::failure("systems AMG: hypre's BoomerAMG setup failed");
  }
  return Status::success();
}

void SystemsAmg::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
{
  Impl& h = *impl_;
  std::lock_guard<std::mutex> lock(HypreRuntime::instance().mutex());
  h.system.setRhs(r.data(), true);
  HYPRE_BoomerAMGSolve(h.amg, h.system.matrix(), h.system.rhs(), h.system.solution());
  z.resize(h.system.rows());
  h.system.getSolution(z.data());
}
#else
struct SystemsAmg::Impl
{
};
SystemsAmg::SystemsAmg() = default;
SystemsAmg::~SystemsAmg() = default;
bool SystemsAmg::available(std::string* why)
{
  if (why)
    *why = "built without hypre";
  return false;
}
bool SystemsAmg::ready() const
{
  return false;
}
int SystemsAmg::rows() const
{
  return 0;
}
Status SystemsAmg::setup(const Eigen::SparseMatrix<double>&, double, const std::vector<int>&, int64_t)
{
  return Status::failure("systems AMG: built without hypre");
}
void SystemsAmg::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
{
  z = r;
}
#endif
}
