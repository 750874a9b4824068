// The avoidance smoke scenario (params/scenarios/ci_smoke.yaml: a box 5 m ahead in an orchard
// row, perception from the simulated LiDAR) through `orchard_nav run --keystore`: every node
// in Enforce mode in its enclave (/orchard_nav/sim, perception, planner, track_controller) and
// the runner's participant (mission, recording) in /orchard_nav/runner, with the permissions
// of params/security/policy.xml (default DENY: a topic a node opens that its permissions lack
// makes it exit, which ends the trial). The run must pass the report's checks as the unsecured
// run (test/runner) does. The runner refuses to run unless its own participant is secured, and
// the governance admits no unauthenticated participant, so a node that came up unsecured could
// not have exchanged a sample with it. And a keystore without the runner's enclaves is refused
// up front.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "child_process.hpp"
#include "domain_lease.hpp"

namespace orchard_nav::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string nodeLogs(const fs::path& trial) {
  std::string all;
  for (const char* name : {"sim", "perception", "planner", "track_controller"}) {
    all += std::string("\n--- ") + name + ":\n" + readFile(trial / (std::string(name) + ".log"));
  }
  return all;
}

TEST(SecuredRunner, AvoidanceSmokeScenarioPassesWithEveryNodeInItsEnclave) {
  const DomainLease lease;
  const fs::path root =
      fs::path(::testing::TempDir()) / ("secured_runner_" + std::to_string(lease.id()));
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path keystore = root / "keystore";
  ASSERT_EQ(std::system((std::string(SOURCE_DIR) + "/scripts/make_keystore.sh " +
                         keystore.string() + " --domain " + std::to_string(lease.id()) + " > " +
                         (root / "make_keystore.log").string() + " 2>&1")
                            .c_str()),
            0)
      << readFile(root / "make_keystore.log");

  const fs::path out = root / "run";
  ChildProcess run({CLI_PATH, "run", SOURCE_DIR "/params/scenarios/ci_smoke.yaml", "--out",
                    out.string(), "--keystore", keystore.string()},
                   {lease.env(), lease.heldEnv()}, (root / "run.log").string());
  const int status = run.wait(240s);
  const std::string report = readFile(out / "report.md");
  const std::string logs = readFile(root / "run.log") + nodeLogs(out / "trial_01");
  ASSERT_EQ(status, 0) << logs;
  EXPECT_NE(readFile(root / "run.log").find("secured with " + fs::canonical(keystore).string()),
            std::string::npos)
      << logs;
  EXPECT_NE(report.find("PASS trial 1: reached the goal"), std::string::npos) << report << logs;
  EXPECT_NE(report.find("PASS trial 1: no collision"), std::string::npos) << report << logs;
  // The runner's secured participant recorded the trial (its readers matched the secured
  // writers), not just an empty file.
  EXPECT_GT(fs::file_size(out / "trial_01" / "trial.mcap"), 100000u);
}

TEST(SecuredRunner, KeystoreWithoutTheRunnersEnclaveIsRefused) {
  const DomainLease lease;
  const fs::path root =
      fs::path(::testing::TempDir()) / ("secured_runner_empty_" + std::to_string(lease.id()));
  fs::remove_all(root);
  fs::create_directories(root / "keystore" / "enclaves");
  ChildProcess run({CLI_PATH, "run", SOURCE_DIR "/params/scenarios/ci_smoke.yaml", "--out",
                    (root / "run").string(), "--keystore", (root / "keystore").string()},
                   {lease.env(), lease.heldEnv()}, (root / "run.log").string());
  EXPECT_EQ(run.wait(60s), 1);
  const std::string log = readFile(root / "run.log");
  EXPECT_NE(log.find("no enclaves/orchard_nav/runner"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(root / "run" / "trial_01" / "sim.log")) << "no node should start";
}

}  // namespace
}  // namespace orchard_nav::test
