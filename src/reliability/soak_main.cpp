// orchard_nav_soak: a load test of perception -> planner -> track_controller, the three started
// as separate processes from their shipped params/<node>.yaml (system clock). The soak node
// plays the LiDAR and the localisation: 64 × 2048 Ouster-layout clouds of an orchard row
// (soak_scan.hpp) at 10 Hz on /ouster/points, /odom at 50 Hz of a robot driving +x at 0.5 m/s,
// and a straight 4 km task on /plan. It records /obstacle_points, /local_plan and /cmd_vel and
// reports, for the duration asked:
//   - the resident memory (VmRSS) of each node and of itself over time, and its growth from the
//     end of the warm-up to the end of the run;
//   - the clouds published, and those dropped (never seen on /obstacle_points);
//   - latency p50 / p99 / max per stage and end to end, as defined in soak_stats.hpp;
//   - unplanned stops: zero Twists after the warm-up (every input keeps coming, the task never
//     ends), grouped into stops when less than 0.2 s apart.
// Usage: orchard_nav_soak [--duration 60] [--warmup 15] [--sample-period 5] [--columns 2048]
//                         [--csv FILE] [--log-dir DIR]
// The domain is ROS_DOMAIN_ID (scripts/soak.sh: 77), or a free one when unset, held by a lock
// for the run (soak_domain.hpp). Node logs go to --log-dir.
// DDS-Security: with ROS_SECURITY_ENABLE=true, ROS_SECURITY_KEYSTORE (scripts/make_keystore.sh
// with params/security/policy.xml and src/reliability/soak_policy.xml) and
// ROS_SECURITY_ENCLAVE_OVERRIDE=/orchard_nav/soak, each node runs in its own enclave, every
// topic encrypted: the figures then include the encryption (docs/security.md).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>

#include "message_conversions.hpp"
#include "orchard_nav/ros/node.hpp"
#include "orchard_nav/ros/signal_watcher.hpp"
#include "orchard_nav/ros/time.hpp"
#include "orchard_nav/runner/child_process.hpp"
#include "sample_loop.hpp"
#include "soak_domain.hpp"
#include "soak_scan.hpp"
#include "soak_stats.hpp"

namespace {

using namespace orchard_nav;
using reliability::LatencyRecord;
using Clock = std::chrono::steady_clock;

std::int64_t systemNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

struct Options {
  double duration = 60.0, warmup = 15.0, sample_period = 5.0, speed = 0.5, rate = 10.0;
  std::uint32_t columns = 2048;
  std::string csv, events, log_dir = "/tmp/orchard_nav_soak";
  bool container = false;  // the three nodes in one orchard_nav_container (one participant)
  bool isolated = false;   // with container: its --isolated (an executor thread per node)
};

const std::vector<std::string> kProcesses = {"perception", "planner", "track_controller", "soak"};

void printStage(const char* name, const std::vector<double>& v) {
  std::printf("  %-34s n %6zu  p50 %7.1f  p99 %7.1f  max %7.1f ms\n", name, v.size(),
              reliability::percentile(v, 50), reliability::percentile(v, 99),
              reliability::percentile(v, 100));
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "orchard_nav_soak: 10 Hz 64 x N clouds through perception -> planner -> "
      "track_controller; resident memory, dropped clouds, latency per stage"};
  app.add_option("--duration", o.duration, "run length after start-up [s]")
      ->check(CLI::PositiveNumber);
  app.add_option("--warmup", o.warmup, "excluded from growth and latency [s]")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--sample-period", o.sample_period, "RSS sampling period [s]")
      ->check(CLI::PositiveNumber);
  app.add_option("--columns", o.columns, "LiDAR columns (width)")->check(CLI::Range(512, 4096));
  app.add_option("--csv", o.csv, "write the RSS samples here");
  app.add_option("--events", o.events,
                 "write every cloud, obstacle cloud, plan and command time here");
  app.add_option("--log-dir", o.log_dir, "node logs");
  app.add_flag("--container", o.container,
               "run the nodes in one orchard_nav_container process (one participant) instead "
               "of three processes; the RSS rows then all show that process");
  app.add_flag("--isolated", o.isolated,
               "with --container: run the container with --isolated (an executor and thread "
               "per node, as component_container_isolated)");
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
  std::map<std::string, std::unique_ptr<runner::ChildProcess>> nodes;
  const std::map<std::string, std::string> executables = {
      {"perception", PERCEPTION_PATH},
      {"planner", PLANNER_PATH},
      {"track_controller", TRACK_CONTROLLER_PATH}};
  // With ROS_SECURITY_ENABLE=true every node runs in its own enclave of the keystore, as on a
  // secured robot (params/security/policy.xml); the soak itself in /orchard_nav/soak
  // (soak_policy.xml), given by the caller's ROS_SECURITY_ENCLAVE_OVERRIDE.
  const char* security = std::getenv("ROS_SECURITY_ENABLE");
  const bool secured = security != nullptr && std::string(security) == "true";
  if (o.container) {
    std::vector<std::string> env{domain->env()};
    if (secured) env.push_back("ROS_SECURITY_ENCLAVE_OVERRIDE=/orchard_nav/container");
    std::vector<std::string> argv_container = {CONTAINER_PATH, "--nodes",
                                               "perception,planner,track_controller"};
    if (o.isolated) argv_container.push_back("--isolated");
    argv_container.push_back("--ros-args");
    for (const auto& [name, exe] : executables) {
      argv_container.push_back("--params-file");
      argv_container.push_back(params + "/" + name + ".yaml");
    }
    nodes["container"] =
        std::make_unique<runner::ChildProcess>(argv_container, env, o.log_dir + "/container.log");
  } else {
    for (const auto& [name, exe] : executables) {
      std::vector<std::string> env{domain->env()};
      if (secured) env.push_back("ROS_SECURITY_ENCLAVE_OVERRIDE=/orchard_nav/" + name);
      nodes[name] = std::make_unique<runner::ChildProcess>(
          std::vector<std::string>{exe, "--ros-args", "--params-file",
                                   params + "/" + name + ".yaml"},
          env, o.log_dir + "/" + name + ".log");
    }
  }
  const auto pid_of = [&](const std::string& name) {
    if (name == "soak") return getpid();
    return nodes.at(o.container ? "container" : name)->pid();
  };

  ros::Context context(ros::ContextOptions{-1, false, 16u << 20});
  const ros::ShutdownBinding binding(signals, context.executor());
  ros::Node node(context, ros::NodeOptions{"soak", "/", {}});
  node.finishParameters();
  auto cloud_pub =
      node.createPublisher<sensor_msgs::msg::PointCloud2>("/ouster/points", ros::Qos::sensorData());
  auto odom_pub = node.createPublisher<nav_msgs::msg::Odometry>("/odom", ros::Qos::defaults(10));
  auto task_pub = node.createPublisher<nav_msgs::msg::Path>("/plan", ros::Qos::latched());

  std::mutex mutex;
  LatencyRecord record;
  // Every input keeps coming and the 4 km task never ends, so after the start-up any zero Twist
  // is an unplanned stop (a fail-safe timeout reached by a late input, or a planner stop).
  std::vector<std::int64_t> zero_commands;
  auto obstacles_sub = node.createSubscription<sensor_msgs::msg::PointCloud2>(
      "/obstacle_points", ros::Qos::defaults(10),
      [&](const std::shared_ptr<const sensor_msgs::msg::PointCloud2>& m) {
        const std::int64_t now = systemNowNs();
        std::lock_guard<std::mutex> lock(mutex);
        record.obstacles.push_back({ros::toNanoseconds(m->header().stamp()), now});
      });
  auto plan_sub = node.createSubscription<nav_msgs::msg::Path>(
      "/local_plan", ros::Qos::defaults(10),
      [&](const std::shared_ptr<const nav_msgs::msg::Path>& m) {
        const std::int64_t now = systemNowNs();
        std::lock_guard<std::mutex> lock(mutex);
        record.plans.push_back({ros::toNanoseconds(m->header().stamp()), now});
      });
  auto cmd_sub = node.createSubscription<geometry_msgs::msg::Twist>(
      "/cmd_vel", ros::Qos::defaults(10),
      [&](const std::shared_ptr<const geometry_msgs::msg::Twist>& m) {
        const std::int64_t now = systemNowNs();
        std::lock_guard<std::mutex> lock(mutex);
        record.commands.push_back(now);
        if (m->linear().x() == 0.0 && m->angular().z() == 0.0) zero_commands.push_back(now);
      });

  // The robot drives +x at o.speed from the moment the soak starts (open loop: the commands are
  // measured, not applied, so the load does not depend on the controller's behaviour).
  const auto t0 = Clock::now();
  const auto robotX = [&] {
    return o.speed * std::chrono::duration<double>(Clock::now() - t0).count();
  };
  auto odom_timer = node.createTimer(std::chrono::milliseconds(20), [&] {
    nav_msgs::msg::Odometry odom;
    odom.header().stamp(ros::timeFromNanoseconds(systemNowNs()));
    odom.header().frame_id("odom");
    odom.child_frame_id("base_link");
    odom.pose().pose().position().x(robotX());
    odom.pose().pose().orientation().w(1.0);
    odom.twist().twist().linear().x(o.speed);
    odom_pub->publish(odom);
  });
  nav_msgs::msg::Path task;
  task.header().frame_id("odom");
  for (int i = 0; i <= 8000; ++i) {
    geometry_msgs::msg::PoseStamped p;
    p.header().frame_id("odom");
    p.pose().position().x(0.5 * i);
    p.pose().orientation().w(1.0);
    task.poses().push_back(p);
  }
  task_pub->publish(task);

  std::printf("starting perception, planner, track_controller (logs in %s)\n", o.log_dir.c_str());
  const bool up = context.executor().spinUntil(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return cloud_pub->matchedSubscriptions() > 0 && !record.commands.empty() &&
               task_pub->matchedSubscriptions() > 0;
      },
      std::chrono::seconds(30));
  if (!up) {
    std::fprintf(stderr, "the nodes did not come up within 30 s (see %s)\n", o.log_dir.c_str());
    return 1;
  }

  // Clouds from their own thread, so that generating 6 MB does not delay the receive times
  // taken on the executor thread. The stamp is set just before publish().
  reliability::ScanParameters scan_parameters;
  scan_parameters.columns = o.columns;
  const auto start = Clock::now();
  const std::int64_t start_ns = systemNowNs();
  const auto end = start + std::chrono::duration<double>(o.duration);
  std::thread clouds([&] {
    reliability::ScanGenerator generator(scan_parameters);
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate));
    auto next = Clock::now();
    while (!stop && Clock::now() < end) {
      auto message = components::msg_conv::toPointCloud2(generator.scan(robotX(), 0));
      const std::int64_t stamp = systemNowNs();
      message.header().stamp(ros::timeFromNanoseconds(stamp));
      cloud_pub->publish(message);
      {
        std::lock_guard<std::mutex> lock(mutex);
        record.clouds_published.push_back(stamp);
      }
      next += period;
      std::this_thread::sleep_until(next);
    }
  });

  std::vector<reliability::RssSample> samples;
  const auto sample = [&] {
    reliability::RssSample s{std::chrono::duration<double>(Clock::now() - start).count(), {}};
    for (const std::string& name : kProcesses) {
      s.kb.push_back(reliability::residentKilobytes(pid_of(name)));
    }
    samples.push_back(s);
    std::size_t published = 0, seen = 0, plans = 0, commands = 0;
    {
      std::lock_guard<std::mutex> lock(mutex);
      published = record.clouds_published.size();
      seen = record.obstacles.size();
      plans = record.plans.size();
      commands = record.commands.size();
    }
    std::printf(
        "t %6.1f s  RSS MB: perception %6.1f planner %6.1f controller %6.1f soak %6.1f"
        "  | clouds %zu, obstacle clouds %zu, plans %zu, cmd_vel %zu\n",
        s.t, s.kb[0] / 1024.0, s.kb[1] / 1024.0, s.kb[2] / 1024.0, s.kb[3] / 1024.0, published,
        seen, plans, commands);
    std::fflush(stdout);
  };
  std::printf("soak: %.0f s (warm-up %.0f s), 64 x %u clouds at %.0f Hz, %s, DDS-Security %s\n",
              o.duration, o.warmup, o.columns, o.rate,
              !o.container ? "nodes as three processes"
              : o.isolated ? "nodes in one orchard_nav_container --isolated (a thread per node)"
                           : "nodes in one orchard_nav_container (one executor thread)",
              context.secured() ? "on (every node in its enclave)" : "off");
  sample();
  reliability::spinAndSample(context, start, end, o.sample_period, stop, sample);
  clouds.join();
  context.executor().spinUntil([] { return false; }, std::chrono::milliseconds(500));
  for (const auto& [name, child] : nodes) {
    if (!child->running()) std::printf("WARNING: %s exited during the soak\n", name.c_str());
  }

  // Figures after the warm-up; the last 0.5 s of clouds may still be in flight, so excluded.
  const std::int64_t from = start_ns + static_cast<std::int64_t>(1e9 * o.warmup);
  const std::int64_t to = start_ns + static_cast<std::int64_t>(1e9 * (o.duration - 0.5));
  reliability::StageLatencies stages;
  {
    std::lock_guard<std::mutex> lock(mutex);
    stages = reliability::stageLatencies(record, from, to);
  }
  std::printf("\n=== soak summary: %.0f s, 64 x %u at %.0f Hz, figures after %.0f s warm-up ===\n",
              o.duration, o.columns, o.rate, o.warmup);
  std::printf("clouds published %zu, dropped %zu (%.2f %%)\n", stages.published, stages.dropped,
              stages.published ? 100.0 * stages.dropped / stages.published : 0.0);
  printStage("1 cloud stamp -> /obstacle_points", stages.perception);
  printStage("2 /obstacle_points -> /local_plan", stages.planner);
  printStage("3 /local_plan -> next /cmd_vel", stages.controller);
  printStage("1+2 cloud stamp -> /local_plan", stages.cloud_to_plan);
  printStage("end to end (stamp -> /cmd_vel)", stages.end_to_end);
  {
    std::lock_guard<std::mutex> lock(mutex);
    std::size_t zeros = 0, episodes = 0;
    std::int64_t previous = 0;
    for (const std::int64_t t : zero_commands) {
      if (t < from || t > to) continue;
      ++zeros;
      if (previous == 0 || t - previous > 200'000'000) ++episodes;  // 2 ticks apart: a new stop
      previous = t;
    }
    std::printf("unplanned stops: %zu (%zu zero Twists) after the warm-up\n", episodes, zeros);
  }
  reliability::printRssGrowth(samples, kProcesses, o.warmup);
  if (!o.csv.empty()) reliability::writeRssCsv(o.csv, samples, kProcesses);
  if (!o.events.empty()) {
    std::lock_guard<std::mutex> lock(mutex);
    std::ofstream out(o.events);
    out << "kind,stamp_ns,received_ns\n";
    for (const auto s : record.clouds_published) out << "cloud," << s << ",\n";
    for (const auto& e : record.obstacles)
      out << "obstacles," << e.stamp_ns << ',' << e.received_ns << '\n';
    for (const auto& e : record.plans) out << "plan," << e.stamp_ns << ',' << e.received_ns << '\n';
    for (const auto c : record.commands) out << "cmd_vel,," << c << '\n';
  }
  odom_timer.reset();
  cmd_sub.reset();
  plan_sub.reset();
  obstacles_sub.reset();
  for (const char* name : {"track_controller", "planner", "perception", "container"}) {
    nodes.erase(name);
  }
  return 0;
}
