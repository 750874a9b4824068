// What the soak program measures: resident memory of processes from /proc, and the latency of
// each stage between a cloud's stamp and the /cmd_vel that follows it.
//
// /cmd_vel is the output of the track controller's 10 Hz timer, not a reaction to a cloud, so
// the chain is defined per stage from what each node stamps and when the soak node receives it
// (all processes on one host and one system clock):
//   1. perception: cloud stamp S (the soak's system time at publication; perception keeps it
//      on /obstacle_points) -> reception O of the /obstacle_points carrying stamp S.
//   2. planner: O -> reception P of the first /local_plan whose header stamp (the planner's
//      clock at the start of its cycle; a new cloud starts a cycle at once unless one ran less
//      than half a period ago) is >= O - kPlanStartTolerance. The planner and the soak node
//      receive the same /obstacle_points sample up to ~2 ms apart (measured with --events: the
//      cycles a cloud triggers start 0-2 ms before the soak node's reception), so a plan begun
//      within 3 ms before O is taken as built from that cloud.
//   3. controller: P -> reception C of the first /cmd_vel received at or after
//      P - kCommandTolerance. With control_on_plan the controller publishes on each plan, and
//      it can receive the plan before the soak node does (in a container intra-process, or
//      when the soak node waits for a core): in a loaded run with --events, 66 % of the plans
//      had a /cmd_vel 0.1 ms (p50) before their P, so "the first after P" measured the next
//      10 Hz tick instead (stage 3 p50 75 ms). Stage 3 can thus be slightly negative.
//   cloud to plan: P - S, the event-driven part (every node on it reacts to its input).
//   end to end: C - S; stage 3 alone is up to one controller period by design.
// Clouds that never came out of perception (dropped by perception or by DDS) have no chain and
// are counted as dropped.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace orchard_nav::reliability {

/// See stage 2 above.
inline constexpr std::int64_t kPlanStartTolerance_ns = 3'000'000;
/// See stage 3 above.
inline constexpr std::int64_t kCommandTolerance_ns = 3'000'000;

/// VmRSS of a process [kB] from /proc/<pid>/status; -1 if it cannot be read.
long residentKilobytes(pid_t pid);

/// Resident memory of the processes of a soak at one instant.
struct RssSample {
  double t;              ///< seconds since the start of the run
  std::vector<long> kb;  ///< VmRSS per process, in the order of the names given with it
};

/// Prints, per process, VmRSS at the first sample at or after `warmup_s`, at the last sample,
/// the growth between them [%] and the peak after warm-up.
void printRssGrowth(const std::vector<RssSample>& samples, const std::vector<std::string>& names,
                    double warmup_s);

/// Writes t_s,<name>_kb,… one line per sample.
void writeRssCsv(const std::string& path, const std::vector<RssSample>& samples,
                 const std::vector<std::string>& names);

/// Percentile p in [0, 100] of `values` (nearest rank on a sorted copy); NaN when empty.
double percentile(std::vector<double> values, double p);

/// Event times of one run, in system-clock nanoseconds, in the order they were received.
struct LatencyRecord {
  struct Obstacles {
    std::int64_t stamp_ns;     ///< S, the cloud's stamp
    std::int64_t received_ns;  ///< O
  };
  struct Plan {
    std::int64_t stamp_ns;     ///< header stamp of /local_plan
    std::int64_t received_ns;  ///< P
  };
  std::vector<std::int64_t> clouds_published;  ///< S of every published cloud
  std::vector<Obstacles> obstacles;
  std::vector<Plan> plans;
  std::vector<std::int64_t> commands;  ///< C of every /cmd_vel
};

/// Latencies [ms] per stage for the clouds stamped in [from_ns, to_ns].
struct StageLatencies {
  std::vector<double> perception, planner, controller, cloud_to_plan, end_to_end;
  std::size_t published = 0;  ///< clouds stamped in the window
  std::size_t dropped = 0;    ///< of those, never seen on /obstacle_points
};

/// Builds the per-stage chains described above. Only clouds whose whole chain was observed
/// count towards the planner, controller and end-to-end figures.
StageLatencies stageLatencies(const LatencyRecord& record, std::int64_t from_ns,
                              std::int64_t to_ns);

}  // namespace orchard_nav::reliability
