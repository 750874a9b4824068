// Writes the hand-made seed inputs of the decoder fuzzer into a directory (the corpus in
// test/perception/corpus/ was started from these, then grown by the fuzzer and merged).
// Usage: perception_write_seed_corpus DIR
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

#include "../synthetic_clouds.hpp"
#include "cloud_fuzz_input.hpp"

namespace {

using orchard_nav::PointCloudData;
using orchard_nav::PointFieldData;
using orchard_nav::perception::fuzz::encodeFuzzInput;
using orchard_nav::perception::fuzz::kFlagConsistentSizes;
namespace synthetic = orchard_nav::perception::synthetic;

void write(const std::string& dir, const std::string& name, const PointCloudData& cloud,
           std::uint8_t flags = 0) {
  const auto bytes = encodeFuzzInput(cloud, flags);
  std::ofstream out(dir + "/seed_" + name, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

std::vector<Eigen::Vector3f> smallScan(std::size_t n) {
  std::vector<Eigen::Vector3f> points;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i) {
    points.push_back(i % 5 == 0 ? Eigen::Vector3f(nan, nan, nan)
                                : Eigen::Vector3f(0.5F * i, -0.25F * i, 0.1F * i));
  }
  return points;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const std::vector<synthetic::FieldSpec> xyz = {{"x", 0, PointFieldData::kFloat32, 1},
                                                 {"y", 4, PointFieldData::kFloat32, 1},
                                                 {"z", 8, PointFieldData::kFloat32, 1}};
  write(dir, "ouster_4x8", synthetic::packOuster(smallScan(32), 4, 8));
  write(dir, "ouster_consistent", synthetic::packOuster(smallScan(16), 2, 8), kFlagConsistentSizes);
  write(dir, "xyz_float32", synthetic::packCloud(smallScan(6), 1, 6, xyz, 12));
  write(dir, "xyz_float64",
        synthetic::packCloud(smallScan(6), 2, 3,
                             {{"x", 0, PointFieldData::kFloat64, 1},
                              {"y", 8, PointFieldData::kFloat64, 1},
                              {"z", 16, PointFieldData::kFloat64, 1}},
                             24));
  write(dir, "shuffled_int16",
        synthetic::packCloud(smallScan(4), 1, 4,
                             {{"z", 0, PointFieldData::kInt16, 1},
                              {"ring", 2, PointFieldData::kUint8, 3},
                              {"y", 5, PointFieldData::kInt16, 1},
                              {"x", 7, PointFieldData::kUint32, 1}},
                             11));
  PointCloudData bad = synthetic::packCloud(smallScan(3), 1, 3, xyz, 12);
  bad.fields[2].offset = 10;
  write(dir, "offset_past_step", bad);
  bad = synthetic::packCloud(smallScan(3), 1, 3, xyz, 12);
  bad.row_step = 30;
  write(dir, "row_step_mismatch", bad);
  bad = synthetic::packCloud(smallScan(3), 1, 3, xyz, 12);
  bad.data.pop_back();
  write(dir, "data_short", bad);
  bad = synthetic::packCloud(smallScan(3), 1, 3, xyz, 12);
  bad.is_bigendian = true;
  write(dir, "big_endian", bad);
  bad = synthetic::packCloud(smallScan(3), 1, 3, xyz, 12);
  bad.fields.erase(bad.fields.begin());
  write(dir, "missing_x", bad);
  bad = synthetic::packCloud(smallScan(3), 1, 3, xyz, 12);
  bad.fields[1].datatype = 11;
  write(dir, "unknown_datatype", bad);
  bad = synthetic::packCloud(smallScan(3), 1, 3, xyz, 12);
  bad.width = 0xFFFFFFFFU;
  bad.height = 0xFFFFFFFFU;
  write(dir, "huge_dimensions", bad);
  bad = synthetic::packCloud(smallScan(3), 1, 3, xyz, 12);
  bad.fields.push_back(PointFieldData{"pad", 4, PointFieldData::kFloat64, 0x20000000U});
  write(dir, "count_overflow", bad);
  std::printf("seeds written to %s\n", dir.c_str());
  return 0;
}
