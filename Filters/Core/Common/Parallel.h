// Loops over index ranges on the machine's cores with plain std::threads (no OpenMP
// runtime to spin between loops while hypre runs, no VTK dependency in the core).
// Each loop starts its threads and joins them before returning; blocks are contiguous
// and fixed by the count and the block size alone, so a reduction that sums per-block
// partial results in block order gives the same bits on any number of threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <thread>
#include <vector>

namespace ht
{
namespace detail
{
inline std::atomic<int>& threadOverride()
{
  static std::atomic<int> value{ 0 };
  return value;
}
}

// Threads for the core's loops: setParallelThreads' value when set, else HT_NUM_THREADS
// when set (>= 1), else the hardware's.
inline int parallelThreads()
{
  if (const int forced = detail::threadOverride().load())
    return forced;
  static const int threads = [] {
    if (const char* text = std::getenv("HT_NUM_THREADS"))
    {
      const int requested = std::atoi(text);
      if (requested >= 1)
        return requested;
    }
    return std::max(1, int(std::thread::hardware_concurrency()));
  }();
  return threads;
}

// Forces the thread count (tests, timing); 0 restores the default.
inline void setParallelThreads(int threads)
{
  detail::threadOverride() = std::max(0, threads);
}

// Number of blocks of [0, count) of at most blockSize indices.
inline int64_t parallelBlocks(int64_t count, int64_t blockSize)
{
  return count <= 0 ? 0 : (count + blockSize - 1) / blockSize;
}

// Calls body(block, begin, end) for every block of [0, count), blocks handed out to the
// threads dynamically. One thread (no thread started) when there is one block.
template <class Body>
void parallelForBlocks(int64_t count, int64_t blockSize, const Body& body)
{
  const int64_t blocks = parallelBlocks(count, blockSize);
  const int threads = int(std::min<int64_t>(parallelThreads(), blocks));
  auto range = [&](int64_t b) {
    body(b, b * blockSize, std::min(count, (b + 1) * blockSize));
  };
  if (threads <= 1)
  {
    for (int64_t b = 0; b < blocks; ++b)
      range(b);
    return;
  }
  std::atomic<int64_t> next{ 0 };
  auto worker = [&] {
    for (int64_t b = next++; b < blocks; b = next++)
      range(b);
  };
  std::vector<std::thread> pool;
  pool.reserve(size_t(threads - 1));
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(worker);
  worker();
  for (auto& thread : pool)
    thread.join();
}

// body(begin, end) over [0, count) in blocks of blockSize.
template <class Body>
void parallelFor(int64_t count, int64_t blockSize, const Body& body)
{
  parallelForBlocks(count, blockSize, [&](int64_t, int64_t begin, int64_t end) { body(begin, end); });
}
}
