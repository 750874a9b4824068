#include "orchard_nav/parameters/schema.hpp"

#include <cmath>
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

/// A bound of a range, as people write it.
std::string bound(double x) { return number(x, 6); }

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
  }
  return "unknown";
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
  return "\"" + std::get<std::string>(value) + "\"";
}

Value parse(Type type, const std::string& key, const std::string& text) {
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
  }
  throw fail();
}

std::string FieldSpec::refusal(const Value& value) const {
  const bool integer = std::holds_alternative<std::int64_t>(value);
  const bool type_ok =
      (type == Type::kBool && std::holds_alternative<bool>(value)) ||
      (type == Type::kInteger && integer) ||
      (type == Type::kDouble && (integer || std::holds_alternative<double>(value))) ||
      (type == Type::kString && std::holds_alternative<std::string>(value));
  if (!type_ok) return "expected " + expectation();
  if ((type == Type::kInteger || type == Type::kDouble) &&
      !range.contains(detail::asDouble(value))) {
    return "expected " + expectation();
  }
  if (type == Type::kString && !choices.empty()) {
    for (const auto& c : choices) {
      if (c == std::get<std::string>(value)) return "";
    }
    return "expected " + expectation();
  }
  return "";
}

std::string FieldSpec::expectation() const {
  if (!choices.empty()) {
    std::string text = "one of";
    for (const auto& c : choices) text += " " + c;
    return text;
  }
  std::string text = std::string(type == Type::kInteger ? "an " : "a ") + typeName(type);
  if (type == Type::kInteger || type == Type::kDouble) text += " " + range.text();
  return text;
}

namespace detail {

double asDouble(const Value& value) {
  if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
  return std::get<double>(value);
}

}  // namespace detail
}  // namespace orchard_nav::parameters
