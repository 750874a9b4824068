#include "pcl_filters.hpp"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace orchard_nav::perception::detail {
namespace {

void toPcl(const std::vector<Point3f>& in, pcl::PointCloud<pcl::PointXYZ>& out) {
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    out[i].x = in[i].x;
    out[i].y = in[i].y;
    out[i].z = in[i].z;
  }
  out.width = static_cast<std::uint32_t>(in.size());
  out.height = 1;
  out.is_dense = true;  // the decoder dropped every non-finite point
}

void fromPcl(const pcl::PointCloud<pcl::PointXYZ>& in, std::vector<Point3f>& out) {
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    out[i] = Point3f{in[i].x, in[i].y, in[i].z};
  }
}

}  // namespace

struct PclFilters::Impl {
  pcl::PointCloud<pcl::PointXYZ>::Ptr input{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::PointXYZ> output;
  pcl::VoxelGrid<pcl::PointXYZ> voxel_grid;
};

PclFilters::PclFilters(double voxel_size) : impl_(std::make_unique<Impl>()) {
  const auto leaf = static_cast<float>(voxel_size);
  impl_->voxel_grid.setLeafSize(leaf, leaf, leaf);
}

PclFilters::~PclFilters() = default;

void PclFilters::voxelize(std::vector<Point3f>& points) {
  if (points.empty()) {
    return;
  }
  toPcl(points, *impl_->input);
  impl_->voxel_grid.setInputCloud(impl_->input);
  impl_->voxel_grid.filter(impl_->output);
  fromPcl(impl_->output, points);
}

}  // namespace orchard_nav::perception::detail
