// The core schemas against their structs: every default fits its row, every bound of every row
// is enforced by the core's validate() (a value just outside is refused with that parameter's
// name, the bound itself is taken or refused as the row says), and the cross-field rules name
// the parameter that breaks them.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "orchard_nav/controller/parameter_schema.hpp"
#include "orchard_nav/perception/parameter_schema.hpp"
#include "orchard_nav/planner/parameter_schema.hpp"

namespace orchard_nav::parameters {
namespace {

/// The parameter validate() names for `values`, or "" when it accepts them.
template <class Struct>
std::string refusedParameter(const Struct& values) {
  try {
    values.validate();
    return "";
  } catch (const ParameterValueError& e) {
    return e.parameter();
  }
}

/// Sets one row to `x` in a default struct and returns what validate() refuses.
template <class Struct>
std::string refusalAt(const Field<Struct>& row, double x) {
  Struct values;
  if (row.type == Type::kInteger) {
    row.set(values, static_cast<std::int64_t>(x));
  } else {
    row.set(values, x);
  }
  return refusedParameter(values);
}

template <class Struct>
void expectBoundsEnforced(const Schema<Struct>& schema) {
  std::set<std::string> names;
  EXPECT_EQ(refusedParameter(Struct{}), "") << schema.scope << " defaults";
  for (const auto& row : schema.fields) {
    EXPECT_TRUE(names.insert(row.name).second) << row.name << " twice";
    EXPECT_EQ(row.refusal(row.get(Struct{})), "") << row.name << " default";
    if (row.type != Type::kDouble && row.type != Type::kInteger) continue;
    const Range& r = row.range;
    // The nearest value outside a bound: the bound itself when open, else one integer or a
    // relative 1e-6 beyond it.
    const auto beyond = [&](double bound, double direction) {
      if (row.type == Type::kInteger) return bound + direction;
      return bound + direction * 1e-6 * std::max(1.0, std::abs(bound));
    };
    if (r.lo) {
      const double below = r.lo_open ? *r.lo : beyond(*r.lo, -1.0);
      if (!(r.zero_allowed && below == 0.0)) {
        EXPECT_EQ(refusalAt(row, below), row.name) << "below " << r.text();
      }
    }
    if (r.hi) {
      EXPECT_EQ(refusalAt(row, r.hi_open ? *r.hi : beyond(*r.hi, 1.0)), row.name)
          << "above " << r.text();
    }
    if (row.type == Type::kDouble) {
      EXPECT_EQ(refusalAt(row, std::nan("")), row.name) << "NaN";
    }
  }
}

TEST(CoreSchemas, PlannerBoundsAreEnforcedByValidate) {
  expectBoundsEnforced(planner::parameterSchema());
}

TEST(CoreSchemas, ControllerBoundsAreEnforcedByValidate) {
  expectBoundsEnforced(controller::parameterSchema());
}

TEST(CoreSchemas, PerceptionBoundsAreEnforcedByValidate) {
  expectBoundsEnforced(perception::parameterSchema());
  expectBoundsEnforced(perception::poseBufferSchema());
}

TEST(CoreSchemas, CrossFieldRulesNameTheParameterAndTheExpectation) {
  planner::Parameters p;
  p.nominal_speed = 2.0;  // max_speed 1.0
  try {
    p.validate();
    FAIL();
  } catch (const ParameterValueError& e) {
    EXPECT_EQ(e.parameter(), "nominal_speed");
    EXPECT_EQ(e.expectation(), "<= max_speed = 1.0");
    EXPECT_EQ(e.got(), "2.0");
  }
  controller::Parameters c;
  c.v_min = 0.55;  // v_nom 0.6
  EXPECT_EQ(refusedParameter(c), "");
  c.v_nom = 0.5;
  EXPECT_EQ(refusedParameter(c), "v_min");
  c.control_rate_hz = 0.0;
  EXPECT_EQ(refusedParameter(c), "rate_hz") << "the ROS name, not the member's";
  perception::Parameters q;
  q.crop.min_y = q.crop.max_y;
  EXPECT_EQ(refusedParameter(q), "crop.min_y");
  q = perception::Parameters{};
  q.self_filter = perception::AxisBox{};  // all 0: the filter is off, not an empty box
  EXPECT_EQ(refusedParameter(q), "");
  q.predecimation_size = 0.2;  // voxel_size 0.1
  EXPECT_EQ(refusedParameter(q), "predecimation_size");
}

TEST(CoreSchemas, ModeRowReadsAndWritesTheEnum) {
  const auto* mode = controller::parameterSchema().find("mode");
  ASSERT_NE(mode, nullptr);
  controller::Parameters c;
  EXPECT_EQ(std::get<std::string>(mode->get(c)), "clipped_p2p");
  controller::parameterSchema().set(c, "mode", std::string("pure_pursuit"));
  EXPECT_EQ(c.mode, controller::Mode::kPurePursuit);
  EXPECT_THROW(controller::parameterSchema().set(c, "mode", std::string("p2p")),
               ParameterValueError);
}

}  // namespace
}  // namespace orchard_nav::parameters
