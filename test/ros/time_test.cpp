// ros/time.hpp: ROS Time ⇄ seconds ⇄ nanoseconds. Expected values are written out by hand from
// the definition (sec = ⌊ns / 10⁹⌋, nanosec = ns mod 10⁹).
#include "orchard_nav/ros/time.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace {

using namespace orchard_nav::ros;

builtin_interfaces::msg::Time stamp(std::int32_t sec, std::uint32_t nanosec) {
  builtin_interfaces::msg::Time t;
  t.sec(sec);
  t.nanosec(nanosec);
  return t;
}

TEST(RosTime, NanosecondsSplitIntoSecondsAndRemainder) {
  const auto t = timeFromNanoseconds(1'700'000'000'999'999'999);
  EXPECT_EQ(t.sec(), 1'700'000'000);
  EXPECT_EQ(t.nanosec(), 999'999'999u);
  EXPECT_EQ(timeFromNanoseconds(0).sec(), 0);
  EXPECT_EQ(timeFromNanoseconds(0).nanosec(), 0u);
  EXPECT_EQ(timeFromNanoseconds(1'000'000'000).sec(), 1);
  EXPECT_EQ(timeFromNanoseconds(1'000'000'000).nanosec(), 0u);
  // The last representable nanosecond before sec overflows int32.
  const auto last = timeFromNanoseconds(2'147'483'646'999'999'999);
  EXPECT_EQ(last.sec(), 2'147'483'646);
  EXPECT_EQ(last.nanosec(), 999'999'999u);
}

TEST(RosTime, NanosecondsOutsideTheMessageRangeAreRefused) {
  EXPECT_THROW(timeFromNanoseconds(-1), std::invalid_argument);
  EXPECT_THROW(timeFromNanoseconds(2'147'483'647'000'000'000), std::invalid_argument);
}

TEST(RosTime, RoundTripsThroughNanosecondsAndSeconds) {
  for (const std::int64_t ns :
       {std::int64_t{0}, std::int64_t{1}, std::int64_t{999'999'999}, std::int64_t{12'000'000'345},
        std::int64_t{1'765'000'000'123'456'789}}) {
    EXPECT_EQ(toNanoseconds(timeFromNanoseconds(ns)), ns) << ns;
  }
  EXPECT_DOUBLE_EQ(toSeconds(timeFromNanoseconds(2'500'000'000)), 2.5);
  EXPECT_EQ(toNanoseconds(toTimeMessage(3.25)), 3'250'000'000);
}

TEST(RosTime, UnnormalisedStampsAreRecognisedAndRefused) {
  EXPECT_TRUE(isNormalised(stamp(7, 999'999'999u)));
  EXPECT_FALSE(isNormalised(stamp(7, 1'000'000'000u)));
  EXPECT_THROW(toSeconds(stamp(7, 1'000'000'000u)), std::invalid_argument);
  EXPECT_THROW(toNanoseconds(stamp(7, 4'000'000'000u)), std::invalid_argument);
}

TEST(RosTime, DurationsFromSecondsRoundToTheNearestNanosecond) {
  EXPECT_EQ(durationFromSeconds(0.1).count(), 100'000'000);
  EXPECT_EQ(durationFromSeconds(1.0 / 3.0).count(), 333'333'333);
  EXPECT_EQ(durationFromSeconds(2.0 / 3.0).count(), 666'666'667);
  EXPECT_EQ(durationFromSeconds(0.0).count(), 0);
  EXPECT_THROW(durationFromSeconds(-0.001), std::invalid_argument);
  EXPECT_THROW(durationFromSeconds(std::nan("")), std::invalid_argument);
  EXPECT_THROW(durationFromSeconds(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(durationFromSeconds(1e10), std::invalid_argument);
}

}  // namespace
