// The sim node's world file: sections, defaults and the keys the node owns.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "sim_world_file.hpp"

namespace orchard_nav::components {
namespace {

class SimWorldFileTest : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    path_ = "/tmp/orchard_nav_sim_world_" + std::to_string(getpid()) + ".yaml";
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override {
    if (!path_.empty()) std::remove(path_.c_str());
  }
  std::string path_;
};

std::string errorOf(const std::string& path) {
  try {
    loadSimWorldFile(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST_F(SimWorldFileTest, EmptyPathGivesTheCoreDefaults) {
  const SimWorldFile f = loadSimWorldFile("");
  EXPECT_EQ(f.world.rows.count, 2);
  EXPECT_DOUBLE_EQ(f.world.rows.spacing, 4.5);
  EXPECT_TRUE(f.world.boxes.empty());
  EXPECT_EQ(f.simulator.lidar.beams, 64);
}

TEST_F(SimWorldFileTest, ReadsWorldAndSimSectionsAndIgnoresTheRunnersKeys) {
  const SimWorldFile f = loadSimWorldFile(write(R"(
trials: 10
world:
  rows: {count: 3, spacing: 5.0}
  boxes: [{name: crate, x: 6.0, y: 0.1}]
sim:
  follow_terrain: false
  vehicle: {length: 1.5}
  lidar.mount_z: 1.1
)"));
  EXPECT_EQ(f.world.rows.count, 3);
  EXPECT_DOUBLE_EQ(f.world.rows.spacing, 5.0);
  ASSERT_EQ(f.world.boxes.size(), 1u);
  EXPECT_EQ(f.world.boxes[0].name, "crate");
  EXPECT_FALSE(f.simulator.follow_terrain);
  EXPECT_DOUBLE_EQ(f.simulator.vehicle.length, 1.5);
  EXPECT_DOUBLE_EQ(f.simulator.lidar.mount_z, 1.1);
}

TEST_F(SimWorldFileTest, NodeOwnedKeysAreErrorsNamingTheParameter) {
  const std::string dt = errorOf(write("sim: {physics_dt: 0.02}\n"));
  EXPECT_NE(dt.find("sim.physics_dt"), std::string::npos) << dt;
  EXPECT_NE(dt.find("'physics_dt'"), std::string::npos) << dt;
  const std::string nested = errorOf(write("sim: {lidar: {columns: 2048}}\n"));
  EXPECT_NE(nested.find("sim.lidar.columns"), std::string::npos) << nested;
  EXPECT_NE(nested.find("lidar_columns"), std::string::npos) << nested;
  const std::string pose = errorOf(write("sim: {initial_yaw: 0.3}\n"));
  EXPECT_NE(pose.find("initial_pose"), std::string::npos) << pose;
}

TEST_F(SimWorldFileTest, BadFilesNameTheFileAndTheKey) {
  const std::string unknown = errorOf(write("world: {rows: {spacingg: 4.0}}\n"));
  EXPECT_NE(unknown.find(path_), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("spacingg"), std::string::npos) << unknown;
  const std::string neither = errorOf(write("trials: 3\n"));
  EXPECT_NE(neither.find("neither"), std::string::npos) << neither;
  const std::string invalid = errorOf(write("world: {rows: {spacing: -1.0}}\n"));
  EXPECT_NE(invalid.find("rows.spacing"), std::string::npos) << invalid;
  EXPECT_NE(errorOf("/nonexistent/world.yaml").find("/nonexistent/world.yaml"), std::string::npos);
}

}  // namespace
}  // namespace orchard_nav::components
