// Chessboard corner detection on rendered boards (calibration/board_renderer.h gives the true
// corners), through board_detector.h's DetectBoard, and the data outcomes of images that hold no
// usable board.
#include "calibration/chessboard_detector.h"

#include <gtest/gtest.h>

#include "calibration/board_poses.h"
#include "calibration/board_renderer.h"
#include "vision/camera/camera.h"

namespace sv::calibration {
namespace {

vision::CameraModel SmallWideCamera() {
  vision::CameraParameters p = vision::DefaultWideAngleCamera().parameters();
  p.image_size = {320, 240};
  p.fx /= 2;
  p.fy /= 2;
  p.cx = (p.cx + 0.5) / 2 - 0.5;
  p.cy = (p.cy + 0.5) / 2 - 0.5;
  return vision::CameraModel(p);
}

BoardSpec Board() {
  BoardSpec b;
  b.grid = {7, 5};
  b.square_size_m = 0.03;
  return b;
}

const BoardPattern& Pattern() {
  static const BoardPattern pattern(Board());
  return pattern;
}

TEST(ChessboardDetectorTest, FindsRenderedCornersToSubPixelAccuracy) {
  const BoardRenderer renderer(SmallWideCamera(), Board());
  const auto poses = PlanCalibrationPoses(renderer, 8, 9);
  ASSERT_EQ(poses.size(), 8u);
  double sum2 = 0.0, worst = 0.0;
  int n = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    EXPECT_TRUE(renderer.FullyVisible(poses[i], 4.0));
    const ViewDetection d = DetectBoard(renderer.Render(poses[i], 1), "v", Pattern());
    ASSERT_TRUE(d.found()) << "pose " << i << ": " << d.why;
    ASSERT_EQ(d.view.corners.size(), 35u);
    EXPECT_TRUE(d.view.complete(Board()));
    EXPECT_EQ(d.view.image_size, cv::Size(320, 240));
    const auto truth = renderer.ProjectPoints(poses[i]);
    // A board's corner order may come out reversed (a 180 deg turn of the board); both are valid.
    const bool reversed = (Eigen::Vector2d(d.view.corners[0].x, d.view.corners[0].y) - *truth[0]).norm() > 3.0;
    for (size_t k = 0; k < truth.size(); ++k) {
      const cv::Point2f c = d.view.corners[reversed ? truth.size() - 1 - k : k];
      const double e = (Eigen::Vector2d(c.x, c.y) - *truth[k]).norm();
      sum2 += e * e;
      worst = std::max(worst, e);
      ++n;
    }
  }
  std::printf("[detector] corner error RMS %.3f px, worst %.3f px over %d corners\n", std::sqrt(sum2 / n), worst, n);
  EXPECT_LT(std::sqrt(sum2 / n), 0.15);
  EXPECT_LT(worst, 0.5);
}

TEST(ChessboardDetectorTest, ImagesWithoutABoardAreDataOutcomes) {
  const cv::Mat grey(240, 320, CV_8UC1, cv::Scalar(100));
  const ViewDetection none = DetectBoard(grey, "grey.png", Pattern());
  EXPECT_EQ(none.status, ViewStatus::kNoBoard);
  EXPECT_EQ(none.why, "no 7x5 chessboard (inner corners) found");
  EXPECT_EQ(none.view.name, "grey.png");

  const ViewDetection deep = DetectBoard(cv::Mat(240, 320, CV_16UC1, cv::Scalar(100)), "deep.png", Pattern());
  EXPECT_EQ(deep.status, ViewStatus::kUnreadable);
  EXPECT_EQ(DetectBoard(cv::Mat(), "empty", Pattern()).status, ViewStatus::kUnreadable);

  const ViewDetection size = DetectBoard(grey, "small.png", Pattern(), {}, cv::Size(640, 480));
  EXPECT_EQ(size.status, ViewStatus::kWrongSize);
  EXPECT_EQ(size.why, "image is 320x240, the other views are 640x480");

  EXPECT_EQ(DetectBoardFile("/nonexistent/x.png", Pattern()).why, "no such file");
  DetectionOptions off;
  off.sector_based = off.classic_fallback = false;
  EXPECT_THROW(DetectBoard(grey, "x", Pattern(), off), vision::ContractError);
}

TEST(ChessboardDetectorTest, ClassicDetectorAloneWorksOnAnEasyView) {
  const BoardRenderer renderer(SmallWideCamera(), Board());
  const auto poses = PlanCalibrationPoses(renderer, 1, 3);  // the first pose: the image centre
  DetectionOptions classic;
  classic.sector_based = false;
  const ViewDetection d = DetectBoard(renderer.Render(poses[0]), "centre", Pattern(), classic);
  ASSERT_TRUE(d.found()) << d.why;
  EXPECT_EQ(d.method, "classic + cornerSubPix");
}

// The classic detector's fast check turns down boards its full search finds: with `thorough` (as
// for files) the fallback looks hard. Measured here on rendered wide-angle views where the
// sector-based detector is switched off, so only the classic one decides.
TEST(ChessboardDetectorTest, ThoroughClassicSearchFindsAtLeastWhatTheFastCheckFinds) {
  const BoardRenderer renderer(SmallWideCamera(), Board());
  const auto poses = PlanCalibrationPoses(renderer, 21, 5);
  DetectionOptions fast, thorough;
  fast.sector_based = thorough.sector_based = false;
  fast.thorough = false;
  int found_fast = 0, found_thorough = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const cv::Mat image = renderer.Render(poses[i], static_cast<uint32_t>(i + 1));
    const bool f = DetectBoard(image, "v", Pattern(), fast).found();
    const bool t = DetectBoard(image, "v", Pattern(), thorough).found();
    EXPECT_TRUE(t || !f) << "view " << i << ": the fast check found a board the full search did not";
    found_fast += f;
    found_thorough += t;
  }
  std::printf("[detector] classic detector alone on %zu wide-angle views: %d found with the fast check, %d without\n",
              poses.size(), found_fast, found_thorough);
  EXPECT_GE(found_thorough, found_fast);
}

}  // namespace
}  // namespace sv::calibration
