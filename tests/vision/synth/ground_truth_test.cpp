// ground_truth.jsonl lines: FrameTruth survives ToJson -> Dump -> Parse -> FrameTruthFromJson,
// including objects without an image position (null pixels), and bad lines name the field.
#include "vision/synth/ground_truth.h"

#include <gtest/gtest.h>

namespace sv {
namespace {

vision::FrameTruth Sample() {
  vision::FrameTruth t;
  t.index = 7;
  t.lighting = "natural";
  t.field_boundary = {0.42, "labels/field/000007.png", true};
  vision::TruthBall seen;
  seen.ego_m = {1.5, -0.25};
  seen.center_px = {320.5, 300.25};
  seen.radius_px = 12.5;
  seen.visible_fraction = 0.75;
  seen.in_field = true;
  seen.distance_m = 1.52;
  seen.observable = true;
  vision::TruthBall behind;
  behind.ego_m = {-2, 0};
  behind.projected = false;
  behind.distance_m = 2;
  t.balls = {seen, behind};
  t.lines.push_back({"touch line left", {0.5, 3}, {2.5, 3}, {10, 20}, {30, 40}, 2.0, true});
  t.field_lines.push_back({"touch line left", {-4.5, 3}, {4.5, 3}});
  vision::TruthCircle c;
  c.center_m = {1, 0};
  c.visible_fraction = 0.5;
  c.observable = true;
  t.centre_circle = c;
  vision::TruthGoalPost post;
  post.base_m = {3, 1.3};
  post.base_px = {100, 200};
  post.top_px = {101, 90};
  post.distance_m = 3.27;
  post.base_visible = post.margin_ok = post.observable = true;
  vision::TruthGoalPost hidden;
  hidden.base_m = {-6, 1.3};
  hidden.projected = false;
  t.goal_posts = {post, hidden};
  vision::TruthRobot r;
  r.ego_m = {2, 0.5};
  r.feet_px = {{300, 260}, {320, 262}};
  r.feet_visible = r.observable = true;
  t.robots = {r};
  return t;
}

TEST(GroundTruthTest, RoundTripsThroughJson) {
  const vision::FrameTruth t = Sample();
  const std::string line = vision::ToJson(t).Dump();
  EXPECT_NE(line.find("\"center_px\":null"), std::string::npos) << line;
  EXPECT_NE(line.find("\"base_px\":null"), std::string::npos) << line;
  auto j = vision::Json::Parse(line);
  ASSERT_TRUE(j.ok()) << j.error();
  auto back = vision::FrameTruthFromJson(j.value());
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(vision::ToJson(back.value()).Dump(), line);
  EXPECT_TRUE(back->balls[0].projected);
  EXPECT_FALSE(back->balls[1].projected);
  EXPECT_EQ(back->balls[0].center_px, Eigen::Vector2d(320.5, 300.25));
  EXPECT_TRUE(back->goal_posts[0].projected);
  EXPECT_FALSE(back->goal_posts[1].projected);
  EXPECT_EQ(back->robots[0].feet_px.size(), 2u);
  EXPECT_EQ(back->field_boundary.mask_file, "labels/field/000007.png");
}

TEST(GroundTruthTest, BadFieldsAreNamed) {
  std::string line = vision::ToJson(Sample()).Dump();
  line.replace(line.find("\"radius_px\":12.5"), 16, "\"radius_px\":\"x\"");
  auto back = vision::FrameTruthFromJson(vision::Json::Parse(line).value());
  ASSERT_FALSE(back.ok());
  EXPECT_NE(back.error().find("balls[0].radius_px"), std::string::npos) << back.error();
}

// Found while writing tests/fuzz/ground_truth_fuzzer (reading the parser): an index beyond
// int64's range was converted (undefined behaviour); a fraction was truncated.
TEST(GroundTruthTest, AnIndexThatIsNoIntegerIsAnError) {
  for (const char* index : {"1e300", "-1e300", "2.5"}) {
    std::string line = vision::ToJson(Sample()).Dump();
    line.replace(line.find("\"index\":7"), 9, std::string("\"index\":") + index);
    auto back = vision::FrameTruthFromJson(vision::Json::Parse(line).value());
    ASSERT_FALSE(back.ok()) << index;
    EXPECT_NE(back.error().find("index: expected an integer"), std::string::npos) << back.error();
  }
}

}  // namespace
}  // namespace sv
