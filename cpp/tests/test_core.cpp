// core/: argument checks name the parameter, the value and the allowed range.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <utility>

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
  // A non-finite value gets the range too (NaN fails every comparison; inf is beyond any).
  for (const auto& [value, text] : {std::pair{std::numeric_limits<double>::quiet_NaN(), "nan"},
                                    std::pair{std::numeric_limits<double>::infinity(), "inf"}}) {
    try {
      require_greater("dt", value, 0.0);
      ADD_FAILURE() << "no exception for " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), std::string("dt must be finite and > 0, got ") + text);
    }
    try {
      require_in("c", value, 0, 1);
      ADD_FAILURE() << "no exception for " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), std::string("c must lie in [0, 1], got ") + text);
    }
  }
  EXPECT_THROW(require_in("c", 1.5, 0, 1), std::invalid_argument);
  EXPECT_NO_THROW(require_in("c", 0.5, 0, 1));
}
