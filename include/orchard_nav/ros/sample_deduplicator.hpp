// Which samples of a topic were already handed to the application, by writer and sequence
// number, for a topic read through more than one DataReader (AnyDurabilitySubscription).
#pragma once

#include <cstdint>
#include <map>
#include <mutex>

#include "orchard_nav/ros/context.hpp"

namespace orchard_nav::ros {

/// Admits each (writer, sequence number) once, and never a sample older than one already
/// admitted from the same writer: a DDS writer numbers its samples 1, 2, … in the order it
/// wrote them, so "newer" is "larger". Thread-safe (a mutex; AnyDurabilitySubscription calls it
/// from the spinning thread only).
///
/// Memory: one entry per writer ever seen (a handful on a robot: writers of one topic).
class SampleDeduplicator {
 public:
  /// Whether the sample `sequence` of `writer` is new (and from now on known).
  bool admit(const Gid& writer, std::int64_t sequence) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto [it, inserted] = newest_.try_emplace(writer, sequence);
    if (inserted) return true;
    if (sequence <= it->second) return false;
    it->second = sequence;
    return true;
  }

 private:
  std::mutex mutex_;
  std::map<Gid, std::int64_t> newest_;
};

}  // namespace orchard_nav::ros
