// The byte format a fuzz input (and a corpus file) encodes a PointCloudData in.
//
// Little-endian, read front to back; a field cut short by the end of the input reads as 0.
//   u32 height | u32 width | u32 point_step | u32 row_step | u8 flags | u8 field_count
//   field_count x { u8 name_length | name bytes | u32 offset | u8 datatype | u32 count }
//   data: every remaining byte
// flags bit 0: is_bigendian. flags bit 1: "consistent sizes": row_step is replaced by
// width * point_step (wrapping at 2^32) and height by data.size() / row_step (0 if row_step
// is 0), so that the fuzzer reaches the point-reading loops as often as the validation.
// name_length is taken modulo 17 and field_count modulo 17 (at most 16 fields of <= 16 chars).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "orchard_nav/geometry/point_cloud_data.hpp"

namespace orchard_nav::perception::fuzz {

constexpr std::uint8_t kFlagBigEndian = 1;
constexpr std::uint8_t kFlagConsistentSizes = 2;

/// Decodes the format above; never fails (every byte string is some cloud).
PointCloudData parseFuzzInput(const std::uint8_t* bytes, std::size_t size);

/// Encodes a cloud in the format above with the given flags (names longer than 16 chars and
/// fields beyond 16 are truncated).
std::vector<std::uint8_t> encodeFuzzInput(const PointCloudData& cloud, std::uint8_t flags = 0);

}  // namespace orchard_nav::perception::fuzz
