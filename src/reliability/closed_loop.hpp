// The parts of the closed-loop soak (closed_loop_soak_main.cpp) that are plain computation: the
// loop of trials driven in the soak world (closed_loop_world.yaml), the mapping of the sim's
// stamps to wall time, the LiDAR scans a run should have seen, and the grouping of zero Twists
// into stops. No DDS here, so that test/reliability can check them.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "soak_stats.hpp"

namespace orchard_nav::reliability {

struct LoopPose {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

/// The loop of closed_loop_world.yaml: trial k (k = 0, 1, …) is a half loop. Even k: east along
/// the alley y = 0 from x = kLoopWestX to kLoopEastTurnX, a left headland turn of radius 2.25 m
/// around the end of the middle row (centre (kLoopEastTurnX, 2.25)), and a straight stub west to
/// (kLoopEastX, 4.5). Odd k: the mirror image, west along y = 4.5 and back to (kLoopWestX, 0).
/// Each trial ends where the next one starts; poses every `spacing` metres, yaw tangent.
/// @pre spacing > 0.
std::vector<LoopPose> loopTrialPath(int k, double spacing);

inline constexpr double kLoopWestX = -6.5;       ///< start of even trials, end of odd ones [m]
inline constexpr double kLoopEastX = 26.5;       ///< end of even trials, start of odd ones [m]
inline constexpr double kLoopEastTurnX = 28.0;   ///< centre of the east headland turn [m]
inline constexpr double kLoopWestTurnX = -8.0;   ///< centre of the west headland turn [m]
inline constexpr double kLoopTurnRadius = 2.25;  ///< half the row spacing [m]

/// Maps sim time to wall time from (sim, wall) pairs: each /clock sample's time and the wall
/// time it was received. A stamp is mapped with the offset (wall - sim) of the nearest pair, so
/// a stamp equal to a /clock tick maps to that tick's reception; gaps in /clock (best effort)
/// cost the accuracy of one tick's offset.
class SimToWall {
 public:
  void add(std::int64_t sim_ns, std::int64_t wall_ns) { offsets_[sim_ns] = wall_ns - sim_ns; }
  /// Wall time of `sim_ns`; empty before the first pair.
  std::optional<std::int64_t> wall(std::int64_t sim_ns) const;
  std::size_t size() const { return offsets_.size(); }

 private:
  std::map<std::int64_t, std::int64_t> offsets_;
};

/// The scan stamps a LiDAR of period `period_ns` produced between the first and the last of
/// `received` (sorted, the stamps seen on /obstacle_points): those, plus one per missing period
/// in each gap (a gap of g holds round(g / period) - 1 lost scans). @pre period_ns > 0.
std::vector<std::int64_t> expectedScanStamps(const std::vector<std::int64_t>& received,
                                             std::int64_t period_ns);

/// Groups times (sorted) into episodes: a time more than `gap_ns` after the previous one starts
/// a new episode. Returns the first time of each episode.
std::vector<std::int64_t> groupEpisodes(const std::vector<std::int64_t>& times,
                                        std::int64_t gap_ns);

/// What the closed-loop soak records, in the order received. Stamps of sim-time stamped
/// messages are sim time; `*_wall_ns` and `received_ns` are the soak node's system clock.
struct ClosedLoopRecord {
  struct Scan {
    std::int64_t stamp_ns;       ///< S, sim time (the /obstacle_points keeps the scan's stamp)
    std::int64_t stamp_wall_ns;  ///< S on the wall clock (SimToWall)
    std::int64_t received_ns;    ///< O, reception of that /obstacle_points
  };
  struct Plan {
    std::int64_t stamp_ns;     ///< header stamp of /local_plan: the planner's (sim) clock
    std::int64_t received_ns;  ///< P
  };
  std::vector<std::int64_t> scans_expected_wall;  ///< every scan the LiDAR made, wall clock
  std::vector<Scan> scans;
  std::vector<Plan> plans;
  std::vector<std::int64_t> commands;  ///< C of every /cmd_vel
};

/// Per-stage latencies as stageLatencies() (soak_stats.hpp) for nodes on sim time, for the
/// scans whose wall stamp is in [from_ns, to_ns]: the plan of a scan is the first /local_plan
/// received after O whose stamp is at or after S (a cycle that began once the planner's clock
/// had reached the scan's instant). The sim publishes /clock S just before the scan, so a timer
/// cycle that began between the planner's reception of /clock S and of the cloud also
/// qualifies: stage 2 can be underestimated by up to one planning cycle for those scans.
/// With `plans_on_wall_clock` (nodes on the system clock) a plan's stamp is compared with the
/// scan's wall stamp instead.
StageLatencies closedLoopLatencies(const ClosedLoopRecord& record, std::int64_t from_ns,
                                   std::int64_t to_ns, bool plans_on_wall_clock = false);

/// The longest interval between consecutive `times` (sorted) that overlaps [from, to], the
/// interval running up to the first time after `to` included; 0 with fewer than two times. The
/// soak applies it to the receptions of /clock before a stop: a long one means the sim itself
/// (its LiDAR and odometry) was late, not the stack.
std::int64_t longestGap(const std::vector<std::int64_t>& times, std::int64_t from, std::int64_t to);

}  // namespace orchard_nav::reliability
