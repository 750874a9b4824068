// Live tuning of the planner: set_parameters on the rows of planner::parameterSchema() marked
// dynamic (the cost weights, the speed and acceleration limits, the horizon, the clearance
// margin and the solver's time cap) changes them between two planning cycles (every service
// request runs on the executor, like the planning timer). The rest size the optimisation problem
// or the endpoints and are read-only.
#include "orchard_nav/components/planner_component.hpp"
#include "orchard_nav/planner/parameter_schema.hpp"
#include "orchard_nav/ros/schema_parameters.hpp"

namespace orchard_nav::components {

void PlannerComponent::enableLiveTuning() {
  node_.parameters().setDynamic(ros::dynamicNames(planner::parameterSchema()));
  node_.parameters().setChangeHandler(
      [this](const ros::ParameterChanges& changes) { return applyParameterChanges(changes); });
}

std::string PlannerComponent::applyParameterChanges(const ros::ParameterChanges& changes) {
  planner::Parameters next = params_;
  for (const auto& [name, value] : changes) {
    ros::applyChange(planner::parameterSchema(), next, name, value);  // type and range checked
  }
  try {
    next.validate();  // open bounds and cross-field rules, e.g. nominal_speed <= max_speed
  } catch (const parameters::ParameterValueError& e) {
    return e.what();
  }
  // A new planner from the next cycle on; the hot start is dropped, so that cycle starts from
  // the task path. Its map starts from the latest cloud (the fused history is lost: the map's
  // own parameters are read-only, but LocalPlanner owns the map).
  planner_.emplace(next);
  if (!last_cloud_.empty()) planner_->updateMap(last_cloud_, last_sensor_origin_);
  params_ = next;
  return "";
}

}  // namespace orchard_nav::components
