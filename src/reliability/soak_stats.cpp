#include "soak_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace orchard_nav::reliability {

long residentKilobytes(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) {
      std::istringstream fields(line.substr(6));
      long kb = -1;
      fields >> kb;
      return kb;
    }
  }
  return -1;
}

void printRssGrowth(const std::vector<RssSample>& samples, const std::vector<std::string>& names,
                    double warmup_s) {
  const RssSample* base = nullptr;
  for (const auto& s : samples) {
    if (s.t >= warmup_s) {
      base = &s;
      break;
    }
  }
  if (base == nullptr || samples.size() < 2) return;
  const RssSample& last = samples.back();
  std::printf("resident memory growth from t = %.0f s to t = %.0f s:\n", base->t, last.t);
  for (std::size_t i = 0; i < names.size(); ++i) {
    long peak = 0;
    for (const auto& s : samples) {
      if (s.t >= base->t) peak = std::max(peak, s.kb[i]);
    }
    std::printf("  %-17s %7.1f -> %7.1f MB (%+5.1f %%), peak %7.1f MB\n", names[i].c_str(),
                base->kb[i] / 1024.0, last.kb[i] / 1024.0,
                100.0 * (last.kb[i] - base->kb[i]) / base->kb[i], peak / 1024.0);
  }
}

void writeRssCsv(const std::string& path, const std::vector<RssSample>& samples,
                 const std::vector<std::string>& names) {
  std::ofstream csv(path);
  csv << "t_s";
  for (const auto& name : names) csv << ',' << name << "_kb";
  csv << '\n';
  for (const auto& s : samples) {
    csv << s.t;
    for (const long kb : s.kb) csv << ',' << kb;
    csv << '\n';
  }
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * values.size()));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

StageLatencies stageLatencies(const LatencyRecord& r, std::int64_t from_ns, std::int64_t to_ns) {
  StageLatencies out;
  std::set<std::int64_t> seen;
  for (const auto& o : r.obstacles) seen.insert(o.stamp_ns);
  for (const std::int64_t s : r.clouds_published) {
    if (s < from_ns || s > to_ns) continue;
    ++out.published;
    if (seen.count(s) == 0) ++out.dropped;
  }
  const auto ms = [](std::int64_t ns) { return 1e-6 * static_cast<double>(ns); };
  for (const auto& o : r.obstacles) {
    if (o.stamp_ns < from_ns || o.stamp_ns > to_ns) continue;
    out.perception.push_back(ms(o.received_ns - o.stamp_ns));
    // Plans arrive in stamp order (one planner, one clock): the first one started at or after
    // O - tolerance.
    const auto plan = std::lower_bound(
        r.plans.begin(), r.plans.end(), o.received_ns - kPlanStartTolerance_ns,
        [](const LatencyRecord::Plan& p, std::int64_t t) { return p.stamp_ns < t; });
    if (plan == r.plans.end()) continue;
    const auto command = std::lower_bound(r.commands.begin(), r.commands.end(),
                                          plan->received_ns - kCommandTolerance_ns);
    if (command == r.commands.end()) continue;
    out.planner.push_back(ms(plan->received_ns - o.received_ns));
    out.controller.push_back(ms(*command - plan->received_ns));
    out.cloud_to_plan.push_back(ms(plan->received_ns - o.stamp_ns));
    out.end_to_end.push_back(ms(*command - o.stamp_ns));
  }
  return out;
}

}  // namespace orchard_nav::reliability
