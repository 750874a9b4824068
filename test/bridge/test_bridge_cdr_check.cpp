// cdrProblem() on hand-assembled XCDR1 messages (byte offsets worked out in the comments,
// counted from the end of the 4-byte encapsulation header), valid and broken in each way.
#include <gtest/gtest.h>

#include "orchard_nav/bridge/cdr_check.hpp"

#include <cstring>

namespace orchard_nav::bridge {
namespace {

using Bytes = std::vector<std::uint8_t>;

void putU32(Bytes& b, std::uint32_t v, bool little = true) {
  for (int i = 0; i < 4; ++i)
    b.push_back(static_cast<std::uint8_t>(v >> (8 * (little ? i : 3 - i))));
}
void putF64(Bytes& b, double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, 8);
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
}
void putString(Bytes& b, const std::string& s) {
  putU32(b, static_cast<std::uint32_t>(s.size() + 1));
  b.insert(b.end(), s.begin(), s.end());
  b.push_back(0);
}
void pad(Bytes& b, std::size_t n) {
  while ((b.size() - 4) % n != 0) b.push_back(0);
}

/// PoseArray, frame "odom", one pose (1, 2, 0; identity): body sec @0, nanosec @4, length 5
/// @8, "odom\0" @12..16, padding to 20, count 1 @20, padding to 24, 7 float64 @24..80.
Bytes onePoseArray() {
  Bytes b = {0, 1, 0, 0};
  putU32(b, 0);
  putU32(b, 0);
  putString(b, "odom");
  pad(b, 4);
  putU32(b, 1);
  pad(b, 8);
  for (const double v : {1.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0}) putF64(b, v);
  return b;
}

std::string problem(const std::string& type, const Bytes& b) {
  return cdrProblem(msgs::builtinTypes(), type, b.data(), b.size());
}

TEST(BridgeCdrCheck, WellFormedPoseArrayPasses) {
  const Bytes b = onePoseArray();
  ASSERT_EQ(b.size(), 84u);  // 4 + 80
  EXPECT_EQ(problem("geometry_msgs/msg/PoseArray", b), "");
}

TEST(BridgeCdrCheck, TruncationNamesTheFieldWhereTheMessageEnds) {
  Bytes b = onePoseArray();
  b.pop_back();
  EXPECT_EQ(problem("geometry_msgs/msg/PoseArray", b),
            "poses[0].orientation.w: message ends at byte 83");
}

TEST(BridgeCdrCheck, SequenceCountBeyondTheRemainingBytesIsRefused) {
  Bytes b = onePoseArray();
  b[24] = 0xE8;  // count at body offset 20 = byte 24: 1000 = 0x3E8
  b[25] = 0x03;
  EXPECT_EQ(problem("geometry_msgs/msg/PoseArray", b),
            "poses: 1000 elements in 56 remaining bytes");
}

TEST(BridgeCdrCheck, StringsNeedTheirNulAndANonZeroLength) {
  Bytes b = onePoseArray();
  b[20] = 'x';  // the NUL after "odom" (body 12 + 4 = 16, byte 20)
  EXPECT_EQ(problem("geometry_msgs/msg/PoseArray", b),
            "header.frame_id: string is not NUL-terminated");
  b = onePoseArray();
  b[12] = 0;  // length 5 -> 0
  EXPECT_EQ(problem("geometry_msgs/msg/PoseArray", b),
            "header.frame_id: string length 0 (it counts the terminating NUL)");
}

TEST(BridgeCdrCheck, UpToThreePaddingBytesMayFollowButNotMore) {
  Bytes b = onePoseArray();
  b.insert(b.end(), {0, 0, 0});
  EXPECT_EQ(problem("geometry_msgs/msg/PoseArray", b), "");
  b.push_back(0);
  EXPECT_EQ(problem("geometry_msgs/msg/PoseArray", b),
            "4 bytes left after the message (at byte 84 of 88)");
}

TEST(BridgeCdrCheck, BigEndianCountsAreReadBigEndian) {
  // Float32MultiArray, no dims, data_offset 0, two floats, big endian (00 00 header).
  Bytes b = {0, 0, 0, 0};
  putU32(b, 0, false);  // dim count
  putU32(b, 0, false);  // data_offset
  putU32(b, 2, false);  // data count
  b.insert(b.end(), 8, 0);
  EXPECT_EQ(problem("std_msgs/msg/Float32MultiArray", b), "");
  b[12 + 3] = 0;  // count 2 -> big-endian 0x02000000 if read the wrong way round
  b[12] = 2;
  EXPECT_NE(problem("std_msgs/msg/Float32MultiArray", b), "");
}

TEST(BridgeCdrCheck, Float32MultiArrayWithALabelledDimension) {
  // dim count 1 @0, label length 2 @4, "x\0" @8, padding to 12, size @12, stride @16,
  // data_offset @20, data count 2 @24, floats @28..36.
  Bytes b = {0, 1, 0, 0};
  putU32(b, 1);
  putString(b, "x");
  pad(b, 4);
  putU32(b, 2);
  putU32(b, 2);
  putU32(b, 0);
  putU32(b, 2);
  b.insert(b.end(), 8, 0);
  ASSERT_EQ(b.size(), 40u);
  EXPECT_EQ(problem("std_msgs/msg/Float32MultiArray", b), "");
}

TEST(BridgeCdrCheck, BoundedStringsKeepTheirBound) {
  // rmw_dds_common/NodeEntitiesInfo: string<=256 node_namespace, string<=256 node_name, two
  // Gid sequences.
  Bytes b = {0, 1, 0, 0};
  putString(b, std::string(300, 'n'));
  pad(b, 4);
  putString(b, "node");
  pad(b, 4);
  putU32(b, 0);
  putU32(b, 0);
  EXPECT_EQ(problem("rmw_dds_common/msg/NodeEntitiesInfo", b),
            "node_namespace: string of 300 bytes, bound is 256");
}

TEST(BridgeCdrCheck, HeaderAndTypeAreChecked) {
  EXPECT_EQ(problem("geometry_msgs/msg/PoseArray", {0, 1}),
            "shorter than the 4-byte encapsulation header");
  EXPECT_EQ(problem("geometry_msgs/msg/PoseArray", {0, 3, 0, 0}),
            "encapsulation header is not XCDR1 (expected 00 00 or 00 01)");
  EXPECT_THROW(problem("geometry_msgs/msg/Nope", onePoseArray()), std::out_of_range);
}

}  // namespace
}  // namespace orchard_nav::bridge
