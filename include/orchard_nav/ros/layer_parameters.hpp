// The parameters every node declares before its own, as rclcpp does; both bool and read-only.
#pragma once

namespace orchard_nav::ros {

/// Follow /clock instead of the system clock (default false).
inline constexpr const char* kUseSimTime = "use_sim_time";
/// Serve ~/get_type_description (default true), rclcpp's
/// NodeOptions::start_type_description_service.
inline constexpr const char* kStartTypeDescriptionService = "start_type_description_service";

}  // namespace orchard_nav::ros
