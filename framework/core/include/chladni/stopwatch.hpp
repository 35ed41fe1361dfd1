#pragma once
// Wall-clock seconds of a run's phases (the times a summary and a backend report).
#include <chrono>

namespace chladni {

using SteadyClock = std::chrono::steady_clock;

/// Seconds elapsed since `start`.
inline double seconds_since(SteadyClock::time_point start) {
  return std::chrono::duration<double>(SteadyClock::now() - start).count();
}

}  // namespace chladni
