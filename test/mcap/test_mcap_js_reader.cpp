// Interoperability: writes a known MCAP file, reads it with the official TypeScript reader
// (@mcap/core, through test/mcap/js/read_mcap.mjs under node) and checks that every schema,
// channel and message it reports - through both the indexed and the streaming reader - is the
// one written. The ctest fixture `mcap_js_npm_ci` installs node_modules in the build tree.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "orchard_nav/mcap/mcap_writer.hpp"

namespace orchard_nav::mcap {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ExpectedSchema {
  std::uint16_t id;
  std::string name, encoding, data;
};
struct ExpectedChannel {
  std::uint16_t id, schema_id;
  std::string topic, encoding;
  std::map<std::string, std::string> metadata;
};
struct ExpectedMessage {
  std::uint16_t channel_id;
  std::string topic;
  std::uint32_t sequence;
  std::uint64_t log_time, publish_time;
  std::vector<std::uint8_t> data;
};

std::string toHex(const std::vector<std::uint8_t>& v) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (auto b : v) {
    s += digits[b >> 4];
    s += digits[b & 15];
  }
  return s;
}

std::string runCapture(const std::string& cmd, int* status) {
  std::string out;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 65536> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  *status = ::pclose(pipe);
  return out;
}

class McapJsReader : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::string(ORCHARD_NAV_NODE).empty()) {
      GTEST_SKIP() << "node was not found when configuring: install the Debian packages "
                      "`nodejs npm` and re-run cmake to test against @mcap/core";
    }
    const fs::path module = fs::path(ORCHARD_NAV_MCAP_JS_DIR) / "node_modules" / "@mcap" / "core";
    ASSERT_TRUE(fs::exists(module)) << module << " is missing: the ctest fixture mcap_js_npm_ci "
                                    << "runs `npm ci` there (run the test through ctest)";
  }

  // Writes schemas, channels (one schemaless) and 400 messages with 4 KiB chunks; log times
  // are mostly increasing with a few out of order, all distinct; payloads 0 .. 20 kB.
  void writeKnownFile(const fs::path& path) {
    McapWriterOptions opt;
    opt.chunk_size_bytes = 4096;
    McapWriter w(path.string(), opt);
    const std::vector<std::tuple<std::string, std::string, std::string>> schema_defs = {
        {"geometry_msgs/msg/Twist", kRos2SchemaEncoding,
         "Vector3  linear\nVector3  angular\n"
         "================================================================================\n"
         "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n"},
        {"std_msgs/msg/String", kRos2SchemaEncoding, "string data\n"},
        {"nav_msgs/msg/Odometry", kRos2SchemaEncoding, "std_msgs/Header header\n"},
    };
    for (const auto& [name, enc, data] : schema_defs) {
      schemas.push_back({w.addSchema(name, enc, data), name, enc, data});
    }
    const std::vector<ExpectedChannel> channel_defs = {
        {0, 1, "/cmd_vel", kCdrMessageEncoding, {{kOfferedQosProfilesKey, ""}}},
        {0, 2, "/chatter", kCdrMessageEncoding, {}},
        {0, 3, "/odom", kCdrMessageEncoding, {{kOfferedQosProfilesKey, "- history: 1\n"}}},
        {0, 0, "/raw_bytes", "application/octet-stream", {{"k1", "v1"}, {"k2", ""}}},
    };
    for (auto c : channel_defs) {
      c.id = w.addChannel(c.topic, c.schema_id, c.encoding, c.metadata);
      channels.push_back(c);
    }
    for (std::uint32_t i = 0; i < 400; ++i) {
      const auto& ch = channels[i % channels.size()];
      std::size_t size = (i * 37) % 300;
      if (i % 97 == 5) size = 20000;  // a few messages larger than a chunk
      if (i % 50 == 7) size = 0;
      std::vector<std::uint8_t> data(size);
      for (std::size_t k = 0; k < size; ++k) data[k] = static_cast<std::uint8_t>(i * 13 + k * 5);
      std::uint64_t t = 1'700'000'000'000'000'000ull + 10'000'000ull * i;
      if (i % 41 == 3) t -= 25'000'000ull;  // out of order by 2.5 steps, still distinct
      const std::uint64_t pub = t - 1000 - i;
      w.write(ch.id, 1000 + i, t, pub, data);
      messages.push_back({ch.id, ch.topic, 1000 + i, t, pub, data});
    }
    w.close();
  }

  void expectView(const json& view, bool time_ordered) {
    EXPECT_EQ(view.at("header").at("profile"), "ros2");
    EXPECT_EQ(view.at("header").at("library"), "orchard_nav");
    ASSERT_EQ(view.at("schemas").size(), schemas.size());
    for (const auto& s : schemas) {
      const auto it = std::find_if(view["schemas"].begin(), view["schemas"].end(),
                                   [&](const json& j) { return j["id"] == s.id; });
      ASSERT_NE(it, view["schemas"].end()) << "schema " << s.id;
      EXPECT_EQ((*it)["name"], s.name);
      EXPECT_EQ((*it)["encoding"], s.encoding);
      EXPECT_EQ((*it)["data"], s.data);
    }
    ASSERT_EQ(view.at("channels").size(), channels.size());
    for (const auto& c : channels) {
      const auto it = std::find_if(view["channels"].begin(), view["channels"].end(),
                                   [&](const json& j) { return j["id"] == c.id; });
      ASSERT_NE(it, view["channels"].end()) << "channel " << c.id;
      EXPECT_EQ((*it)["schemaId"], c.schema_id);
      EXPECT_EQ((*it)["topic"], c.topic);
      EXPECT_EQ((*it)["messageEncoding"], c.encoding);
      const auto metadata = (*it)["metadata"].get<std::map<std::string, std::string>>();
      EXPECT_EQ(metadata, c.metadata);
    }
    auto expected = messages;
    if (time_ordered) {
      std::stable_sort(expected.begin(), expected.end(),
                       [](const auto& a, const auto& b) { return a.log_time < b.log_time; });
    }
    const auto& got = view.at("messages");
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const auto& e = expected[i];
      const auto& g = got[i];
      EXPECT_EQ(g["channelId"], e.channel_id) << "message " << i;
      EXPECT_EQ(g["topic"], e.topic) << "message " << i;
      EXPECT_EQ(g["sequence"], e.sequence) << "message " << i;
      EXPECT_EQ(g["logTime"], std::to_string(e.log_time)) << "message " << i;
      EXPECT_EQ(g["publishTime"], std::to_string(e.publish_time)) << "message " << i;
      EXPECT_EQ(g["length"], e.data.size()) << "message " << i;
      EXPECT_EQ(g["data"], toHex(e.data)) << "message " << i;
    }
    const auto& st = view.at("statistics");
    ASSERT_TRUE(st.is_object());
    EXPECT_EQ(st["messageCount"], "400");
    EXPECT_EQ(st["schemaCount"], 3);
    EXPECT_EQ(st["channelCount"], 4);
    EXPECT_EQ(st["channelMessageCounts"]["1"], "100");
    EXPECT_EQ(view["chunkCount"], st["chunkCount"]);
    EXPECT_GT(st["chunkCount"].get<int>(), 10);
  }

  std::vector<ExpectedSchema> schemas;
  std::vector<ExpectedChannel> channels;
  std::vector<ExpectedMessage> messages;
};

TEST_F(McapJsReader, IndexedAndStreamReadersSeeEverythingWritten) {
  const fs::path file =
      fs::temp_directory_path() / ("orchard_nav_js_" + std::to_string(::getpid()) + ".mcap");
  writeKnownFile(file);
  const std::string cmd = std::string("'") + ORCHARD_NAV_NODE + "' '" + ORCHARD_NAV_MCAP_JS_DIR +
                          "/read_mcap.mjs' '" + file.string() + "' 2>&1";
  int status = -1;
  const std::string out = runCapture(cmd, &status);
  fs::remove(file);
  ASSERT_EQ(status, 0) << cmd << "\n" << out;
  const json doc = json::parse(out);
  {
    SCOPED_TRACE("McapIndexedReader");
    expectView(doc.at("indexed"), true);
  }
  {
    SCOPED_TRACE("McapStreamReader");
    expectView(doc.at("stream"), false);
  }
}

}  // namespace
}  // namespace orchard_nav::mcap
