#include <gtest/gtest.h>

#include "orchard_nav/ros/names.hpp"

namespace orchard_nav::ros {
namespace {

TEST(Names, ResolvesAbsoluteRelativeAndPrivateNames) {
  EXPECT_EQ(resolveName("/odom", "/robot", "planner"), "/odom");
  EXPECT_EQ(resolveName("odom", "/robot", "planner"), "/robot/odom");
  EXPECT_EQ(resolveName("odom", "/", "planner"), "/odom");
  EXPECT_EQ(resolveName("~/start", "/", "track_controller"), "/track_controller/start");
  EXPECT_EQ(resolveName("~/start", "/r1", "track_controller"), "/r1/track_controller/start");
  EXPECT_THROW(resolveName("bad name", "/", "n"), std::invalid_argument);
  EXPECT_THROW(resolveName("odom/", "/", "n"), std::invalid_argument);
  EXPECT_THROW(resolveName("/1odom", "/", "n"), std::invalid_argument);
}

TEST(Names, RemapsResolvedNamesForThisNodeOnly) {
  const std::vector<RemapRule> rules = {{"", "odom", "/state/odom"},
                                        {"other", "/cmd_vel", "/x"},
                                        {"planner", "/plan", "/mission/plan"}};
  EXPECT_EQ(remapName("/odom", rules, "/", "planner"), "/state/odom");
  EXPECT_EQ(remapName("/cmd_vel", rules, "/", "planner"), "/cmd_vel");
  EXPECT_EQ(remapName("/plan", rules, "/", "planner"), "/mission/plan");
}

TEST(Names, DdsTopicNamesFollowRmwFastrtps) {
  EXPECT_EQ(topicToDds("/ouster/points"), "rt/ouster/points");
  EXPECT_EQ(serviceRequestToDds("/track_controller/start"), "rq/track_controller/startRequest");
  EXPECT_EQ(serviceReplyToDds("/track_controller/start"), "rr/track_controller/startReply");
  EXPECT_EQ(normaliseNamespace("robot/"), "/robot");
  EXPECT_EQ(normaliseNamespace(""), "/");
}

}  // namespace
}  // namespace orchard_nav::ros
