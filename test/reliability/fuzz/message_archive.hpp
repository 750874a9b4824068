// The byte format of the reliability fuzz inputs: ROS messages built field by field from the
// input bytes (MessageReader), and the same walk writing bytes (MessageWriter) for the seed
// writer, so that a seed decodes to exactly the message it was made from. Every byte string is
// some message: a read past the end gives 0.
//
// Primitives (little-endian):
//   double/float: 1 selector byte s; s < 8: a special value (0, 1, -1, NaN, +inf, -inf,
//                 1e300, -0.0); otherwise the raw IEEE bits follow (8 or 4 bytes).
//   integers: 1, 4 bytes; bool: 1 byte (odd = true).
//   string: 1 selector byte s; s < 5: "", "odom", "map", "base_link", "os_sensor"; otherwise
//           s - 5 (at most 250) raw chars follow.
//   count (sequence length): u32 modulo (max + 1), max chosen per sequence below.
// Messages are walked by visit(archive, message) in the field order of the .msg files; the
// sequence bounds (kMax*) keep one run fast, they do not limit what the conversions are asked
// to handle (their own limits are inputs of the fuzz targets).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "orchard_nav/ros/messages.hpp"

namespace orchard_nav::reliability::fuzz {

inline constexpr std::size_t kMaxPoses = 300;
inline constexpr std::size_t kMaxFields = 8;
inline constexpr std::size_t kMaxCloudBytes = 8192;

inline double specialDouble(std::uint8_t s) {
  switch (s) {
    case 0:
      return 0.0;
    case 1:
      return 1.0;
    case 2:
      return -1.0;
    case 3:
      return std::numeric_limits<double>::quiet_NaN();
    case 4:
      return std::numeric_limits<double>::infinity();
    case 5:
      return -std::numeric_limits<double>::infinity();
    case 6:
      return 1e300;
    default:
      return -0.0;
  }
}
inline const char* specialString(std::uint8_t s) {
  static const char* const kStrings[] = {"", "odom", "map", "base_link", "os_sensor"};
  return kStrings[s];
}

class MessageReader {
 public:
  MessageReader(const std::uint8_t* bytes, std::size_t size) : bytes_(bytes), size_(size) {}

  std::uint8_t u8() { return pos_ < size_ ? bytes_[pos_++] : 0; }
  void u8(std::uint8_t& v) { v = u8(); }
  void u32(std::uint32_t& v) {
    v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(u8()) << (8 * i);
  }
  void i32(std::int32_t& v) {
    std::uint32_t u = 0;
    u32(u);
    std::memcpy(&v, &u, sizeof v);
  }
  void boolean(bool& v) { v = (u8() & 1U) != 0; }
  void f64(double& v) {
    const std::uint8_t s = u8();
    if (s < 8) {
      v = specialDouble(s);
      return;
    }
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(u8()) << (8 * i);
    std::memcpy(&v, &bits, sizeof v);
  }
  void f32(float& v) {
    const std::uint8_t s = u8();
    if (s < 8) {
      v = static_cast<float>(specialDouble(s));
      return;
    }
    std::uint32_t bits = 0;
    u32(bits);
    std::memcpy(&v, &bits, sizeof v);
  }
  void str(std::string& v) {
    const std::uint8_t s = u8();
    if (s < 5) {
      v = specialString(s);
      return;
    }
    v.clear();
    for (int i = 0; i < s - 5 && pos_ < size_; ++i) v.push_back(static_cast<char>(u8()));
  }
  /// A sequence length in [0, max]; `current` is ignored (it is the writer's value).
  std::size_t count(std::size_t /*current*/, std::size_t max) {
    std::uint32_t n = 0;
    u32(n);
    return n % (max + 1);
  }
  static constexpr bool kReading = true;

 private:
  const std::uint8_t* bytes_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

class MessageWriter {
 public:
  void u8(const std::uint8_t& v) { out.push_back(v); }
  void u32(const std::uint32_t& v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i32(const std::int32_t& v) {
    std::uint32_t u = 0;
    std::memcpy(&u, &v, sizeof u);
    u32(u);
  }
  void boolean(const bool& v) { out.push_back(v ? 1 : 0); }
  void f64(const double& v) {
    for (std::uint8_t s = 0; s < 8; ++s) {
      const double special = specialDouble(s);
      if (std::memcmp(&special, &v, sizeof v) == 0 || (std::isnan(v) && std::isnan(special))) {
        out.push_back(s);
        return;
      }
    }
    out.push_back(0xFF);
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof v);
    for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
  }
  void f32(const float& v) {
    out.push_back(0xFF);
    std::uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof v);
    u32(bits);
  }
  void str(const std::string& v) {
    for (std::uint8_t s = 0; s < 5; ++s) {
      if (v == specialString(s)) {
        out.push_back(s);
        return;
      }
    }
    const std::size_t n = std::min<std::size_t>(v.size(), 250);
    out.push_back(static_cast<std::uint8_t>(n + 5));
    out.insert(out.end(), v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
  }
  std::size_t count(std::size_t current, std::size_t max) {
    const std::size_t n = std::min(current, max);
    u32(static_cast<std::uint32_t>(n));
    return n;
  }
  static constexpr bool kReading = false;

  std::vector<std::uint8_t> out;
};

// --- The message walks (A is MessageReader or MessageWriter) --------------------------------

/// Resizes `v` to the archive's count (a no-op when writing).
template <class A, class T>
std::size_t sequence(A& a, std::vector<T>& v, std::size_t max) {
  const std::size_t n = a.count(v.size(), max);
  if constexpr (A::kReading) v.resize(n);
  return n;
}

template <class A>
void visit(A& a, builtin_interfaces::msg::Time& m) {
  a.i32(m.sec());
  a.u32(m.nanosec());
}
template <class A>
void visit(A& a, std_msgs::msg::Header& m) {
  visit(a, m.stamp());
  a.str(m.frame_id());
}
template <class A>
void visit(A& a, geometry_msgs::msg::Pose& m) {
  a.f64(m.position().x());
  a.f64(m.position().y());
  a.f64(m.position().z());
  a.f64(m.orientation().x());
  a.f64(m.orientation().y());
  a.f64(m.orientation().z());
  a.f64(m.orientation().w());
}
template <class A>
void visit(A& a, geometry_msgs::msg::Twist& m) {
  a.f64(m.linear().x());
  a.f64(m.linear().y());
  a.f64(m.linear().z());
  a.f64(m.angular().x());
  a.f64(m.angular().y());
  a.f64(m.angular().z());
}
/// Covariances are not walked (no conversion reads them).
template <class A>
void visit(A& a, nav_msgs::msg::Odometry& m) {
  visit(a, m.header());
  a.str(m.child_frame_id());
  visit(a, m.pose().pose());
  visit(a, m.twist().twist());
}
template <class A>
void visit(A& a, nav_msgs::msg::Path& m) {
  visit(a, m.header());
  const std::size_t n = sequence(a, m.poses(), kMaxPoses);
  for (std::size_t i = 0; i < n; ++i) {
    visit(a, m.poses()[i].header());
    visit(a, m.poses()[i].pose());
  }
}
template <class A>
void visit(A& a, geometry_msgs::msg::PoseArray& m) {
  visit(a, m.header());
  const std::size_t n = sequence(a, m.poses(), kMaxPoses);
  for (std::size_t i = 0; i < n; ++i) visit(a, m.poses()[i]);
}
/// The layout is not walked (every conversion ignores it).
template <class A>
void visit(A& a, std_msgs::msg::Float32MultiArray& m) {
  const std::size_t n = sequence(a, m.data(), kMaxPoses);
  for (std::size_t i = 0; i < n; ++i) a.f32(m.data()[i]);
}
template <class A>
void visit(A& a, sensor_msgs::msg::PointCloud2& m) {
  visit(a, m.header());
  a.u32(m.height());
  a.u32(m.width());
  const std::size_t n = sequence(a, m.fields(), kMaxFields);
  for (std::size_t i = 0; i < n; ++i) {
    auto& f = m.fields()[i];
    a.str(f.name());
    a.u32(f.offset());
    a.u8(f.datatype());
    a.u32(f.count());
  }
  a.boolean(m.is_bigendian());
  a.u32(m.point_step());
  a.u32(m.row_step());
  const std::size_t bytes = sequence(a, m.data(), kMaxCloudBytes);
  for (std::size_t i = 0; i < bytes; ++i) a.u8(m.data()[i]);
  a.boolean(m.is_dense());
}

/// A message decoded from (the rest of) a reader.
template <class M>
M read(MessageReader& in) {
  M m;
  visit(in, m);
  return m;
}

/// Aborts with `what` on stderr when `condition` fails: a broken contract is a finding.
void check(bool condition, const char* what);

}  // namespace orchard_nav::reliability::fuzz
