// core/: argument checks name the parameter, the value and the allowed range.
#include <gtest/gtest.h>

#include <limits>

#include "squirmers/core/errors.hpp"

using squirmers::core::require_greater;
using squirmers::core::require_in;

TEST(Errors, MessageNamesParameterAndRange) {
  try {
    require_greater("s", 1.5, 2.0);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "s must be > 2, got 1.5");
  }
  EXPECT_THROW(require_in("c", std::numeric_limits<double>::quiet_NaN(), 0, 1),
               std::invalid_argument);
  EXPECT_THROW(require_in("c", 1.5, 0, 1), std::invalid_argument);
  EXPECT_NO_THROW(require_in("c", 0.5, 0, 1));
}
