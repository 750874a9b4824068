// The Cyclone peer's stdout, read back by the interop test: RECV lines as key=value fields,
// ENDPOINT and PARTICIPANT lines as written by peer_print.c.
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace orchard_nav::test {

struct PeerLog {
  /// One map per RECV line, in order: "type" → the message name, then every key=value.
  std::vector<std::map<std::string, std::string>> received;
  struct Endpoint {
    std::string kind, topic, type, participant, user_data;  ///< participant: its GUID in hex
  };
  std::vector<Endpoint> endpoints;
  /// Every remote participant seen: (GUID in hex, USER_DATA). Other test processes on the same
  /// domain may show up here, so the test picks ours by the GUID its endpoints carry.
  std::vector<std::pair<std::string, std::string>> participants;

  /// Reads `path`; a last line without '\n' (still being written) is ignored.
  static PeerLog read(const std::string& path) {
    PeerLog log;
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    std::istringstream lines(text.substr(0, text.rfind('\n') + 1));
    std::string line;
    while (std::getline(lines, line)) {
      std::istringstream words(line);
      std::string tag;
      words >> tag;
      if (tag == "RECV") {
        std::map<std::string, std::string> fields;
        words >> fields["type"];
        for (std::string word; words >> word;) {
          const auto eq = word.find('=');
          if (eq != std::string::npos) fields[word.substr(0, eq)] = word.substr(eq + 1);
        }
        log.received.push_back(fields);
      } else if (tag == "ENDPOINT") {
        Endpoint e;
        words >> e.kind >> e.topic >> e.type >> e.participant >> e.user_data;
        log.endpoints.push_back(e);
      } else if (tag == "PARTICIPANT") {
        std::string key, user_data;
        words >> key >> user_data;
        log.participants.emplace_back(key, user_data);
      }
    }
    return log;
  }

  /// The last RECV line of `type` whose `key` is `value` (empty key: any), or nullptr.
  const std::map<std::string, std::string>* lastReceived(const std::string& type,
                                                         const std::string& key = "",
                                                         const std::string& value = "") const {
    for (auto it = received.rbegin(); it != received.rend(); ++it) {
      if (it->at("type") != type) continue;
      if (!key.empty() && (it->count(key) == 0 || it->at(key) != value)) continue;
      return &*it;
    }
    return nullptr;
  }
};

}  // namespace orchard_nav::test
