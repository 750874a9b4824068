#include "orchard_nav/perception/parameters.hpp"

#include <cmath>
#include <string>

#include "orchard_nav/perception/parameter_schema.hpp"

namespace orchard_nav::perception {
namespace {

/// min < max on every axis of `box` named `name` (e.g. "crop": "crop.min_x" ...).
void requireOrdered(const parameters::Schema<Parameters>& schema, const AxisBox& box,
                    const std::string& name) {
  schema.require(box.min_x < box.max_x, name + ".min_x",
                 "< " + name + ".max_x = " + parameters::format(box.max_x), box.min_x);
  schema.require(box.min_y < box.max_y, name + ".min_y",
                 "< " + name + ".max_y = " + parameters::format(box.max_y), box.min_y);
  schema.require(box.min_z < box.max_z, name + ".min_z",
                 "< " + name + ".max_z = " + parameters::format(box.max_z), box.min_z);
}

bool allZero(const AxisBox& b) {
  return b.min_x == 0.0 && b.max_x == 0.0 && b.min_y == 0.0 && b.max_y == 0.0 && b.min_z == 0.0 &&
         b.max_z == 0.0;
}

}  // namespace

void Parameters::validate() const {
  const auto& schema = parameterSchema();
  schema.validate(*this);  // every row: type and range
  requireOrdered(schema, crop, "crop");
  if (!allZero(self_filter)) requireOrdered(schema, self_filter, "self_filter");
  schema.require(predecimation_size <= voxel_size, "predecimation_size",
                 "0 or <= voxel_size = " + parameters::format(voxel_size), predecimation_size);
  // pcl::VoxelGrid indexes voxels with 32-bit ints and silently passes the cloud through
  // unfiltered when the box holds more voxels than that; refuse such a combination here.
  const double voxels = std::ceil((crop.max_x - crop.min_x) / voxel_size + 1.0) *
                        std::ceil((crop.max_y - crop.min_y) / voxel_size + 1.0) *
                        std::ceil((crop.max_z - crop.min_z) / voxel_size + 1.0);
  schema.require(voxels <= 2.0e9, "voxel_size",
                 "large enough for at most 2e9 voxels in the crop box", voxel_size);
}

}  // namespace orchard_nav::perception
