#include "orchard_nav/evaluation/avoidance_metrics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "orchard_nav/evaluation/path_errors.hpp"

namespace orchard_nav::evaluation {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Run {
  std::size_t first;  // first sample above the threshold
  std::size_t last;   // last sample above the threshold
  double start;       // interpolated crossing times
  double end;
};

// Time where a crosses `th` between samples i and j (a_i and a_j on opposite sides).
double crossing(const Trajectory& tr, const std::vector<double>& a, std::size_t i, std::size_t j,
                double th) {
  const double u = (th - a[i]) / (a[j] - a[i]);
  return tr[i].t + u * (tr[j].t - tr[i].t);
}

std::vector<Run> runsAbove(const Trajectory& tr, const std::vector<double>& a, double th) {
  std::vector<Run> runs;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!(a[k] > th)) continue;
    Run r{k, k, 0.0, 0.0};
    while (r.last + 1 < a.size() && a[r.last + 1] > th) ++r.last;
    r.start = r.first == 0 ? tr.front().t : crossing(tr, a, r.first - 1, r.first, th);
    r.end = r.last + 1 == a.size() ? tr.back().t : crossing(tr, a, r.last, r.last + 1, th);
    runs.push_back(r);
    k = r.last;
  }
  return runs;
}

}  // namespace

void AvoidanceParameters::validate() const {
  if (!(row_half_width > 0.0) || !std::isfinite(row_half_width)) {
    throw std::invalid_argument("AvoidanceParameters.row_half_width: expected > 0 m");
  }
  if (!(deviation_threshold > 0.0) || !std::isfinite(deviation_threshold)) {
    throw std::invalid_argument("AvoidanceParameters.deviation_threshold: expected > 0 m");
  }
  if (!(merge_gap >= 0.0) || !std::isfinite(merge_gap)) {
    throw std::invalid_argument("AvoidanceParameters.merge_gap: expected >= 0 s");
  }
}

AvoidanceMetrics computeAvoidanceMetrics(const Trajectory& trajectory, const AvoidanceScene& scene,
                                         const AvoidanceParameters& parameters) {
  parameters.validate();
  validateTrajectory(trajectory, "computeAvoidanceMetrics");
  const auto errors = pathErrors(trajectory, scene.task_path);

  AvoidanceMetrics m;
  m.samples = trajectory.size();
  std::vector<double> a(errors.size());
  double sum_sq = 0.0;
  std::size_t k_max = 0;
  for (std::size_t k = 0; k < errors.size(); ++k) {
    a[k] = std::abs(errors[k].lateral);
    sum_sq += errors[k].lateral * errors[k].lateral;
    if (a[k] > a[k_max]) k_max = k;
    const double h = std::abs(errors[k].heading_deviation);
    if (h > m.max_abs_heading_deviation) {
      m.max_abs_heading_deviation = h;
      m.time_of_max_heading_deviation = errors[k].t;
    }
  }
  if (m.max_abs_heading_deviation == 0.0) m.time_of_max_heading_deviation = trajectory.front().t;
  m.max_abs_lateral_deviation = a[k_max];
  m.time_of_max_lateral_deviation = trajectory[k_max].t;
  m.signed_lateral_deviation_at_max = errors[k_max].lateral;
  m.rms_lateral_deviation = std::sqrt(sum_sq / static_cast<double>(errors.size()));
  m.paper_safety_margin = parameters.row_half_width - m.max_abs_lateral_deviation;
  m.final_abs_lateral_deviation = a.back();
  m.total_path_length = arcLength(trajectory);

  const ClearanceResult c = minimumClearance(trajectory, scene.footprint, scene.obstacles);
  m.min_footprint_clearance = c.min_clearance;
  m.time_of_min_clearance = c.time;
  m.nearest_obstacle = c.nearest;
  m.collision = c.collision;

  const auto runs = runsAbove(trajectory, a, parameters.deviation_threshold);
  std::size_t i_peak = runs.size();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].first <= k_max && k_max <= runs[i].last) i_peak = i;
  }
  if (i_peak == runs.size()) {
    m.avoidance_detected = false;
    m.avoidance_start_time = m.avoidance_end_time = m.avoidance_duration = kNaN;
    m.avoidance_start_position = m.avoidance_end_position = {kNaN, kNaN};
    m.avoidance_start_station = m.avoidance_end_station = kNaN;
    m.avoidance_path_length = kNaN;
    m.post_avoidance_max_abs_lateral_deviation = kNaN;
    return m;
  }
  std::size_t lo = i_peak, hi = i_peak;
  while (lo > 0 && runs[lo].start - runs[lo - 1].end <= parameters.merge_gap) --lo;
  while (hi + 1 < runs.size() && runs[hi + 1].start - runs[hi].end <= parameters.merge_gap) ++hi;

  m.avoidance_detected = true;
  m.avoidance_start_time = runs[lo].start;
  m.avoidance_end_time = runs[hi].end;
  m.avoidance_duration = m.avoidance_end_time - m.avoidance_start_time;
  const auto s0 = interpolateAt(trajectory, m.avoidance_start_time);
  const auto s1 = interpolateAt(trajectory, m.avoidance_end_time);
  m.avoidance_start_position = {s0.x, s0.y};
  m.avoidance_end_position = {s1.x, s1.y};
  m.avoidance_start_station = scene.task_path.project(s0.x, s0.y).station;
  m.avoidance_end_station = scene.task_path.project(s1.x, s1.y).station;
  m.avoidance_path_length =
      arcLengthBetween(trajectory, m.avoidance_start_time, m.avoidance_end_time);
  m.span = avoidanceSpan(trajectory, scene.task_path, scene.obstacles, m.avoidance_start_time,
                         m.time_of_max_lateral_deviation, m.avoidance_end_time);
  m.post_avoidance_max_abs_lateral_deviation = 0.0;
  for (std::size_t k = runs[hi].last + 1; k < a.size(); ++k) {
    if (trajectory[k].t < m.avoidance_end_time + parameters.merge_gap) continue;
    m.post_avoidance_max_abs_lateral_deviation =
        std::max(m.post_avoidance_max_abs_lateral_deviation, a[k]);
  }
  return m;
}

AvoidanceTrialEvaluation evaluateAvoidanceTrial(const Trajectory& full_rate,
                                                const AvoidanceScene& scene,
                                                const AvoidanceParameters& parameters,
                                                double log_period) {
  AvoidanceTrialEvaluation e;
  e.full_rate = computeAvoidanceMetrics(full_rate, scene, parameters);
  e.logged = computeAvoidanceMetrics(resampleUniform(full_rate, log_period), scene, parameters);
  return e;
}

}  // namespace orchard_nav::evaluation
