// libFuzzer target: the ROS 2 parameter-file loader (ros::ParameterStore with --params-file,
// src/ros/parameters.cpp) and the --ros-args parser (ros::parseRosArgs). The input is split at
// the first 0 byte: before it, the text of a parameter file; after it, command-line arguments
// separated by 0 bytes. The file is loaded for node /planner, a parameter of every type is
// declared (with ranges and choices), then unclaimed keys are checked. Contract, besides ASan
// + UBSan: a bad file or value is a ros::ParameterError and a bad argument std::invalid_argument;
// nothing else leaves the loader, and an accepted value has the declared type and range.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "message_archive.hpp"
#include "orchard_nav/ros/parameters.hpp"

namespace {

using namespace orchard_nav;
using orchard_nav::reliability::fuzz::check;

const std::string& filePath() {
  static const std::string path =
      "/tmp/orchard_nav_fuzz_params_" + std::to_string(getpid()) + ".yaml";
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(bytes), size);
  const std::size_t split = input.find('\0');
  const std::string yaml = input.substr(0, split);
  std::vector<std::string> args;
  if (split != std::string::npos) {
    std::size_t begin = split + 1;
    while (begin <= input.size()) {
      std::size_t end = input.find('\0', begin);
      if (end == std::string::npos) end = input.size();
      args.push_back(input.substr(begin, end - begin));
      begin = end + 1;
    }
  }
  {
    std::ofstream out(filePath(), std::ios::binary | std::ios::trunc);
    out << yaml;
  }

  ros::RosArgs ros_args;
  try {
    ros_args = ros::parseRosArgs(args);
  } catch (const std::invalid_argument&) {
    ros_args = {};
  }
  ros_args.params_files.insert(ros_args.params_files.begin(), filePath());
  try {
    ros::ParameterStore store("/planner", ros_args);
    const double rate = store.declare<double>("rate_hz", 10.0, "rate", 0.0, 100.0);
    check(std::isfinite(rate) && rate >= 0.0 && rate <= 100.0, "double outside its range");
    const auto n = store.declare<std::int64_t>("max_retries", 2, "retries", 0.0, 10.0);
    check(n >= 0 && n <= 10, "integer outside its range");
    store.declare<bool>("hot_start", true, "flag");
    const auto name = store.declareChoice("mode", "a", {"a", "b"}, "choice");
    check(name == "a" || name == "b", "string outside its choices");
    store.declare<std::string>("frame", "odom", "text");
    const auto v =
        store.declare<std::vector<double>>("initial_pose", {0.0, 0.0, 0.0}, "array", -100.0, 100.0);
    for (double x : v) check(std::isfinite(x) && x >= -100.0 && x <= 100.0, "array element");
    store.declare<std::vector<std::int64_t>>("ids", {1}, "integer array");
    store.declare<std::vector<std::string>>("names", {"x"}, "string array");
    store.checkAllDeclared();
  } catch (const ros::ParameterError&) {
  }
  return 0;
}
