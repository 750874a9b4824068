// Live tuning of the planner: set_parameters on the parameters below changes them between two
// planning cycles (every service request runs on the executor, like the planning timer).
#include <map>

#include "orchard_nav/components/planner_component.hpp"

namespace orchard_nav::components {
namespace {

// The parameters that may change while the node runs, and the field each one sets: the cost
// weights, the speed and acceleration limits, the horizon, the clearance margin and the solver
// caps. The rest (robot size, spline degree and knot interval, grid resolution, rate, message
// limits) size the optimisation problem or the endpoints and are read-only.
const std::map<std::string, double planner::Parameters::*>& realFields() {
  using P = planner::Parameters;
  static const std::map<std::string, double P::*> kFields = {
      {"lambda_smoothness", &P::lambda_smoothness},
      {"lambda_collision", &P::lambda_collision},
      {"lambda_feasibility", &P::lambda_feasibility},
      {"lambda_velocity", &P::lambda_velocity},
      {"lambda_acceleration", &P::lambda_acceleration},
      {"lambda_curvature", &P::lambda_curvature},
      {"lambda_path", &P::lambda_path},
      {"lambda_clearance", &P::lambda_clearance},
      {"curvature_max", &P::curvature_max},
      {"max_speed", &P::max_speed},
      {"max_acceleration", &P::max_acceleration},
      {"nominal_speed", &P::nominal_speed},
      {"horizon", &P::horizon},
      {"clearance_margin", &P::clearance_margin},
      {"max_solve_time", &P::max_solve_time},
      {"hot_start_max_deviation", &P::hot_start_max_deviation},
  };
  return kFields;
}

}  // namespace

void PlannerComponent::enableLiveTuning() {
  std::vector<std::string> names;
  for (const auto& [name, field] : realFields()) names.push_back(name);
  node_.parameters().setDynamic(names);
  node_.parameters().setChangeHandler(
      [this](const ros::ParameterChanges& changes) { return applyParameterChanges(changes); });
}

std::string PlannerComponent::applyParameterChanges(const ros::ParameterChanges& changes) {
  planner::Parameters next = params_;
  for (const auto& [name, value] : changes) {
    next.*(realFields().at(name)) = std::get<double>(value);  // type and range checked
  }
  try {
    next.validate();  // cross-field rules, e.g. nominal_speed <= max_speed
  } catch (const std::invalid_argument& e) {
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
