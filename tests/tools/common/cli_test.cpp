// The shared numeric-flag check of every tool (tools/common): finite values only, readable
// ranges.
#include <ink/tools/cli.hpp>

#include <gtest/gtest.h>

#include <limits>

namespace {

using ink::tools::NumberRange;
using ink::tools::parse_number;

TEST(NumberRange, DescribesRangesAsPeopleWriteThem) {
    EXPECT_EQ((NumberRange{1, 16384, true}).describe(), "a whole number from 1 to 16384");
    EXPECT_EQ((NumberRange{0, 1e12, false, true}).describe(), "a number > 0 and <= 1e+12");
    EXPECT_EQ((NumberRange{0.5, 2.5}).describe(), "a number from 0.5 to 2.5");
    NumberRange positive;
    positive.min = 0;
    positive.min_exclusive = true;
    EXPECT_EQ(positive.describe(), "a number > 0");
    EXPECT_EQ((NumberRange{}).describe(), "a number");
    EXPECT_EQ((NumberRange{1, 16, true}).interval(), "in [1, 16]");
    EXPECT_EQ(positive.interval(), "in (0, inf)");
}

TEST(NumberRange, RefusesNanInfinitiesAndValuesOutside) {
    const NumberRange unit{0, 1};
    for (const char* bad : {"nan", "NaN", "-nan", "inf", "-inf", "infinity", "1e400", "", "0.5x",
                            "x", "1.5", "-0.1"}) {
        auto v = parse_number(bad, unit);
        ASSERT_FALSE(v) << bad;
        EXPECT_EQ(v.error().message,
                  "must be a number from 0 to 1, got '" + std::string(bad) + "'");
    }
    EXPECT_EQ(*parse_number("0.25", unit), 0.25);
    EXPECT_EQ(*parse_number("1", unit), 1.0);
    EXPECT_EQ(*parse_number("1e-3", unit), 0.001);
    const NumberRange count{1, 100, true};
    EXPECT_FALSE(parse_number("2.5", count)) << "not a whole number";
    EXPECT_FALSE(parse_number("1e2", count)) << "whole numbers are written as digits";
    EXPECT_FALSE(parse_number("0", count));
    EXPECT_EQ(*parse_number("100", count), 100.0);
    const NumberRange above{0, std::numeric_limits<double>::max(), false, true};
    EXPECT_FALSE(parse_number("0", above)) << "exclusive minimum";
    EXPECT_TRUE(parse_number("1e-30", above));
}

} // namespace
