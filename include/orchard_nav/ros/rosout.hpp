// A node's /rosout publisher, as rcl's rcl_logging_rosout: every record of the node's logger as
// rcl_interfaces/msg/Log on `/rosout` with rcl_qos_profile_rosout_default (reliable, transient
// local, keep last 1000, lifespan 10 s), so rqt_console, Foxglove and `ros2 bag record` see it,
// and a reader that joins later still gets the last 10 s.
//
// Off the control path: Logger::log() only queues the record (a mutex and a move); a thread of
// the publisher writes it to DDS. When the queue holds kQueueCapacity records the oldest is
// dropped (and the drops reported on stderr), so a burst of warnings never blocks the caller
// on a slow or absent reader.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "orchard_nav/ros/context.hpp"
#include "orchard_nav/ros/logger.hpp"

namespace orchard_nav::ros {

/// Records waiting for the publishing thread, at most (the /rosout history depth).
constexpr std::size_t kRosoutQueueCapacity = 1000;

/// Creates the /rosout writer of node `ns`/`name` (a graph endpoint of that node) and its thread.
/// Destroying the sink publishes what is queued, then stops the thread.
/// @throws std::runtime_error if Fast DDS refuses the writer.
std::shared_ptr<LogSink> makeRosoutPublisher(Context& context, const std::string& ns,
                                             const std::string& name);

}  // namespace orchard_nav::ros
