// Argument checking: every bad input is a std::invalid_argument (ValueError in Python)
// whose message names the parameter, the value and the allowed range.
#pragma once

#include <charconv>
#include <cmath>
#include <sstream>
#include <type_traits>
#include <stdexcept>
#include <string>

namespace squirmers::core {

// Raised when a run cannot continue (overlap, non-finite value, failed solve).
// Arrives in Python as RuntimeError.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes one part of a message; a floating-point value in its shortest form that reads back
// to the same double (1e-12, 0.6), so messages are exact and readable.
template <class T>
void write_part(std::ostringstream& os, const T& part) {
  if constexpr (std::is_floating_point_v<T>) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, static_cast<double>(part));
    os.write(buf, res.ptr - buf);
  } else {
    os << part;
  }
}

template <class... Parts>
std::string concat(const Parts&... parts) {
  std::ostringstream os;
  (write_part(os, parts), ...);
  return os.str();
}

// Each throws std::invalid_argument with "<name> must ..., got <value>" when violated.
void require_finite(const char* name, double value);
void require_greater(const char* name, double value, double lo);   // finite and > lo
void require_in(const char* name, double value, double lo, double hi);  // finite, in [lo, hi]

}  // namespace squirmers::core
