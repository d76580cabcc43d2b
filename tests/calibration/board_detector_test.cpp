// Circle grids and ChArUco boards rendered through known lenses (calibration/board_renderer.h
// gives the true points): what the detectors find and how far from the truth.
#include "calibration/board_detector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "calibration/board_poses.h"
#include "calibration/board_renderer.h"
#include "vision/camera/camera.h"

namespace sv::calibration {
namespace {

vision::CameraModel MildCamera() {
  vision::CameraParameters p;
  p.image_size = {640, 480};
  p.fx = 520.0;
  p.fy = 519.0;
  p.cx = 321.5;
  p.cy = 238.7;
  p.distortion = {-0.25, 0.08, 0.0003, -0.0002, -0.01};
  return vision::CameraModel(p);
}

struct Errors {
  double rms = 0.0, worst = 0.0;
  int points = 0;
};

// Distances of found points from the truth (by id).
void Accumulate(const BoardView& view, const std::vector<std::optional<Eigen::Vector2d>>& truth, Errors& e, double& sum2) {
  for (size_t k = 0; k < view.ids.size(); ++k) {
    ASSERT_TRUE(truth[static_cast<size_t>(view.ids[k])].has_value());
    const double d = (Eigen::Vector2d(view.corners[k].x, view.corners[k].y) - *truth[static_cast<size_t>(view.ids[k])]).norm();
    sum2 += d * d;
    e.worst = std::max(e.worst, d);
    ++e.points;
  }
}

TEST(BoardDetectorTest, CircleGridsSymmetricAndAsymmetric) {
  for (const BoardKind kind : {BoardKind::kCircles, BoardKind::kAsymmetricCircles}) {
    BoardSpec board;
    board.kind = kind;
    board.grid = kind == BoardKind::kCircles ? cv::Size(7, 5) : cv::Size(4, 11);
    board.square_size_m = kind == BoardKind::kCircles ? 0.03 : 0.02;
    const BoardRenderer renderer(MildCamera(), board);
    const BoardPattern pattern(board);
    const auto poses = PlanCalibrationPoses(renderer, 6, 5);
    ASSERT_EQ(poses.size(), 6u);
    Errors e;
    double sum2 = 0.0;
    int found = 0;
    for (size_t i = 0; i < poses.size(); ++i) {
      const ViewDetection d = DetectBoard(renderer.Render(poses[i], static_cast<uint32_t>(i + 1)), "v", pattern);
      if (!d.found()) continue;
      ++found;
      EXPECT_EQ(d.method, "circle grid");
      EXPECT_TRUE(d.view.complete(board));
      // A symmetric grid's order may come out turned by 180 deg; compare in the nearer order.
      const auto truth = renderer.ProjectPoints(poses[i]);
      BoardView v = d.view;
      if (kind == BoardKind::kCircles &&
          (Eigen::Vector2d(v.corners[0].x, v.corners[0].y) - *truth[0]).norm() > 5.0)
        std::reverse(v.corners.begin(), v.corners.end());
      Accumulate(v, truth, e, sum2);
    }
    e.rms = std::sqrt(sum2 / std::max(1, e.points));
    std::printf("[detector] %s: %d of 6 views, centre error RMS %.3f px, worst %.3f px\n", ToString(kind), found, e.rms,
                e.worst);
    // Known limitation: on the symmetric 7x5 grid OpenCV's findCirclesGrid returns a wrongly
    // ordered grid (a centre on white paper) in 4 of these 6 views; the detector refuses those
    // rather than calibrate on them, so only the views it keeps are checked here.
    EXPECT_GE(found, kind == BoardKind::kCircles ? 2 : 5) << ToString(kind);
    EXPECT_LT(e.rms, 0.3) << ToString(kind);  // blob centres: the perspective shifts them a little
  }
  BoardSpec circles;
  circles.kind = BoardKind::kCircles;
  const ViewDetection none = DetectBoard(cv::Mat(480, 640, CV_8UC1, cv::Scalar(200)), "blank", BoardPattern(circles));
  EXPECT_EQ(none.status, ViewStatus::kNoBoard);
  EXPECT_EQ(none.why, "no 9x6 circle grid found");
}

// ChArUco views of the default 150 deg lens that reach the image's corners: from the markers alone
// the corners near the image's edges are missed (no marker there can be read) and a few are
// refined from poor predictions; through the true lens every corner of the board that the image
// shows comes out, to a few hundredths of a pixel.
TEST(BoardDetectorTest, ChArUcoCornersFromTheMarkersAndThroughTheLens) {
  const vision::CameraModel lens = vision::DefaultWideAngleCamera();
  BoardSpec board;
  board.kind = BoardKind::kCharuco;
  board.grid = {9, 7};
  board.square_size_m = 0.04;
  board.marker_size_m = 0.028;
  BoardRenderOptions render;
  render.supersampling = 4;
  const BoardRenderer renderer(lens, board, render);
  const BoardPattern pattern(board);
  const auto poses = PlanPartialViewPoses(renderer, 10, 1);
  ASSERT_EQ(poses.size(), 10u);
  Errors markers, through, opencv;
  double s_markers = 0, s_through = 0, s_opencv = 0;
  int visible = 0;
  DetectionOptions ocv;
  ocv.charuco.opencv_interpolation = true;
  for (size_t i = 0; i < poses.size(); ++i) {
    const cv::Mat image = renderer.Render(poses[i], static_cast<uint32_t>(i + 1));
    const auto truth = renderer.ProjectPoints(poses[i]);
    visible += static_cast<int>(renderer.VisiblePoints(poses[i], 8.0).size());
    const ViewDetection a = DetectBoard(image, "v", pattern);
    const ViewDetection b = DetectBoard(image, "v", pattern, {}, std::nullopt, &lens);
    const ViewDetection c = DetectBoard(image, "v", pattern, ocv);
    ASSERT_TRUE(a.found()) << i << ": " << a.why;
    ASSERT_TRUE(b.found()) << i << ": " << b.why;
    EXPECT_EQ(a.method, "markers + cornerSubPix");
    EXPECT_EQ(b.method, "markers + lens + cornerSubPix");
    Accumulate(a.view, truth, markers, s_markers);
    Accumulate(b.view, truth, through, s_through);
    if (c.found()) Accumulate(c.view, truth, opencv, s_opencv);
    EXPECT_GE(b.view.ids.size(), a.view.ids.size()) << i;
  }
  markers.rms = std::sqrt(s_markers / markers.points);
  through.rms = std::sqrt(s_through / through.points);
  opencv.rms = std::sqrt(s_opencv / std::max(1, opencv.points));
  std::printf("[charuco] %d corners 8 px inside the image; from the markers %d (RMS %.3f, worst %.3f px); through the lens %d "
              "(RMS %.3f, worst %.3f px); OpenCV's interpolation %d (RMS %.3f, worst %.3f px)\n",
              visible, markers.points, markers.rms, markers.worst, through.points, through.rms, through.worst, opencv.points,
              opencv.rms, opencv.worst);
  EXPECT_GT(through.points, markers.points);
  EXPECT_GE(through.points, visible * 95 / 100);
  EXPECT_LT(through.rms, 0.1);
  EXPECT_LT(through.worst, 0.5);
  EXPECT_LT(markers.rms, 0.3);
  // A blank image, and a board of another dictionary: no board, said as such.
  EXPECT_EQ(DetectBoard(cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)), "blank", pattern).why,
            "no marker of the 9x7 ChArUco board found");
  BoardSpec other = board;
  other.dictionary = "DICT_6X6_50";
  EXPECT_FALSE(DetectBoard(renderer.Render(poses[0]), "v", BoardPattern(other)).found());
}

}  // namespace
}  // namespace sv::calibration
