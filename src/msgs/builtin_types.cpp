#include "orchard_nav/msgs/embedded_definitions.hpp"
#include "orchard_nav/msgs/type_registry.hpp"

namespace orchard_nav::msgs {

const TypeRegistry& builtinTypes() {
  static const TypeRegistry kRegistry = [] {
    TypeRegistry registry;
    for (const EmbeddedDefinition& definition : embeddedDefinitions()) {
      if (definition.type_name.find("/srv/") != std::string::npos) {
        registry.addService(parseSrv(definition.type_name, definition.text));
      } else {
        registry.addMessage(parseMsg(definition.type_name, definition.text));
      }
    }
    return registry;
  }();
  return kRegistry;
}

}  // namespace orchard_nav::msgs
