#include "squirmers/run/progress.hpp"

#include <cmath>
#include <cstdio>

namespace squirmers::run {

Progress::Progress(double t_end, double t_start, bool tty, double every)
    : t_end_(t_end), t_start_(t_start), tty_(tty), every_(tty ? 0.2 : every), start_(clock::now()), last_(start_) {}

std::string Progress::update(double t) {
  const auto now = clock::now();
  const bool final = t >= t_end_;
  if (!final && std::chrono::duration<double>(now - last_).count() < every_) return "";
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double rate = wall > 0 ? (t - t_start_) / wall : 0.0;
  const double left = rate > 0 ? (t_end_ - t) / rate : NAN;
  const double frac = t_end_ > 0 ? t / t_end_ : 1.0;
  char text[160];
  std::snprintf(text, sizeof text, "t = %.4g / %.4g  %.3g time units/s  %.0f s left", t, t_end_, rate, left);
  char line[220];
  if (tty_) {
    const int filled = frac >= 1.0 ? 30 : frac <= 0.0 ? 0 : static_cast<int>(30 * frac);
    const std::string bar = std::string(filled, '#') + std::string(30 - filled, '-');
    std::snprintf(line, sizeof line, "\r[%s] %5.1f%%  %s%s", bar.c_str(), 100 * frac, text, final ? "\n" : "");
  } else {
    std::snprintf(line, sizeof line, "%5.1f%%  %s\n", 100 * frac, text);
  }
  return line;
}

}  // namespace squirmers::run
