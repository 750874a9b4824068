// PerceptionComponent::declareParameters: the rows of perception::parameterSchema() and
// poseBufferSchema(), then the node's own (perceptionSettingsSchema()). params/perception.yaml
// lists them all.
#include <string>

#include "orchard_nav/components/perception_component.hpp"
#include "orchard_nav/perception/parameter_schema.hpp"
#include "orchard_nav/ros/schema_parameters.hpp"

namespace orchard_nav::components {

const parameters::Schema<PerceptionNodeSettings>& perceptionSettingsSchema() {
  using namespace orchard_nav::parameters;
  using S = PerceptionNodeSettings;
  static const Schema<S> kSchema{
      "perception",
      {
          field<&S::status_period>(
              "status_period", "s", openClosed(0, 3600), Mutability::kReadOnly,
              "period of the status line (counts, p50 time) on the node clock"),
          field<&S::mounting_from_tf_static>(
              "mounting_from_tf_static", "", finite(), Mutability::kReadOnly,
              "take base_link -> sensor_frame from /tf_static instead of mounting.*"),
      }};
  return kSchema;
}

void PerceptionComponent::declareParameters() {
  auto& p = node_.parameters();
  ros::declareSchema(p, perception::parameterSchema(), params_);
  ros::declareSchema(p, perception::poseBufferSchema(), pose_buffer_params_);
  ros::declareSchema(p, perceptionSettingsSchema(), settings_);
  const std::string node = node_.fullyQualifiedName();
  if (settings_.mounting_from_tf_static && params_.sensor_frame.empty()) {
    throw ros::ParameterError(node +
                              ": parameter 'mounting_from_tf_static' needs a sensor_frame (the "
                              "child frame to look up on /tf_static)");
  }
  try {
    params_.validate();  // open bounds and cross-field rules of the schemas
    pose_buffer_params_.validate();
    perceptionSettingsSchema().validate(settings_);
  } catch (const parameters::ParameterValueError& e) {
    throw ros::ParameterError(node + ": " + e.what());
  }
}

}  // namespace orchard_nav::components
