#include "cloud_fuzz_input.hpp"

#include <algorithm>
#include <string>

namespace orchard_nav::perception::fuzz {
namespace {

class Reader {
 public:
  Reader(const std::uint8_t* bytes, std::size_t size) : bytes_(bytes), size_(size) {}

  std::uint8_t u8() { return pos_ < size_ ? bytes_[pos_++] : 0; }

  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) {
      v |= static_cast<std::uint32_t>(u8()) << (8 * i);
    }
    return v;
  }

  std::string text(std::size_t n) {
    const std::size_t take = std::min(n, size_ - pos_);
    std::string s(reinterpret_cast<const char*>(bytes_ + pos_), take);
    pos_ += take;
    return s;
  }

  std::vector<std::uint8_t> rest() {
    std::vector<std::uint8_t> r(bytes_ + pos_, bytes_ + size_);
    pos_ = size_;
    return r;
  }

 private:
  const std::uint8_t* bytes_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) {
    out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
}

}  // namespace

PointCloudData parseFuzzInput(const std::uint8_t* bytes, std::size_t size) {
  Reader in(bytes, size);
  PointCloudData cloud;
  cloud.height = in.u32();
  cloud.width = in.u32();
  cloud.point_step = in.u32();
  cloud.row_step = in.u32();
  const std::uint8_t flags = in.u8();
  const int field_count = in.u8() % 17;
  for (int i = 0; i < field_count; ++i) {
    PointFieldData field;
    field.name = in.text(in.u8() % 17);
    field.offset = in.u32();
    field.datatype = in.u8();
    field.count = in.u32();
    cloud.fields.push_back(field);
  }
  cloud.data = in.rest();
  cloud.is_bigendian = (flags & kFlagBigEndian) != 0;
  if ((flags & kFlagConsistentSizes) != 0) {
    cloud.row_step = cloud.width * cloud.point_step;  // wraps like a careless producer's would
    cloud.height = cloud.row_step == 0 ? 0
                                       : static_cast<std::uint32_t>(std::min<std::size_t>(
                                             cloud.data.size() / cloud.row_step, 0xFFFFFFFFU));
  }
  return cloud;
}

std::vector<std::uint8_t> encodeFuzzInput(const PointCloudData& cloud, std::uint8_t flags) {
  std::vector<std::uint8_t> out;
  putU32(out, cloud.height);
  putU32(out, cloud.width);
  putU32(out, cloud.point_step);
  putU32(out, cloud.row_step);
  out.push_back(static_cast<std::uint8_t>(flags | (cloud.is_bigendian ? kFlagBigEndian : 0)));
  const std::size_t fields = std::min<std::size_t>(cloud.fields.size(), 16);
  out.push_back(static_cast<std::uint8_t>(fields));
  for (std::size_t i = 0; i < fields; ++i) {
    const PointFieldData& field = cloud.fields[i];
    const std::string name = field.name.substr(0, 16);
    out.push_back(static_cast<std::uint8_t>(name.size()));
    out.insert(out.end(), name.begin(), name.end());
    putU32(out, field.offset);
    out.push_back(field.datatype);
    putU32(out, field.count);
  }
  out.insert(out.end(), cloud.data.begin(), cloud.data.end());
  return out;
}

}  // namespace orchard_nav::perception::fuzz
