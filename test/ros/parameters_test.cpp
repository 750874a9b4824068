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

double valueOf(const ParameterStore& store, const std::string& name) {
  return std::get<double>(store.find(name)->second);
}

TEST(ParameterSet, AcceptsADynamicValueInRangeAndAnIntegerForADouble) {
  ParameterStore store("/planner", RosArgs{});
  declarePlanner(store);
  store.setDynamic({"horizon"});
  EXPECT_TRUE(store.set({{"horizon", 8.0}}).successful);
  EXPECT_EQ(valueOf(store, "horizon"), 8.0);
  EXPECT_TRUE(store.set({{"horizon", std::int64_t{9}}}).successful);
  EXPECT_EQ(valueOf(store, "horizon"), 9.0);
}

TEST(ParameterSet, RefusalsNameTheParameterAndChangeNothing) {
  ParameterStore store("/planner", RosArgs{});
  declarePlanner(store);
  store.setDynamic({"horizon", "mode"});
  const auto out_of_range = store.set({{"horizon", 50.0}});
  EXPECT_FALSE(out_of_range.successful);
  EXPECT_EQ(out_of_range.reason, "parameter 'horizon': expected double in [1, 30], got double 50");
  const auto read_only = store.set({{"rate_hz", 5.0}});
  EXPECT_FALSE(read_only.successful);
  EXPECT_NE(read_only.reason.find("'rate_hz' is read-only"), std::string::npos);
  const auto unknown = store.set({{"no_such", 1.0}});
  EXPECT_FALSE(unknown.successful);
  EXPECT_NE(unknown.reason.find("'no_such' is not declared"), std::string::npos);
  const auto wrong_type = store.set({{"horizon", std::string("far")}});
  EXPECT_FALSE(wrong_type.successful);
  EXPECT_NE(wrong_type.reason.find("expected double"), std::string::npos);
  EXPECT_FALSE(store.set({{"mode", std::string("unclipped_p2p")}}).successful) << "not a choice";
  // All or none: the good value before the bad one is not applied either.
  EXPECT_FALSE(store.set({{"horizon", 7.0}, {"rate_hz", 5.0}}).successful);
  EXPECT_EQ(valueOf(store, "horizon"), 6.0);
  EXPECT_EQ(valueOf(store, "rate_hz"), 10.0);
  EXPECT_EQ(std::get<std::string>(store.find("mode")->second), "pure_pursuit");
}

TEST(ParameterSet, AnOpenBoundIsRefusedItselfAndStatedAsAConstraint) {
  ParameterStore store("/controller", RosArgs{});
  ParameterDescriptor speed;
  speed.name = "speed";
  speed.default_value = 0.5;
  speed.description = "speed";
  speed.min = 0.0;
  speed.max = 2.0;
  speed.min_open = true;
  speed.dynamic = true;
  store.declare(speed);
  EXPECT_EQ(additionalConstraints(speed), "in (0, 2]");
  const auto at_bound = store.set({{"speed", 0.0}});
  EXPECT_FALSE(at_bound.successful);
  EXPECT_EQ(at_bound.reason, "parameter 'speed': expected double in (0, 2], got double 0");
  EXPECT_EQ(valueOf(store, "speed"), 0.5);
  EXPECT_TRUE(store.set({{"speed", 2.0}}).successful) << "the closed side takes its bound";
  EXPECT_TRUE(store.set({{"speed", 1e-9}}).successful);

  ParameterDescriptor period = speed;
  period.name = "period";
  period.min = 0.01;
  period.max = 1.0;
  period.min_open = false;
  period.zero_allowed = true;
  store.declare(period);
  EXPECT_EQ(additionalConstraints(period), "0 or in [0.01, 1]");
  EXPECT_TRUE(store.set({{"period", 0.0}}).successful);
  EXPECT_FALSE(store.set({{"period", 0.005}}).successful);

  RosArgs args;
  args.params.push_back({"", "speed", "0.0"});
  ParameterStore given("/controller", args);
  EXPECT_NE(errorOf([&] { given.declare(speed); }).find("expected double in (0, 2], got 0"),
            std::string::npos);
}

TEST(ParameterSet, ArraySizeAndElementsAreChecked) {
  ParameterStore store("/sim", RosArgs{});
  ParameterDescriptor pose;
  pose.name = "pose";
  pose.default_value = std::vector<double>{0.0, 0.0, 0.0};
  pose.description = "pose";
  pose.size = 3;
  pose.dynamic = true;
  store.declare(pose);
  EXPECT_EQ(additionalConstraints(pose), "3 elements");
  const auto short_pose = store.set({{"pose", std::vector<double>{1.0, 2.0}}});
  EXPECT_FALSE(short_pose.successful);
  EXPECT_NE(short_pose.reason.find("double array of 3 elements"), std::string::npos)
      << short_pose.reason;
  EXPECT_TRUE(store.set({{"pose", std::vector<std::int64_t>{1, 2, 3}}}).successful);
  EXPECT_EQ(std::get<std::vector<double>>(store.find("pose")->second),
            (std::vector<double>{1.0, 2.0, 3.0}));

  ParameterDescriptor qos;
  qos.name = "qos";
  qos.default_value = std::vector<std::string>{"reliable"};
  qos.description = "qos";
  qos.choices = {"reliable", "latched"};
  qos.dynamic = true;
  store.declare(qos);
  EXPECT_EQ(additionalConstraints(qos), "each one of: reliable latched");
  EXPECT_FALSE(store.set({{"qos", std::vector<std::string>{"latched", "fast"}}}).successful);
  EXPECT_TRUE(store.set({{"qos", std::vector<std::string>{"latched", "reliable"}}}).successful);
}

TEST(ParameterSet, TheChangeHandlerSeesTheWholeChangeAndMayRefuseIt) {
  ParameterStore store("/planner", RosArgs{});
  declarePlanner(store);
  store.setDynamic({"horizon", "limits.vmax"});
  ParameterChanges seen;
  store.setChangeHandler([&seen](const ParameterChanges& changes) {
    seen = changes;
    for (const auto& [name, value] : changes) {
      if (name == "horizon" && std::get<double>(value) > 20.0) return std::string("too far");
    }
    return std::string();
  });
  EXPECT_TRUE(store.set({{"horizon", 10.0}, {"limits.vmax", std::int64_t{1}}}).successful);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(std::get<double>(seen[1].second), 1.0) << "coerced before the handler sees it";
  const auto refused = store.set({{"limits.vmax", 0.5}, {"horizon", 25.0}});
  EXPECT_FALSE(refused.successful);
  EXPECT_EQ(refused.reason, "too far");
  EXPECT_EQ(valueOf(store, "horizon"), 10.0);
  EXPECT_EQ(valueOf(store, "limits.vmax"), 1.0);
}

TEST(ParameterSet, OnlyDeclaredParametersCanBeMadeDynamic) {
  ParameterStore store("/planner", RosArgs{});
  declarePlanner(store);
  EXPECT_NE(errorOf([&] {
              store.setDynamic({"horizon", "no_such"});
            }).find("'no_such'"),
            std::string::npos);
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
