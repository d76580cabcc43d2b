#include "vision/pipeline/pipeline_config.h"

#include <gtest/gtest.h>

namespace sv::vision {
namespace {

TEST(PipelineConfigTest, WrittenDefaultsReadBackExactly) {
  PipelineConfig c;
  c.green.h_min = 33;
  c.field_lines.canny_high = 77.5;
  c.goal_posts.goal_width_m = 2.4;
  c.obstacles.body.max_m = Eigen::Vector3d(0.2, 0.19, 0.6);
  const std::string text = FormatPipelineConfig(c);
  auto back = ParsePipelineConfig(text, "c.yaml");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(FormatPipelineConfig(back.value()), text);
  EXPECT_EQ(back->green.h_min, 33);
  EXPECT_EQ(back->field_lines.canny_high, 77.5);
  EXPECT_EQ(back->goal_posts.goal_width_m, 2.4);
  EXPECT_EQ(back->obstacles.body.max_m, c.obstacles.body.max_m);
  // Every key carries a comment with its meaning.
  EXPECT_NE(text.find("canny_low: 25.0   # Canny hysteresis low threshold on V"), std::string::npos) << text;
}

TEST(PipelineConfigTest, AFileSetsOnlyTheKeysItNames) {
  auto c = ParsePipelineConfig("field_lines:\n  min_v_w: 3\nwhite:\n  v_min: 120\n", "partial.yaml");
  ASSERT_TRUE(c.ok()) << c.error();
  EXPECT_EQ(c->field_lines.min_v_w, 3);
  EXPECT_EQ(c->white.v_min, 120);
  const PipelineConfig d;
  EXPECT_EQ(c->field_lines.min_v_g, d.field_lines.min_v_g);
  EXPECT_EQ(c->white.v_max, d.white.v_max);
  EXPECT_EQ(c->goal_posts.goal_height_m, d.goal_posts.goal_height_m);
}

TEST(PipelineConfigTest, UnknownKeysAndBadValuesNameTheKey) {
  struct Case {
    const char* text;
    const char* expect;
  };
  for (const Case& k : std::vector<Case>{
           {"field_lines:\n  canny_lo: 3\n", "p.yaml: field_lines: canny_lo: unknown key"},
           {"goalposts:\n  goal_width_m: 3\n", "p.yaml: goalposts: unknown key"},
           {"green:\n  h_min: 200\n", "p.yaml: green: h_min: must be in [0, 179], got 200"},
           {"white:\n  s_min: 90\n  s_max: 80\n", "p.yaml: white: s_min/s_max"},
           {"field_lines:\n  canny_low: 90\n  canny_high: 30\n", "p.yaml: field_lines.canny_low"},
           {"obstacles:\n  body_min_m: [0, 0]\n", "p.yaml: obstacles: body_min_m: expected 3 numbers, got 2"},
           {"centre_circle:\n  min_points: two\n", "p.yaml: centre_circle: min_points: expected an integer"},
       }) {
    auto c = ParsePipelineConfig(k.text, "p.yaml");
    ASSERT_FALSE(c.ok()) << k.text;
    EXPECT_NE(c.error().find(k.expect), std::string::npos) << "got: " << c.error() << "\nwanted: " << k.expect;
  }
}

}  // namespace
}  // namespace sv::vision
