#include "orchard_nav/planner/clearance_cost.hpp"

#include <stdexcept>
#include <string>

#include "orchard_nav/planner/uniform_bspline.hpp"

namespace orchard_nav::planner {

ClearanceCost::ClearanceCost(const ObstacleIndex& obstacles, int degree, double clearance,
                             int samples_per_segment)
    : obstacles_(&obstacles),
      degree_(degree),
      clearance_(clearance),
      samples_(samples_per_segment) {
  if (degree < 1 || degree > 7) {
    throw std::invalid_argument("ClearanceCost: degree must be in [1, 7], got " +
                                std::to_string(degree));
  }
  if (!(clearance > 0.0)) throw std::invalid_argument("ClearanceCost: clearance must be > 0");
  if (samples_per_segment < 1) {
    throw std::invalid_argument("ClearanceCost: samples_per_segment must be >= 1");
  }
  const Eigen::MatrixXd& basis = uniformBasisMatrix(degree);
  weights_.resize(degree + 1, samples_);
  for (int s = 0; s < samples_; ++s) {
    const double u = static_cast<double>(s) / samples_;
    Eigen::VectorXd powers(degree + 1);
    powers(0) = 1.0;
    for (int i = 1; i <= degree; ++i) powers(i) = powers(i - 1) * u;
    for (int k = 0; k <= degree; ++k) weights_(k, s) = basis.col(k).dot(powers);
  }
}

double ClearanceCost::evaluate(const Eigen::Matrix2Xd& q, Eigen::Matrix2Xd* grad) const {
  const int segments = static_cast<int>(q.cols()) - degree_;
  if (segments < 1) {
    throw std::invalid_argument("ClearanceCost: need at least degree + 1 control points");
  }
  if (grad != nullptr && grad->cols() != q.cols()) {
    throw std::invalid_argument("ClearanceCost: gradient shape differs from the control points");
  }
  if (obstacles_->empty()) return 0.0;
  const double scale = 1.0 / samples_;
  double total = 0.0;
  Eigen::Vector2d nearest;
  for (int j = 0; j < segments; ++j) {
    for (int s = 0; s < samples_; ++s) {
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for (int k = 0; k <= degree_; ++k) c += weights_(k, s) * q.col(j + k);
      const double d = obstacles_->nearestDistance(c, &nearest);
      if (d >= clearance_) continue;
      const double lack = clearance_ - d;
      total += scale * lack * lack * lack;
      if (grad == nullptr || d <= 1e-9) continue;
      const Eigen::Vector2d dc = (-3.0 * scale * lack * lack / d) * (c - nearest);
      for (int k = 0; k <= degree_; ++k) grad->col(j + k) += weights_(k, s) * dc;
    }
  }
  return total;
}

}  // namespace orchard_nav::planner
