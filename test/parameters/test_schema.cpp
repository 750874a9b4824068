// The schema table type: what a Range accepts, the text it gives, the structured error, and
// rows that read and write plain and nested members.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "orchard_nav/parameters/schema.hpp"

namespace orchard_nav::parameters {
namespace {

struct Box {
  double min_x = -1.0;
  double max_x = 1.0;
};

struct Example {
  double speed = 0.5;
  int rank = 3;
  std::size_t limit = 100;
  bool enabled = true;
  std::string frame = "base_link";
  Box box;
};

const Schema<Example>& exampleSchema() {
  static const Schema<Example> kSchema{
      "example",
      {
          field<&Example::speed>("speed", "m/s", openClosed(0, 2), Mutability::kDynamic, "speed"),
          field<&Example::rank>("rank", "", closed(1, 64), Mutability::kReadOnly, "rank"),
          field<&Example::limit>("limit", "", atLeast(1), Mutability::kReadOnly, "limit"),
          field<&Example::enabled>("enabled", "", finite(), Mutability::kReadOnly, "flag"),
          choice<&Example::frame>("frame", {"base_link", "odom"}, Mutability::kReadOnly, "frame"),
          field<&Example::box, &Box::min_x>("box.min_x", "m", finite(), Mutability::kDynamic,
                                            "box"),
      }};
  return kSchema;
}

TEST(Range, BoundsOpenClosedAndZero) {
  EXPECT_FALSE(openClosed(0, 5).contains(0.0));
  EXPECT_TRUE(openClosed(0, 5).contains(5.0));
  EXPECT_TRUE(closedOpen(0, 5).contains(0.0));
  EXPECT_FALSE(closedOpen(0, 5).contains(5.0));
  EXPECT_FALSE(open(0.5, 1).contains(1.0));
  EXPECT_TRUE(above(0).contains(1e300));
  EXPECT_FALSE(above(0).contains(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(finite().contains(std::nan("")));
  EXPECT_TRUE(zeroOr(closed(0.01, 100)).contains(0.0));
  EXPECT_FALSE(zeroOr(closed(0.01, 100)).contains(0.005));
  EXPECT_EQ(openClosed(0, 5).text(), "in (0, 5]");
  EXPECT_EQ(atLeast(1).text(), ">= 1");
  EXPECT_EQ(zeroOr(closed(0.01, 100)).text(), "0 or in [0.01, 100]");
  EXPECT_EQ(closed(1024, 268435456).text(), "in [1024, 268435456]") << "integers exactly";
  EXPECT_EQ(closed(1, 1e9).text(), "in [1, 1e+09]");
  EXPECT_EQ(closed(-3.14159265358979, 0.1).text(), "in [-3.14159, 0.1]");
}

TEST(Schema, RowsReadDefaultsOfPlainAndNestedMembers) {
  const auto rows = exampleSchema().documented();
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(std::get<double>(rows[0].default_value), 0.5);
  EXPECT_EQ(std::get<std::int64_t>(rows[1].default_value), 3);
  EXPECT_EQ(std::get<std::int64_t>(rows[2].default_value), 100);
  EXPECT_EQ(std::get<bool>(rows[3].default_value), true);
  EXPECT_EQ(std::get<std::string>(rows[4].default_value), "base_link");
  EXPECT_EQ(std::get<double>(rows[5].default_value), -1.0);
  EXPECT_EQ(rows[1].spec.type, Type::kInteger);
}

TEST(Schema, SetWritesTheMemberAndTakesAnIntegerForADouble) {
  Example e;
  exampleSchema().set(e, "box.min_x", std::int64_t{-3});
  EXPECT_EQ(e.box.min_x, -3.0);
  exampleSchema().set(e, "limit", std::int64_t{7});
  EXPECT_EQ(e.limit, 7u);
  exampleSchema().set(e, "frame", std::string("odom"));
  EXPECT_EQ(e.frame, "odom");
}

TEST(Schema, RefusalsNameTheParameterAndTheExpectation) {
  Example e;
  try {
    exampleSchema().set(e, "speed", 0.0);
    FAIL() << "0 is outside (0, 2]";
  } catch (const ParameterValueError& error) {
    EXPECT_EQ(error.parameter(), "speed");
    EXPECT_EQ(error.expectation(), "a double in (0, 2]");
    EXPECT_EQ(error.got(), "0.0");
    EXPECT_STREQ(error.what(), "example parameter 'speed' must be a double in (0, 2] (got 0.0)");
  }
  EXPECT_EQ(e.speed, 0.5) << "a refused value changes nothing";
  EXPECT_THROW(exampleSchema().set(e, "rank", 2.5), ParameterValueError);  // not an integer
  EXPECT_THROW(exampleSchema().set(e, "frame", std::string("map")), ParameterValueError);
  EXPECT_THROW(exampleSchema().set(e, "no_such", true), ParameterValueError);
  EXPECT_EQ(exampleSchema().find("frame")->expectation(), "one of base_link odom");
}

TEST(Schema, ValidateReportsTheFirstRowOutOfRange) {
  Example e;
  EXPECT_NO_THROW(exampleSchema().validate(e));
  e.rank = 65;
  e.box.min_x = std::nan("");
  try {
    exampleSchema().validate(e);
    FAIL() << "rank 65 is outside [1, 64]";
  } catch (const ParameterValueError& error) {
    EXPECT_EQ(error.parameter(), "rank");
    EXPECT_EQ(error.got(), "65");
  }
  e.rank = 3;
  try {
    exampleSchema().validate(e);
    FAIL() << "NaN is not finite";
  } catch (const ParameterValueError& error) {
    EXPECT_EQ(error.parameter(), "box.min_x");
  }
}

TEST(Schema, ParseReadsOverrideTextByTheRowType) {
  EXPECT_EQ(std::get<double>(parse(Type::kDouble, "k", "0.25")), 0.25);
  EXPECT_EQ(std::get<std::int64_t>(parse(Type::kInteger, "k", "12")), 12);
  EXPECT_EQ(std::get<bool>(parse(Type::kBool, "k", "true")), true);
  EXPECT_THROW(parse(Type::kInteger, "k", "1.5"), std::invalid_argument);
  EXPECT_THROW(parse(Type::kDouble, "k", "fast"), std::invalid_argument);
  EXPECT_THROW(parse(Type::kBool, "k", "yes please"), std::invalid_argument);
}

struct Arrays {
  std::vector<double> pose{0.0, 0.0, 0.0};
  std::vector<std::int64_t> ids{1, 2};
  std::vector<std::string> qos{"reliable"};
};

const Schema<Arrays>& arraySchema() {
  static const Schema<Arrays> kSchema{
      "arrays",
      {
          array<&Arrays::pose>("pose", "m", finite(), 3, Mutability::kReadOnly, "pose"),
          array<&Arrays::ids>("ids", "", above(0), std::nullopt, Mutability::kReadOnly, "ids"),
          choice<&Arrays::qos>("qos", {"reliable", "best_effort"}, Mutability::kReadOnly, "qos"),
      }};
  return kSchema;
}

TEST(Schema, ArrayRowsCheckSizeAndEveryElement) {
  const auto& schema = arraySchema();
  const auto& pose = *schema.find("pose");
  EXPECT_EQ(pose.type, Type::kDoubleArray);
  EXPECT_EQ(pose.refusal(std::vector<double>{1.0, 2.0, 0.5}), "");
  EXPECT_EQ(pose.refusal(std::vector<std::int64_t>{1, 2, 3}), "");  // integers fit a double array
  EXPECT_EQ(pose.refusal(std::vector<double>{1.0, 2.0}),
            "expected a double array of 3 elements, each finite");
  EXPECT_NE(pose.refusal(std::vector<double>{1.0, std::nan(""), 0.0}), "");
  EXPECT_NE(pose.refusal(1.0), "");
  const auto& ids = *schema.find("ids");
  EXPECT_EQ(ids.type, Type::kIntegerArray);
  EXPECT_EQ(ids.refusal(std::vector<std::int64_t>{}), "");
  EXPECT_EQ(ids.refusal(std::vector<std::int64_t>{3, 0}), "expected an integer array, each > 0");
  EXPECT_NE(ids.refusal(std::vector<double>{1.0}), "");  // a double array is no integer array
  const auto& qos = *schema.find("qos");
  EXPECT_EQ(qos.type, Type::kStringArray);
  EXPECT_EQ(qos.refusal(std::vector<std::string>{"best_effort", "reliable"}), "");
  EXPECT_EQ(qos.refusal(std::vector<std::string>{"reliable", "latched"}),
            "expected a string array, each one of reliable best_effort");

  Arrays a;
  schema.set(a, "pose", std::vector<std::int64_t>{4, 5, 6});
  EXPECT_EQ(a.pose, (std::vector<double>{4.0, 5.0, 6.0}));
  a.pose = {1.0};
  try {
    schema.validate(a);
    FAIL() << "a pose of one element";
  } catch (const ParameterValueError& error) {
    EXPECT_EQ(error.parameter(), "pose");
    EXPECT_EQ(error.got(), "[1.0]");
  }
}

TEST(Schema, ArraysFormatAndParseAsOverridesWriteThem) {
  EXPECT_EQ(format(std::vector<double>{0.0, 1.5}), "[0.0, 1.5]");
  EXPECT_EQ(format(std::vector<std::string>{"a", "b"}), "[\"a\", \"b\"]");
  EXPECT_EQ(format(std::vector<std::int64_t>{}), "[]");
  EXPECT_EQ(std::get<std::vector<double>>(parse(Type::kDoubleArray, "k", "[1, -2.5, 3e2]")),
            (std::vector<double>{1.0, -2.5, 300.0}));
  EXPECT_EQ(std::get<std::vector<std::string>>(parse(Type::kStringArray, "k", "[/odom, /tf]")),
            (std::vector<std::string>{"/odom", "/tf"}));
  EXPECT_TRUE(std::get<std::vector<std::int64_t>>(parse(Type::kIntegerArray, "k", "[ ]")).empty());
  EXPECT_THROW(parse(Type::kDoubleArray, "k", "1, 2"), std::invalid_argument);
  EXPECT_THROW(parse(Type::kIntegerArray, "k", "[1, 2.5]"), std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::parameters
