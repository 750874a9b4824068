// Validating reader of sensor_msgs/PointCloud2 (as orchard_nav::PointCloudData) into xyz points.
//
// Fields are found by name in any order; x, y and z may each be any PointField datatype
// (INT8 ... FLOAT64); any extra fields (Ouster's intensity, t, reflectivity, ring, ambient,
// range, ...) are checked for consistency but not read. Organised (height > 1) and unorganised
// clouds are read alike; non-finite points (NaN holes of an organised scan) are skipped.
// The whole layout is validated BEFORE any byte is read, with 64-bit size arithmetic, so a
// malformed or hostile message is rejected with a reason and never causes a read past `data`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "orchard_nav/geometry/point_cloud_data.hpp"
#include "orchard_nav/perception/point3f.hpp"

namespace orchard_nav::perception {

/// Why a cloud was rejected. kNone means it was decoded.
enum class DecodeError {
  kNone = 0,
  kMissingField,      ///< no field named x, y or z (or its count is 0)
  kDuplicateField,    ///< x, y or z appears more than once
  kUnknownDatatype,   ///< a field's datatype is not one of PointField's 1..8
  kFieldOutOfBounds,  ///< offset + size(datatype) * count > point_step for some field
  kRowStepMismatch,   ///< row_step != width * point_step
  kDataSizeMismatch,  ///< data.size() != height * row_step
  kBigEndian,         ///< is_bigendian is set; this reader does not byte-swap
  kTooManyPoints,     ///< width * height exceeds DecodeLimits::max_points
};

/// Short stable name of an error ("missing_field", ...), for counters and log keys.
const char* toString(DecodeError error);

/// Limits applied before reading.
struct DecodeLimits {
  /// Largest accepted width * height (points, including NaN holes). Default 4,194,304 (a
  /// 128 x 2048 Ouster frame is 262,144). Range [1, 2^31]. Bounds the work and memory one
  /// message can cause.
  std::uint64_t max_points = 4'194'304;
};

/// The outcome of decoding one cloud.
struct DecodeResult {
  DecodeError error = DecodeError::kNone;
  /// Human-readable reason naming the field or sizes involved; empty when decoded.
  std::string message;
  /// Finite points in the cloud's own frame (`frame_id`), in row-major order.
  std::vector<Point3f> points;
  /// Points skipped because x, y or z was NaN or infinite (or a FLOAT64 beyond float range).
  std::size_t non_finite = 0;

  bool ok() const { return error == DecodeError::kNone; }
};

/// The point bytes of a cloud, borrowed: lets a node read the data of its middleware's message
/// in place instead of copying a 6 MB scan into PointCloudData::data.
struct PointBytes {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

/// The bytes of cloud.data.
inline PointBytes pointBytes(const PointCloudData& cloud) {
  return PointBytes{cloud.data.data(), cloud.data.size()};
}

/// Size in bytes of one element of a PointField datatype, or 0 when the datatype is unknown.
std::size_t datatypeSize(std::uint8_t datatype);

/// Checks the layout of `cloud` only (no point is read). Returns kNone when decodeXyz would
/// read it safely; otherwise the first problem found, with its message in `message`.
DecodeError validateLayout(const PointCloudData& cloud, const DecodeLimits& limits,
                           std::string* message);

/// Decodes the finite xyz points of `cloud`.
/// @pre none: every input is accepted; a malformed one yields !ok() and no points.
DecodeResult decodeXyz(const PointCloudData& cloud, const DecodeLimits& limits = {});

/// As decodeXyz, but reuses `result`'s point storage (no allocation once warmed up).
void decodeXyzInto(const PointCloudData& cloud, const DecodeLimits& limits, DecodeResult& result);

}  // namespace orchard_nav::perception
