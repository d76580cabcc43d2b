// The Pipeline panel's figures: min / median / max per stage over a bounded window, the frame
// rate, the CSV; and a frame's detections as list rows.
#include "widgets/panels/pipeline/stage_stats.h"

#include <gtest/gtest.h>

#include "widgets/panels/pipeline/detection_rows.h"

namespace sv::widgets {
namespace {

TEST(StageStatsTest, MinMedianMaxOverTheLastFramesAndTheRate) {
  StageStats s(4);
  for (int i = 1; i <= 6; ++i) s.Add({{"boundary", 1.0 * i}, {"lines", 10.0 * i}}, 11.0 * i, 0.1 * i);
  ASSERT_EQ(s.frames(), 4u);  // frames 3..6 kept
  const auto rows = s.Rows();
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].stage, "boundary");
  EXPECT_EQ(rows[0].min, 3.0);
  EXPECT_EQ(rows[0].max, 6.0);
  EXPECT_EQ(rows[0].median, 4.5);
  EXPECT_EQ(rows[0].last, 6.0);
  EXPECT_EQ(rows[2].stage, "total");
  EXPECT_EQ(rows[2].max, 66.0);
  EXPECT_NEAR(s.FrameRate(), 10.0, 1e-9);
  const std::string csv = s.Csv();
  EXPECT_EQ(csv.rfind("stage,min_ms,median_ms,max_ms,last_ms\n", 0), 0u);
  EXPECT_NE(csv.find("lines,30.000,45.000,60.000,60.000\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("frame_rate_hz,10.00"), std::string::npos);
  EXPECT_EQ(s.Series(1), (std::vector<double>{30, 40, 50, 60}));
  // Another stage table starts again.
  s.Add({{"boundary", 1.0}}, 1.0, 1.0);
  EXPECT_EQ(s.frames(), 1u);
  EXPECT_EQ(s.FrameRate(), 0.0);
}

TEST(DetectionRowsTest, EveryDetectionIsARowWithItsLayerAndIndex) {
  vision::Detections d;
  d.pose_known = true;
  d.field_boundary.found = true;
  d.field_boundary.polygon_px = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  d.lines.resize(2);
  d.lines[1].a_px = {0, 0};
  d.lines[1].b_px = {10, 20};
  d.lines[1].a_m = {1, 0};
  d.lines[1].b_m = {3, 0};
  d.lines[1].probability = 0.7;
  d.goal_posts.resize(1);
  d.goal_posts[0].base_m = {4, 1};
  const auto rows = DetectionRows(d);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].layer, vision::OverlayLayer::kFieldBoundary);
  EXPECT_EQ(rows[0].image_px, Eigen::Vector2d(5, 5));
  EXPECT_EQ(rows[2].layer, vision::OverlayLayer::kLines);
  EXPECT_EQ(rows[2].index, 1);
  EXPECT_EQ(rows[2].image_px, Eigen::Vector2d(5, 10));
  ASSERT_TRUE(rows[2].ego_m.has_value());
  EXPECT_EQ(*rows[2].ego_m, Eigen::Vector2d(2, 0));
  EXPECT_EQ(rows[3].layer, vision::OverlayLayer::kGoalPosts);
  d.pose_known = false;  // no pose: no ground positions
  EXPECT_FALSE(DetectionRows(d)[3].ego_m.has_value());
}

}  // namespace
}  // namespace sv::widgets
