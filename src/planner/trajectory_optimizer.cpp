#include "orchard_nav/planner/trajectory_optimizer.hpp"

#include <LBFGS.h>

#include <chrono>
#include <limits>
#include <stdexcept>

namespace orchard_nav::planner {
namespace {

using Clock = std::chrono::steady_clock;

struct TimeCapReached {};

/// The objective seen by LBFGS++: writes x into the free columns, evaluates J and its gradient,
/// remembers the best point and enforces the deadline.
class Objective {
 public:
  Objective(const TrajectoryCost& cost, Eigen::Matrix2Xd& q, int first, int count,
            const Eigen::VectorXd& accel_weights, Clock::time_point deadline)
      : cost_(cost),
        q_(q),
        start0_(q.leftCols(first)),
        first_(first),
        count_(count),
        w_(accel_weights),
        extra_(accel_weights.size() > 0 ? 2 : 0),
        deadline_(deadline),
        grad_(2, q.cols()) {}

  /// x = [da (if the start acceleration is free), Q_first .. Q_first+count-1].
  void apply(const Eigen::VectorXd& x) {
    if (extra_ > 0) {
      const Eigen::Vector2d da = x.head<2>();
      for (int k = 0; k < first_; ++k) q_.col(k) = start0_.col(k) + w_(k) * da;
    }
    q_.middleCols(first_, count_) =
        Eigen::Map<const Eigen::Matrix2Xd>(x.data() + extra_, 2, count_);
  }

  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    if (evaluations_ > 0 && Clock::now() > deadline_) throw TimeCapReached{};
    apply(x);
    const double f = cost_.evaluate(q_, &grad_);
    g.resize(x.size());
    if (extra_ > 0) {
      Eigen::Vector2d gd = Eigen::Vector2d::Zero();
      for (int k = 0; k < first_; ++k) gd += w_(k) * grad_.col(k);
      g.head<2>() = gd;
    }
    g.tail(2 * count_) = Eigen::Map<const Eigen::VectorXd>(
        grad_.middleCols(first_, count_).eval().data(), 2 * count_);
    ++evaluations_;
    if (f < best_cost_) {
      best_cost_ = f;
      best_x_ = x;
    }
    return f;
  }

  int evaluations() const { return evaluations_; }
  double bestCost() const { return best_cost_; }
  const Eigen::VectorXd& bestX() const { return best_x_; }

 private:
  const TrajectoryCost& cost_;
  Eigen::Matrix2Xd& q_;
  Eigen::Matrix2Xd start0_;
  int first_;
  int count_;
  Eigen::VectorXd w_;
  int extra_;
  Clock::time_point deadline_;
  Eigen::Matrix2Xd grad_;
  int evaluations_ = 0;
  double best_cost_ = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x_;
};

}  // namespace

OptimizerReport optimizeControlPoints(const TrajectoryCost& cost, Eigen::Matrix2Xd& q,
                                      int fixed_front, int fixed_back,
                                      const OptimizerSettings& settings) {
  const int n = static_cast<int>(q.cols());
  if (fixed_front < 0 || fixed_back < 0 || fixed_front + fixed_back >= n) {
    throw std::invalid_argument("optimizeControlPoints: no free control point");
  }
  if (!q.allFinite()) throw std::invalid_argument("optimizeControlPoints: q must be finite");
  if (settings.max_iterations < 1 || !(settings.time_budget > 0.0) ||
      !(settings.gradient_tolerance > 0.0) || !(settings.relative_cost_tolerance >= 0.0)) {
    throw std::invalid_argument("optimizeControlPoints: invalid settings");
  }
  const Eigen::VectorXd& w = settings.start_acceleration_weights;
  if (w.size() != 0 && w.size() != fixed_front) {
    throw std::invalid_argument("optimizeControlPoints: one acceleration weight per fixed point");
  }
  const int extra = w.size() > 0 ? 2 : 0;
  const int count = n - fixed_front - fixed_back;

  LBFGSpp::LBFGSParam<double> param;
  param.epsilon = settings.gradient_tolerance;
  param.epsilon_rel = settings.gradient_tolerance;
  param.past = 3;
  param.delta = settings.relative_cost_tolerance;
  param.max_iterations = settings.max_iterations;
  param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_STRONG_WOLFE;
  LBFGSpp::LBFGSSolver<double, LBFGSpp::LineSearchBacktracking> solver(param);

  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(settings.time_budget));
  Objective objective(cost, q, fixed_front, count, w, deadline);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(extra + 2 * count);
  x.tail(2 * count) =
      Eigen::Map<const Eigen::VectorXd>(q.middleCols(fixed_front, count).eval().data(), 2 * count);

  OptimizerReport report;
  report.initial_cost = cost.evaluate(q, nullptr);
  double fx = 0.0;
  try {
    report.iterations = solver.minimize(objective, x, fx);
  } catch (const TimeCapReached&) {
    report.hit_time_cap = true;
  } catch (const std::exception&) {
    // LBFGS++ throws when the line search cannot make progress, typically at a minimum reached
    // to machine precision; the best point evaluated is kept.
    report.line_search_failed = true;
  }
  report.evaluations = objective.evaluations();
  if (report.hit_time_cap || report.line_search_failed) report.iterations = report.evaluations;
  if (objective.bestX().size() == x.size()) objective.apply(objective.bestX());
  report.final_cost = cost.evaluate(q, nullptr);
  return report;
}

}  // namespace orchard_nav::planner
