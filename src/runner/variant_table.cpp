#include "variant_table.hpp"

#include <functional>
#include <sstream>

#include "orchard_nav/evaluation/report_tables.hpp"
#include "orchard_nav/evaluation/statistics.hpp"

namespace orchard_nav::runner {

std::string variantsTable(const std::vector<TrialRecord>& trials,
                          const std::vector<std::string>& variants) {
  using M = evaluation::AvoidanceMetrics;
  const std::vector<std::pair<const char*, std::function<double(const M&)>>> columns = {
      {"max \\|e\\| (m)", [](const M& m) { return m.max_abs_lateral_deviation; }},
      {"margin (m)", [](const M& m) { return m.paper_safety_margin; }},
      {"clearance (m)", [](const M& m) { return m.min_footprint_clearance; }},
      {"paper's span (s)", [](const M& m) { return m.span.paper_duration; }},
      {"paper's span (m)", [](const M& m) { return m.span.paper_path_length; }},
      {"full excursion (s)", [](const M& m) { return m.avoidance_duration; }},
      {"full excursion (m)", [](const M& m) { return m.avoidance_path_length; }},
      {"max \\|e\\| after (m)",
       [](const M& m) { return m.post_avoidance_max_abs_lateral_deviation; }},
  };
  std::ostringstream s;
  s << "| variant | goal | collisions |";
  for (const auto& c : columns) s << " " << c.first << " |";
  s << "\n|---|---|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) s << "---|";
  s << "\n";
  for (const auto& variant : variants) {
    int count = 0, goals = 0, collisions = 0;
    std::vector<M> logged;
    for (const auto& r : trials) {
      if (r.variant != variant) continue;
      ++count;
      if (r.result.reached_goal) ++goals;
      const bool hit = r.result.collided || (r.evaluated && r.avoidance.full_rate.collision);
      if (hit) ++collisions;
      if (r.evaluated) logged.push_back(r.avoidance.logged);
    }
    s << "| " << (variant.empty() ? "(all)" : variant) << " | " << goals << "/" << count << " | "
      << collisions << " |";
    for (const auto& c : columns) {
      std::vector<double> values;
      for (const auto& m : logged) values.push_back(c.second(m));
      const auto stats = evaluation::summarize(values);
      s << " " << evaluation::formatMeanStd(stats.mean, stats.stddev, 3) << " |";
    }
    s << "\n";
  }
  return s.str();
}

}  // namespace orchard_nav::runner
