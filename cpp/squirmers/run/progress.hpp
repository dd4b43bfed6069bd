// Progress of a run in simulated time, as text for stderr, for both drivers: a bar redrawn in
// place on a terminal (every 0.2 s of wall time), otherwise a plain line at most every
// `every` seconds; the last frame always. Shows the simulated time, the rate (simulated
// time per wall second) and the wall time left.
#pragma once

#include <chrono>
#include <string>

namespace squirmers::run {

class Progress {
 public:
  // t_start: the simulated time the run resumes from (the rate counts from there).
  Progress(double t_end, double t_start, bool tty, double every);
  // The text to write after a frame at time t ("" when it is not time yet).
  std::string update(double t);

 private:
  using clock = std::chrono::steady_clock;
  double t_end_, t_start_;
  bool tty_;
  double every_;
  clock::time_point start_, last_;
};

}  // namespace squirmers::run
