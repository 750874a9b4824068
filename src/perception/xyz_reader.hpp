// The decoder's validated point reader, private to the perception library, so that the
// pipeline can filter each point as it is read (no intermediate cloud) while the validation
// stays the one of cloud_decoder.hpp.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "orchard_nav/geometry/point_cloud_data.hpp"
#include "orchard_nav/perception/cloud_decoder.hpp"
#include "orchard_nav/perception/point3f.hpp"

namespace orchard_nav::perception::detail {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "the decoder reads little-endian clouds in place and assumes a little-endian host");

/// Where x, y and z are in a point, as found by validateAndFindXyz.
struct XyzLayout {
  std::uint32_t offset[3] = {0, 0, 0};
  std::uint8_t datatype[3] = {0, 0, 0};
};

/// validateLayout (cloud_decoder.hpp) of `cloud` with its points in `bytes` (cloud.data is
/// not read), also returning the layout of x, y and z.
DecodeError validateAndFindXyz(const PointCloudData& cloud, PointBytes bytes,
                               const DecodeLimits& limits, XyzLayout& layout, std::string* message);

template <typename T>
T loadUnaligned(const std::uint8_t* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  return value;
}

/// One element as double (every integer type is exactly representable); NaN for an unknown
/// datatype (unreachable after validation).
double readAsDouble(const std::uint8_t* p, std::uint8_t datatype);

/// Converting a double beyond float's range to float is undefined behaviour, so such values
/// are treated like non-finite ones.
inline bool toFiniteFloat(double v, float& out) {
  if (!std::isfinite(v) || std::fabs(v) > static_cast<double>(std::numeric_limits<float>::max())) {
    return false;
  }
  out = static_cast<float>(v);
  return true;
}

/// Calls sink(point) for every finite point of `cloud` (its points in `bytes`) in row-major
/// order and returns the number of non-finite points skipped.
/// @pre validateAndFindXyz(cloud, bytes, ..., layout, ...) returned kNone: it proves that point
/// i's bytes [i*point_step, (i+1)*point_step) lie inside `bytes` for i < width*height.
template <typename Sink>
std::size_t forEachFiniteXyz(const PointCloudData& cloud, PointBytes bytes, const XyzLayout& layout,
                             Sink&& sink) {
  const auto num_points = static_cast<std::size_t>(static_cast<std::uint64_t>(cloud.width) *
                                                   static_cast<std::uint64_t>(cloud.height));
  const std::uint8_t* base = bytes.data;
  std::size_t non_finite = 0;
  const bool all_float32 = layout.datatype[0] == PointFieldData::kFloat32 &&
                           layout.datatype[1] == PointFieldData::kFloat32 &&
                           layout.datatype[2] == PointFieldData::kFloat32;
  if (all_float32) {  // the usual case: no per-field dispatch
    for (std::size_t i = 0; i < num_points; ++i) {
      const std::uint8_t* point = base + i * cloud.point_step;
      const Point3f p{loadUnaligned<float>(point + layout.offset[0]),
                      loadUnaligned<float>(point + layout.offset[1]),
                      loadUnaligned<float>(point + layout.offset[2])};
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
        sink(p);
      } else {
        ++non_finite;
      }
    }
    return non_finite;
  }
  for (std::size_t i = 0; i < num_points; ++i) {
    const std::uint8_t* point = base + i * cloud.point_step;
    Point3f p;
    if (toFiniteFloat(readAsDouble(point + layout.offset[0], layout.datatype[0]), p.x) &&
        toFiniteFloat(readAsDouble(point + layout.offset[1], layout.datatype[1]), p.y) &&
        toFiniteFloat(readAsDouble(point + layout.offset[2], layout.datatype[2]), p.z)) {
      sink(p);
    } else {
      ++non_finite;
    }
  }
  return non_finite;
}

}  // namespace orchard_nav::perception::detail
