// The BLAS's own thread count, set for a scope. CHOLMOD's supernodal factorization and
// its triangular solves call the BLAS, and OpenBLAS's threads wait by spinning: when the
// machine's cores are busy (other jobs, the core's own loops) a multithreaded solve of a
// few milliseconds takes hundreds (docs/decisions.md, section 28). Works with OpenBLAS
// (found at run time, so any BLAS links); with another BLAS it does nothing.
#pragma once

namespace ht
{
// Sets the BLAS's thread count to threads (at least 1) for the object's lifetime, then
// restores it.
class ScopedBlasThreads
{
public:
  explicit ScopedBlasThreads(int threads);
  ~ScopedBlasThreads();
  ScopedBlasThreads(const ScopedBlasThreads&) = delete;
  ScopedBlasThreads& operator=(const ScopedBlasThreads&) = delete;

private:
  int previous_ = 0;
};
}
