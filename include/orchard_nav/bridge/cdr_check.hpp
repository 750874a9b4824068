// Checks that bytes are a complete XCDR1 (classic CDR) encoding of a ROS message type, walking
// the type's parsed definition: every primitive in bounds at its alignment (counted from the end
// of the 4-byte encapsulation header, as ROS 2's CDR does), strings with their length prefix and
// terminating NUL, sequences with counts the remaining bytes can hold and within their bounds.
// The bridge runs it on what clients publish, so a malformed message is refused with a reason
// instead of reaching subscribers that would drop it silently.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "orchard_nav/msgs/type_registry.hpp"

namespace orchard_nav::bridge {

/// Empty if `data` is a well-formed encoding of `type_name` (encapsulation header 00 00 big
/// endian or 00 01 little endian, then the body; up to 3 bytes of trailing padding allowed),
/// else what is wrong and where (e.g. `poses[2].orientation.w: message ends at byte 60`).
/// @throws std::out_of_range if `type_name` or a type it uses is not in `types`.
std::string cdrProblem(const msgs::TypeRegistry& types, const std::string& type_name,
                       const std::uint8_t* data, std::size_t size);

}  // namespace orchard_nav::bridge
