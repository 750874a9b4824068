// Helpers of the conversion tests: the reason a conversion refuses an input, and a planar Pose
// message set by hand (so an expectation never comes from the code under test).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "orchard_nav/ros/messages.hpp"

namespace orchard_nav::test {

/// The message of the std::invalid_argument `f` throws ("" if it does not throw).
template <typename F>
std::string rejection(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

/// Expects `f` to throw std::invalid_argument whose message contains `needle`.
template <typename F>
void expectRejected(F&& f, const std::string& needle) {
  const std::string why = rejection(std::forward<F>(f));
  EXPECT_NE(why.find(needle), std::string::npos)
      << "expected an error mentioning '" << needle << "', got '" << why << "'";
}

/// Pose at (x, y, 0) turned by `yaw` about z: q = (0, 0, sin(yaw/2), cos(yaw/2)).
inline geometry_msgs::msg::Pose yawPose(double x, double y, double yaw) {
  geometry_msgs::msg::Pose p;
  p.position().x(x);
  p.position().y(y);
  p.position().z(0.0);
  p.orientation().x(0.0);
  p.orientation().y(0.0);
  p.orientation().z(std::sin(yaw / 2));
  p.orientation().w(std::cos(yaw / 2));
  return p;
}

}  // namespace orchard_nav::test
