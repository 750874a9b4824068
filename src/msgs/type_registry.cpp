#include "orchard_nav/msgs/type_registry.hpp"

#include <openssl/evp.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <stdexcept>

namespace orchard_nav::msgs {
namespace {

// type_description_interfaces/msg/FieldType ids. Arrays add 48 (fixed), 96 (bounded) or
// 144 (unbounded sequence) to the element's id; `char` is uint8 after rosidl's msg → idl step.
int elementTypeId(const FieldSpec& field) {
  static const std::map<std::string, int> kIds = {
      {"int8", 2},     {"uint8", 3},  {"char", 3},  {"int16", 4},   {"uint16", 5},
      {"int32", 6},    {"uint32", 7}, {"int64", 8}, {"uint64", 9},  {"float32", 10},
      {"float64", 11}, {"bool", 15},  {"byte", 16}, {"string", 17}, {"wstring", 18}};
  if (field.isNested()) return 1;
  if (field.string_bound > 0) return field.type == "string" ? 21 : 22;
  return kIds.at(field.type);
}

int typeId(const FieldSpec& field) {
  const int element = elementTypeId(field);
  switch (field.array) {
    case ArrayKind::kFixed:
      return element + 48;
    case ArrayKind::kBounded:
      return element + 96;
    case ArrayKind::kUnbounded:
      return element + 144;
    case ArrayKind::kNone:
      break;
  }
  return element;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string individualDescriptionJson(const MsgSpec& spec) {
  std::ostringstream out;
  out << "{\"type_name\": " << jsonString(spec.type_name) << ", \"fields\": [";
  for (std::size_t i = 0; i < spec.fields.size(); ++i) {
    const FieldSpec& f = spec.fields[i];
    out << (i ? ", " : "") << "{\"name\": " << jsonString(f.name)
        << ", \"type\": {\"type_id\": " << typeId(f) << ", \"capacity\": " << f.array_size
        << ", \"string_capacity\": " << f.string_bound
        << ", \"nested_type_name\": " << jsonString(f.isNested() ? f.type : "") << "}}";
  }
  out << "]}";
  return out.str();
}

std::string sha256Hex(const std::string& data) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(data.data(), data.size(), digest, &length, EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("sha256 failed in OpenSSL");
  }
  std::string hex;
  char byte[3];
  for (unsigned int i = 0; i < length; ++i) {
    std::snprintf(byte, sizeof(byte), "%02x", digest[i]);
    hex += byte;
  }
  return hex;
}

std::string idlElementType(const FieldSpec& f, bool dds_names) {
  static const std::map<std::string, std::string> kIdl = {
      {"bool", "boolean"},   {"byte", "octet"},    {"char", "uint8"},     {"float32", "float"},
      {"float64", "double"}, {"int8", "int8"},     {"uint8", "uint8"},    {"int16", "int16"},
      {"uint16", "uint16"},  {"int32", "int32"},   {"uint32", "uint32"},  {"int64", "int64"},
      {"uint64", "uint64"},  {"string", "string"}, {"wstring", "wstring"}};
  if (f.isNested()) {
    std::string scoped = dds_names ? ddsTypeName(f.type) : f.type;
    for (std::size_t pos; (pos = scoped.find('/')) != std::string::npos;) {
      scoped.replace(pos, 1, "::");
    }
    return scoped;
  }
  const std::string base = kIdl.at(f.type);
  return f.string_bound ? base + "<" + std::to_string(f.string_bound) + ">" : base;
}

// Python's str() of a float, as rosidl prints a float default: the shortest digits that read
// back as the same double, positional for decimal exponents -4..15 (`1.0`, `0.001`), else
// scientific (`1e-05`, `1.5e+16`).
std::string pythonFloat(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[64];
  int digits = 1;
  for (; digits < 17; ++digits) {
    std::snprintf(buffer, sizeof(buffer), "%.*e", digits - 1, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  std::snprintf(buffer, sizeof(buffer), "%.*e", digits - 1, v);
  const std::string scientific = buffer;
  const auto e = scientific.find('e');
  const int exponent = std::stoi(scientific.substr(e + 1));
  const std::string sign = scientific[0] == '-' ? "-" : "";
  std::string significant;
  for (const char c : scientific.substr(sign.size(), e - sign.size())) {
    if (c != '.') significant += c;
  }
  while (significant.size() > 1 && significant.back() == '0') significant.pop_back();
  const auto count = static_cast<int>(significant.size());
  if (exponent < -4 || exponent >= 16) {
    std::string out = sign + significant.substr(0, 1);
    if (count > 1) out += "." + significant.substr(1);
    std::snprintf(buffer, sizeof(buffer), "e%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
    return out + buffer;
  }
  if (exponent < 0) return sign + "0." + std::string(-exponent - 1, '0') + significant;
  if (count <= exponent + 1)
    return sign + significant + std::string(exponent + 1 - count, '0') + ".0";
  return sign + significant.substr(0, exponent + 1) + "." + significant.substr(exponent + 1);
}

// A .msg default as rosidl_generator_type_description stores it: str() of the value that
// rosidl_adapter parsed from the literal.
std::string rosidlDefault(const std::string& type_name, const FieldSpec& f) {
  const std::string& literal = f.default_value;
  const std::string where = type_name + "." + f.name + " default '" + literal + "'";
  if (literal.empty()) return "";
  if (f.array != ArrayKind::kNone) {
    throw std::invalid_argument(where + ": array defaults are not supported");
  }
  std::size_t used = 0;
  try {
    if (f.type == "bool") {
      std::string lower;
      for (const char c : literal) lower += static_cast<char>(std::tolower(c));
      if (lower == "true" || lower == "1") return "True";
      if (lower == "false" || lower == "0") return "False";
    } else if (f.type == "float32" || f.type == "float64") {
      const double value = std::stod(literal, &used);
      if (used == literal.size()) return pythonFloat(value);
    } else if (f.type == "string" || f.type == "wstring") {
      const bool quoted = literal.size() >= 2 && (literal[0] == '"' || literal[0] == '\'') &&
                          literal.back() == literal[0];
      return quoted ? literal.substr(1, literal.size() - 2) : literal;
    } else if (f.type[0] == 'u' || f.type == "byte" || f.type == "char") {
      const unsigned long long value = std::stoull(literal, &used, 0);
      if (used == literal.size()) return std::to_string(value);
    } else if (!f.isNested()) {
      const long long value = std::stoll(literal, &used, 0);
      if (used == literal.size()) return std::to_string(value);
    }
  } catch (const std::logic_error&) {
    // reported below
  }
  throw std::invalid_argument(where + ": not a value of type " + f.type);
}

IndividualTypeDescription describe(const MsgSpec& spec) {
  IndividualTypeDescription out{spec.type_name, {}};
  for (const FieldSpec& f : spec.fields) {
    out.fields.push_back({f.name, static_cast<std::uint8_t>(typeId(f)), f.array_size,
                          f.string_bound, f.isNested() ? f.type : "",
                          rosidlDefault(spec.type_name, f)});
  }
  return out;
}

// rosidl_generator_c's raw source: the file's lines joined by '\n', so without its last newline.
std::string rawSource(const std::string& text) {
  return !text.empty() && text.back() == '\n' ? text.substr(0, text.size() - 1) : text;
}

}  // namespace

void TypeRegistry::addMessage(const MsgSpec& spec) {
  const auto [it, inserted] = messages_.emplace(spec.type_name, spec);
  if (!inserted && it->second.text != spec.text) {
    throw std::invalid_argument("two different definitions of " + spec.type_name);
  }
}

void TypeRegistry::addService(const SrvSpec& srv) {
  addMessage(srv.request);
  addMessage(srv.response);
  // rosidl's generated <Srv>_Event: event info plus at most one request and one response.
  MsgSpec event;
  event.type_name = srv.type_name + "_Event";
  event.fields = {{"info", "service_msgs/msg/ServiceEventInfo", ArrayKind::kNone, 0, 0, ""},
                  {"request", srv.request.type_name, ArrayKind::kBounded, 1, 0, ""},
                  {"response", srv.response.type_name, ArrayKind::kBounded, 1, 0, ""}};
  addMessage(event);
  // The service itself is described as a message of its three members.
  MsgSpec service;
  service.type_name = srv.type_name;
  service.fields = {{"request_message", srv.request.type_name, ArrayKind::kNone, 0, 0, ""},
                    {"response_message", srv.response.type_name, ArrayKind::kNone, 0, 0, ""},
                    {"event_message", event.type_name, ArrayKind::kNone, 0, 0, ""}};
  addMessage(service);
  services_.emplace(srv.type_name, srv);
}

bool TypeRegistry::hasMessage(const std::string& type_name) const {
  return messages_.count(type_name) != 0;
}

const MsgSpec& TypeRegistry::message(const std::string& type_name) const {
  const auto it = messages_.find(type_name);
  if (it == messages_.end()) throw std::out_of_range("unknown interface type " + type_name);
  return it->second;
}

std::vector<std::string> TypeRegistry::messageNames() const {
  std::vector<std::string> names;
  for (const auto& [name, spec] : messages_) {
    const bool is_service = services_.count(name) != 0;
    const bool is_event = name.size() > 6 && name.compare(name.size() - 6, 6, "_Event") == 0 &&
                          services_.count(name.substr(0, name.size() - 6)) != 0;
    if (!is_service && !is_event) names.push_back(name);
  }
  return names;
}

std::vector<std::string> TypeRegistry::referencedTypes(const std::string& type_name) const {
  std::set<std::string> seen;
  std::vector<std::string> stack = {type_name};
  while (!stack.empty()) {
    const std::string current = stack.back();
    stack.pop_back();
    for (const FieldSpec& f : message(current).fields) {
      if (f.isNested() && seen.insert(f.type).second) stack.push_back(f.type);
    }
  }
  seen.erase(type_name);
  return {seen.begin(), seen.end()};
}

std::string TypeRegistry::hashInputJson(const std::string& type_name) const {
  std::string json = "{\"type_description\": " + individualDescriptionJson(message(type_name)) +
                     ", \"referenced_type_descriptions\": [";
  const auto referenced = referencedTypes(type_name);
  for (std::size_t i = 0; i < referenced.size(); ++i) {
    json += (i ? ", " : "") + individualDescriptionJson(message(referenced[i]));
  }
  return json + "]}";
}

std::string TypeRegistry::typeHash(const std::string& type_name) const {
  return "RIHS01_" + sha256Hex(hashInputJson(type_name));
}

TypeDescription TypeRegistry::description(const std::string& type_name) const {
  TypeDescription out;
  out.type_description = describe(message(type_name));
  for (const std::string& referenced : referencedTypes(type_name)) {
    out.referenced_type_descriptions.push_back(describe(message(referenced)));
  }
  return out;
}

std::vector<TypeSource> TypeRegistry::typeSources(const std::string& type_name) const {
  const auto source = [this](const std::string& name) -> TypeSource {
    if (const auto it = services_.find(name); it != services_.end()) {
      return {name, "srv", rawSource(it->second.text)};
    }
    for (const char* member : {"_Request", "_Response", "_Event"}) {
      const std::string suffix = member;
      if (name.size() > suffix.size() &&
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
          services_.count(name.substr(0, name.size() - suffix.size())) != 0) {
        return {name, "implicit", ""};
      }
    }
    return {name, "msg", rawSource(message(name).text)};
  };
  std::vector<TypeSource> sources = {source(type_name)};
  for (const std::string& referenced : referencedTypes(type_name)) {
    sources.push_back(source(referenced));
  }
  return sources;
}

std::string TypeRegistry::ros2msgDefinition(const std::string& type_name) const {
  std::string text = message(type_name).text;
  for (const std::string& dependency : referencedTypes(type_name)) {
    if (!text.empty() && text.back() != '\n') text += '\n';
    // rosbag2 names a dependency pkg/Name, as the fields refer to it; Foxglove's parser
    // (@foxglove/rosmsg) rejects pkg/msg/Name there.
    const MsgSpec& spec = message(dependency);
    text += std::string(80, '=') + "\nMSG: " + spec.package() + "/" + spec.shortName() + "\n" +
            spec.text;
  }
  return text;
}

std::string TypeRegistry::idl(const std::string& type_name, bool dds_names) const {
  const MsgSpec& spec = message(type_name);
  std::ostringstream out;
  std::string guard = type_name + "_IDL";
  for (char& c : guard) c = c == '/' ? '_' : static_cast<char>(std::toupper(c));
  out << "// Generated by orchard_nav_msggen from " << type_name << "; do not edit.\n";
  out << "#ifndef " << guard << "\n#define " << guard << "\n";
  std::set<std::string> includes;
  for (const FieldSpec& f : spec.fields) {
    if (f.isNested()) includes.insert(f.type);
  }
  for (const std::string& include : includes) out << "#include \"" << include << ".idl\"\n";
  const std::string kind =
      type_name.substr(spec.package().size() + 1, type_name.rfind('/') - spec.package().size() - 1);
  out << "module " << spec.package() << " {\nmodule " << kind << " {\n"
      << (dds_names ? "module dds_ {\nstruct " + spec.shortName() + "_"
                    : "struct " + spec.shortName())
      << " {\n";
  for (const FieldSpec& f : spec.fields) {
    const std::string element = idlElementType(f, dds_names);
    switch (f.array) {
      case ArrayKind::kNone:
        out << "  " << element << " " << f.name << ";\n";
        break;
      case ArrayKind::kFixed:
        out << "  " << element << " " << f.name << "[" << f.array_size << "];\n";
        break;
      case ArrayKind::kBounded:
        out << "  sequence<" << element << ", " << f.array_size << "> " << f.name << ";\n";
        break;
      case ArrayKind::kUnbounded:
        out << "  sequence<" << element << "> " << f.name << ";\n";
        break;
    }
  }
  out << "};\n};\n};\n" << (dds_names ? "};\n" : "") << "#endif\n";
  return out.str();
}

std::string ddsTypeName(const std::string& type_name) {
  std::string scoped = type_name;
  const auto last = scoped.rfind('/');
  scoped.insert(last + 1, "dds_/");
  for (std::size_t pos; (pos = scoped.find('/')) != std::string::npos;)
    scoped.replace(pos, 1, "::");
  return scoped + "_";
}

}  // namespace orchard_nav::msgs
