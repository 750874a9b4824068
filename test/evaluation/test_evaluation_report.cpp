// Aggregation over trials, CSV and markdown output, and gnuplot plots.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "orchard_nav/evaluation/gnuplot_plots.hpp"
#include "orchard_nav/evaluation/paper_values.hpp"
#include "orchard_nav/evaluation/report_tables.hpp"
#include "orchard_nav/evaluation/statistics.hpp"
#include "synthetic_trajectories.hpp"

namespace orchard_nav::evaluation {
namespace {

namespace fs = std::filesystem;

fs::path scratchDir(const std::string& name) {
  const auto d =
      fs::temp_directory_path() / ("orchard_nav_eval_" + std::to_string(::getpid()) + "_" + name);
  fs::create_directories(d);
  return d;
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream f(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(f, l);) out.push_back(l);
  return out;
}

TEST(Statistics, MeanAndSampleStd) {
  // {1, 2, 3, 4}: mean 2.5; Σ(x - 2.5)² = 2.25 + 0.25 + 0.25 + 2.25 = 5; s = sqrt(5/3) = 1.290994.
  const auto s = summarize({1, 2, NAN, 3, 4});
  EXPECT_EQ(s.count, 4u);
  EXPECT_EQ(s.missing, 1u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.stddev, 1.290994, 1e-6);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  const auto one = summarize({0.7});
  EXPECT_DOUBLE_EQ(one.mean, 0.7);
  EXPECT_TRUE(std::isnan(one.stddev));  // a sample std needs two values
  EXPECT_TRUE(std::isnan(summarize({}).mean));
  EXPECT_EQ(formatMeanStd(1.23456, 0.0789), "1.235 ± 0.079");
  EXPECT_EQ(formatMeanStd(NAN, 1.0), "n/a");
  EXPECT_EQ(formatMeanStd(0.5, NAN, 2), "0.50");
}

TEST(PaperValues, TablesAsTranscribed) {
  EXPECT_DOUBLE_EQ(paper::kMaxLateralDeviation.mean, 1.32);
  EXPECT_DOUBLE_EQ(paper::kAvoidanceDuration.stddev, 0.15);
  const auto* row = paper::findControllerRow("curved", 1.0, "clipped_p2p");
  ASSERT_NE(row, nullptr);
  EXPECT_DOUBLE_EQ(row->mae, 0.009629);  // "MAE = 0.0096 m" in the paper's text
  EXPECT_DOUBLE_EQ(paper::findControllerRow("curved", 1.0, "unclipped_p2p")->mae, 0.165289);
  EXPECT_EQ(paper::findControllerRow("spiral", 1.0, "clipped_p2p"), nullptr);
}

TEST(TrajectoryCsv, HasHeaderAndOneRowPerSample) {
  // y = 0.3 offset line at 0.5 m/s with ω = 0 -> lateral 0.3, curvature 0; one sample at
  // v = 0.01 m/s has curvature "nan" (below the 0.05 m/s guard).
  auto tr = test::graphTrajectory(
      0.5, 1.0, 0.25, [](double) { return 0.3; }, [](double) { return 0.0; });
  tr[2].v = 0.01;
  const auto dir = scratchDir("csv");
  const auto file = dir / "trial_0.csv";
  writeTrajectoryCsv(file.string(), tr, Polyline({{0, 0}, {10, 0}}));
  const auto l = lines(file);
  ASSERT_EQ(l.size(), 1 + tr.size());
  EXPECT_EQ(l[0],
            "t,x,y,theta,v,omega,lateral_deviation,heading_deviation,path_heading,station,"
            "curvature");
  EXPECT_EQ(l[1], "0,0,0.3,0,0.5,0,0.3,0,0,0,0");
  EXPECT_EQ(l[3].substr(l[3].rfind(',') + 1), "nan");
  EXPECT_EQ(l[5], "1,0.5,0.3,0,0.5,0,0.3,0,0,0.5,0");
  EXPECT_THROW(writeTrajectoryCsv("/nonexistent-dir-x/a.csv", tr, Polyline({{0, 0}, {1, 0}})),
               std::runtime_error);
  fs::remove_all(dir);
}

TEST(MarkdownTables, AvoidanceSummaryBesideThePaper) {
  AvoidanceMetrics a, b;
  a.max_abs_lateral_deviation = 1.2;
  b.max_abs_lateral_deviation = 1.4;  // mean 1.3, s = sqrt(0.02) = 0.141
  a.paper_safety_margin = 1.05;
  b.paper_safety_margin = 0.85;
  a.avoidance_duration = 9.0;
  b.avoidance_duration = NAN;  // not detected in trial b
  const std::string t = avoidanceSummaryTable({a, b});
  EXPECT_NE(t.find("| Max. lateral deviation (m) | 1.300 ± 0.141 | 1.32 ± 0.08 |"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| Min. safety margin (m) | 0.950 ± 0.141 | 0.90 ± 0.07 |"), std::string::npos)
      << t;
  EXPECT_NE(t.find("| Avoidance duration, full excursion (s) | 9.000 (1 n/a) | 9.65 ± 0.15 |"),
            std::string::npos)
      << t;
  // Neither trial has stations (no obstacle cleared): the paper's span is n/a in both.
  EXPECT_NE(t.find("| Avoidance duration, paper's span (s) | n/a (2 n/a) | 9.65 ± 0.15 |"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("N = 2"), std::string::npos);
  const std::string trials = avoidanceTrialsTable({a, b});
  EXPECT_NE(trials.find("| 1 | 1.400 | 0.850 |"), std::string::npos) << trials;
}

TEST(MarkdownTables, WaypointRowsGroupRunsAndShowThePaper) {
  WaypointMetrics m1, m2;
  m1.mae = 0.01;
  m2.mae = 0.03;  // mean 0.02, s = sqrt(0.0002) = 0.0141
  m1.kappa_max_geometric = m2.kappa_max_geometric = 0.1;
  const std::string t = waypointTable({{"curved", 1.0, "clipped_p2p", m1},
                                       {"curved", 1.0, "clipped_p2p", m2},
                                       {"spiral", 0.5, "pure_pursuit", m1}});
  EXPECT_NE(t.find("| curved | 1.0 | clipped_p2p | 2 | 0.0200 ± 0.0141 | 0.0096 |"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| spiral | 0.5 | pure_pursuit | 1 | 0.0100 | — |"), std::string::npos) << t;
  std::istringstream rows(t);
  int count = 0;
  for (std::string l; std::getline(rows, l);) ++count;
  EXPECT_EQ(count, 4);  // header, separator, two groups
}

TEST(GnuplotPlots, WritesNonEmptyPngs) {
  if (!detectGnuplot().available) GTEST_SKIP() << detectGnuplot().message;
  const auto dir = scratchDir("plots");
  const auto tr = test::circleTrajectory(2.0, 0.5, 10.0, 0.1);
  Obstacles obs;
  obs.circles.push_back({1, 1, 0.3});
  obs.boxes.push_back({-1, 2, 0.4, 0.6, 0.3});
  obs.trunks.push_back({2, -1, 0.1});
  const auto top = dir / "top \"view\".png";  // quotes and spaces survive the quoting
  const auto r = plotTopDown(top.string(), "Trajectory", {{"clipped_p2p", tr}}, {{0, 0}, {4, 0}},
                             obs, {{1, 0}, {2, 0}});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GT(fs::file_size(top), 1000u);
  EXPECT_TRUE(fs::exists(dir / "top \"view\".gp"));
  TimeSeries s{"kappa", {}, {}};
  for (const auto& p : tr) {
    s.t.push_back(p.t);
    s.y.push_back(p.t > 4 && p.t < 5 ? NAN : p.omega / p.v);
  }
  const auto curv = dir / "curvature.png";
  const auto r2 = plotTimeSeries(curv.string(), "Curvature", "kappa (rad/m)", {s}, {-1.0, 1.0});
  ASSERT_TRUE(r2.ok) << r2.message;
  EXPECT_GT(fs::file_size(curv), 1000u);
  TimeSeries broken{"bad", {0, 1}, {0}};
  EXPECT_FALSE(plotTimeSeries((dir / "bad.png").string(), "x", "y", {broken}).ok);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace orchard_nav::evaluation
