#include "orchard_nav/ros/type_description_service.hpp"

#include <cctype>

#include "orchard_nav/msgs/type_registry.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::ros {
namespace {

namespace tdi = type_description_interfaces::msg;

tdi::IndividualTypeDescription toMessage(const msgs::IndividualTypeDescription& d) {
  tdi::IndividualTypeDescription out;
  out.type_name(d.type_name);
  for (const msgs::FieldDescription& f : d.fields) {
    tdi::Field field;
    field.name(f.name);
    field.type().type_id(f.type_id);
    field.type().capacity(f.capacity);
    field.type().string_capacity(f.string_capacity);
    field.type().nested_type_name(f.nested_type_name);
    field.default_value(f.default_value);
    out.fields().push_back(field);
  }
  return out;
}

// rosidl compares hash bytes, so the hex digits may come in either case.
std::string lowercaseHash(const std::string& hash) {
  std::string out = hash;
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return "RIHS01_" + out.substr(7);
}

}  // namespace

bool isRihs01Hash(const std::string& text) {
  if (text.size() != 7 + 64 || text.compare(0, 7, "RIHS01_") != 0) return false;
  for (std::size_t i = 7; i < text.size(); ++i) {
    if (!std::isxdigit(static_cast<unsigned char>(text[i]))) return false;
  }
  return true;
}

void answerTypeDescription(const NodeTypeCache& types,
                           const GetTypeDescriptionService::Request& request,
                           GetTypeDescriptionService::Response& response) {
  response.successful(false);
  if (!isRihs01Hash(request.type_hash())) {
    response.failure_reason("Failed to parse type hash");
    return;
  }
  const std::string type_name = types.find(lowercaseHash(request.type_hash()));
  if (type_name.empty()) {
    response.failure_reason("Type not currently in use by this node");
    return;
  }
  const msgs::TypeRegistry& registry = msgs::builtinTypes();
  const msgs::TypeDescription description = registry.description(type_name);
  response.type_description().type_description(toMessage(description.type_description));
  for (const auto& referenced : description.referenced_type_descriptions) {
    response.type_description().referenced_type_descriptions().push_back(toMessage(referenced));
  }
  if (request.include_type_sources()) {
    for (const msgs::TypeSource& s : registry.typeSources(type_name)) {
      tdi::TypeSource source;
      source.type_name(s.type_name);
      source.encoding(s.encoding);
      source.raw_file_contents(s.raw_file_contents);
      response.type_sources().push_back(source);
    }
  }
  response.successful(true);
}

TypeDescriptionService::TypeDescriptionService(Node& node, const NodeTypeCache& types)
    : server_(node.createService<GetTypeDescriptionService>(
          "~/get_type_description",
          [&types](const auto& request, auto& response) {
            answerTypeDescription(types, request, response);
          },
          Qos::services())) {}

TypeDescriptionService::~TypeDescriptionService() = default;

}  // namespace orchard_nav::ros
