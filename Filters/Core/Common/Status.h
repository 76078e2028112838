// Error values returned by the core. No exception crosses the core's interface.
#pragma once

#include <functional>
#include <string>
#include <utility>

namespace ht
{
struct Status
{
  bool ok = true;
  std::string message; // one line naming the problem when !ok

  static Status success() { return {}; }
  static Status failure(std::string why) { return { false, std::move(why) }; }
  explicit operator bool() const { return ok; }
};

// Progress/abort callback given to long-running core functions.
// fraction is in [0,1] for the call it was given to; stage names the current step.
// Return false to request cancellation; the function then returns a failed Status
// whose message is "cancelled".
using ProgressCallback = std::function<bool(double fraction, const char* stage)>;

// Calls progress if set; true means "go on".
inline bool reportProgress(const ProgressCallback& progress, double fraction, const char* stage)
{
  return !progress || progress(fraction, stage);
}
}
