// Live tuning of the track controller: set_parameters on the parameters below changes them
// between two control cycles (every service request runs on the executor, like the timer).
#include <map>

#include "orchard_nav/components/track_controller_component.hpp"

namespace orchard_nav::components {
namespace {

// The parameters that may change while the node runs, and the field each one sets. The rest
// (rate_hz, mode, resample_spacing, autostart, topics and frames, limits on message sizes)
// shape endpoints or missions already set, and are read-only.
const std::map<std::string, double controller::Parameters::*>& coreFields() {
  using P = controller::Parameters;
  static const std::map<std::string, double P::*> kFields = {
      {"v_nom", &P::v_nom},
      {"v_align", &P::v_align},
      {"v_min", &P::v_min},
      {"max_speed", &P::max_speed},
      {"reach_radius", &P::reach_radius},
      {"heading_tolerance", &P::heading_tolerance},
      {"distance_regularizer", &P::distance_regularizer},
      {"min_turning_radius", &P::min_turning_radius},
      {"tangent_blending_radius", &P::tangent_blending_radius},
      {"goal_slowdown_distance", &P::goal_slowdown_distance},
      {"pause_duration", &P::pause_duration},
      {"lookahead_distance", &P::lookahead_distance},
  };
  return kFields;
}

const std::map<std::string, double TrackControllerSettings::*>& nodeFields() {
  using S = TrackControllerSettings;
  static const std::map<std::string, double S::*> kFields = {
      {"local_plan_lookahead", &S::local_plan_lookahead},
      {"odom_timeout", &S::odom_timeout},
      {"plan_timeout", &S::plan_timeout},
  };
  return kFields;
}

}  // namespace

void TrackControllerComponent::enableLiveTuning() {
  std::vector<std::string> names;
  for (const auto& [name, field] : coreFields()) names.push_back(name);
  for (const auto& [name, field] : nodeFields()) names.push_back(name);
  node_.parameters().setDynamic(names);
  node_.parameters().setChangeHandler(
      [this](const ros::ParameterChanges& changes) { return applyParameterChanges(changes); });
}

std::string TrackControllerComponent::applyParameterChanges(const ros::ParameterChanges& changes) {
  controller::Parameters next = params_;
  TrackControllerSettings next_settings = settings_;
  for (const auto& [name, value] : changes) {
    const double x = std::get<double>(value);  // the store has checked type and range
    if (const auto core = coreFields().find(name); core != coreFields().end()) {
      next.*(core->second) = x;
    } else {
      next_settings.*(nodeFields().at(name)) = x;
    }
  }
  try {
    next.validate();  // cross-field rules: v_min <= v_nom <= max_speed, ...
    controller_->setParameters(next);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  params_ = next;
  settings_ = next_settings;
  // setParameters took the /waypoints steering law; a followed /local_plan keeps its own.
  if (source_ == Source::kLocalPlan) {
    controller_->setSteering(settings_.local_plan_mode, settings_.local_plan_lookahead);
  }
  return "";
}

}  // namespace orchard_nav::components
