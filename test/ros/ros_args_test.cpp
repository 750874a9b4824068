// The rcl logging and security arguments of parseRosArgs.
#include <gtest/gtest.h>

#include "orchard_nav/ros/ros_args.hpp"

namespace orchard_nav::ros {
namespace {

TEST(RosArgsLogging, DefaultsAreRcls) {
  const RosArgs a = parseRosArgs(std::vector<std::string>{"--ros-args", "-p", "x:=1"});
  EXPECT_FALSE(a.log_level.has_value());
  EXPECT_TRUE(a.logger_levels.empty());
  EXPECT_TRUE(a.rosout_logs);
  EXPECT_TRUE(a.stdout_logs);
  EXPECT_EQ(a.enclave, "");
}

TEST(RosArgsLogging, LevelForAllAndPerLogger) {
  const RosArgs a = parseRosArgs(std::vector<std::string>{"--ros-args", "--log-level", "WARN",
                                                          "--log-level", "robot.planner:=debug",
                                                          "--log-level", "perception:=Error"});
  ASSERT_TRUE(a.log_level.has_value());
  EXPECT_EQ(*a.log_level, LogLevel::kWarn);
  ASSERT_EQ(a.logger_levels.size(), 2u);
  EXPECT_EQ(a.logger_levels.at("robot.planner"), LogLevel::kDebug);
  EXPECT_EQ(a.logger_levels.at("perception"), LogLevel::kError);
}

TEST(RosArgsLogging, OutputSwitchesAndEnclave) {
  const RosArgs a = parseRosArgs(
      std::vector<std::string>{"--ros-args", "--disable-rosout-logs", "--disable-stdout-logs",
                               "--disable-external-lib-logs", "-e", "/orchard/planner"});
  EXPECT_FALSE(a.rosout_logs);
  EXPECT_FALSE(a.stdout_logs);
  EXPECT_EQ(a.enclave, "/orchard/planner");
  const RosArgs b = parseRosArgs(std::vector<std::string>{
      "--ros-args", "--disable-rosout-logs", "--enable-rosout-logs", "--enclave", "/x"});
  EXPECT_TRUE(b.rosout_logs);  // the last one wins, as in rcl
  EXPECT_EQ(b.enclave, "/x");
}

TEST(RosArgsLogging, BadValuesAreRefusedWithTheArgument) {
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--ros-args", "--log-level", "verbose"},
        std::vector<std::string>{"--ros-args", "--log-level", ":=debug"},
        std::vector<std::string>{"--ros-args", "--log-level", "planner:=loud"},
        std::vector<std::string>{"--ros-args", "--log-level"},
        std::vector<std::string>{"--ros-args", "-e", "relative/enclave"},
        std::vector<std::string>{"--ros-args", "--enclave"}}) {
    EXPECT_THROW(parseRosArgs(bad), std::invalid_argument) << bad.back();
  }
}

TEST(LogLevels, ParseAsRcutilsAndCarryLogMsgValues) {
  EXPECT_EQ(parseLogLevel("debug"), LogLevel::kDebug);
  EXPECT_EQ(parseLogLevel("Info"), LogLevel::kInfo);
  EXPECT_EQ(parseLogLevel("FATAL"), LogLevel::kFatal);
  EXPECT_EQ(static_cast<int>(LogLevel::kWarn), 30);  // rcl_interfaces/msg/Log WARN
  EXPECT_EQ(static_cast<int>(LogLevel::kError), 40);
}

}  // namespace
}  // namespace orchard_nav::ros
