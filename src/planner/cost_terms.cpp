#include "orchard_nav/planner/cost_terms.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace orchard_nav::planner {
namespace {

void addTo(Eigen::Matrix2Xd* grad, int col, const Eigen::Vector2d& v) {
  if (grad != nullptr) grad->col(col) += v;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

constexpr double kDegenerateSide = 1e-6;

}  // namespace

double feasibilityPenalty(const Eigen::Vector2d& x, double limit, Eigen::Vector2d* grad) {
  const double excess = x.squaredNorm() - limit * limit;
  if (excess <= 0.0) {
    if (grad != nullptr) grad->setZero();
    return 0.0;
  }
  if (grad != nullptr) *grad = 4.0 * excess * x;
  return excess * excess;
}

SmoothnessCost::SmoothnessCost(double knot_interval) : dt_(knot_interval) {
  if (!(knot_interval > 0.0)) throw std::invalid_argument("SmoothnessCost: knot_interval > 0");
}

double SmoothnessCost::evaluate(const Eigen::Matrix2Xd& q, Eigen::Matrix2Xd* grad) const {
  const double inv_dt2 = 1.0 / (dt_ * dt_);
  double cost = 0.0;
  for (int i = 0; i + 2 < q.cols(); ++i) {
    const Eigen::Vector2d a = (q.col(i + 2) - 2.0 * q.col(i + 1) + q.col(i)) * inv_dt2;
    cost += a.squaredNorm();
    if (grad != nullptr) {
      const Eigen::Vector2d g = 2.0 * a * inv_dt2;
      grad->col(i) += g;
      grad->col(i + 1) -= 2.0 * g;
      grad->col(i + 2) += g;
    }
  }
  return cost;
}

CollisionCost::CollisionCost(std::vector<CollisionAnchor> anchors) : anchors_(std::move(anchors)) {}

double CollisionCost::evaluate(const Eigen::Matrix2Xd& q, Eigen::Matrix2Xd* grad) const {
  double cost = 0.0;
  for (const CollisionAnchor& a : anchors_) {
    if (a.index < 0 || a.index >= q.cols()) {
      throw std::invalid_argument("CollisionCost: anchor index " + std::to_string(a.index) +
                                  " out of range");
    }
    const Eigen::Vector2d diff = q.col(a.index) - a.anchor;  // = -v_i
    const double d = diff.norm();
    cost += d * d * d;
    addTo(grad, a.index, 3.0 * d * diff);
  }
  return cost;
}

FeasibilityCost::FeasibilityCost(double knot_interval, double max_speed, double max_acceleration,
                                 double lambda_velocity, double lambda_acceleration)
    : dt_(knot_interval),
      vmax_(max_speed),
      amax_(max_acceleration),
      lambda_v_(lambda_velocity),
      lambda_a_(lambda_acceleration) {
  if (!(dt_ > 0.0) || !(vmax_ > 0.0) || !(amax_ > 0.0) || !(lambda_v_ >= 0.0) ||
      !(lambda_a_ >= 0.0)) {
    throw std::invalid_argument("FeasibilityCost: dt, limits > 0 and weights >= 0 required");
  }
}

double FeasibilityCost::evaluate(const Eigen::Matrix2Xd& q, Eigen::Matrix2Xd* grad) const {
  const double inv_dt = 1.0 / dt_;
  double cost = 0.0;
  Eigen::Vector2d g;
  for (int i = 0; i + 1 < q.cols(); ++i) {
    const Eigen::Vector2d v = (q.col(i + 1) - q.col(i)) * inv_dt;
    cost += lambda_v_ * feasibilityPenalty(v, vmax_, &g);
    if (grad != nullptr) {
      g *= lambda_v_ * inv_dt;
      grad->col(i + 1) += g;
      grad->col(i) -= g;
    }
  }
  const double inv_dt2 = inv_dt * inv_dt;
  for (int i = 0; i + 2 < q.cols(); ++i) {
    const Eigen::Vector2d a = (q.col(i + 2) - 2.0 * q.col(i + 1) + q.col(i)) * inv_dt2;
    cost += lambda_a_ * feasibilityPenalty(a, amax_, &g);
    if (grad != nullptr) {
      g *= lambda_a_ * inv_dt2;
      grad->col(i) += g;
      grad->col(i + 1) -= 2.0 * g;
      grad->col(i + 2) += g;
    }
  }
  return cost;
}

CurvatureCost::CurvatureCost(double max_curvature) : kmax_(max_curvature) {
  if (!(kmax_ > 0.0)) throw std::invalid_argument("CurvatureCost: max_curvature > 0");
}

double CurvatureCost::mengerCurvature(const Eigen::Vector2d& q0, const Eigen::Vector2d& q1,
                                      const Eigen::Vector2d& q2) {
  const Eigen::Vector2d e1 = q1 - q0;
  const Eigen::Vector2d e2 = q2 - q1;
  const double abs = e1.norm() * e2.norm() * (e1 + e2).norm();
  if (abs < kDegenerateSide * kDegenerateSide * kDegenerateSide) return 0.0;
  return 2.0 * std::abs(cross(e1, e2)) / abs;
}

double CurvatureCost::evaluate(const Eigen::Matrix2Xd& q, Eigen::Matrix2Xd* grad) const {
  const double limit2 = kmax_ * kmax_;
  double cost = 0.0;
  for (int i = 1; i + 1 < q.cols(); ++i) {
    const Eigen::Vector2d e1 = q.col(i) - q.col(i - 1);
    const Eigen::Vector2d e2 = q.col(i + 1) - q.col(i);
    const Eigen::Vector2d e3 = e1 + e2;
    const double a2 = e1.squaredNorm();
    const double b2 = e2.squaredNorm();
    const double s2 = e3.squaredNorm();
    const double min_side2 = kDegenerateSide * kDegenerateSide;
    if (a2 < min_side2 || b2 < min_side2 || s2 < min_side2) continue;
    const double c = cross(e1, e2);
    const double denom = a2 * b2 * s2;
    const double f = 4.0 * c * c / denom;  // kappa^2
    const double excess = f - limit2;
    if (excess <= 0.0) continue;
    cost += excess * excess;
    if (grad == nullptr) continue;
    // df/de1 and df/de2 from ln f = ln 4 + 2 ln|c| - ln a^2 - ln b^2 - ln s^2, written without
    // dividing by c.
    const Eigen::Vector2d dc_de1(e2.y(), -e2.x());
    const Eigen::Vector2d dc_de2(-e1.y(), e1.x());
    const Eigen::Vector2d df_de1 = (8.0 * c / denom) * dc_de1 - f * (2.0 * e1 / a2 + 2.0 * e3 / s2);
    const Eigen::Vector2d df_de2 = (8.0 * c / denom) * dc_de2 - f * (2.0 * e2 / b2 + 2.0 * e3 / s2);
    const double dh = 2.0 * excess;
    grad->col(i - 1) -= dh * df_de1;
    grad->col(i) += dh * (df_de1 - df_de2);
    grad->col(i + 1) += dh * df_de2;
  }
  return cost;
}

PathAttractionCost::PathAttractionCost(Eigen::Matrix2Xd reference, std::vector<bool> attracted)
    : reference_(std::move(reference)), attracted_(std::move(attracted)) {}

double PathAttractionCost::evaluate(const Eigen::Matrix2Xd& q, Eigen::Matrix2Xd* grad) const {
  if (attracted_.empty()) return 0.0;
  if (q.cols() != reference_.cols() || attracted_.size() != static_cast<std::size_t>(q.cols())) {
    throw std::invalid_argument("PathAttractionCost: reference and q differ in size");
  }
  double cost = 0.0;
  for (int i = 0; i < q.cols(); ++i) {
    if (!attracted_[i]) continue;
    const Eigen::Vector2d d = q.col(i) - reference_.col(i);
    cost += d.squaredNorm();
    addTo(grad, i, 2.0 * d);
  }
  return cost;
}

TrajectoryCost::TrajectoryCost(SmoothnessCost smoothness, CollisionCost collision,
                               FeasibilityCost feasibility, CurvatureCost curvature,
                               CostWeights weights, PathAttractionCost path,
                               const ClearanceCost* clearance)
    : smoothness_(smoothness),
      collision_(std::move(collision)),
      feasibility_(feasibility),
      curvature_(curvature),
      w_(weights),
      path_(std::move(path)),
      clearance_(clearance) {}

double TrajectoryCost::evaluate(const Eigen::Matrix2Xd& q, Eigen::Matrix2Xd* grad) const {
  Eigen::Matrix2Xd* g = nullptr;
  if (grad != nullptr) {
    grad->setZero(2, q.cols());
    scratch_.setZero(2, q.cols());
    g = &scratch_;
  }
  double total = 0.0;
  auto term = [&](double weight, auto&& eval) {
    if (weight == 0.0) return;
    if (g != nullptr) g->setZero();
    total += weight * eval(g);
    if (g != nullptr) *grad += weight * *g;
  };
  term(w_.smoothness, [&](Eigen::Matrix2Xd* gg) { return smoothness_.evaluate(q, gg); });
  term(w_.collision, [&](Eigen::Matrix2Xd* gg) { return collision_.evaluate(q, gg); });
  term(w_.feasibility, [&](Eigen::Matrix2Xd* gg) { return feasibility_.evaluate(q, gg); });
  term(w_.curvature, [&](Eigen::Matrix2Xd* gg) { return curvature_.evaluate(q, gg); });
  term(w_.path, [&](Eigen::Matrix2Xd* gg) { return path_.evaluate(q, gg); });
  if (clearance_ != nullptr) {
    term(w_.clearance, [&](Eigen::Matrix2Xd* gg) { return clearance_->evaluate(q, gg); });
  }
  return total;
}

}  // namespace orchard_nav::planner
