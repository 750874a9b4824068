// The perception node's parameter tables. To add a parameter: a member with its default and doc
// comment in perception/parameters.hpp, one row here; the node declares it, describe_parameters
// serves it, and docs/parameters.md gets its row from `orchard_nav_parameter_tables --update`.
// Cross-field rules (min < max of each box, predecimation_size <= voxel_size, the voxel count)
// are in Parameters::validate().
#include "orchard_nav/perception/parameter_schema.hpp"

namespace orchard_nav::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

const parameters::Schema<Parameters>& parameterSchema() {
  using namespace orchard_nav::parameters;
  using P = Parameters;
  using M = MountingPose;
  using B = AxisBox;
  using G = GroundParameters;
  constexpr auto kRo = Mutability::kReadOnly;
  constexpr auto kDyn = Mutability::kDynamic;
  constexpr const char* kCrop = "region of interest in base_link, also the ground grid's extent";
  constexpr const char* kSelf =
      "returns inside this base_link box (the robot) are dropped; all 0 "
      "= off";
  static const Schema<P> kSchema{
      "perception",
      {
          field<&P::sensor_frame>(
              "sensor_frame", "", finite(), kRo,
              "frame_id the mounting pose belongs to; clouds in another frame are rejected, '' = "
              "any"),
          field<&P::mounting, &M::x>("mounting.x", "m", finite(), kRo, "sensor x in base_link"),
          field<&P::mounting, &M::y>("mounting.y", "m", finite(), kRo, "sensor y in base_link"),
          field<&P::mounting, &M::z>("mounting.z", "m", finite(), kRo, "sensor z in base_link"),
          field<&P::mounting, &M::roll>("mounting.roll", "rad", closed(-kPi, kPi), kRo,
                                        "sensor roll in base_link"),
          field<&P::mounting, &M::pitch>("mounting.pitch", "rad", closed(-kPi / 2, kPi / 2), kRo,
                                         "sensor pitch in base_link, + = nose down"),
          field<&P::mounting, &M::yaw>("mounting.yaw", "rad", closed(-kPi, kPi), kRo,
                                       "sensor yaw in base_link"),
          field<&P::crop, &B::min_x>("crop.min_x", "m", finite(), kDyn, kCrop),
          field<&P::crop, &B::max_x>("crop.max_x", "m", finite(), kDyn, kCrop),
          field<&P::crop, &B::min_y>("crop.min_y", "m", finite(), kDyn, kCrop),
          field<&P::crop, &B::max_y>("crop.max_y", "m", finite(), kDyn, kCrop),
          field<&P::crop, &B::min_z>("crop.min_z", "m", finite(), kDyn, kCrop),
          field<&P::crop, &B::max_z>("crop.max_z", "m", finite(), kDyn, kCrop),
          field<&P::min_range>("min_range", "m", closed(0, 10), kDyn,
                               "returns closer than this to the sensor are dropped"),
          field<&P::self_filter, &B::min_x>("self_filter.min_x", "m", finite(), kRo, kSelf),
          field<&P::self_filter, &B::max_x>("self_filter.max_x", "m", finite(), kRo, kSelf),
          field<&P::self_filter, &B::min_y>("self_filter.min_y", "m", finite(), kRo, kSelf),
          field<&P::self_filter, &B::max_y>("self_filter.max_y", "m", finite(), kRo, kSelf),
          field<&P::self_filter, &B::min_z>("self_filter.min_z", "m", finite(), kRo, kSelf),
          field<&P::self_filter, &B::max_z>("self_filter.max_z", "m", finite(), kRo, kSelf),
          field<&P::ground, &G::cell_size>("ground.cell_size", "m", closed(0.05, 5), kRo,
                                           "ground grid cell edge"),
          field<&P::ground, &G::max_slope>("ground.max_slope", "rad", openClosed(0, 1.2), kRo,
                                           "steepest ground slope followed"),
          field<&P::ground, &G::obstacle_height>(
              "ground.obstacle_height", "m", openClosed(0, 2), kDyn,
              "points higher than this above the ground estimate are obstacles"),
          field<&P::ground, &G::rank>("ground.rank", "", closed(1, 64), kRo,
                                      "k: the k-th lowest point of a cell is its ground"),
          field<&P::predecimation_size>(
              "predecimation_size", "m", zeroOr(closed(0.01, 2)), kRo,
              "scan-line thinning spacing before ground removal, 0 = off, <= voxel_size"),
          field<&P::voxel_size>("voxel_size", "m", closed(0.02, 2), kDyn, "voxel grid edge"),
          field<&P::outlier_radius>("outlier_radius", "m", openClosed(0, 5), kRo,
                                    "radius of the isolated-return test"),
          field<&P::outlier_min_neighbors>(
              "outlier_min_neighbors", "", closed(0, 100), kRo,
              "a voxel needs this many others within outlier_radius, 0 = stage off"),
          field<&P::decode, &DecodeLimits::max_points>(
              "max_input_points", "", closed(1, 2147483648.0), kRo,
              "clouds with more points (width x height) are rejected"),
          field<&P::max_output_points>("max_output_points", "", closed(1, 1e7), kRo,
                                       "cap on published points, uniformly subsampled above it"),
          field<&P::pose_tolerance_s>(
              "pose_tolerance_s", "s", closed(0, 10), kRo,
              "a cloud with no odometry pose this close to its stamp is dropped"),
      }};
  return kSchema;
}

const parameters::Schema<PoseBuffer::Parameters>& poseBufferSchema() {
  using namespace orchard_nav::parameters;
  using P = PoseBuffer::Parameters;
  static const Schema<P> kSchema{
      "perception",
      {
          field<&P::history_s>("pose_buffer.history_s", "s", openClosed(0, 3600),
                               Mutability::kReadOnly,
                               "odometry history kept behind the newest pose"),
          field<&P::max_poses>("pose_buffer.max_poses", "", closed(2, 1e6), Mutability::kReadOnly,
                               "cap on buffered odometry poses"),
      }};
  return kSchema;
}

}  // namespace orchard_nav::perception
