// Solid primitives the simulated world is made of, and exact ray–primitive intersection.
//
// All shapes live in the world frame (REP 103: x forward along the rows, z up, metres). Every
// intersection function answers the same question: the smallest ray parameter t in
// (t_min, t_max) at which the ray p(t) = o + t·d crosses the shape's surface, and the outward
// unit surface normal there. With a unit direction d, t is the range in metres. If the ray
// starts inside the solid, the crossing found is the exit point (a sensor inside an object
// sees its inside surface).
#pragma once

#include <Eigen/Core>
#include <optional>

namespace orchard_nav::sim {

/// A half-line p(t) = origin + t·direction, t ≥ 0.
/// @pre direction has unit length (t is then a distance in metres).
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
};

/// Where a ray meets a surface: the parameter t and the outward unit normal at o + t·d.
struct SurfaceHit {
  double t = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// A solid upright cylinder (tree trunk, post): axis parallel to z through (cx, cy),
/// closed by flat caps at z_min and z_max.
struct VerticalCylinder {
  double cx = 0.0;      ///< axis x [m]
  double cy = 0.0;      ///< axis y [m]
  double radius = 0.1;  ///< [m], > 0
  double z_min = 0.0;   ///< bottom cap [m]
  double z_max = 1.0;   ///< top cap [m], > z_min
};

/// A solid box standing upright: centre (cx, cy) in the plane, rotated by yaw about z, with
/// horizontal half extents along its own x (length) and y (width) and a vertical range.
struct OrientedBox {
  double cx = 0.0;           ///< centre x [m]
  double cy = 0.0;           ///< centre y [m]
  double yaw = 0.0;          ///< rotation about z [rad], counter-clockwise
  double half_length = 0.5;  ///< half extent along the box's x axis [m], > 0
  double half_width = 0.5;   ///< half extent along the box's y axis [m], > 0
  double z_min = 0.0;        ///< bottom face [m]
  double z_max = 1.0;        ///< top face [m], > z_min
};

/// A solid axis-aligned ellipsoid (tree canopy): ((x−cx)/rx)² + ((y−cy)/ry)² + ((z−cz)/rz)² ≤ 1.
struct Ellipsoid {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d radii = Eigen::Vector3d::Ones();   ///< semi-axes (rx, ry, rz) [m], all > 0
};

/// Ray against the cylinder's side, solving |o_xy + t·d_xy − c|² = r² (a quadratic in t)
/// with z(t) ∈ [z_min, z_max], and against both caps, z(t) = z_cap with |p_xy − c| ≤ r.
std::optional<SurfaceHit> intersect(const Ray& ray, const VerticalCylinder& cylinder, double t_min,
                                    double t_max);

/// Ray against the oriented box by the slab method in the box frame: the ray is rotated by
/// −yaw about the box centre; the hit is where the last slab is entered (max of the near
/// planes) if that is before the first slab is left (min of the far planes).
std::optional<SurfaceHit> intersect(const Ray& ray, const OrientedBox& box, double t_min,
                                    double t_max);

/// Ray against the ellipsoid: scaling space by 1/radii maps it to the unit sphere and keeps
/// t, so |o' + t·d'|² = 1 with o' = (o − c)/r, d' = d/r (component-wise) is solved for t.
/// The normal is the normalised gradient ((x−cx)/rx², (y−cy)/ry², (z−cz)/rz²).
std::optional<SurfaceHit> intersect(const Ray& ray, const Ellipsoid& ellipsoid, double t_min,
                                    double t_max);

/// Axis-aligned bounding box of a shape [m], used by the spatial grid and the z culling.
struct AxisAlignedBounds {
  double x_min = 0.0;
  double y_min = 0.0;
  double x_max = 0.0;
  double y_max = 0.0;
  double z_min = 0.0;
  double z_max = 0.0;
};

AxisAlignedBounds boundsOf(const VerticalCylinder& cylinder);
AxisAlignedBounds boundsOf(const OrientedBox& box);
AxisAlignedBounds boundsOf(const Ellipsoid& ellipsoid);

}  // namespace orchard_nav::sim
