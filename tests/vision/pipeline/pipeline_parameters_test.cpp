// The config as a table of parameters: every key of the file is listed once with its range, can be
// read and set by name, and bad values leave the config unchanged with an error naming the key.
#include "vision/pipeline/pipeline_parameters.h"

#include <set>

#include <gtest/gtest.h>

namespace sv::vision {
namespace {

TEST(PipelineParametersTest, EveryKeyOfTheFileIsListedOnceWithItsMeaning) {
  const auto& table = PipelineParameters();
  ASSERT_GT(table.size(), 100u);
  std::set<std::string> keys;
  for (const ParameterInfo& p : table) {
    EXPECT_TRUE(keys.insert(p.key).second) << p.key << " listed twice";
    EXPECT_FALSE(p.meaning.empty()) << p.key;
    if (p.type == ParameterType::kInt || p.type == ParameterType::kReal) {
      EXPECT_LE(p.min, p.max) << p.key;
    }
    // The written file holds every listed key (the same table writes it).
    EXPECT_NE(FormatPipelineConfig({}).find(p.name), std::string::npos) << p.key;
  }
  EXPECT_TRUE(keys.count("green.h_min"));
  EXPECT_TRUE(keys.count("field_lines.canny_low"));
  EXPECT_TRUE(keys.count("obstacles.body_min_m"));
  const ParameterInfo* canny = FindParameter("field_lines.canny_low");
  ASSERT_NE(canny, nullptr);
  EXPECT_EQ(canny->section, "field_lines");
  EXPECT_EQ(canny->type, ParameterType::kReal);
  EXPECT_EQ(canny->min, 1);
  EXPECT_EQ(canny->max, 1000);
  EXPECT_EQ(FindParameter("no.such.key"), nullptr);
}

TEST(PipelineParametersTest, GetAndSetByNameReachTheConfigAndRoundTripThroughTheFile) {
  PipelineConfig c;
  ASSERT_TRUE(SetParameter(c, "field_lines.canny_low", 30.5).ok());
  EXPECT_EQ(c.field_lines.canny_low, 30.5);
  ASSERT_TRUE(SetParameter(c, "field_lines.hough_threshold", 25).ok());
  EXPECT_EQ(c.field_lines.hough_threshold, 25);
  ASSERT_TRUE(SetParameter(c, "green.h_min", 12).ok());
  EXPECT_EQ(c.green.h_min, 12);
  ASSERT_TRUE(SetParameter(c, "centre_circle.check_image", false).ok());
  EXPECT_FALSE(c.centre_circle.check_image);
  ASSERT_TRUE(SetParameter(c, "obstacles.body_max_m", Eigen::Vector3d(0.1, 0.2, 0.3)).ok());
  EXPECT_EQ(c.obstacles.body.max_m, Eigen::Vector3d(0.1, 0.2, 0.3));
  ASSERT_TRUE(SetParameter(c, "goal_posts.goal_width_m", 3).ok());  // an int for a real
  EXPECT_EQ(c.goal_posts.goal_width_m, 3.0);

  auto v = GetParameter(c, "field_lines.canny_low");
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(std::get<double>(v.value()), 30.5);
  EXPECT_EQ(FormatParameterValue(GetParameter(c, "centre_circle.check_image").value()), "off");

  auto back = ParsePipelineConfig(FormatPipelineConfig(c), "written");
  ASSERT_TRUE(back.ok()) << back.error();
  for (const ParameterInfo& p : PipelineParameters())
    EXPECT_TRUE(SameParameterValue(GetParameter(back.value(), p.key).value(), GetParameter(c, p.key).value())) << p.key;
}

TEST(PipelineParametersTest, BadValuesAreRefusedNamingTheKeyAndChangeNothing) {
  PipelineConfig c;
  const PipelineConfig before = c;
  auto range = SetParameter(c, "field_lines.canny_low", 5000.0);
  ASSERT_FALSE(range.ok());
  EXPECT_NE(range.error().find("field_lines.canny_low"), std::string::npos) << range.error();
  EXPECT_EQ(range.failure().code, ErrorCode::kBadValue);
  EXPECT_FALSE(SetParameter(c, "field_lines.hough_threshold", 2.5).ok());  // a real for an int
  EXPECT_FALSE(SetParameter(c, "centre_circle.check_image", 1).ok());
  EXPECT_FALSE(SetParameter(c, "field_lines.canny_low", std::nan("")).ok());
  auto unknown = SetParameter(c, "field_lines.nope", 1);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.failure().code, ErrorCode::kUnknownKey);
  // In range on its own, but the config as a whole is not valid: low above high.
  auto joint = SetParameter(c, "field_lines.canny_low", 900.0);
  ASSERT_FALSE(joint.ok());
  EXPECT_EQ(c.field_lines.canny_low, before.field_lines.canny_low);
  EXPECT_EQ(FormatPipelineConfig(c), FormatPipelineConfig(before));
}

}  // namespace
}  // namespace sv::vision
