// Live tuning of perception: set_parameters on the rows of perception::parameterSchema() marked
// dynamic (the crop box, the range gate, the voxel size and the obstacle height) changes them
// between two clouds (every service request runs on the executor, like the cloud callback). The
// rest (frames, mounting pose, the ground grid's cell size and rank, the outlier stage, buffer
// sizes) are read-only.
#include "orchard_nav/components/perception_component.hpp"
#include "orchard_nav/perception/parameter_schema.hpp"
#include "orchard_nav/ros/schema_parameters.hpp"

namespace orchard_nav::components {

void PerceptionComponent::enableLiveTuning() {
  node_.parameters().setDynamic(ros::dynamicNames(perception::parameterSchema()));
  node_.parameters().setChangeHandler(
      [this](const ros::ParameterChanges& changes) { return applyParameterChanges(changes); });
}

std::string PerceptionComponent::applyParameterChanges(const ros::ParameterChanges& changes) {
  perception::Parameters next = params_;
  for (const auto& [name, value] : changes) {
    ros::applyChange(perception::parameterSchema(), next, name, value);  // type, range checked
  }
  try {
    next.validate();  // open bounds and cross-field rules, e.g. crop.min_x < crop.max_x
  } catch (const parameters::ParameterValueError& e) {
    return e.what();
  }
  pipeline_.emplace(next);  // used from the next cloud on
  params_ = next;
  return "";
}

}  // namespace orchard_nav::components
