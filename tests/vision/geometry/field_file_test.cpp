// The field file (field_file.h, docs/formats.md "Field file"): written files read back the same,
// a file sets only the keys it names, and bad keys and values are named.
#include "vision/geometry/field_file.h"

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace sv::vision {
namespace {

TEST(FieldFileTest, RoundTripsAndLayersOverTheKidSizeDefaults) {
  test::ScratchDir dir;
  FieldDimensions d;
  d.length_m = 8.7;
  d.width_m = 5.85;
  d.penalty_mark_distance_m = 1.75;
  d.goal_width_m = 2.55;
  ASSERT_TRUE(WriteFieldFile(dir / "venue.yaml", d).ok());
  auto back = ReadFieldFile(dir / "venue.yaml");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(FormatFieldFile(*back), FormatFieldFile(d));
  EXPECT_EQ(back->length_m, 8.7);
  EXPECT_EQ(back->goal_width_m, 2.55);

  auto partial = ParseFieldFile("%YAML:1.0\n---\nwidth_m: 6.2\n", "partial.yaml");
  ASSERT_TRUE(partial.ok()) << partial.error();
  EXPECT_EQ(partial->width_m, 6.2);
  EXPECT_EQ(partial->length_m, FieldDimensions{}.length_m);
  EXPECT_EQ(partial->centre_circle_diameter_m, FieldDimensions{}.centre_circle_diameter_m);
}

TEST(FieldFileTest, BadKeysAndValuesAreNamed) {
  auto unknown = ParseFieldFile("length_m: 9\nlenght_m: 9\n", "f.yaml");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().find("lenght_m"), std::string::npos) << unknown.error();
  auto range = ParseFieldFile("width_m: 40\n", "f.yaml");
  ASSERT_FALSE(range.ok());
  EXPECT_NE(range.error().find("width_m"), std::string::npos) << range.error();
  auto circle = ParseFieldFile("width_m: 3\ncentre_circle_diameter_m: 3.5\n", "f.yaml");
  ASSERT_FALSE(circle.ok());
  EXPECT_NE(circle.error().find("centre_circle_diameter_m"), std::string::npos) << circle.error();
  auto penalty = ParseFieldFile("length_m: 3\npenalty_mark_distance_m: 1.6\ngoal_area_length_m: 0.5\n", "f.yaml");
  ASSERT_FALSE(penalty.ok());
  EXPECT_NE(penalty.error().find("penalty_mark_distance_m"), std::string::npos) << penalty.error();
  EXPECT_FALSE(ReadFieldFile("/nonexistent/field.yaml").ok());
}

}  // namespace
}  // namespace sv::vision
