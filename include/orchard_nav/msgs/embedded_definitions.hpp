// The interface definitions under idl/, embedded in the library at build time.
#pragma once

#include <string>
#include <vector>

namespace orchard_nav::msgs {

struct EmbeddedDefinition {
  /// `pkg/msg/Name` or `pkg/srv/Name`, the path of the file under idl/ without extension.
  std::string type_name;
  std::string text;
};

const std::vector<EmbeddedDefinition>& embeddedDefinitions();

}  // namespace orchard_nav::msgs
