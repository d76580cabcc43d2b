#include "vision/pipeline/pipeline_config.h"

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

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

namespace sv::vision {
namespace {

// resources/configs/paper.yaml is the paper's pipeline for comparisons: every added rule with a
// switch is off, the added image processing undone, and the paper's own constants and the colour
// ranges are the defaults'.
TEST(PipelineConfigTest, ThePaperConfigSwitchesEveryAddedRuleOff) {
  const auto read = ReadPipelineConfig(test::SourceDir() / "resources" / "configs" / "paper.yaml");
  ASSERT_TRUE(read.ok()) << read.error();
  const PipelineConfig& c = read.value();
  const PipelineConfig d;
  EXPECT_FALSE(c.relative_white.enabled);
  // Field boundary: full resolution, no morphology, every region counted.
  EXPECT_EQ(c.field_boundary.scale, 1);
  EXPECT_EQ(c.field_boundary.open_px, 0);
  EXPECT_EQ(c.field_boundary.close_px, 0);
  EXPECT_EQ(c.field_boundary.min_region_fraction, 0.0);
  EXPECT_EQ(c.field_boundary.max_regions, d.field_boundary.max_regions);
  // Lines: no blur, no erosion, normals as long as the ground gives, every merged line reported.
  EXPECT_EQ(c.field_lines.blur_px, 0);
  EXPECT_EQ(c.field_lines.field_erode_px, 0);
  EXPECT_EQ(c.field_lines.min_normal_px, 1.0);
  EXPECT_LE(c.field_lines.min_report_length_m, 0.001);
  EXPECT_EQ(c.field_lines.merge.max_distance, 0.25);
  EXPECT_EQ(c.field_lines.merge.max_angle_deg, 15.0);
  EXPECT_EQ(c.field_lines.check_points, 10);
  // Circle: Algorithm 1 alone.
  EXPECT_FALSE(c.centre_circle.unmerged_segments);
  EXPECT_FALSE(c.centre_circle.check_image);
  EXPECT_FALSE(c.centre_circle.fit.chord_tolerance);
  EXPECT_FALSE(c.centre_circle.fit.cluster);
  EXPECT_FALSE(c.centre_circle.fit.all_pairs_agree);
  EXPECT_EQ(c.centre_circle.fit.radius_m, 0.75);
  EXPECT_EQ(c.centre_circle.fit.min_points, 5);
  EXPECT_EQ(c.centre_circle.fit.max_spread_m, 0.75);
  // Goal posts: one Hough over the white mask's edges at full resolution, the paper's rejections
  // (crossbar beyond 2 m) and the hue check only.
  const GoalPostOptions& g = c.goal_posts;
  EXPECT_EQ(g.candidates.scale, 1);
  EXPECT_GE(g.candidates.strip_px, 640);
  EXPECT_FALSE(g.candidates.value_edges);
  EXPECT_FALSE(g.posed_rules.require_line_at_base);
  EXPECT_EQ(g.posed_rules.line_through_min_t, 0.0);
  EXPECT_FALSE(g.posed_rules.trim_long);
  EXPECT_EQ(g.posed_rules.min_height_ratio, 0.0);
  EXPECT_EQ(g.posed_rules.crossbar_distance_m, 2.0);
  EXPECT_EQ(g.base.base_search_gap_px, 0);
  EXPECT_FALSE(g.base.recentre_base);
  EXPECT_FALSE(g.posed_rules.extend_up);
  EXPECT_EQ(g.base.grass_on_axis_px, 0);
  EXPECT_EQ(g.candidates.crossbar_local_contrast, 0);
  EXPECT_EQ(g.appearance.min_bar_fraction, 0.0);
  EXPECT_EQ(g.set_filters.back_frame_min_m, 5.0);  // the back-frame rule for posts exactly 5 m apart only: in effect off
  EXPECT_EQ(g.set_filters.back_frame_max_m, 5.0);
  EXPECT_FALSE(g.set_filters.goal_mouth_rule);
  EXPECT_EQ(g.posed_rules.min_field_under_base, 0.0);
  EXPECT_EQ(g.set_filters.on_robot_margin_px, -1);
  EXPECT_EQ(g.appearance.hue_points, 10);
  // Obstacles: black components, large enough, in the distance interval, the body masked.
  const ObstacleOptions& o = c.obstacles;
  EXPECT_EQ(o.grouping.touching_feet_px, -1);
  EXPECT_EQ(o.candidates.open_px, 0);
  EXPECT_EQ(o.image_rules.darkness_ratio, 1.0);
  EXPECT_EQ(o.image_rules.surround_min_px, 1);
  EXPECT_EQ(o.image_rules.max_white_surround, 1.0);
  EXPECT_GE(o.ground_rules.max_width_m, 10.0);
  EXPECT_EQ(o.image_rules.min_green_below, 0.0);
  EXPECT_EQ(o.grouping.post_min_height_m, 0.0);
  EXPECT_EQ(o.image_rules.shadow_ratio, 0.0);
  EXPECT_EQ(o.image_rules.solid_ratio, 0.0);
  EXPECT_EQ(o.ground_rules.min_standing_fraction, 0.0);
  EXPECT_EQ(o.ground_rules.ball_diameter_m, 0.0);
  EXPECT_EQ(o.candidates.min_area_px, d.obstacles.candidates.min_area_px);
  // The colour classes are the defaults'.
  for (const auto& [a, b] : {std::pair{c.green, d.green}, {c.white, d.white}, {c.black, d.black}}) {
    EXPECT_EQ(a.h_min, b.h_min);
    EXPECT_EQ(a.h_max, b.h_max);
    EXPECT_EQ(a.s_min, b.s_min);
    EXPECT_EQ(a.s_max, b.s_max);
    EXPECT_EQ(a.v_min, b.v_min);
    EXPECT_EQ(a.v_max, b.v_max);
  }
}

}  // namespace
}  // namespace sv::vision
