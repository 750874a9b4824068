#include "orchard_nav/perception/cloud_decoder.hpp"

#include <limits>
#include <sstream>

#include "xyz_reader.hpp"

namespace orchard_nav::perception {
namespace {

DecodeError fail(DecodeError error, const std::string& text, std::string* message) {
  if (message != nullptr) {
    *message = text;
  }
  return error;
}

DecodeError findXyz(const PointCloudData& cloud, detail::XyzLayout& layout, std::string* message) {
  static constexpr const char* kNames[3] = {"x", "y", "z"};
  bool found[3] = {false, false, false};
  for (const PointFieldData& field : cloud.fields) {
    for (int axis = 0; axis < 3; ++axis) {
      if (field.name != kNames[axis]) {
        continue;
      }
      if (found[axis]) {
        return fail(DecodeError::kDuplicateField,
                    std::string("field '") + kNames[axis] + "' appears more than once", message);
      }
      if (field.count == 0) {
        return fail(DecodeError::kMissingField,
                    std::string("field '") + kNames[axis] + "' has count 0", message);
      }
      found[axis] = true;
      layout.offset[axis] = field.offset;
      layout.datatype[axis] = field.datatype;
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (!found[axis]) {
      return fail(DecodeError::kMissingField, std::string("no field named '") + kNames[axis] + "'",
                  message);
    }
  }
  return DecodeError::kNone;
}

}  // namespace

namespace detail {

double readAsDouble(const std::uint8_t* p, std::uint8_t datatype) {
  switch (datatype) {
    case PointFieldData::kInt8:
      return loadUnaligned<std::int8_t>(p);
    case PointFieldData::kUint8:
      return loadUnaligned<std::uint8_t>(p);
    case PointFieldData::kInt16:
      return loadUnaligned<std::int16_t>(p);
    case PointFieldData::kUint16:
      return loadUnaligned<std::uint16_t>(p);
    case PointFieldData::kInt32:
      return loadUnaligned<std::int32_t>(p);
    case PointFieldData::kUint32:
      return loadUnaligned<std::uint32_t>(p);
    case PointFieldData::kFloat32:
      return loadUnaligned<float>(p);
    case PointFieldData::kFloat64:
      return loadUnaligned<double>(p);
    default:
      return std::numeric_limits<double>::quiet_NaN();  // unreachable after validation
  }
}

DecodeError validateAndFindXyz(const PointCloudData& cloud, PointBytes bytes,
                               const DecodeLimits& limits, XyzLayout& layout,
                               std::string* message) {
  if (cloud.is_bigendian) {
    return fail(DecodeError::kBigEndian, "is_bigendian is set; big-endian data is not swapped",
                message);
  }
  // Every product below is formed from 32-bit factors in 64 bits, so none can overflow.
  const std::uint64_t num_points =
      static_cast<std::uint64_t>(cloud.width) * static_cast<std::uint64_t>(cloud.height);
  if (num_points > limits.max_points) {
    std::ostringstream text;
    text << "width*height = " << cloud.width << "*" << cloud.height << " = " << num_points
         << " exceeds the limit of " << limits.max_points << " points";
    return fail(DecodeError::kTooManyPoints, text.str(), message);
  }
  for (const PointFieldData& field : cloud.fields) {
    const std::size_t size = datatypeSize(field.datatype);
    if (size == 0) {
      std::ostringstream text;
      text << "field '" << field.name << "' has unknown datatype "
           << static_cast<int>(field.datatype);
      return fail(DecodeError::kUnknownDatatype, text.str(), message);
    }
    const std::uint64_t end =
        static_cast<std::uint64_t>(field.offset) + static_cast<std::uint64_t>(size) * field.count;
    if (end > cloud.point_step) {
      std::ostringstream text;
      text << "field '" << field.name << "' ends at byte " << end << " (offset " << field.offset
           << " + " << size << "*" << field.count << ") past point_step " << cloud.point_step;
      return fail(DecodeError::kFieldOutOfBounds, text.str(), message);
    }
  }
  const DecodeError xyz = findXyz(cloud, layout, message);
  if (xyz != DecodeError::kNone) {
    return xyz;
  }
  const std::uint64_t expected_row_step =
      static_cast<std::uint64_t>(cloud.width) * static_cast<std::uint64_t>(cloud.point_step);
  if (cloud.row_step != expected_row_step) {
    std::ostringstream text;
    text << "row_step " << cloud.row_step << " != width*point_step = " << cloud.width << "*"
         << cloud.point_step << " = " << expected_row_step;
    return fail(DecodeError::kRowStepMismatch, text.str(), message);
  }
  const std::uint64_t expected_data =
      static_cast<std::uint64_t>(cloud.height) * static_cast<std::uint64_t>(cloud.row_step);
  if (static_cast<std::uint64_t>(bytes.size) != expected_data) {
    std::ostringstream text;
    text << "data holds " << bytes.size << " bytes but height*row_step = " << cloud.height << "*"
         << cloud.row_step << " = " << expected_data;
    return fail(DecodeError::kDataSizeMismatch, text.str(), message);
  }
  return DecodeError::kNone;
}

}  // namespace detail

const char* toString(DecodeError error) {
  switch (error) {
    case DecodeError::kNone:
      return "none";
    case DecodeError::kMissingField:
      return "missing_field";
    case DecodeError::kDuplicateField:
      return "duplicate_field";
    case DecodeError::kUnknownDatatype:
      return "unknown_datatype";
    case DecodeError::kFieldOutOfBounds:
      return "field_out_of_bounds";
    case DecodeError::kRowStepMismatch:
      return "row_step_mismatch";
    case DecodeError::kDataSizeMismatch:
      return "data_size_mismatch";
    case DecodeError::kBigEndian:
      return "big_endian";
    case DecodeError::kTooManyPoints:
      return "too_many_points";
  }
  return "unknown";
}

std::size_t datatypeSize(std::uint8_t datatype) {
  switch (datatype) {
    case PointFieldData::kInt8:
    case PointFieldData::kUint8:
      return 1;
    case PointFieldData::kInt16:
    case PointFieldData::kUint16:
      return 2;
    case PointFieldData::kInt32:
    case PointFieldData::kUint32:
    case PointFieldData::kFloat32:
      return 4;
    case PointFieldData::kFloat64:
      return 8;
    default:
      return 0;
  }
}

DecodeError validateLayout(const PointCloudData& cloud, const DecodeLimits& limits,
                           std::string* message) {
  detail::XyzLayout layout;
  return detail::validateAndFindXyz(cloud, pointBytes(cloud), limits, layout, message);
}

void decodeXyzInto(const PointCloudData& cloud, const DecodeLimits& limits, DecodeResult& result) {
  result.points.clear();
  result.message.clear();
  result.non_finite = 0;
  detail::XyzLayout layout;
  result.error =
      detail::validateAndFindXyz(cloud, pointBytes(cloud), limits, layout, &result.message);
  if (result.error != DecodeError::kNone) {
    return;
  }
  result.points.reserve(static_cast<std::size_t>(static_cast<std::uint64_t>(cloud.width) *
                                                 static_cast<std::uint64_t>(cloud.height)));
  result.non_finite = detail::forEachFiniteXyz(
      cloud, pointBytes(cloud), layout, [&](const Point3f& p) { result.points.push_back(p); });
}

DecodeResult decodeXyz(const PointCloudData& cloud, const DecodeLimits& limits) {
  DecodeResult result;
  decodeXyzInto(cloud, limits, result);
  return result;
}

}  // namespace orchard_nav::perception
