// Live tuning of the track controller: set_parameters on the rows marked dynamic in
// controller::parameterSchema() (speeds, tolerances, R_min, lookahead, ...) and
// trackControllerSettingsSchema() (the /local_plan lookahead, the time-outs) changes them between
// two control cycles (every service request runs on the executor, like the timer). The rest
// (rate_hz, mode, resample_spacing, autostart, frames, message limits) shape endpoints or
// missions already set, and are read-only.
#include "orchard_nav/components/track_controller_component.hpp"
#include "orchard_nav/controller/parameter_schema.hpp"
#include "orchard_nav/ros/schema_parameters.hpp"

namespace orchard_nav::components {

void TrackControllerComponent::enableLiveTuning() {
  std::vector<std::string> names = ros::dynamicNames(controller::parameterSchema());
  for (auto& name : ros::dynamicNames(trackControllerSettingsSchema())) names.push_back(name);
  node_.parameters().setDynamic(names);
  node_.parameters().setChangeHandler(
      [this](const ros::ParameterChanges& changes) { return applyParameterChanges(changes); });
}

std::string TrackControllerComponent::applyParameterChanges(const ros::ParameterChanges& changes) {
  controller::Parameters next = params_;
  TrackControllerSettings next_settings = settings_;
  for (const auto& [name, value] : changes) {  // the store has checked type and range
    if (!ros::applyChange(controller::parameterSchema(), next, name, value)) {
      ros::applyChange(trackControllerSettingsSchema(), next_settings, name, value);
    }
  }
  try {
    next.validate();  // open bounds and cross-field rules: v_min <= v_nom <= max_speed, ...
    trackControllerSettingsSchema().validate(next_settings);
    controller_->setParameters(next);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  params_ = next;
  settings_ = next_settings;
  // setParameters took the /waypoints steering law; a followed /local_plan keeps its own.
  if (source_ == Source::kLocalPlan) {
    controller_->setSteering(settings_.local_plan_mode, settings_.local_plan_lookahead,
                             settings_.local_plan_aim_distance);
  }
  return "";
}

}  // namespace orchard_nav::components
