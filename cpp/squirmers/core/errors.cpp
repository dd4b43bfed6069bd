#include "squirmers/core/errors.hpp"

namespace squirmers::core {

namespace {
std::string overlap_message(int i, int j, double gap, double time) {
  return std::isnan(time) ? concat("particles ", i, " and ", j, " overlap: surface gap r/a - 2 = ", gap)
                          : concat("particles ", i, " and ", j, " overlap at t = ", time,
                                   ": surface gap r/a - 2 = ", gap);
}
}  // namespace

OverlapError::OverlapError(int i_, int j_, double gap_, double time_)
    : SimulationError(overlap_message(i_, j_, gap_, time_)), i(i_), j(j_), gap(gap_), time(time_) {}

OverlapError::OverlapError(const OverlapError& e, double time_, const std::string& context)
    : SimulationError(context + overlap_message(e.i, e.j, e.gap, time_)),
      i(e.i), j(e.j), gap(e.gap), time(time_) {}

void require_finite(const char* name, double value) {
  if (!std::isfinite(value))
    throw std::invalid_argument(concat(name, " must be finite, got ", value));
}

// The messages of non-finite values name the allowed range too.
void require_greater(const char* name, double value, double lo) {
  if (!std::isfinite(value))
    throw std::invalid_argument(concat(name, " must be finite and > ", lo, ", got ", value));
  if (!(value > lo)) throw std::invalid_argument(concat(name, " must be > ", lo, ", got ", value));
}

void require_in(const char* name, double value, double lo, double hi) {
  if (!(std::isfinite(value) && value >= lo && value <= hi))
    throw std::invalid_argument(concat(name, " must lie in [", lo, ", ", hi, "], got ", value));
}

}  // namespace squirmers::core
