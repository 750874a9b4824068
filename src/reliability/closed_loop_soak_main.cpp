// orchard_nav_closed_loop_soak: the avoidance scenario driven back to back, closed loop, for a
// long time (scripts/soak.sh --closed-loop; docs/reliability.md section 4). It starts the sim
// (LiDAR on, real_time_factor 1, closed_loop_world.yaml: three rows, a box in each alley),
// perception, planner and track_controller as separate long-lived processes from
// params/<node>.yaml, the three with use_sim_time (or the system clock: --wall-clock), and gives
// the planner one trial after the other on /plan: a half loop of the two alleys with a headland
// turn (closed_loop.hpp), each ending where the next begins, so that the sim never restarts. It
// reports:
//   - VmRSS of every process over time (CSV and a gnuplot PNG), and its growth after warm-up;
//   - the LiDAR scans lost before /obstacle_points (gaps in the 10 Hz stamp sequence);
//   - latency from a scan's instant to /cmd_vel, per stage (soak_stats.hpp). The sim stamps
//     with sim time, so a stamp S is taken to wall time at the reception of the /clock sample
//     of time S (the sim publishes it in the same step, just before converting and publishing
//     the scan): the figures include that conversion;
//   - collisions (/sim/collision), trials that reached their goal (at rest within 0.3 m of the
//     path end) and their times;
//   - unplanned stops: zero Twists during a trial, after the robot first drove, farther than
//     1 m from the goal, grouped into stops when less than 0.2 s apart; each with the longest
//     /clock gap before it, since a sim that cannot keep real time on a loaded machine delivers
//     its scans and odometry late, which a robot's sensors do not.
// The domain: as orchard_nav_soak (ROS_DOMAIN_ID or a free one, locked for the run,
// soak_domain.hpp). Usage: orchard_nav_closed_loop_soak [--duration 1800] [--warmup 120]
// [--sample-period 10]
//        [--columns 1024] [--wall-clock] [--csv FILE] [--plot FILE.png] [--log-dir DIR]
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>

#include "closed_loop.hpp"
#include "orchard_nav/evaluation/gnuplot_plots.hpp"
#include "orchard_nav/ros/node.hpp"
#include "orchard_nav/ros/signal_watcher.hpp"
#include "orchard_nav/ros/time.hpp"
#include "orchard_nav/runner/child_process.hpp"
#include "sample_loop.hpp"
#include "soak_domain.hpp"
#include "soak_stats.hpp"

namespace {

using namespace orchard_nav;
using Clock = std::chrono::steady_clock;

std::int64_t systemNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

struct Options {
  double duration = 1800.0, warmup = 120.0, sample_period = 10.0, trial_timeout = 240.0;
  std::int64_t columns = 1024;
  bool wall_clock = false;
  std::string csv, plot, log_dir = "/tmp/orchard_nav_closed_loop_soak";
};

constexpr double kGoalTolerance = 0.3;  // [m], as params/scenarios/orchard_avoidance.yaml
constexpr double kRestSpeed = 0.02;     // [m/s]
constexpr double kNearGoal = 1.0;       // [m]: zero Twists closer than this are the goal stop
constexpr double kDrivingSpeed = 0.2;   // [m/s]: the trial has started once this is reached
constexpr std::int64_t kStopGap_ns = 200'000'000;
constexpr std::int64_t kScanPeriod_ns = 100'000'000;  // the sim's LiDAR, 10 Hz
// A /clock gap this long (the sim publishes it at 100 Hz) means the sim, i.e. the robot's
// sensors, fell behind real time: its LiDAR scan or odometry came late at every node.
constexpr std::int64_t kSimLate_ns = 100'000'000;
const std::vector<std::string> kProcesses = {"sim", "perception", "planner", "track_controller",
                                             "soak"};

nav_msgs::msg::Path taskMessage(const std::vector<reliability::LoopPose>& poses) {
  nav_msgs::msg::Path path;
  path.header().frame_id("odom");
  for (const auto& p : poses) {
    geometry_msgs::msg::PoseStamped s;
    s.header().frame_id("odom");
    s.pose().position().x(p.x);
    s.pose().position().y(p.y);
    s.pose().orientation().z(std::sin(p.yaw / 2.0));
    s.pose().orientation().w(std::cos(p.yaw / 2.0));
    path.poses().push_back(s);
  }
  return path;
}

void printStage(const char* name, const std::vector<double>& v) {
  std::printf("  %-34s n %6zu  p50 %7.1f  p99 %7.1f  max %7.1f ms\n", name, v.size(),
              reliability::percentile(v, 50), reliability::percentile(v, 99),
              reliability::percentile(v, 100));
}

struct Trial {
  int index = 0;
  Clock::time_point started;
  double started_sim = 0.0;  ///< [s] sim time (the sim may run slower than real time)
  reliability::LoopPose goal;
  bool drove = false;
};

struct Truth {
  double x = 0.0, y = 0.0, speed = 0.0, t = 0.0;  ///< t: the sample's sim time [s]
  bool valid = false;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"orchard_nav_closed_loop_soak: the avoidance scenario back to back, closed loop"};
  app.add_option("--duration", o.duration, "run length after start-up [s]")
      ->check(CLI::PositiveNumber);
  app.add_option("--warmup", o.warmup, "excluded from growth, latency and stops [s]")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--sample-period", o.sample_period, "RSS sampling period [s]")
      ->check(CLI::PositiveNumber);
  app.add_option("--trial-timeout", o.trial_timeout,
                 "a trial not at its goal after this much sim time failed [s]")
      ->check(CLI::PositiveNumber);
  app.add_option("--columns", o.columns, "the sim's LiDAR columns")
      ->check(CLI::IsMember({1024, 2048}));
  app.add_flag("--wall-clock", o.wall_clock,
               "run perception, planner and track_controller on the system clock instead of "
               "use_sim_time (a sim that falls behind real time then looks like late sensors)");
  app.add_option("--csv", o.csv, "write the RSS samples here");
  app.add_option("--plot", o.plot, "draw RSS over time here (PNG, gnuplot)");
  app.add_option("--log-dir", o.log_dir, "node logs");
  CLI11_PARSE(app, argc, argv);
  if (o.warmup >= o.duration) {
    std::fprintf(stderr, "--warmup must be shorter than --duration\n");
    return 2;
  }

  std::unique_ptr<reliability::SoakDomain> domain;
  try {
    domain = std::make_unique<reliability::SoakDomain>();
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::printf("ROS domain %d\n", domain->id());
  std::atomic<bool> stop{false};
  ros::SignalWatcher signals([&](int) { stop = true; });  // before any thread exists

  std::filesystem::create_directories(o.log_dir);
  const std::string params = PARAMS_DIR;
  const auto start_x = reliability::kLoopWestX;
  const std::map<std::string, std::vector<std::string>> commands = {
      {"sim",
       {SIM_PATH, "--ros-args", "--params-file", params + "/sim.yaml", "-p",
        "world_file:=" CLOSED_LOOP_WORLD, "-p", "lidar_columns:=" + std::to_string(o.columns), "-p",
        "initial_pose:=[" + std::to_string(start_x) + ", 0.0, 0.0]"}},
      // As the avoidance scenario: obstacles up to robot height, below the canopies.
      {"perception",
       {PERCEPTION_PATH, "--ros-args", "--params-file", params + "/perception.yaml", "-p",
        "crop.max_z:=1.1"}},
      {"planner", {PLANNER_PATH, "--ros-args", "--params-file", params + "/planner.yaml"}},
      {"track_controller",
       {TRACK_CONTROLLER_PATH, "--ros-args", "--params-file", params + "/track_controller.yaml"}}};
  std::map<std::string, std::unique_ptr<runner::ChildProcess>> nodes;
  for (auto [name, argv_of] : commands) {
    // As a ROS 2 stack on a simulator: every timeout of the fail-safe is then sim time, and a sim
    // that cannot keep real time on a loaded machine is a world that runs slower, not a sensor
    // that is late.
    if (name != "sim" && !o.wall_clock) {
      argv_of.insert(argv_of.end(), {"-p", "use_sim_time:=true"});
    }
    nodes[name] = std::make_unique<runner::ChildProcess>(
        argv_of, std::vector<std::string>{domain->env()}, o.log_dir + "/" + name + ".log");
  }

  ros::Context context(ros::ContextOptions{-1, false, 16u << 20});
  const ros::ShutdownBinding binding(signals, context.executor());
  ros::Node node(context, ros::NodeOptions{"closed_loop_soak", "/", {}});
  node.finishParameters();
  auto task_pub = node.createPublisher<nav_msgs::msg::Path>("/plan", ros::Qos::latched());

  // Every callback runs on this thread (the executor's), as do the trial timer and the report.
  reliability::SimToWall sim_to_wall;
  std::vector<std::int64_t> clock_received;
  std::vector<std::pair<std::int64_t, std::int64_t>> obstacles;  // (sim stamp, received)
  std::vector<std::pair<std::int64_t, std::int64_t>> plans;      // (node-clock stamp, received)
  std::vector<std::int64_t> cmd_received;                        // reception of every /cmd_vel
  std::vector<std::int64_t> unplanned_zeros;
  std::size_t commands_received = 0;
  Truth truth;
  std::vector<std::string> collisions;
  auto clock_sub = node.createSubscription<rosgraph_msgs::msg::Clock>(
      "/clock", ros::Qos::sensorData(100),
      [&](const std::shared_ptr<const rosgraph_msgs::msg::Clock>& m) {
        const std::int64_t now = systemNowNs();
        sim_to_wall.add(ros::toNanoseconds(m->clock()), now);
        clock_received.push_back(now);
      });
  auto obstacles_sub = node.createSubscription<sensor_msgs::msg::PointCloud2>(
      "/obstacle_points", ros::Qos::defaults(10),
      [&](const std::shared_ptr<const sensor_msgs::msg::PointCloud2>& m) {
        obstacles.emplace_back(ros::toNanoseconds(m->header().stamp()), systemNowNs());
      });
  auto plan_sub = node.createSubscription<nav_msgs::msg::Path>(
      "/local_plan", ros::Qos::defaults(10),
      [&](const std::shared_ptr<const nav_msgs::msg::Path>& m) {
        plans.emplace_back(ros::toNanoseconds(m->header().stamp()), systemNowNs());
      });
  auto truth_sub = node.createSubscription<nav_msgs::msg::Odometry>(
      "/sim/ground_truth", ros::Qos::bestEffortLatest(),
      [&](const std::shared_ptr<const nav_msgs::msg::Odometry>& m) {
        truth = {m->pose().pose().position().x(), m->pose().pose().position().y(),
                 std::hypot(m->twist().twist().linear().x(), m->twist().twist().linear().y()),
                 ros::toSeconds(m->header().stamp()), true};
      });
  auto collision_sub = node.createSubscription<geometry_msgs::msg::PoseStamped>(
      "/sim/collision", ros::Qos::latched(),
      [&](const std::shared_ptr<const geometry_msgs::msg::PoseStamped>& m) {
        char text[160];
        std::snprintf(text, sizeof text, "sim t %.2f s at (%.2f, %.2f)",
                      ros::toSeconds(m->header().stamp()), m->pose().position().x(),
                      m->pose().position().y());
        collisions.emplace_back(text);
      });

  std::optional<Trial> trial;
  const auto distanceToGoal = [&] {
    return std::hypot(truth.x - trial->goal.x, truth.y - trial->goal.y);
  };
  auto cmd_sub = node.createSubscription<geometry_msgs::msg::Twist>(
      "/cmd_vel", ros::Qos::defaults(10),
      [&](const std::shared_ptr<const geometry_msgs::msg::Twist>& m) {
        const std::int64_t now = systemNowNs();
        cmd_received.push_back(now);
        ++commands_received;
        const bool zero = m->linear().x() == 0.0 && m->angular().z() == 0.0;
        if (zero && trial && trial->drove && truth.valid && distanceToGoal() > kNearGoal) {
          unplanned_zeros.push_back(now);
        }
      });

  std::printf("starting sim, perception, planner, track_controller (logs in %s)\n",
              o.log_dir.c_str());
  const bool up = context.executor().spinUntil(
      [&] {
        return truth.valid && !obstacles.empty() && task_pub->matchedSubscriptions() > 0 &&
               commands_received > 0;
      },
      std::chrono::seconds(60));
  if (!up) {
    std::fprintf(stderr, "the nodes did not come up within 60 s (see %s)\n", o.log_dir.c_str());
    return 1;
  }

  struct TrialResult {
    int index;
    bool reached;
    double sim_seconds, wall_seconds;
  };
  std::vector<TrialResult> results;
  const auto start = Clock::now();
  const std::int64_t start_ns = systemNowNs();
  const auto end = start + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(o.duration));
  const auto startTrial = [&](int index) {
    const auto poses = reliability::loopTrialPath(index, 0.5);
    trial = Trial{index, Clock::now(), truth.t, poses.back(), false};
    task_pub->publish(taskMessage(poses));
  };
  startTrial(0);
  auto trial_timer = node.createTimer(std::chrono::milliseconds(100), [&] {
    if (!trial || !truth.valid) return;
    if (truth.speed > kDrivingSpeed) trial->drove = true;
    const double sim_elapsed = truth.t - trial->started_sim;
    const bool reached =
        trial->drove && distanceToGoal() < kGoalTolerance && truth.speed < kRestSpeed;
    if (!reached && sim_elapsed < o.trial_timeout) return;
    const double wall = std::chrono::duration<double>(Clock::now() - trial->started).count();
    results.push_back({trial->index, reached, sim_elapsed, wall});
    std::printf("trial %d: %s after %.1f s of sim time (%.1f s wall; %.2f m from the goal)\n",
                trial->index, reached ? "at its goal" : "TIMED OUT", sim_elapsed, wall,
                distanceToGoal());
    std::fflush(stdout);
    if (Clock::now() < end) {
      startTrial(trial->index + 1);
    } else {
      trial.reset();
    }
  });

  std::vector<reliability::RssSample> samples;
  const auto sample = [&] {
    reliability::RssSample s{std::chrono::duration<double>(Clock::now() - start).count(), {}};
    for (const std::string& name : kProcesses) {
      s.kb.push_back(
          reliability::residentKilobytes(name == "soak" ? getpid() : nodes.at(name)->pid()));
    }
    samples.push_back(s);
    std::printf("t %6.0f s  RSS MB:", s.t);
    for (std::size_t i = 0; i < kProcesses.size(); ++i) {
      std::printf(" %s %.1f", kProcesses[i].c_str(), s.kb[i] / 1024.0);
    }
    std::printf("  | trials %zu, obstacle clouds %zu, cmd_vel %zu, unplanned zero Twists %zu\n",
                results.size(), obstacles.size(), commands_received, unplanned_zeros.size());
    std::fflush(stdout);
  };
  std::printf("closed-loop soak: %.0f s (warm-up %.0f s), sim LiDAR 64 x %lld at 10 Hz\n",
              o.duration, o.warmup, static_cast<long long>(o.columns));
  sample();
  reliability::spinAndSample(context, start, end, o.sample_period, stop, sample);
  trial_timer.reset();
  context.executor().spinUntil([] { return false; }, std::chrono::milliseconds(500));
  for (const auto& [name, child] : nodes) {
    if (!child->running()) std::printf("WARNING: %s exited during the soak\n", name.c_str());
  }

  // Latency chains on the wall clock: scan stamps mapped through /clock.
  reliability::ClosedLoopRecord chain;
  std::vector<std::int64_t> received_stamps;
  for (const auto& [stamp, received] : obstacles) {
    received_stamps.push_back(stamp);
    chain.scans.push_back({stamp, *sim_to_wall.wall(stamp), received});
  }
  std::sort(received_stamps.begin(), received_stamps.end());
  for (const std::int64_t s : reliability::expectedScanStamps(received_stamps, kScanPeriod_ns)) {
    chain.scans_expected_wall.push_back(*sim_to_wall.wall(s));
  }
  for (const auto& [stamp, received] : plans) chain.plans.push_back({stamp, received});
  chain.commands = cmd_received;
  const std::int64_t from = start_ns + static_cast<std::int64_t>(1e9 * o.warmup);
  const std::int64_t to = systemNowNs() - 1'000'000'000;
  const reliability::StageLatencies stages =
      reliability::closedLoopLatencies(chain, from, to, o.wall_clock);

  std::printf(
      "\n=== closed-loop soak summary: %.0f s, sim LiDAR 64 x %lld, after %.0f s warm-up ===\n",
      o.duration, static_cast<long long>(o.columns), o.warmup);
  std::size_t reached = 0;
  double longest = 0.0, total = 0.0;
  for (const auto& r : results) {
    reached += r.reached ? 1 : 0;
    total += r.sim_seconds;
    if (r.reached) longest = std::max(longest, r.sim_seconds);
  }
  std::printf(
      "trials finished %zu, at their goal %zu (sim time per trial: mean %.1f s, longest %.1f "
      "s)%s\n",
      results.size(), reached, results.empty() ? 0.0 : total / results.size(), longest,
      trial ? ", one more still running at the end" : "");
  std::printf("collisions: %zu%s%s\n", collisions.size(), collisions.empty() ? "" : ", first ",
              collisions.empty() ? "" : collisions.front().c_str());
  std::printf("LiDAR scans %zu, lost before /obstacle_points %zu (%.2f %%)\n", stages.published,
              stages.dropped, stages.published ? 100.0 * stages.dropped / stages.published : 0.0);
  printStage("1 scan -> /obstacle_points", stages.perception);
  printStage("2 /obstacle_points -> /local_plan", stages.planner);
  printStage("3 /local_plan -> next /cmd_vel", stages.controller);
  printStage("end to end (scan -> /cmd_vel)", stages.end_to_end);
  std::vector<std::int64_t> counted;
  for (const std::int64_t t : unplanned_zeros) {
    if (t >= from) counted.push_back(t);
  }
  const auto stops = reliability::groupEpisodes(counted, kStopGap_ns);
  std::printf("unplanned stops: %zu (%zu zero Twists) after the warm-up\n", stops.size(),
              counted.size());
  std::size_t sim_late = 0;
  for (const std::int64_t t : stops) {
    // The inputs a fail-safe timeout judges came from the sim in the 0.5 s before the stop.
    const std::int64_t gap = reliability::longestGap(clock_received, t - 500'000'000, t);
    const bool late = gap > kSimLate_ns;
    sim_late += late ? 1 : 0;
    std::printf("  at t = %.1f s, longest /clock gap in the 0.5 s before: %.0f ms%s\n",
                (t - start_ns) / 1e9, gap / 1e6, late ? " (the sim was late)" : "");
  }
  std::printf("  of which %zu while the sim itself was late (a /clock gap > %.0f ms)\n", sim_late,
              kSimLate_ns / 1e6);
  reliability::printRssGrowth(samples, kProcesses, o.warmup);
  if (!o.csv.empty()) reliability::writeRssCsv(o.csv, samples, kProcesses);
  if (!o.plot.empty()) {
    std::vector<evaluation::TimeSeries> series;
    for (std::size_t i = 0; i < kProcesses.size(); ++i) {
      evaluation::TimeSeries line{kProcesses[i], {}, {}};
      for (const auto& s : samples) {
        line.t.push_back(s.t);
        line.y.push_back(s.kb[i] / 1024.0);
      }
      series.push_back(std::move(line));
    }
    const auto outcome = evaluation::plotTimeSeries(
        o.plot, "closed-loop soak: resident memory per process", "VmRSS [MB]", series);
    std::printf("plot %s: %s\n", o.plot.c_str(), outcome.ok ? "written" : outcome.message.c_str());
  }
  cmd_sub.reset();
  for (const char* name : {"track_controller", "planner", "perception", "sim"}) nodes.erase(name);
  return 0;
}
