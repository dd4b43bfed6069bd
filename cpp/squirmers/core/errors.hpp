// Argument checking: every bad input is a std::invalid_argument (ValueError in Python)
// whose message names the parameter, the value and the allowed range.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace squirmers::core {

// Raised when a run cannot continue (overlap, non-finite value, failed solve).
// Arrives in Python as RuntimeError.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <class... Parts>
std::string concat(const Parts&... parts) {
  std::ostringstream os;
  os.precision(17);
  (os << ... << parts);
  return os.str();
}

// Each throws std::invalid_argument with "<name> must ..., got <value>" when violated.
void require_finite(const char* name, double value);
void require_greater(const char* name, double value, double lo);   // finite and > lo
void require_in(const char* name, double value, double lo, double hi);  // finite, in [lo, hi]

}  // namespace squirmers::core
