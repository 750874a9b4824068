#include "orchard_nav/evaluation/waypoint_tables.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <sstream>

#include "orchard_nav/evaluation/paper_values.hpp"
#include "orchard_nav/evaluation/report_tables.hpp"
#include "orchard_nav/evaluation/statistics.hpp"

namespace orchard_nav::evaluation {
namespace {

std::string fixed(double v, int decimals) {
  if (std::isnan(v)) return "n/a";
  char text[48];
  std::snprintf(text, sizeof(text), "%.*f", decimals, v);
  return text;
}

bool sameRow(const WaypointRunEvaluation& a, const WaypointRunEvaluation& b) {
  return a.pattern == b.pattern && a.controller == b.controller &&
         std::abs(a.spacing - b.spacing) < 1e-3;
}

using Metric = std::function<double(const WaypointTrialEvaluation&)>;

// mean ± std of `metric` over the runs of `runs` in the row of `key`; "—" when there are none.
std::string cell(const std::vector<WaypointRunEvaluation>& runs, const WaypointRunEvaluation& key,
                 const Metric& metric, int decimals) {
  std::vector<double> values;
  for (const auto& r : runs) {
    if (sameRow(r, key)) values.push_back(metric(r.evaluation));
  }
  if (values.empty()) return "—";
  const auto s = summarize(values);
  std::string text = formatMeanStd(s.mean, s.stddev, decimals);
  if (s.missing > 0) text += " (" + std::to_string(s.missing) + " n/a)";
  return text;
}

}  // namespace

std::string waypointHeadlineTable(const WaypointCondition& headline,
                                  const std::vector<WaypointCondition>& others) {
  std::vector<const WaypointRunEvaluation*> rows;
  std::vector<std::size_t> counts;
  for (const auto& r : headline.runs) {
    bool seen = false;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (sameRow(*rows[i], r)) {
        ++counts[i];
        seen = true;
      }
    }
    if (!seen) {
      rows.push_back(&r);
      counts.push_back(1);
    }
  }
  std::ostringstream s;
  s << "| Pattern | Spacing (m) | Controller | n | MAE (m) | paper | RMSE (m) | paper | Max (m) | "
       "paper | MAE, 0.2 s samples (m) | MAE without the last waypoint (m) | κmax geom. 0.2 s "
       "(rad/m) | paper | κmax ω/v (rad/m) |";
  for (const auto& o : others) s << " MAE, " << o.name << " (m) |";
  s << "\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|";
  for (std::size_t i = 0; i < others.size(); ++i) s << "---|";
  s << "\n";
  const Metric mae = [](const auto& e) { return e.continuous.mae; };
  // The paper averages over "the waypoint set"; whether that includes the final stop is not
  // said, so the MAE over W_0 .. W_{n-2} is given beside it.
  const Metric mae_without_last = [](const WaypointTrialEvaluation& e) {
    const std::vector<double>& errors = e.continuous.errors;
    if (errors.size() < 2) return std::numeric_limits<double>::quiet_NaN();
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < errors.size(); ++i) sum += errors[i];
    return sum / static_cast<double>(errors.size() - 1);
  };
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& key = *rows[i];
    const auto* ref = paper::findControllerRow(key.pattern, key.spacing, key.controller);
    const auto paper_cell = [&](double value, int decimals) {
      return ref ? fixed(value, decimals) : std::string("—");
    };
    s << "| " << key.pattern << " | " << fixed(key.spacing, 1) << " | " << key.controller << " | "
      << counts[i] << " | " << cell(headline.runs, key, mae, 4) << " | "
      << paper_cell(ref ? ref->mae : 0.0, 4) << " | "
      << cell(
             headline.runs, key, [](const auto& e) { return e.continuous.rmse; }, 4)
      << " | " << paper_cell(ref ? ref->rmse : 0.0, 4) << " | "
      << cell(
             headline.runs, key, [](const auto& e) { return e.continuous.max; }, 4)
      << " | " << paper_cell(ref ? ref->max : 0.0, 4) << " | "
      << cell(
             headline.runs, key, [](const auto& e) { return e.logged.mae; }, 4)
      << " | " << cell(headline.runs, key, mae_without_last, 4) << " | "
      << cell(
             headline.runs, key, [](const auto& e) { return e.logged.kappa_max_geometric; }, 3)
      << " | " << paper_cell(ref ? ref->kappa_max : 0.0, 3) << " | "
      << cell(
             headline.runs, key, [](const auto& e) { return e.full_rate.kappa_max_twist; }, 3)
      << " |";
    for (const auto& o : others) s << " " << cell(o.runs, key, mae, 4) << " |";
    s << "\n";
  }
  return s.str();
}

std::string kappaPeakTable(const std::vector<std::string>& labels,
                           const std::vector<WaypointTrialEvaluation>& runs,
                           const std::vector<double>& durations,
                           const std::vector<std::vector<Point2>>& waypoints) {
  std::ostringstream s;
  s << "| run | κmax geom. 0.2 s (rad/m) | at t (s) | share of the run | to the nearest waypoint "
       "(m) | to the last waypoint (m) |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < labels.size() && i < runs.size(); ++i) {
    const WaypointMetrics& m = runs[i].logged;
    double nearest = std::numeric_limits<double>::quiet_NaN();
    double last = nearest;
    if (std::isfinite(m.kappa_max_geometric) && !waypoints[i].empty()) {
      const Point2 p = m.kappa_peak_position;
      for (const auto& w : waypoints[i]) {
        const double d = std::hypot(w.x - p.x, w.y - p.y);
        if (!(d >= nearest)) nearest = d;
      }
      last = std::hypot(waypoints[i].back().x - p.x, waypoints[i].back().y - p.y);
    }
    const double share = durations[i] > 0.0 ? m.kappa_peak_time / durations[i] : std::nan("");
    s << "| " << labels[i] << " | " << fixed(m.kappa_max_geometric, 2) << " | "
      << fixed(m.kappa_peak_time, 1) << " | " << fixed(share, 2) << " | " << fixed(nearest, 2)
      << " | " << fixed(last, 2) << " |\n";
  }
  return s.str();
}

}  // namespace orchard_nav::evaluation
