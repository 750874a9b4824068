// Decoder: layouts that must be read (Ouster, FLOAT64, integers, shuffled fields) and
// malformed clouds that must be rejected with their reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "orchard_nav/perception/cloud_decoder.hpp"
#include "synthetic_clouds.hpp"

namespace orchard_nav::perception {
namespace {

using synthetic::FieldSpec;

std::vector<FieldSpec> xyzFloat32() {
  return {{"x", 0, PointFieldData::kFloat32, 1},
          {"y", 4, PointFieldData::kFloat32, 1},
          {"z", 8, PointFieldData::kFloat32, 1}};
}

// Three distinct integer-valued points (exact in every datatype that is wide enough).
std::vector<Eigen::Vector3f> threePoints() {
  return {Eigen::Vector3f(1, 2, 3), Eigen::Vector3f(-4, 5, -6), Eigen::Vector3f(7, -8, 9)};
}

void expectPoints(const DecodeResult& r, const std::vector<Eigen::Vector3f>& expected) {
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.points.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_FLOAT_EQ(r.points[i].x, expected[i].x()) << "point " << i;
    EXPECT_FLOAT_EQ(r.points[i].y, expected[i].y()) << "point " << i;
    EXPECT_FLOAT_EQ(r.points[i].z, expected[i].z()) << "point " << i;
  }
}

TEST(Decoder, OrganisedOusterFrameWithNanHoles) {
  // Every 7th point is a hole: of 64*2048 = 131072 points, ceil(131072/7) = 18725 are holes.
  constexpr std::uint32_t kRows = 64, kCols = 2048;
  std::vector<Eigen::Vector3f> points(kRows * kCols);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::size_t holes = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i % 7 == 0) {
      points[i] = Eigen::Vector3f(nan, nan, nan);
      ++holes;
    } else {
      points[i] = Eigen::Vector3f(0.25F * (i % 100), -0.5F * (i % 37), 0.125F * (i % 11));
    }
  }
  ASSERT_EQ(holes, 18725U);
  const PointCloudData cloud = synthetic::packOuster(points, kRows, kCols);
  ASSERT_EQ(cloud.point_step, 48U);
  ASSERT_EQ(cloud.row_step, 48U * kCols);

  const DecodeResult r = decodeXyz(cloud);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.non_finite, 18725U);
  ASSERT_EQ(r.points.size(), 131072U - 18725U);
  // Row-major order is kept: the first decoded point is input 1, the last is input 131071.
  EXPECT_FLOAT_EQ(r.points.front().x, 0.25F);
  EXPECT_FLOAT_EQ(r.points.front().y, -0.5F);
  EXPECT_FLOAT_EQ(r.points.back().x, 0.25F * (131071 % 100));
  EXPECT_FLOAT_EQ(r.points.back().z, 0.125F * (131071 % 11));
}

TEST(Decoder, InfiniteCoordinateIsSkippedLikeNan) {
  auto points = threePoints();
  points[1].y() = std::numeric_limits<float>::infinity();
  const DecodeResult r = decodeXyz(synthetic::packCloud(points, 1, 3, xyzFloat32(), 12));
  expectPoints(r, {points[0], points[2]});
  EXPECT_EQ(r.non_finite, 1U);
}

TEST(Decoder, Float64Fields) {
  const std::vector<FieldSpec> layout = {{"x", 0, PointFieldData::kFloat64, 1},
                                         {"y", 8, PointFieldData::kFloat64, 1},
                                         {"z", 16, PointFieldData::kFloat64, 1}};
  expectPoints(decodeXyz(synthetic::packCloud(threePoints(), 1, 3, layout, 24)), threePoints());
}

TEST(Decoder, Float64BeyondFloatRangeIsNonFinite) {
  const std::vector<FieldSpec> layout = {{"x", 0, PointFieldData::kFloat64, 1},
                                         {"y", 8, PointFieldData::kFloat64, 1},
                                         {"z", 16, PointFieldData::kFloat64, 1}};
  PointCloudData cloud = synthetic::packCloud(threePoints(), 1, 3, layout, 24);
  const double huge = 1e300;                                     // > FLT_MAX ~ 3.4e38
  std::memcpy(cloud.data.data() + 24 + 8, &huge, sizeof(huge));  // point 1, y
  const DecodeResult r = decodeXyz(cloud);
  expectPoints(r, {threePoints()[0], threePoints()[2]});
  EXPECT_EQ(r.non_finite, 1U);
}

TEST(Decoder, SignedIntegerFields) {
  for (std::uint8_t type :
       {PointFieldData::kInt8, PointFieldData::kInt16, PointFieldData::kInt32}) {
    const std::uint32_t size = static_cast<std::uint32_t>(synthetic::specSize(type));
    const std::vector<FieldSpec> layout = {
        {"x", 0, type, 1}, {"y", size, type, 1}, {"z", 2 * size, type, 1}};
    SCOPED_TRACE(static_cast<int>(type));
    expectPoints(decodeXyz(synthetic::packCloud(threePoints(), 1, 3, layout, 3 * size)),
                 threePoints());
  }
}

TEST(Decoder, UnsignedIntegerFields) {
  // Unsigned types cannot hold the negative coordinates: use 200, 60000 and 4e9, each beyond
  // the range of the signed type of the same size, to show they are read as unsigned.
  const std::vector<Eigen::Vector3f> points = {Eigen::Vector3f(1, 2, 3),
                                               Eigen::Vector3f(200, 0, 255)};
  for (std::uint8_t type :
       {PointFieldData::kUint8, PointFieldData::kUint16, PointFieldData::kUint32}) {
    const std::uint32_t size = static_cast<std::uint32_t>(synthetic::specSize(type));
    const std::vector<FieldSpec> layout = {
        {"x", 0, type, 1}, {"y", size, type, 1}, {"z", 2 * size, type, 1}};
    SCOPED_TRACE(static_cast<int>(type));
    expectPoints(decodeXyz(synthetic::packCloud(points, 1, 2, layout, 3 * size)), points);
  }
  const std::vector<FieldSpec> u32 = {{"x", 0, PointFieldData::kUint32, 1},
                                      {"y", 4, PointFieldData::kUint16, 1},
                                      {"z", 6, PointFieldData::kUint8, 1}};
  const std::vector<Eigen::Vector3f> large = {Eigen::Vector3f(4.0e9F, 60000.0F, 250.0F)};
  expectPoints(decodeXyz(synthetic::packCloud(large, 1, 1, u32, 7)), large);
}

TEST(Decoder, ShuffledUnalignedFieldsWithExtras) {
  // z first, then an extra field, x at an odd offset, y after another extra: 23-byte points.
  const std::vector<FieldSpec> layout = {{"z", 0, PointFieldData::kFloat32, 1},
                                         {"ring", 4, PointFieldData::kUint16, 1},
                                         {"x", 7, PointFieldData::kFloat32, 1},
                                         {"intensity", 11, PointFieldData::kFloat32, 2},
                                         {"y", 19, PointFieldData::kFloat32, 1}};
  expectPoints(decodeXyz(synthetic::packCloud(threePoints(), 1, 3, layout, 23)), threePoints());
}

TEST(Decoder, MixedDatatypes) {
  const std::vector<FieldSpec> layout = {{"y", 0, PointFieldData::kFloat64, 1},
                                         {"x", 8, PointFieldData::kInt16, 1},
                                         {"z", 10, PointFieldData::kFloat32, 1}};
  expectPoints(decodeXyz(synthetic::packCloud(threePoints(), 1, 3, layout, 14)), threePoints());
}

TEST(Decoder, OrganisedAndUnorganisedGiveTheSamePoints) {
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 12; ++i) {
    points.emplace_back(i, -i, 0.5F * i);
  }
  const DecodeResult organised = decodeXyz(synthetic::packCloud(points, 3, 4, xyzFloat32(), 16));
  const DecodeResult flat = decodeXyz(synthetic::packCloud(points, 1, 12, xyzFloat32(), 16));
  expectPoints(organised, points);
  expectPoints(flat, points);
}

TEST(Decoder, EmptyCloudIsValid) {
  PointCloudData cloud = synthetic::packCloud({}, 0, 0, xyzFloat32(), 12);
  const DecodeResult r = decodeXyz(cloud);
  EXPECT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.points.empty());
}

// ---- malformed clouds ---------------------------------------------------------------------

PointCloudData validCloud() { return synthetic::packCloud(threePoints(), 1, 3, xyzFloat32(), 12); }

void expectRejected(const PointCloudData& cloud, DecodeError expected, const char* needle,
                    const DecodeLimits& limits = {}) {
  const DecodeResult r = decodeXyz(cloud, limits);
  EXPECT_EQ(r.error, expected) << "got " << toString(r.error) << ": " << r.message;
  EXPECT_TRUE(r.points.empty());
  EXPECT_NE(r.message.find(needle), std::string::npos) << r.message;
}

TEST(DecoderRejects, MissingField) {
  PointCloudData cloud = validCloud();
  cloud.fields.erase(cloud.fields.begin() + 1);  // y
  expectRejected(cloud, DecodeError::kMissingField, "'y'");
}

TEST(DecoderRejects, FieldWithCountZero) {
  PointCloudData cloud = validCloud();
  cloud.fields[2].count = 0;
  expectRejected(cloud, DecodeError::kMissingField, "'z' has count 0");
}

TEST(DecoderRejects, DuplicateField) {
  PointCloudData cloud = validCloud();
  cloud.fields.push_back(cloud.fields[0]);
  expectRejected(cloud, DecodeError::kDuplicateField, "'x'");
}

TEST(DecoderRejects, UnknownDatatype) {
  PointCloudData cloud = validCloud();
  cloud.fields[1].datatype = 9;
  expectRejected(cloud, DecodeError::kUnknownDatatype, "datatype 9");
  cloud.fields[1].datatype = 0;
  expectRejected(cloud, DecodeError::kUnknownDatatype, "datatype 0");
}

TEST(DecoderRejects, OffsetPastPointStep) {
  PointCloudData cloud = validCloud();
  cloud.fields[2].offset = 9;  // 9 + 4 = 13 > 12
  expectRejected(cloud, DecodeError::kFieldOutOfBounds, "ends at byte 13");
}

TEST(DecoderRejects, ExtraFieldPastPointStep) {
  PointCloudData cloud = validCloud();
  cloud.fields.push_back(PointFieldData{"intensity", 8, PointFieldData::kFloat32, 2});  // ends 16
  expectRejected(cloud, DecodeError::kFieldOutOfBounds, "'intensity'");
}

TEST(DecoderRejects, CountOverflowingThirtyTwoBits) {
  // 4 + 8 * 0x20000000 = 2^32 + 4 wraps to 4 in 32-bit arithmetic: must still be rejected.
  PointCloudData cloud = validCloud();
  cloud.fields.push_back(PointFieldData{"pad", 4, PointFieldData::kFloat64, 0x20000000U});
  expectRejected(cloud, DecodeError::kFieldOutOfBounds, "'pad'");
}

TEST(DecoderRejects, RowStepMismatch) {
  PointCloudData cloud = validCloud();
  cloud.row_step = 40;
  expectRejected(cloud, DecodeError::kRowStepMismatch, "row_step 40");
}

TEST(DecoderRejects, RowStepThatOnlyMatchesModuloTwoToThe32) {
  // width * point_step = 2^30 * 12 = 3 * 2^32, which wraps to 0 in 32 bits: row_step 0 must fail.
  PointCloudData cloud = validCloud();
  cloud.width = 1U << 30;
  cloud.point_step = 12;
  cloud.fields[0].offset = 0;
  cloud.row_step = static_cast<std::uint32_t>((std::uint64_t{1} << 30) * 12);  // wrapped
  DecodeLimits limits;
  limits.max_points = std::uint64_t{1} << 31;
  expectRejected(cloud, DecodeError::kRowStepMismatch, "row_step", limits);
}

TEST(DecoderRejects, DataShorterThanDeclared) {
  PointCloudData cloud = validCloud();
  cloud.data.resize(cloud.data.size() - 1);
  expectRejected(cloud, DecodeError::kDataSizeMismatch, "data holds 35 bytes");
}

TEST(DecoderRejects, DataLongerThanDeclared) {
  PointCloudData cloud = validCloud();
  cloud.data.resize(cloud.data.size() + 12);
  expectRejected(cloud, DecodeError::kDataSizeMismatch, "height*row_step");
}

TEST(DecoderRejects, HeightLargerThanData) {
  PointCloudData cloud = validCloud();
  cloud.height = 2;  // 2 rows declared, 1 row of data
  expectRejected(cloud, DecodeError::kDataSizeMismatch, "height*row_step = 2*36 = 72");
}

TEST(DecoderRejects, BigEndian) {
  PointCloudData cloud = validCloud();
  cloud.is_bigendian = true;
  expectRejected(cloud, DecodeError::kBigEndian, "big-endian");
}

TEST(DecoderRejects, TooManyPoints) {
  PointCloudData cloud = validCloud();
  DecodeLimits limits;
  limits.max_points = 2;
  expectRejected(cloud, DecodeError::kTooManyPoints, "exceeds the limit of 2", limits);
}

TEST(DecoderRejects, HugeDimensionsWithoutOverflow) {
  // (2^32 - 1)^2 does not fit in 32 bits; it must be compared in 64 bits, not wrap.
  PointCloudData cloud = validCloud();
  cloud.width = 0xFFFFFFFFU;
  cloud.height = 0xFFFFFFFFU;
  expectRejected(cloud, DecodeError::kTooManyPoints, "18446744065119617025");
}

TEST(DecoderRejects, ValidateLayoutAgreesWithDecode) {
  PointCloudData cloud = validCloud();
  std::string message;
  EXPECT_EQ(validateLayout(cloud, {}, &message), DecodeError::kNone);
  cloud.row_step = 1;
  EXPECT_EQ(validateLayout(cloud, {}, &message), DecodeError::kRowStepMismatch);
  EXPECT_FALSE(message.empty());
}

TEST(Decoder, ErrorNamesAreStable) {
  EXPECT_STREQ(toString(DecodeError::kNone), "none");
  EXPECT_STREQ(toString(DecodeError::kFieldOutOfBounds), "field_out_of_bounds");
  EXPECT_STREQ(toString(DecodeError::kDataSizeMismatch), "data_size_mismatch");
}

}  // namespace
}  // namespace orchard_nav::perception
