#include <gtest/gtest.h>

#include "orchard_nav/msgs/type_registry.hpp"

namespace orchard_nav::msgs {
namespace {

// Test vectors: the first two from docs/design.md; the rmw_dds_common ones are the hashes that
// rosidl_generator_c emits for Jazzy's rmw_dds_common (its *__description.c files).
TEST(TypeHash, MatchesRos2JazzyVectors) {
  const TypeRegistry& types = builtinTypes();
  EXPECT_EQ(types.typeHash("geometry_msgs/msg/Twist"),
            "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a");
  EXPECT_EQ(types.typeHash("std_msgs/msg/Header"),
            "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01");
  EXPECT_EQ(types.typeHash("rmw_dds_common/msg/Gid"),
            "RIHS01_ab6f21cfbb0a6dbb837161e1110c2051a2850ed9f9c53944d7115d9bcebedf71");
  EXPECT_EQ(types.typeHash("rmw_dds_common/msg/NodeEntitiesInfo"),
            "RIHS01_8ffef65ee2d088c63b1e8fcd31e800ba9fc8dbe0ee15ca60d1676de5218087a7");
  EXPECT_EQ(types.typeHash("rmw_dds_common/msg/ParticipantEntitiesInfo"),
            "RIHS01_91a0593bacdcc50ea9bdcf849a938b128412cc1ea821245c663bcd26f83c295e");
}

TEST(TypeHash, JsonHasPythonSeparatorsAndNoDefaults) {
  // Quaternion's defaults (w = 1) must not appear; Python's json.dumps(separators=(', ', ': ')).
  const std::string json = builtinTypes().hashInputJson("geometry_msgs/msg/Quaternion");
  EXPECT_EQ(json,
            "{\"type_description\": {\"type_name\": \"geometry_msgs/msg/Quaternion\", \"fields\": "
            "[{\"name\": \"x\", \"type\": {\"type_id\": 11, \"capacity\": 0, \"string_capacity\": "
            "0, \"nested_type_name\": \"\"}}, {\"name\": \"y\", \"type\": {\"type_id\": 11, "
            "\"capacity\": 0, \"string_capacity\": 0, \"nested_type_name\": \"\"}}, {\"name\": "
            "\"z\", \"type\": {\"type_id\": 11, \"capacity\": 0, \"string_capacity\": 0, "
            "\"nested_type_name\": \"\"}}, {\"name\": \"w\", \"type\": {\"type_id\": 11, "
            "\"capacity\": 0, \"string_capacity\": 0, \"nested_type_name\": \"\"}}]}, "
            "\"referenced_type_descriptions\": []}");
}

TEST(TypeRegistry, ReferencedTypesAreTransitiveAndSorted) {
  const auto refs = builtinTypes().referencedTypes("nav_msgs/msg/Odometry");
  const std::vector<std::string> expected = {"builtin_interfaces/msg/Time",
                                             "geometry_msgs/msg/Point",
                                             "geometry_msgs/msg/Pose",
                                             "geometry_msgs/msg/PoseWithCovariance",
                                             "geometry_msgs/msg/Quaternion",
                                             "geometry_msgs/msg/Twist",
                                             "geometry_msgs/msg/TwistWithCovariance",
                                             "geometry_msgs/msg/Vector3",
                                             "std_msgs/msg/Header"};
  EXPECT_EQ(refs, expected);
}

TEST(TypeRegistry, ServiceDescriptionIncludesEventAndPlaceholder) {
  const TypeRegistry& types = builtinTypes();
  const MsgSpec& request = types.message("std_srvs/srv/Trigger_Request");
  ASSERT_EQ(request.fields.size(), 1u);
  EXPECT_EQ(request.fields[0].name, "structure_needs_at_least_one_member");
  const auto refs = types.referencedTypes("std_srvs/srv/Trigger");
  const std::vector<std::string> expected = {
      "builtin_interfaces/msg/Time", "service_msgs/msg/ServiceEventInfo",
      "std_srvs/srv/Trigger_Event", "std_srvs/srv/Trigger_Request",
      "std_srvs/srv/Trigger_Response"};
  EXPECT_EQ(refs, expected);
  EXPECT_EQ(types.typeHash("std_srvs/srv/Trigger").size(), 7u + 64u);
  // The service and its event are described, but get no IDL of their own.
  const auto names = types.messageNames();
  EXPECT_EQ(std::count(names.begin(), names.end(), "std_srvs/srv/Trigger"), 0);
  EXPECT_EQ(std::count(names.begin(), names.end(), "std_srvs/srv/Trigger_Event"), 0);
  EXPECT_EQ(std::count(names.begin(), names.end(), "std_srvs/srv/Trigger_Response"), 1);
}

TEST(MsgParser, ParsesArraysBoundsConstantsAndDefaults) {
  const MsgSpec spec = parseMsg("pkg/msg/Thing",
                                "uint8 A = 3  # constant\n"
                                "float64[36] cov\n"
                                "int32[<=4] few\n"
                                "string<=256 name\n"
                                "Other[] others\n"
                                "std_msgs/Header header\n"
                                "float64 w 1.0\n");
  ASSERT_EQ(spec.constants.size(), 1u);
  EXPECT_EQ(spec.constants[0].value, "3");
  ASSERT_EQ(spec.fields.size(), 6u);
  EXPECT_EQ(spec.fields[0].array, ArrayKind::kFixed);
  EXPECT_EQ(spec.fields[0].array_size, 36u);
  EXPECT_EQ(spec.fields[1].array, ArrayKind::kBounded);
  EXPECT_EQ(spec.fields[1].array_size, 4u);
  EXPECT_EQ(spec.fields[2].string_bound, 256u);
  EXPECT_EQ(spec.fields[3].type, "pkg/msg/Other");
  EXPECT_EQ(spec.fields[3].array, ArrayKind::kUnbounded);
  EXPECT_EQ(spec.fields[4].type, "std_msgs/msg/Header");
  EXPECT_EQ(spec.fields[5].name, "w");
}

TEST(MsgParser, RejectsMalformedLinesWithTheirLocation) {
  try {
    parseMsg("pkg/msg/Bad", "float64 x\nfloat64[abc] y\n");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pkg/msg/Bad line 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseMsg("pkg/msg/Bad", "float64\n"), std::invalid_argument);
  EXPECT_THROW(parseMsg("pkg/msg/Bad", "int32<=5 x\n"), std::invalid_argument);
  EXPECT_THROW(parseSrv("pkg/srv/Bad", "int32 x\n"), std::invalid_argument);
}

TEST(Ros2MsgDefinition, ConcatenatesDependenciesAsRosbag2Does) {
  const std::string def = builtinTypes().ros2msgDefinition("geometry_msgs/msg/Twist");
  EXPECT_EQ(def.rfind("Vector3 linear\nVector3 angular\n", 0), 0u) << def;
  EXPECT_NE(def.find(std::string(80, '=') + "\nMSG: geometry_msgs/Vector3\nfloat64 x"),
            std::string::npos)
      << def;
  EXPECT_EQ(def.find("/msg/"), std::string::npos) << def;
}

TEST(Idl, EmitsRosidlLayout) {
  const std::string idl = builtinTypes().idl("geometry_msgs/msg/PoseWithCovariance");
  EXPECT_NE(idl.find("#include \"geometry_msgs/msg/Pose.idl\""), std::string::npos);
  EXPECT_NE(idl.find("module geometry_msgs {\nmodule msg {\nstruct PoseWithCovariance {"),
            std::string::npos);
  EXPECT_NE(idl.find("  geometry_msgs::msg::Pose pose;"), std::string::npos);
  EXPECT_NE(idl.find("  double covariance[36];"), std::string::npos);
  EXPECT_EQ(ddsTypeName("geometry_msgs/msg/Twist"), "geometry_msgs::msg::dds_::Twist_");
  EXPECT_EQ(ddsTypeName("std_srvs/srv/Trigger_Request"), "std_srvs::srv::dds_::Trigger_Request_");
}

}  // namespace
}  // namespace orchard_nav::msgs
