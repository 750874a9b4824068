#include <gtest/gtest.h>

#include "orchard_nav/ros/parameters.hpp"

namespace orchard_nav::ros {
namespace {

const std::string kData = TEST_DATA_DIR;

RosArgs withFile(const std::string& name) {
  RosArgs args;
  args.params_files.push_back(kData + "/" + name);
  return args;
}

// The planner's declarations in these tests.
void declarePlanner(ParameterStore& store) {
  store.declare<bool>("use_sim_time", false, "follow /clock");
  store.declare<double>("rate_hz", 10.0, "replanning rate [Hz]", 0.1, 100.0);
  store.declare<double>("horizon", 6.0, "planning horizon [m]", 1.0, 30.0);
  store.declareChoice("mode", "pure_pursuit", {"clipped_p2p", "pure_pursuit"}, "controller");
  store.declare<std::vector<double>>("weights", {1.0}, "cost weights");
  store.declare<double>("limits.vmax", 0.6, "speed limit [m/s]", 0.0, 3.0);
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

TEST(Parameters, GoodFileGivesValuesNestedKeysAndIntegerForDouble) {
  ParameterStore store("/planner", withFile("good.yaml"));
  declarePlanner(store);
  store.checkAllDeclared();
  const auto& d = store.declared();
  EXPECT_EQ(std::get<double>(d[1].second), 20.0);
  EXPECT_EQ(std::get<double>(d[2].second), 8.0);
  EXPECT_EQ(std::get<std::string>(d[3].second), "clipped_p2p");
  EXPECT_EQ(std::get<std::vector<double>>(d[4].second), (std::vector<double>{1.0, 2.0, 3.5}));
  EXPECT_EQ(std::get<double>(d[5].second), 0.8);
}

TEST(Parameters, DefaultsWhenNothingIsGiven) {
  ParameterStore store("/planner", RosArgs{});
  declarePlanner(store);
  EXPECT_EQ(std::get<double>(store.declared()[1].second), 10.0);
  EXPECT_NO_THROW(store.checkAllDeclared());
}

TEST(Parameters, UnknownKeyNamesFileAndKey) {
  ParameterStore store("/planner", withFile("unknown_key.yaml"));
  declarePlanner(store);
  const std::string e = errorOf([&] { store.checkAllDeclared(); });
  EXPECT_NE(e.find("unknown_key.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown parameter 'rate_hzz'"), std::string::npos) << e;
}

TEST(Parameters, WrongTypeSaysWhatWasExpected) {
  ParameterStore store("/planner", withFile("wrong_type.yaml"));
  const std::string e = errorOf([&] { declarePlanner(store); });
  EXPECT_NE(e.find("wrong_type.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("'rate_hz'"), std::string::npos) << e;
  EXPECT_NE(e.find("expected double in [0.1, 100], got string \"fast\""), std::string::npos) << e;
}

TEST(Parameters, OutOfRangeSaysTheRange) {
  ParameterStore store("/planner", withFile("out_of_range.yaml"));
  const std::string e = errorOf([&] { declarePlanner(store); });
  EXPECT_NE(e.find("out_of_range.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("expected double in [0.1, 100], got -5"), std::string::npos) << e;
}

TEST(Parameters, StringOutsideChoicesIsRejected) {
  RosArgs args;
  args.params.push_back({"", "mode", "zigzag"});
  ParameterStore store("/planner", args);
  const std::string e = errorOf([&] { declarePlanner(store); });
  EXPECT_NE(e.find("one of 'clipped_p2p' 'pure_pursuit'"), std::string::npos) << e;
}

TEST(Parameters, MissingFileIsNamed) {
  const std::string e = errorOf([] { ParameterStore("/planner", withFile("nope.yaml")); });
  EXPECT_NE(e.find("nope.yaml: cannot open parameter file"), std::string::npos) << e;
}

TEST(Parameters, OtherNodesSectionsAreIgnored) {
  ParameterStore store("/planner", withFile("other_node.yaml"));
  declarePlanner(store);
  EXPECT_NO_THROW(store.checkAllDeclared());
}

TEST(Parameters, CommandLineOverridesFileAndIsTyped) {
  RosArgs args = parseRosArgs({"--ros-args", "--params-file", kData + "/good.yaml", "-p",
                               "rate_hz:=42.5", "-p", "planner:horizon:=12", "-p",
                               "other:horizon:=99", "-p", "weights:=[4, 5]"});
  ParameterStore store("/planner", args);
  declarePlanner(store);
  const auto& d = store.declared();
  EXPECT_EQ(std::get<double>(d[1].second), 42.5);
  EXPECT_EQ(std::get<double>(d[2].second), 12.0);  // the rule for node 'other' is not ours
  EXPECT_EQ(std::get<std::vector<double>>(d[4].second), (std::vector<double>{4.0, 5.0}));
  const std::string e = errorOf([&] {
    RosArgs bad;
    bad.params.push_back({"", "rate_hz", "true"});
    ParameterStore s("/planner", bad);
    declarePlanner(s);
  });
  EXPECT_NE(e.find("command line '-p rate_hz:=true'"), std::string::npos) << e;
  EXPECT_NE(e.find("got bool true"), std::string::npos) << e;
}

TEST(Parameters, NodeKeysMatchAsRos2Does) {
  EXPECT_TRUE(parameterKeyMatches("/**", "/a/b"));
  EXPECT_TRUE(parameterKeyMatches("planner", "/planner"));
  EXPECT_TRUE(parameterKeyMatches("/robot/planner", "/robot/planner"));
  EXPECT_TRUE(parameterKeyMatches("/**/planner", "/robot/planner"));
  EXPECT_FALSE(parameterKeyMatches("planner", "/robot/planner"));
  EXPECT_FALSE(parameterKeyMatches("/**/planner", "/robot/controller"));
}

TEST(RosArgs, RejectsUnknownAndMalformedArguments) {
  EXPECT_THROW(parseRosArgs({"--ros-args", "--bogus"}), std::invalid_argument);
  EXPECT_THROW(parseRosArgs({"--ros-args", "-r", "no_assignment"}), std::invalid_argument);
  EXPECT_THROW(parseRosArgs({"--ros-args", "-p"}), std::invalid_argument);
  const RosArgs a = parseRosArgs({"app_arg", "--ros-args", "-r", "__node:=x", "--", "tail"});
  EXPECT_EQ(a.unparsed, (std::vector<std::string>{"app_arg", "tail"}));
  ASSERT_EQ(a.remaps.size(), 1u);
  EXPECT_EQ(a.remaps[0].from, "__node");
  EXPECT_EQ(a.remaps[0].to, "x");
}

}  // namespace
}  // namespace orchard_nav::ros
