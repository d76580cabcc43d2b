// The pipeline on real RoboCup frames from other teams (../shared/data/real): with the colour
// ranges tuned once per source (resources/configs/), the field boundary and the goal posts are
// found where the labels say, and the labelled balls are among the ball candidates. The frames have no camera pose, so the pipeline runs its image-space
// rules (pipeline.h); the check is in image space too.
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/support/test_paths.h"
#include "vision/io/file_sources.h"
#include "vision/pipeline/pipeline.h"

namespace sv::vision {
namespace {

namespace fs = std::filesystem;

struct Box {
  int cls;
  cv::Rect2d rect;  // pixels
};

// YOLO labels: "class cx cy w h", normalised.
std::vector<Box> ReadYolo(const fs::path& file, cv::Size size) {
  std::vector<Box> out;
  std::ifstream in(file);
  int c;
  double cx, cy, w, h;
  while (in >> c >> cx >> cy >> w >> h)
    out.push_back({c, cv::Rect2d((cx - w / 2) * size.width, (cy - h / 2) * size.height, w * size.width, h * size.height)});
  return out;
}

struct PostScore {
  int labelled = 0, found = 0, detections = 0, false_detections = 0;
  void Add(const PostScore& o) {
    labelled += o.labelled;
    found += o.found;
    detections += o.detections;
    false_detections += o.false_detections;
  }
};

// A labelled box is found when a detection's point lies in it, widened by `pad` (x, y) of the box;
// a detection in no box is false.
PostScore ScorePoints(const std::vector<cv::Point2d>& points, const std::vector<Box>& boxes, int cls,
                      const std::function<cv::Point2d(const cv::Rect2d&)>& pad) {
  PostScore s;
  std::vector<cv::Rect2d> truth;
  for (const Box& b : boxes)
    if (b.cls == cls) truth.push_back(b.rect);
  s.labelled = static_cast<int>(truth.size());
  s.detections = static_cast<int>(points.size());
  std::vector<bool> found(truth.size(), false);
  for (const cv::Point2d& p : points) {
    bool in_any = false;
    for (size_t i = 0; i < truth.size(); ++i) {
      const cv::Rect2d& r = truth[i];
      const cv::Point2d m = pad(r);
      if (cv::Rect2d(r.x - m.x, r.y - m.y, r.width + 2 * m.x, r.height + 2 * m.y).contains(p)) {
        in_any = true;
        found[i] = true;
      }
    }
    if (!in_any) ++s.false_detections;
  }
  for (bool f : found) s.found += f;
  return s;
}

// Posts by their bases, the boxes widened by a post's width (boxes are drawn tight around thin posts).
PostScore ScorePosts(const std::vector<GoalPostDetection>& posts, const std::vector<Box>& boxes, int post_class) {
  std::vector<cv::Point2d> bases;
  for (const GoalPostDetection& p : posts) bases.emplace_back(p.base_px.x(), p.base_px.y());
  return ScorePoints(bases, boxes, post_class, [](const cv::Rect2d& r) { return cv::Point2d(std::max(6.0, r.width), std::max(6.0, 0.15 * r.height)); });
}

// Obstacles without a pose, by their foot points, the boxes widened by a tenth (at least 6 px).
PostScore ScoreObstacles(const std::vector<ObstacleDetection>& obstacles, const std::vector<Box>& boxes, int robot_class) {
  std::vector<cv::Point2d> feet;
  for (const ObstacleDetection& o : obstacles) feet.emplace_back(o.foot_px.x(), o.foot_px.y());
  return ScorePoints(feet, boxes, robot_class, [](const cv::Rect2d& r) { return cv::Point2d(std::max(6.0, 0.1 * r.width), std::max(6.0, 0.1 * r.height)); });
}

PipelineConfig LoadConfig(const std::string& name) {
  auto c = ReadPipelineConfig(test::SourceDir() / "resources" / "configs" / name);
  EXPECT_TRUE(c.ok()) << c.error();
  return c.ok() ? c.value() : PipelineConfig{};
}

// The frames have no calibration either: a 70 deg pinhole stand-in of each frame's size (built
// once per size and config, as the pipeline's tables take a while).
Detections RunWithoutPose(const PipelineConfig& config, const cv::Mat& bgr, const std::string& name) {
  static std::map<std::pair<std::string, std::pair<int, int>>, std::unique_ptr<Pipeline>> cache;
  auto& pipeline = cache[{FormatPipelineConfig(config), {bgr.cols, bgr.rows}}];
  if (!pipeline) pipeline = std::make_unique<Pipeline>(Camera(PinholeCamera(bgr.size(), 70.0 * M_PI / 180.0)), config);
  Frame f;
  f.bgr = bgr;
  f.name = name;
  f.has_pose = false;
  return pipeline->Process(f);
}

cv::Mat PolygonMask(const std::vector<Eigen::Vector2d>& polygon, cv::Size size) {
  cv::Mat m = cv::Mat::zeros(size, CV_8U);
  std::vector<cv::Point> pts;
  for (const auto& p : polygon) pts.emplace_back(cvRound(p.x()), cvRound(p.y()));
  if (pts.size() >= 3) cv::fillPoly(m, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(255));
  return m;
}

TEST(RealImagesTest, BitBotsFieldBoundaryMatchesTheSegmentationLabels) {
  SV_REQUIRE_SHARED_DATA();
  const fs::path root = test::SharedDataDir() / "bitbots-yoeo" / "data" / "custom";
  const PipelineConfig config = LoadConfig("bitbots_yoeo.yaml");
  int frames = 0;
  for (const auto& e : fs::directory_iterator(root / "images")) {
    const cv::Mat bgr = cv::imread(e.path().string(), cv::IMREAD_COLOR);
    cv::Mat seg = cv::imread((root / "yoeo_segmentations" / e.path().filename()).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(bgr.empty());
    ASSERT_FALSE(seg.empty());
    const Detections d = RunWithoutPose(config, bgr, e.path().filename().string());
    ASSERT_TRUE(d.field_boundary.found) << e.path();
    // Field = the segmentation's field and line classes (1 and 2).
    cv::Mat truth = seg > 0, inter, uni;
    const cv::Mat ours = PolygonMask(d.field_boundary.polygon_px, bgr.size());
    cv::bitwise_and(truth, ours, inter);
    cv::bitwise_or(truth, ours, uni);
    const double iou = static_cast<double>(cv::countNonZero(inter)) / cv::countNonZero(uni);
    RecordProperty(e.path().stem().string() + "_field_iou", std::to_string(iou));
    EXPECT_GE(iou, 0.85) << e.path();
    ++frames;
  }
  EXPECT_EQ(frames, 2);
}

TEST(RealImagesTest, BitBotsGoalPostsWhereTheLabelsSay) {
  SV_REQUIRE_SHARED_DATA();
  const fs::path root = test::SharedDataDir() / "bitbots-yoeo" / "data" / "custom";
  const PipelineConfig config = LoadConfig("bitbots_yoeo.yaml");
  PostScore total;
  for (const auto& e : fs::directory_iterator(root / "images")) {
    const cv::Mat bgr = cv::imread(e.path().string(), cv::IMREAD_COLOR);
    const auto boxes = ReadYolo(root / "labels" / (e.path().stem().string() + ".txt"), bgr.size());
    total.Add(ScorePosts(RunWithoutPose(config, bgr, e.path().filename().string()).goal_posts, boxes, /*goal post=*/1));
  }
  RecordProperty("posts_labelled", total.labelled);
  RecordProperty("posts_found", total.found);
  RecordProperty("posts_false", total.false_detections);
  // Measured: 1 of the 3 labelled posts found (the Humanoid League frame's near post), 1 false
  // detection (the goal's back frame; the NAO frame's halfway line, which reaches the field's
  // edge, was a second until GoalPostOptions::no_pose_min_above_field). The NAO frame's two posts,
  // small and at the image's top edge, are missed.
  EXPECT_EQ(total.labelled, 3);
  EXPECT_GE(total.found, 1);
  EXPECT_LE(total.false_detections, 1);
}

TEST(RealImagesTest, MslFieldBoundaryGoalPostsAndRobotsWhereTheLabelsSay) {
  SV_REQUIRE_SHARED_DATA();
  const fs::path root = test::SharedDataDir() / "robocup-ml-msl";
  const PipelineConfig config = LoadConfig("robocup_ml_msl.yaml");
  PostScore posts, robots;
  int objects = 0, objects_inside = 0, frames = 0;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".jpg") continue;
    const cv::Mat bgr = cv::imread(e.path().string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(bgr.empty()) << e.path();
    auto label = e.path();
    const auto boxes = ReadYolo(label.replace_extension(".txt"), bgr.size());
    const Detections d = RunWithoutPose(config, bgr, e.path().filename().string());
    ++frames;
    ASSERT_TRUE(d.field_boundary.found) << e.path();
    // Balls and robots (classes 0, 1) stand on the field: the bottom centre of each box lies
    // inside the boundary (within 10 px).
    std::vector<cv::Point2f> poly;
    for (const auto& p : d.field_boundary.polygon_px) poly.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
    for (const Box& b : boxes) {
      if (b.cls != 0 && b.cls != 1) continue;
      const cv::Point2f foot(static_cast<float>(b.rect.x + b.rect.width / 2), static_cast<float>(std::min(b.rect.y + b.rect.height, bgr.rows - 1.0)));
      ++objects;
      objects_inside += cv::pointPolygonTest(poly, foot, true) >= -10.0;
    }
    posts.Add(ScorePosts(d.goal_posts, boxes, /*goal post=*/4));
    robots.Add(ScoreObstacles(d.obstacles, boxes, /*obstacle (robot)=*/1));
  }
  RecordProperty("frames", frames);
  RecordProperty("objects_inside_boundary", std::to_string(objects_inside) + "/" + std::to_string(objects));
  RecordProperty("posts", std::to_string(posts.found) + "/" + std::to_string(posts.labelled) + " found, " +
                              std::to_string(posts.false_detections) + " of " + std::to_string(posts.detections) + " false");
  RecordProperty("robots", std::to_string(robots.found) + "/" + std::to_string(robots.labelled) + " found, " +
                               std::to_string(robots.false_detections) + " of " + std::to_string(robots.detections) + " false");
  // Measured (these thresholds sit just under it, to catch regressions): 190 of 218 on-field
  // objects inside the boundary; 27 of 67 labelled posts found, 17 of 46 detections off every
  // label (28 of 67 and 24 of 54 before the crossbar-bar-or-partner and goal mouth rules without a
  // pose; 26 of 67 and 83 of 113 before the bright-bar test without a pose: the white boards' and
  // banners' edges; 24 of 67 and 21 of 47 with it but without the locally bright crossbars). Without a camera pose the goal-post rules are image-space only, and MSL
  // goals are far and thin: see docs/pipeline.md.
  EXPECT_EQ(frames, 40);
  ASSERT_GT(objects, 0);
  EXPECT_GE(static_cast<double>(objects_inside) / objects, 0.85) << objects_inside << "/" << objects;
  ASSERT_GT(posts.labelled, 0);
  EXPECT_GE(static_cast<double>(posts.found) / posts.labelled, 0.4) << posts.found << "/" << posts.labelled;
  EXPECT_LE(static_cast<double>(posts.false_detections) / std::max(1, posts.detections), 0.5)
      << posts.false_detections << "/" << posts.detections;
  // Robots (black bases) by the obstacle detector's image-space rules: 106 of 178 labelled found, 8
  // of 118 detections in no robot's box (most misses are far robots whose black is a few pixels).
  ASSERT_GT(robots.labelled, 0);
  EXPECT_GE(static_cast<double>(robots.found) / robots.labelled, 0.55) << robots.found << "/" << robots.labelled;
  EXPECT_LE(static_cast<double>(robots.false_detections) / std::max(1, robots.detections), 0.12)
      << robots.false_detections << "/" << robots.detections;
}

// The ball on real frames: a labelled ball is among the candidates when a candidate's centre lies
// in its box; the candidates the colour check and the cascade accept are the detections, scored
// like the posts. Both sources are scored with the shipped model (trained on rendered white balls).
struct BallScore {
  int labelled = 0, among_candidates = 0, candidates = 0;
  PostScore detections;
};

BallScore ScoreBalls(const Detections& d, const std::vector<Box>& boxes, int ball_class) {
  BallScore s;
  std::vector<cv::Point2d> centres, accepted;
  for (const BallCandidate& c : d.ball_candidates) centres.emplace_back(c.center_px.x(), c.center_px.y());
  for (const BallDetection& b : d.balls) accepted.emplace_back(b.center_px.x(), b.center_px.y());
  const auto none = [](const cv::Rect2d&) { return cv::Point2d(0, 0); };
  const PostScore among = ScorePoints(centres, boxes, ball_class, none);
  s.labelled = among.labelled;
  s.among_candidates = among.found;
  s.candidates = among.detections;
  s.detections = ScorePoints(accepted, boxes, ball_class, none);
  return s;
}

std::string Describe(const BallScore& s) {
  return std::to_string(s.among_candidates) + "/" + std::to_string(s.labelled) + " among " + std::to_string(s.candidates) +
         " candidates; cascade: " + std::to_string(s.detections.found) + " found, " + std::to_string(s.detections.false_detections) +
         " of " + std::to_string(s.detections.detections) + " detections false";
}

TEST(RealImagesTest, BallsAmongTheCandidatesAndWhatTheCascadeMakesOfThem) {
  SV_REQUIRE_SHARED_DATA();
  BallScore bitbots;
  {
    const fs::path root = test::SharedDataDir() / "bitbots-yoeo" / "data" / "custom";
    const PipelineConfig config = LoadConfig("bitbots_yoeo.yaml");
    for (const auto& e : fs::directory_iterator(root / "images")) {
      const cv::Mat bgr = cv::imread(e.path().string(), cv::IMREAD_COLOR);
      const auto boxes = ReadYolo(root / "labels" / (e.path().stem().string() + ".txt"), bgr.size());
      const BallScore s = ScoreBalls(RunWithoutPose(config, bgr, e.path().filename().string()), boxes, /*ball=*/0);
      bitbots.labelled += s.labelled;
      bitbots.among_candidates += s.among_candidates;
      bitbots.candidates += s.candidates;
      bitbots.detections.Add(s.detections);
    }
  }
  BallScore msl;
  {
    const fs::path root = test::SharedDataDir() / "robocup-ml-msl";
    const PipelineConfig config = LoadConfig("robocup_ml_msl.yaml");
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      if (e.path().extension() != ".jpg") continue;
      const cv::Mat bgr = cv::imread(e.path().string(), cv::IMREAD_COLOR);
      auto label = e.path();
      const auto boxes = ReadYolo(label.replace_extension(".txt"), bgr.size());
      const BallScore s = ScoreBalls(RunWithoutPose(config, bgr, e.path().filename().string()), boxes, /*ball=*/0);
      msl.labelled += s.labelled;
      msl.among_candidates += s.among_candidates;
      msl.candidates += s.candidates;
      msl.detections.Add(s.detections);
    }
  }
  RecordProperty("bitbots_balls", Describe(bitbots));
  RecordProperty("msl_balls", Describe(msl));
  std::printf("[ real     ] Bit-Bots balls: %s\n[ real     ] MSL balls: %s\n", Describe(bitbots).c_str(), Describe(msl).c_str());
  // Measured (the thresholds sit just under it, to catch regressions): Bit-Bots, the one labelled
  // ball among 64 candidates, which the cascade (trained on rendered balls) does not accept, and no
  // false detection; MSL (yellow balls, resources/configs/robocup_ml_msl.yaml's ball colour, the
  // colour check off), 25 of 40 labelled balls among 131 candidates, the cascade accepting 10 of
  // them and nothing else (most of the balls missed are a few pixels across, or half hidden).
  EXPECT_EQ(bitbots.labelled, 1);
  EXPECT_EQ(bitbots.among_candidates, 1);
  EXPECT_LE(bitbots.detections.false_detections, 1);
  EXPECT_EQ(msl.labelled, 40);
  EXPECT_GE(msl.among_candidates, 22);
  EXPECT_GE(msl.detections.found, 7);
  EXPECT_LE(msl.detections.false_detections, 2);
}

}  // namespace
}  // namespace sv::vision
