#include "orchard_nav/msgs/msg_spec.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>
#include <stdexcept>

namespace orchard_nav::msgs {
namespace {

const std::set<std::string>& primitives() {
  static const std::set<std::string> kPrimitives = {
      "bool",   "byte",  "char",   "float32", "float64", "int8",   "uint8",  "int16",
      "uint16", "int32", "uint32", "int64",   "uint64",  "string", "wstring"};
  return kPrimitives;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::uint32_t parseBound(const std::string& digits, const std::string& where) {
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(), ::isdigit) ||
      digits.size() > 9) {
    throw std::invalid_argument(where + ": expected a positive array or string bound, got '" +
                                digits + "'");
  }
  return static_cast<std::uint32_t>(std::stoul(digits));
}

bool isIdentifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// Resolves `Name`, `pkg/Name` or `pkg/msg/Name` to `pkg/msg/Name`.
std::string qualify(const std::string& type, const std::string& own_package,
                    const std::string& where) {
  const auto slashes = std::count(type.begin(), type.end(), '/');
  if (slashes == 0) return own_package + "/msg/" + type;
  if (slashes == 1) {
    const auto slash = type.find('/');
    return type.substr(0, slash) + "/msg/" + type.substr(slash + 1);
  }
  if (slashes == 2) return type;
  throw std::invalid_argument(where + ": malformed type name '" + type + "'");
}

// Parses the type token of a field: base type, optional `<=N` string bound, optional array.
void parseTypeToken(const std::string& token, const std::string& own_package,
                    const std::string& where, FieldSpec& field) {
  std::string base = token;
  const auto bracket = token.find('[');
  if (bracket != std::string::npos) {
    if (token.back() != ']')
      throw std::invalid_argument(where + ": unterminated array in '" + token + "'");
    const std::string inside = token.substr(bracket + 1, token.size() - bracket - 2);
    base = token.substr(0, bracket);
    if (inside.empty()) {
      field.array = ArrayKind::kUnbounded;
    } else if (inside.rfind("<=", 0) == 0) {
      field.array = ArrayKind::kBounded;
      field.array_size = parseBound(inside.substr(2), where);
    } else {
      field.array = ArrayKind::kFixed;
      field.array_size = parseBound(inside, where);
    }
  }
  const auto bound = base.find("<=");
  if (bound != std::string::npos) {
    const std::string string_type = base.substr(0, bound);
    if (string_type != "string" && string_type != "wstring") {
      throw std::invalid_argument(where + ": only strings take a '<=' bound, not '" + base + "'");
    }
    field.string_bound = parseBound(base.substr(bound + 2), where);
    base = string_type;
  }
  field.type = isPrimitive(base) ? base : qualify(base, own_package, where);
}

}  // namespace

bool isPrimitive(const std::string& type) { return primitives().count(type) != 0; }

MsgSpec parseMsg(const std::string& type_name, const std::string& text) {
  MsgSpec spec;
  spec.type_name = type_name;
  spec.text = text;
  if (std::count(type_name.begin(), type_name.end(), '/') != 2) {
    throw std::invalid_argument("message type name '" + type_name + "' is not pkg/msg/Name");
  }
  const std::string package = spec.package();
  std::istringstream lines(text);
  std::string raw;
  int line_number = 0;
  while (std::getline(lines, raw)) {
    ++line_number;
    const std::string where = type_name + " line " + std::to_string(line_number);
    const std::string line = trim(raw.substr(0, raw.find('#')));
    if (line.empty()) continue;
    std::istringstream words(line);
    std::string type_token, rest;
    words >> type_token;
    std::getline(words, rest);
    rest = trim(rest);
    const auto equals = rest.find('=');
    if (equals != std::string::npos) {
      ConstantSpec constant{type_token, trim(rest.substr(0, equals)),
                            trim(rest.substr(equals + 1))};
      if (!isPrimitive(type_token) || !isIdentifier(constant.name) || constant.value.empty()) {
        throw std::invalid_argument(where + ": malformed constant '" + line + "'");
      }
      spec.constants.push_back(constant);
      continue;
    }
    FieldSpec field;
    std::istringstream rest_words(rest);
    rest_words >> field.name;
    std::getline(rest_words, field.default_value);  // not hashed; served in descriptions
    field.default_value = trim(field.default_value);
    if (!isIdentifier(field.name)) {
      throw std::invalid_argument(where + ": expected '<type> <name>', got '" + line + "'");
    }
    parseTypeToken(type_token, package, where, field);
    spec.fields.push_back(field);
  }
  if (spec.fields.empty()) {
    spec.fields.push_back(
        {"structure_needs_at_least_one_member", "uint8", ArrayKind::kNone, 0, 0, ""});
  }
  return spec;
}

SrvSpec parseSrv(const std::string& type_name, const std::string& text) {
  std::istringstream lines(text);
  std::string line, request, response;
  bool in_response = false;
  while (std::getline(lines, line)) {
    if (trim(line) == "---") {
      if (in_response) throw std::invalid_argument(type_name + ": more than one '---'");
      in_response = true;
      continue;
    }
    (in_response ? response : request) += line + "\n";
  }
  if (!in_response) throw std::invalid_argument(type_name + ": missing '---' separator");
  SrvSpec srv;
  srv.type_name = type_name;
  srv.text = text;
  srv.request = parseMsg(type_name + "_Request", request);
  srv.response = parseMsg(type_name + "_Response", response);
  return srv;
}

}  // namespace orchard_nav::msgs
