#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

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

// rcl_interfaces (parameter services and /parameter_events): the hashes rosidl_generator_c
// emits in Jazzy's rcl_interfaces *__description.c files (their own get_type_hash and the
// EXPECTED_HASH of referenced types). A service's hash covers its _Request, _Response and _Event
// descriptions, so the four service hashes below also vouch for GetParameters_Response,
// GetParameterTypes_Response, ListParameters_Response (and ListParametersResult) and
// DescribeParameters_Response. No published value was found for SetParameters (service,
// request, response) and ParameterType; they are computed by the same code from the same text.
TEST(TypeHash, MatchesRos2JazzyRclInterfaces) {
  const TypeRegistry& types = builtinTypes();
  const std::vector<std::pair<std::string, std::string>> published = {
      {"builtin_interfaces/msg/Time",
       "b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197"},
      {"service_msgs/msg/ServiceEventInfo",
       "41bcbbe07a75c9b52bc96bfd5c24d7f0fc0a08c0cb7921b3373c5732345a6f45"},
      {"rcl_interfaces/msg/ParameterValue",
       "115fc089a387e23c7ecd3525c9189c379109119d6ab82e8dfbde0fdf6a7f9b68"},
      {"rcl_interfaces/msg/Parameter",
       "ddfe6442cffc462317adb5c92536a7b6dd55858c5c3e1e328165a6b73c2831af"},
      {"rcl_interfaces/msg/ParameterEvent",
       "043e627780fcad87a22d225bc2a037361dba713fca6a6b9f4b869a5aa0393204"},
      {"rcl_interfaces/msg/FloatingPointRange",
       "e6af23a23c177fee5f3075c8b1e435162a9b63c863d78c06017460b49684262d"},
      {"rcl_interfaces/msg/IntegerRange",
       "f7b7fdc0f65f07702e099218e13288c3963bcb9345bde78b560e6cd19800fc5a"},
      {"rcl_interfaces/msg/ParameterDescriptor",
       "52175dbfda6c51153101d33d2a9da05743f66f02d5ab2ca9ec4709b46b73d704"},
      {"rcl_interfaces/msg/SetParametersResult",
       "cfcc0fb0371ee5159b403960ef4300f8f9d2f1fd6117c8666b7f9654d528a9b1"},
      {"rcl_interfaces/srv/GetParameters",
       "bf9803d5c74cf989a5de3e0c2e99444599a627c7ff75f97b8c05b01003675cbc"},
      {"rcl_interfaces/srv/GetParameters_Request",
       "135a9e1c3d7cebef792f6687d7ddf99949b21a0bd9a320d863a9110a3f5cf4d6"},
      {"rcl_interfaces/srv/GetParameterTypes",
       "da199c878688b3e530bdfe3ca8f74cb9fa0c303101e980a9e8f260e25e1c80ca"},
      {"rcl_interfaces/srv/GetParameterTypes_Request",
       "87d7ec5ef545d4daa289d500025d31fb2437bc8b8365ca367161c4dac4be33fd"},
      {"rcl_interfaces/srv/ListParameters",
       "3e6062bfbb27bfb8730d4cef2558221f51a11646d78e7bb30a1e83afac3aad9d"},
      {"rcl_interfaces/srv/ListParameters_Request",
       "a1b0b5d6b967a5b8ac5bc8563c3ea678f349e312a6a4967227c5a96bc5ce38df"},
      {"rcl_interfaces/srv/DescribeParameters",
       "845b484d71eb0673dae682f2e3ba3c4851a65a3dcfb97bddd82c5b57e91e4cff"},
      {"rcl_interfaces/srv/DescribeParameters_Request",
       "05dd1c2bc87dec2627105c8070d6f9725c781a4f2ab852975bf105462b82b644"},
      {"rcl_interfaces/srv/SetParametersAtomically",
       "0e192ef259c07fc3c07a13191d27002222e65e00ccec653ca05e856f79285fcd"},
      {"rcl_interfaces/srv/SetParametersAtomically_Request",
       "db0bd950ed5ed867a0e90b225e44dea382d762c0762ff3e0ee842190042a59e5"},
      {"rcl_interfaces/srv/SetParametersAtomically_Response",
       "31b1a38c5b0b9d893ee24da45f69638f4561c78461d82d52750f429b534502b8"},
  };
  for (const auto& [type, hash] : published) {
    EXPECT_EQ(types.typeHash(type), "RIHS01_" + hash) << type;
  }
}

// type_description_interfaces (~/get_type_description): the hashes in Jazzy's rosidl_runtime_c
// (its type_description folder's *__description.c, copied from rosidl_generator_c's output for
// type_description_interfaces) and in the generated get_type_description__description.c.
TEST(TypeHash, MatchesRos2JazzyTypeDescriptionInterfaces) {
  const TypeRegistry& types = builtinTypes();
  const std::vector<std::pair<std::string, std::string>> published = {
      {"type_description_interfaces/msg/Field",
       "c0b01379cd4226281285ccaf6be46653968f855f7c5e41614ff5d7a854efef7c"},
      {"type_description_interfaces/msg/FieldType",
       "a70b6dd919645a03a3586f7f821defbc886ea3e531a1d95cc0f380a3973ccaa6"},
      {"type_description_interfaces/msg/IndividualTypeDescription",
       "55c827d86c3c141bdd318fe6c22e11190e4d3b37c8f4f9751a084aa05ce96560"},
      {"type_description_interfaces/msg/KeyValue",
       "274fe56bf14f33c7512e34c646a37579ee36779f745f049a9760763e817f0c42"},
      {"type_description_interfaces/msg/TypeDescription",
       "739f2508c9fa3a6f330913ff5b9d25fb74159a077da71e1087f51a60c12a080b"},
      {"type_description_interfaces/msg/TypeSource",
       "faeaec7596c04ecf5b6e99ad225e4c7cbb997ad5435f793526fb3984d011aae5"},
      {"type_description_interfaces/srv/GetTypeDescription",
       "69b9c19c1021405984cc60dbbb1edceb147a6538b411d812ba6afabeed962cd5"},
      {"type_description_interfaces/srv/GetTypeDescription_Request",
       "470f56ccbcf13d55c78c8b735fb12da03e639e5acded994426c89d94778d9e28"},
      {"type_description_interfaces/srv/GetTypeDescription_Response",
       "648c49d976240861a482f961c5621ddd0d2135d8cce6f297a76d4f6376d93b75"},
      {"type_description_interfaces/srv/GetTypeDescription_Event",
       "491e3350e7a0b11918fb16a523cf01a22d76fdaa53c43b52164fea14aabb5612"},
  };
  for (const auto& [type, hash] : published) {
    EXPECT_EQ(types.typeHash(type), "RIHS01_" + hash) << type;
  }
}

// The default values rosidl_generator_c compiles into the descriptions (Jazzy's generated
// Quaternion__description.c: "0.0" / "1.0"; get_type_description__description.c: "True").
TEST(TypeDescription, DefaultsArePrintedAsRosidlPrintsThem) {
  const TypeRegistry& types = builtinTypes();
  const TypeDescription quaternion = types.description("geometry_msgs/msg/Quaternion");
  ASSERT_EQ(quaternion.type_description.fields.size(), 4u);
  EXPECT_EQ(quaternion.type_description.fields[0].default_value, "0.0");
  EXPECT_EQ(quaternion.type_description.fields[3].default_value, "1.0");
  EXPECT_EQ(quaternion.type_description.fields[3].type_id, 11);
  EXPECT_TRUE(quaternion.referenced_type_descriptions.empty());

  const TypeDescription request =
      types.description("type_description_interfaces/srv/GetTypeDescription_Request");
  ASSERT_EQ(request.type_description.fields.size(), 3u);
  EXPECT_EQ(request.type_description.fields[2].name, "include_type_sources");
  EXPECT_EQ(request.type_description.fields[2].default_value, "True");
  EXPECT_EQ(request.type_description.fields[0].default_value, "");

  const TypeDescription descriptor = types.description("rcl_interfaces/msg/ParameterDescriptor");
  for (const FieldDescription& f : descriptor.type_description.fields) {
    if (f.name == "read_only") {
      EXPECT_EQ(f.default_value, "False");
    }
  }
}

TEST(TypeDescription, EveryBuiltinTypeIsDescribedWithItsReferences) {
  const TypeRegistry& types = builtinTypes();
  for (const std::string& name : types.messageNames()) {
    const TypeDescription d = types.description(name);
    EXPECT_EQ(d.type_description.type_name, name);
    EXPECT_EQ(d.referenced_type_descriptions.size(), types.referencedTypes(name).size()) << name;
  }
  const TypeDescription odometry = types.description("nav_msgs/msg/Odometry");
  ASSERT_EQ(odometry.referenced_type_descriptions.size(), 9u);
  EXPECT_EQ(odometry.referenced_type_descriptions[0].type_name, "builtin_interfaces/msg/Time");
  const FieldDescription& covariance = odometry.referenced_type_descriptions[3].fields[1];
  EXPECT_EQ(covariance.name, "covariance");
  EXPECT_EQ(covariance.type_id, 11 + 48);  // FIELD_TYPE_DOUBLE_ARRAY
  EXPECT_EQ(covariance.capacity, 36u);
}

TEST(TypeSources, ServiceIsSrvAndItsMembersImplicit) {
  const std::vector<TypeSource> sources = builtinTypes().typeSources("std_srvs/srv/Trigger");
  // The service, then its referenced types sorted by name.
  std::vector<std::string> names, encodings;
  for (const TypeSource& s : sources) {
    names.push_back(s.type_name);
    encodings.push_back(s.encoding);
  }
  const std::vector<std::string> expected_names = {"std_srvs/srv/Trigger",
                                                   "builtin_interfaces/msg/Time",
                                                   "service_msgs/msg/ServiceEventInfo",
                                                   "std_srvs/srv/Trigger_Event",
                                                   "std_srvs/srv/Trigger_Request",
                                                   "std_srvs/srv/Trigger_Response"};
  EXPECT_EQ(names, expected_names);
  const std::vector<std::string> expected_encodings = {"srv",      "msg",      "msg",
                                                       "implicit", "implicit", "implicit"};
  EXPECT_EQ(encodings, expected_encodings);
  ASSERT_EQ(sources.size(), 6u);
  EXPECT_NE(sources[0].raw_file_contents.find("---"), std::string::npos);
  EXPECT_NE(sources[0].raw_file_contents.back(), '\n');  // rosidl drops the last newline
  EXPECT_NE(sources[1].raw_file_contents.find("int32 sec"), std::string::npos);
  EXPECT_EQ(sources[3].raw_file_contents, "");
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
