// The pipeline on frames no field looks like, under poses no robot should have: it never throws,
// and what it returns is well formed (finite coordinates, probabilities in [0, 1], boundary
// polygons inside the image). A frame that made a stage hang would hit ctest's timeout.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/support/synth_view.h"
#include "vision/pipeline/pipeline.h"

namespace sv::vision {
namespace {

bool Finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
bool Probability(double p) { return p >= 0.0 && p <= 1.0; }

void ExpectWellFormed(const Detections& d, const cv::Size& size, const std::string& what) {
  SCOPED_TRACE(what);
  for (const Eigen::Vector2d& p : d.field_boundary.polygon_px) {
    ASSERT_TRUE(Finite(p));
    EXPECT_GE(p.x(), -1.0);
    EXPECT_GE(p.y(), -1.0);
    EXPECT_LE(p.x(), size.width);
    EXPECT_LE(p.y(), size.height);
  }
  EXPECT_TRUE(Probability(d.field_boundary.probability));
  for (const LineDetection& l : d.lines) {
    EXPECT_TRUE(Finite(l.a_px) && Finite(l.b_px) && Finite(l.a_m) && Finite(l.b_m));
    EXPECT_TRUE(Probability(l.probability)) << l.probability;
  }
  if (d.centre_circle) {
    EXPECT_TRUE(Finite(d.centre_circle->center_m));
    EXPECT_TRUE(Probability(d.centre_circle->probability)) << d.centre_circle->probability;
  }
  for (const GoalPostDetection& g : d.goal_posts) {
    EXPECT_TRUE(Finite(g.base_px) && Finite(g.top_px) && Finite(g.base_m));
    EXPECT_TRUE(Probability(g.probability)) << g.probability;
  }
  for (const ObstacleDetection& o : d.obstacles) {
    EXPECT_TRUE(Finite(o.foot_px) && Finite(o.ego_m));
    EXPECT_TRUE(Probability(o.probability)) << o.probability;
  }
  EXPECT_TRUE(std::isfinite(d.times.total_ms));
}

TEST(PipelineRobustnessTest, StrangeFramesAndPosesGiveWellFormedDetections) {
  const test::SynthView view = test::RenderView(MakeFieldScene(FieldDimensions{}), {-1.5, 0.5, 0.3}, 0.2, 0.6);
  const Camera& camera = test::SharedRenderer().camera();
  const cv::Size size(camera.width(), camera.height());
  const Pipeline pipeline(camera, PipelineConfig{});

  // Frames: a rendered one, uniform colours, noise, and dense patterns of the colour classes.
  std::vector<std::pair<std::string, cv::Mat>> frames;
  frames.emplace_back("rendered", view.out.bgr);
  for (const auto& [name, bgr] : {std::pair{"black", cv::Scalar(0, 0, 0)}, {"white", cv::Scalar(255, 255, 255)},
                                  {"green", cv::Scalar(40, 160, 40)}, {"grey", cv::Scalar(128, 128, 128)}})
    frames.emplace_back(name, cv::Mat(size, CV_8UC3, bgr));
  cv::Mat noise(size, CV_8UC3);
  cv::randu(noise, 0, 256);
  frames.emplace_back("noise", noise);
  cv::Mat green_noise(size, CV_8UC3, cv::Scalar(40, 160, 40)), n(size, CV_8UC3);
  cv::randn(n, 0, 40);
  green_noise += n;
  frames.emplace_back("noisy green", green_noise);
  cv::Mat posts(size, CV_8UC3, cv::Scalar(40, 160, 40)), checks = posts.clone(), feet = posts.clone();
  for (int x = 0; x < size.width; x += 12) posts.colRange(x, x + 4).setTo(cv::Scalar(255, 255, 255));  // a row of "posts"
  for (int y = 0; y < size.height; y += 8)
    for (int x = (y / 8) % 2 * 8; x < size.width; x += 16) checks(cv::Rect(x, y, 8, 8) & cv::Rect({}, size)).setTo(cv::Scalar(255, 255, 255));
  for (int y = 200; y < size.height; y += 20)
    for (int x = 0; x < size.width; x += 20) feet(cv::Rect(x, y, 8, 8) & cv::Rect({}, size)).setTo(cv::Scalar(0, 0, 0));
  frames.emplace_back("white bars", posts);
  frames.emplace_back("checkerboard", checks);
  frames.emplace_back("black squares", feet);

  // Poses: the rendered view's, tilted up to the sky and down to the feet, rolled over, below the
  // ground, high up; and none.
  const Eigen::Isometry3d base = view.ego_from_camera;
  auto turned = [&](double angle, const Eigen::Vector3d& axis) { return Eigen::Isometry3d(base * Eigen::AngleAxisd(angle, axis)); };
  std::vector<std::pair<std::string, std::optional<Eigen::Isometry3d>>> poses = {
      {"upright", base},
      {"sky", turned(-1.4, Eigen::Vector3d::UnitX())},
      {"feet", turned(1.0, Eigen::Vector3d::UnitX())},
      {"rolled", turned(M_PI / 2, Eigen::Vector3d::UnitZ())},
      {"upside down", turned(M_PI, Eigen::Vector3d::UnitZ())},
      {"no pose", std::nullopt}};
  Eigen::Isometry3d below = base, high = base;
  below.translation().z() = -0.3;
  high.translation().z() = 5.0;
  poses.emplace_back("below the ground", below);
  poses.emplace_back("high up", high);


  int index = 0;
  for (const auto& [frame_name, bgr] : frames)
    for (const auto& [pose_name, pose] : poses) {
      Frame f;
      f.bgr = bgr;
      f.index = index++;
      f.name = frame_name + ", " + pose_name;
      f.has_pose = pose.has_value();
      if (pose) f.ego_from_camera = *pose;
      Detections d;
      ASSERT_NO_THROW(d = pipeline.Process(f)) << f.name;
      ExpectWellFormed(d, size, f.name);
    }
  // A pose with NaN in it (a broken joint reading) is an error naming the frame, not a guess.
  Frame broken;
  broken.bgr = view.out.bgr;
  broken.name = "broken.png";
  broken.has_pose = true;
  broken.ego_from_camera = base;
  broken.ego_from_camera.translation().x() = std::numeric_limits<double>::quiet_NaN();
  try {
    (void)pipeline.Process(broken);
    ADD_FAILURE() << "a NaN pose was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("broken.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
  // The uniform frames hold nothing.
  Frame black;
  black.bgr = frames[1].second;
  black.has_pose = true;
  black.ego_from_camera = base;
  const Detections none = pipeline.Process(black);
  EXPECT_FALSE(none.field_boundary.found);
  EXPECT_TRUE(none.lines.empty() && none.goal_posts.empty() && none.obstacles.empty() && !none.centre_circle);
}

}  // namespace
}  // namespace sv::vision
