#include "orchard_nav/bridge/cdr_check.hpp"

#include <map>
#include <stdexcept>

namespace orchard_nav::bridge {

namespace {

/// Size (and alignment) of a primitive, 0 for string / wstring.
std::size_t primitiveSize(const std::string& type) {
  static const std::map<std::string, std::size_t> kSizes = {
      {"bool", 1},   {"byte", 1},  {"char", 1},    {"uint8", 1},  {"int8", 1},
      {"uint16", 2}, {"int16", 2}, {"uint32", 4},  {"int32", 4},  {"float32", 4},
      {"uint64", 8}, {"int64", 8}, {"float64", 8}, {"string", 0}, {"wstring", 0}};
  const auto it = kSizes.find(type);
  if (it == kSizes.end()) throw std::out_of_range("cdrProblem: unknown primitive " + type);
  return it->second;
}

/// A failed check, with the path of the field where it failed.
struct Malformed {
  std::string what;
};

class Walker {
 public:
  Walker(const msgs::TypeRegistry& types, const std::uint8_t* data, std::size_t size)
      : types_(types), data_(data), size_(size), little_(data[1] == 1) {}

  void message(const std::string& type, const std::string& path) {
    for (const msgs::FieldSpec& f : types_.message(type).fields) {
      field(f, path.empty() ? f.name : path + "." + f.name);
    }
  }

  void finish() const {
    if (size_ - at_ > 3) {
      throw Malformed{std::to_string(size_ - at_) + " bytes left after the message (at byte " +
                      std::to_string(at_) + " of " + std::to_string(size_) + ")"};
    }
  }

 private:
  void field(const msgs::FieldSpec& f, const std::string& path) {
    if (f.array == msgs::ArrayKind::kNone) {
      element(f, path);
      return;
    }
    std::size_t count = f.array_size;
    if (f.array != msgs::ArrayKind::kFixed) {
      count = u32(path + " (sequence length)");
      if (f.array == msgs::ArrayKind::kBounded && count > f.array_size) {
        throw Malformed{path + ": " + std::to_string(count) + " elements, bound is " +
                        std::to_string(f.array_size)};
      }
      // Every element takes at least one byte: a count past the end cannot be right.
      if (count > size_ - at_) {
        throw Malformed{path + ": " + std::to_string(count) + " elements in " +
                        std::to_string(size_ - at_) + " remaining bytes"};
      }
    }
    if (!f.isNested() && primitiveSize(f.type) > 0) {
      const std::size_t n = primitiveSize(f.type);
      if (count == 0) return;
      align(n);
      need(count * n, path);
      at_ += count * n;
      return;
    }
    for (std::size_t i = 0; i < count; ++i) element(f, path + "[" + std::to_string(i) + "]");
  }

  void element(const msgs::FieldSpec& f, const std::string& path) {
    if (f.isNested()) {
      message(f.type, path);
      return;
    }
    const std::size_t n = primitiveSize(f.type);
    if (n > 0) {
      align(n);
      need(n, path);
      at_ += n;
      return;
    }
    if (f.type == "wstring") throw Malformed{path + ": wstring is not supported"};
    const std::size_t length = u32(path + " (string length)");
    if (length == 0) throw Malformed{path + ": string length 0 (it counts the terminating NUL)"};
    need(length, path);
    if (data_[at_ + length - 1] != 0) throw Malformed{path + ": string is not NUL-terminated"};
    if (f.string_bound > 0 && length - 1 > f.string_bound) {
      throw Malformed{path + ": string of " + std::to_string(length - 1) + " bytes, bound is " +
                      std::to_string(f.string_bound)};
    }
    at_ += length;
  }

  std::uint32_t u32(const std::string& path) {
    align(4);
    need(4, path);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t byte = data_[at_ + static_cast<std::size_t>(little_ ? i : 3 - i)];
      v |= byte << (8 * i);
    }
    at_ += 4;
    return v;
  }

  void align(std::size_t n) {
    const std::size_t body = at_ - 4;
    at_ += (n - body % n) % n;
  }

  void need(std::size_t n, const std::string& path) const {
    if (at_ > size_ || size_ - at_ < n) {
      throw Malformed{path + ": message ends at byte " + std::to_string(size_)};
    }
  }

  const msgs::TypeRegistry& types_;
  const std::uint8_t* data_;
  std::size_t size_;
  bool little_;
  std::size_t at_ = 4;
};

}  // namespace

std::string cdrProblem(const msgs::TypeRegistry& types, const std::string& type_name,
                       const std::uint8_t* data, std::size_t size) {
  types.message(type_name);  // std::out_of_range for an unknown type, before any byte is read
  if (size < 4) return "shorter than the 4-byte encapsulation header";
  if (data[0] != 0 || data[1] > 1) {
    return "encapsulation header is not XCDR1 (expected 00 00 or 00 01)";
  }
  try {
    Walker w(types, data, size);
    w.message(type_name, "");
    w.finish();
  } catch (const Malformed& m) {
    return m.what;
  }
  return {};
}

}  // namespace orchard_nav::bridge
