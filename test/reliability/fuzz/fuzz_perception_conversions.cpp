// libFuzzer target: the perception node's wire -> core conversions
// (src/components/perception_conversions.hpp, message_conversions.hpp) on messages built from
// the input (message_archive.hpp): /odom -> StampedPose, and /ouster/points the way
// PerceptionComponent::onCloud takes it (stamp check, toPointCloudData - the node itself takes
// toPointCloudHeader and reads the message's bytes in place, the same layout and bytes - then the
// layout check and decoding of perception::decodeXyz that ObstaclePipeline::process starts with).
// Checks, besides ASan + UBSan: only std::invalid_argument leaves a conversion; the pose is finite
// with a unit quaternion; the copied cloud is byte for byte the message; decoded points are
// finite and account for width x height.
#include <cmath>
#include <stdexcept>

#include "message_archive.hpp"
#include "message_conversions.hpp"
#include "orchard_nav/perception/cloud_decoder.hpp"
#include "perception_conversions.hpp"

namespace {

using namespace orchard_nav;
using namespace orchard_nav::reliability::fuzz;
namespace conv = orchard_nav::components::perception_conversions;
namespace msg_conv = orchard_nav::components::msg_conv;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  MessageReader in(bytes, size);
  const std::size_t max_points = 1 + in.count(0, 1U << 20);
  const auto odom = read<nav_msgs::msg::Odometry>(in);
  const auto cloud = read<sensor_msgs::msg::PointCloud2>(in);

  try {
    const perception::StampedPose pose = conv::stampedPoseFromOdometry(odom);
    check(pose.position.allFinite() && pose.orientation.coeffs().allFinite(), "non-finite pose");
    check(std::abs(pose.orientation.norm() - 1.0) < 1e-9, "quaternion not normalised");
    check(pose.stamp_ns >= 0 || odom.header().stamp().sec() < 0, "stamp sign");
  } catch (const std::invalid_argument&) {
  }
  try {
    msg_conv::toNanoseconds(cloud.header().stamp());
  } catch (const std::invalid_argument&) {
    return 0;  // the node rejects the cloud as bad_stamp here
  }
  const PointCloudData data = msg_conv::toPointCloudData(cloud);
  check(data.width == cloud.width() && data.height == cloud.height() &&
            data.point_step == cloud.point_step() && data.row_step == cloud.row_step() &&
            data.data == cloud.data() && data.fields.size() == cloud.fields().size(),
        "toPointCloudData changed the cloud");
  perception::DecodeLimits limits;
  limits.max_points = max_points;
  const perception::DecodeResult result = perception::decodeXyz(data, limits);
  if (result.ok()) {
    const std::uint64_t total = static_cast<std::uint64_t>(data.width) * data.height;
    check(result.points.size() + result.non_finite == total, "points + non_finite != w*h");
    for (const auto& p : result.points) {
      check(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), "non-finite point");
    }
  } else {
    check(result.points.empty() && !result.message.empty(), "error with points or no message");
  }
  return 0;
}
