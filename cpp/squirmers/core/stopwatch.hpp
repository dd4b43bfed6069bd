#pragma once
// Wall-clock seconds for the models' timing counters (Model::timings()).

#include <chrono>

namespace squirmers::core {

// Seconds (steady clock) elapsed since t0.
inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace squirmers::core
