// One process-wide hypre runtime for every hypre call of the core (the Dirichlet solves of
// HarmonicSolve.h, the map optimizer's systems AMG of SystemsAmg.h). Only with hypre
// (HT_HAVE_HYPRE). Debian's hypre is not thread-safe: hold mutex() around every call.
#pragma once

#ifdef HT_HAVE_HYPRE
#include <mutex>
#include <string>

namespace ht
{
// MPI is started (single process, MPI_COMM_SELF is used for every solve) unless the host
// application already did; it is finalized at unload only when started here.
class HypreRuntime
{
public:
  static HypreRuntime& instance();
  // Empty when hypre can run; else why not.
  const std::string& error() const { return this->Error; }
  std::mutex& mutex() { return this->Mutex; }
  ~HypreRuntime();
  HypreRuntime(const HypreRuntime&) = delete;
  HypreRuntime& operator=(const HypreRuntime&) = delete;

private:
  HypreRuntime();
  std::string Error;
  bool StartedMpi = false;
  std::mutex Mutex;
};
}
#endif
