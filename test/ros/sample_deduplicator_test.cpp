// SampleDeduplicator: each (writer, sequence number) once, never older than the newest.
#include "orchard_nav/ros/sample_deduplicator.hpp"

#include <gtest/gtest.h>

namespace orchard_nav::ros {
namespace {

Gid writer(std::uint8_t last) {
  Gid gid{};
  gid[15] = last;
  return gid;
}

TEST(SampleDeduplicator, AdmitsEachSampleOfAWriterOnce) {
  SampleDeduplicator dedup;
  EXPECT_TRUE(dedup.admit(writer(1), 1));
  EXPECT_FALSE(dedup.admit(writer(1), 1));  // the same sample through the second reader
  EXPECT_TRUE(dedup.admit(writer(1), 2));
  EXPECT_FALSE(dedup.admit(writer(1), 2));
}

TEST(SampleDeduplicator, DropsASampleOlderThanOneDelivered) {
  // The volatile reader delivered sample 5 before the transient-local reader got the latched 4.
  SampleDeduplicator dedup;
  EXPECT_TRUE(dedup.admit(writer(1), 5));
  EXPECT_FALSE(dedup.admit(writer(1), 4));
  EXPECT_TRUE(dedup.admit(writer(1), 7));  // a gap (keep-last history) is fine
}

TEST(SampleDeduplicator, KeepsWritersApart) {
  SampleDeduplicator dedup;
  EXPECT_TRUE(dedup.admit(writer(1), 3));
  EXPECT_TRUE(dedup.admit(writer(2), 1));  // another publisher starts at 1
  EXPECT_TRUE(dedup.admit(writer(2), 2));
  EXPECT_FALSE(dedup.admit(writer(1), 3));
}

}  // namespace
}  // namespace orchard_nav::ros
