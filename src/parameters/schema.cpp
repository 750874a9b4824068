#include "orchard_nav/parameters/schema.hpp"

#include <cmath>
#include <optional>
#include <sstream>

namespace orchard_nav::parameters {
namespace {

/// `x` with `digits` significant digits, shortest form (`0.5`, `1e+09`, `3.14159`).
std::string number(double x, int digits) {
  std::ostringstream text;
  text.precision(digits);
  text << x;
  return text.str();
}

/// A bound of a range, as people write it: 6 significant digits (`0.01`, `3.14159`), but an
/// integer exactly in its shortest form (`1e+09`, and `268435456`, not `2.68435e+08`).
std::string bound(double x) {
  if (x != std::floor(x) || std::abs(x) >= 1e15) return number(x, 6);
  for (int digits = 6; digits < 16; ++digits) {
    const std::string text = number(x, digits);
    if (std::stod(text) == x) return text;
  }
  return number(x, 16);
}

/// `[a, b]`, each element as format() writes it.
template <class T>
std::string list(const std::vector<T>& elements) {
  std::string text = "[";
  for (const T& element : elements) text += (text.size() > 1 ? ", " : "") + format(Value(element));
  return text + "]";
}

}  // namespace

const char* typeName(Type type) {
  switch (type) {
    case Type::kBool:
      return "bool";
    case Type::kInteger:
      return "integer";
    case Type::kDouble:
      return "double";
    case Type::kString:
      return "string";
    case Type::kIntegerArray:
      return "integer array";
    case Type::kDoubleArray:
      return "double array";
    case Type::kStringArray:
      return "string array";
  }
  return "unknown";
}

bool isNumeric(Type type) {
  return type == Type::kInteger || type == Type::kDouble || type == Type::kIntegerArray ||
         type == Type::kDoubleArray;
}

bool isArray(Type type) {
  return type == Type::kIntegerArray || type == Type::kDoubleArray || type == Type::kStringArray;
}

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (zero_allowed && x == 0.0) return true;
  if (lo && (lo_open ? !(x > *lo) : !(x >= *lo))) return false;
  if (hi && (hi_open ? !(x < *hi) : !(x <= *hi))) return false;
  return true;
}

std::string Range::text() const {
  std::string text;
  if (lo && hi) {
    text = std::string("in ") + (lo_open ? "(" : "[") + bound(*lo) + ", " + bound(*hi) +
           (hi_open ? ")" : "]");
  } else if (lo) {
    text = (lo_open ? "> " : ">= ") + bound(*lo);
  } else if (hi) {
    text = (hi_open ? "< " : "<= ") + bound(*hi);
  } else {
    text = "finite";
  }
  return zero_allowed ? "0 or " + text : text;
}

Range closed(double lo, double hi) { return Range{lo, hi, false, false, false}; }
Range openClosed(double lo, double hi) { return Range{lo, hi, true, false, false}; }
Range closedOpen(double lo, double hi) { return Range{lo, hi, false, true, false}; }
Range open(double lo, double hi) { return Range{lo, hi, true, true, false}; }
Range atLeast(double lo) { return Range{lo, std::nullopt, false, false, false}; }
Range above(double lo) { return Range{lo, std::nullopt, true, false, false}; }
Range finite() { return Range{}; }
Range zeroOr(Range range) {
  range.zero_allowed = true;
  return range;
}

ParameterValueError::ParameterValueError(const std::string& scope, std::string parameter,
                                         std::string expectation, std::string got)
    : std::invalid_argument(scope + " parameter '" + parameter + "' must be " + expectation +
                            " (got " + got + ")"),
      parameter_(std::move(parameter)),
      expectation_(std::move(expectation)),
      got_(std::move(got)) {}

std::string format(const Value& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&value)) {
    std::string text = number(*d, 15);
    // A double reads as one (`1.0`, not `1`), as YAML and ros2 param print it.
    if (text.find_first_of(".en") == std::string::npos) text += ".0";
    return text;
  }
  if (const auto* s = std::get_if<std::string>(&value)) return "\"" + *s + "\"";
  if (const auto* is = std::get_if<std::vector<std::int64_t>>(&value)) return list(*is);
  if (const auto* xs = std::get_if<std::vector<double>>(&value)) return list(*xs);
  return list(std::get<std::vector<std::string>>(value));
}

namespace {

/// The elements of `[a, b, c]` (spaces around each trimmed); nullopt when not bracketed.
std::optional<std::vector<std::string>> splitArray(const std::string& text) {
  const auto first = text.find_first_not_of(' ');
  const auto last = text.find_last_not_of(' ');
  if (first == std::string::npos || text[first] != '[' || text[last] != ']') return std::nullopt;
  const std::string inner = text.substr(first + 1, last - first - 1);
  std::vector<std::string> elements;
  if (inner.find_first_not_of(' ') == std::string::npos) return elements;
  std::size_t begin = 0;
  while (true) {
    const auto comma = inner.find(',', begin);
    std::string element = inner.substr(begin, comma == std::string::npos ? comma : comma - begin);
    const auto b = element.find_first_not_of(' ');
    const auto e = element.find_last_not_of(' ');
    elements.push_back(b == std::string::npos ? "" : element.substr(b, e - b + 1));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return elements;
}

Type elementType(Type type) {
  switch (type) {
    case Type::kIntegerArray:
      return Type::kInteger;
    case Type::kDoubleArray:
      return Type::kDouble;
    case Type::kStringArray:
      return Type::kString;
    default:
      return type;
  }
}

}  // namespace

Value parse(Type type, const std::string& key, const std::string& text) {
  if (isArray(type)) {
    const auto elements = splitArray(text);
    if (!elements) {
      throw std::invalid_argument(key + ": expected " +
                                  (type == Type::kIntegerArray ? "an " : "a ") + typeName(type) +
                                  " [a, b, ...], got '" + text + "'");
    }
    std::vector<Value> parsed;
    for (const auto& element : *elements) parsed.push_back(parse(elementType(type), key, element));
    if (type == Type::kStringArray) {
      std::vector<std::string> out;
      for (const auto& v : parsed) out.push_back(std::get<std::string>(v));
      return out;
    }
    if (type == Type::kIntegerArray) {
      std::vector<std::int64_t> out;
      for (const auto& v : parsed) out.push_back(std::get<std::int64_t>(v));
      return out;
    }
    std::vector<double> out;
    for (const auto& v : parsed) out.push_back(std::get<double>(v));
    return out;
  }
  const auto fail = [&]() {
    return std::invalid_argument(key + ": expected " + (type == Type::kInteger ? "an " : "a ") +
                                 typeName(type) + ", got '" + text + "'");
  };
  switch (type) {
    case Type::kBool:
      if (text == "true") return true;
      if (text == "false") return false;
      throw fail();
    case Type::kInteger:
    case Type::kDouble: {
      std::size_t used = 0;
      double x = 0.0;
      try {
        x = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != text.size()) throw fail();
      if (type == Type::kDouble) return x;
      if (x != std::floor(x) || std::abs(x) > 9.0e18) throw fail();
      return static_cast<std::int64_t>(x);
    }
    case Type::kString:
      return text;
    default:
      break;
  }
  throw fail();
}

std::string FieldSpec::refusal(const Value& value) const {
  const bool integer = std::holds_alternative<std::int64_t>(value);
  const bool integers = std::holds_alternative<std::vector<std::int64_t>>(value);
  const bool type_ok =
      (type == Type::kBool && std::holds_alternative<bool>(value)) ||
      (type == Type::kInteger && integer) ||
      (type == Type::kDouble && (integer || std::holds_alternative<double>(value))) ||
      (type == Type::kString && std::holds_alternative<std::string>(value)) ||
      (type == Type::kIntegerArray && integers) ||
      (type == Type::kDoubleArray &&
       (integers || std::holds_alternative<std::vector<double>>(value))) ||
      (type == Type::kStringArray && std::holds_alternative<std::vector<std::string>>(value));
  if (!type_ok) return "expected " + expectation();
  const auto chosen = [this](const std::string& s) {
    if (choices.empty()) return true;
    for (const auto& c : choices) {
      if (c == s) return true;
    }
    return false;
  };
  if (type == Type::kInteger || type == Type::kDouble) {
    if (!range.contains(detail::asDouble(value))) return "expected " + expectation();
  } else if (type == Type::kString) {
    if (!chosen(std::get<std::string>(value))) return "expected " + expectation();
  } else if (type == Type::kIntegerArray || type == Type::kDoubleArray) {
    const std::vector<double> xs = detail::asDoubles(value);
    if (size && xs.size() != *size) return "expected " + expectation();
    for (double x : xs) {
      if (!range.contains(x)) return "expected " + expectation();
    }
  } else if (type == Type::kStringArray) {
    const auto& strings = std::get<std::vector<std::string>>(value);
    if (size && strings.size() != *size) return "expected " + expectation();
    for (const auto& s : strings) {
      if (!chosen(s)) return "expected " + expectation();
    }
  }
  return "";
}

std::string FieldSpec::expectation() const {
  if (!choices.empty() && type == Type::kString) {
    std::string text = "one of";
    for (const auto& c : choices) text += " " + c;
    return text;
  }
  const bool an = type == Type::kInteger || type == Type::kIntegerArray;
  std::string text = std::string(an ? "an " : "a ") + typeName(type);
  if (isArray(type)) {
    if (size) text += " of " + std::to_string(*size) + " elements";
    if (isNumeric(type)) text += ", each " + range.text();
    if (!choices.empty()) {
      text += ", each one of";
      for (const auto& c : choices) text += " " + c;
    }
  } else if (isNumeric(type)) {
    text += " " + range.text();
  }
  return text;
}

namespace detail {

double asDouble(const Value& value) {
  if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
  return std::get<double>(value);
}

std::vector<double> asDoubles(const Value& value) {
  if (const auto* is = std::get_if<std::vector<std::int64_t>>(&value)) {
    return std::vector<double>(is->begin(), is->end());
  }
  return std::get<std::vector<double>>(value);
}

}  // namespace detail
}  // namespace orchard_nav::parameters
