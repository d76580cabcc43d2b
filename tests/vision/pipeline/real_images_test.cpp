// The pipeline on real RoboCup frames from other teams (../shared/data/real): with the colour
// ranges tuned once per source (resources/configs/), the field boundary and the goal posts are
// found where the labels say, and the labelled balls are among the ball candidates. The frames
// have no camera pose, so the pipeline runs its image-space rules (pipeline.h); the scoring is in
// image space too (vision/evaluation/real_scorer.h, docs/evaluation.md "Real frames"). The frames
// have no calibration either: a 70 deg pinhole stand-in of each frame's size.
#include <cmath>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"
#include "vision/evaluation/real_scorer.h"

namespace sv::vision {
namespace {

namespace fs = std::filesystem;

PipelineConfig LoadConfig(const std::string& name) {
  auto c = ReadPipelineConfig(test::SourceDir() / "resources" / "configs" / name);
  EXPECT_TRUE(c.ok()) << c.error();
  return c.ok() ? c.value() : PipelineConfig{};
}

// Each dataset scored once for all the tests (the pipeline's tables take a while to build).
const RealDatasetScore& Scored(RealDataset dataset) {
  static std::map<RealDataset, RealDatasetScore> cache;
  auto it = cache.find(dataset);
  if (it != cache.end()) return it->second;
  const bool bitbots = dataset == RealDataset::kBitBots;
  const fs::path root = bitbots ? test::SharedDataDir() / "bitbots-yoeo" / "data" / "custom" : test::SharedDataDir() / "robocup-ml-msl";
  auto run = ScoreRealDataset(root, dataset, LoadConfig(bitbots ? "bitbots_yoeo.yaml" : "robocup_ml_msl.yaml"), std::nullopt,
                              70.0 * M_PI / 180.0);
  EXPECT_TRUE(run.ok()) << run.error();
  return cache[dataset] = run.ok() ? run.value() : RealDatasetScore{};
}

std::string Describe(const BoxScore& s) {
  return std::to_string(s.found) + "/" + std::to_string(s.labelled) + " found, " + std::to_string(s.false_detections) + " of " +
         std::to_string(s.detections) + " false";
}

TEST(RealImagesTest, BitBotsFieldBoundaryMatchesTheSegmentationLabels) {
  SV_REQUIRE_SHARED_DATA();
  const RealDatasetScore& run = Scored(RealDataset::kBitBots);
  ASSERT_EQ(run.frames.size(), 2u);
  for (const RealFrameScore& f : run.frames) {
    const FieldBoundaryScore& fb = f.score.field_boundary;
    ASSERT_EQ(fb.reported, 1) << f.image;
    ASSERT_EQ(fb.with_mask, 1) << f.image;
    RecordProperty(fs::path(f.image).stem().string() + "_field_iou", std::to_string(fb.iou_sum));
    // Field = the segmentation's field and line classes (1 and 2).
    EXPECT_GE(fb.iou_sum, 0.85) << f.image;
  }
}

TEST(RealImagesTest, BitBotsGoalPostsWhereTheLabelsSay) {
  SV_REQUIRE_SHARED_DATA();
  const BoxScore& posts = Scored(RealDataset::kBitBots).total.goal_posts;
  RecordProperty("posts", Describe(posts));
  // Measured: 1 of the 3 labelled posts found (the Humanoid League frame's near post), 1 false
  // detection (the goal's back frame; the NAO frame's halfway line, which reaches the field's
  // edge, was a second until GoalPostOptions::no_pose_min_above_field). The NAO frame's two posts,
  // small and at the image's top edge, are missed.
  EXPECT_EQ(posts.labelled, 3);
  EXPECT_GE(posts.found, 1);
  EXPECT_LE(posts.false_detections, 1);
}

TEST(RealImagesTest, MslFieldBoundaryGoalPostsAndRobotsWhereTheLabelsSay) {
  SV_REQUIRE_SHARED_DATA();
  const RealDatasetScore& run = Scored(RealDataset::kMsl);
  const RealScore& t = run.total;
  for (const RealFrameScore& f : run.frames) EXPECT_EQ(f.score.field_boundary.reported, 1) << f.image;
  const FieldBoundaryScore& fb = t.field_boundary;
  RecordProperty("frames", static_cast<int>(t.frames));
  RecordProperty("objects_inside_boundary", std::to_string(fb.objects_inside) + "/" + std::to_string(fb.objects));
  RecordProperty("posts", Describe(t.goal_posts));
  RecordProperty("robots", Describe(t.robots));
  // Measured (these thresholds sit just under it, to catch regressions): 190 of 218 on-field
  // objects (balls, robots: the bottom centre of each box within 10 px of the boundary) inside
  // it; 24 of 67 labelled posts found, 11 of 37 detections off every label (27 of 67 and 17 of 46
  // without the fence rule, 28 of 67 and 24 of 54 without the crossbar-bar-or-partner and
  // goal-mouth rules either). Without a camera pose the goal-post rules are image-space only, and
  // MSL goals are far and thin: see docs/pipeline.md.
  EXPECT_EQ(t.frames, 40);
  ASSERT_GT(fb.objects, 0);
  EXPECT_GE(static_cast<double>(fb.objects_inside) / static_cast<double>(fb.objects), 0.85) << fb.objects_inside << "/" << fb.objects;
  ASSERT_GT(t.goal_posts.labelled, 0);
  EXPECT_GE(t.goal_posts.FoundShare(), 0.35) << Describe(t.goal_posts);
  EXPECT_LE(t.goal_posts.FalseShare(), 0.3) << Describe(t.goal_posts);
  // Robots (black bases) by the obstacle detector's image-space rules: 106 of 178 labelled found, 8
  // of 118 detections in no robot's box (most misses are far robots whose black is a few pixels).
  ASSERT_GT(t.robots.labelled, 0);
  EXPECT_GE(t.robots.FoundShare(), 0.55) << Describe(t.robots);
  EXPECT_LE(t.robots.FalseShare(), 0.12) << Describe(t.robots);
}

// The ball on real frames: a labelled ball is among the candidates when a candidate's centre lies
// in its box; the candidates the colour check and the cascade accept are the detections, scored
// like the posts. Both sources are scored with the shipped model (trained on rendered white balls).
std::string DescribeBalls(const RealScore& s) {
  return std::to_string(s.ball_candidates.found) + "/" + std::to_string(s.ball_candidates.labelled) + " among " +
         std::to_string(s.ball_candidates.detections) + " candidates; cascade: " + std::to_string(s.balls.found) + " found, " +
         std::to_string(s.balls.false_detections) + " of " + std::to_string(s.balls.detections) + " detections false";
}

TEST(RealImagesTest, BallsAmongTheCandidatesAndWhatTheCascadeMakesOfThem) {
  SV_REQUIRE_SHARED_DATA();
  const RealScore& bitbots = Scored(RealDataset::kBitBots).total;
  const RealScore& msl = Scored(RealDataset::kMsl).total;
  RecordProperty("bitbots_balls", DescribeBalls(bitbots));
  RecordProperty("msl_balls", DescribeBalls(msl));
  std::printf("[ real     ] Bit-Bots balls: %s\n[ real     ] MSL balls: %s\n", DescribeBalls(bitbots).c_str(), DescribeBalls(msl).c_str());
  // Measured (the thresholds sit just under it, to catch regressions): Bit-Bots, the one labelled
  // ball among 64 candidates, which the cascade (trained on rendered balls) does not accept, and no
  // false detection; MSL (yellow balls, resources/configs/robocup_ml_msl.yaml's ball colour, the
  // colour check off), 25 of 40 labelled balls among 131 candidates, the cascade accepting 5 of
  // them and nothing else (most of the balls missed are a few pixels across, or half hidden). The
  // model trained on the white balls of seeds 1001-1003 alone accepted 8, also nothing else; the
  // shipped one, trained with wide-variety scenes too, finds more rendered balls of every kind and
  // fewer of these yellow ones (docs/results.md, "Ball"). No false ball on either source.
  EXPECT_EQ(bitbots.balls.labelled, 1);
  EXPECT_EQ(bitbots.ball_candidates.found, 1);
  EXPECT_EQ(bitbots.balls.false_detections, 0);
  EXPECT_EQ(msl.balls.labelled, 40);
  EXPECT_GE(msl.ball_candidates.found, 22);
  EXPECT_GE(msl.balls.found, 4);
  EXPECT_EQ(msl.balls.false_detections, 0);
}

// The field lines against the Bit-Bots masks' line pixels (value 1; docs/evaluation.md "Real
// frames": precision by length within 3 px of the mask, recall of the mask's skeleton). Without a
// pose the line stage runs in image space. Measured (thresholds just under it): 27 segments,
// precision 59.9 %, recall 54.8 % of 2394 skeleton px (V alone, saturation_weight 0: 62.5 % and
// 50.8 %; the faint-lined Humanoid League frame gains, the NAO frame's noisy turf loses a little).
TEST(RealImagesTest, BitBotsFieldLinesAreScoredAgainstTheLineMasks) {
  SV_REQUIRE_SHARED_DATA();
  const RealScore& t = Scored(RealDataset::kBitBots).total;
  RecordProperty("line_skeleton_px", static_cast<int>(t.lines.skeleton_px));
  RecordProperty("line_segments", static_cast<int>(t.lines.segments));
  RecordProperty("line_precision", std::to_string(t.lines.Precision()));
  RecordProperty("line_recall", std::to_string(t.lines.Recall()));
  EXPECT_EQ(t.line_frames, 2);
  EXPECT_GT(t.lines.skeleton_px, 100);
  EXPECT_LE(t.lines.covered_skeleton_px, t.lines.skeleton_px);
  EXPECT_LE(t.lines.on_mask_length_px, t.lines.length_px + 1e-9);
  EXPECT_GE(t.lines.Precision(), 0.55);
  EXPECT_GE(t.lines.Recall(), 0.5);
}

}  // namespace
}  // namespace sv::vision
