// `ros2 param dump` re-implemented from ros2param's dump verb (Jazzy), for the test that loads
// a dump back with --params-file.
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>

#include "parameter_test_support.hpp"

namespace orchard_nav::test {

// `ros2 param dump`, re-implemented from ros2param's dump verb (Jazzy): list, get, then
// yaml.dump({fq_name: {'ros__parameters': nested}}, default_flow_style=False), where dotted names
// nest as maps, keys are sorted (PyYAML's default), lists are block sequences not indented under
// their key, floats are Python's repr (with ".0" inserted before an exponent without a point).
inline std::string pythonFloat(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  char buf[64];
  const auto end =
      std::to_chars(buf, buf + sizeof(buf), std::abs(x), std::chars_format::scientific).ptr;
  const std::string sci(buf, end);  // shortest round trip: "d.ddde+XX"
  const auto e = sci.find('e');
  std::string digits = sci.substr(0, e);
  digits.erase(std::remove(digits.begin(), digits.end(), '.'), digits.end());
  const int exponent = std::stoi(sci.substr(e + 1));
  std::string out;
  if (exponent >= -4 && exponent < 16) {  // Python's repr switches to exponents outside this
    if (exponent >= 0) {
      if (digits.size() < static_cast<std::size_t>(exponent + 1)) digits.resize(exponent + 1, '0');
      out = digits.substr(0, exponent + 1) + "." + digits.substr(exponent + 1);
      if (out.back() == '.') out += "0";
    } else {
      out = "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
    }
  } else {
    char exp[16];
    std::snprintf(exp, sizeof(exp), "e%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
    out = digits.substr(0, 1) + "." + (digits.size() > 1 ? digits.substr(1) : "0") + exp;
  }
  return (x < 0 ? "-" : "") + out;
}

inline std::string pythonYamlScalar(const msg::ParameterValue& v) {
  switch (v.type()) {
    case kBool:
      return v.bool_value() ? "true" : "false";
    case kInteger:
      return std::to_string(v.integer_value());
    case kDouble:
      return pythonFloat(v.double_value());
    default: {
      const std::string& s = v.string_value();  // our strings are frame ids and mode names
      return s.empty() ? "''" : s;
    }
  }
}

struct DumpTree {
  std::map<std::string, DumpTree> children;
  std::optional<msg::ParameterValue> value;
};

inline void writeDump(const std::map<std::string, DumpTree>& level, int indent, std::ostream& out) {
  for (const auto& [key, node] : level) {  // std::map: sorted, as sort_keys=True
    out << std::string(indent, ' ') << key << ":";
    if (!node.value) {
      out << "\n";
      writeDump(node.children, indent + 2, out);
      continue;
    }
    const msg::ParameterValue& v = *node.value;
    const auto list = [&](const auto& items, auto format) {
      if (items.empty()) {
        out << " []\n";
        return;
      }
      out << "\n";
      for (const auto& item : items)
        out << std::string(indent, ' ') << "- " << format(item) << "\n";
    };
    if (v.type() == 7) {
      list(v.integer_array_value(), [](std::int64_t i) { return std::to_string(i); });
    } else if (v.type() == 8) {
      list(v.double_array_value(), [](double d) { return pythonFloat(d); });
    } else if (v.type() == 9) {
      list(v.string_array_value(), [](const std::string& t) { return t; });
    } else {
      out << " " << pythonYamlScalar(v) << "\n";
    }
  }
}

/// The YAML `ros2 param dump <fq_name>` prints for `values`.
inline std::string ros2ParamDump(const std::string& fq_name,
                                 const std::map<std::string, msg::ParameterValue>& values) {
  DumpTree root;
  for (const auto& [name, value] : values) {
    DumpTree* node = &root;
    std::size_t start = 0;
    for (std::size_t dot; (dot = name.find('.', start)) != std::string::npos; start = dot + 1) {
      node = &node->children[name.substr(start, dot - start)];
    }
    node->children[name.substr(start)].value = value;
  }
  std::ostringstream out;
  out << fq_name << ":\n  ros__parameters:\n";
  writeDump(root.children, 4, out);
  return out.str();
}

}  // namespace orchard_nav::test
