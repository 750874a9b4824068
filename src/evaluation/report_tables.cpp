#include "orchard_nav/evaluation/report_tables.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "orchard_nav/evaluation/paper_values.hpp"
#include "orchard_nav/evaluation/path_errors.hpp"
#include "orchard_nav/evaluation/statistics.hpp"

namespace orchard_nav::evaluation {

namespace {

std::string fixed(double v, int decimals) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << v;
  return s.str();
}

std::string summaryCell(const std::vector<double>& values, int decimals) {
  const auto s = summarize(values);
  std::string cell = formatMeanStd(s.mean, s.stddev, decimals);
  if (s.missing > 0) cell += " (" + std::to_string(s.missing) + " n/a)";
  return cell;
}

template <typename T>
std::vector<double> collect(const std::vector<T>& items, const std::function<double(const T&)>& f) {
  std::vector<double> out;
  out.reserve(items.size());
  for (const auto& i : items) out.push_back(f(i));
  return out;
}

}  // namespace

std::string formatMeanStd(double mean, double stddev, int decimals) {
  if (std::isnan(mean)) return "n/a";
  if (std::isnan(stddev)) return fixed(mean, decimals);
  return fixed(mean, decimals) + " ± " + fixed(stddev, decimals);
}

void writeTextFile(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::trunc);
  if (!f) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  f << text;
  f.close();
  if (!f) throw std::runtime_error("writing '" + path + "' failed: " + std::strerror(errno));
}

void writeTrajectoryCsv(const std::string& path, const Trajectory& trajectory,
                        const Polyline& task_path, double curvature_min_speed) {
  validateTrajectory(trajectory, "writeTrajectoryCsv", 1);
  if (!(curvature_min_speed > 0.0)) {
    throw std::invalid_argument("writeTrajectoryCsv: curvature_min_speed must be > 0 m/s");
  }
  const auto errors = pathErrors(trajectory, task_path);
  std::ostringstream s;
  s << std::setprecision(9);
  s << "t,x,y,theta,v,omega,lateral_deviation,heading_deviation,path_heading,station,curvature\n";
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const auto& p = trajectory[k];
    const auto& e = errors[k];
    const double kappa = twistCurvature(p, curvature_min_speed);
    s << p.t << ',' << p.x << ',' << p.y << ',' << p.theta << ',' << p.v << ',' << p.omega << ','
      << e.lateral << ',' << e.heading_deviation << ',' << e.path_heading << ',' << e.station
      << ',';
    if (std::isnan(kappa)) {
      s << "nan";
    } else {
      s << kappa;
    }
    s << '\n';
  }
  writeTextFile(path, s.str());
}

std::string avoidanceSummaryTable(const std::vector<AvoidanceMetrics>& trials) {
  using M = AvoidanceMetrics;
  struct Row {
    const char* name;
    std::function<double(const M&)> value;
    const paper::MeanStd* reference;
    const char* definition;
  };
  const std::vector<Row> rows = {
      {"Max. lateral deviation (m)", [](const M& m) { return m.max_abs_lateral_deviation; },
       &paper::kMaxLateralDeviation, "max \\|e\\| over the samples"},
      {"Min. safety margin (m)", [](const M& m) { return m.paper_safety_margin; },
       &paper::kMinSafetyMargin, "2.25 m − max \\|e\\| (paper's definition)"},
      {"Min. footprint clearance (m)", [](const M& m) { return m.min_footprint_clearance; },
       nullptr, "L×W rectangle to nearest obstacle or trunk"},
      {"Avoidance duration, paper's span (s)", [](const M& m) { return m.span.paper_duration; },
       &paper::kAvoidanceDuration, "start (\\|e\\| above the threshold) to obstacle cleared"},
      {"Path length, paper's span (m)", [](const M& m) { return m.span.paper_path_length; },
       &paper::kPathLength, "arc length, start to obstacle cleared"},
      {"Avoidance duration, full excursion (s)", [](const M& m) { return m.avoidance_duration; },
       &paper::kAvoidanceDuration, "\\|e\\| above the threshold, start to end"},
      {"Path length, full excursion (m)", [](const M& m) { return m.avoidance_path_length; },
       &paper::kPathLength, "arc length, start to end"},
      {"Return leg duration (s)", [](const M& m) { return m.span.return_duration; }, nullptr,
       "obstacle cleared to end of the excursion"},
      {"Return leg length (m)", [](const M& m) { return m.span.return_path_length; }, nullptr,
       "arc length, obstacle cleared to end"},
      {"Max. heading deviation (rad)", [](const M& m) { return m.max_abs_heading_deviation; },
       nullptr, "max \\|θ − ψ_path\\|"},
      {"Max. \\|e\\| after the manoeuvre (m)",
       [](const M& m) { return m.post_avoidance_max_abs_lateral_deviation; }, nullptr,
       "return-to-path overshoot"},
      {"Final \\|e\\| (m)", [](const M& m) { return m.final_abs_lateral_deviation; }, nullptr,
       "at the last sample"},
  };
  std::ostringstream s;
  s << "| Metric | orchard_nav mean ± std (N = " << trials.size()
    << ") | Smooth-Planner Table 1 mean ± std (N = " << paper::kTrials << ") | Definition |\n";
  s << "|---|---|---|---|\n";
  for (const auto& r : rows) {
    s << "| " << r.name << " | " << summaryCell(collect<M>(trials, r.value), 3) << " | "
      << (r.reference ? formatMeanStd(r.reference->mean, r.reference->stddev, 2) : "—") << " | "
      << r.definition << " |\n";
  }
  return s.str();
}

std::string avoidanceTrialsTable(const std::vector<AvoidanceMetrics>& trials) {
  std::ostringstream s;
  s << "| Trial | max abs e (m) | margin (m) | clearance (m) | start (s) | end (s) | duration (s) "
       "| path length (m) | max heading dev. (rad) | collision |\n";
  s << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const auto& m = trials[i];
    s << "| " << i << " | " << fixed(m.max_abs_lateral_deviation, 3) << " | "
      << fixed(m.paper_safety_margin, 3) << " | " << fixed(m.min_footprint_clearance, 3) << " | "
      << fixed(m.avoidance_start_time, 2) << " | " << fixed(m.avoidance_end_time, 2) << " | "
      << fixed(m.avoidance_duration, 2) << " | " << fixed(m.avoidance_path_length, 3) << " | "
      << fixed(m.max_abs_heading_deviation, 3) << " | " << (m.collision ? "yes" : "no") << " |\n";
  }
  return s.str();
}

std::string avoidanceStationsTable(const std::vector<AvoidanceMetrics>& trials) {
  std::ostringstream s;
  s << "| Trial | x start (m) | x peak (m) | x cleared (m) | x end (m) | obstacle far end x (m) | "
       "paper's span (s) | (m) | return leg (s) | (m) |\n";
  s << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const AvoidanceSpan& a = trials[i].span;
    s << "| " << i << " | " << fixed(a.start_station, 2) << " | " << fixed(a.peak_station, 2)
      << " | " << fixed(a.clear_station, 2) << " | " << fixed(a.end_station, 2) << " | "
      << fixed(a.obstacle_far_station, 2) << " | " << fixed(a.paper_duration, 2) << " | "
      << fixed(a.paper_path_length, 3) << " | " << fixed(a.return_duration, 2) << " | "
      << fixed(a.return_path_length, 3) << " |\n";
  }
  return s.str();
}

std::string waypointTable(const std::vector<WaypointRun>& runs) {
  struct Group {
    const WaypointRun* first;
    std::vector<WaypointMetrics> metrics;
  };
  std::vector<Group> groups;
  for (const auto& r : runs) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.first->pattern == r.pattern && g.first->controller == r.controller &&
             std::abs(g.first->spacing - r.spacing) < 1e-3;
    });
    if (it == groups.end()) {
      groups.push_back({&r, {}});
      it = groups.end() - 1;
    }
    it->metrics.push_back(r.metrics);
  }
  using W = WaypointMetrics;
  std::ostringstream s;
  s << "| Pattern | Spacing (m) | Controller | n | MAE (m) | paper | RMSE (m) | paper | Max (m) | "
       "paper | κmax geom. (rad/m) | paper | κmax ω/v (rad/m) |\n";
  s << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& g : groups) {
    const auto* ref =
        paper::findControllerRow(g.first->pattern, g.first->spacing, g.first->controller);
    auto ref_cell = [&](double value) { return ref ? fixed(value, 4) : std::string("—"); };
    s << "| " << g.first->pattern << " | " << fixed(g.first->spacing, 1) << " | "
      << g.first->controller << " | " << g.metrics.size() << " | "
      << summaryCell(collect<W>(g.metrics, [](const W& m) { return m.mae; }), 4) << " | "
      << ref_cell(ref ? ref->mae : 0.0) << " | "
      << summaryCell(collect<W>(g.metrics, [](const W& m) { return m.rmse; }), 4) << " | "
      << ref_cell(ref ? ref->rmse : 0.0) << " | "
      << summaryCell(collect<W>(g.metrics, [](const W& m) { return m.max; }), 4) << " | "
      << ref_cell(ref ? ref->max : 0.0) << " | "
      << summaryCell(collect<W>(g.metrics, [](const W& m) { return m.kappa_max_geometric; }), 3)
      << " | " << (ref ? fixed(ref->kappa_max, 3) : "—") << " | "
      << summaryCell(collect<W>(g.metrics, [](const W& m) { return m.kappa_max_twist; }), 3)
      << " |\n";
  }
  return s.str();
}

}  // namespace orchard_nav::evaluation
