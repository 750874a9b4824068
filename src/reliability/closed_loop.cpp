#include "closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>

namespace orchard_nav::reliability {

namespace {

constexpr double kPi = 3.14159265358979323846;

void appendStraight(std::vector<LoopPose>& out, double x0, double x1, double y, double spacing) {
  const double direction = x1 >= x0 ? 1.0 : -1.0;
  const int n = static_cast<int>(std::floor(std::abs(x1 - x0) / spacing));
  for (int i = 0; i <= n; ++i)
    out.push_back({x0 + direction * i * spacing, y, direction > 0 ? 0.0 : kPi});
  if (std::abs(out.back().x - x1) > 1e-9) out.push_back({x1, y, direction > 0 ? 0.0 : kPi});
}

// A left turn (counter-clockwise) of half a circle around (cx, cy) from angle `from` [rad];
// the first pose (the end of the previous straight) is not repeated.
void appendHalfTurn(std::vector<LoopPose>& out, double cx, double cy, double from, double spacing) {
  const int n = static_cast<int>(std::ceil(kPi * kLoopTurnRadius / spacing));
  for (int i = 1; i <= n; ++i) {
    const double a = from + kPi * i / n;
    out.push_back({cx + kLoopTurnRadius * std::cos(a), cy + kLoopTurnRadius * std::sin(a),
                   std::remainder(a + kPi / 2.0, 2.0 * kPi)});
  }
}

}  // namespace

std::vector<LoopPose> loopTrialPath(int k, double spacing) {
  std::vector<LoopPose> out;
  const double centre_y = kLoopTurnRadius;  // the middle row
  if (k % 2 == 0) {
    appendStraight(out, kLoopWestX, kLoopEastTurnX, 0.0, spacing);
    appendHalfTurn(out, kLoopEastTurnX, centre_y, -kPi / 2.0, spacing);
    out.pop_back();  // the turn's end, which the stub starts from
    appendStraight(out, kLoopEastTurnX, kLoopEastX, 2.0 * kLoopTurnRadius, spacing);
  } else {
    appendStraight(out, kLoopEastX, kLoopWestTurnX, 2.0 * kLoopTurnRadius, spacing);
    appendHalfTurn(out, kLoopWestTurnX, centre_y, kPi / 2.0, spacing);
    out.pop_back();
    appendStraight(out, kLoopWestTurnX, kLoopWestX, 0.0, spacing);
  }
  return out;
}

std::optional<std::int64_t> SimToWall::wall(std::int64_t sim_ns) const {
  if (offsets_.empty()) return std::nullopt;
  auto after = offsets_.lower_bound(sim_ns);
  if (after == offsets_.end()) return sim_ns + std::prev(after)->second;
  if (after == offsets_.begin()) return sim_ns + after->second;
  const auto before = std::prev(after);
  const bool nearer_after = after->first - sim_ns <= sim_ns - before->first;
  return sim_ns + (nearer_after ? after : before)->second;
}

std::vector<std::int64_t> expectedScanStamps(const std::vector<std::int64_t>& received,
                                             std::int64_t period_ns) {
  std::vector<std::int64_t> out;
  for (std::size_t i = 0; i < received.size(); ++i) {
    if (i > 0) {
      const std::int64_t gap = received[i] - received[i - 1];
      const auto missing =
          static_cast<std::int64_t>(std::llround(static_cast<double>(gap) / period_ns)) - 1;
      for (std::int64_t m = 1; m <= missing; ++m) out.push_back(received[i - 1] + m * period_ns);
    }
    out.push_back(received[i]);
  }
  return out;
}

std::vector<std::int64_t> groupEpisodes(const std::vector<std::int64_t>& times,
                                        std::int64_t gap_ns) {
  std::vector<std::int64_t> starts;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (i == 0 || times[i] - times[i - 1] > gap_ns) starts.push_back(times[i]);
  }
  return starts;
}

StageLatencies closedLoopLatencies(const ClosedLoopRecord& r, std::int64_t from_ns,
                                   std::int64_t to_ns, bool plans_on_wall_clock) {
  StageLatencies out;
  std::set<std::int64_t> seen;
  for (const auto& scan : r.scans) seen.insert(scan.stamp_wall_ns);
  for (const std::int64_t s : r.scans_expected_wall) {
    if (s < from_ns || s > to_ns) continue;
    ++out.published;
    if (seen.count(s) == 0) ++out.dropped;
  }
  const auto ms = [](std::int64_t ns) { return 1e-6 * static_cast<double>(ns); };
  for (const auto& scan : r.scans) {
    if (scan.stamp_wall_ns < from_ns || scan.stamp_wall_ns > to_ns) continue;
    out.perception.push_back(ms(scan.received_ns - scan.stamp_wall_ns));
    auto plan = std::upper_bound(
        r.plans.begin(), r.plans.end(), scan.received_ns,
        [](std::int64_t t, const ClosedLoopRecord::Plan& p) { return t < p.received_ns; });
    const std::int64_t instant = plans_on_wall_clock ? scan.stamp_wall_ns : scan.stamp_ns;
    while (plan != r.plans.end() && plan->stamp_ns < instant) ++plan;
    if (plan == r.plans.end()) continue;
    const auto command = std::upper_bound(r.commands.begin(), r.commands.end(), plan->received_ns);
    if (command == r.commands.end()) continue;
    out.planner.push_back(ms(plan->received_ns - scan.received_ns));
    out.controller.push_back(ms(*command - plan->received_ns));
    out.cloud_to_plan.push_back(ms(plan->received_ns - scan.stamp_wall_ns));
    out.end_to_end.push_back(ms(*command - scan.stamp_wall_ns));
  }
  return out;
}

std::int64_t longestGap(const std::vector<std::int64_t>& times, std::int64_t from,
                        std::int64_t to) {
  std::int64_t longest = 0;
  auto it = std::lower_bound(times.begin(), times.end(), from);
  if (it != times.begin()) --it;  // the interval that contains `from`
  for (; it != times.end() && std::next(it) != times.end() && *it <= to; ++it) {
    longest = std::max(longest, *std::next(it) - *it);
  }
  return longest;
}

}  // namespace orchard_nav::reliability
