// Live tuning of perception: set_parameters on the parameters below changes them between two
// clouds (every service request runs on the executor, like the cloud callback).
#include <map>

#include "orchard_nav/components/perception_component.hpp"

namespace orchard_nav::components {
namespace {

// The parameters that may change while the node runs: the crop box, the range gate, the voxel
// size and the obstacle height. The rest (frames, mounting pose, the ground grid's cell size and
// rank, the outlier stage, buffer sizes) are read-only.
const std::map<std::string, double perception::Parameters::*>& realFields() {
  using P = perception::Parameters;
  static const std::map<std::string, double P::*> kFields = {
      {"min_range", &P::min_range},
      {"voxel_size", &P::voxel_size},
  };
  return kFields;
}

const std::map<std::string, double perception::AxisBox::*>& cropFields() {
  using B = perception::AxisBox;
  static const std::map<std::string, double B::*> kFields = {
      {"crop.min_x", &B::min_x}, {"crop.max_x", &B::max_x}, {"crop.min_y", &B::min_y},
      {"crop.max_y", &B::max_y}, {"crop.min_z", &B::min_z}, {"crop.max_z", &B::max_z},
  };
  return kFields;
}

constexpr const char* kObstacleHeight = "ground.obstacle_height";

}  // namespace

void PerceptionComponent::enableLiveTuning() {
  std::vector<std::string> names = {kObstacleHeight};
  for (const auto& [name, field] : realFields()) names.push_back(name);
  for (const auto& [name, field] : cropFields()) names.push_back(name);
  node_.parameters().setDynamic(names);
  node_.parameters().setChangeHandler(
      [this](const ros::ParameterChanges& changes) { return applyParameterChanges(changes); });
}

std::string PerceptionComponent::applyParameterChanges(const ros::ParameterChanges& changes) {
  perception::Parameters next = params_;
  for (const auto& [name, value] : changes) {
    const double x = std::get<double>(value);  // type and range checked by the store
    if (name == kObstacleHeight) {
      next.ground.obstacle_height = x;
    } else if (const auto crop = cropFields().find(name); crop != cropFields().end()) {
      next.crop.*(crop->second) = x;
    } else {
      next.*(realFields().at(name)) = x;
    }
  }
  try {
    next.validate();  // e.g. crop.min_x < crop.max_x
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  pipeline_.emplace(next);  // used from the next cloud on
  params_ = next;
  return "";
}

}  // namespace orchard_nav::components
