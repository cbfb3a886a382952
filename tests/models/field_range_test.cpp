// How the documented ranges and numbers read in messages and tables.

#include "models/field_range.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace dhsim::models {
namespace {

TEST(FieldRange, NumberTextIsTheShortestTextThatReadsBackTheSame) {
  EXPECT_EQ(numberText(86400.0), "86400");
  EXPECT_EQ(numberText(0.25), "0.25");
  EXPECT_EQ(numberText(1e-9), "1e-09");
  EXPECT_EQ(numberText(2.592e6), "2.592e+06");
  EXPECT_EQ(numberText(INFINITY), "inf");
  EXPECT_EQ(numberText(NAN), "nan");
  for (const double x : {0.1, 1.0 / 3.0, 9.80665, -1234.5678, 6.02214076e23})
    EXPECT_EQ(std::strtod(numberText(x).c_str(), nullptr), x) << x;
}

TEST(FieldRange, FixedTextHasTheDecimalsAsked) {
  EXPECT_EQ(fixedText(1.3449, 2), "1.34");
  EXPECT_EQ(fixedText(395.6, 0), "396");
  EXPECT_EQ(fixedText(-0.05, 1), "-0.1");
  EXPECT_EQ(fixedText(1e20, 1), "100000000000000000000.0");
}

TEST(FieldRange, AViolationNamesTheValueTheRangeAndTheMeaning) {
  const FieldRanges ranges("test", {{"simulation.duration", "s", 1e-3, 86400.0, "simulated time"}});
  EXPECT_EQ(ranges.violation("simulation.duration", 10.0), "");
  EXPECT_EQ(ranges.violation("simulation.duration", 1e6),
            "= 1e+06: must lie in [0.001, 86400] s (simulated time)");
  EXPECT_THROW(ranges.of("simulation.nothing"), std::logic_error);
}

}  // namespace
}  // namespace dhsim::models
