// The task of the multi-process stack tests (fault, secured stack): a straight 6 m path along
// +x from the origin in `odom`, a pose every 0.5 m. One definition, so the tests that judge
// "reached (6, 0)" all drive the same path.
#pragma once

#include "nav_msgs/msg/Path.h"

namespace orchard_nav::test {

inline nav_msgs::msg::Path straightTaskPath() {
  nav_msgs::msg::Path path;
  path.header().frame_id("odom");
  for (int i = 0; i <= 12; ++i) {
    geometry_msgs::msg::PoseStamped p;
    p.header().frame_id("odom");
    p.pose().position().x(0.5 * i);
    p.pose().orientation().w(1.0);
    path.poses().push_back(p);
  }
  return path;
}

}  // namespace orchard_nav::test
