// Uneven orchard ground: a plane with a gentle slope plus a few sinusoidal undulations,
//
//   h(x, y) = h0 + sx·x + sy·y + Σ_k a_k · sin(kx_k·x + ky_k·y + φ_k),
//
// smooth (C∞), cheap to evaluate, with an exact bound |h − plane| ≤ Σ|a_k| that lets a ray be
// marched safely (see intersect()).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "orchard_nav/sim/shapes.hpp"

namespace orchard_nav::sim {

/// One undulation a·sin(kx·x + ky·y + φ) of the ground.
struct GroundWave {
  double amplitude = 0.0;  ///< a [m]
  double kx = 0.0;         ///< wave vector x component [rad/m]
  double ky = 0.0;         ///< wave vector y component [rad/m]
  double phase = 0.0;      ///< φ [rad]
};

class HeightField {
 public:
  /// A flat ground at z = 0.
  HeightField() = default;

  /// @param base_height h0 [m]; @param slope_x sx, @param slope_y sy [m/m];
  /// @param waves the undulations. Throws std::invalid_argument on non-finite values.
  HeightField(double base_height, double slope_x, double slope_y, std::vector<GroundWave> waves);

  /// h(x, y) [m].
  double height(double x, double y) const;

  /// ∇h(x, y) = (∂h/∂x, ∂h/∂y) [m/m].
  Eigen::Vector2d gradient(double x, double y) const;

  /// Upward unit normal (−∂h/∂x, −∂h/∂y, 1)/‖·‖.
  Eigen::Vector3d normal(double x, double y) const;

  /// First crossing of the ray with the ground surface in (t_min, t_max).
  ///
  /// f(t) = z(t) − h(x(t), y(t)) is the ray's height above ground. Its plane part is linear,
  /// ℓ(t) = ℓ0 + ℓ1·t, and |f − ℓ| ≤ A = Σ|a_k|, so a crossing can only lie where |ℓ| ≤ A.
  /// Inside that window the ray is marched with steps f(t)/L, where
  /// L = |ℓ1| + Σ|a_k|·|k_k·d_xy| bounds |df/dt|, so no crossing is stepped over; steps never
  /// shrink below 5 mm, and the bracketed crossing is refined by Illinois regula falsi to
  /// 10 µm in t or 0.1 µm in height.
  /// @pre the ray starts above the ground (f(t_min) > 0); otherwise no hit is reported.
  std::optional<SurfaceHit> intersect(const Ray& ray, double t_min, double t_max) const;

  /// Σ|a_k| [m]: the largest distance of the surface from its plane.
  double undulationBound() const { return undulation_bound_; }

  double baseHeight() const { return base_height_; }
  double slopeX() const { return slope_x_; }
  double slopeY() const { return slope_y_; }
  const std::vector<GroundWave>& waves() const { return waves_; }

 private:
  double base_height_ = 0.0;
  double slope_x_ = 0.0;
  double slope_y_ = 0.0;
  std::vector<GroundWave> waves_;
  double undulation_bound_ = 0.0;
};

}  // namespace orchard_nav::sim
