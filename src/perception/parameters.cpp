#include "orchard_nav/perception/parameters.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace orchard_nav::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

void requireRange(double value, double lo, double hi, const char* field, const char* unit) {
  if (!(std::isfinite(value) && value >= lo && value <= hi)) {
    std::ostringstream text;
    text << "perception." << field << " must be in [" << lo << ", " << hi << "] " << unit
         << ", got " << value;
    throw std::invalid_argument(text.str());
  }
}

void requireFinite(double value, const char* field) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("perception.") + field + " must be finite");
  }
}

void requireBox(const AxisBox& box, const std::string& name) {
  const double bounds[6] = {box.min_x, box.max_x, box.min_y, box.max_y, box.min_z, box.max_z};
  for (double b : bounds) {
    if (!std::isfinite(b)) {
      throw std::invalid_argument("perception." + name + " bounds must be finite");
    }
  }
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (!(bounds[2 * i] < bounds[2 * i + 1])) {
      throw std::invalid_argument("perception." + name + ".min_" + axes[i] + " must be < max_" +
                                  axes[i]);
    }
  }
}

bool allZero(const AxisBox& b) {
  return b.min_x == 0.0 && b.max_x == 0.0 && b.min_y == 0.0 && b.max_y == 0.0 && b.min_z == 0.0 &&
         b.max_z == 0.0;
}

}  // namespace

void Parameters::validate() const {
  requireFinite(mounting.x, "mounting.x");
  requireFinite(mounting.y, "mounting.y");
  requireFinite(mounting.z, "mounting.z");
  requireRange(mounting.roll, -kPi, kPi, "mounting.roll", "rad");
  requireRange(mounting.pitch, -kPi / 2.0, kPi / 2.0, "mounting.pitch", "rad");
  requireRange(mounting.yaw, -kPi, kPi, "mounting.yaw", "rad");
  requireBox(crop, "crop");
  requireRange(min_range, 0.0, 10.0, "min_range", "m");
  if (!allZero(self_filter)) {
    requireBox(self_filter, "self_filter");
  }
  requireRange(ground.cell_size, 0.05, 5.0, "ground.cell_size", "m");
  if (!(std::isfinite(ground.max_slope) && ground.max_slope > 0.0 && ground.max_slope <= 1.2)) {
    throw std::invalid_argument("perception.ground.max_slope must be in (0, 1.2] rad");
  }
  if (!(std::isfinite(ground.obstacle_height) && ground.obstacle_height > 0.0 &&
        ground.obstacle_height <= 2.0)) {
    throw std::invalid_argument("perception.ground.obstacle_height must be in (0, 2] m");
  }
  if (ground.rank < 1 || ground.rank > 64) {
    throw std::invalid_argument("perception.ground.rank must be in [1, 64]");
  }
  requireRange(voxel_size, 0.02, 2.0, "voxel_size", "m");
  if (predecimation_size != 0.0) {
    requireRange(predecimation_size, 0.01, voxel_size, "predecimation_size", "m (or 0 = off)");
  }
  // pcl::VoxelGrid indexes voxels with 32-bit ints and silently passes the cloud through
  // unfiltered when the box holds more voxels than that; refuse such a combination here.
  const double voxels = std::ceil((crop.max_x - crop.min_x) / voxel_size + 1.0) *
                        std::ceil((crop.max_y - crop.min_y) / voxel_size + 1.0) *
                        std::ceil((crop.max_z - crop.min_z) / voxel_size + 1.0);
  if (voxels > 2.0e9) {
    throw std::invalid_argument(
        "perception.voxel_size is too small for the crop box (more than 2e9 voxels)");
  }
  if (!(std::isfinite(outlier_radius) && outlier_radius > 0.0 && outlier_radius <= 5.0)) {
    throw std::invalid_argument("perception.outlier_radius must be in (0, 5] m");
  }
  if (outlier_min_neighbors < 0 || outlier_min_neighbors > 100) {
    throw std::invalid_argument("perception.outlier_min_neighbors must be in [0, 100]");
  }
  if (decode.max_points < 1 || decode.max_points > (std::uint64_t{1} << 31)) {
    throw std::invalid_argument("perception.max_input_points must be in [1, 2^31]");
  }
  if (max_output_points < 1 || max_output_points > 10'000'000) {
    throw std::invalid_argument("perception.max_output_points must be in [1, 1e7]");
  }
  requireRange(pose_tolerance_s, 0.0, 10.0, "pose_tolerance_s", "s");
}

}  // namespace orchard_nav::perception
