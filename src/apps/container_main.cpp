// orchard_nav_container --nodes planner,track_controller [--isolated] [--ros-args ...]
// Runs several components in one process on one DomainParticipant. `--ros-args` apply to
// every node; prefix a rule with a node name (`-r planner:/odom:=/state`) to aim it at one.
// Every callback runs on one thread, as in rclcpp's component_container; with --isolated each
// node has an executor and thread of its own, as in component_container_isolated.
#include <iostream>
#include <map>
#include <sstream>

#include "orchard_nav/components/component_main.hpp"
#include "orchard_nav/components/perception_component.hpp"
#include "orchard_nav/components/planner_component.hpp"
#include "orchard_nav/components/sim_component.hpp"
#include "orchard_nav/components/track_controller_component.hpp"

using namespace orchard_nav;
using components::componentSpec;

int main(int argc, char** argv) {
  const std::map<std::string, components::ComponentSpec> known = {
      {"perception", componentSpec<components::PerceptionComponent>("perception")},
      {"planner", componentSpec<components::PlannerComponent>("planner")},
      {"sim", componentSpec<components::SimComponent>("sim")},
      {"track_controller", componentSpec<components::TrackControllerComponent>("track_controller")},
  };
  std::string names;
  components::Threading threading = components::Threading::kSingleThread;
  ros::RosArgs args;
  try {
    args = ros::parseRosArgs(argc, argv);
  } catch (const std::invalid_argument& e) {
    return components::reportBadArguments("container", e.what());
  }
  for (std::size_t i = 0; i < args.unparsed.size(); ++i) {
    if (args.unparsed[i] == "--nodes" && i + 1 < args.unparsed.size()) {
      names = args.unparsed[++i];
    } else if (args.unparsed[i] == "--isolated") {
      threading = components::Threading::kThreadPerNode;
    } else {
      return components::reportBadArguments("container",
                                            "unexpected argument '" + args.unparsed[i] + "'");
    }
  }
  std::vector<components::ComponentSpec> specs;
  std::istringstream list(names);
  for (std::string name; std::getline(list, name, ',');) {
    const auto it = known.find(name);
    if (it == known.end()) {
      std::string all;
      for (const auto& [k, v] : known) all += " " + k;
      return components::reportBadArguments("container",
                                            "unknown component '" + name + "' (known:" + all + ")");
    }
    specs.push_back(it->second);
  }
  if (specs.empty()) {
    std::cerr << "usage: orchard_nav_container --nodes NAME[,NAME...] [--isolated] [--ros-args "
                 "...]\n";
    return components::kExitBadParameters;
  }
  return components::runComponents("container", specs, args, threading);
}
