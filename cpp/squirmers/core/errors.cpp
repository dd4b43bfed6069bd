#include "squirmers/core/errors.hpp"

namespace squirmers::core {

void require_finite(const char* name, double value) {
  if (!std::isfinite(value))
    throw std::invalid_argument(concat(name, " must be finite, got ", value));
}

void require_greater(const char* name, double value, double lo) {
  require_finite(name, value);
  if (!(value > lo)) throw std::invalid_argument(concat(name, " must be > ", lo, ", got ", value));
}

void require_in(const char* name, double value, double lo, double hi) {
  require_finite(name, value);
  if (!(value >= lo && value <= hi))
    throw std::invalid_argument(concat(name, " must lie in [", lo, ", ", hi, "], got ", value));
}

}  // namespace squirmers::core
