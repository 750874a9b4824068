// Writes the hand-made seeds of the reliability fuzz targets: DIR/<target>/seed_<name> for
// every target (the corpora in test/reliability/corpus/ started from these, then were grown by
// scripts/fuzz.sh and merged). Each seed is a valid message set or one fault the nodes must
// reject: NaN and Inf, a non-unit quaternion, empty and over-long sequences, lying cloud sizes,
// unknown datatypes, mismatched lengths, negative speeds, bad stamps and frames.
// Usage: reliability_write_seed_corpus DIR
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <string>

#include "message_archive.hpp"

namespace {

using namespace orchard_nav;
using orchard_nav::reliability::fuzz::MessageWriter;
using orchard_nav::reliability::fuzz::visit;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

/// The messages one seed is made of; each target writes the ones it reads, in its order.
struct Messages {
  std::uint32_t max = 50;               // the conversions' size limit (count)
  std::uint32_t max_points = 100000;    // cloud point limit (count)
  builtin_interfaces::msg::Time stamp;  // fuzz_message_conversions only
  double seconds = 12.5;
  std::string frame = "odom";
  nav_msgs::msg::Odometry odom;
  nav_msgs::msg::Path path;
  geometry_msgs::msg::PoseArray poses;
  std_msgs::msg::Float32MultiArray speeds;
  sensor_msgs::msg::PointCloud2 cloud;
  geometry_msgs::msg::Twist twist;
};

geometry_msgs::msg::Pose pose(double x, double y) {
  geometry_msgs::msg::Pose p;
  p.position().x(x);
  p.position().y(y);
  p.orientation().w(1.0);
  return p;
}

/// A 4 x 3 cloud: x, y, z float32 at 0, 4, 8 and intensity at 12, point_step 16.
sensor_msgs::msg::PointCloud2 cloud(const std::string& frame) {
  sensor_msgs::msg::PointCloud2 c;
  c.header().frame_id(frame);
  c.header().stamp().sec(100);
  c.height(3);
  c.width(4);
  const char* names[] = {"x", "y", "z", "intensity"};
  for (std::uint32_t i = 0; i < 4; ++i) {
    sensor_msgs::msg::PointField f;
    f.name(names[i]);
    f.offset(4 * i);
    f.datatype(7);
    f.count(1);
    c.fields().push_back(f);
  }
  c.point_step(16);
  c.row_step(64);
  for (int p = 0; p < 12; ++p) {
    const float v[4] = {1.0F + 0.5F * static_cast<float>(p), 0.25F * static_cast<float>(p), 0.5F,
                        10.0F};
    const auto* b = reinterpret_cast<const std::uint8_t*>(v);
    c.data().insert(c.data().end(), b, b + sizeof v);
  }
  c.is_dense(true);
  return c;
}

Messages valid() {
  Messages m;
  m.stamp.sec(100);
  m.stamp.nanosec(5);
  m.odom.header().frame_id("odom");
  m.odom.header().stamp().sec(100);
  m.odom.child_frame_id("base_link");
  m.odom.pose().pose(pose(1.0, 2.0));
  m.odom.twist().twist().linear().x(0.5);
  m.path.header().frame_id("odom");
  for (int i = 0; i < 6; ++i) {
    geometry_msgs::msg::PoseStamped s;
    s.header().frame_id("odom");
    s.header().stamp().sec(100 + i);
    s.pose(pose(0.5 * i, 0.0));
    m.path.poses().push_back(s);
    m.poses.poses().push_back(pose(1.0 + i, 0.1 * i));
    m.speeds.data().push_back(i == 5 ? 0.0F : 0.5F);
  }
  m.poses.header().frame_id("odom");
  m.cloud = cloud("odom");
  m.twist.linear().x(0.4);
  m.twist.angular().z(0.2);
  return m;
}

using Writer = std::function<void(MessageWriter&, Messages&)>;

void writeSeed(const std::filesystem::path& dir, const std::string& name, const Writer& write,
               Messages m) {
  MessageWriter w;
  write(w, m);
  std::ofstream out(dir / ("seed_" + name), std::ios::binary);
  out.write(reinterpret_cast<const char*>(w.out.data()),
            static_cast<std::streamsize>(w.out.size()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::filesystem::path root = argv[1];
  // The order in which each target reads its input (see its LLVMFuzzerTestOneInput).
  const std::map<std::string, Writer> targets = {
      {"track_controller_conversions",
       [](MessageWriter& w, Messages& m) {
         w.count(m.max - 1, orchard_nav::reliability::fuzz::kMaxPoses);
         visit(w, m.odom);
         visit(w, m.poses);
         visit(w, m.speeds);
         visit(w, m.path);
       }},
      {"planner_conversions",
       [](MessageWriter& w, Messages& m) {
         w.count(m.max - 1, orchard_nav::reliability::fuzz::kMaxPoses);
         w.count(m.max_points - 1, 1U << 20);
         visit(w, m.odom);
         visit(w, m.path);
         visit(w, m.poses);
         visit(w, m.speeds);
         visit(w, m.cloud);
       }},
      {"perception_conversions",
       [](MessageWriter& w, Messages& m) {
         w.count(m.max_points - 1, 1U << 20);
         visit(w, m.odom);
         m.cloud.header().frame_id(m.cloud.header().frame_id() == "odom"
                                       ? std::string("os_sensor")
                                       : m.cloud.header().frame_id());
         visit(w, m.cloud);
       }},
      {"message_conversions",
       [](MessageWriter& w, Messages& m) {
         visit(w, m.stamp);
         w.f64(m.seconds);
         w.str(m.frame);
         visit(w, m.odom);
         visit(w, m.speeds);
         visit(w, m.twist);
         w.count(m.max, orchard_nav::reliability::fuzz::kMaxPoses);
       }},
  };

  // Each fault applied to the valid set; every target writes every seed (the fields it does not
  // read stay valid there).
  std::vector<std::pair<std::string, std::function<void(Messages&)>>> faults = {
      {"valid", [](Messages&) {}},
      {"odom_nan", [](Messages& m) { m.odom.pose().pose().position().x(kNaN); }},
      {"odom_inf_yaw", [](Messages& m) { m.odom.pose().pose().orientation().z(kInf); }},
      {"odom_non_unit_q", [](Messages& m) { m.odom.pose().pose().orientation().w(0.5); }},
      {"odom_zero_q", [](Messages& m) { m.odom.pose().pose().orientation().w(0.0); }},
      {"odom_map_frame", [](Messages& m) { m.odom.header().frame_id("map"); }},
      {"odom_bad_nanosec", [](Messages& m) { m.odom.header().stamp().nanosec(2000000000U); }},
      {"odom_nan_speed", [](Messages& m) { m.odom.twist().twist().linear().x(kNaN); }},
      {"path_empty", [](Messages& m) { m.path.poses().clear(); }},
      {"path_nan", [](Messages& m) { m.path.poses()[2].pose().position().y(kNaN); }},
      {"path_too_long", [](Messages& m) { m.max = 3; }},
      {"path_stamps_backwards", [](Messages& m) { m.path.poses()[3].header().stamp().sec(90); }},
      {"path_duplicate_poses",
       [](Messages& m) { m.path.poses()[2].pose(m.path.poses()[1].pose()); }},
      {"waypoints_length_mismatch", [](Messages& m) { m.speeds.data().pop_back(); }},
      {"waypoints_negative_speed", [](Messages& m) { m.speeds.data()[1] = -0.4F; }},
      {"waypoints_nan_speed",
       [](Messages& m) { m.speeds.data()[2] = std::numeric_limits<float>::quiet_NaN(); }},
      {"waypoints_empty",
       [](Messages& m) {
         m.poses.poses().clear();
         m.speeds.data().clear();
       }},
      {"cloud_row_step_lies", [](Messages& m) { m.cloud.row_step(80); }},
      {"cloud_data_short", [](Messages& m) { m.cloud.data().resize(100); }},
      {"cloud_unknown_datatype", [](Messages& m) { m.cloud.fields()[1].datatype(42); }},
      {"cloud_offset_past_step", [](Messages& m) { m.cloud.fields()[2].offset(14); }},
      {"cloud_too_many_points",
       [](Messages& m) {
         m.cloud.width(65536);
         m.cloud.height(65536);
         m.cloud.row_step(16U * 65536U);
       }},
      {"cloud_width_overflow",
       [](Messages& m) {
         m.cloud.width(0x10000001U);
         m.cloud.row_step(16U);  // 16 * width wraps in 32 bits
       }},
      {"cloud_nan_inf",
       [](Messages& m) {
         for (std::size_t i = 0; i + 4 <= m.cloud.data().size(); i += 4) {
           const float v = i % 8 == 0 ? std::numeric_limits<float>::quiet_NaN()
                                      : std::numeric_limits<float>::infinity();
           std::memcpy(&m.cloud.data()[i], &v, sizeof v);
         }
       }},
      {"cloud_big_endian", [](Messages& m) { m.cloud.is_bigendian(true); }},
      {"cloud_missing_z",
       [](Messages& m) { m.cloud.fields().erase(m.cloud.fields().begin() + 2); }},
      {"cloud_wrong_frame", [](Messages& m) { m.cloud.header().frame_id("map"); }},
      {"twist_nan", [](Messages& m) { m.twist.angular().y(kNaN); }},
      {"twist_inf", [](Messages& m) { m.twist.linear().x(kInf); }},
      {"time_negative", [](Messages& m) { m.seconds = -1.0; }},
      {"time_huge", [](Messages& m) { m.seconds = 1e300; }},
      {"stamp_bad_nanosec", [](Messages& m) { m.stamp.nanosec(1000000000U); }},
      {"frame_map", [](Messages& m) { m.frame = "map"; }},
  };
  for (const auto& [target, write] : targets) {
    const auto dir = root / target;
    std::filesystem::create_directories(dir);
    for (const auto& [name, fault] : faults) {
      Messages m = valid();
      fault(m);
      writeSeed(dir, name, write, m);
    }
  }

  // The parameter loader: a file, a 0 byte, then 0-separated arguments.
  const auto dir = root / "parameter_file";
  std::filesystem::create_directories(dir);
  const std::vector<std::pair<std::string, std::string>> files = {
      {"valid",
       "planner:\n  ros__parameters:\n    rate_hz: 5.0\n    max_retries: 3\n    hot_start: false\n"
       "    mode: b\n    frame: map\n    initial_pose: [1.0, 2.0, 0.5]\n    ids: [1, 2]\n"
       "    names: [a, b]\n"},
      {"wildcard", "/**:\n  ros__parameters:\n    rate_hz: 1.0\n"},
      {"unknown_key", "planner:\n  ros__parameters:\n    no_such_key: 1\n"},
      {"wrong_type", "planner:\n  ros__parameters:\n    rate_hz: \"fast\"\n"},
      {"out_of_range", "planner:\n  ros__parameters:\n    rate_hz: 1000.0\n"},
      {"bad_choice", "planner:\n  ros__parameters:\n    mode: c\n"},
      {"nested", "planner:\n  ros__parameters:\n    initial:\n      pose: [1, 2]\n"},
      {"empty_array", "planner:\n  ros__parameters:\n    initial_pose: []\n"},
      {"mixed_array", "planner:\n  ros__parameters:\n    initial_pose: [1, a, true]\n"},
      {"not_a_map", "- 1\n- 2\n"},
      {"scalar_node", "planner: 5\n"},  // was a yaml-cpp exception instead of ParameterError
      {"sequence_key", "[planner]:\n  ros__parameters: {}\n"},
      {"sequence_parameter_key", "planner:\n  ros__parameters:\n    mounting:\n      [x]: 1\n"},
      {"no_ros_parameters", "planner:\n  rate_hz: 1.0\n"},
      {"bad_yaml", "planner:\n  ros__parameters: {rate_hz: [1, \n"},
      {"nan", "planner:\n  ros__parameters:\n    rate_hz: .nan\n"},
      {"with_args", std::string("planner:\n  ros__parameters:\n    rate_hz: 5.0\n") + '\0' +
                        "--ros-args" + '\0' + "-p" + '\0' + "max_retries:=4" + '\0' + "-r" + '\0' +
                        "__node:=planner"},
      {"bad_args", std::string("") + '\0' + "--ros-args" + '\0' + "-p" + '\0' + "rate_hz"},
      {"override_range",
       std::string("") + '\0' + "--ros-args" + '\0' + "-p" + '\0' + "rate_hz:=-3.0"},
  };
  for (const auto& [name, text] : files) {
    std::ofstream(dir / ("seed_" + name), std::ios::binary) << text;
  }
  std::printf("seeds written to %s\n", root.c_str());
  return 0;
}
