// One schema table per core parameters struct: for every parameter its ROS name, the struct
// member it sets, type, range or choices, unit, a one-line description and whether it may change
// while a node runs. The default is the member's initialiser (read from a default-constructed
// struct), so each parameter is declared once: in the struct (type, default, the why) and in its
// schema row (name, limits, description). The table drives the core's validate(), the node's
// declarations and descriptors (orchard_nav/ros/schema_parameters.hpp), live tuning, the closed
// loop's scenario overrides and the generated tables of docs/parameters.md. Like
// generate_parameter_library's YAML, but a C++ table, so no code is generated; no DDS inside.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace orchard_nav::parameters {

/// A parameter's value as a node serves it: the ROS 2 types bool, integer, double, string and
/// the integer, double and string arrays (rclcpp's byte and bool arrays: no parameter is one).
using Value = std::variant<bool, std::int64_t, double, std::string, std::vector<std::int64_t>,
                           std::vector<double>, std::vector<std::string>>;

enum class Type { kBool, kInteger, kDouble, kString, kIntegerArray, kDoubleArray, kStringArray };
/// "bool", "integer", "double", "string", "integer array", "double array", "string array".
const char* typeName(Type type);
/// Whether values of `type` are numbers (an integer or double, or an array of them).
bool isNumeric(Type type);
/// Whether `type` is one of the array types.
bool isArray(Type type);

/// Whether set_parameters may change a parameter between two cycles of a running node.
enum class Mutability { kReadOnly, kDynamic };

/// The values a number may take: lo <= x (lo < x when lo_open), x <= hi (x < hi when hi_open),
/// every absent bound unlimited; with zero_allowed also exactly 0 ("0 = off"). Never NaN or inf.
struct Range {
  std::optional<double> lo;
  std::optional<double> hi;
  bool lo_open = false;
  bool hi_open = false;
  bool zero_allowed = false;

  bool contains(double x) const;
  /// E.g. "in (0, 5]", ">= 0", "0 or in [0.01, 100]", "finite".
  std::string text() const;
};

/// [lo, hi], (lo, hi], [lo, hi), (lo, hi), >= lo, > lo, any finite value, 0 or [lo, hi].
Range closed(double lo, double hi);
Range openClosed(double lo, double hi);
Range closedOpen(double lo, double hi);
Range open(double lo, double hi);
Range atLeast(double lo);
Range above(double lo);
Range finite();
Range zeroOr(Range range);

/// A parameter value that breaks its schema row or a cross-field rule: which parameter (its
/// ROS name), what was expected and what it was. what() reads
/// "<scope> parameter '<parameter>' must be <expectation> (got <got>)".
class ParameterValueError : public std::invalid_argument {
 public:
  ParameterValueError(const std::string& scope, std::string parameter, std::string expectation,
                      std::string got);
  const std::string& parameter() const { return parameter_; }
  const std::string& expectation() const { return expectation_; }
  const std::string& got() const { return got_; }

 private:
  std::string parameter_;
  std::string expectation_;
  std::string got_;
};

/// The value as text: `0.6`, `500000`, `true`, `"text"`, `[0.0, 1.5]`, `["a", "b"]`.
std::string format(const Value& value);

/// What a schema row says about its parameter, independent of the struct it sets.
struct FieldSpec {
  const char* name;  ///< the ROS parameter name, e.g. "max_speed" or "crop.min_x"
  Type type;
  const char* unit;                  ///< SI unit, e.g. "m/s"; "" for none
  Range range;                       ///< numbers (each element of a number array)
  std::vector<std::string> choices;  ///< strings (each element of a string array), empty = any
  Mutability mutability;
  const char* description;
  std::optional<std::size_t> size;  ///< arrays: the number of elements, absent = any

  bool dynamic() const { return mutability == Mutability::kDynamic; }
  /// Why `value` does not fit this row (wrong type or size, out of range, not a choice), or ""
  /// if it does. An integer fits a double row (an integer array a double array row).
  std::string refusal(const Value& value) const;
  /// The expectation, e.g. "a double in (0, 5]", "one of clipped_p2p pure_pursuit" or
  /// "a double array of 3 elements, each finite".
  std::string expectation() const;
};

/// One row of a schema: the spec and how to read and write the member of `Struct`.
template <class Struct>
struct Field : FieldSpec {
  Value (*get)(const Struct&);
  /// @pre `value` holds this field's type (an integer is also taken for a double).
  void (*set)(Struct&, const Value&);
};

/// A row with the default it has in a default-constructed struct (for tables and file checks).
struct DocumentedField {
  FieldSpec spec;
  Value default_value;
};

/// The schema of one core parameters struct.
template <class Struct>
struct Schema {
  std::string scope;  ///< e.g. "planner", the prefix of the error messages
  std::vector<Field<Struct>> fields;

  /// The row named `name`, or nullptr.
  const Field<Struct>* find(const std::string& name) const {
    for (const auto& field : fields) {
      if (name == field.name) return &field;
    }
    return nullptr;
  }

  /// @throws ParameterValueError for the first field of `values` that its row refuses.
  void validate(const Struct& values) const {
    for (const auto& field : fields) {
      const Value value = field.get(values);
      if (!field.refusal(value).empty()) {
        throw ParameterValueError(scope, field.name, field.expectation(), format(value));
      }
    }
  }

  /// Sets `name` in `values` from a value of the row's type (an integer is taken for a double).
  /// @throws ParameterValueError when `name` is not in the schema or the value does not fit.
  void set(Struct& values, const std::string& name, const Value& value) const {
    const Field<Struct>* field = find(name);
    if (field == nullptr) throw ParameterValueError(scope, name, "a parameter of " + scope, "-");
    if (!field->refusal(value).empty()) {
      throw ParameterValueError(scope, name, field->expectation(), format(value));
    }
    field->set(values, value);
  }

  /// Every row with its default (the value in a default-constructed Struct).
  std::vector<DocumentedField> documented() const {
    const Struct defaults{};
    std::vector<DocumentedField> rows;
    for (const auto& field : fields) rows.push_back({field, field.get(defaults)});
    return rows;
  }

  /// Throws the structured error of a cross-field rule `ok` on parameter `name`.
  void require(bool ok, const std::string& name, const std::string& expectation, double got) const {
    if (!ok) throw ParameterValueError(scope, name, expectation, format(Value(got)));
  }
};

/// Parses `text` (a scenario override, `-p` style) as a value of `type`; an array is written
/// `[a, b, c]` (elements without commas).
/// @throws std::invalid_argument naming `key` when it is not one.
Value parse(Type type, const std::string& key, const std::string& text);

namespace detail {

template <class T>
struct MemberOf;
template <class C, class M>
struct MemberOf<M C::*> {
  using Class = C;
};

/// p.*First.*Rest...: the member a chain of member pointers names (e.g. crop, then min_x).
template <auto First, auto... Rest>
struct MemberPath {
  using Owner = typename MemberOf<decltype(First)>::Class;
  static auto& in(Owner& p) { return ((p.*First).*....*Rest); }
  static const auto& in(const Owner& p) { return ((p.*First).*....*Rest); }
};

template <class T>
constexpr Type typeOf() {
  if constexpr (std::is_same_v<T, bool>) {
    return Type::kBool;
  } else if constexpr (std::is_integral_v<T>) {
    return Type::kInteger;
  } else if constexpr (std::is_floating_point_v<T>) {
    return Type::kDouble;
  } else if constexpr (std::is_same_v<T, std::vector<std::int64_t>>) {
    return Type::kIntegerArray;
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    return Type::kDoubleArray;
  } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
    return Type::kStringArray;
  } else {
    static_assert(std::is_same_v<T, std::string>,
                  "a parameter is bool, integer, double, string or an array of int64, double or "
                  "string");
    return Type::kString;
  }
}

double asDouble(const Value& value);
/// The double array of a double or integer array value.
std::vector<double> asDoubles(const Value& value);

}  // namespace detail

/// The row of the member p.*Path... (one pointer, or a chain into a nested struct).
template <auto... Path>
Field<typename detail::MemberPath<Path...>::Owner> field(const char* name, const char* unit,
                                                         Range range, Mutability mutability,
                                                         const char* description) {
  using M = detail::MemberPath<Path...>;
  using Owner = typename M::Owner;
  using T = std::decay_t<decltype(M::in(std::declval<Owner&>()))>;
  constexpr Type type = detail::typeOf<T>();
  Field<Owner> row{
      {name, type, unit, range, {}, mutability, description, std::nullopt}, nullptr, nullptr};
  row.get = [](const Owner& p) -> Value {
    const T& x = M::in(p);
    if constexpr (type == Type::kInteger) {
      return static_cast<std::int64_t>(x);
    } else if constexpr (type == Type::kDouble) {
      return static_cast<double>(x);
    } else {
      return x;
    }
  };
  row.set = [](Owner& p, const Value& v) {
    if constexpr (type == Type::kInteger) {
      M::in(p) = static_cast<T>(std::get<std::int64_t>(v));
    } else if constexpr (type == Type::kDouble) {
      M::in(p) = static_cast<T>(detail::asDouble(v));
    } else if constexpr (type == Type::kDoubleArray) {
      M::in(p) = detail::asDoubles(v);
    } else {
      M::in(p) = std::get<T>(v);
    }
  };
  return row;
}

/// The row of an array member of `size` elements (absent: any number), each in `each` (numbers).
template <auto... Path>
Field<typename detail::MemberPath<Path...>::Owner> array(const char* name, const char* unit,
                                                         Range each,
                                                         std::optional<std::size_t> size,
                                                         Mutability mutability,
                                                         const char* description) {
  auto row = field<Path...>(name, unit, each, mutability, description);
  row.size = size;
  return row;
}

/// The row of a string (or string array) member restricted to `choices` (empty: any string).
template <auto... Path>
Field<typename detail::MemberPath<Path...>::Owner> choice(const char* name,
                                                          std::vector<std::string> choices,
                                                          Mutability mutability,
                                                          const char* description) {
  auto row = field<Path...>(name, "", Range{}, mutability, description);
  row.choices = std::move(choices);
  return row;
}

}  // namespace orchard_nav::parameters
