// isReaderGuid: the entity kinds of RTPS 9.3.1.2 (the last octet of the entity id).
#include <gtest/gtest.h>

#include "orchard_nav/ros/service.hpp"

namespace orchard_nav::ros {
namespace {

GUID_t withKind(std::uint8_t kind) {
  GUID_t guid;
  guid.entityId.value[3] = kind;
  return guid;
}

TEST(ServiceReplyRule, ReadersAreWaitedForWritersAreAnsweredAtOnce) {
  EXPECT_TRUE(isReaderGuid(withKind(0x04)));   // user reader, no key (a reply reader)
  EXPECT_TRUE(isReaderGuid(withKind(0x07)));   // user reader, with key
  EXPECT_TRUE(isReaderGuid(withKind(0xc7)));   // built-in reader
  EXPECT_FALSE(isReaderGuid(withKind(0x03)));  // user writer, no key (a request writer)
  EXPECT_FALSE(isReaderGuid(withKind(0x02)));  // user writer, with key
  EXPECT_FALSE(isReaderGuid(withKind(0xc2)));  // built-in writer
  EXPECT_FALSE(isReaderGuid(GUID_t::unknown()));
}

}  // namespace
}  // namespace orchard_nav::ros
