#include "pcl_filters.hpp"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/octree.h>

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

// Isolated-return removal uses PCL's octree radius search rather than
// pcl::RadiusOutlierRemoval: in PCL 1.13 that filter hard-wires a FLANN kd-tree whose every
// query enters an OpenMP region, about 3 us each, i.e. 9 ms for the ~3,000 voxels of a
// 64 x 2048 orchard frame, against 0.8 ms for the octree with the same result (the points
// with at least min_neighbors others within the radius).
struct PclFilters::Impl {
  explicit Impl(double outlier_radius) : octree(outlier_radius) {}

  pcl::PointCloud<pcl::PointXYZ>::Ptr input{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::PointXYZ> output;
  pcl::VoxelGrid<pcl::PointXYZ> voxel_grid;
  pcl::search::Octree<pcl::PointXYZ> octree;
  pcl::Indices neighbor_indices;
  std::vector<float> neighbor_distances;
  double radius = 0.0;
  int min_neighbors = 0;
};

PclFilters::PclFilters(double voxel_size, double outlier_radius, int outlier_min_neighbors)
    : impl_(std::make_unique<Impl>(outlier_radius)) {
  const auto leaf = static_cast<float>(voxel_size);
  impl_->voxel_grid.setLeafSize(leaf, leaf, leaf);
  impl_->radius = outlier_radius;
  impl_->min_neighbors = outlier_min_neighbors;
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

void PclFilters::removeIsolated(std::vector<Point3f>& points) {
  if (impl_->min_neighbors <= 0 || points.empty()) {
    return;
  }
  toPcl(points, *impl_->input);
  impl_->octree.setInputCloud(impl_->input);
  // The search returns the query point itself too, so "min_neighbors others" is
  // min_neighbors + 1 results; asking for no more than that stops each search early.
  const auto wanted = static_cast<unsigned int>(impl_->min_neighbors + 1);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int found =
        impl_->octree.radiusSearch((*impl_->input)[i], impl_->radius, impl_->neighbor_indices,
                                   impl_->neighbor_distances, wanted);
    if (found >= static_cast<int>(wanted)) {
      points[kept++] = points[i];
    }
  }
  points.resize(kept);
}

}  // namespace orchard_nav::perception::detail
