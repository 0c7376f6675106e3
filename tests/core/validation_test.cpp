#include "terraforce/core/validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "terraforce/core/error.hpp"

namespace terraforce {
namespace {

TEST(Validator, ReportsFirstViolationWithKeyValueAndConstraint) {
  Validator v("soil");
  v.positive("c1", -5).non_negative("c20", -1);
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.violation()->key, "soil.c1");
  EXPECT_EQ(v.violation()->message, "soil.c1 = -5: must be > 0");
  std::string why;
  EXPECT_FALSE(v.is_valid(&why));
  EXPECT_EQ(why, "soil.c1 = -5: must be > 0");
}

TEST(Validator, NonFiniteValuesFailEveryNumericCheck) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(Validator().positive("a", nan).ok());
  EXPECT_FALSE(Validator().non_negative("a", std::numeric_limits<double>::infinity()).ok());
  EXPECT_FALSE(Validator().in_range("a", nan, 0, 1).ok());
  EXPECT_FALSE(Validator().finite("a", -std::numeric_limits<double>::infinity()).ok());
}

TEST(Validator, RangesAndOrderAreChecked) {
  EXPECT_TRUE(Validator().in_range("a", 1.0, 0.0, 1.0).ok());
  EXPECT_FALSE(Validator().in_open_closed("a", 0.0, 0.0, 1.0).ok());
  EXPECT_TRUE(Validator().in_open_closed("a", 1.0, 0.0, 1.0).ok());
  Validator v("aac");
  v.less("g0", 0.5, "g1", 0.2);
  EXPECT_EQ(v.violation()->message, "aac.g0 = 0.5: must be < aac.g1 = 0.2");
  EXPECT_EQ(Validator().integer_range("n", 7, 0, 3).violation()->message,
            "n = 7: must be an integer in [0, 3]");
}

TEST(Validator, ThrowsConfigErrorCarryingTheKey) {
  Validator v("robot");
  v.positive("cycle", 0.0);
  try {
    v.throw_if_invalid();
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "robot.cycle");
    EXPECT_STREQ(e.what(), "robot.cycle = 0: must be > 0");
  }
  EXPECT_NO_THROW(Validator().positive("x", 1.0).throw_if_invalid());
}

TEST(FormatNumber, RoundTripsShortest) {
  EXPECT_EQ(format_number(3e7), "3e+07");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(-5), "-5");
}

}  // namespace
}  // namespace terraforce
