// Parameters: d_safe formula and validation messages.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "orchard_nav/planner/parameters.hpp"

namespace orchard_nav::planner {
namespace {

TEST(Parameters, DefaultsAreValid) { EXPECT_NO_THROW(Parameters{}.validate()); }

TEST(Parameters, SafeDistanceIsCircumscribedRadiusPlusBuffer) {
  Parameters p;
  p.robot_length = 1.2;
  p.robot_width = 1.6;
  p.safety_buffer = 0.25;
  // sqrt(0.6^2 + 0.8^2) = 1.0, + 0.25.
  EXPECT_DOUBLE_EQ(p.safeDistance(), 1.25);
}

void expectRejected(const Parameters& p, const std::string& field) {
  try {
    p.validate();
    FAIL() << "expected " << field << " to be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'" + field + "'"), std::string::npos) << e.what();
  }
}

TEST(Parameters, ValidateNamesTheOffendingField) {
  Parameters p;
  p.robot_width = -1.0;
  expectRejected(p, "robot_width");
  p = Parameters{};
  p.spline_degree = 1;
  expectRejected(p, "spline_degree");
  p = Parameters{};
  p.knot_interval = NAN;
  expectRejected(p, "knot_interval");
  p = Parameters{};
  p.nominal_speed = 2.0;  // above max_speed = 1.0
  expectRejected(p, "nominal_speed");
  p = Parameters{};
  p.astar_resolution = 0.001;
  expectRejected(p, "astar_resolution");
  p = Parameters{};
  p.max_iterations = 0;
  expectRejected(p, "max_iterations");
  p = Parameters{};
  p.output_spacing = 0.0;
  expectRejected(p, "output_spacing");
  p = Parameters{};
  p.lambda_curvature = -1.0;
  expectRejected(p, "lambda_curvature");
}

}  // namespace
}  // namespace orchard_nav::planner
