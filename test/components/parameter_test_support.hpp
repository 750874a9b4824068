// Shared by the parameter service tests: a domain-leased fixture, Parameter builders, a
// /parameter_events reader and get/set/list helpers over the raw `ros2 param` client
// (ros2_param_client.hpp).
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "domain_lease.hpp"
#include "ros2_param_client.hpp"

namespace orchard_nav::test {

using std::chrono::milliseconds;
using std::chrono::seconds;
namespace msg = rcl_interfaces::msg;
namespace srv = rcl_interfaces::srv;

constexpr std::uint8_t kBool = 1, kInteger = 2, kDouble = 3, kString = 4;
constexpr milliseconds kCallTimeout(5000);

inline msg::Parameter doubleParameter(const std::string& name, double value) {
  msg::Parameter p;
  p.name(name);
  p.value().type(kDouble);
  p.value().double_value(value);
  return p;
}

inline msg::Parameter stringParameter(const std::string& name, const std::string& value) {
  msg::Parameter p;
  p.name(name);
  p.value().type(kString);
  p.value().string_value(value);
  return p;
}

/// The node's processes get their domain from the environment (set once, not appended twice).
class ParameterServicesTest : public ::testing::Test {
 protected:
  void SetUp() override { setenv("ROS_DOMAIN_ID", std::to_string(lease_.id()).c_str(), 1); }
  DomainLease lease_;
};

/// Collects /parameter_events on the test's participant.
class EventReader {
 public:
  explicit EventReader(RawParticipant& p)
      : reader_(p.reader(p.topic("rt/parameter_events",
                                 dds::TypeSupport(new msg::ParameterEventPubSubType())))) {}

  std::vector<msg::ParameterEvent> take() {
    msg::ParameterEvent event;
    dds::SampleInfo info;
    while (reader_->take_next_sample(&event, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) events_.push_back(event);
    }
    return events_;
  }

  /// Waits until an event of `node` satisfies `pred`.
  template <typename Pred>
  std::optional<msg::ParameterEvent> waitFor(const std::string& node, Pred pred,
                                             milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      for (const auto& e : take()) {
        if (e.node() == node && pred(e)) return e;
      }
      std::this_thread::sleep_for(milliseconds(20));
    }
    return std::nullopt;
  }

 private:
  dds::DataReader* reader_;
  std::vector<msg::ParameterEvent> events_;
};

inline std::optional<msg::ParameterValue> getOne(Ros2ParamClient& client, const std::string& name) {
  srv::GetParameters_Request request;
  request.names({name});
  const auto response = client.get.call(request, kCallTimeout);
  if (!response || response->values().size() != 1) return std::nullopt;
  return response->values()[0];
}

inline std::optional<msg::SetParametersResult> setOne(Ros2ParamClient& client,
                                                      const msg::Parameter& p) {
  srv::SetParameters_Request request;
  request.parameters({p});
  const auto response = client.set.call(request, kCallTimeout);
  if (!response || response->results().size() != 1) return std::nullopt;
  return response->results()[0];
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// Lists and gets every parameter of `node`, as `ros2 param dump` does.
inline std::map<std::string, msg::ParameterValue> fetchAll(Ros2ParamClient& client) {
  srv::ListParameters_Request list_request;
  const auto list = client.list.call(list_request, kCallTimeout);
  if (!list) return {};
  std::vector<std::string> names = list->result().names();
  std::sort(names.begin(), names.end());
  srv::GetParameters_Request get_request;
  get_request.names(names);
  const auto values = client.get.call(get_request, kCallTimeout);
  if (!values || values->values().size() != names.size()) return {};
  std::map<std::string, msg::ParameterValue> out;
  for (std::size_t i = 0; i < names.size(); ++i) out[names[i]] = values->values()[i];
  return out;
}

}  // namespace orchard_nav::test
